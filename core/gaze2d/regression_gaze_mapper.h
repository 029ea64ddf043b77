// Regression mappings from the pupil-glint vector to the screen, behind GazeMapper:
//  - the thesis pipeline: second-order polynomial (eq 3.24-3.26), vector to glint g0, head
//    depth compensation by the glint-distance ratio (eq 3.27), plain least squares;
//  - a stronger regression: third-order polynomial on the compensated vector to the glint
//    centroid, ridge-regularised, with lambda chosen by leave-one-target-out cross-validation
//    (each target's samples are held out in turn, the others fit, the held-out target's error
//    measured; the lambda with the least mean error wins, ties to the larger lambda).
// Both are the same class with different options (scenes/tracker/gaze2d.yaml, `mappings`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/config/yaml_config.h"
#include "core/gaze2d/gaze_mapper.h"
#include "core/gaze2d/head_compensation.h"
#include "core/gaze2d/polynomial_gaze_map.h"

namespace purkinje {

struct RegressionMapperOptions {
  int order = 2;
  GlintReference glint_reference = GlintReference::kFirst;
  bool head_compensation = true;  // eq 3.27
  /// Fixed ridge lambda (per sample, normalised units); ignored when lambda_grid is non-empty.
  double ridge_lambda = 0.0;
  /// Candidate lambdas for leave-one-target-out cross-validation; empty = use ridge_lambda.
  std::vector<double> lambda_grid;
  double max_condition = 1e7;

  /// The thesis configuration (order 2, g0, eq 3.27, no regularisation).
  static RegressionMapperOptions Thesis();
  /// Third order, glint centroid, eq 3.27, lambda in 1e-7..1e-1 by cross-validation.
  static RegressionMapperOptions RidgeCubic();
  /// Reads {order, glint_reference: first|mean, head_compensation, ridge_lambda, lambda_grid,
  /// max_condition}; throws ConfigError naming the field.
  static RegressionMapperOptions FromConfig(const ConfigNode& node);
  nlohmann::json ToJson() const;
  /// Throws std::runtime_error naming the field on a malformed object.
  static RegressionMapperOptions FromJson(const nlohmann::json& j);
};

class RegressionGazeMapper : public GazeMapper {
 public:
  explicit RegressionGazeMapper(RegressionMapperOptions options);

  std::string Kind() const override { return "polynomial"; }
  MapperFitReport Fit(const std::vector<CalibrationPoint>& points) override;
  bool IsFitted() const override { return map_.has_value(); }
  std::optional<Eigen::Vector2d> Map(const EyeFeatures& frame) const override;
  nlohmann::json ToJson() const override;
  std::unique_ptr<GazeMapper> CloneUnfitted() const override;
  /// Rebuilds a fitted mapper from ToJson(); throws std::runtime_error naming the field.
  static std::unique_ptr<RegressionGazeMapper> FromJson(const nlohmann::json& j);

  /// The feature the polynomial sees for a frame (compensated or raw pupil-glint vector).
  std::optional<Eigen::Vector2d> Feature(const EyeFeatures& frame) const;
  const RegressionMapperOptions& options() const { return options_; }
  const std::optional<PolynomialGazeMap>& map() const { return map_; }
  double chosen_lambda() const { return chosen_lambda_; }

 private:
  RegressionMapperOptions options_;
  std::optional<GlintGeometry> glints_;
  std::optional<PolynomialGazeMap> map_;
  double chosen_lambda_ = 0;
};

}  // namespace purkinje
