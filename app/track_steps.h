// The algorithm's intermediate steps of one tracked eye image as pictures, in the order of the
// thesis figures: ROI (3.14), gradient objective (3.16), edges (3.18), rays and candidates
// (3.19), RANSAC inliers (3.21), glint threshold (3.25) and the final pupil + glints (3.27).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/tracker/eye_tracker.h"

namespace purkinje::app {

/// (step name, BGR image). Steps the detector did not produce are omitted.
std::vector<std::pair<std::string, cv::Mat>> RenderTrackSteps(const cv::Mat& gray,
                                                              const EyeFrameResult& result,
                                                              const TrackerDebug& debug);

/// All steps side by side (each scaled to `tile_height_px`) for a window.
cv::Mat StepsMosaic(const std::vector<std::pair<std::string, cv::Mat>>& steps,
                    int tile_height_px = 240);

}  // namespace purkinje::app
