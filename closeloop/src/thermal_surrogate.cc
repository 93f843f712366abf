#include "closeloop/thermal_surrogate.h"

#include "common/errors.h"
#include "common/mesh_ids.h"
#include "fe_thermal/radiation_model.h"

#include <algorithm>
#include <cmath>

namespace closeloop {

using common::cat;

namespace {
constexpr double pi = 3.14159265358979323846;

void require_range(double v, double lo, double hi, const char* name, const char* expected) {
  common::require(std::isfinite(v) && v >= lo && v <= hi,
                  cat("ThermalSurrogateParameters::", name, " = ", v, ": expected ", expected));
}
} // namespace

ThermalSurrogateParameters ThermalSurrogateParameters::from_run(const RunConditions& run) {
  ThermalSurrogateParameters p;
  p.initial_temperature_C = run.initial_disc_temperature_C;
  p.ambient_temperature_C = run.ambient_temperature_C;
  return p;
}

void ThermalSurrogateParameters::validate() const {
  require_range(plate_thickness_m, 1e-4, 0.1, "plate_thickness_m", "[1e-4, 0.1] m");
  require_range(vane_height_m, 0.0, 0.1, "vane_height_m", "[0, 0.1] m (0: solid disc)");
  common::require(n_vanes >= 0 && n_vanes <= 1000,
                  cat("ThermalSurrogateParameters::n_vanes = ", n_vanes, ": expected [0, 1000]"));
  require_range(vane_area_fraction, 0.0, 1.0, "vane_area_fraction", "[0, 1]");
  require_range(band_inner_radius_m, 1e-3, 1.0, "band_inner_radius_m", "[1e-3, 1] m");
  common::require(band_outer_radius_m > band_inner_radius_m && band_outer_radius_m <= 2.0,
                  cat("ThermalSurrogateParameters::band_outer_radius_m = ", band_outer_radius_m,
                      ": expected > band_inner_radius_m = ", band_inner_radius_m, " and <= 2 m"));
  require_range(reference_radius_m, band_inner_radius_m, band_outer_radius_m, "reference_radius_m",
                "inside the swept band [band_inner, band_outer]");
  require_range(pad_arc_deg, 1e-3, 360.0, "pad_arc_deg", "(0, 360] deg");
  require_range(thermocouple_depth_m, 0.0, plate_thickness_m, "thermocouple_depth_m",
                "[0, plate_thickness_m]");
  for (const auto* s : {&disc, &lining}) {
    const char* which = s == &disc ? "disc" : "lining";
    common::require(s->density > 0 && s->conductivity > 0 && s->specific_heat > 0 &&
                        std::isfinite(s->density + s->conductivity + s->specific_heat),
                    cat("ThermalSurrogateParameters::", which, ": density ", s->density,
                        ", conductivity ", s->conductivity, ", specific heat ", s->specific_heat,
                        ": expected finite values > 0"));
  }
  require_range(fixed_disc_share, 1e-6, 1.0, "fixed_disc_share", "(0, 1]");
  require_range(heat_share_scale, 1e-6, 10.0, "heat_share_scale", "(0, 10] (and scale * eta <= 1)");
  require_range(convection_scale, 1e-6, 100.0, "convection_scale", "(0, 100]");
  require_range(emissivity, 0.0, 1.0, "emissivity", "[0, 1]");
  require_range(conductivity_slope_per_K, -1e-2, 1e-2, "conductivity_slope_per_K",
                "[-1e-2, 1e-2] 1/K");
  require_range(specific_heat_slope_per_K, -1e-2, 1e-2, "specific_heat_slope_per_K",
                "[-1e-2, 1e-2] 1/K");
  require_range(property_reference_temperature_C, -273.15, 1500.0,
                "property_reference_temperature_C", "[-273.15, 1500] C");
  require_range(ambient_temperature_C, -50.0, 200.0, "ambient_temperature_C",
                "[-50, 200] C (fe_thermal's air properties)");
  require_range(initial_temperature_C, -273.15, 1500.0, "initial_temperature_C",
                "[-273.15, 1500] C");
  common::require(
      n_plate_cells >= 2 && n_plate_cells <= 10000,
      cat("ThermalSurrogateParameters::n_plate_cells = ", n_plate_cells, ": expected [2, 10000]"));
  require_range(plate_grading, 1.0, 2.0, "plate_grading", "[1, 2]");
  common::require(
      n_vane_cells >= 1 && n_vane_cells <= 10000,
      cat("ThermalSurrogateParameters::n_vane_cells = ", n_vane_cells, ": expected [1, 10000]"));
  require_range(max_time_step_s, 1e-7, 10.0, "max_time_step_s", "[1e-7, 10] s");
  common::require(n_startup_euler_steps >= 0 && n_startup_euler_steps <= 1000,
                  cat("ThermalSurrogateParameters::n_startup_euler_steps = ", n_startup_euler_steps,
                      ": expected [0, 1000]"));
}

ThermalSurrogate::ThermalSurrogate(ThermalSurrogateParameters params)
    : params_(std::move(params)) {
  params_.validate();
  const double area_ratio = params_.pad_arc_deg / 360.0;
  const fe_thermal::HeatPartition partition(params_.partition, params_.disc, params_.lining,
                                            area_ratio, params_.fixed_disc_share);
  eta_ = params_.heat_share_scale * partition.disc_share();
  // (e): a heat-share error can push eta above 1, which would create energy.
  common::require(eta_ <= 1.0, cat("ThermalSurrogateParameters::heat_share_scale = ",
                                   params_.heat_share_scale, " gives a disc share ", eta_,
                                   " (eta = ", partition.disc_share(), "): expected <= 1"));
  params_.convection.ambient_temperature_C = params_.ambient_temperature_C;
  params_.convection.multiplier = params_.convection_scale;
}

double ThermalSurrogate::swept_area_m2() const {
  const double ri = params_.band_inner_radius_m, ro = params_.band_outer_radius_m;
  return pi * (ro * ro - ri * ri);
}

double ThermalSurrogate::flux_per_power(double r) const {
  const double ri = params_.band_inner_radius_m, ro = params_.band_outer_radius_m;
  return eta_ * r / (2.0 * (2.0 * pi / 3.0) * (ro * ro * ro - ri * ri * ri));
}

namespace {

// Solves the tridiagonal system a_i x_{i-1} + b_i x_i + c_i x_{i+1} = d_i (Thomas algorithm;
// the matrix is an M-matrix, diagonally dominant, so no pivoting is needed).
void solve_tridiagonal(const std::vector<double>& a,
                       std::vector<double> b,
                       const std::vector<double>& c,
                       std::vector<double>& d) {
  const std::size_t n = b.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    d[i] -= w * d[i - 1];
  }
  d[n - 1] /= b[n - 1];
  for (std::size_t i = n - 1; i-- > 0;)
    d[i] = (d[i] - c[i] * d[i + 1]) / b[i];
}

double interpolate_depth(const std::vector<double>& x, const std::vector<double>& t, double d) {
  if (d <= x.front())
    return t.front();
  const auto it = std::upper_bound(x.begin(), x.end(), d);
  if (it == x.end())
    return t.back();
  const std::size_t j = static_cast<std::size_t>(it - x.begin());
  const double w = (d - x[j - 1]) / (x[j] - x[j - 1]);
  return (1 - w) * t[j - 1] + w * t[j];
}

} // namespace

