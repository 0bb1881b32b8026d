// Statistical comparison of two renders that carry per-pixel variances of their means
// (Mitsuba 3's render-regression test, with Welch's t instead of a z-test against the
// reference's variance alone, so both sides may be Monte Carlo estimates), plus an
// image-mean test per channel that catches a small uniform bias the per-pixel test misses.
#pragma once

#include <optional>
#include <string>

#include "tracer/io/image.h"

namespace aperture::validation {

/// One side of a comparison: a mean image and, unless it is exact (analytic), the variance
/// of each pixel's mean and the samples per pixel behind it (0 = unknown: normal tails).
struct Estimate {
    ImageRGB mean;
    std::optional<ImageRGB> varianceOfMean;  // absent = exact
    double samplesPerPixel = 0.0;
};

struct PixelTestOptions {
    double alpha = 0.01;           // family-wise level, Sidak-corrected over pixel-channels
    double passFraction = 0.9975;  // Mitsuba's acceptance rule
    double meanZLimit = 4.0;       // |image-mean z| per channel must stay below this
    // Standard-deviation floor, relative to the pixel value, for pixels whose estimate has
    // no variance (a mirror in a furnace): float sums of n equal values round at ~1e-6.
    double relativeFloor = 1e-5;
};

struct PixelTestResult {
    size_t tested = 0;  // pixel-channels
    size_t passing = 0;
    double passingFraction = 0.0;
    double sidakAlpha = 0.0;  // per pixel-channel significance
    double requiredFraction = 0.0;
    double meanZ[3] = {0, 0, 0};  // image-mean z per channel
    double meanA[3] = {0, 0, 0}, meanB[3] = {0, 0, 0};
    bool passed = false;
    ImageRGB pValues;  // per pixel-channel two-sided p-value
    ImageRGB zScores;  // signed (a - b) / sigma
};

/// Throws std::invalid_argument when the images differ in size.
/// An EXR as an estimate: its RGB, its variance layer (absent: none) and its `aperture:spp`
/// (Welch's degrees of freedom; 0 when absent). Throws as ReadExr does.
Estimate ReadEstimate(const std::string& path);

/// e times s: the mean by s, the variance of the mean by s^2 (an image biased by a known
/// factor, the comparisons' proof of power).
Estimate Scaled(Estimate e, double s);

PixelTestResult PixelTest(const Estimate& a, const Estimate& b,
                          const PixelTestOptions& options = {});

/// Writes <dir>/<name>_pvalue.exr (p-values), <dir>/<name>_error.png (|z| heat map, black
/// 0 to white >= 8 through an inferno-like ramp), <dir>/<name>_fail.png (failing pixel-channels
/// set to 1) and <dir>/<name>_a.exr, <dir>/<name>_b.exr. Creates dir. Returns the paths.
std::string WriteComparisonImages(const std::string& dir, const std::string& name,
                                  const Estimate& a, const Estimate& b,
                                  const PixelTestResult& result);

/// A short human-readable summary of the result (one line per aspect).
std::string Describe(const PixelTestResult& result);

}  // namespace aperture::validation
