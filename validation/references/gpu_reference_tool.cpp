// aperture-gpu-reference: the image side of validation/gpu_references.sh, which makes the GPU
// references (validation/references/gpu/) and checks fresh GPU renders against them.
//
//   aperture-gpu-reference stack --block K --out OUT.exr [--meta KEY=VALUE]... REPLICA.exr...
//   aperture-gpu-reference block --block K --out OUT.exr IN.exr
//   aperture-gpu-reference compare A.exr B.exr [--scales 1.002,1.005] [--label NAME]
//
// Why super-sampled renders: the megakernel runs one thread per pixel, so a 32x32 image keeps
// 1024 threads on a GPU that holds 270k, and each pixel's float32 film sum would take all of
// its 1M samples in sequence. A render at K times the resolution, averaged over K x K blocks,
// is the same estimator (the camera maps film positions linearly, so a uniform point in one of
// K^2 equal sub-pixels chosen equally often is a uniform point of the pixel, stratified) with
// K^2 times the threads and K^2 fewer samples in each float sum.
//
// stack: each replica (an independent seed) block-averaged in double; OUT holds their mean
// and the variance of that mean from their spread, sum (x_i - m)^2 / (R (R - 1)), with
// aperture:spp = reference:runs = R, as the stored Mitsuba references do (Welch's degrees of
// freedom then count replicas). It prints how that spread compares with the replicas' own
// variance layers (their ratio should be near 1).
// block: one render block-averaged, with the variance of the mean from its own variance layer
// (sum of the sub-pixels' variances / K^4) and aperture:spp = its spp x K^2.
// compare: the project's test (validation/image_compare.h: per-pixel Welch at >= 99.75% and
// image-mean |z| < 4) of A against B, then of A scaled by each of --scales (mean by s,
// variance by s^2); one line each. Exit 0 when the unscaled comparison passes, 1 when it
// fails, 2 on bad usage or input.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "tracer/io/exr_io.h"
#include "validation/image_compare.h"

namespace aperture::validation {
namespace {

// The mean of each K x K block, in double (sums of K^2 values).
std::vector<double> BlockMean(const ImageRGB& image, int k, int width, int height) {
    std::vector<double> out(size_t(width) * size_t(height) * 3, 0.0);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c)
                out[(size_t(y / k) * width + x / k) * 3 + c] += image.Pixel(x, y)[c];
    for (double& v : out)
        v /= double(k) * double(k);
    return out;
}

ImageRGB ToImage(const std::vector<double>& v, int width, int height) {
    ImageRGB image = MakeImageRGB(width, height);
    for (size_t i = 0; i < v.size(); ++i)
        image.rgb[i] = float(v[i]);
    return image;
}

void CheckSize(const ImageRGB& image, int k, const std::string& path) {
    if (k < 1 || image.width % k != 0 || image.height % k != 0)
        throw std::runtime_error(path + ": " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height) + " is not a multiple of --block " +
                                 std::to_string(k));
}

int Stack(int k, const std::string& out, const ExrMetadata& extra,
          const std::vector<std::string>& inputs) {
    if (inputs.size() < 2)
        throw std::runtime_error("stack needs at least 2 replicas (their spread is the variance)");
    int w = 0, h = 0;
    double sppEach = 0.0;
    std::vector<std::vector<double>> means;
    std::vector<double> ownVariance;  // the replicas' own variance layers, block-summed
    for (const std::string& path : inputs) {
        const Estimate l = ReadEstimate(path);
        CheckSize(l.mean, k, path);
        if (means.empty()) {
            w = l.mean.width / k, h = l.mean.height / k, sppEach = l.samplesPerPixel;
            ownVariance.assign(size_t(w) * h * 3, 0.0);
        } else if (l.mean.width != w * k || l.mean.height != h * k ||
                   l.samplesPerPixel != sppEach) {
            throw std::runtime_error(path + ": another size or spp than the first replica");
        }
        means.push_back(BlockMean(l.mean, k, w, h));
        if (l.varianceOfMean) {
            // Var(block mean) = sum of the sub-pixel variances / K^4 = BlockMean / K^2.
            const std::vector<double> v = BlockMean(*l.varianceOfMean, k, w, h);
            for (size_t i = 0; i < v.size(); ++i)
                ownVariance[i] += v[i] / (double(k) * k);
        }
    }
    const double r = double(means.size());
    std::vector<double> mean(means[0].size(), 0.0), var(mean.size(), 0.0);
    for (const auto& m : means)
        for (size_t i = 0; i < m.size(); ++i)
            mean[i] += m[i] / r;
    for (const auto& m : means)
        for (size_t i = 0; i < m.size(); ++i)
            var[i] += (m[i] - mean[i]) * (m[i] - mean[i]) / (r * (r - 1.0));
    // Spread against the renders' own estimate, over pixel-channels that have variance: the
    // two must agree (ratio ~1) if the replicas are independent and the layers right.
    double spreadSum = 0.0, ownSum = 0.0;
    for (size_t i = 0; i < var.size(); ++i) {
        if (!std::isfinite(ownVariance[i]))
            continue;  // a replica of 1 spp has no variance of its own (+inf)
        spreadSum += var[i];
        ownSum += ownVariance[i] / (r * r);  // variance of the mean of R replicas
    }
    const double totalSpp = sppEach * double(k) * k * r;
    ExrMetadata meta = {{"aperture:spp", std::to_string(int64_t(r))},
                        {"reference:runs", std::to_string(int64_t(r))},
                        {"reference:spp_per_pixel", std::to_string(int64_t(totalSpp))},
                        {"reference:supersampling", std::to_string(k)}};
    meta.insert(meta.end(), extra.begin(), extra.end());
    const ImageRGB varImage = ToImage(var, w, h);
    WriteExr(out, ToImage(mean, w, h), &varImage, meta);
    std::printf(
        "%s: %dx%d, %d replicas x %.0f spp x %d^2 sub-pixels = %.0f spp per pixel; "
        "replica spread / own variance = %.4f\n",
        out.c_str(), w, h, int(r), sppEach, k, totalSpp, ownSum > 0.0 ? spreadSum / ownSum : 0.0);
    return 0;
}

