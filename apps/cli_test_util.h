// What the end-to-end tests of the `aperture` binary share: a fresh folder per test and a
// command line run in it, its exit status and standard error kept (stdout dropped).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tracer/util/test_folder.h"  // FreshTestFolder

namespace aperture::testing {

struct CliRun {
    int status = -1;  // exit status; -1 when killed by a signal (a crash)
    std::string err;
};

/// Runs commandLine through the shell in dir.
inline CliRun RunInFolder(const std::filesystem::path& dir, const std::string& commandLine) {
    const std::string errPath = (dir / "stderr.txt").string();
    const std::string cmd =
        "cd '" + dir.string() + "' && " + commandLine + " > /dev/null 2> '" + errPath + "'";
    CliRun r;
    const int raw = std::system(cmd.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream in(errPath);
    std::stringstream s;
    s << in.rdbuf();
    r.err = s.str();
    return r;
}

}  // namespace aperture::testing
