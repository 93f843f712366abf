#pragma once
// Contact pressure under one brake pad: a rigid backplate on an elastic (Winkler) lining,
// pressed against the disc face as that face is at the moment (issue 4; NOTES §3).
//
// Pad frame. The pad face is an annular sector r_i <= r <= r_o, -theta_lead <= psi <= theta_trail,
// where psi is the angle from the pad centre line measured in the direction of disc rotation
// (so the leading edge, where disc material enters the pad, is at psi = -theta_lead). A disc
// point seen at pad angle psi when the pad centre line is at disc-frame angle a has the
// disc-frame angle phi = a - psi (the disc-frame angle under a fixed rig point grows with time,
// docs/formats.md). Cartesian pad coordinates: x_t = r sin(psi) (tangential, rotation
// direction), x_r = r cos(psi) (radial, along the centre line).
//
// Model. The face is sampled by n_radial x n_circumferential stations (cell centres of an
// (r, psi) grid; weights = exact cell areas, so sum A_j = pad area). Station j sees the disc
// face protrusion s_j [m] (how far the face stands towards the pad; larger -> more compressed
// lining). The backplate is rigid with three degrees of freedom q = (w, beta_t, beta_r): its
// approach towards the disc and its tilts, so that the lining compression is
//   delta_j = s_j + w + beta_t (x_tj - x_t0) + beta_r (x_rj - x_r0),
// with (x_t0, x_r0) the load point (piston centre for the inner pad, finger contact centroid for
// the outer pad; default the centroid of the face). The lining is a unilateral Winkler
// foundation, p_j = k_f max(0, delta_j), k_f = E_l / t_l (or the constrained modulus / t_l).
// Equilibrium of the plate under the clamp force F applied at the load point (no moment there):
//   sum_j p_j A_j = F,  sum_j p_j A_j (x_tj - x_t0) = 0,  sum_j p_j A_j (x_rj - x_r0) = 0.
// These are the stationarity conditions of the convex, piecewise-quadratic potential
//   Phi(q) = sum_j A_j k_f / 2 max(0, delta_j(q))^2 - F w,
// which is coercive when the load point lies strictly inside the face. solve() minimises Phi by
// a damped semismooth Newton method: Newton steps on the current quadratic piece (generalised
// Hessian on the active set {delta_j > 0}), Levenberg-Marquardt damping in the metric of the
// full-contact Hessian where the piece is ill-posed (nearly collinear contact, e.g. a saddle-
// shaped face touching at two opposite edges), and an exact line search (phi along a direction
// is convex piecewise quadratic: its minimiser follows from walking the sorted breakpoints).
// Phi decreases monotonically, and the iteration ends when the minimiser of the current piece
// reproduces its own active set (then the equations hold to round-off) or the gradient is at
// round-off. A bounded iteration count guards it: NumericalError, never a hang.
#include "fe_thermal/material_properties.h"

#include "common/parameter_handler.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace fe_thermal {

/// Which pad: inner = piston side (inboard face), outer = finger side (outboard face).
enum class PadSide { inner, outer };

/// A point on the pad face in Cartesian pad coordinates [m] (see pad_contact_model.h).
struct PadPoint {
  double tangential_m = 0.0; ///< x_t, positive towards the trailing edge
  double radial_m = 0.0;     ///< x_r, distance from the disc axis along the pad centre line
};

/// The pad's answer to one disc-face shape.
struct PadContactSolution {
  std::vector<double> pressure_Pa; ///< per station, >= 0
  double approach_m = 0.0;         ///< w: rigid approach of the backplate at the load point
  double tilt_tangential = 0.0;    ///< beta_t [m/m]: d(compression)/d x_t
  double tilt_radial = 0.0;        ///< beta_r [m/m]: d(compression)/d x_r
  double contact_fraction = 0.0;   ///< area fraction with p > 0, in [0, 1]
  unsigned n_iterations = 0;       ///< Newton iterations used
  PadPoint load_point;             ///< where the clamp force acted

  /// Lining compression for a point with protrusion s [m] at pad point x [m].
  double compression(double protrusion_m, const PadPoint& x) const {
    return protrusion_m + approach_m +
           tilt_tangential * (x.tangential_m - load_point.tangential_m) +
           tilt_radial * (x.radial_m - load_point.radial_m);
  }
};

class PadContactModel {
public:
  enum class Foundation { winkler, constrained };

  struct Geometry {
    double inner_radius_m = 0.066;
    double outer_radius_m = 0.120;
    /// Half-angles of the face, ahead of and behind the centre line [rad]. Default: the paper's
    /// L5 = 64 mm (centre line to leading/trailing edge) as an arc at R_e = 95.7 mm.
    double leading_angle_rad = 0.064 / 0.0957;
    double trailing_angle_rad = 0.064 / 0.0957;
  };

