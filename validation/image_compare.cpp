#include "validation/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "tracer/io/exr_io.h"
#include "tracer/io/png_io.h"
#include "validation/statistics.h"

namespace aperture::validation {

Estimate ReadEstimate(const std::string& path) {
    ExrImage exr = ReadExr(path);
    Estimate e{.mean = std::move(exr.radiance), .varianceOfMean = std::move(exr.variance)};
    for (const auto& [key, value] : exr.metadata)
        if (key == "aperture:spp")
            e.samplesPerPixel = std::atof(value.c_str());
    return e;
}

Estimate Scaled(Estimate e, double s) {
    for (float& v : e.mean.rgb)
        v = float(v * s);
    if (e.varianceOfMean)
        for (float& v : e.varianceOfMean->rgb)
            v = float(v * s * s);
    return e;
}

namespace {

double Variance(const Estimate& e, size_t i) {
    return e.varianceOfMean ? double(e.varianceOfMean->rgb[i]) : 0.0;
}

// Welch-Satterthwaite degrees of freedom; an exact side or unknown n contributes no term.
double WelchDof(double va, double na, double vb, double nb) {
    double denom = 0.0;
    if (va > 0.0 && na > 1.0)
        denom += va * va / (na - 1.0);
    if (vb > 0.0 && nb > 1.0)
        denom += vb * vb / (nb - 1.0);
    if ((va > 0.0 && na <= 1.0) || (vb > 0.0 && nb <= 1.0) || denom <= 0.0)
        return std::numeric_limits<double>::infinity();
    return (va + vb) * (va + vb) / denom;
}

// Inferno-like ramp: black, purple, orange, pale yellow.
void HeatColour(double t, float* rgb) {
    static const float kStops[5][3] = {{0.0f, 0.0f, 0.02f},
                                       {0.34f, 0.06f, 0.43f},
                                       {0.73f, 0.21f, 0.33f},
                                       {0.98f, 0.55f, 0.04f},
                                       {0.99f, 1.0f, 0.64f}};
    t = std::clamp(t, 0.0, 1.0) * 4.0;
    const int k = std::min(3, int(t));
    const float f = float(t - k);
    for (int c = 0; c < 3; ++c)
        rgb[c] = kStops[k][c] + f * (kStops[k + 1][c] - kStops[k][c]);
}

// The PNG writer applies the sRGB curve; store linear values that encode to the ramp.
float SrgbToLinear(float s) {
    return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

PixelTestResult PixelTest(const Estimate& a, const Estimate& b, const PixelTestOptions& o) {
    if (a.mean.width != b.mean.width || a.mean.height != b.mean.height || !a.mean.Consistent() ||
        !b.mean.Consistent()) {
        throw std::invalid_argument("PixelTest: images differ in size");
    }
    for (const Estimate* e : {&a, &b}) {
        if (e->varianceOfMean && e->varianceOfMean->rgb.size() != e->mean.rgb.size())
            throw std::invalid_argument("PixelTest: variance layer differs in size");
    }
    PixelTestResult r;
    r.tested = a.mean.rgb.size();
    r.pValues = MakeImageRGB(a.mean.width, a.mean.height);
    r.zScores = MakeImageRGB(a.mean.width, a.mean.height);
    r.sidakAlpha = SidakAlpha(o.alpha, double(r.tested));
    r.requiredFraction = o.passFraction;
    double sumVar[3] = {0, 0, 0};
    for (size_t i = 0; i < r.tested; ++i) {
        const double ma = a.mean.rgb[i], mb = b.mean.rgb[i];
        const double va = Variance(a, i), vb = Variance(b, i);
        const double floor = o.relativeFloor * std::max({std::abs(ma), std::abs(mb), 1e-3});
        const double sigma = std::sqrt(va + vb + floor * floor);
        const double t = (ma - mb) / sigma;
        double p = 0.0;
        if (std::isfinite(t))
            p = StudentTwoSidedP(t, WelchDof(va, a.samplesPerPixel, vb, b.samplesPerPixel));
        r.pValues.rgb[i] = float(p);
        r.zScores.rgb[i] = std::isfinite(t) ? float(t) : 1e30f;
        if (p > r.sidakAlpha)
            ++r.passing;
        const int c = int(i % 3);
        r.meanA[c] += ma;
        r.meanB[c] += mb;
        sumVar[c] += va + vb;
    }
    const double perChannel = double(r.tested / 3);
    bool meansOk = true;
    for (int c = 0; c < 3; ++c) {
        r.meanA[c] /= perChannel;
        r.meanB[c] /= perChannel;
        // Pixels are independent, so the variance of the image mean is the sum over pixels.
        const double se = std::sqrt(sumVar[c]) / perChannel;
        const double floor =
            o.relativeFloor * std::max({std::abs(r.meanA[c]), std::abs(r.meanB[c]), 1e-3});
        r.meanZ[c] = (r.meanA[c] - r.meanB[c]) / std::sqrt(se * se + floor * floor);
        if (!(std::abs(r.meanZ[c]) < o.meanZLimit))
            meansOk = false;
    }
    r.passingFraction = r.tested ? double(r.passing) / double(r.tested) : 0.0;
    r.passed = r.tested > 0 && r.passingFraction >= o.passFraction && meansOk;
    return r;
}

std::string WriteComparisonImages(const std::string& dir, const std::string& name,
                                  const Estimate& a, const Estimate& b, const PixelTestResult& r) {
    std::filesystem::create_directories(dir);
    const std::string base = (std::filesystem::path(dir) / name).string();
    WriteExr(base + "_pvalue.exr", r.pValues, nullptr,
             {{"aperture:content", "two-sided p-value per pixel-channel"}});
    ImageRGB heat = MakeImageRGB(r.zScores.width, r.zScores.height);
    ImageRGB fail = MakeImageRGB(r.zScores.width, r.zScores.height);
    for (int y = 0; y < heat.height; ++y) {
        for (int x = 0; x < heat.width; ++x) {
            const float* z = r.zScores.Pixel(x, y);
            const float* p = r.pValues.Pixel(x, y);
            const double zMax = std::max({std::abs(z[0]), std::abs(z[1]), std::abs(z[2])});
            float* h = heat.Pixel(x, y);
            HeatColour(zMax / 8.0, h);
            for (int c = 0; c < 3; ++c) {
                h[c] = SrgbToLinear(h[c]);
                fail.Pixel(x, y)[c] = p[c] > r.sidakAlpha ? 0.0f : 1.0f;
            }
        }
    }
    WritePng(base + "_error.png", heat);
    WritePng(base + "_fail.png", fail);
    WriteExr(base + "_a.exr", a.mean, a.varianceOfMean ? &*a.varianceOfMean : nullptr, {});
    WriteExr(base + "_b.exr", b.mean, b.varianceOfMean ? &*b.varianceOfMean : nullptr, {});
    return base + "_{pvalue.exr,error.png,fail.png,a.exr,b.exr}";
}

std::string Describe(const PixelTestResult& r) {
    char buf[512];
    std::snprintf(
        buf, sizeof(buf),
        "per-pixel Welch test: %zu of %zu pixel-channels pass (%.4f%%, need >= %.2f%%) at "
        "Sidak alpha %.3g\nimage means A = (%.6g, %.6g, %.6g), B = (%.6g, %.6g, %.6g), "
        "z = (%.2f, %.2f, %.2f)\nresult: %s\n",
        r.passing, r.tested, 100.0 * r.passingFraction, 100.0 * r.requiredFraction, r.sidakAlpha,
        r.meanA[0], r.meanA[1], r.meanA[2], r.meanB[0], r.meanB[1], r.meanB[2], r.meanZ[0],
        r.meanZ[1], r.meanZ[2], r.passed ? "PASS" : "FAIL");
    return buf;
}

}  // namespace aperture::validation
