#include "tei/disc_pad_tei.h"

#include "common/errors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>

namespace tei {

namespace {
const Complex I(0.0, 1.0);
} // namespace

void TeiConfiguration::check() const {
  disc.check("TEI disc");
  pad.check("TEI pad lining");
  common::require(disc.thermal_expansion > 0.0,
                  common::cat("TEI disc: thermal expansion = ", disc.thermal_expansion,
                              " 1/K, expected > 0 (a disc that does not expand has no TEI)"));
  common::require(std::isfinite(disc_thickness) && disc_thickness > 0.0,
                  common::cat("TEI: disc thickness = ", disc_thickness, " m, expected > 0"));
  if (pad_model != PadModel::half_plane)
    common::require(std::isfinite(lining_thickness) && lining_thickness > 0.0,
                    common::cat("TEI: lining thickness = ", lining_thickness, " m, expected > 0"));
  common::require(std::isfinite(friction) && friction > 0.0,
                  common::cat("TEI: friction coefficient = ", friction, ", expected > 0"));
  common::require(std::isfinite(contact_fraction) && contact_fraction > 0.0 &&
                      contact_fraction <= 1.0,
                  common::cat("TEI: contact fraction = ", contact_fraction, ", expected (0, 1]"));
}

DiscPadTei::DiscPadTei(const TeiConfiguration& configuration, int collocation_points)
    : config_(configuration)
    , collocation_points_(collocation_points) {
  config_.check();
}

namespace {
SurfaceResponse layer(const Solid& s,
                      double h,
                      ThermalBack thermal,
                      ElasticBack elastic,
                      double m,
                      Complex b,
                      double v,
                      int collocation_points) {
  if (collocation_points > 0)
    return collocation_layer_response(s, h, thermal, elastic, m, b, v, collocation_points);
  return layer_response(s, h, thermal, elastic, m, b, v);
}
} // namespace

SurfaceResponse DiscPadTei::disc_response(DiscMode mode, double m, Complex b) const {
  const double a = 0.5 * config_.disc_thickness;
  if (mode == DiscMode::symmetric)
    return layer(config_.disc, a, ThermalBack::insulated, ElasticBack::symmetric_midplane, m, b,
                 0.0, collocation_points_);
  return layer(config_.disc, a, ThermalBack::isothermal, ElasticBack::antisymmetric_midplane, m, b,
               0.0, collocation_points_);
}

SurfaceResponse DiscPadTei::pad_response(double m, Complex b, double V) const {
  switch (config_.pad_model) {
  case PadModel::lining_isothermal_backplate:
    return layer(config_.pad, config_.lining_thickness, ThermalBack::isothermal,
                 ElasticBack::bonded, m, b, -V, collocation_points_);
  case PadModel::lining_insulated_backplate:
    return layer(config_.pad, config_.lining_thickness, ThermalBack::insulated, ElasticBack::bonded,
                 m, b, -V, collocation_points_);
  case PadModel::half_plane:
    break;
  }
  return half_plane_response(config_.pad, m, b, -V);
}

Complex DiscPadTei::characteristic(DiscMode mode, double m, Complex b, double V, double s) const {
  const double eps = config_.contact_fraction;
  const SurfaceResponse d = disc_response(mode, m, b);
  const SurfaceResponse p = pad_response(m, b, V);
  // Scale: a half-plane disc's admittance K m times the disc's half-plane compliance plus the
  // pad's (the smaller of its half-plane and its Winkler compliance).
  const Solid& pd = config_.pad;
  double c_pad = 2.0 / (pd.plane_strain_modulus() * m);
  if (config_.pad_model != PadModel::half_plane) {
    const double nu = pd.poisson_ratio;
    const double constrained = pd.youngs_modulus * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
    c_pad = std::min(c_pad, config_.lining_thickness / constrained);
  }
  const double scale = config_.disc.conductivity * m *
                       (eps * 2.0 / (config_.disc.plane_strain_modulus() * m) + c_pad);
  const Complex f = (d.admittance / eps + s * p.admittance) * (eps * d.compliance + p.compliance) -
                    config_.friction * V * (d.distortion + s * p.distortion);
  return f / scale;
}

double DiscPadTei::non_conducting_pad_critical_speed(DiscMode mode, double m) const {
  const double eps = config_.contact_fraction;
  const SurfaceResponse d = disc_response(mode, m, 0.0);
  const SurfaceResponse p = pad_response(m, 0.0, 0.0);
  return (d.admittance.real() * (eps * d.compliance.real() + p.compliance.real())) /
         (eps * config_.friction * d.distortion.real());
}

bool DiscPadTei::find_root(DiscMode mode, double m, double V, Complex& b) const {
  for (int it = 0; it < 60; ++it) {
    const Complex f0 = characteristic(mode, m, b, V);
    const double h = 1e-7 * std::max(std::abs(b), 1e-3);
    const Complex df = (characteristic(mode, m, b + h, V) - f0) / h;
    if (!std::isfinite(std::abs(df)) || std::abs(df) == 0.0)
      return false;
    Complex db = -f0 / df;
    // Damp steps that would jump far (keeps the iteration on its branch).
    const double cap = 0.5 * std::max(std::abs(b), 1e-2);
    if (std::abs(db) > cap)
      db *= cap / std::abs(db);
    b += db;
    if (!std::isfinite(b.real()) || !std::isfinite(b.imag()))
      return false;
    if (std::abs(db) <= 1e-11 * std::max(std::abs(b), 1e-6))
      return true;
  }
  return false;
}

int DiscPadTei::unstable_root_count(DiscMode mode, double m, double V) const {
  const Solid& d = config_.disc;
  const Solid& p = config_.pad;
  // A radius that encloses every root in Re b > 0: for |b| -> infinity Q ~ K sqrt(b / kappa)
  // and D ~ 2 alpha (1 + nu) sqrt(kappa / b), so F = 0 needs |b| below
  // 2 f V sum(alpha (1 + nu) kappa / K) / C(0); a factor 1e3 above that and above the other
  // rates of the problem.
  const SurfaceResponse d0 = disc_response(mode, m, 0.0);
  const SurfaceResponse p0 = pad_response(m, 0.0, 0.0);
  const double c0 = config_.contact_fraction * d0.compliance.real() + p0.compliance.real();
  const double b_est =
      2.0 * config_.friction * V *
      (d.thermal_expansion * (1 + d.poisson_ratio) * d.diffusivity / d.conductivity +
       p.thermal_expansion * (1 + p.poisson_ratio) * p.diffusivity / p.conductivity) /
      c0;
  const double slow = d.diffusivity * m * m;
  const double R = 1e3 * (b_est + slow + p.diffusivity * m * m + m * V);

  // Contour (counter-clockwise around Re b > 0): down the imaginary axis from +iR to -iR, then
  // the semicircle R e^{i theta}, theta from -pi/2 to pi/2. Samples: a log grid in |omega| from
  // 1e-3 kappa_d m^2, refined around omega = m V (the pads' moving frame: their responses vary
  // on the scale kappa_p m^2 there), then bisected wherever arg F moves by more than pi/4.
  std::vector<double> w = {0.0};
  for (double x = 1e-3 * slow; x < R; x *= std::pow(10.0, 0.2)) {
    w.push_back(x);
    w.push_back(-x);
  }
  w.push_back(R);
  w.push_back(-R);
  const double mv = m * V, kp = p.diffusivity * m * m;
  for (double x = kp; x < mv; x *= std::pow(10.0, 0.5)) {
    w.push_back(mv + x);
    w.push_back(mv - x);
  }
  w.push_back(mv);
  std::sort(w.begin(), w.end(), std::greater<double>());
  std::vector<Complex> path;
  for (const double x : w)
    path.push_back(Complex(0.0, x));
  for (int k = 1; k <= 16; ++k) {
    const double theta = -0.5 * M_PI + M_PI * k / 16.0;
    path.push_back(R * std::exp(I * theta));
  }
  auto value = [&](Complex b) { return characteristic(mode, m, b, V); };
  double total = 0.0;
  // Recursive refinement on the straight segment or arc between consecutive samples.
  std::function<double(Complex, Complex, Complex, Complex, int)> segment =
      [&](Complex a, Complex b, Complex fa, Complex fb, int depth) -> double {
    const double da = std::arg(fb / fa);
    if (std::abs(da) <= 0.25 * M_PI || depth > 40)
      return da;
    Complex mid = 0.5 * (a + b);
    if (a.real() != 0.0 || b.real() != 0.0) // on the arc: bisect the angle
      mid = R * std::exp(I * 0.5 * (std::arg(a) + std::arg(b)));
    const Complex fm = value(mid);
    return segment(a, mid, fa, fm, depth + 1) + segment(mid, b, fm, fb, depth + 1);
  };
  Complex prev = path[0], fprev = value(prev);
  for (std::size_t i = 1; i <= path.size(); ++i) {
    const Complex next = i < path.size() ? path[i] : path[0];
    const Complex fnext = value(next);
    total += segment(prev, next, fprev, fnext, 0);
    prev = next;
    fprev = fnext;
  }
  const double turns = total / (2.0 * M_PI);
  const int z = static_cast<int>(std::lround(turns));
  if (std::abs(turns - z) > 0.1)
    throw common::NumericalError(common::cat("TEI: the root count at V = ", V, " m/s, m = ", m,
                                             " 1/m is not an integer (", turns, " turns)"));
  return z;
}

bool DiscPadTei::critical_speed(
    DiscMode mode, double m, CriticalPoint& onset, double min_speed, double max_speed) const {
  common::require(min_speed > 0.0 && max_speed > min_speed,
                  common::cat("TEI: speed range [", min_speed, ", ", max_speed, "] m/s"));
  // A pad stiff enough can make the pair unstable at min_speed: look further down (V_c > 0 for
  // every finite conductivity) before bracketing.
  for (int k = 0; unstable_root_count(mode, m, min_speed) > 0; ++k) {
    if (k == 6)
      throw common::NumericalError(common::cat("TEI: unstable already at ", min_speed,
                                               " m/s (m = ", m, " 1/m): no onset found"));
    min_speed *= 0.1;
  }
  // Bracket on a grid of 2 speeds per decade, then bisect in ln V.
  double lo = min_speed, hi = 0.0;
  for (double v = min_speed * std::sqrt(10.0);; v *= std::sqrt(10.0)) {
    v = std::min(v, max_speed);
    if (unstable_root_count(mode, m, v) > 0) {
      hi = v;
      break;
    }
    lo = v;
    if (v >= max_speed)
      return false;
  }
  for (int k = 0; k < 8; ++k) {
    const double mid = std::sqrt(lo * hi);
    (unstable_root_count(mode, m, mid) > 0 ? hi : lo) = mid;
  }
  // Polish: Newton on (omega, ln V) for F(i omega) = 0, started at hi from the omega where
  // |F(i omega)| is smallest on a log grid (the root that just crossed lies near the axis).
  double omega = 0.0, best = std::abs(characteristic(mode, m, 0.0, hi));
  const double slow = config_.disc.diffusivity * m * m;
  for (double x = 1e-3 * slow; x < 1e3 * (slow + m * hi); x *= std::pow(10.0, 0.05))
    for (const double w : {x, -x}) {
      const double f = std::abs(characteristic(mode, m, Complex(0.0, w), hi));
      if (f < best) {
        best = f;
        omega = w;
      }
    }
  // Candidate frequencies: the dip of |F| on the axis, the pattern fixed in the pads
  // (omega = m V: their own instability when they carry the heat) and fixed in the disc.
  const double candidates[] = {omega, m * hi, 0.0};
  auto in_bracket = [&](const CriticalPoint& p) {
    return p.speed >= 0.99 * lo && p.speed <= 1.01 * hi;
  };
  CriticalPoint point{hi, omega};
  bool converged = false;
  for (const double w0 : candidates) {
    CriticalPoint trial{hi, w0};
    if (refine_onset(mode, m, trial) && in_bracket(trial)) {
      point = trial;
      converged = true;
      break;
    }
  }
  if (!converged) {
    // Fallback: narrow the bracket to 1e-6 and find the root that crossed with Newton in b at
    // the upper end (Re b there is tiny and positive).
    while (hi / lo > 1.0 + 1e-6) {
      const double mid = std::sqrt(lo * hi);
      (unstable_root_count(mode, m, mid) > 0 ? hi : lo) = mid;
    }
    for (const double w0 : candidates) {
      Complex b(1e-6 * std::max(std::abs(w0), slow), w0);
      if (find_root(mode, m, hi, b) && b.real() >= 0.0 &&
          b.real() <= 1e-3 * std::max(std::abs(b), slow)) {
        point = {hi, b.imag()};
        converged = true;
        break;
      }
    }
  }
  // Expansions within the plausible bands of brake materials (common/material_plausibility.cc:
  // 0.5-50 x 1e-6/K): the search, not the input, is at its limit (a probe: a C/C-like disc of
  // 0.5-2 x 1e-6/K, onset near 518 m/s); the bracket is then the answer to give.
  const auto plausible = [](double alpha) { return alpha >= 0.5e-6 && alpha <= 50e-6; };
  if (!converged && plausible(config_.disc.thermal_expansion) &&
      plausible(config_.pad.thermal_expansion))
    throw common::NumericalError(common::cat(
        "TEI: the onset at m = ", m, " 1/m (",
        mode == DiscMode::symmetric ? "symmetric" : "antisymmetric", " mode) lies in [", lo, ", ",
        hi,
        "] m/s (bracketed by counting the unstable roots), but its frequency was not found: "
        "neither Newton on F(i omega) = 0 nor on F(b) = 0 converged there. The materials are "
        "within the plausible bands (the disc's thermal expansion ",
        config_.disc.thermal_expansion * 1e6, " x 1e-6/K, the lining's ",
        config_.pad.thermal_expansion * 1e6,
        " x 1e-6/K): a limit of the root search at such a speed, not an input error; the "
        "onset speed is the bracket above"));
  if (!converged)
    throw common::NumericalError(common::cat(
        "TEI: the onset at m = ", m, " 1/m (",
        mode == DiscMode::symmetric ? "symmetric" : "antisymmetric", " mode) lies in [", lo, ", ",
        hi,
        "] m/s, but neither Newton on F(i omega) = 0 nor on F(b) = 0 converged there; "
        "with the disc's thermal expansion ",
        config_.disc.thermal_expansion, " 1/K (Materials/Disc/Thermal expansion = ",
        config_.disc.thermal_expansion * 1e6, " x 1e-6/K), conductivity ",
        config_.disc.conductivity, " W/(m K), diffusivity ", config_.disc.diffusivity,
        " m^2/s and the pad's thermal expansion ", config_.pad.thermal_expansion,
        " 1/K (Materials/Lining/Thermal expansion = ", config_.pad.thermal_expansion * 1e6,
        " x 1e-6/K), ", config_.pad.conductivity, " W/(m K), ", config_.pad.diffusivity,
        " m^2/s (a cast-iron disc: ~12e-6 1/K, i.e. 12 x 1e-6/K, the expansion that drives the "
        "instability; ~50 W/(m K), 1.3e-5 m^2/s; a lining: ~10-40 x 1e-6/K, ~1-5 W/(m K)): "
        "properties far from a brake's put the roots beyond the search; check Materials/Disc, "
        "Materials/Lining"));
  onset = point;
  return true;
}

bool DiscPadTei::refine_onset(DiscMode mode, double m, CriticalPoint& point) const {
  const double slow = config_.disc.diffusivity * m * m;
  double w = point.frequency, l = std::log(point.speed);
  auto residual = [&](double ww, double ll) {
    const Complex f = characteristic(mode, m, I * ww, std::exp(ll));
    return Eigen::Vector2d(f.real(), f.imag());
  };
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d r = residual(w, l);
    const double hw = 1e-7 * std::max(std::abs(w), slow);
    const double hl = 1e-7;
    Eigen::Matrix2d J;
    J.col(0) = (residual(w + hw, l) - r) / hw;
    J.col(1) = (residual(w, l + hl) - r) / hl;
    Eigen::Vector2d dx = J.fullPivLu().solve(-r);
    if (!dx.allFinite())
      return false;
    if (std::abs(dx(1)) > 0.1)
      dx *= 0.1 / std::abs(dx(1));
    w += dx(0);
    l += dx(1);
    if (std::abs(dx(1)) < 1e-12 && std::abs(dx(0)) <= 1e-10 * std::max(std::abs(w), slow)) {
      point = {std::exp(l), w};
      return true;
    }
  }
  return false;
}

