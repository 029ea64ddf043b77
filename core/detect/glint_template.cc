#include "core/detect/glint_template.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <tuple>

namespace purkinje {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

double AngleBetweenDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double na = a.norm(), nb = b.norm();
  if (na <= 0 || nb <= 0) return 180.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0)) * kRadToDeg;
}

// Depth-first search over the non-anchor LEDs for one anchor (LED a at candidate i).
struct Search {
  const std::vector<Eigen::Vector2d>& cand;
  const GlintTemplate& tmpl;
  const GlintParams& params;
  int anchor_led = 0;
  int anchor_cand = 0;
  // Per LED, the candidates passing the gates with their normalised costs.
  std::vector<std::vector<std::pair<int, double>>> options;
  std::vector<int> assign;  // candidate per LED, -1 missing
  std::vector<bool> used;
  int best_found = 0;
  double best_cost_sum = 0;
  std::vector<int> best_assign;

  void Prepare() {
    const size_t n = tmpl.size();
    options.assign(n, {});
    const Eigen::Vector2d& ta = tmpl.positions_px()[anchor_led];
    const Eigen::Vector2d& ca = cand[anchor_cand];
    for (size_t k = 0; k < n; ++k) {
      if (static_cast<int>(k) == anchor_led) continue;
      const Eigen::Vector2d gt = tmpl.positions_px()[k] - ta;  // G_Tk
      const double limit_r = params.sort_distance_fraction * gt.norm();
      for (size_t j = 0; j < cand.size(); ++j) {
        if (static_cast<int>(j) == anchor_cand) continue;
        const Eigen::Vector2d gs = cand[j] - ca;  // G*_k, eq 3.18/3.21
        const double dr = (gs - gt).norm();       // eq 3.22
        if (!(dr < limit_r)) continue;
        const double dth = AngleBetweenDeg(gs, gt);  // eq 3.20/3.23
        if (!(dth < params.sort_angle_deg)) continue;
        const double cost =
            dr / limit_r + (params.sort_angle_deg > 0 ? dth / params.sort_angle_deg : 0);
        options[k].push_back({static_cast<int>(j), cost});
      }
    }
  }

  void Recurse(size_t k, int found, double cost_sum) {
    const size_t n = tmpl.size();
    if (k == n) {
      if (found > best_found ||
          (found == best_found && found >= 2 && cost_sum / found < best_cost_sum / best_found)) {
        best_found = found;
        best_cost_sum = cost_sum;
        best_assign = assign;
      }
      return;
    }
    if (static_cast<int>(k) == anchor_led) {
      Recurse(k + 1, found, cost_sum);
      return;
    }
    // Even matching every remaining LED cannot beat the best count: stop.
    const int remaining = static_cast<int>(n - k);
    if (found + remaining < best_found) return;
    for (const auto& [j, c] : options[k]) {
      if (used[j]) continue;
      used[j] = true;
      assign[k] = j;
      Recurse(k + 1, found + 1, cost_sum + c);
      assign[k] = -1;
      used[j] = false;
    }
    Recurse(k + 1, found, cost_sum);  // LED k missing
  }
};

}  // namespace

std::optional<GlintTemplate> GlintTemplate::FromPositions(const std::vector<std::string>& led_ids,
                                                          const std::vector<Eigen::Vector2d>& px) {
  if (led_ids.size() < 2 || led_ids.size() != px.size()) return std::nullopt;
  if (std::set<std::string>(led_ids.begin(), led_ids.end()).size() != led_ids.size())
    return std::nullopt;
  for (size_t i = 0; i < px.size(); ++i)
    for (size_t j = i + 1; j < px.size(); ++j)
      if ((px[i] - px[j]).norm() < 1.0) return std::nullopt;
  GlintTemplate t;
  t.ids_ = led_ids;
  t.pos_ = px;
  return t;
}

int GlintMatch::found() const {
  return static_cast<int>(
      std::count_if(px.begin(), px.end(), [](const auto& p) { return p.has_value(); }));
}

std::optional<GlintMatch> MatchGlintTemplate(const std::vector<Eigen::Vector2d>& cand,
                                             const GlintTemplate& tmpl, const GlintParams& params) {
  const size_t n = tmpl.size();
  if (n < 2 || cand.size() < 2) return std::nullopt;
  int best_found = 0;
  double best_mean = 0;
  std::vector<int> best;
  for (size_t a = 0; a < n; ++a) {
    for (size_t i = 0; i < cand.size(); ++i) {
      Search s{cand, tmpl, params, 0, 0, {}, {}, {}, 0, 0, {}};
      s.anchor_led = static_cast<int>(a);
      s.anchor_cand = static_cast<int>(i);
      s.Prepare();
      s.assign.assign(n, -1);
      s.assign[a] = static_cast<int>(i);
      s.used.assign(cand.size(), false);
      s.used[i] = true;
      s.best_found = 1;  // the anchor alone; a result needs at least one more glint
      s.best_cost_sum = 0;
      s.Recurse(0, 1, 0.0);
      if (s.best_found < 2) continue;
      const double mean = s.best_cost_sum / s.best_found;
      if (s.best_found > best_found || (s.best_found == best_found && mean < best_mean)) {
        best_found = s.best_found;
        best_mean = mean;
        best = s.best_assign;
      }
    }
  }
  if (best_found < 2) return std::nullopt;
  GlintMatch m;
  m.method = GlintMatch::Method::kTemplate;
  m.cost = best_mean;
  m.px.resize(n);
  for (size_t k = 0; k < n; ++k)
    if (best[k] >= 0) m.px[k] = cand[best[k]];
  return m;
}

std::optional<GlintMatch> MatchGlintsToPrevious(const std::vector<Eigen::Vector2d>& cand,
                                                const GlintMatch& previous,
                                                const GlintParams& params) {
  std::vector<std::tuple<double, size_t, size_t>> pairs;  // distance, LED, candidate
  for (size_t k = 0; k < previous.px.size(); ++k) {
    if (!previous.px[k]) continue;
    for (size_t j = 0; j < cand.size(); ++j) {
      const double d = (cand[j] - *previous.px[k]).norm();
      if (d <= params.frame_match_px) pairs.emplace_back(d, k, j);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  GlintMatch m;
  m.method = GlintMatch::Method::kPreviousFrame;
  m.px.resize(previous.px.size());
  std::vector<bool> used(cand.size(), false);
  double sum = 0;
  for (const auto& [d, k, j] : pairs) {
    if (m.px[k] || used[j]) continue;
    m.px[k] = cand[j];
    used[j] = true;
    sum += params.frame_match_px > 0 ? d / params.frame_match_px : 0;
  }
  const int found = m.found();
  if (found < std::max(1, params.frame_match_min_glints)) return std::nullopt;
  m.cost = sum / found;
  return m;
}

std::optional<GlintMatch> IdentifyGlints(const std::vector<Eigen::Vector2d>& cand,
                                         const GlintTemplate& tmpl,
                                         const std::optional<GlintMatch>& previous,
                                         const GlintParams& params) {
  std::optional<GlintMatch> by_frame;
  if (previous && previous->px.size() == tmpl.size()) {
    by_frame = MatchGlintsToPrevious(cand, *previous, params);
    if (by_frame && by_frame->found() == static_cast<int>(tmpl.size())) return by_frame;
  }
  std::optional<GlintMatch> by_template = MatchGlintTemplate(cand, tmpl, params);
  if (by_template && (!by_frame || by_template->found() > by_frame->found())) return by_template;
  return by_frame;
}

}  // namespace purkinje
