#include "walls/PrescribedMotion.hpp"

#include "io/Dictionary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <fstream>
#include <numbers>
#include <sstream>

namespace sph {

namespace {

// Index k of the table segment [t_k, t_k+1] holding t, and the local offset t - t_k.
std::pair<std::size_t, double> locate(const std::vector<double>& t, double time) {
  if (time <= t.front()) return {0, 0.0};
  auto it = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t k = static_cast<std::size_t>(it - t.begin()) - 1;
  return {k, time - t[k]};
}

} // namespace

template <int Dim>
PrescribedMotion<Dim> PrescribedMotion<Dim>::fromDictionary(const Dictionary& dict,
                                                            const std::filesystem::path& caseRoot) {
  dict.getChoice("type", {"table"});
  const std::string file = dict.get<std::string>("file");
  const std::string quantity =
      dict.getChoice("quantity", {"displacement", "velocity"}, "displacement");
  Vec3 origin = Vec3::Zero(), axis = Vec3::UnitZ();
  if constexpr (Dim == 2) {
    const Vec<2> o = dict.get<Vec<2>>("origin", Vec<2>::Zero());
    origin << o[0], o[1], 0.0;
  } else {
    origin = dict.get<Vec<3>>("origin", Vec3::Zero());
    axis = dict.get<Vec<3>>("axis", Vec3::UnitZ());
    if (axis.norm() == 0) dict.error("axis", "the rotation axis must not be zero");
    axis.normalize();
  }

  const std::filesystem::path path = caseRoot / file;
  std::ifstream in(path);
  if (!in) dict.error("file", "cannot open motion table '" + path.string() + "'");
  std::vector<double> t, angle;
  std::vector<VecD> d;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    line = line.substr(0, line.find('#'));
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    std::vector<double> v;
    double x;
    while (row >> x)
      v.push_back(x);
    if (!row.eof())
      throw InputError(path.string() + ":" + std::to_string(lineNo) + ": not a number");
    if (v.empty()) continue;
    if (v.size() != Dim + 1 && v.size() != Dim + 2)
      throw InputError(path.string() + ":" + std::to_string(lineNo) + ": expected " +
                       std::to_string(Dim + 1) + " or " + std::to_string(Dim + 2) +
                       " columns (t, " + (Dim == 2 ? "x y" : "x y z") + " [, angle]), got " +
                       std::to_string(v.size()));
    if (!t.empty() && v[0] <= t.back())
      throw InputError(path.string() + ":" + std::to_string(lineNo) + ": times must increase");
    t.push_back(v[0]);
    VecD di;
    for (int k = 0; k < Dim; ++k)
      di[k] = v[1 + k];
    d.push_back(di);
    angle.push_back(v.size() == Dim + 2 ? v[Dim + 1] * std::numbers::pi / 180.0 : 0.0);
  }
  if (t.empty()) throw InputError(path.string() + ": the motion table is empty");

  if (quantity == "displacement") return fromDisplacements(t, d, angle, origin, axis);

  // Velocity table: integrate the piecewise-linear velocity exactly (trapezoidal per segment).
  PrescribedMotion m;
  m.fromVelocity_ = true;
  m.t_ = t;
  m.v_ = d;
  m.w_ = angle;
  m.d_.assign(t.size(), VecD::Zero());
  m.a_.assign(t.size(), 0.0);
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double h = t[k] - t[k - 1];
    m.d_[k] = m.d_[k - 1] + 0.5 * h * (d[k - 1] + d[k]);
    m.a_[k] = m.a_[k - 1] + 0.5 * h * (angle[k - 1] + angle[k]);
  }
  m.origin_ = origin;
  m.axis_ = axis;
  return m;
}

