#include "sim/dvrk/dh_chain.h"

#include <stdexcept>

namespace purkinje::sim {

DhChain DhChain::FromConfig(const ConfigNode& node) {
  const std::string conv = node.Get<std::string>("convention");
  DhConvention c;
  if (conv == "modified") {
    c = DhConvention::kModified;
  } else if (conv == "standard") {
    c = DhConvention::kStandard;
  } else {
    node["convention"].Fail("expected 'modified' or 'standard', got '" + conv + "'");
  }
  const ConfigNode links = node["links"];
  if (!links.IsSequence() || links.Size() == 0) links.Fail("expected a non-empty list of links");
  std::vector<DhLink> out;
  for (size_t i = 0; i < links.Size(); ++i) {
    const ConfigNode l = links.At(i);
    DhLink d;
    d.name = l.Get<std::string>("name");
    const std::string type = l.Get<std::string>("type");
    if (type == "prismatic") {
      d.prismatic = true;
    } else if (type != "revolute") {
      l["type"].Fail("expected 'revolute' or 'prismatic', got '" + type + "'");
    }
    d.alpha_rad = l.Get<double>("alpha_rad");
    d.a_mm = l.Get<double>("a_mm");
    d.theta_offset_rad = l.Get<double>("theta_offset_rad");
    d.d_offset_mm = l.Get<double>("d_offset_mm");
    d.q_min = l.Get<double>("q_min");
    d.q_max = l.Get<double>("q_max");
    if (d.q_min > d.q_max) l["q_max"].Fail("q_max is below q_min");
    out.push_back(d);
  }
  return DhChain(c, out);
}

Eigen::Isometry3d DhChain::LinkTransform(size_t i, double q) const {
  const DhLink& l = links_.at(i);
  const double theta = l.theta_offset_rad + (l.prismatic ? 0.0 : q);
  const double d = l.d_offset_mm + (l.prismatic ? q : 0.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (convention_ == DhConvention::kModified) {
    T.rotate(Eigen::AngleAxisd(l.alpha_rad, Eigen::Vector3d::UnitX()));
    T.translate(Eigen::Vector3d(l.a_mm, 0, 0));
    T.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
    T.translate(Eigen::Vector3d(0, 0, d));
  } else {
    T.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
    T.translate(Eigen::Vector3d(0, 0, d));
    T.translate(Eigen::Vector3d(l.a_mm, 0, 0));
    T.rotate(Eigen::AngleAxisd(l.alpha_rad, Eigen::Vector3d::UnitX()));
  }
  return T;
}

std::vector<Eigen::Isometry3d> DhChain::Frames(const Eigen::VectorXd& q) const {
  if (static_cast<size_t>(q.size()) != links_.size())
    throw std::invalid_argument("DhChain: expected " + std::to_string(links_.size()) +
                                " joint values, got " + std::to_string(q.size()));
  std::vector<Eigen::Isometry3d> frames;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < links_.size(); ++i) {
    T = T * LinkTransform(i, q(i));
    frames.push_back(T);
  }
  return frames;
}

Eigen::Isometry3d DhChain::Forward(const Eigen::VectorXd& q) const { return Frames(q).back(); }

bool DhChain::WithinLimits(const Eigen::VectorXd& q, double tol) const {
  if (static_cast<size_t>(q.size()) != links_.size()) return false;
  for (size_t i = 0; i < links_.size(); ++i)
    if (q(i) < links_[i].q_min - tol || q(i) > links_[i].q_max + tol) return false;
  return true;
}

}  // namespace purkinje::sim
