#include "core/gaze3d/depth_model.h"

#include <Eigen/Dense>

namespace purkinje {

Eigen::VectorXd DepthModel::Terms(DepthModelForm form, const StereoPog& pog) {
  const double dx = pog.DisparityPx();     // eq 3.34 (right minus left)
  const Eigen::Vector2d m = pog.MeanPx();  // eq 3.35, 3.36
  Eigen::VectorXd t(TermCount(form));
  if (form == DepthModelForm::kSevenTerm) {
    t << dx * dx, dx, m.x() * m.x(), m.y() * m.y(), m.x(), m.y(), 1.0;  // eq 3.39
  } else {
    t << dx * dx, dx, m.y() * m.y(), m.y(), 1.0;  // eq 3.37
  }
  return t;
}

std::optional<DepthModel> DepthModel::Fit(DepthModelForm form, const std::vector<StereoPog>& pogs,
                                          const std::vector<double>& depth_mm) {
  const int k = TermCount(form);
  const size_t n = pogs.size();
  if (n < static_cast<size_t>(k) || depth_mm.size() != n) return std::nullopt;
  Eigen::MatrixXd A(n, k);
  Eigen::VectorXd z(n);
  for (size_t i = 0; i < n; ++i) {
    A.row(i) = Terms(form, pogs[i]).transpose();
    z(i) = depth_mm[i];
  }
  // Column scaling: pxmean^2 ~ 1e5 against 1; QR with column pivoting detects rank loss.
  Eigen::VectorXd scale = A.colwise().norm().transpose();
  for (int j = 0; j < k; ++j) {
    if (scale(j) <= 0) return std::nullopt;
    A.col(j) /= scale(j);
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(1e-10);
  if (qr.rank() < k) return std::nullopt;
  Eigen::VectorXd c = qr.solve(z);
  for (int j = 0; j < k; ++j) c(j) /= scale(j);
  return DepthModel(form, c);
}

}  // namespace purkinje
