// Aperture against the stored references of independent renderers (manifest.txt, written by
// python -m aperture_tools.references.regenerate): each scene is rendered by the `aperture`
// binary and compared per pixel with the project's Welch test (the reference's variance layer
// is its own noise, the render's is Aperture's), plus the image-mean z-test. Each comparison
// also proves its power: the same render scaled by 1.02 must fail.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "tracer/io/exr_io.h"
#include "tracer/util/test_folder.h"
#include "validation/image_compare.h"

namespace aperture::validation {
namespace {

namespace fs = std::filesystem;

const fs::path kHere = fs::path(APERTURE_SOURCE_DIR) / "validation" / "references";

struct Reference {
    std::string name, scene, res;
    int maxDepth = 8, spp = 512;
};

// gtest prints parameters in test names and failures; the name says which.
void PrintTo(const Reference& r, std::ostream* os) {
    *os << r.name;
}

std::string Trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<Reference> ReadManifest() {
    std::vector<Reference> refs;
    std::ifstream in(kHere / "manifest.txt");
    for (std::string line; std::getline(in, line);) {
        if (Trim(line).empty() || line[0] == '#')
            continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string field; std::getline(ss, field, '|');)
            f.push_back(Trim(field));
        if (f.size() < 5)
            continue;
        refs.push_back({f[0], f[1], f[2], std::stoi(f[3]), std::stoi(f[4])});
    }
    return refs;
}

Estimate Load(const fs::path& path) {
    ExrImage exr = ReadExr(path.string());
    Estimate e{.mean = std::move(exr.radiance), .varianceOfMean = std::move(exr.variance)};
    for (const auto& [key, value] : exr.metadata)
        if (key == "aperture:spp")
            e.samplesPerPixel = std::atof(value.c_str());
    return e;
}

class StoredReference : public ::testing::TestWithParam<Reference> {};

TEST_P(StoredReference, AgreesPerPixelAndFailsWhenScaledBy1p02) {
    const Reference& r = GetParam();
    const fs::path dir = testing::FreshTestFolder("aperture-stored-ref-");  // ends in r.name
    const fs::path out = dir / "aperture.exr";
    const std::string cmd = std::string("'") + APERTURE_BINARY + "' render '" +
                            (fs::path(APERTURE_SOURCE_DIR) / r.scene).string() + "' --res " +
                            r.res + " --spp " + std::to_string(r.spp) + " --max-depth " +
                            std::to_string(r.maxDepth) + " --seed 7 -o '" + out.string() +
                            "' --quiet";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const Estimate reference = Load(kHere / (r.name + ".exr"));
    ASSERT_TRUE(reference.varianceOfMean) << "the stored reference must carry its variance";
    const Estimate render = Load(out);
    const PixelTestResult result = PixelTest(render, reference);
    EXPECT_TRUE(result.passed) << r.name << "\n" << Describe(result);

    Estimate scaled = render;
    for (auto& v : scaled.mean.rgb)
        v *= 1.02f;
    for (auto& v : scaled.varianceOfMean->rgb)
        v *= 1.02f * 1.02f;
    const PixelTestResult biased = PixelTest(scaled, reference);
    EXPECT_FALSE(biased.passed) << r.name << ": a 2% brighter image passes\n" << Describe(biased);
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Manifest, StoredReference, ::testing::ValuesIn(ReadManifest()),
                         [](const ::testing::TestParamInfo<Reference>& info) {
                             return info.param.name;
                         });

TEST(StoredReferences, ManifestListsFilesThatExist) {
    const std::vector<Reference> refs = ReadManifest();
    EXPECT_GE(refs.size(), 8u);
    for (const Reference& r : refs) {
        EXPECT_TRUE(fs::exists(kHere / (r.name + ".exr"))) << r.name;
        EXPECT_TRUE(fs::exists(fs::path(APERTURE_SOURCE_DIR) / r.scene)) << r.scene;
    }
}

}  // namespace
}  // namespace aperture::validation
