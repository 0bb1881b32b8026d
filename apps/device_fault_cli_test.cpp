// Device faults end to end: `aperture render` under APERTURE_INJECT_FAULT (tracer/vk/
// device_fault.h) on the default device. An out-of-memory allocation or a lost device at ANY
// point of a render must end it with exit status 1, a message naming the Vulkan result, and no
// crash; once a batch has been accumulated, the image written holds what was accumulated (as
// Ctrl-C does). A buffer past the device's limits fails before rendering, naming the limit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "apps/cli_test_util.h"
#include "tracer/io/exr_io.h"

namespace fs = std::filesystem;

namespace {

using CliResult = aperture::testing::CliRun;

class DeviceFaultCli : public ::testing::Test {
protected:
    void SetUp() override { dir_ = aperture::testing::FreshTestFolder("aperture_fault_"); }
    void TearDown() override { fs::remove_all(dir_); }

    CliResult Render(const std::string& fault, const std::string& args) {
        fs::remove(dir_ / "out.exr");
        return aperture::testing::RunInFolder(
            dir_, "APERTURE_INJECT_FAULT='" + fault +
                      "' '" APERTURE_BINARY "' render '" APERTURE_SOURCE_DIR
                      "/scenes/sampleScene.txt' --quiet -o out.exr " +
                      args);
    }
    bool Wrote() const { return fs::exists(dir_ / "out.exr"); }
    long long WrittenSpp() const {
        for (const auto& [key, value] : aperture::ReadExr((dir_ / "out.exr").string()).metadata)
            if (key == "aperture:spp")
                return std::stoll(value);
        return -1;
    }

    fs::path dir_;
};

constexpr const char* kArgs = "--res 32x24 --spp 512";

// Every submit of a small render in turn is the one where the device is lost. Before the first
// batch there is nothing to keep; after it, the image holds the checkpoint taken after batch 1.
TEST_F(DeviceFaultCli, LostDeviceAtEverySubmitEndsCleanlyAndKeepsTheAccumulatedImage) {
    int faulted = 0, withImage = 0;
    for (int n = 1; n <= 200; ++n) {
        const CliResult r = Render("submit:" + std::to_string(n), kArgs);
        if (r.status == 0)
            break;  // past the render's last submit: no fault happened
        ++faulted;
        ASSERT_EQ(r.status, 1) << "submit " << n << ":\n" << r.err;
        EXPECT_NE(r.err.find("aperture: error: the Vulkan device was lost"), std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("VK_ERROR_DEVICE_LOST"), std::string::npos) << r.err;
        if (Wrote()) {
            ++withImage;
            const long long spp = WrittenSpp();
            EXPECT_GE(spp, 1) << "submit " << n;
            EXPECT_LT(spp, 512) << "submit " << n;
            EXPECT_NE(r.err.find("frame 0 stopped; wrote the " + std::to_string(spp) +
                                 " spp accumulated before the fault"),
                      std::string::npos)
                << r.err;
        }
    }
    EXPECT_GT(faulted, 3);    // the scene upload, the film clear and the first batch at least
    EXPECT_GT(withImage, 0);  // the fault landed after the first batch at least once
    EXPECT_EQ(Render("", kArgs).status, 0);  // and without a fault it renders in full
    EXPECT_EQ(WrittenSpp(), 512);
}

TEST_F(DeviceFaultCli, OutOfMemoryAtEveryAllocationEndsCleanly) {
    int faulted = 0, withImage = 0;
    for (int n = 1; n <= 100; ++n) {
        const CliResult r = Render("alloc:" + std::to_string(n), kArgs);
        if (r.status == 0)
            break;
        ++faulted;
        ASSERT_EQ(r.status, 1) << "allocation " << n << ":\n" << r.err;
        EXPECT_NE(r.err.find("aperture: error: out of memory allocating "), std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("VK_ERROR_OUT_OF_DEVICE_MEMORY (injected by APERTURE_INJECT_FAULT)"),
                  std::string::npos)
            << r.err;
        // The render's own buffers all exist before the first batch; the readback buffers of
        // the film checkpoints come after it, and running out there keeps the last checkpoint.
        if (Wrote()) {
            ++withImage;
            EXPECT_GE(WrittenSpp(), 1) << "allocation " << n;
            EXPECT_LT(WrittenSpp(), 512) << "allocation " << n;
            EXPECT_NE(r.err.find("spp accumulated before the fault"), std::string::npos) << r.err;
        }
    }
    EXPECT_GT(faulted, 3);
    EXPECT_GT(withImage, 0);
}

// The device's real limits are far above a 32x24 film, so the test lowers them through the
// same hook: the film (32 * 24 * 16 bytes) no longer fits, the scene buffers still do.
TEST_F(DeviceFaultCli, BufferPastTheDeviceLimitFailsBeforeRenderingAndNamesTheLimit) {
    const CliResult r = Render("max-storage-buffer:12000", kArgs);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("a buffer of 12288 bytes (0.0 MiB) exceeds "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'s maxStorageBufferRange of 12000 bytes"), std::string::npos) << r.err;
    EXPECT_FALSE(Wrote());
}

// 16384 x 16384 pixels: the film alone is 4 GiB, past every device's maxStorageBufferRange
// (a uint32), so the render must stop before allocating anything that size.
TEST_F(DeviceFaultCli, HugeResolutionFailsWithTheLimitNamedNotADriverCrash) {
    const CliResult r = Render("", "--res 16384x16384 --spp 1");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("a buffer of 4294967296 bytes (4096.0 MiB) exceeds "), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("maxStorageBufferRange"), std::string::npos) << r.err;
    EXPECT_FALSE(Wrote());
}

TEST_F(DeviceFaultCli, AMalformedInjectionIsAnError) {
    const CliResult r = Render("submit:x", kArgs);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("APERTURE_INJECT_FAULT: cannot read 'submit:x'"), std::string::npos)
        << r.err;
}

}  // namespace
