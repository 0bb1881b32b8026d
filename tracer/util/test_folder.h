// The scratch folder of every test that writes files. Its name carries the running test and
// this process's id, so that two checkouts, or two CTest runs at once, running the same test
// never share a folder (one's remove_all emptied the other's mid-run). Test binaries only: it
// asks GoogleTest for the running test.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace aperture::testing {

/// An empty folder `prefix` + test name + "_" + process id under the system's temporary
/// folder; the '/' of a parameterised test's name ("Case/param") becomes '_'. The test removes
/// it when done.
inline std::filesystem::path FreshTestFolder(const std::string& prefix) {
    std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(test.begin(), test.end(), '/', '_');
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      (prefix + test + "_" + std::to_string(long(::getpid())));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace aperture::testing
