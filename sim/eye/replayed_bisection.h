// Bisection that returns bit for bit what the plain loop
//     for (int i = 0; i < steps; ++i) {
//       const double mid = 0.5 * (lo + hi);
//       if (lower(mid)) lo = mid; else hi = mid;
//     }
// returns, while calling `lower` only for the midpoints near the root. The truth solvers
// (corneal_refraction.cc, corneal_reflection.cc) bisect to the last bit (60-64 halvings), so
// their result is the double where the rounded sign of the residual flips, which depends on the
// path the bisection took through the noisy last bits; another root finder would land a few ulps
// away and move the golden truth. Here a cheap superlinear estimate (a bracketed secant iteration)
// first locates the root to ~1e-14 and confirms it by a tight evaluated bracket; a midpoint
// farther than a noise margin from that bracket has a sign the residual's rounding error cannot
// flip (for a residual monotone about its root, as the solvers' are: its slope times the margin
// is ten or more times that error), so its decision is taken without evaluating it, and the loop
// walks exactly the same midpoints to exactly the same end. The assumption is checked, not just
// argued: truth_solver_equivalence_test.cc compares the solvers with the plain loop bit for bit.
#pragma once

#include <algorithm>
#include <cmath>

namespace purkinje::sim {

/// The decision window of a replayed bisection: midpoints below `lower_below` take the `lower`
/// branch (lo = mid) and midpoints above `upper_above` the other, without evaluation; the rest
/// are evaluated. lower_below = -inf, upper_above = +inf evaluates every midpoint (the plain loop).
struct BisectionWindow {
  double lower_below = -INFINITY;
  double upper_above = INFINITY;
};

/// Runs the plain bisection loop above on [*lo, *hi] for `steps` halvings, evaluating
/// `lower(mid)` (true: the root is above mid) only inside `window`. Identical to the plain loop
/// whenever `lower` would have returned true below the window and false above it. When the
/// caller knows lower(*lo) is true (`lo_is_lower`) and lower(*hi) false (`hi_is_upper`), the
/// loop stops as soon as the midpoint rounds onto a settled end (adjacent doubles): every
/// remaining halving of the plain loop would re-evaluate that end and leave the bracket as is.
template <class Lower>
void ReplayBisection(double* lo, double* hi, int steps, const BisectionWindow& window,
                     bool lo_is_lower, bool hi_is_upper, Lower&& lower) {
  for (int i = 0; i < steps; ++i) {
    const double mid = 0.5 * (*lo + *hi);
    // The plain loop would set that end to itself, and so again at every remaining step.
    if ((mid == *lo && lo_is_lower) || (mid == *hi && hi_is_upper)) return;
    bool go_up;
    if (mid < window.lower_below)
      go_up = true;
    else if (mid > window.upper_above)
      go_up = false;
    else
      go_up = lower(mid);
    if (go_up) {
      *lo = mid;
      lo_is_lower = true;
    } else {
      *hi = mid;
      hi_is_upper = true;
    }
  }
}

/// Window for a residual h, increasing through its root on [a, b], with h(a) = ha <= 0 and
/// h(b) = hb > 0 already evaluated (at most `max_evals` further calls of h). A secant iteration,
/// kept inside the evaluated bracket (a step leaving it halves the bracket instead), converges
/// superlinearly to an estimate x, stopping once a step is below a quarter of the noise margin
/// m: 2e-14 (rad here), more where h is flat (its rounding error, ~1e-15, over its slope), so
/// that beyond the margin |h| exceeds its rounding error tenfold or more. The estimate is then
/// confirmed by evaluating h(x - m) <= 0 < h(x + m) (or an end of the evaluated bracket closer
/// to x), and the window is that confirmed bracket widened by m; unconfirmed, it is the
/// evaluated bracket widened by m. Without a valid starting bracket
/// (ha > 0 or hb <= 0, non-finite values, a flat h) the whole line is the window: every midpoint
/// is then evaluated, as in the plain loop.
template <class H>
BisectionWindow SecantWindow(double a, double ha, double b, double hb, H&& h, int max_evals = 40) {
  const BisectionWindow everything;
  if (!(ha <= 0 && hb > 0 && a < b && std::isfinite(ha) && std::isfinite(hb))) return everything;
  // The margin follows the smallest slope seen: the bracket's mean slope, then the secant slopes
  // near the root (over steps of 1e-9 or more, where h is far above its rounding error).
  double slope = (hb - ha) / (b - a);
  if (!(slope > 1e-6)) return everything;  // too flat to trust: evaluate everything
  double m = std::max(2e-14, 1e-14 / slope);
  int evals = 0;
  // Secant from the bracket's ends; (x0, h0) the older iterate, (x1, h1) the newer.
  double x0 = a, h0 = ha, x1 = b, h1 = hb;
  for (; evals < max_evals;) {
    double x = x1 - h1 * (x1 - x0) / (h1 - h0);
    if (!(x > a && x < b)) x = 0.5 * (a + b);  // outside the bracket (or NaN): halve it
    const double hx = h(x);
    ++evals;
    if (!std::isfinite(hx)) return everything;
    if (hx <= 0)
      a = x, ha = hx;
    else
      b = x, hb = hx;
    const double step = std::abs(x - x1);
    if (step >= 1e-9) {
      const double local = (hx - h1) / (x - x1);
      if (!(local > 1e-6)) return everything;  // flat or turning near the root
      if (local < slope) slope = local, m = std::max(2e-14, 1e-14 / slope);
    }
    x0 = x1, h0 = h1, x1 = x, h1 = hx;
    if (step < 0.25 * m || hx == 0 || b - a < m) break;
  }
  // Confirm h <= 0 at or below x1 - m and h > 0 at or above x1 + m; an end of the evaluated
  // bracket already within m of x1 (x1 itself is one of them) needs no further evaluation.
  double lower = a, upper = b;
  bool confirmed = true;
  if (lower < x1 - m) {
    confirmed = evals++ < max_evals && h(x1 - m) <= 0;
    lower = x1 - m;
  }
  if (confirmed && upper > x1 + m) {
    confirmed = evals++ < max_evals && h(x1 + m) > 0;
    upper = x1 + m;
  }
  if (!confirmed) lower = a, upper = b;
  BisectionWindow w;
  w.lower_below = lower - m;
  w.upper_above = upper + m;
  return w;
}

}  // namespace purkinje::sim
