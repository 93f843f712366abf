#include "fe_thermal/pad_contact_model.h"

#include "common/stop_conditions.h"

#include "common/errors.h"
#include "common/parameters.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace fe_thermal {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180.0;
} // namespace

PadContactModel::PadContactModel(const Options& o, const SolidProperties& lining)
    : options_(o) {
  const Geometry& g = o.geometry;
  common::require(g.inner_radius_m > 0.0 && g.outer_radius_m > g.inner_radius_m,
                  common::cat("Pad contact: inner radius ", g.inner_radius_m * 1e3,
                              " mm must be > 0 and below the outer radius ", g.outer_radius_m * 1e3,
                              " mm"));
  common::require(g.leading_angle_rad >= 0.0 && g.trailing_angle_rad >= 0.0 &&
                      g.leading_angle_rad + g.trailing_angle_rad > 0.0 &&
                      g.leading_angle_rad + g.trailing_angle_rad < 2.0 * pi,
                  common::cat("Pad contact: leading/trailing half angles ",
                              g.leading_angle_rad / deg, "°/", g.trailing_angle_rad / deg,
                              "° must be >= 0 with a total in (0°, 360°)"));
  common::require(o.lining_thickness_m > 0.0,
                  common::cat("Pad contact/Lining thickness = ", o.lining_thickness_m * 1e3,
                              " mm: expected > 0"));
  common::require(o.n_radial >= 2 && o.n_circumferential >= 2,
                  common::cat("Pad contact: station grid ", o.n_radial, " x ", o.n_circumferential,
                              ": expected at least 2 x 2"));
  common::require(o.max_iterations >= 1, "Pad contact/Maximum iterations must be >= 1");
  common::require(lining.youngs_modulus > 0.0,
                  common::cat("Pad contact: lining Young's modulus ", lining.youngs_modulus,
                              " Pa: expected > 0"));
  const double modulus =
      o.foundation == Foundation::winkler ? lining.youngs_modulus : lining.constrained_modulus();
  k_f_ = modulus / o.lining_thickness_m;

  // Stations: centres of an (r, psi) grid; r at the area centroid of the radial cell
  // (2/3 (r2^3 - r1^3)/(r2^2 - r1^2)), weights the exact cell areas (r2^2 - r1^2) dpsi / 2.
  const double dr = (g.outer_radius_m - g.inner_radius_m) / o.n_radial;
  const double dpsi = (g.leading_angle_rad + g.trailing_angle_rad) / o.n_circumferential;
  total_area_ = 0.0;
  double sx = 0.0, sy = 0.0, sr = 0.0;
  for (unsigned i = 0; i < o.n_radial; ++i) {
    const double r1 = g.inner_radius_m + i * dr, r2 = r1 + dr;
    const double rc = 2.0 / 3.0 * (r2 * r2 * r2 - r1 * r1 * r1) / (r2 * r2 - r1 * r1);
    for (unsigned j = 0; j < o.n_circumferential; ++j) {
      const double psi = -g.leading_angle_rad + (j + 0.5) * dpsi;
      const double a = 0.5 * (r2 * r2 - r1 * r1) * dpsi;
      radius_.push_back(rc);
      angle_.push_back(psi);
      area_.push_back(a);
      station_.push_back(to_pad_point(rc, psi));
      total_area_ += a;
      sx += a * station_.back().tangential_m;
      sy += a * station_.back().radial_m;
      sr += a * rc;
    }
  }
  centroid_ = {sx / total_area_, sy / total_area_};
  mean_radius_ = sr / total_area_;
  load_point_ = {centroid_.tangential_m + o.load_offset_tangential_m,
                 centroid_.radial_m + o.load_offset_radial_m};
  // Coercivity of the potential needs the load point strictly inside the station region.
  const double r_lp = std::hypot(load_point_.tangential_m, load_point_.radial_m);
  const double psi_lp = std::atan2(load_point_.tangential_m, load_point_.radial_m);
  const double r_min = radius_.front(), r_max = radius_.back();
  const double psi_min = angle_.front(), psi_max = angle_.back();
  const bool inside = r_lp > r_min && r_lp < r_max && psi_lp > psi_min && psi_lp < psi_max;
  // Without an offset the load point is the centroid: a face so wide that its own centroid lies
  // off it (a sector of 2 x 179°: the centroid at 48 mm, inside the bore) is the half angles'
  // doing, not the offset the user never set (a sixth probe).
  common::require(
      inside || o.load_offset_tangential_m != 0.0 || o.load_offset_radial_m != 0.0,
      common::cat("Pad contact/Leading half angle = ", g.leading_angle_rad / deg,
                  "°, Trailing half angle = ", g.trailing_angle_rad / deg,
                  "°: a pad face spanning ", (g.leading_angle_rad + g.trailing_angle_rad) / deg,
                  "° has its area centroid, where the clamp force acts, at r = ", r_lp * 1e3,
                  " mm, psi = ", psi_lp / deg, "°, off the face itself (r in (", r_min * 1e3, ", ",
                  r_max * 1e3, ") mm, psi in (", psi_min / deg, ", ", psi_max / deg,
                  ")°): the pad could not be in equilibrium; expected a pad narrower "
                  "than about a half disc (the paper's: 2 x 38.3°)"));
  common::require(
      inside, common::cat("Pad contact: load point offset (", o.load_offset_tangential_m * 1e3,
                          ", ", o.load_offset_radial_m * 1e3,
                          ") mm from the centroid puts the clamp force at r = ", r_lp * 1e3,
                          " mm, psi = ", psi_lp / deg, "°, outside the pad's station region r in (",
                          r_min * 1e3, ", ", r_max * 1e3, ") mm, psi in (", psi_min / deg, ", ",
                          psi_max / deg, ")°: the pad could not be in equilibrium"));
}

