// Student's t distribution and the paired one-sided t-test of thesis 4.7 ("the alternative
// hypothesis being that manual control has a significantly larger error"). Own implementation:
// the t CDF through the regularised incomplete beta function (continued fraction).
#pragma once

#include <optional>
#include <vector>

namespace purkinje::eval {

/// Regularised incomplete beta I_x(a, b) for a, b > 0 and x in [0, 1]; nullopt outside that
/// domain or when the continued fraction does not converge.
std::optional<double> RegularizedIncompleteBeta(double a, double b, double x);

/// P(T <= t) for Student's t with `df` > 0 degrees of freedom; nullopt for df <= 0 or NaN t.
std::optional<double> StudentTCdf(double t, double df);

struct PairedTTest {
  int n = 0;                 // pairs
  int df = 0;                // n - 1
  double mean_diff = 0;      // mean of (a - b), same unit as the inputs
  double sd_diff = 0;        // sample sd of (a - b)
  double t = 0;              // mean_diff / (sd_diff / sqrt(n))
  double p_one_sided = 1;    // P(T_df >= t): alternative "a is larger than b"
  bool significant = false;  // p_one_sided < alpha
};

/// Paired one-sided t-test of H0 mean(a - b) = 0 against H1 mean(a - b) > 0 at level `alpha`.
/// nullopt when the sizes differ, fewer than 2 pairs, or the differences have zero spread.
std::optional<PairedTTest> PairedTTestGreater(const std::vector<double>& a,
                                              const std::vector<double>& b, double alpha = 0.05);

}  // namespace purkinje::eval