std::vector<Complex> DiscPadTei::growth_rates(DiscMode mode,
                                              double m,
                                              const CriticalPoint& onset,
                                              const std::vector<double>& speeds) const {
  std::vector<Complex> out;
  out.reserve(speeds.size());
  double v = onset.speed;
  Complex b(0.0, onset.frequency);
  for (const double target : speeds) {
    common::require(std::isfinite(target) && target > 0.0,
                    common::cat("TEI: sliding speed ", target, " m/s, expected > 0"));
    // March in ln V with steps of at most 10 %, halving a step whose Newton fails.
    double step = 0.1;
    while (v != target) {
      const double lv = std::log(v), lt = std::log(target);
      const double dl = std::clamp(lt - lv, -step, step);
      const double v_next = std::abs(lt - lv) <= step ? target : std::exp(lv + dl);
      Complex trial = b;
      if (find_root(mode, m, v_next, trial)) {
        b = trial;
        v = v_next;
        step = std::min(0.1, step * 1.5);
      } else {
        step *= 0.5;
        if (step < 1e-5)
          throw common::NumericalError(common::cat(
              "TEI: the growth-rate continuation failed near V = ", v, " m/s (m = ", m, " 1/m)"));
      }
    }
    out.push_back(b);
  }
  return out;
}

} // namespace tei
