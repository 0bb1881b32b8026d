// The GPU references (gpu/NAME.exr, made by validation/gpu_references.sh make on an NVIDIA
// GPU at about a million samples per pixel) against the stored Mitsuba 3 reference of the
// same scene (NAME.exr): the project's per-pixel Welch test and image-mean z-test, whose
// tolerance is then Mitsuba's noise, since the GPU side's is hundreds of times smaller. This
// is what makes the GPU references trustworthy as the other side of gpu_references.sh check's
// tighter test. No rendering: two files per scene. Each case also proves its power: the same
// GPU reference scaled by 1.02 must fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "validation/image_compare.h"
#include "validation/references/reference_table.h"

namespace aperture::validation {
namespace {

namespace fs = std::filesystem;

const fs::path kHere = fs::path(APERTURE_SOURCE_DIR) / "validation" / "references";

struct GpuReference {
    std::string name, scene;
    long long spp = 0;
    int replicas = 0;
};

// gtest prints parameters in test names and failures; the name says which.
void PrintTo(const GpuReference& r, std::ostream* os) {
    *os << r.name;
}

// gpu/manifest.txt: name | scene | res | depth | spp per pixel | replicas | ...
std::vector<GpuReference> ReadGpuManifest() {
    std::vector<GpuReference> refs;
    for (const auto& f : ReadReferenceTable(kHere / "gpu" / "manifest.txt"))
        if (f.size() >= 6)
            refs.push_back({f[0], f[1], std::atoll(f[4].c_str()), std::atoi(f[5].c_str())});
    return refs;
}

class GpuAgainstMitsuba : public ::testing::TestWithParam<GpuReference> {};

TEST_P(GpuAgainstMitsuba, AgreesPerPixelAndFailsWhenScaledBy1p02) {
    const GpuReference& r = GetParam();
    const Estimate gpu = ReadEstimate((kHere / "gpu" / (r.name + ".exr")).string());
    const Estimate mitsuba = ReadEstimate((kHere / (r.name + ".exr")).string());
    ASSERT_TRUE(gpu.varianceOfMean) << "a GPU reference must carry its variance";
    ASSERT_TRUE(mitsuba.varianceOfMean);
    // Its degrees of freedom count replicas, as the Mitsuba references' count runs.
    EXPECT_EQ(gpu.samplesPerPixel, double(r.replicas)) << r.name;
    const PixelTestResult result = PixelTest(gpu, mitsuba);
    EXPECT_TRUE(result.passed) << r.name << "\n" << Describe(result);

    const PixelTestResult biased = PixelTest(Scaled(gpu, 1.02), mitsuba);
    EXPECT_FALSE(biased.passed) << r.name << ": a 2% brighter image passes\n" << Describe(biased);
}

INSTANTIATE_TEST_SUITE_P(Manifest, GpuAgainstMitsuba, ::testing::ValuesIn(ReadGpuManifest()),
                         [](const ::testing::TestParamInfo<GpuReference>& info) {
                             std::string n = info.param.name;
                             for (char& c : n)
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return n;
                         });

// Every Mitsuba reference of manifest.txt has a GPU reference of its scene, far past Mitsuba's
// 16 x 128 samples (else the tighter check would be no tighter), whose file exists. Not
// asserted: that the GPU side is the less noisy one. Per sample, Aperture's default estimator
// is noisier than Mitsuba's on some scenes (plane_sphere_light: a million samples leave about
// Mitsuba's 2048 samples' variance), so there both sides' noise sets the tolerance.
TEST(GpuReferences, CoverTheManifestAtGpuSampleCounts) {
    const std::vector<GpuReference> gpu = ReadGpuManifest();
    for (const auto& f : ReadReferenceTable(kHere / "manifest.txt")) {
        ASSERT_GE(f.size(), 2u);
        const auto it = std::find_if(gpu.begin(), gpu.end(),
                                     [&](const GpuReference& g) { return g.name == f[0]; });
        ASSERT_NE(it, gpu.end()) << f[0] << " has no GPU reference in gpu/manifest.txt";
        EXPECT_EQ(it->scene, f[1]) << f[0];
    }
    for (const GpuReference& r : gpu) {
        EXPECT_GE(r.spp, 65536) << r.name;
        EXPECT_GE(r.replicas, 4) << r.name;
        EXPECT_TRUE(fs::exists(kHere / "gpu" / (r.name + ".exr"))) << r.name;
    }
}

}  // namespace
}  // namespace aperture::validation
