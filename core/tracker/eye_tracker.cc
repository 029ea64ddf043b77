#include "core/tracker/eye_tracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace purkinje {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Window of `size` centred on `c`, shifted (not shrunk) to lie inside the image when it fits.
cv::Rect WindowAround(const Eigen::Vector2d& c, const cv::Size& size, const cv::Size& image) {
  int x = static_cast<int>(std::lround(c.x() - size.width / 2.0));
  int y = static_cast<int>(std::lround(c.y() - size.height / 2.0));
  x = std::clamp(x, 0, std::max(0, image.width - size.width));
  y = std::clamp(y, 0, std::max(0, image.height - size.height));
  return cv::Rect(x, y, size.width, size.height) & cv::Rect(0, 0, image.width, image.height);
}

cv::Size ReadSize(const ConfigNode& n) {
  const std::vector<double> v = n.AsNumbers(2);
  return {static_cast<int>(std::lround(n.Checked(v[0], 8, 4096))),
          static_cast<int>(std::lround(n.Checked(v[1], 8, 4096)))};
}

}  // namespace

const char* ToString(TrackState s) {
  switch (s) {
    case TrackState::kSearching:
      return "searching";
    case TrackState::kTracking:
      return "tracking";
    case TrackState::kBlink:
      return "blink";
    case TrackState::kLost:
      return "lost";
  }
  return "?";
}

TrackerParams LoadTrackerParams(const ConfigNode& root) {
  TrackerParams p;
  p.rough_roi_px = ReadSize(root["roi"]["rough_px"]);
  p.fine_roi_px = ReadSize(root["roi"]["fine_px"]);
  const ConfigNode t = root["tracker"];
  p.lost_frames_before_cascade = static_cast<int>(
      t["lost_frames_before_cascade"].Checked(t.Get<int>("lost_frames_before_cascade"), 0, 10000));
  p.blink_min_confidence =
      t["blink_min_confidence"].Checked(t.Get<double>("blink_min_confidence"), 0, 1);
  p.search_on_track_loss = t.GetOr<bool>("search_on_track_loss", p.search_on_track_loss);
  p.glint = LoadGlintParams(root);
  p.localizer = LoadEyeLocalizerParams(root);
  return p;
}

EyeTracker::EyeTracker(TrackerParams params, const PupilDetector& detector,
                       std::optional<GlintTemplate> glint_template,
                       std::vector<std::string> template_led_ids)
    : params_(std::move(params)),
      detector_(detector),
      localizer_(params_.localizer),
      template_(std::move(glint_template)),
      template_ids_(std::move(template_led_ids)) {}

void EyeTracker::Reset() {
  state_ = TrackState::kSearching;
  last_pupil_.reset();
  last_glints_.reset();
  gap_frames_ = 0;
}

std::optional<PupilDetection> EyeTracker::DetectIn(const cv::Mat& gray, const cv::Rect& roi,
                                                   const PupilPrior& prior, EyeFrameResult& r,
                                                   TrackerDebug* debug) const {
  const auto t0 = Clock::now();
  PupilRejection rejection;
  rejection.validity.valid = true;  // "nothing refused" until the detector says otherwise
  std::optional<PupilDetection> d =
      detector_.Detect(gray, roi, prior, cv::Mat(), debug ? &debug->pupil : nullptr, &rejection);
  r.ms.pupil_ms += MsSince(t0);
  if (!rejection.validity.valid) r.rejected_pupil = rejection;
  if (d) r.ms.pupil_stages = d->times;
  if (d && d->confidence < params_.blink_min_confidence) d.reset();
  return d;
}

bool EyeTracker::Search(const cv::Mat& gray, EyeFrameResult& r, TrackerDebug* debug) const {
  const auto t0 = Clock::now();
  const std::optional<EyeLocation> eye = localizer_.Locate(gray);
  r.ms.localize_ms += MsSince(t0);
  if (debug) debug->eye = eye;
  if (!eye) return false;
  r.locate_method = eye->method;
  r.pupil_roi = WindowAround(eye->pupil_guess_px, params_.rough_roi_px, gray.size());
  if (r.pupil_roi.area() > 0) r.pupil = DetectIn(gray, r.pupil_roi, PupilPrior{}, r, debug);
  return true;
}