ThermalSurrogate::Energy ThermalSurrogate::run_column(double radius_m,
                                                      const std::vector<double>& time_s,
                                                      const std::vector<double>& power_W,
                                                      const std::vector<double>& omega,
                                                      double depth_m,
                                                      std::vector<double>& temperature_C,
                                                      std::vector<double>* depth_out,
                                                      std::vector<double>* profile_out) const {
  const auto& p = params_;
  // ---- grid: graded plate (finest at the face), then the half vane (uniform)
  std::vector<double> x = {0.0};
  {
    const double g = p.plate_grading;
    const int n = p.n_plate_cells;
    const double h0 = g == 1.0 ? p.plate_thickness_m / n
                               : p.plate_thickness_m * (g - 1.0) / (std::pow(g, n) - 1.0);
    double h = h0;
    for (int e = 0; e < n; ++e, h *= g)
      x.push_back(e + 1 == n ? p.plate_thickness_m : x.back() + h);
  }
  const std::size_t n_plate_nodes = x.size(); // node n_plate_nodes-1 is the vent-side wall
  const bool vanes = p.vane_height_m > 0 && p.vane_area_fraction > 0;
  if (vanes)
    for (int e = 1; e <= p.n_vane_cells; ++e)
      x.push_back(p.plate_thickness_m + 0.5 * p.vane_height_m * e / p.n_vane_cells);
  const std::size_t n_nodes = x.size(), n_el = n_nodes - 1;
  std::vector<double> phi(n_el, 1.0), side(n_el, 0.0);
  for (std::size_t e = n_plate_nodes - 1; e < n_el; ++e) {
    phi[e] = p.vane_area_fraction;
    side[e] = p.n_vanes / (pi * radius_m); // vane side walls per face area and depth [1/m]
  }
  const std::size_t junction = n_plate_nodes - 1;
  // Channel bottom (plate's vent-side wall between the vanes); a solid disc has none (adiabatic
  // mid-plane at the plate's back, the vane height being 0).
  const double bottom_fraction =
      p.vane_height_m > 0 ? 1.0 - (vanes ? p.vane_area_fraction : 0.0) : 0.0;

  const fe_thermal::ConvectionModel convection(p.convection);
  const fe_thermal::RadiationModel radiation(p.emissivity, p.ambient_temperature_C);
  const double t_amb = p.ambient_temperature_C;
  const double q_per_power = flux_per_power(radius_m);
  auto k_of = [&](double t) {
    return p.disc.conductivity *
           (1.0 + p.conductivity_slope_per_K * (t - p.property_reference_temperature_C));
  };
  auto c_of = [&](double t) {
    return p.disc.specific_heat *
           (1.0 + p.specific_heat_slope_per_K * (t - p.property_reference_temperature_C));
  };

  std::vector<double> t_now(n_nodes, p.initial_temperature_C), t_prev = t_now, t_star(n_nodes);
  std::vector<double> cap(n_nodes), sink(n_nodes), lo(n_nodes), di(n_nodes), up(n_nodes),
      rhs(n_nodes), kdx(n_el);
  Energy energy;
  temperature_C.assign(time_s.size(), 0.0);
  temperature_C[0] = interpolate_depth(x, t_now, depth_m);
  int n_steps = 0;
  double dt_prev = 0.0;

  for (std::size_t k = 0; k + 1 < time_s.size(); ++k) {
    const double interval = time_s[k + 1] - time_s[k];
    const int m = std::max(1, static_cast<int>(std::ceil(interval / p.max_time_step_s - 1e-9)));
    const double dt = interval / m;
    for (int j = 0; j < m; ++j, ++n_steps) {
      const double w0 = double(j) / m, w1 = double(j + 1) / m, wm = 0.5 * (w0 + w1);
      // Trapezoidal mean of the (piecewise-linear) power over the sub-step.
      const double pw = 0.5 * ((1 - w0) * power_W[k] + w0 * power_W[k + 1] + (1 - w1) * power_W[k] +
                               w1 * power_W[k + 1]);
      const double q = q_per_power * pw;
      const double om = (1 - wm) * omega[k] + wm * omega[k + 1];
      const double theta = n_steps < p.n_startup_euler_steps ? 1.0 : 0.5;
      // Temperature at the step's theta point by extrapolation (linearisation point).
      for (std::size_t i = 0; i < n_nodes; ++i)
        t_star[i] =
            dt_prev > 0 ? t_now[i] + theta * dt / dt_prev * (t_now[i] - t_prev[i]) : t_now[i];
      const double h_face = convection.coefficient(om, mesh_ids::inboard_friction_face, t_star[0]);
      double vent_mean = 0.0;
      for (std::size_t i = junction; i < n_nodes; ++i)
        vent_mean += t_star[i] / double(n_nodes - junction);
      const double h_vent =
          vanes || p.vane_height_m > 0
              ? convection.coefficient(om, mesh_ids::vent_channel_walls, vent_mean)
              : 0.0;
      // Lumped capacity, sinks, element conductances at the linearisation point.
      std::fill(cap.begin(), cap.end(), 0.0);
      std::fill(sink.begin(), sink.end(), 0.0);
      for (std::size_t e = 0; e < n_el; ++e) {
        const double h = x[e + 1] - x[e];
        kdx[e] = phi[e] * k_of(0.5 * (t_star[e] + t_star[e + 1])) / h;
        cap[e] += 0.5 * p.disc.density * phi[e] * h * c_of(t_star[e]);
        cap[e + 1] += 0.5 * p.disc.density * phi[e] * h * c_of(t_star[e + 1]);
        sink[e] += 0.5 * side[e] * h * h_vent;
        sink[e + 1] += 0.5 * side[e] * h * h_vent;
      }
      sink[junction] += bottom_fraction * h_vent;
      sink[0] += h_face;
      // Radiation linearised about t_star[0]: q_rad(T) ~ r0 + r1 (T - t_star[0]).
      const double r0 = radiation.flux(t_star[0]);
      const double r1 = radiation.enabled() ? radiation.flux_derivative(t_star[0]) : 0.0;

      // (C/dt + theta A) T^{n+1} = (C/dt - (1-theta) A) T^n + b,  A = K + diag(sink) (+ r1 at 0),
      // b = sink T_amb + e_0 (q - r0 + r1 t_star[0]).
      for (std::size_t i = 0; i < n_nodes; ++i) {
        const double kl = i > 0 ? kdx[i - 1] : 0.0, kr = i + 1 < n_nodes ? kdx[i] : 0.0;
        const double diag = kl + kr + sink[i] + (i == 0 ? r1 : 0.0);
        lo[i] = -theta * kl;
        up[i] = -theta * kr;
        di[i] = cap[i] / dt + theta * diag;
        double a_tn = diag * t_now[i];
        if (i > 0)
          a_tn -= kl * t_now[i - 1];
        if (i + 1 < n_nodes)
          a_tn -= kr * t_now[i + 1];
        rhs[i] = cap[i] / dt * t_now[i] - (1 - theta) * a_tn + sink[i] * t_amb;
      }
      rhs[0] += q - r0 + r1 * t_star[0];
      std::vector<double> t_new = rhs;
      solve_tridiagonal(lo, di, up, t_new);

      // The scheme's own energy balance (1^T K = 0): sum C dT = dt (q - convected - radiated).
      for (std::size_t i = 0; i < n_nodes; ++i) {
        const double tt = theta * t_new[i] + (1 - theta) * t_now[i];
        energy.stored += cap[i] * (t_new[i] - t_now[i]);
        energy.convected += dt * sink[i] * (tt - t_amb);
      }
      const double t0 = theta * t_new[0] + (1 - theta) * t_now[0];
      energy.radiated += dt * (r0 + r1 * (t0 - t_star[0]));
      energy.heat_in += dt * q;
      t_prev = t_now;
      t_now = t_new;
      dt_prev = dt;
    }
    temperature_C[k + 1] = interpolate_depth(x, t_now, depth_m);
    common::require(std::isfinite(temperature_C[k + 1]),
                    cat("ThermalSurrogate: non-finite temperature at t = ", time_s[k + 1], " s"));
  }
  if (depth_out)
    *depth_out = x;
  if (profile_out)
    *profile_out = t_now;
  return energy;
}

