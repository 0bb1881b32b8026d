// GPU tests of the media inside dielectrics against closed forms and an independent CPU walk.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tracer/io/exr_io.h"
#include "tracer/render/film.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::ObjectBlock;

// A MATERIAL block for glass with a medium.
std::string MediumMaterial(int id, float ior, const std::string& absorb, float scatter,
                           float sigmaS) {
    return "MATERIAL " + std::to_string(id) +
           "\nRGB 0 0 0\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 1\nREFRIOR " + std::to_string(ior) +
           "\nSCATTER " + std::to_string(scatter) + "\nABSCOEFF " + absorb + "\nRSCTCOEFF " +
           std::to_string(sigmaS) + "\nEMITTANCE 0\n\n";
}

const std::string kLight =
    "MATERIAL 0\nRGB 1 1 1\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\nSCATTER 0\n"
    "ABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 1\n\n";

// Mean of each channel over the image and its standard error.
void ChannelMeans(const FilmSums& film, glm::dvec3* mean, glm::dvec3* se) {
    const ImageRGB m = FilmMean(film), v = FilmVarianceOfMean(film);
    const double n = double(film.width) * double(film.height);
    *mean = glm::dvec3(0.0);
    glm::dvec3 var(0.0);
    for (size_t i = 0; i < m.rgb.size(); ++i) {
        (*mean)[i % 3] += m.rgb[i] / n;
        var[i % 3] += v.rgb[i] / (n * n);
    }
    *se = glm::sqrt(var);
}

FilmSums Render(const std::string& text, int res, int64_t spp, uint32_t maxDepth) {
    const Scene scene = ParseSceneText(text, "medium.txt", ".");
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    RenderSettings s{.width = res, .height = res, .spp = spp, .seed = 11, .maxDepth = maxDepth};
    return tracer.Render(s, ComputeCameraBasis(scene.camera, 0, res, res), {}, nullptr, nullptr);
}

TEST(Medium, AbsorbingSlabAtNormalIncidenceMatchesTheSeriesOfInternalReflections) {
    // Camera -> slab of thickness d (IOR n, sigma_a per channel) -> emitter of radiance 1.
    // Along the axis: L = (1-R)^2 T / (1 - R^2 T^2), R = ((n-1)/(n+1))^2, T = exp(-sigma_a d).
    const float n = 1.5f, d = 0.5f;
    const glm::dvec3 sigmaA(0.2, 1.0, 3.0);
    const std::string text = kLight + MediumMaterial(1, n, "0.2 1 3", 0, 0) +
                             CameraBlock(8, 0.2f, "0 0 10", "0 0 -1") +
                             ObjectBlock(0, "cube", 0, "0 0 -20", "0 0 0", "200 200 1") +
                             ObjectBlock(1, "cube", 1, "0 0 0", "0 0 0", "50 50 0.5");
    glm::dvec3 mean, se;
    ChannelMeans(Render(text, 8, 4096, 32), &mean, &se);
    const double r = std::pow((n - 1.0) / (n + 1.0), 2.0);
    for (int c = 0; c < 3; ++c) {
        const double t = std::exp(-sigmaA[c] * d);
        const double expected = (1 - r) * (1 - r) * t / (1 - r * r * t * t);
        EXPECT_NEAR(mean[c], expected, 4.0 * se[c] + 1e-3) << "channel " << c;
    }
}

TEST(Medium, ScatteringWithoutAbsorptionConservesEnergyInAFurnace) {
    // A scattering glass sphere inside a uniform emitter: every path leaves eventually, so the
    // sphere is exactly as bright as the emitter (up to paths cut at the depth limit).
    const std::string text = kLight + MediumMaterial(1, 1.5f, "0 0 0", 1, 1.0f) +
                             CameraBlock(8, 5.0f, "0 0 3", "0 0 -1") +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "20 20 20") +
                             ObjectBlock(1, "sphere", 1, "0 0 0", "0 0 0", "2 2 2");
    glm::dvec3 mean, se;
    ChannelMeans(Render(text, 8, 512, 64), &mean, &se);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(mean[c], 1.0, 4.0 * se[c] + 2e-3) << "channel " << c;
}

