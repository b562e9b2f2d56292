#pragma once
// Rigid prescribed motion of a wall patch (a piston, a slide box), from a table of time
// against translation and rotation angle, given as displacement or as velocity:
//   motion { type table; file "constant/pistonMotion.dat"; quantity displacement;
//            origin (0 0); axis (0 0 1); }
// File rows: t d_x d_y [d_z] [angle_deg]; '#' starts a comment; ',' or blanks separate.
// A velocity table (quantity velocity) gives v_x v_y [v_z] [omega_deg_per_s], linear in t,
// and is integrated exactly. Past the table's end the last displacement (or velocity) holds;
// before its first time the wall rests (at the first row's displacement, 0 for a velocity table).
#include "core/Types.hpp"

#include <filesystem>
#include <optional>
#include <type_traits>
#include <vector>

namespace sph {

class Dictionary;

template <int Dim>
class PrescribedMotion {
public:
  using VecD = Vec<Dim>;
  /// A rotation by an angle about the axis: its cosine and sine in 2D, its matrix in 3D.
  using Rotation = std::conditional_t<Dim == 2, Eigen::Vector2d, Eigen::Matrix3d>;

  static PrescribedMotion fromDictionary(const Dictionary& dict,
                                         const std::filesystem::path& caseRoot);
  /// From rows (t, translation..., angle in rad) of displacement.
  static PrescribedMotion fromDisplacements(std::vector<double> t, std::vector<VecD> d,
                                            std::vector<double> angle, const Vec3& origin,
                                            const Vec3& axis);

  VecD translation(double t) const;
  double angle(double t) const; // rad
  VecD velocity(double t) const;
  double angularVelocity(double t) const; // rad/s
  /// The slope of the velocity on the table's segment at t (zero for displacement tables,
  /// before the table and past its end).
  VecD acceleration(double t) const;
  double angularAcceleration(double t) const; // rad/s^2
  /// The table's last time when the wall rests from then on (a displacement table, or a
  /// velocity table ending at zero velocity); empty when it keeps moving past the table.
  std::optional<double> restTime() const;

  /// The motion's table look-ups and rotations of one move from t0 to t1, done once for all
  /// the points of a patch (walls/MovingWalls.hpp): its point functions below take the same
  /// operations as move, pointVelocity and pointAcceleration at t1, and give the same bits.
  struct Interval {
    VecD centre, shift0, centreShift1, shift1, velocity1, acceleration1;
    Rotation undo0, do1; // by -angle(t0) and angle(t1)
    double omega1 = 0.0, alpha1 = 0.0;
  };
  Interval interval(double t0, double t1) const;
  VecD move(const Interval& m, const VecD& x) const;
  VecD pointVelocity(const Interval& m, const VecD& x) const;
  VecD pointAcceleration(const Interval& m, const VecD& x) const;

  /// The position at t1 of the wall point that is at x at t0: T(t1) T(t0)^-1 x.
  VecD move(const VecD& x, double t0, double t1) const;
  /// Velocity at time t of the wall point now at x.
  VecD pointVelocity(const VecD& x, double t) const;
  /// Acceleration at time t of the wall point now at x (Adami's wall pressure uses it).
  VecD pointAcceleration(const VecD& x, double t) const;

private:
  Rotation rotation(double angle) const;
  VecD rotate(const VecD& x, const Rotation& r) const;

  // Knots of the displacement: value and slope at every table time; between knots the
  // displacement is the exact integral of the linear velocity (velocity tables) or linear.
  std::vector<double> t_;
  std::vector<VecD> d_, v_;
  std::vector<double> a_, w_;
  bool fromVelocity_ = false;
  Vec3 origin_ = Vec3::Zero(), axis_ = Vec3::UnitZ();
};

} // namespace sph
