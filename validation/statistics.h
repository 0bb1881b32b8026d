// Distribution functions and small hypothesis tests for the validation suite, in double
// precision on the host: the GPU only produces samples, the verdicts are computed here.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace aperture::validation {

/// Regularised lower incomplete gamma P(a, x) and its complement Q(a, x) = 1 - P(a, x)
/// (series below x < a + 1, Lentz continued fraction above, as in Numerical Recipes).
double RegularizedGammaP(double a, double x);
double RegularizedGammaQ(double a, double x);

/// Regularised incomplete beta I_x(a, b).
double RegularizedBeta(double a, double b, double x);

/// Upper tail of the chi-square distribution: P(X >= chi2) for `dof` degrees of freedom.
double ChiSquarePValue(double chi2, double dof);

double NormalCdf(double z);
/// Two-sided p-value of a standard normal statistic, 2 (1 - Phi(|z|)), without cancellation.
double NormalTwoSidedP(double z);
/// Two-sided p-value of Student's t with `dof` degrees of freedom (normal for dof = inf).
double StudentTwoSidedP(double t, double dof);

/// Sidak-corrected per-test significance for `tests` tests at family-wise level alpha:
/// 1 - (1 - alpha)^(1/tests), computed without cancellation.
double SidakAlpha(double alpha, double tests);

/// One-sample Kolmogorov-Smirnov test against a continuous CDF: the statistic D and the
/// asymptotic p-value with Stephens' small-sample correction.
struct KsResult {
    double statistic = 0.0;
    double pValue = 0.0;
};
KsResult KolmogorovSmirnov(std::vector<double> samples, const std::function<double(double)>& cdf);

/// Pearson chi-square test of observed counts against expected counts (same length), with
/// cells of expected count below `minExpected` pooled in order of increasing expectation,
/// as Mitsuba's math::chi2 does. A sample in a cell of zero expectation fails the test.
struct ChiSquareResult {
    double statistic = 0.0;
    int dof = 0;
    double pValue = 0.0;
    int pooledCells = 0;  // cells merged into pools
    bool sampleInZeroCell = false;
    bool Valid() const { return dof >= 1 && !sampleInZeroCell; }
};
ChiSquareResult PearsonChiSquare(std::span<const double> observed, std::span<const double> expected,
                                 double minExpected = 5.0);

/// Least-squares line y = intercept + slope x.
struct LineFit {
    double slope = 0.0;
    double intercept = 0.0;
};
LineFit FitLine(std::span<const double> x, std::span<const double> y);

}  // namespace aperture::validation