// Independent estimate: the 1D random walk of a ray entering a slab of thickness d at normal
// incidence, index-matched (IOR 1), isotropic scattering; the expected exp(-sigma_a * length).
double SlabEscapeCpu(double d, double sigmaA, double sigmaS, int walks) {
    std::mt19937_64 gen(1234);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const double sigmaT = sigmaA + sigmaS;
    double sum = 0.0;
    for (int i = 0; i < walks; ++i) {
        double z = 0.0, mu = 1.0, weight = 1.0;
        for (;;) {
            const double s = -std::log(1.0 - uni(gen)) / sigmaT;
            const double zNext = z + s * mu;
            if (zNext < 0.0 || zNext > d)
                break;  // leaves the slab and sees the emitter
            z = zNext;
            weight *= sigmaS / sigmaT;  // survives the collision
            mu = 2.0 * uni(gen) - 1.0;
        }
        sum += weight;
    }
    return sum / walks;
}

TEST(Medium, ThickSlabAgreesWithAnIndependentRandomWalk) {
    // Camera in a uniform emitter facing a wide index-matched scattering slab: the pixel is the
    // probability that the light survives its walk through the slab, per channel.
    const double d = 1.0, sigmaS = 2.0;
    const glm::dvec3 sigmaA(0.1, 0.5, 1.5);
    const std::string text = kLight + MediumMaterial(1, 1.0f, "0.1 0.5 1.5", 1, float(sigmaS)) +
                             CameraBlock(8, 1.0f, "0 0 5", "0 0 -1") +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "400 400 400") +
                             ObjectBlock(1, "cube", 1, "0 0 0", "0 0 0", "150 150 1");
    glm::dvec3 mean, se;
    ChannelMeans(Render(text, 8, 2048, 64), &mean, &se);
    for (int c = 0; c < 3; ++c) {
        const double expected = SlabEscapeCpu(d, sigmaA[c], sigmaS, 400000);
        // The CPU estimate has its own error (about 1e-3 at 400k walks).
        EXPECT_NEAR(mean[c], expected, 4.0 * se[c] + 3e-3) << "channel " << c;
    }
}

}  // namespace
}  // namespace aperture

namespace aperture {
namespace {

TEST(Medium, Pr13SubsurfaceSceneAgreesWithMitsuba) {
    // Zhen Gou's SSS scene (pr13): MATERIAL 4 is REFL 1 REFR 1 (scaled to 0.5 each) with
    // SCATTER 1, RSCTCOEFF 2 inside glass of index 2.2. Its image mean per channel must match
    // Mitsuba 3's (validation/references/pr13_sss.exr: 16 runs x 512 spp, stored with the
    // variance of its mean; aperture_tools.references.regenerate) within 4 combined standard
    // errors, and a 4% brighter or darker image must not.
    const Scene scene = LoadScene(APERTURE_SOURCE_DIR "/scenes/upstream/pr13-sampleSceneSSS.txt");
    ASSERT_GT(scene.materials[4].scatter, 0.0f);
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    RenderStats stats;
    RenderSettings s{.width = 16, .height = 16, .spp = 4096, .seed = 3, .maxDepth = 16};
    const FilmSums film =
        tracer.Render(s, ComputeCameraBasis(scene.camera, 0, 16, 16), {}, nullptr, &stats);
    EXPECT_EQ(stats.nonFiniteSamples, 0u);
    const ExrImage reference = ReadExr(APERTURE_SOURCE_DIR "/validation/references/pr13_sss.exr");
    ASSERT_TRUE(reference.variance);
    const ImageRGB mean = FilmMean(film), var = FilmVarianceOfMean(film);
    ASSERT_EQ(mean.rgb.size(), reference.radiance.rgb.size());
    const double pixels = double(mean.rgb.size() / 3);
    for (int c = 0; c < 3; ++c) {
        double a = 0.0, va = 0.0, b = 0.0, vb = 0.0;
        for (size_t i = size_t(c); i < mean.rgb.size(); i += 3) {
            a += mean.rgb[i], va += var.rgb[i];
            b += reference.radiance.rgb[i], vb += reference.variance->rgb[i];
        }
        a /= pixels, b /= pixels;
        const double sigma = std::sqrt(va + vb) / pixels;
        EXPECT_NEAR(a, b, 4.0 * sigma) << "channel " << c;
        // Power: the scattering scene's image mean resolves about 1% (4 sigma ~ 1.8%), so an
        // image 4% off in either direction must fail.
        for (const double scale : {1.04, 0.96})
            EXPECT_GT(std::abs(scale * a - b), 4.0 * sigma) << "channel " << c << " x " << scale;
    }
}

}  // namespace
}  // namespace aperture