template <int Dim>
PrescribedMotion<Dim>
PrescribedMotion<Dim>::fromDisplacements(std::vector<double> t, std::vector<VecD> d,
                                         std::vector<double> angle, const Vec3& origin,
                                         const Vec3& axis) {
  PrescribedMotion m;
  m.t_ = std::move(t);
  m.d_ = std::move(d);
  m.a_ = std::move(angle);
  m.origin_ = origin;
  m.axis_ = axis.normalized();
  // Slopes of the linear displacement, per segment (stored at its start knot).
  const std::size_t n = m.t_.size();
  m.v_.assign(n, VecD::Zero());
  m.w_.assign(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double h = m.t_[k + 1] - m.t_[k];
    m.v_[k] = (m.d_[k + 1] - m.d_[k]) / h;
    m.w_[k] = (m.a_[k + 1] - m.a_[k]) / h;
  }
  return m;
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::translation(double time) const {
  const auto [k, s] = locate(t_, time);
  if (!fromVelocity_) {
    if (k + 1 >= t_.size() || time <= t_.front())
      return time <= t_.front() ? d_.front() : d_.back();
    return d_[k] + s * v_[k];
  }
  if (time <= t_.front()) return d_.front();
  if (k + 1 >= t_.size()) return d_.back() + s * v_.back();
  const double h = t_[k + 1] - t_[k];
  return d_[k] + s * v_[k] + 0.5 * s * s * (v_[k + 1] - v_[k]) / h;
}

template <int Dim>
double PrescribedMotion<Dim>::angle(double time) const {
  const auto [k, s] = locate(t_, time);
  if (!fromVelocity_) {
    if (time <= t_.front()) return a_.front();
    if (k + 1 >= t_.size()) return a_.back();
    return a_[k] + s * w_[k];
  }
  if (time <= t_.front()) return a_.front();
  if (k + 1 >= t_.size()) return a_.back() + s * w_.back();
  const double h = t_[k + 1] - t_[k];
  return a_[k] + s * w_[k] + 0.5 * s * s * (w_[k + 1] - w_[k]) / h;
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::velocity(double time) const {
  const auto [k, s] = locate(t_, time);
  if (!fromVelocity_) {
    if (time < t_.front() || k + 1 >= t_.size()) return VecD::Zero();
    return v_[k];
  }
  if (time < t_.front()) return VecD::Zero(); // at rest before the table starts
  if (k + 1 >= t_.size()) return v_.back();
  return v_[k] + s * (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::acceleration(double time) const {
  const auto [k, s] = locate(t_, time);
  if (!fromVelocity_ || time < t_.front() || k + 1 >= t_.size()) return VecD::Zero();
  return (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
}

template <int Dim>
double PrescribedMotion<Dim>::angularVelocity(double time) const {
  const auto [k, s] = locate(t_, time);
  if (!fromVelocity_) {
    if (time < t_.front() || k + 1 >= t_.size()) return 0.0;
    return w_[k];
  }
  if (time < t_.front()) return 0.0;
  if (k + 1 >= t_.size()) return w_.back();
  return w_[k] + s * (w_[k + 1] - w_[k]) / (t_[k + 1] - t_[k]);
}

template <int Dim>
double PrescribedMotion<Dim>::angularAcceleration(double time) const {
  const auto [k, s] = locate(t_, time);
  if (!fromVelocity_ || time < t_.front() || k + 1 >= t_.size()) return 0.0;
  return (w_[k + 1] - w_[k]) / (t_[k + 1] - t_[k]);
}

template <int Dim>
std::optional<double> PrescribedMotion<Dim>::restTime() const {
  if (fromVelocity_ && (v_.back() != VecD::Zero() || w_.back() != 0.0)) return std::nullopt;
  return t_.back();
}

template <int Dim>
typename PrescribedMotion<Dim>::Rotation PrescribedMotion<Dim>::rotation(double a) const {
  if constexpr (Dim == 2)
    return Rotation(std::cos(a), std::sin(a));
  else
    return Eigen::AngleAxisd(a, axis_).toRotationMatrix();
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::rotate(const VecD& x, const Rotation& r) const {
  if constexpr (Dim == 2) {
    const double c = r[0], s = r[1];
    return VecD(c * x[0] - s * x[1], s * x[0] + c * x[1]);
  } else {
    return r * x;
  }
}

template <int Dim>
typename PrescribedMotion<Dim>::Interval PrescribedMotion<Dim>::interval(double t0,
                                                                         double t1) const {
  Interval m;
  m.centre = origin_.template head<Dim>();
  m.shift0 = translation(t0);
  m.shift1 = translation(t1);
  m.centreShift1 = m.centre + m.shift1;
  m.undo0 = rotation(-angle(t0));
  m.do1 = rotation(angle(t1));
  m.velocity1 = velocity(t1);
  m.acceleration1 = acceleration(t1);
  m.omega1 = angularVelocity(t1);
  m.alpha1 = angularAcceleration(t1);
  return m;
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::move(const Interval& m, const VecD& x) const {
  // T(t0)^-1 x = c + R(-a0) (x - c - d0), then T(t1) y = c + d1 + R(a1) (y - c).
  const VecD y = m.centre + rotate(x - m.centre - m.shift0, m.undo0);
  return m.centreShift1 + rotate(y - m.centre, m.do1);
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::pointVelocity(const Interval& m, const VecD& x) const {
  const VecD r = x - m.centre - m.shift1;
  if constexpr (Dim == 2)
    return m.velocity1 + m.omega1 * VecD(-r[1], r[0]);
  else
    return m.velocity1 + m.omega1 * axis_.cross(r);
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::pointAcceleration(const Interval& m, const VecD& x) const {
  // a + alpha x r + omega x (omega x r), on the segment that starts at or before `time`: the
  // tables' velocities are piecewise linear, so this is exact inside a segment. A kink of a
  // displacement table (a jump of velocity) has no finite acceleration and gets none: a
  // finite difference across it would turn a knot that a step starts on into a spike of dv
  // over the difference's width in the wall's pressure extrapolation.
  const VecD r = x - m.centre - m.shift1;
  const double w = m.omega1, alpha = m.alpha1;
  if constexpr (Dim == 2)
    return m.acceleration1 + alpha * VecD(-r[1], r[0]) - w * w * r;
  else
    return m.acceleration1 + alpha * axis_.cross(r) + w * w * axis_.cross(axis_.cross(r));
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::move(const VecD& x, double t0, double t1) const {
  return move(interval(t0, t1), x);
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::pointVelocity(const VecD& x, double time) const {
  return pointVelocity(interval(time, time), x);
}

template <int Dim>
Vec<Dim> PrescribedMotion<Dim>::pointAcceleration(const VecD& x, double time) const {
  return pointAcceleration(interval(time, time), x);
}

template class PrescribedMotion<2>;
template class PrescribedMotion<3>;

} // namespace sph
