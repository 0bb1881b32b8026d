// `aperture render --devices` end to end, on two logical devices of the default device
// (lavapipe in CI): the stats JSON's per-device shares, the deterministic schedule's bits on
// one and two devices, Ctrl-C, and the errors for bad lists.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "apps/cli_test_util.h"
#include "tracer/io/exr_io.h"

namespace fs = std::filesystem;

namespace {

using aperture::testing::CliRun;

// APERTURE_DEVICE when it is an index, else device 0 (the only one in CI: lavapipe).
std::string DeviceIndex() {
    const char* env = std::getenv("APERTURE_DEVICE");
    if (env && *env && std::strspn(env, "0123456789") == std::strlen(env))
        return env;
    return "0";
}

class MultiDeviceCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = aperture::testing::FreshTestFolder("aperture_mdcli_");
        std::ofstream(dir_ / "tiny.txt", std::ios::binary) << kScene;
    }
    void TearDown() override { fs::remove_all(dir_); }

    CliRun Shell(const std::string& commandLine) {
        return aperture::testing::RunInFolder(dir_, commandLine);
    }
    CliRun Aperture(const std::string& args) { return Shell("'" APERTURE_BINARY "' " + args); }

    std::string Read(const std::string& name) {
        std::ifstream in(dir_ / name);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    static constexpr const char* kScene =
        "MATERIAL 0\nRGB 0.5 0.5 0.5\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\nSCATTER "
        "0\n"
        "ABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 0\n\n"
        "MATERIAL 1\nRGB 1 1 1\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\nSCATTER 0\n"
        "ABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 5\n\n"
        "CAMERA\nRES 16 12\nFOVY 30\nITERATIONS 3\nFILE img.bmp\n"
        "frame 0\nEYE 0 0 6\nVIEW 0 0 -1\nUP 0 1 0\n\n"
        "OBJECT 0\nsphere\nmaterial 0\nframe 0\nTRANS 0 0 0\nROTAT 0 0 0\nSCALE 3 3 3\n\n"
        "OBJECT 1\ncube\nmaterial 1\nframe 0\nTRANS 0 4 0\nROTAT 0 0 0\nSCALE 2 0.2 2\n";

    fs::path dir_;
};

TEST_F(MultiDeviceCli, DeterministicBitsAreTheSameOnOneAndTwoDevicesAndStatsListBoth) {
    const std::string d = DeviceIndex();
    const CliRun two = Aperture("render tiny.txt --quiet --spp 40 --seed 9 --devices " + d + "," +
                                d + " --deterministic --chunk-spp 4 -o two.exr --stats two.json");
    ASSERT_EQ(two.status, 0) << two.err;
    const CliRun one = Aperture("render tiny.txt --quiet --spp 40 --seed 9 --devices " + d +
                                " --deterministic --chunk-spp 4 -o one.exr");
    ASSERT_EQ(one.status, 0) << one.err;
    const aperture::ExrImage a = aperture::ReadExr((dir_ / "two.exr").string());
    const aperture::ExrImage b = aperture::ReadExr((dir_ / "one.exr").string());
    ASSERT_EQ(a.radiance.rgb.size(), b.radiance.rgb.size());
    EXPECT_EQ(std::memcmp(a.radiance.rgb.data(), b.radiance.rgb.data(),
                          a.radiance.rgb.size() * sizeof(float)),
              0);
    EXPECT_EQ(std::memcmp(a.variance->rgb.data(), b.variance->rgb.data(),
                          a.variance->rgb.size() * sizeof(float)),
              0);

    const std::string json = Read("two.json");
    for (const char* key : {"\"spp\": 40", "\"schedule\": \"deterministic\"", "\"chunk_spp\": 4",
                            "\"devices\": [", "\"share\"", "\"chunks\"", "\"samples\""}) {
        EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
    }
    // Two device entries whose spp add up to the total.
    long total = 0;
    int entries = 0;
    for (size_t at = json.find("\"index\""); at != std::string::npos;
         at = json.find("\"index\"", at + 1)) {
        const size_t spp = json.find("\"spp\": ", at);
        total += std::stol(json.substr(spp + 7));
        ++entries;
    }
    EXPECT_EQ(entries, 2) << json;
    EXPECT_EQ(total, 40) << json;
}

// The scheduler runs either renderer: the wavefront on two devices gives the bits of the same
// deterministic grid on one.
TEST_F(MultiDeviceCli, TheWavefrontRunsOnSeveralDevicesToo) {
    const std::string d = DeviceIndex();
    const std::string common =
        "render tiny.txt --quiet --spp 16 --seed 3 --renderer wavefront --deterministic "
        "--chunk-spp 4 --devices ";
    const CliRun two = Aperture(common + d + "," + d + " -o two.exr --stats two.json");
    ASSERT_EQ(two.status, 0) << two.err;
    const CliRun one = Aperture(common + d + " -o one.exr");
    ASSERT_EQ(one.status, 0) << one.err;
    const aperture::ExrImage a = aperture::ReadExr((dir_ / "two.exr").string());
    const aperture::ExrImage b = aperture::ReadExr((dir_ / "one.exr").string());
    ASSERT_EQ(a.radiance.rgb.size(), b.radiance.rgb.size());
    EXPECT_EQ(std::memcmp(a.radiance.rgb.data(), b.radiance.rgb.data(),
                          a.radiance.rgb.size() * sizeof(float)),
              0);
    const std::string json = Read("two.json");
    EXPECT_NE(json.find("wavefront"), std::string::npos) << json;
    EXPECT_NE(json.find("\"schedule\": \"deterministic\""), std::string::npos) << json;
}

TEST_F(MultiDeviceCli, CtrlCStopsEveryDeviceAndWritesTheTrueSpp) {
    const std::string d = DeviceIndex();
    // SIGINT once the first progress line is out (a fixed delay can fall in start-up on a loaded
    // machine); the shell exits with aperture's status.
    const CliRun r =
        Shell("( '" APERTURE_BINARY
              "' render tiny.txt --res 128x128 --spp 1000000 -o part.exr"
              " --stats part.json --devices " +
              d + "," + d +
              " 2> log.txt & pid=$!; for i in $(seq 600); do grep -q 'spp' log.txt && break;"
              " sleep 0.1; done; kill -INT $pid; wait $pid; status=$?; cat log.txt >&2;"
              " exit $status )");
    EXPECT_EQ(r.status, 130) << r.err;
    const aperture::ExrImage exr = aperture::ReadExr((dir_ / "part.exr").string());
    long spp = -1;
    for (const auto& [key, value] : exr.metadata) {
        if (key == "aperture:spp")
            spp = std::stol(value);
    }
    EXPECT_GT(spp, 0);
    EXPECT_LT(spp, 1000000);
    EXPECT_NE(Read("part.json").find("\"spp\": " + std::to_string(spp)), std::string::npos);
}

TEST_F(MultiDeviceCli, BadListsAreClearErrors) {
    const CliRun range = Aperture("render tiny.txt --devices 0,57 -o x.exr");
    EXPECT_EQ(range.status, 1);
    EXPECT_NE(range.err.find("device index 57 is out of range"), std::string::npos) << range.err;
    EXPECT_NE(range.err.find("\n  0: "), std::string::npos) << range.err;  // the devices there are
    EXPECT_FALSE(fs::exists(dir_ / "x.exr"));

    for (const char* bad : {"--devices 0,,1", "--devices gpu", "--devices 0 --device 0",
                            "--deterministic", "--devices 0 --chunk-spp 4"}) {
        const CliRun r = Aperture(std::string("render tiny.txt ") + bad);
        EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    }
}

}  // namespace
