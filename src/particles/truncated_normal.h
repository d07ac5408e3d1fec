// truncated_normal.h: the normal distribution restricted to a window [a, b], in closed form.
//
// Used by the size distributions (normal in d, lognormal in ln d) to sample by inverse CDF and by
// tests and docs as the reference the sampled moments are compared with. With
// alpha = (a - mu)/sigma, beta = (b - mu)/sigma, Z = Phi(beta) - Phi(alpha) (phi, Phi: standard
// normal pdf and cdf):
//   mean     = mu + sigma (phi(alpha) - phi(beta)) / Z
//   variance = sigma^2 [1 + (alpha phi(alpha) - beta phi(beta)) / Z - ((phi(alpha) - phi(beta)) / Z)^2]
// a may be -infinity and b +infinity. sigma = 0 is the point mass at mu.
#pragma once

namespace rheo {

double normal_pdf(double x) noexcept;  // standard normal density
double normal_cdf(double x) noexcept;  // standard normal distribution function, 0.5 erfc(-x/sqrt 2)

// The probability Z that N(mu, sigma^2) falls in [a, b] (accurate in both tails).
double truncated_normal_mass(double mu, double sigma, double a, double b) noexcept;
double truncated_normal_mean(double mu, double sigma, double a, double b) noexcept;
double truncated_normal_sd(double mu, double sigma, double a, double b) noexcept;

// Inverse CDF of the truncated distribution: the x in [a, b] with P(X <= x) = u, u in [0, 1].
// Solved by Newton on Phi inside a bisection bracket, to ~1e-14 relative; the result never leaves [a, b]. Requires a
// window with Z > 0 (SizeDistribution::validate() enforces Z >= 1e-6).
double truncated_normal_quantile(double mu, double sigma, double a, double b, double u) noexcept;

}  // namespace rheo
