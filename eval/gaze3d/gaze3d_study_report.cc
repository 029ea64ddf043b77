// The report of `purkinje study gaze3d`: summary.json, CSV of every sample and figure, gnuplot
// box plots like thesis figures 4.11 / 4.12 and index.html with a table like 4.3 beside the
// thesis' own figures (from /work/shared/spec/reference.md and thesis 4.5-4.7).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "eval/gaze3d/gaze3d_study.h"

namespace purkinje::eval {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Thesis figures (table 4.3, 4.5, 4.6, 4.7), mean and sd in mm; NaN where the thesis has none.
struct ThesisFigure {
  double mean_mm, sd_mm;
};
const std::map<std::string, std::map<std::string, ThesisFigure>>& ThesisTable43() {
  static const std::map<std::string, std::map<std::string, ThesisFigure>> t{
      {"one_step",
       {{"manual", {18.44, 8.15}}, {"automated", {15.93, 8.40}}, {"combined", {17.18, 8.13}}}},
      {"two_step",
       {{"manual", {13.67, 3.77}}, {"automated", {12.98, 2.78}}, {"combined", {13.33, 3.23}}}}};
  return t;
}
struct ThesisT {
  int df;
  double t, p;
};
const std::map<std::string, ThesisT>& ThesisTTests() {
  static const std::map<std::string, ThesisT> t{
      {"one_step_manual_gt_automated", {8, 0.6004, 0.2824}},
      {"two_step_manual_gt_automated", {8, 0.7616, 0.2341}},
      {"one_step_gt_two_step", {17, 2.2116, 0.0205}}};
  return t;
}

std::ofstream Open(const fs::path& p) {
  std::ofstream f(p);
  if (!f) throw std::runtime_error("cannot write " + p.string());
  f.precision(10);
  return f;
}

json StatJson(const std::vector<double>& v) {
  const auto [mean, sd] = MeanSd(v);
  return {{"mean_mm", mean}, {"sd_mm", sd}, {"n", v.size()}};
}

json TipJson(const TipErrorSummary& t) {
  return {{"attempts", t.attempts},
          {"found", t.found},
          {"mean_px", t.mean_px},
          {"rms_px", t.rms_px},
          {"max_px", t.max_px},
          {"mean_mm", t.mean_mm},
          {"rms_mm", t.rms_mm},
          {"max_mm", t.max_mm},
          {"mean_depth_error_mm", t.mean_depth_error_mm}};
}

std::string TipRow(const std::string& what, const TipErrorSummary& t) {
  return fmt::format(
      "<tr><td>{}</td><td>{} / {}</td><td>{:.3f}</td><td>{:.3f}</td><td>{:.3f}</td><td>{:.3f}"
      "</td><td>{:.3f}</td><td>{:+.3f}</td></tr>",
      what, t.found, t.attempts, t.mean_px, t.rms_px, t.max_px, t.mean_mm, t.max_mm,
      t.mean_depth_error_mm);
}

std::string Fmt(const json& s) {
  return fmt::format("{:.2f} &plusmn; {:.2f}", s["mean_mm"].get<double>(),
                     s["sd_mm"].get<double>());
}

}  // namespace

