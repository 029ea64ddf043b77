#include "sim/participant/target_schedule.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace purkinje::sim {
namespace {

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

std::vector<TargetInterval> ParseTargetScheduleCsv(const std::string& text,
                                                   const std::string& source) {
  // The last two (the right screen's point of a stereo target) are optional, as a pair.
  static const std::array<std::string, 6> kColumns = {"t_start_s", "t_end_s",    "x_px",
                                                      "y_px",      "right_x_px", "right_y_px"};
  std::array<int, 6> index{-1, -1, -1, -1, -1, -1};
  size_t width = 0;
  bool have_header = false;
  std::vector<TargetInterval> out;
  std::stringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = Trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const auto cells = SplitCells(line);
    if (!have_header) {
      for (size_t c = 0; c < cells.size(); ++c) {
        size_t k = 0;
        while (k < kColumns.size() && kColumns[k] != cells[c]) ++k;
        if (k == kColumns.size())
          throw std::invalid_argument(
              fmt::format("{}:{}: unknown column '{}' (expected t_start_s, t_end_s, x_px, y_px)",
                          source, line_no, cells[c]));
        index[k] = static_cast<int>(c);
      }
      for (size_t k = 0; k < 4; ++k)
        if (index[k] < 0)
          throw std::invalid_argument(
              fmt::format("{}:{}: header lacks column '{}'", source, line_no, kColumns[k]));
      if ((index[4] < 0) != (index[5] < 0))
        throw std::invalid_argument(fmt::format(
            "{}:{}: right_x_px and right_y_px must be given together", source, line_no));
      width = cells.size();
      have_header = true;
      continue;
    }
    if (cells.size() != width)
      throw std::invalid_argument(
          fmt::format("{}:{}: expected {} values, got {}", source, line_no, width, cells.size()));
    std::array<double, 6> v{};
    for (size_t k = 0; k < kColumns.size(); ++k) {
      if (index[k] < 0) continue;
      const std::string& cell = cells[index[k]];
      size_t used = 0;
      try {
        v[k] = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != cell.size() || cell.empty() || !std::isfinite(v[k]))
        throw std::invalid_argument(fmt::format("{}:{}: column '{}': expected a number, got '{}'",
                                                source, line_no, kColumns[k], cell));
    }
    TargetInterval t(v[0], v[1], {v[2], v[3]});
    if (index[4] >= 0) t.right_target_px = Eigen::Vector2d(v[4], v[5]);
    if (!(t.t_end_s > t.t_start_s))
      throw std::invalid_argument(
          fmt::format("{}:{}: t_end_s {} is not after t_start_s {}", source, line_no, v[1], v[0]));
    if (!out.empty() && t.t_start_s < out.back().t_end_s)
      throw std::invalid_argument(
          fmt::format("{}:{}: starts at {} s, before the previous target ends ({} s)", source,
                      line_no, t.t_start_s, out.back().t_end_s));
    out.push_back(t);
  }
  if (!have_header) throw std::invalid_argument(fmt::format("{}: no header line", source));
  return out;
}

std::string TargetScheduleCsv(const std::vector<TargetInterval>& schedule) {
  const bool stereo = std::any_of(schedule.begin(), schedule.end(),
                                  [](const TargetInterval& t) { return t.right_target_px; });
  std::string out = stereo ? "t_start_s,t_end_s,x_px,y_px,right_x_px,right_y_px\n"
                           : "t_start_s,t_end_s,x_px,y_px\n";
  for (const TargetInterval& t : schedule) {
    out += fmt::format("{:.6f},{:.6f},{:.4f},{:.4f}", t.t_start_s, t.t_end_s, t.target_px.x(),
                       t.target_px.y());
    if (stereo) {
      const Eigen::Vector2d r = t.PxOn(EyeSide::kRight);
      out += fmt::format(",{:.4f},{:.4f}", r.x(), r.y());
    }
    out += '\n';
  }
  return out;
}

std::vector<TargetInterval> GridSchedule(const ViewerScreen& screen, int cols, int rows,
                                         double margin_fraction, double seconds_per_target) {
  if (cols < 1 || rows < 1) throw std::invalid_argument("grid needs at least 1 x 1 targets");
  if (!(margin_fraction >= 0 && margin_fraction < 0.5))
    throw std::invalid_argument("grid margin must be in [0, 0.5)");
  if (!(seconds_per_target > 0)) throw std::invalid_argument("seconds per target must be > 0");
  std::vector<TargetInterval> out;
  auto frac = [&](int i, int n) {
    return n == 1 ? 0.5 : margin_fraction + (1.0 - 2.0 * margin_fraction) * i / (n - 1);
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double t0 = out.size() * seconds_per_target;
      out.push_back({t0,
                     t0 + seconds_per_target,
                     {frac(c, cols) * screen.width_px, frac(r, rows) * screen.height_px}});
    }
  return out;
}

}  // namespace purkinje::sim
