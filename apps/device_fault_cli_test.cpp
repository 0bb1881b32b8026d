// Device faults end to end: `aperture render` under APERTURE_INJECT_FAULT (tracer/vk/
// device_fault.h) on the default device, with the megakernel, the wavefront and two devices.
// An out-of-memory allocation or a lost device at ANY point of a render must end it with exit
// status 1, a message naming the Vulkan result, and no crash; once a batch has been
// accumulated, the image written holds what was accumulated (as Ctrl-C does). A buffer past
// the device's limits fails before rendering, naming the limit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli_test_util.h"
#include "tracer/io/exr_io.h"

namespace fs = std::filesystem;

namespace {

using CliResult = aperture::testing::CliRun;

class DeviceFaultCli : public ::testing::Test {
public:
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

// What one of the loops below saw: renders that faulted, and those of them that wrote an image.
struct FaultLoop {
    int faulted = 0;
    int withImage = 0;
};

// Renders with the fault injected at call n of `site` ("submit" or "alloc") for n = 1,
// 1 + stride, ... until a render runs clean (n is past its last such call). Each faulted render
// must end with status 1 and every text of `expected` in its stderr; an image it wrote must
// hold between 1 and spp - 1 samples and the message must say how many.
FaultLoop FaultAtEveryCall(DeviceFaultCli& t, const std::string& site, int stride,
                           const std::string& args, long long spp,
                           const std::vector<std::string>& expected) {
    FaultLoop loop;
    for (int n = 1; n <= 400; n += stride) {
        const CliResult r = t.Render(site + ":" + std::to_string(n), args);
        if (r.status == 0)
            break;  // past the render's last call: no fault happened
        ++loop.faulted;
        EXPECT_EQ(r.status, 1) << site << " " << n << ":\n" << r.err;
        if (r.status != 1)
            break;
        for (const std::string& text : expected)
            EXPECT_NE(r.err.find(text), std::string::npos) << site << " " << n << ":\n" << r.err;
        if (t.Wrote()) {
            ++loop.withImage;
            const long long written = t.WrittenSpp();
            EXPECT_GE(written, 1) << site << " " << n;
            EXPECT_LT(written, spp) << site << " " << n;
            EXPECT_NE(r.err.find("frame 0 stopped; wrote the " + std::to_string(written) +
                                 " spp accumulated before the fault"),
                      std::string::npos)
                << r.err;
        }
    }
    return loop;
}

const std::vector<std::string> kLost = {"aperture: error: the Vulkan device was lost",
                                        "VK_ERROR_DEVICE_LOST"};
const std::vector<std::string> kOutOfMemory = {
    "aperture: error: out of memory allocating ",
    "VK_ERROR_OUT_OF_DEVICE_MEMORY (injected by APERTURE_INJECT_FAULT)"};

// Every submit of a small render in turn is the one where the device is lost. Before the first
// batch there is nothing to keep; after it, the image holds the checkpoint taken after batch 1.
TEST_F(DeviceFaultCli, LostDeviceAtEverySubmitEndsCleanlyAndKeepsTheAccumulatedImage) {
    const FaultLoop loop = FaultAtEveryCall(*this, "submit", 1, kArgs, 512, kLost);
    EXPECT_GT(loop.faulted, 3);    // the scene upload, the film clear and the first batch at least
    EXPECT_GT(loop.withImage, 0);  // the fault landed after the first batch at least once
    EXPECT_EQ(Render("", kArgs).status, 0);  // and without a fault it renders in full
    EXPECT_EQ(WrittenSpp(), 512);
}

// The render's own buffers all exist before the first batch; the readback buffers of the film
// checkpoints come after it, and running out there keeps the last checkpoint.
TEST_F(DeviceFaultCli, OutOfMemoryAtEveryAllocationEndsCleanly) {
    const FaultLoop loop = FaultAtEveryCall(*this, "alloc", 1, kArgs, 512, kOutOfMemory);
    EXPECT_GT(loop.faulted, 3);
    EXPECT_GT(loop.withImage, 0);
}

// The wavefront keeps the same checkpoints (film_checkpoint.h): its batches take several
// submits each (path state set-up, iterations, accumulation), a fault may land in any of them.
constexpr const char* kWavefrontArgs = "--res 32x24 --spp 16 --integrator-impl wavefront";

TEST_F(DeviceFaultCli, WavefrontLostDeviceAtEverySubmitKeepsTheAccumulatedImage) {
    const FaultLoop loop = FaultAtEveryCall(*this, "submit", 1, kWavefrontArgs, 16, kLost);
    EXPECT_GT(loop.faulted, 3);
    EXPECT_GT(loop.withImage, 0);
    EXPECT_EQ(Render("", kWavefrontArgs).status, 0);
    EXPECT_EQ(WrittenSpp(), 16);
}

TEST_F(DeviceFaultCli, WavefrontOutOfMemoryAtEveryAllocationEndsCleanly) {
    const FaultLoop loop = FaultAtEveryCall(*this, "alloc", 1, kWavefrontArgs, 16, kOutOfMemory);
    EXPECT_GT(loop.faulted, 3);
    EXPECT_GT(loop.withImage, 0);
}

// Two logical devices of the default device; the injected fault counts the submits and
// allocations of both, and a lost device stays lost for both. The message names the device
// whose call failed; the image holds every chunk merged before the fault (and a faulted chunk's
// own checkpoint). Every second submit, every third allocation: each render past the scene
// uploads compiles the kernel on both devices (seconds on lavapipe), so this keeps the loops
// near half a minute; the devices' calls interleave, so the strides still land on both.
constexpr const char* kTwoDeviceArgs = "--res 32x24 --spp 8 --devices 0,0";

TEST_F(DeviceFaultCli, TwoDevicesLostDeviceEndsCleanlyAndKeepsTheMergedChunks) {
    const FaultLoop loop = FaultAtEveryCall(
        *this, "submit", 2, kTwoDeviceArgs, 8,
        {"aperture: error: device 0 (", "): the Vulkan device was lost", "VK_ERROR_DEVICE_LOST"});
    EXPECT_GT(loop.faulted, 3);
    EXPECT_GT(loop.withImage, 0);
    EXPECT_EQ(Render("", kTwoDeviceArgs).status, 0);
    EXPECT_EQ(WrittenSpp(), 8);
}

TEST_F(DeviceFaultCli, TwoDevicesOutOfMemoryEndsCleanly) {
    const FaultLoop loop =
        FaultAtEveryCall(*this, "alloc", 3, kTwoDeviceArgs, 8,
                         {"aperture: error: device 0 (", "): out of memory allocating ",
                          "VK_ERROR_OUT_OF_DEVICE_MEMORY (injected by APERTURE_INJECT_FAULT)"});
    EXPECT_GT(loop.faulted, 3);
    EXPECT_GT(loop.withImage, 0);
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
