// Distribution functions against closed forms and tabulated quantiles: every verdict of the
// suite rests on these p-values.
#include "validation/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace aperture::validation {
namespace {

TEST(Statistics, ChiSquareQuantilesGiveTheirLevels) {
    EXPECT_NEAR(ChiSquarePValue(3.841458820694124, 1), 0.05, 1e-12);
    EXPECT_NEAR(ChiSquarePValue(18.307038053275146, 10), 0.05, 1e-12);
    EXPECT_NEAR(ChiSquarePValue(6.634896601021214, 1), 0.01, 1e-12);
    EXPECT_DOUBLE_EQ(ChiSquarePValue(0.0, 5), 1.0);
}

TEST(Statistics, ChiSquareMatchesThePoissonSumForEvenDof) {
    // For dof = 2k, P(X >= x) = exp(-x/2) sum_{i<k} (x/2)^i / i!: checks both branches of
    // the incomplete gamma (series and continued fraction) far into the tails.
    for (int k : {1, 3, 25, 500, 2000}) {
        for (double x :
             {0.5, double(k), 2.0 * k, 2.0 * k + 10.0 * std::sqrt(2.0 * k), 4.0 * k + 40}) {
            // Terms in log space: exp(-x/2) alone underflows for x > 1400.
            double logMax = -INFINITY;
            std::vector<double> logTerms;
            for (int i = 0; i < k; ++i) {
                logTerms.push_back(-x / 2.0 + i * std::log(x / 2.0) - std::lgamma(i + 1.0));
                logMax = std::max(logMax, logTerms.back());
            }
            double sum = 0.0;
            for (double l : logTerms)
                sum += std::exp(l - logMax);
            sum *= std::exp(logMax);
            EXPECT_NEAR(ChiSquarePValue(x, 2 * k), sum, 1e-10 * std::max(1.0, sum) + 1e-300)
                << "dof " << 2 * k << " x " << x;
        }
    }
}

TEST(Statistics, StudentTMatchesCauchyAndTables) {
    for (double t : {0.1, 1.0, 3.0, 50.0}) {
        EXPECT_NEAR(StudentTwoSidedP(t, 1.0), 1.0 - 2.0 * std::atan(t) / std::numbers::pi, 1e-12);
    }
    EXPECT_NEAR(StudentTwoSidedP(2.228138851986273, 10), 0.05, 1e-10);
    EXPECT_NEAR(StudentTwoSidedP(-2.228138851986273, 10), 0.05, 1e-10);
    EXPECT_NEAR(NormalTwoSidedP(1.959963984540054), 0.05, 1e-12);
    EXPECT_NEAR(StudentTwoSidedP(1.959963984540054, INFINITY), 0.05, 1e-12);
    // Large dof tends to the normal.
    EXPECT_NEAR(StudentTwoSidedP(3.0, 1e6), NormalTwoSidedP(3.0), 1e-6);
}

TEST(Statistics, SidakCorrection) {
    EXPECT_NEAR(SidakAlpha(0.01, 1), 0.01, 1e-15);
    EXPECT_NEAR(SidakAlpha(0.01, 1e6), 1.00503e-8, 1e-12);
    EXPECT_NEAR(std::pow(1.0 - SidakAlpha(0.05, 37), 37), 0.95, 1e-12);
}

TEST(Statistics, KolmogorovSmirnovAcceptsUniformAndRejectsSkew) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> good(20000), bad(20000);
    for (size_t i = 0; i < good.size(); ++i) {
        good[i] = u(rng);
        bad[i] = std::pow(u(rng), 0.95);  // a 5% distortion of the CDF
    }
    const auto cdf = [](double x) { return std::clamp(x, 0.0, 1.0); };
    EXPECT_GT(KolmogorovSmirnov(good, cdf).pValue, 0.001);
    EXPECT_LT(KolmogorovSmirnov(bad, cdf).pValue, 1e-6);
}

TEST(Statistics, PearsonPoolsLowCellsAndFlagsZeroCells) {
    const std::vector<double> exact = {100, 200, 300, 400};
    ChiSquareResult r = PearsonChiSquare(exact, exact);
    EXPECT_DOUBLE_EQ(r.statistic, 0.0);
    EXPECT_EQ(r.dof, 3);
    EXPECT_DOUBLE_EQ(r.pValue, 1.0);

    // In sorted order 2+2+2 reaches 6 >= 5 (one pool of three cells); the fourth 2 opens a
    // new pool that only the 50 closes, as in Mitsuba: two terms, one degree of freedom.
    const std::vector<double> obs = {1, 3, 2, 2, 50}, exp = {2, 2, 2, 2, 50};
    r = PearsonChiSquare(obs, exp);
    EXPECT_EQ(r.pooledCells, 5);
    EXPECT_EQ(r.dof, 1);
    EXPECT_NEAR(r.statistic, 0.0 / 6.0 + 0.0 / 52.0, 1e-12);
    EXPECT_FALSE(r.sampleInZeroCell);

    const std::vector<double> stray = {10, 1}, none = {10, 0};
    r = PearsonChiSquare(stray, none);
    EXPECT_TRUE(r.sampleInZeroCell);
    EXPECT_FALSE(r.Valid());
}

TEST(Statistics, FitLineRecoversSlope) {
    const std::vector<double> x = {0, 1, 2, 3}, y = {1, -1, -3, -5};
    const LineFit f = FitLine(x, y);
    EXPECT_DOUBLE_EQ(f.slope, -2.0);
    EXPECT_DOUBLE_EQ(f.intercept, 1.0);
}

}  // namespace
}  // namespace aperture::validation
