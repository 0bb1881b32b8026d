// Aperture against the stored references of independent renderers (manifest.txt, written by
// python -m aperture_tools.references.regenerate): each scene is rendered by the `aperture`
// binary and compared per pixel with the project's Welch test (the reference's variance layer
// is its own noise, the render's is Aperture's), plus the image-mean z-test. Each comparison
// also proves its power: the same render scaled by 1.02 must fail.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "tracer/util/test_folder.h"
#include "validation/image_compare.h"
#include "validation/references/reference_table.h"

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

std::vector<Reference> ReadManifest() {
    std::vector<Reference> refs;
    for (const auto& f : ReadReferenceTable(kHere / "manifest.txt"))
        if (f.size() >= 5)
            refs.push_back({f[0], f[1], f[2], std::stoi(f[3]), std::stoi(f[4])});
    return refs;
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
    const Estimate reference = ReadEstimate((kHere / (r.name + ".exr")).string());
    ASSERT_TRUE(reference.varianceOfMean) << "the stored reference must carry its variance";
    const Estimate render = ReadEstimate(out.string());
    const PixelTestResult result = PixelTest(render, reference);
    EXPECT_TRUE(result.passed) << r.name << "\n" << Describe(result);

    const PixelTestResult biased = PixelTest(Scaled(render, 1.02), reference);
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
