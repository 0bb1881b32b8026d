// aperture-compare A.exr B.exr [--alpha 0.01] [--out-dir DIR] [--assume-exact]: error metrics
// of A against B and the per-pixel Welch test (both renders carry variance layers). A file
// without one is exact only when it says so (attribute reference:exact = 1, or --assume-exact):
// otherwise it is an estimate of unknown error (a --sampler sobol or stratified render, POV-Ray,
// one Mitsuba run) and the test is n/a, not a FAIL its noise would make. Exit status 0 when the
// test passes, 1 when it fails, 2 on bad usage or unreadable input, 3 when it is n/a. On failure
// the p-value map and error heat map go to DIR (default ./compare_output).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "tracer/io/exr_io.h"
#include "validation/image_compare.h"
#include "validation/image_metrics.h"

namespace {

using namespace aperture;
using namespace aperture::validation;

constexpr int kNotApplicable = 3;

int Usage() {
    std::fprintf(stderr,
                 "usage: aperture-compare A.exr B.exr [--alpha A] [--out-dir DIR] "
                 "[--assume-exact]\n");
    return 2;
}

struct Loaded {
    Estimate estimate;
    std::string noVariance;  // why the per-pixel test cannot use it; empty when it can
};

Loaded Load(const std::string& path, bool assumeExact) {
    ExrImage exr = ReadExr(path);
    Loaded l;
    Estimate& e = l.estimate;
    e.mean = std::move(exr.radiance);
    e.varianceOfMean = std::move(exr.variance);
    std::string varianceNote, sampler = "?";
    bool exact = assumeExact;
    for (const auto& [key, value] : exr.metadata) {
        // The renderer records its sample count; Welch's degrees of freedom need it.
        if (key == "aperture:spp")
            e.samplesPerPixel = std::atof(value.c_str());
        else if (key == "aperture:variance")
            varianceNote = value;
        else if (key == "aperture:sampler")
            sampler = value;
        else if (key == "reference:exact")
            exact = exact || value == "1" || value == "true";
    }
    if (!e.varianceOfMean && !exact) {
        l.noVariance = varianceNote.rfind("omitted", 0) == 0
                           ? path + " has no variance layer (" + sampler +
                                 " sampler): render independent replicas (--seed) and compare "
                                 "their mean (aperture experiment compare A1.exr A2.exr ... B.exr)"
                           : path +
                                 " has no variance layer and does not say it is exact "
                                 "(reference:exact = 1; or --assume-exact): its error is "
                                 "unknown (POV-Ray, one Mitsuba run without replicas)";
    }
    return l;
}

}  // namespace

int main(int argc, char** argv) {
    std::string paths[2];
    int pathCount = 0;
    PixelTestOptions options;
    std::string outDir = "compare_output";
    bool assumeExact = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--alpha" && i + 1 < argc) {
            char* end = nullptr;
            options.alpha = std::strtod(argv[++i], &end);
            if (*end != '\0' || !(options.alpha > 0.0 && options.alpha < 1.0))
                return Usage();
        } else if (arg == "--assume-exact") {
            assumeExact = true;
        } else if (arg == "--out-dir" && i + 1 < argc) {
            outDir = argv[++i];
        } else if (arg == "-h" || arg == "--help") {
            Usage();
            return 0;
        } else if (!arg.empty() && arg[0] != '-' && pathCount < 2) {
            paths[pathCount++] = arg;
        } else {
            return Usage();
        }
    }
    if (pathCount != 2)
        return Usage();
    try {
        const Loaded la = Load(paths[0], assumeExact), lb = Load(paths[1], assumeExact);
        const Estimate &a = la.estimate, &b = lb.estimate;
        if (a.mean.width != b.mean.width || a.mean.height != b.mean.height) {
            std::fprintf(stderr, "aperture-compare: %s is %dx%d but %s is %dx%d\n",
                         paths[0].c_str(), a.mean.width, a.mean.height, paths[1].c_str(),
                         b.mean.width, b.mean.height);
            return 2;
        }
        const ImageMetrics m = ComputeMetrics(a.mean, b.mean);
        std::printf(
            "MSE %.6g\nRMSE %.6g\nrelMSE(eps=%.2g) %.6g\nSMAPE(eps=%.2g) %.6g\nMAPE(eps=%.2g) "
            "%.6g\n",
            m.mse, m.rmse, kRelMseEpsilon, m.relMse, kPercentageEpsilon, m.smape,
            kPercentageEpsilon, m.mape);
        if (m.nonFinite > 0)
            std::printf("non-finite pixel-channels: %zu (excluded)\n", m.nonFinite);
        for (const std::string* why : {&la.noVariance, &lb.noVariance}) {
            if (!why->empty()) {
                std::printf("per-pixel Welch test: n/a: %s\nresult: n/a\n", why->c_str());
                return kNotApplicable;
            }
        }
        const PixelTestResult r = PixelTest(a, b, options);
        std::fputs(Describe(r).c_str(), stdout);
        if (!r.passed) {
            const std::string name = std::filesystem::path(paths[0]).stem().string() + "_vs_" +
                                     std::filesystem::path(paths[1]).stem().string();
            std::printf("wrote %s\n", WriteComparisonImages(outDir, name, a, b, r).c_str());
            return 1;
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aperture-compare: %s\n", e.what());
        return 2;
    }
}