PadPoint PadContactModel::to_pad_point(double r_m, double psi_rad) {
  return {r_m * std::sin(psi_rad), r_m * std::cos(psi_rad)};
}

double PadContactModel::swept_area_fraction() const {
  return (options_.geometry.leading_angle_rad + options_.geometry.trailing_angle_rad) / (2.0 * pi);
}

bool PadContactModel::contains(double r_m, double psi_rad) const {
  const Geometry& g = options_.geometry;
  const double eps = 1e-12;
  return r_m >= g.inner_radius_m * (1.0 - eps) && r_m <= g.outer_radius_m * (1.0 + eps) &&
         psi_rad >= -g.leading_angle_rad - eps && psi_rad <= g.trailing_angle_rad + eps;
}

PadContactSolution PadContactModel::solve(const std::vector<double>& s,
                                          double clamp_force_N) const {
  return solve(s, clamp_force_N, load_point_);
}

PadContactSolution PadContactModel::solve(const std::vector<double>& s,
                                          double clamp_force_N,
                                          const PadPoint& lp) const {
  const std::size_t n = n_stations();
  // Checked with plain branches: this runs ~10^5 times per coupling update, and a require()
  // would format its message even when the check passes.
  if (s.size() != n)
    throw common::InputError(common::cat("PadContactModel::solve: ", s.size(),
                                         " protrusion values for ", n, " stations"));
  if (!(std::isfinite(clamp_force_N) && clamp_force_N > 0.0))
    throw common::InputError(common::cat("PadContactModel::solve: clamp force ", clamp_force_N,
                                         " N: expected a finite value > 0"));
  for (std::size_t j = 0; j < n; ++j)
    if (!std::isfinite(s[j]))
      throw common::InputError(
          common::cat("PadContactModel::solve: protrusion at station ", j, " is ", s[j]));

  // Scaled unknowns z = (w, L beta_t, L beta_r) and rows b_j = (1, dx_t/L, dx_r/L), weights
  // a_j = A_j / A, load f = F / (k_f A) [m]: Phi / (k_f A) = sum a_j/2 max(0, s_j + b_j.z)^2 - f
  // z_0.
  const Geometry& g = options_.geometry;
  const double length = 0.5 * std::max(g.outer_radius_m - g.inner_radius_m,
                                       (g.leading_angle_rad + g.trailing_angle_rad) * 0.5 *
                                           (g.inner_radius_m + g.outer_radius_m));
  const double f = clamp_force_N / (k_f_ * total_area_);
  Eigen::MatrixXd b(n, 3);
  Eigen::VectorXd a(n), sv(n);
  for (std::size_t j = 0; j < n; ++j) {
    b(j, 0) = 1.0;
    b(j, 1) = (station_[j].tangential_m - lp.tangential_m) / length;
    b(j, 2) = (station_[j].radial_m - lp.radial_m) / length;
    a(j) = area_[j] / total_area_;
    sv(j) = s[j];
  }
  // A uniform shift c of all protrusions is taken up exactly by the approach (d = s + z_0 + ...
  // is unchanged with z_0 -> z_0 - c), so solve for the protrusion relative to its mean: the
  // caller may pass absolute face positions (~1e-2 m) whose size would otherwise set a round-off
  // floor far above the tolerance below (found on the default disc: no convergence at step 199).
  const double s_shift = sv.mean();
  sv.array() -= s_shift;
  // The protrusion's scale sets the round-off floor of the residual.
  const double s_scale = std::max(f, sv.cwiseAbs().maxCoeff());
  const double tol = 1e-12 * std::max(f, 1e-3 * s_scale);

  // The full-contact Hessian H_full = B^T diag(a) B is positive definite (the stations are not
  // collinear); a piece's generalised Hessian is B^T diag(a [d > 0]) B.
  const Eigen::Matrix3d h_full = b.transpose() * a.asDiagonal() * b;
  const double h_scale = h_full.trace();

  // Start from the full-contact solution (exact if the whole face stays in contact).
  Eigen::Vector3d z;
  {
    Eigen::Vector3d rhs = -b.transpose() * (a.cwiseProduct(sv));
    rhs(0) += f;
    z = h_full.ldlt().solve(rhs);
  }

  // Exact line search along z + t p, t > 0: phi(t) = Phi(z + t p) is convex and piecewise
  // quadratic, phi'(t) = sum_j a_j q_j max(0, d_j + t q_j) - f p_0 (q = B p) is continuous,
  // nondecreasing and linear between the breakpoints t_j = -d_j / q_j. Walk the breakpoints in
  // order, keeping phi' = S t + C of the current piece, until its root lies on the piece.
  // Pre: phi'(0) < 0 (p a descent direction). A direction along which phi' never turns
  // positive would make Phi unbounded below, which coercivity excludes: NumericalError.
  std::vector<std::pair<double, std::size_t>> events;
  events.reserve(n);
  const auto exact_line_search = [&](const Eigen::VectorXd& d, const Eigen::VectorXd& q,
                                     double p0) {
    double slope = 0.0, intercept = -f * p0;
    events.clear();
    for (std::size_t j = 0; j < n; ++j) {
      if (d(j) > 0.0 || (d(j) == 0.0 && q(j) > 0.0)) {
        slope += a(j) * q(j) * q(j);
        intercept += a(j) * q(j) * d(j);
      }
      if (q(j) != 0.0) {
        const double tj = -d(j) / q(j);
        if (tj > 0.0)
          events.emplace_back(tj, j);
      }
    }
    std::sort(events.begin(), events.end());
    double t_previous = 0.0;
    for (const auto& [t_event, j] : events) {
      if (slope > 0.0 && -intercept / slope <= t_event)
        return std::max(-intercept / slope, t_previous);
      // Station j enters the contact (q_j > 0, d_j < 0) or leaves it (q_j < 0, d_j > 0).
      const double sign = q(j) > 0.0 ? 1.0 : -1.0;
      slope = std::max(0.0, slope + sign * a(j) * q(j) * q(j));
      intercept += sign * a(j) * q(j) * d(j);
      t_previous = t_event;
    }
    if (slope > 0.0 && intercept < 0.0)
      return -intercept / slope;
    if (slope > 0.0)
      return t_previous;
    throw common::NumericalError(
        "PadContactModel: the pad's potential is unbounded along a search direction (the load "
        "point is not inside the contact region); check the pad geometry and load point");
  };

  PadContactSolution sol;
  bool converged = false;
  unsigned it = 0;
  // Levenberg-Marquardt damping of the Newton steps in the metric of H_full: zero on
  // well-posed pieces (plain semismooth Newton), raised when the exact line search finds the
  // Newton step overshooting, i.e. where the piece's Hessian misjudges Phi. On pieces whose
  // active stations are (nearly) collinear the undamped step is huge and almost orthogonal to
  // the gradient; the damped step tends to the H_full-preconditioned gradient, so every
  // iteration decreases Phi by a finite amount.
  double damping = 0.0;
  for (; it < options_.max_iterations; ++it) {
    const Eigen::VectorXd d = sv + b * z;
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    Eigen::Matrix3d hess = Eigen::Matrix3d::Zero();
    std::size_t n_active = 0;
    for (std::size_t j = 0; j < n; ++j)
      if (d(j) > 0.0) {
        const Eigen::Vector3d bj = b.row(j).transpose();
        grad += a(j) * d(j) * bj;
        hess += a(j) * bj * bj.transpose();
        ++n_active;
      }
    grad(0) -= f;
    if (grad.cwiseAbs().maxCoeff() <= tol) {
      converged = true;
      break;
    }
    if (n_active == 0) {
      // Pad lifted off everywhere: advance it until the most protruding station carries f.
      z(0) += f - d.maxCoeff();
      continue;
    }
    // The minimiser of the current quadratic piece, where that piece is well posed: if its
    // sign pattern reproduces the active set, it is a stationary point of Phi (Phi convex:
    // the minimum), exact up to round-off. This ends the iteration once the contact region
    // is identified.
    if (n_active >= 3) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(hess, Eigen::EigenvaluesOnly);
      if (eig.eigenvalues()(0) > 1e-10 * h_scale) {
        const Eigen::Vector3d z_piece = z - hess.ldlt().solve(grad);
        const Eigen::VectorXd d_piece = sv + b * z_piece;
        const double eps = 1e-13 * (s_scale + f);
        bool consistent = true;
        for (std::size_t j = 0; j < n && consistent; ++j)
          consistent = d(j) > 0.0 ? d_piece(j) >= -eps : d_piece(j) <= eps;
        if (consistent) {
          z = z_piece;
          converged = true;
          ++it;
          break;
        }
      }
    }
    Eigen::Matrix3d m = hess + damping * h_full;
    m.diagonal().array() += 1e-14 * h_scale;
    const Eigen::Vector3d step = -m.ldlt().solve(grad);
    if (!(grad.dot(step) < 0.0))
      break; // not a descent direction at round-off level: cannot improve
    const double t = exact_line_search(d, b * step, step(0));
    z += t * step;
    if (t < 0.25)
      damping = damping == 0.0 ? 1e-3 : std::min(1e8, 10.0 * damping);
    else if (t > 0.75)
      damping = damping < 1e-6 ? 0.0 : 0.1 * damping;
  }
  if (!converged)
    throw common::NumericalError(
        common::cat("PadContactModel: the unilateral pad contact did not converge in ",
                    options_.max_iterations, " damped semismooth Newton iterations (clamp force ",
                    clamp_force_N, " N, protrusion range ", (sv.minCoeff() + s_shift) * 1e6, " .. ",
                    (sv.maxCoeff() + s_shift) * 1e6,
                    " um); increase 'Pad contact/Maximum iterations' or check the face shape"));

  sol.n_iterations = it;
  sol.load_point = lp;
  sol.approach_m = z(0) - s_shift;
  sol.tilt_tangential = z(1) / length;
  sol.tilt_radial = z(2) / length;
  sol.pressure_Pa.resize(n);
  double in_contact = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double d = sol.compression(s[j], station_[j]);
    sol.pressure_Pa[j] = d > 0.0 ? k_f_ * d : 0.0;
    if (d > 0.0)
      in_contact += area_[j];
  }
  sol.contact_fraction = in_contact / total_area_;
  return sol;
}

