// Target schedules for SimulateGaze (sim/participant/gaze_behaviour.h): read from a CSV file
// or laid out as a simple grid. The thesis' calibration and test layouts (figures 4.3-4.6)
// belong to the protocol (core/gaze2d); these helpers are for stand-alone simulation runs.
#pragma once

#include <string>
#include <vector>

#include "sim/console/stereo_viewer.h"
#include "sim/participant/gaze_behaviour.h"

namespace purkinje::sim {

/// CSV with the header `t_start_s,t_end_s,x_px,y_px[,right_x_px,right_y_px]` (any column order;
/// '#' comments and blank lines skipped; the optional pair is the right screen's point of a
/// stereo target). Throws std::invalid_argument "source:line: ..." for a missing or unknown
/// column, a non-number, or an entry that SimulateGaze would reject (t_end <= t_start,
/// overlap with the previous entry).
std::vector<TargetInterval> ParseTargetScheduleCsv(const std::string& text,
                                                   const std::string& source);

/// The schedule as CSV in the format ParseTargetScheduleCsv reads.
std::string TargetScheduleCsv(const std::vector<TargetInterval>& schedule);

/// cols x rows targets at `margin_fraction` .. 1 - margin_fraction of the screen, row by row
/// from the top left, `seconds_per_target` each, starting at t = 0. Throws
/// std::invalid_argument for cols or rows < 1, a margin outside [0, 0.5) or a non-positive
/// duration.
std::vector<TargetInterval> GridSchedule(const ViewerScreen& screen, int cols, int rows,
                                         double margin_fraction, double seconds_per_target);

}  // namespace purkinje::sim
