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
    std::string out;
};

/// Runs commandLine through the shell in dir; its stdout and stderr are kept in dir's
/// stdout.txt and stderr.txt (which tests counting the files they write leave out).
inline CliRun RunInFolder(const std::filesystem::path& dir, const std::string& commandLine) {
    const std::string errPath = (dir / "stderr.txt").string();
    const std::string outPath = (dir / "stdout.txt").string();
    const std::string cmd =
        "cd '" + dir.string() + "' && " + commandLine + " > '" + outPath + "' 2> '" + errPath + "'";
    CliRun r;
    const int raw = std::system(cmd.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    const auto read = [](const std::string& path) {
        std::ifstream in(path);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    r.err = read(errPath);
    r.out = read(outPath);
    return r;
}

}  // namespace aperture::testing