double PadContactModel::pressure_at(const PadContactSolution& sol,
                                    double protrusion_m,
                                    double r_m,
                                    double psi_rad) const {
  if (!contains(r_m, psi_rad))
    return 0.0;
  const double d = sol.compression(protrusion_m, to_pad_point(r_m, psi_rad));
  return d > 0.0 ? k_f_ * d : 0.0;
}

Eigen::Vector3d PadContactModel::resultant(const PadContactSolution& sol) const {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < n_stations(); ++j) {
    const double fj = sol.pressure_Pa[j] * area_[j];
    r(0) += fj;
    r(1) += fj * (station_[j].tangential_m - sol.load_point.tangential_m);
    r(2) += fj * (station_[j].radial_m - sol.load_point.radial_m);
  }
  return r;
}

void PadContactModel::declare_parameters(common::ParameterHandler& prm) {
  common::BrakeGeometry::declare(prm); // the pads' radii (shared with the other stages)
  using common::Patterns::Double;
  using common::Patterns::Integer;
  prm.enter_subsection("Pad contact");
  prm.declare_entry("Leading half angle", "38.317", Double(0.0, 179.0),
                    "[deg] Angle from the pad centre line to the leading edge: the paper's "
                    "L5 = 64 mm as an arc at R_e = 95.7 mm.");
  prm.declare_entry("Trailing half angle", "38.317", Double(0.0, 179.0),
                    "[deg] Angle from the pad centre line to the trailing edge.");
  prm.declare_entry("Lining thickness", "10", Double(0.1, 100.0),
                    "[mm] Friction material thickness t_l: the Winkler modulus is E_l / t_l "
                    "(5e10 N/m^3 for E_l = 0.5 GPa).");
  prm.declare_entry("Foundation", "winkler", common::Patterns::Selection("winkler|constrained"),
                    "[-] Lining foundation modulus: 'winkler' E_l/t_l (free lateral expansion) "
                    "or 'constrained' E_l (1 - nu)/((1 + nu)(1 - 2 nu))/t_l (laterally confined).");
  prm.declare_entry("Radial stations", "8", Integer(2, 200),
                    "[-] Number of pressure stations across the pad's radial width.");
  prm.declare_entry("Circumferential stations", "32", Integer(2, 1000),
                    "[-] Number of pressure stations along the pad's arc.");
  prm.declare_entry("Inner pad load point", "0, 0",
                    common::Patterns::List(Double(-500.0, 500.0), 2, 2),
                    "[mm] Offset (tangential towards the trailing edge, radial outwards) of the "
                    "piston's resultant from the pad face centroid.");
  prm.declare_entry("Outer pad load point", "0, 0",
                    common::Patterns::List(Double(-500.0, 500.0), 2, 2),
                    "[mm] Offset (tangential, radial) of the caliper fingers' resultant from the "
                    "pad face centroid.");
  prm.declare_entry("Maximum iterations", "100", Integer(1, 10000),
                    "[-] Bound on the semismooth Newton iterations of one contact solve.");
  prm.declare_entry(
      "Pad thermal expansion", "false", common::Patterns::Bool(),
      "[-] The lining's own thermal growth u_j = alpha_l (1 + nu_l)/(1 - nu_l) E_j/(rho_l c_l) "
      "at each station (E_j [J/m^2] the heat share 1 - eta of the station's frictional power "
      "accumulated over the stop; a laterally constrained half-space without heat loss) as one "
      "more protrusion of the pad face (needs Coupling/Mode = thermo-mechanical). Default false: "
      "the paper's pad has no temperature; an addition beyond the paper "
      "(docs/fe_thermal-physics.md, 'The pad's own thermal expansion').");
  prm.leave_subsection();
}