ThermalSurrogate::Result
ThermalSurrogate::run(const std::vector<double>& time_s,
                      const std::vector<double>& speed_rpm,
                      const std::vector<double>& brake_torque_Nm,
                      const std::vector<SensorPosition>& thermocouples) const {
  const std::size_t n = time_s.size();
  common::require(n >= 2, cat("ThermalSurrogate::run: ", n, " time samples: expected >= 2"));
  common::require(speed_rpm.size() == n && brake_torque_Nm.size() == n,
                  cat("ThermalSurrogate::run: time_s has ", n, " samples, speed_rpm ",
                      speed_rpm.size(), ", brake_torque_Nm ", brake_torque_Nm.size(),
                      ": expected the same length"));
  std::vector<double> power(n), omega(n);
  for (std::size_t i = 0; i < n; ++i) {
    common::require(std::isfinite(time_s[i]) && (i == 0 || time_s[i] > time_s[i - 1]),
                    cat("ThermalSurrogate::run: time_s[", i, "] = ", time_s[i],
                        ": expected finite and strictly increasing"));
    common::require(std::isfinite(speed_rpm[i]) && speed_rpm[i] >= 0,
                    cat("ThermalSurrogate::run: speed_rpm[", i, "] = ", speed_rpm[i],
                        ": expected a finite value >= 0"));
    common::require(std::isfinite(brake_torque_Nm[i]),
                    cat("ThermalSurrogate::run: brake_torque_Nm[", i, "] = ", brake_torque_Nm[i],
                        ": expected a finite value"));
    omega[i] = speed_rpm[i] * pi / 30.0;
    power[i] = std::max(0.0, brake_torque_Nm[i] * omega[i]);
  }

  Result r;
  r.time_s = time_s;
  r.energy = run_column(params_.reference_radius_m, time_s, power, omega, 0.0, r.face_temperature_C,
                        &r.depth_m, &r.final_profile_C);
  // One column per distinct thermocouple radius (the faces are identical by symmetry).
  std::map<double, std::vector<double>> by_radius;
  for (const auto& tc : thermocouples) {
    double radius = tc.radius_mm * 1e-3;
    common::require(std::isfinite(radius) && radius > 0,
                    cat("ThermalSurrogate::run: thermocouple '", tc.channel, "' radius ",
                        tc.radius_mm, " mm: expected > 0"));
    const double ri = params_.band_inner_radius_m, ro = params_.band_outer_radius_m;
    if (radius < ri || radius > ro) {
      const double edge = radius < ri ? ri : ro;
      r.notes.push_back(cat("thermocouple '", tc.channel, "' at ", tc.radius_mm,
                            " mm is outside the swept band [", ri * 1e3, ", ", ro * 1e3,
                            "] mm; the 1-D surrogate (no radial conduction) gives it the band "
                            "edge's temperature (",
                            edge * 1e3, " mm)"));
      radius = edge;
    }
    auto it = by_radius.find(radius);
    if (it == by_radius.end()) {
      std::vector<double> temp;
      // The reference column is the thermocouple's if the radii agree to 1 nm (95.7 mm * 1e-3
      // is not 0.0957 in floating point).
      if (std::abs(radius - params_.reference_radius_m) < 1e-9 &&
          params_.thermocouple_depth_m == 0.0)
        temp = r.face_temperature_C;
      else
        run_column(radius, time_s, power, omega, params_.thermocouple_depth_m, temp, nullptr,
                   nullptr);
      it = by_radius.emplace(radius, std::move(temp)).first;
    }
    r.sensor_C[tc.channel] = it->second;
  }
  return r;
}

} // namespace closeloop
