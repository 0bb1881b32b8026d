#include "validation/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace aperture::validation {

namespace {

constexpr double kEps = 1e-15;
constexpr double kTiny = 1e-300;
constexpr int kMaxIterations = 100000;

// P(a, x) by its power series; converges quickly for x < a + 1.
double GammaSeries(double a, double x) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < kMaxIterations; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::abs(term) < std::abs(sum) * kEps)
            break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Q(a, x) by its continued fraction (modified Lentz); converges for x >= a + 1.
double GammaContinuedFraction(double a, double x) {
    double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
    for (int i = 1; i < kMaxIterations; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < kTiny)
            d = kTiny;
        c = b + an / c;
        if (std::abs(c) < kTiny)
            c = kTiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < kEps)
            break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

// Continued fraction of the incomplete beta function (Numerical Recipes betacf).
double BetaContinuedFraction(double a, double b, double x) {
    const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
    double c = 1.0, d = 1.0 - qab * x / qap;
    if (std::abs(d) < kTiny)
        d = kTiny;
    d = 1.0 / d;
    double h = d;
    for (int m = 1; m < kMaxIterations; ++m) {
        const int m2 = 2 * m;
        double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1.0 + aa * d;
        if (std::abs(d) < kTiny)
            d = kTiny;
        c = 1.0 + aa / c;
        if (std::abs(c) < kTiny)
            c = kTiny;
        d = 1.0 / d;
        h *= d * c;
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1.0 + aa * d;
        if (std::abs(d) < kTiny)
            d = kTiny;
        c = 1.0 + aa / c;
        if (std::abs(c) < kTiny)
            c = kTiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < kEps)
            break;
    }
    return h;
}

}  // namespace

double RegularizedGammaP(double a, double x) {
    if (x <= 0.0)
        return 0.0;
    if (std::isinf(x))
        return 1.0;
    return x < a + 1.0 ? GammaSeries(a, x) : 1.0 - GammaContinuedFraction(a, x);
}

double RegularizedGammaQ(double a, double x) {
    if (x <= 0.0)
        return 1.0;
    if (std::isinf(x))
        return 0.0;
    return x < a + 1.0 ? 1.0 - GammaSeries(a, x) : GammaContinuedFraction(a, x);
}

double RegularizedBeta(double a, double b, double x) {
    if (x <= 0.0)
        return 0.0;
    if (x >= 1.0)
        return 1.0;
    const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                  a * std::log(x) + b * std::log1p(-x));
    // The continued fraction converges fast only on one side of the mean; use symmetry.
    if (x < (a + 1.0) / (a + b + 2.0))
        return front * BetaContinuedFraction(a, b, x) / a;
    return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

double ChiSquarePValue(double chi2, double dof) {
    return RegularizedGammaQ(0.5 * dof, 0.5 * chi2);
}

double NormalCdf(double z) {
    return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

double NormalTwoSidedP(double z) {
    return std::erfc(std::abs(z) / std::sqrt(2.0));
}

double StudentTwoSidedP(double t, double dof) {
    if (!std::isfinite(dof) || dof > 1e7)
        return NormalTwoSidedP(t);
    if (!std::isfinite(t))
        return 0.0;
    // P(|T| >= t) = I_{dof / (dof + t^2)}(dof / 2, 1 / 2).
    return RegularizedBeta(0.5 * dof, 0.5, dof / (dof + t * t));
}

double SidakAlpha(double alpha, double tests) {
    return -std::expm1(std::log1p(-alpha) / std::max(1.0, tests));
}

KsResult KolmogorovSmirnov(std::vector<double> samples, const std::function<double(double)>& cdf) {
    if (samples.empty())
        throw std::invalid_argument("KolmogorovSmirnov: no samples");
    std::sort(samples.begin(), samples.end());
    const double n = double(samples.size());
    double d = 0.0;
    for (size_t i = 0; i < samples.size(); ++i) {
        const double f = cdf(samples[i]);
        d = std::max({d, f - double(i) / n, double(i + 1) / n - f});
    }
    // Q_KS(lambda) = 2 sum (-1)^(k-1) exp(-2 k^2 lambda^2) (Stephens 1970 correction).
    const double sn = std::sqrt(n);
    const double lambda = (sn + 0.12 + 0.11 / sn) * d;
    double q = 0.0;
    if (lambda < 0.2) {
        q = 1.0;
    } else {
        for (int k = 1; k <= 200; ++k) {
            const double term =
                2.0 * ((k & 1) ? 1.0 : -1.0) * std::exp(-2.0 * k * k * lambda * lambda);
            q += term;
            if (std::abs(term) < 1e-16)
                break;
        }
    }
    return {d, std::clamp(q, 0.0, 1.0)};
}

ChiSquareResult PearsonChiSquare(std::span<const double> observed, std::span<const double> expected,
                                 double minExpected) {
    if (observed.size() != expected.size())
        throw std::invalid_argument("PearsonChiSquare: observed and expected differ in size");
    std::vector<size_t> order(observed.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return expected[a] < expected[b]; });

    ChiSquareResult r;
    double poolObs = 0.0, poolExp = 0.0;
    int poolCount = 0, terms = 0;
    for (size_t i : order) {
        const double o = observed[i], e = expected[i];
        if (e <= 0.0) {
            // A sample where the density integrates to nothing: the sampler and pdf disagree.
            if (o > 0.0)
                r.sampleInZeroCell = true;
            continue;
        }
        if (e < minExpected || poolCount > 0) {
            // Pool consecutive low cells until the pool's expectation passes the threshold.
            poolObs += o;
            poolExp += e;
            ++poolCount;
            if (poolExp < minExpected)
                continue;
            r.statistic += (poolObs - poolExp) * (poolObs - poolExp) / poolExp;
            r.pooledCells += poolCount;
            poolObs = poolExp = 0.0;
            poolCount = 0;
            ++terms;
            continue;
        }
        r.statistic += (o - e) * (o - e) / e;
        ++terms;
    }
    if (poolCount > 0) {
        // A last pool below the threshold still counts (it is the largest remaining mass).
        r.statistic += (poolObs - poolExp) * (poolObs - poolExp) / poolExp;
        r.pooledCells += poolCount;
        ++terms;
    }
    r.dof = terms - 1;
    r.pValue = r.dof >= 1 ? ChiSquarePValue(r.statistic, r.dof) : 0.0;
    return r;
}

LineFit FitLine(std::span<const double> x, std::span<const double> y) {
    const double n = double(x.size());
    const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
    const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
    double sxy = 0.0, sxx = 0.0;
    for (size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
    }
    LineFit f;
    f.slope = sxy / sxx;
    f.intercept = my - f.slope * mx;
    return f;
}

}  // namespace aperture::validation