PadContactModel PadContactModel::from_parameters(common::ParameterHandler& prm,
                                                 const SolidProperties& lining,
                                                 PadSide side) {
  Options o;
  // The pad's radial extent is shared with the other stages (common::BrakeGeometry).
  const common::BrakeGeometry brake = common::BrakeGeometry::parse(prm);
  o.geometry.inner_radius_m = brake.pad_inner_radius_mm * 1e-3;
  o.geometry.outer_radius_m = brake.pad_outer_radius_mm * 1e-3;
  prm.enter_subsection("Pad contact");
  o.geometry.leading_angle_rad = prm.get_double("Leading half angle") * deg;
  o.geometry.trailing_angle_rad = prm.get_double("Trailing half angle") * deg;
  o.lining_thickness_m = prm.get_double("Lining thickness") * 1e-3;
  o.foundation = prm.get("Foundation") == "winkler" ? Foundation::winkler : Foundation::constrained;
  o.n_radial = prm.get_integer("Radial stations");
  o.n_circumferential = prm.get_integer("Circumferential stations");
  const std::string entry =
      side == PadSide::inner ? "Inner pad load point" : "Outer pad load point";
  const std::vector<double> lp = common::parse_double_list(prm.get(entry), "Pad contact/" + entry);
  o.load_offset_tangential_m = lp.at(0) * 1e-3;
  o.load_offset_radial_m = lp.at(1) * 1e-3;
  o.max_iterations = prm.get_integer("Maximum iterations");
  prm.leave_subsection();
  return PadContactModel(o, lining);
}

} // namespace fe_thermal