  struct Options {
    Geometry geometry;
    double lining_thickness_m = 0.010;
    Foundation foundation = Foundation::winkler;
    unsigned n_radial = 8;
    unsigned n_circumferential = 32;
    /// Offset of the load point from the face centroid [m] (tangential, radial).
    double load_offset_tangential_m = 0.0;
    double load_offset_radial_m = 0.0;
    unsigned max_iterations = 100;
  };

  /// lining: its E (and nu for the constrained modulus). InputError for an inconsistent
  /// geometry, a non-positive thickness, or a load point not strictly inside the face.
  PadContactModel(const Options& options, const SolidProperties& lining);

  // ---- geometry and discretisation
  std::size_t n_stations() const { return area_.size(); }
  /// The station grid: station i * n_circumferential() + j is radial cell i, angular cell j
  /// (from the leading edge).
  unsigned n_radial() const { return options_.n_radial; }
  unsigned n_circumferential() const { return options_.n_circumferential; }
  /// Station j as a pad point, its polar coordinates and its area [m^2].
  const PadPoint& station(std::size_t j) const { return station_[j]; }
  double station_radius(std::size_t j) const { return radius_[j]; }
  double station_angle(std::size_t j) const { return angle_[j]; } ///< psi [rad]
  double station_area(std::size_t j) const { return area_[j]; }
  double area() const { return total_area_; } ///< pad face area [m^2]
  const Geometry& geometry() const { return options_.geometry; }
  /// Angular extent of the face (theta_lead + theta_trail) / 2 pi: the fraction of a revolution
  /// a disc point spends under the pad, also A_pad / A_swept annulus.
  double swept_area_fraction() const;
  /// Area centroid of the stations (the default load point). Its radial coordinate is the
  /// centroid's distance from the axis, r cos(psi) averaged: less than the mean radius by about
  /// sin(a)/a for a pad of half-angle a.
  const PadPoint& centroid() const { return centroid_; }
  /// The area-mean radius of the stations, sum a_j r_j / A [m]: the arm of the friction torque
  /// (and the mean sliding speed over omega) of a uniform pressure, 2/3 (r_o^3 - r_i^3) /
  /// (r_o^2 - r_i^2) for the annular-sector face.
  double mean_radius_m() const { return mean_radius_; }
  const PadPoint& load_point() const { return load_point_; }
  /// Is the polar point (r, psi) on the pad face (closed set)?
  bool contains(double r_m, double psi_rad) const;
  static PadPoint to_pad_point(double r_m, double psi_rad);

  /// Lining foundation modulus k_f [N/m^3] = (E or constrained modulus) / t_l.
  double foundation_modulus() const { return k_f_; }

  // ---- the contact problem
  /// Pressure per station for protrusion s_j [m] (size n_stations()) and clamp force F [N] > 0
  /// at the model's load point (or the given one). Post: p >= 0, sum p A = F and zero moment
  /// about the load point to ~1e-12 relative. NumericalError if the Newton iteration does not
  /// converge within max_iterations; InputError for F <= 0, a wrong size or a non-finite s.
  PadContactSolution solve(const std::vector<double>& protrusion_m, double clamp_force_N) const;
  PadContactSolution solve(const std::vector<double>& protrusion_m,
                           double clamp_force_N,
                           const PadPoint& load_point) const;
  /// The pointwise pressure k_f max(0, compression) of a solution at any point of the face
  /// with protrusion s there [Pa] (0 outside the face): lets the sweep evaluate the pressure
  /// exactly at disc-grid points instead of interpolating between stations.
  double pressure_at(const PadContactSolution& solution,
                     double protrusion_m,
                     double r_m,
                     double psi_rad) const;
  /// Resultant force and moments about the solution's load point of a station pressure field:
  /// (sum p A, sum p A dx_t, sum p A dx_r) [N, N m, N m]. For tests and reports.
  Eigen::Vector3d resultant(const PadContactSolution& solution) const;

  /// Declares subsection "Pad contact" (geometry, lining, stations, the load point of each
  /// pad). Defaults as documented in docs/fe_thermal-physics.md.
  static void declare_parameters(common::ParameterHandler& prm);
  /// The model of one pad; lining from MaterialProperties.
  static PadContactModel
  from_parameters(common::ParameterHandler& prm, const SolidProperties& lining, PadSide side);

private:
  Options options_;
  double k_f_;
  std::vector<PadPoint> station_;
  std::vector<double> radius_, angle_, area_;
  double total_area_;
  PadPoint centroid_, load_point_;
  double mean_radius_ = 0.0;
};

} // namespace fe_thermal