int Block(int k, const std::string& out, const std::string& in) {
    const Estimate l = ReadEstimate(in);
    CheckSize(l.mean, k, in);
    if (!l.varianceOfMean)
        throw std::runtime_error(in + " has no variance layer");
    const int w = l.mean.width / k, h = l.mean.height / k;
    std::vector<double> var = BlockMean(*l.varianceOfMean, k, w, h);
    for (double& v : var)
        v /= double(k) * k;
    const ImageRGB varImage = ToImage(var, w, h);
    ExrMetadata meta = {{"aperture:spp", std::to_string(int64_t(l.samplesPerPixel * k * k))},
                        {"reference:supersampling", std::to_string(k)}};
    WriteExr(out, ToImage(BlockMean(l.mean, k, w, h), w, h), &varImage, meta);
    return 0;
}

// The relative image-mean difference the z-test resolves at |z| = 4, per channel: its
// standard error with PixelTest's floor (relativeFloor of the mean, for noiseless images).
double Resolved(const PixelTestResult& r, const Estimate& a, const Estimate& b, int c) {
    double sum = 0.0;
    for (size_t i = size_t(c); i < a.mean.rgb.size(); i += 3)
        sum += (a.varianceOfMean ? a.varianceOfMean->rgb[i] : 0.0) +
               (b.varianceOfMean ? b.varianceOfMean->rgb[i] : 0.0);
    const double n = double(a.mean.rgb.size() / 3), m = std::abs(r.meanB[c]);
    const double se = std::sqrt(sum) / n, floor = PixelTestOptions{}.relativeFloor * m;
    return m > 0.0 ? PixelTestOptions{}.meanZLimit * std::sqrt(se * se + floor * floor) / m : 0.0;
}

int Compare(const std::string& pathA, const std::string& pathB, const std::vector<double>& scales,
            const std::string& label) {
    const Estimate a = ReadEstimate(pathA), b = ReadEstimate(pathB);
    const PixelTestResult r = PixelTest(a, b);
    const double res = std::max({Resolved(r, a, b, 0), Resolved(r, a, b, 1), Resolved(r, a, b, 2)});
    std::printf("%s | %.4f%% (%zu of %zu) | %.2f, %.2f, %.2f | resolves %.2e | %s", label.c_str(),
                100.0 * r.passingFraction, r.passing, r.tested, r.meanZ[0], r.meanZ[1], r.meanZ[2],
                res, r.passed ? "PASS" : "FAIL");
    for (double s : scales) {
        const PixelTestResult q = PixelTest(Scaled(a, s), b);
        std::printf(" | x%g: %s (z %.1f, %.1f, %.1f)", s, q.passed ? "passes" : "fails", q.meanZ[0],
                    q.meanZ[1], q.meanZ[2]);
    }
    std::printf("\n");
    return r.passed ? 0 : 1;
}

int Usage() {
    std::fprintf(stderr,
                 "usage: aperture-gpu-reference stack --block K --out OUT.exr [--meta K=V]... "
                 "REPLICA.exr...\n"
                 "       aperture-gpu-reference block --block K --out OUT.exr IN.exr\n"
                 "       aperture-gpu-reference compare A.exr B.exr [--scales S1,S2] "
                 "[--label NAME]\n");
    return 2;
}

int Main(int argc, char** argv) {
    if (argc < 2)
        return Usage();
    const std::string mode = argv[1];
    int k = 1;
    std::string out, label = "compare";
    ExrMetadata meta;
    std::vector<double> scales;
    std::vector<std::string> files;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--block" && hasValue) {
            k = std::atoi(argv[++i]);
        } else if (a == "--out" && hasValue) {
            out = argv[++i];
        } else if (a == "--label" && hasValue) {
            label = argv[++i];
        } else if (a == "--meta" && hasValue) {
            const std::string kv = argv[++i];
            const size_t eq = kv.find('=');
            if (eq == std::string::npos)
                return Usage();
            meta.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
        } else if (a == "--scales" && hasValue) {
            for (std::string s = argv[++i]; !s.empty();) {
                const size_t comma = s.find(',');
                scales.push_back(std::atof(s.substr(0, comma).c_str()));
                s = comma == std::string::npos ? "" : s.substr(comma + 1);
            }
        } else if (a.rfind("--", 0) == 0) {
            return Usage();
        } else {
            files.push_back(a);
        }
    }
    if (mode == "stack" && !out.empty())
        return Stack(k, out, meta, files);
    if (mode == "block" && !out.empty() && files.size() == 1)
        return Block(k, out, files[0]);
    if (mode == "compare" && files.size() == 2)
        return Compare(files[0], files[1], scales, label);
    return Usage();
}

}  // namespace
}  // namespace aperture::validation

int main(int argc, char** argv) {
    try {
        return aperture::validation::Main(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aperture-gpu-reference: %s\n", e.what());
        return 2;
    }
}