EyeFrameResult EyeTracker::Process(const cv::Mat& gray, TrackerDebug* debug) {
  const auto t_start = Clock::now();
  EyeFrameResult r;
  const bool valid = !gray.empty() && gray.type() == CV_8UC1;
  // Tracking mode while the last pupil is known (tracking, or a short gap after it).
  const bool tracking_mode = last_pupil_.has_value();
  r.search_mode = !tracking_mode;

  bool eye_found = false;
  if (valid && tracking_mode) {
    PupilPrior prior;
    prior.center_px = last_pupil_->center_px;
    prior.major_axis_px = 2.0 * last_pupil_->ellipse.a;
    r.pupil_roi = WindowAround(last_pupil_->center_px, params_.fine_roi_px, gray.size());
    eye_found = true;
    r.pupil = DetectIn(gray, r.pupil_roi, prior, r, debug);
    if (!r.pupil && params_.search_on_track_loss) {
      // Beyond the thesis: the pupil may have jumped (saccade, head slip); search this frame.
      r.search_mode = true;
      Search(gray, r, debug);
    }
  } else if (valid) {
    eye_found = Search(gray, r, debug);
  }

  if (r.pupil) {
    state_ = TrackState::kTracking;
    gap_frames_ = 0;
    last_pupil_ = r.pupil;
    r.confidence = std::clamp(r.pupil->confidence, 0.0, 1.0);

    const auto t0 = Clock::now();
    // Glint ROI centre: the pupil (thesis), shifted to where this hardware puts the glints
    // relative to the pupil when the template knows it (v2's glints lie ~40 px below the
    // pupil, at the edge of a pupil-centred 100x80 ROI).
    Eigen::Vector2d glint_center = r.pupil->center_px;
    if (template_ && template_->glints_minus_pupil_px())
      glint_center += *template_->glints_minus_pupil_px();
    // Beyond the thesis: Appendix A's area limit (60 px^2) suits the thesis camera's glints; a
    // template that knows the expected glint radius raises it (v2: r ~ 6.5 px).
    GlintParams glint_params = params_.glint;
    if (template_ && template_->expected_glint_radius_px()) {
      const double r = *template_->expected_glint_radius_px();
      glint_params.expected_radius_px = r;  // for the merged-glint split
      if (glint_params.expected_area_factor > 0)
        glint_params.max_area_px2 =
            std::max(glint_params.max_area_px2, glint_params.expected_area_factor * M_PI * r * r);
    }
    GlintCandidateResult cands = FindGlintCandidates(gray, glint_center, glint_params);
    std::vector<Eigen::Vector2d> pts;
    for (const auto& c : cands.candidates) pts.push_back(c.px);
    r.glint_candidates = static_cast<int>(pts.size());
    if (!template_ && template_ids_.size() >= 2 && pts.size() == template_ids_.size()) {
      std::vector<Eigen::Vector2d> sorted = pts;
      std::sort(sorted.begin(), sorted.end(),
                [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); });
      template_ = GlintTemplate::FromPositions(template_ids_, sorted);
    }
    std::optional<GlintMatch> match;
    if (template_) match = IdentifyGlints(pts, *template_, last_glints_, params_.glint);
    if (template_ && !cands.split_candidates.empty()) {
      // Beyond the thesis: some region looked like two merged glints. The candidate list with
      // those regions split is matched too (eq 3.18-3.23 / step 2b), and the list that
      // identifies more glints wins; on a tie the lower residual (the unsplit list if equal).
      std::vector<Eigen::Vector2d> split_pts;
      for (const auto& c : cands.split_candidates) split_pts.push_back(c.px);
      std::optional<GlintMatch> split_match =
          IdentifyGlints(split_pts, *template_, last_glints_, params_.glint);
      if (split_match &&
          (!match || split_match->found() > match->found() ||
           (split_match->found() == match->found() && split_match->cost < match->cost))) {
        match = std::move(split_match);
        r.glint_candidates = static_cast<int>(split_pts.size());
      }
    }
    last_glints_ = match;
    if (template_) {
      for (size_t k = 0; k < template_->size(); ++k) {
        const std::string& id = template_->led_ids()[k];
        if (match && match->px[k]) {
          r.glints.push_back({id, *match->px[k]});
          r.pupil_glint_px.push_back({id, r.pupil->center_px - *match->px[k]});
        } else {
          r.missing_glints.push_back(id);
        }
      }
    } else {
      r.missing_glints = template_ids_;
    }
    if (match) r.glint_method = match->method;
    r.ms.glint_ms = MsSince(t0);
    if (debug) debug->glint = std::move(cands);
  } else {
    last_glints_.reset();  // glints vanish with the pupil; template search when it returns
    if (template_)
      r.missing_glints = template_->led_ids();
    else
      r.missing_glints = template_ids_;
    if (tracking_mode) {
      // A short gap in tracking mode: a blink (or a lash across the pupil). After
      // lost_frames_before_cascade such frames the pupil is given up and the next frame
      // searches with the localiser (cascade) again.
      state_ = TrackState::kBlink;
      if (++gap_frames_ >= params_.lost_frames_before_cascade) {
        last_pupil_.reset();
        gap_frames_ = 0;
      }
    } else if (r.rejected_pupil) {
      state_ = TrackState::kBlink;  // an eye, and a pupil-like ellipse the lid cuts
    } else {
      state_ = eye_found ? TrackState::kSearching : TrackState::kLost;
    }
  }
  r.state = state_;
  r.ms.total_ms = MsSince(t_start);
  return r;
}

}  // namespace purkinje
