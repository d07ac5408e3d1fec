// truncated_normal.cpp: closed forms and inverse CDF of the truncated normal distribution.
#include "particles/truncated_normal.h"

#include <algorithm>
#include <cmath>

namespace rheo {
namespace {

constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;
// Beyond |x| = 40 the standard normal has no mass a double can hold.
constexpr double kFar = 40.0;

// x phi(x), zero at +-infinity.
double x_pdf(double x) noexcept { return std::isinf(x) ? 0.0 : x * normal_pdf(x); }

// Z = Phi(beta) - Phi(alpha), computed on the side of the mean where the tail is small.
double window_mass(double alpha, double beta) noexcept {
    if (alpha > 0.0) return normal_cdf(-alpha) - normal_cdf(-beta);
    return normal_cdf(beta) - normal_cdf(alpha);
}

}  // namespace

double normal_pdf(double x) noexcept { return kInvSqrt2Pi * std::exp(-0.5 * x * x); }
double normal_cdf(double x) noexcept { return 0.5 * std::erfc(-x * kInvSqrt2); }

double truncated_normal_mass(double mu, double sigma, double a, double b) noexcept {
    if (sigma == 0.0) return (a <= mu && mu <= b) ? 1.0 : 0.0;
    return window_mass((a - mu) / sigma, (b - mu) / sigma);
}

double truncated_normal_mean(double mu, double sigma, double a, double b) noexcept {
    if (sigma == 0.0) return mu;
    const double alpha = (a - mu) / sigma, beta = (b - mu) / sigma;
    return mu + sigma * (normal_pdf(alpha) - normal_pdf(beta)) / window_mass(alpha, beta);
}

double truncated_normal_sd(double mu, double sigma, double a, double b) noexcept {
    if (sigma == 0.0) return 0.0;
    const double alpha = (a - mu) / sigma, beta = (b - mu) / sigma;
    const double z = window_mass(alpha, beta);
    const double m = (normal_pdf(alpha) - normal_pdf(beta)) / z;
    const double var = 1.0 + (x_pdf(alpha) - x_pdf(beta)) / z - m * m;
    return sigma * std::sqrt(std::max(var, 0.0));
}

double truncated_normal_quantile(double mu, double sigma, double a, double b, double u) noexcept {
    if (sigma == 0.0) return mu;
    double alpha = (a - mu) / sigma, beta = (b - mu) / sigma;
    // Work in the lower tail, where Phi is accurate: mirror a window that lies above the mean.
    const bool mirror = alpha > 0.0;
    if (mirror) {
        const double t = alpha;
        alpha = -beta;
        beta = -t;
        u = 1.0 - u;
    }
    double lo = std::max(alpha, -kFar), hi = std::min(beta, kFar);
    const double c_lo = normal_cdf(alpha);
    const double target = c_lo + std::clamp(u, 0.0, 1.0) * (normal_cdf(beta) - c_lo);
    // Newton on Phi(x) = target, kept inside a shrinking bracket (bisection when a step leaves it).
    double x = std::clamp(0.0, lo, hi);
    for (int it = 0; it < 200; ++it) {
        const double f = normal_cdf(x) - target;
        if (f < 0.0) lo = x; else hi = x;
        const double pdf = normal_pdf(x);
        double next = pdf > 0.0 ? x - f / pdf : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        const bool done = std::abs(next - x) <= 1e-14 * (1.0 + std::abs(x)) || hi - lo <= 1e-14 * (1.0 + std::abs(x));
        x = next;
        if (done) break;
    }
    if (mirror) x = -x;
    return std::clamp(mu + sigma * x, a, b);
}

}  // namespace rheo
