// A per-test scratch folder for the io tests, removed with everything in it afterwards.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "tracer/util/test_folder.h"

namespace aperture {

class TempDirTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = testing::FreshTestFolder("aperture-" + std::string(info->test_suite_name()) + "-");
    }
    void TearDown() override {
        std::error_code ignored;
        std::filesystem::remove_all(dir_, ignored);
    }

    std::string Path(const std::string& name) const { return (dir_ / name).string(); }

    // Every entry below the folder, so tests can assert that no temporary was left.
    int CountEntries() const {
        int n = 0;
        for (auto it = std::filesystem::recursive_directory_iterator(dir_);
             it != std::filesystem::recursive_directory_iterator(); ++it)
            ++n;
        return n;
    }

    std::filesystem::path dir_;
};

}  // namespace aperture