int RunGaze3dStudy(const Gaze3dStudyOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("--out is required");
  const Gaze3dStudyResult r = RunGaze3dStudyInMemory(options);
  const fs::path out(options.out_dir);
  fs::create_directories(out);

  // --- CSV -------------------------------------------------------------------------------
  {
    auto f = Open(out / "samples.csv");
    f << "participant,test,method,target,sample,truth_x_mm,truth_y_mm,truth_z_mm,est_x_mm,"
         "est_y_mm,est_z_mm,error_mm,depth_clamped\n";
    for (const auto& s : r.samples)
      f << s.participant << ',' << s.test << ',' << s.method << ',' << s.target << ',' << s.sample
        << ',' << s.truth_mm.x() << ',' << s.truth_mm.y() << ',' << s.truth_mm.z() << ','
        << s.estimate_mm.x() << ',' << s.estimate_mm.y() << ',' << s.estimate_mm.z() << ','
        << s.error_mm << ',' << (s.depth_clamped ? 1 : 0) << '\n';
  }
  {
    auto f = Open(out / "per_participant.csv");
    f << "participant,test,method,mean_error_mm\n";
    for (const auto& [method, tests] : r.per_participant_mm)
      for (const auto& [test, v] : tests)
        for (size_t i = 0; i < v.size(); ++i)
          f << i << ',' << test << ',' << method << ',' << v[i] << '\n';
  }
  {
    auto f = Open(out / "depth_test.csv");
    f << "participant,depth_mm,error_mm\n";
    for (const auto& d : r.depth_test)
      f << d.participant << ',' << d.depth_mm << ',' << d.error_mm << '\n';
  }
  {
    auto f = Open(out / "hand_eye.csv");
    f << "condition,used,psm,positions,renders,tip_mean_px,tip_rms_px,tip_max_px,tip_mean_mm,"
         "tip_max_mm,transform_error_mm,max_transform_error_mm,residual_mm,rms_reprojection_px\n";
    for (const auto& [cond, arms] : r.hand_eye_conditions)
      for (size_t a = 0; a < arms.size(); ++a) {
        const auto& h = arms[a];
        f << cond << ',' << (cond == r.tip_localisation ? 1 : 0) << ",psm" << a + 1 << ','
          << h.positions << ',' << h.renders << ',' << h.tip.mean_px << ',' << h.tip.rms_px << ','
          << h.tip.max_px << ',' << h.tip.mean_mm << ',' << h.tip.max_mm << ','
          << h.transform_error_mm << ',' << h.max_transform_error_mm << ',' << h.residual_mm << ','
          << h.rms_reprojection_px << '\n';
      }
  }
  {
    auto f = Open(out / "conditions.csv");
    f << "participant,depth_test_mean_error_mm,depth_condition\n";
    for (size_t i = 0; i < r.depth_perception_mm.size(); ++i)
      f << i << ',' << r.depth_perception_mm[i] << ',' << r.depth_condition[i] << '\n';
  }
  std::vector<std::string> image_files;
  for (const auto& [stem, img] : r.scene_images) {
    const std::string name = stem + ".png";
    if (!cv::imwrite((out / name).string(), img)) throw std::runtime_error("cannot write " + name);
    image_files.push_back(name);
  }

  // --- summary.json ----------------------------------------------------------------------
  json j;
  j["participants"] = r.participants;
  j["seed"] = r.seed;
  j["invalid_samples"] = r.invalid_samples;
  j["statistic"] =
      "mean and sd over participants of each participant's mean 3D error on the test board";
  for (const auto& m : Gaze3dMethods()) {
    const auto& pm = r.per_participant_mm.at(m);
    for (const auto& t : Gaze3dTests()) j["methods"][m][t] = StatJson(pm.at(t));
    std::vector<double> both = pm.at("manual");
    both.insert(both.end(), pm.at("automated").begin(), pm.at("automated").end());
    j["methods"][m]["combined"] = StatJson(both);
  }
  for (const auto& [name, t] : r.t_tests) {
    if (!t) {
      j["t_tests"][name] = nullptr;
      continue;
    }
    j["t_tests"][name] = {{"n", t->n},
                          {"df", t->df},
                          {"mean_diff_mm", t->mean_diff},
                          {"sd_diff_mm", t->sd_diff},
                          {"t", t->t},
                          {"p_one_sided", t->p_one_sided},
                          {"alpha", 0.05},
                          {"significant", t->significant}};
  }
  for (int a = 0; a < 2; ++a) {
    const auto& h = r.hand_eye[a];
    j["hand_eye"][fmt::format("psm{}", a + 1)] = {
        {"positions", h.positions},     {"renders", h.renders},
        {"tip_rms_px", h.tip.rms_px},   {"transform_error_mm", h.transform_error_mm},
        {"residual_mm", h.residual_mm}, {"rms_reprojection_px", h.rms_reprojection_px}};
    j["tip_localisation"][fmt::format("hand_eye_psm{}", a + 1)] = TipJson(h.tip);
  }
  j["hand_eye"]["condition"] = r.tip_localisation;
  j["tip_localisation"]["hand_eye_condition"] = r.tip_localisation;
  j["tip_localisation"]["calibration_positions"] = TipJson(r.tip_calibration_positions);
  j["tip_localisation"]["calibration_positions"]["condition"] = "bead";
  j["tip_localisation"]["what"] =
      "tool point located in the rendered stereo images (bead: core/calib/tool_tip_detector.h, "
      "bead centre; marker_free: core/calib/tool_joint_localizer.h, distal joint; annotator: "
      "the joint's true projection plus isotropic Gaussian click noise): px = |located - true "
      "projection| per image point; mm = |triangulated with the calibrated rig - true position|";
  // Every hand-eye condition: tip-localisation error and the transform error per PSM, and
  // whether the goal (transform error <= 0.5 mm) holds for both arms.
  for (const auto& [cond, arms] : r.hand_eye_conditions) {
    json& jc = j["hand_eye_conditions"][cond];
    bool goal = true;
    for (size_t a = 0; a < arms.size(); ++a) {
      const auto& h = arms[a];
      json failures = json::object();
      for (const auto& [why, n] : h.failures) failures[why] = n;
      jc[fmt::format("psm{}", a + 1)] = {{"positions", h.positions},
                                         {"renders", h.renders},
                                         {"tip", TipJson(h.tip)},
                                         {"failures_per_image", failures},
                                         {"transform_error_mm", h.transform_error_mm},
                                         {"max_transform_error_mm", h.max_transform_error_mm},
                                         {"residual_mm", h.residual_mm},
                                         {"rms_reprojection_px", h.rms_reprojection_px}};
      goal = goal && h.transform_error_mm <= 0.5;
    }
    jc["transform_error_le_0_5_mm"] = goal;
    j["tip_localisation"]["conditions"][cond] = {{"psm1", TipJson(arms[0].tip)},
                                                 {"psm2", TipJson(arms[1].tip)}};
  }
  j["depth_perception"] = r.depth_perception;
  j["calibration_tool_source"] = r.calibration_tool_source;
  j["calibration_targets_skipped"] = r.calibration_targets_skipped;
  j["renders"] = r.renders;
  j["gl_renderer"] = r.gl_renderer;
  {
    const auto& c = r.endoscope_calibration;
    j["endoscope_calibration"] = {{"views_used", c.result.views_used},
                                  {"views_skipped", c.result.views_skipped},
                                  {"rms_left_px", c.result.rms_left_px},
                                  {"rms_right_px", c.result.rms_right_px},
                                  {"rms_stereo_px", c.result.rms_stereo_px},
                                  {"fx_error_px", c.fx_error_px},
                                  {"cx_error_px", c.cx_error_px},
                                  {"cy_error_px", c.cy_error_px},
                                  {"baseline_error_mm", c.baseline_error_mm},
                                  {"t_error_mm", c.t_error_mm},
                                  {"rotation_error_deg", c.rotation_error_deg}};
  }
  // Per depth-perception condition (participants split by their depth-test error).
  j["conditions"]["depth_perception"]["accurate_max_mm"] = r.accurate_depth_perception_max_mm;
  for (const std::string cond : {"accurate", "inaccurate"}) {
    json& jc = j["conditions"]["depth_perception"][cond];
    std::vector<int> who;
    for (size_t i = 0; i < r.depth_condition.size(); ++i)
      if (r.depth_condition[i] == cond) who.push_back(static_cast<int>(i));
    jc["participants"] = who;
    for (const auto& m : Gaze3dMethods()) {
      std::vector<double> v;
      for (const auto& t : Gaze3dTests())
        for (int i : who) v.push_back(r.per_participant_mm.at(m).at(t)[i]);
      jc["methods"][m]["combined"] = StatJson(v);
    }
  }
  j["scene_images"] = image_files;
  std::vector<double> depth_all;
  std::map<double, std::vector<double>> depth_by;
  for (const auto& d : r.depth_test) {
    depth_all.push_back(d.error_mm);
    depth_by[d.depth_mm].push_back(d.error_mm);
  }
  j["depth_test"] = StatJson(depth_all);
  for (const auto& [z, v] : depth_by)
    j["depth_test"]["per_depth"][fmt::format("{:g}", z)] = StatJson(v);
  for (const auto& [m, tests] : ThesisTable43())
    for (const auto& [t, f] : tests)
      j["thesis"]["methods"][m][t] = {{"mean_mm", f.mean_mm}, {"sd_mm", f.sd_mm}};
  for (const auto& [name, t] : ThesisTTests())
    j["thesis"]["t_tests"][name] = {{"df", t.df}, {"t", t.t}, {"p_one_sided", t.p}};
  j["thesis"]["hand_eye"] = {{"psm1", {{"residual_mm", 1.85}}}, {"psm2", {{"residual_mm", 2.05}}}};
  j["thesis"]["depth_test"] = {{"mean_mm", 6.20}, {"sd_mm", 3.60}};
  Open(out / "summary.json") << j.dump(2) << '\n';

  // --- box plots (figures 4.11, 4.12) ------------------------------------------------------
  bool plots_ok = false;
  if (options.plots) {
    {
      auto f = Open(out / "fig_4_11.dat");
      f << "# one_step_manual one_step_automated two_step_manual two_step_automated "
           "ray_map_manual ray_map_automated ray_map_dt_manual ray_map_dt_automated "
           "(per-participant mean error, mm)\n";
      for (int i = 0; i < r.participants; ++i) {
        for (const auto& m : Gaze3dMethods())
          for (const auto& t : Gaze3dTests()) f << r.per_participant_mm.at(m).at(t)[i] << ' ';
        f << '\n';
      }
      auto g = Open(out / "fig_4_12.dat");
      g << "# one_step two_step ray_map ray_map_dt (manual then automated, per participant, "
           "mm)\n";
      for (const auto& t : Gaze3dTests())
        for (int i = 0; i < r.participants; ++i) {
          for (const auto& m : Gaze3dMethods()) g << r.per_participant_mm.at(m).at(t)[i] << ' ';
          g << '\n';
        }
    }
    {
      auto gp = Open(out / "plots.gp");
      gp << "set terminal pngcairo size 900,520 font ',11'\n"
            "set style data boxplot\nset style fill solid 0.3 border -1\n"
            "set boxwidth 0.5\nset ylabel '3D gaze error (mm)'\nset grid ytics\n"
            "set yrange [0:*]\nunset key\n"
            "set output 'fig_4_11.png'\n"
            "set title 'Manual vs automated robot control (cf. thesis fig 4.11)'\n"
            "set xtics (\"one-step\\nmanual\" 1, \"one-step\\nautomated\" 2, \"two-step\\nmanual\" "
            "3, "
            "\"two-step\\nautomated\" 4, \"ray MAP\\nmanual\" 5, \"ray MAP\\nautomated\" 6, "
            "\"ray MAP+DT\\nmanual\" 7, \"ray MAP+DT\\nautomated\" 8)\n"
            "set xrange [0.5:8.5]\n"
            "plot for [i=1:8] 'fig_4_11.dat' using (i):i\n"
            "set output 'fig_4_12.png'\n"
            "set title 'Calibration methods, manual and automated tests (cf. thesis fig 4.12)'\n"
            "set xtics ('one-step' 1, 'two-step' 2, 'ray MAP' 3, 'ray MAP+DT' 4)\n"
            "set xrange [0.5:4.5]\n"
            "plot for [i=1:4] 'fig_4_12.dat' using (i):i\nunset output\n";
    }
    const std::string cmd =
        fmt::format("cd '{}' && gnuplot plots.gp > gnuplot.log 2>&1", fs::absolute(out).string());
    plots_ok = std::system(cmd.c_str()) == 0 && fs::exists(out / "fig_4_11.png");
    if (!plots_ok) spdlog::warn("gnuplot failed (see {}/gnuplot.log): no PNG plots", out.string());
  }

  // --- index.html ----------------------------------------------------------------------------
  auto h = Open(out / "index.html");
  h << "<!doctype html><html><head><meta charset='utf-8'><title>3D gaze study</title>"
       "<style>body{font-family:sans-serif;max-width:960px;margin:auto}table{border-collapse:"
       "collapse}td,th{border:1px solid #999;padding:3px 8px;text-align:right}</style></head><body>"
    << fmt::format(
           "<h1>3D gaze accuracy study (thesis 4.3-4.7)</h1><p>{} synthetic participants, "
           "seed {}; {} estimates invalid (skipped). Conditions: depth perception {}, hand-eye "
           "tip localisation {}.</p>",
           r.participants, r.seed, r.invalid_samples, r.depth_perception, r.tip_localisation)
    << "<h2>Table 4.3: 3D gaze error (mm)</h2><p>Mean &plusmn; sd over participants of each "
       "participant's mean error on the test board.</p><table><tr><th>method</th><th>test</th>"
       "<th>ours</th><th>thesis</th></tr>";
  for (const auto& m : Gaze3dMethods())
    for (const std::string t : {"manual", "automated", "combined"}) {
      std::string thesis = "&mdash;";
      if (ThesisTable43().count(m)) {
        const auto& f = ThesisTable43().at(m).at(t);
        thesis = fmt::format("{:.2f} &plusmn; {:.2f}", f.mean_mm, f.sd_mm);
      }
      h << "<tr><td>" << m << "</td><td>" << t << "</td><td>" << Fmt(j["methods"][m][t])
        << "</td><td>" << thesis << "</td></tr>";
    }
  h << "</table><h2>Paired one-sided t-tests (&alpha; = 0.05)</h2><table><tr><th>H1</th><th>ours"
       "</th><th>thesis</th></tr>";
  for (const auto& [name, t] : r.t_tests) {
    std::string thesis = "&mdash;";
    if (ThesisTTests().count(name)) {
      const auto& f = ThesisTTests().at(name);
      thesis = fmt::format("t({}) = {:.4f}, p = {:.4f}", f.df, f.t, f.p);
    }
    const std::string ours = t ? fmt::format("t({}) = {:.4f}, p = {:.4f}{}", t->df, t->t,
                                             t->p_one_sided, t->significant ? " (significant)" : "")
                               : "undefined";
    h << "<tr><td>" << name << "</td><td>" << ours << "</td><td>" << thesis << "</td></tr>";
  }
  h << "</table><h2>Hand-eye calibration (4.5)</h2><p>Per tip-localisation condition (bead: "
       "green bead, core/calib/tool_tip_detector.h; marker_free: distal joint located without a "
       "marker, core/calib/tool_joint_localizer.h, tool in front of tissue; annotator: the "
       "joint clicked by hand, true projection plus Gaussian click noise). The study uses "
    << r.tip_localisation
    << ".</p><table><tr><th>condition</th><th>PSM</th><th>positions / renders</th><th>"
       "tip error mean / rms (px)</th><th>transform error mean / max (mm)</th><th>residual to "
       "triangulated tips (mm)</th><th>thesis (mm)</th></tr>";
  for (const auto& [cond, arms] : r.hand_eye_conditions)
    for (size_t a = 0; a < arms.size(); ++a)
      h << fmt::format(
          "<tr><td>{}</td><td>PSM {}</td><td>{} / {}</td><td>{:.3f} / {:.3f}</td><td>{:.3f} / "
          "{:.3f}</td><td>{:.3f}</td><td>{:.2f}</td></tr>",
          cond, a + 1, arms[a].positions, arms[a].renders, arms[a].tip.mean_px, arms[a].tip.rms_px,
          arms[a].transform_error_mm, arms[a].max_transform_error_mm, arms[a].residual_mm,
          a == 0 ? 1.85 : 2.05);
  h << "</table><p>The thesis figure is the residual to the triangulated tips; the transform "
       "error is against the true transform. "
    << fmt::format("({}, {} stereo pairs rendered in all).</p>", r.gl_renderer, r.renders)
    << "<h2>Tip localisation in the rendered images</h2><p>px against the renderer's true "
       "projection, mm after triangulation with the calibrated endoscope against the true "
       "position.</p><table><tr>"
       "<th>where</th><th>found</th><th>mean px</th><th>rms px</th><th>max px</th><th>mean mm"
       "</th><th>max mm</th><th>mean depth error mm</th></tr>";
  for (const auto& [cond, arms] : r.hand_eye_conditions)
    for (size_t a = 0; a < arms.size(); ++a)
      h << TipRow(fmt::format("hand-eye PSM {} ({})", a + 1, cond), arms[a].tip);
  h << TipRow("3D calibration positions (bead)", r.tip_calibration_positions)
    << TipRow("3D calibration positions", r.tip_calibration_positions)
    << fmt::format(
           "</table><p>3D calibration tool positions from: {}; {} calibration targets left out "
           "(tip not found).</p>",
           r.calibration_tool_source, r.calibration_targets_skipped);
  {
    const auto& c = r.endoscope_calibration;
    h << fmt::format(
        "<h2>Endoscope calibration from rendered checkerboards (3.6.2)</h2><p>{} views used, {} "
        "skipped; RMS {:.3f} / {:.3f} px (left / right), stereo {:.3f} px; worst |fx error| "
        "{:.2f} px, |cx| {:.2f} px, |cy| {:.2f} px; baseline error {:.3f} mm, |T - T_true| "
        "{:.3f} mm, R error {:.3f} deg.</p>",
        c.result.views_used, c.result.views_skipped, c.result.rms_left_px, c.result.rms_right_px,
        c.result.rms_stereo_px, c.fx_error_px, c.cx_error_px, c.cy_error_px, c.baseline_error_mm,
        c.t_error_mm, c.rotation_error_deg);
  }
  h << "<h2>By depth-perception condition</h2><p>"
    << fmt::format(
           "Participants whose mean depth-test error is at most {:.1f} mm are 'accurate'. Mean "
           "&plusmn; sd over participants and both tests (see conditions.csv).</p>",
           r.accurate_depth_perception_max_mm)
    << "<table><tr><th>method</th><th>accurate</th><th>inaccurate</th></tr>";
  for (const auto& m : Gaze3dMethods()) {
    h << "<tr><td>" << m << "</td>";
    for (const std::string cond : {"accurate", "inaccurate"}) {
      const json& s = j["conditions"]["depth_perception"][cond];
      h << "<td>"
        << (s["methods"][m]["combined"]["n"].get<int>() > 0
                ? Fmt(s["methods"][m]["combined"]) +
                      fmt::format(" ({} participants)", s["participants"].size())
                : std::string("none"))
        << "</td>";
    }
    h << "</tr>";
  }
  h << "</table>";
  if (!image_files.empty()) {
    h << "<h2>Scene views with the estimated gaze (cf. figure 5.3)</h2><p>Participant 0, left "
         "endoscope image: the tool held at the centre target, white crosses = true targets, "
         "circles = each method's mean estimate (red one-step, blue two-step, yellow ray MAP, "
         "magenta ray MAP with the depth test), "
         "lines from the truth.</p>";
    for (const auto& f : image_files)
      h << "<p><a href='" << f << "'><img src='" << f << "' alt='" << f << "' width='900'></a></p>";
  }
  h << "<h2>Depth-perception test (4.6)</h2>"
       "<table><tr><th>depth</th><th>ours (mm)</th><th>thesis (mm)</th></tr>";
  for (const auto& [z, v] : depth_by)
    h << "<tr><td>" << z << " mm</td><td>" << Fmt(StatJson(v)) << "</td><td></td></tr>";
  h << "<tr><td>all</td><td>" << Fmt(j["depth_test"]) << "</td><td>6.20 &plusmn; 3.60</td></tr>"
    << "</table>";
  if (plots_ok)
    h << "<h2>Box plots</h2><img src='fig_4_11.png' alt='fig 4.11'><img src='fig_4_12.png' "
         "alt='fig 4.12'>";
  h << "<h2>Data</h2><ul><li><a href='summary.json'>summary.json</a></li><li><a "
       "href='samples.csv'>samples.csv</a> (every estimate)</li><li><a href='per_participant.csv'>"
       "per_participant.csv</a></li><li><a href='depth_test.csv'>depth_test.csv</a></li><li><a "
       "href='hand_eye.csv'>hand_eye.csv</a></li><li><a href='conditions.csv'>conditions.csv</a>"
       "</li></ul></body></html>\n";
  spdlog::info("3D gaze study: {} participants, report in {}", r.participants, out.string());
  for (const auto& m : Gaze3dMethods())
    spdlog::info("  {:9s} manual {} | automated {} mm", m,
                 fmt::format("{:.2f}", j["methods"][m]["manual"]["mean_mm"].get<double>()),
                 fmt::format("{:.2f}", j["methods"][m]["automated"]["mean_mm"].get<double>()));
  return 0;
}

}  // namespace purkinje::eval
