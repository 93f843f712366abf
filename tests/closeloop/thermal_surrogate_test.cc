// The close-loop's disc-thermal surrogate (closeloop/thermal_surrogate.h) against exact
// solutions and its own energy balance; the comparison with the FE stage is in docs/closeloop.md.
#include "closeloop/thermal_surrogate.h"
#include "common/csv_table.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using closeloop::SensorPosition;
using closeloop::ThermalSurrogate;
using closeloop::ThermalSurrogateParameters;

namespace {

constexpr double pi = 3.14159265358979323846;

struct Stop {
  std::vector<double> t, rpm, torque;
};

// A paper-like stop: 1200 rpm to 0 at constant deceleration in t_s, constant torque, a 40 Hz
// torque variation of amplitude dm, sampled at rate.
Stop paper_stop(double t_s = 6.15, double torque = 650, double dm = 0, double rate = 2000) {
  Stop s;
  const auto n = static_cast<std::size_t>(std::round(t_s * rate)) + 1;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = k / rate;
    s.t.push_back(t);
    s.rpm.push_back(std::max(0.0, 1200.0 * (1 - t / t_s)));
    s.torque.push_back(torque + dm * std::sin(2 * pi * 40 * t));
  }
  return s;
}

// A thick plate without vanes and (practically) without convection: a semi-infinite body over a
// few seconds (penetration depth 2 sqrt(kappa t) = 10 mm at 2 s against 60 mm).
ThermalSurrogateParameters semi_infinite() {
  ThermalSurrogateParameters p;
  p.plate_thickness_m = 0.06;
  p.vane_height_m = 0.0;
  p.n_plate_cells = 60;
  p.plate_grading = 1.08;
  p.convection_scale = 1e-6;
  p.max_time_step_s = 1e-3;
  return p;
}

double simpson_like_energy(const std::vector<double>& t, const std::vector<double>& w) {
  double e = 0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    e += 0.5 * (w[k] + w[k + 1]) * (t[k + 1] - t[k]);
  return e;
}

} // namespace

TEST(ThermalSurrogate, SemiInfiniteBodyUnderConstantFluxFollowsTheExactSolutionWithin2Percent) {
  const ThermalSurrogate s(semi_infinite());
  const double q = 2e6; // [W/m^2] the order of the paper's peak flux
  const double omega = 100 * pi / 30;
  const double m = q / (s.flux_per_power(s.parameters().reference_radius_m) * omega);
  std::vector<double> t, rpm, torque;
  for (int k = 0; k <= 2000; ++k)
    t.push_back(k * 1e-3), rpm.push_back(100), torque.push_back(m);
  const auto r = s.run(t, rpm, torque, {});
  const double e = s.parameters().disc.effusivity();
  for (const int k : {500, 1000, 2000}) {
    const double exact = 2 * q * std::sqrt(t[k] / pi) / e;
    const double rise = r.face_temperature_C[k] - s.parameters().initial_temperature_C;
    EXPECT_NEAR(rise, exact, 0.02 * exact) << "t = " << t[k];
  }
}

TEST(ThermalSurrogate, CrankNicolsonConvergesAtSecondOrderInTime) {
  // Exact in space is not needed: the same grid at dt, dt/2, dt/4 (a linearly decreasing flux,
  // as in a stop, so that the start-up is not the only error source).
  auto run = [](double dt, int n_ie) {
    ThermalSurrogateParameters p = semi_infinite();
    p.max_time_step_s = dt;
    p.n_startup_euler_steps = n_ie;
    const ThermalSurrogate s(p);
    const double omega = 100 * pi / 30;
    const double m0 = 2e6 / (s.flux_per_power(p.reference_radius_m) * omega);
    const std::vector<double> t = {0.0, 1.0}, rpm = {100, 100}, torque = {m0, 0.5 * m0};
    return s.run(t, rpm, torque, {}).face_temperature_C.back();
  };
  // Observed differences 2.3e-3, 6.2e-4, 1.6e-4 K between successive halvings of 10, 5, 2.5,
  // 1.25 ms: order 1.87, 1.99. At 20 ms the finest cells' modes (lambda dt >> 1, where the
  // Crank-Nicolson amplification tends to -1) are not yet in the asymptotic range (order 1.66).
  const double a = run(0.005, 2), b = run(0.0025, 2), c = run(0.00125, 2);
  const double order = std::log2(std::abs(a - b) / std::abs(b - c));
  EXPECT_GT(order, 1.9) << a << " " << b << " " << c;
}

TEST(ThermalSurrogate, EnergyBalanceClosesWithinHalfAPercentWithEveryLossActive) {
  ThermalSurrogateParameters p;
  p.emissivity = 0.6;
  const ThermalSurrogate s(p);
  const Stop stop = paper_stop(6.15, 650, 60);
  const auto r = s.run(stop.t, stop.rpm, stop.torque, {});
  // Heat in, from the inputs independently: q/P at R_e times the integral of M omega.
  std::vector<double> power;
  for (std::size_t k = 0; k < stop.t.size(); ++k)
    power.push_back(stop.torque[k] * stop.rpm[k] * pi / 30);
  const double heat_in =
      s.flux_per_power(p.reference_radius_m) * simpson_like_energy(stop.t, power);
  EXPECT_NEAR(r.energy.heat_in, heat_in, 5e-3 * heat_in);
  // Stored, independently from the final profile: rho c integral of phi (T - T0) dx (lumped
  // capacity = trapezoidal rule on the nodes).
  double stored = 0;
  for (std::size_t i = 0; i + 1 < r.depth_m.size(); ++i) {
    const double phi = r.depth_m[i] >= p.plate_thickness_m - 1e-12 ? p.vane_area_fraction : 1.0;
    stored += p.disc.density * p.disc.specific_heat * phi * 0.5 *
              (r.final_profile_C[i] + r.final_profile_C[i + 1] - 2 * p.initial_temperature_C) *
              (r.depth_m[i + 1] - r.depth_m[i]);
  }
  EXPECT_NEAR(r.energy.stored, stored, 1e-6 * stored);
  // Radiated, independently from the face temperature history: eps sigma (T^4 - T_amb^4)
  // integrated by trapezoids (the scheme linearises about the extrapolated temperature: 1 %).
  // It is small in one stop: ~1.4 kW/m^2 at 200 C against a mean flux of ~0.5 MW/m^2.
  std::vector<double> q_rad;
  for (const double temp : r.face_temperature_C)
    q_rad.push_back(p.emissivity * 5.670374419e-8 *
                    (std::pow(temp + 273.15, 4) - std::pow(p.ambient_temperature_C + 273.15, 4)));
  const double radiated = simpson_like_energy(stop.t, q_rad);
  EXPECT_NEAR(r.energy.radiated, radiated, 0.01 * radiated);
  EXPECT_GT(r.energy.convected, 0.01 * heat_in);
  EXPECT_NEAR(r.energy.stored + r.energy.convected + r.energy.radiated, r.energy.heat_in,
              5e-3 * r.energy.heat_in);
}

TEST(ThermalSurrogate, PaperStopHeatsTheFaceIntoThePapersRangeAndCoolsAfterward) {
  // The paper: surface temperature "in 100-300 C"; a range check, not a calibration.
  const ThermalSurrogate s(ThermalSurrogateParameters{});
  const Stop stop = paper_stop();
  const auto r = s.run(stop.t, stop.rpm, stop.torque, {SensorPosition{"temp_inner_C", "inner"}});
  const double peak = *std::max_element(r.face_temperature_C.begin(), r.face_temperature_C.end());
  EXPECT_GT(peak, 100);
  EXPECT_LT(peak, 300);
  EXPECT_LT(r.face_temperature_C.back(), peak); // heat soaks into the plate at the end
  ASSERT_EQ(r.sensor_C.count("temp_inner_C"), 1u);
  EXPECT_EQ(r.sensor_C.at("temp_inner_C"), r.face_temperature_C); // at R_e, on the face
}

TEST(ThermalSurrogate, FluxGrowsWithRadiusAsAUniformPadPressureGives) {
  const ThermalSurrogate s(ThermalSurrogateParameters{});
  const Stop stop = paper_stop(2.0);
  const auto r =
      s.run(stop.t, stop.rpm, stop.torque,
            {SensorPosition{"temp_a_C", "inner", 80.0}, SensorPosition{"temp_b_C", "outer", 115.0},
             SensorPosition{"temp_c_C", "inner", 125.0}});
  const double t0 = s.parameters().initial_temperature_C;
  const double rise80 = r.sensor_C.at("temp_a_C").back() - t0;
  const double rise115 = r.sensor_C.at("temp_b_C").back() - t0;
  // Same 1-D problem at q ~ r: the rise scales with r (convection differs by < 1 %).
  EXPECT_NEAR(rise115 / rise80, 115.0 / 80.0, 0.01 * 115.0 / 80.0);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("temp_c_C"), std::string::npos);
}

TEST(ThermalSurrogateBadInput, MismatchedSeriesAreRejectedNamingThem) {
  const ThermalSurrogate s(ThermalSurrogateParameters{});
  try {
    s.run({0, 1, 2}, {100, 100}, {1, 1, 1}, {});
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("speed_rpm"), std::string::npos) << e.what();
  }
}

TEST(ThermalSurrogateBadInput, NegativeSpeedIsRejectedNamingTheIndex) {
  const ThermalSurrogate s(ThermalSurrogateParameters{});
  try {
    s.run({0, 1, 2}, {100, -1, 0}, {1, 1, 1}, {});
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("speed_rpm[1] = -1"), std::string::npos) << e.what();
  }
}

TEST(ThermalSurrogateBadInput, HeatShareAboveOneIsRejectedNamingTheScale) {
  ThermalSurrogateParameters p;
  p.heat_share_scale = 1.25; // eta = 0.8364 -> 1.05
  try {
    const ThermalSurrogate s(p);
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("heat_share_scale = 1.25"), std::string::npos) << e.what();
  }
}

TEST(ThermalSurrogateBadInput, NonIncreasingTimeIsRejected) {
  const ThermalSurrogate s(ThermalSurrogateParameters{});
  EXPECT_THROW(s.run({0, 1, 1}, {1, 1, 1}, {1, 1, 1}, {}), common::InputError);
}

TEST(ThermalSurrogate, PaperStopThermocoupleTemperatureLiesBesideTheFeOnTheCoarseDisc) {
  // Not a calibration: the FE stage's thermocouple history (revolution-averaged uniform pad
  // pressure, no T-M feedback, the coarse paper disc) and the surrogate on the same stop, with
  // every input at its default. M_b = 2 mu P s R_e, omega linear to 0 at 6.15 s.
  const common::CsvTable fe =
      common::read_csv(std::string(BRAKE_SOURCE_DIR) +
                       "/tests/closeloop/data/fe_coarse_disc_stop_thermocouples.csv");
  const auto t = fe.column_values("time_s");
  const auto fe_inner = fe.column_values("temp_inner_C");
  const double torque = 0.413 * 2 * 45e5 * 1.96e-3 * 0.0957;
  Stop stop;
  for (const double tk : t) {
    stop.t.push_back(tk);
    stop.rpm.push_back(std::max(0.0, 1200 * (1 - tk / 6.15)));
    stop.torque.push_back(torque);
  }
  const ThermalSurrogate s(ThermalSurrogateParameters{});
  const auto r = s.run(stop.t, stop.rpm, stop.torque, {SensorPosition{"temp_inner_C", "inner"}});
  const auto& sur = r.sensor_C.at("temp_inner_C");
  double max_diff = 0, fe_peak = 0, sur_peak = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    max_diff = std::max(max_diff, std::abs(sur[k] - fe_inner[k]));
    fe_peak = std::max(fe_peak, fe_inner[k]);
    sur_peak = std::max(sur_peak, sur[k]);
  }
  std::printf("FE peak %.2f C, surrogate peak %.2f C, max |difference| %.2f C\n", fe_peak, sur_peak,
              max_diff);
  for (std::size_t k = 0; k < t.size(); k += 10)
    std::printf("  t %.2f FE %.2f surrogate %.2f\n", t[k], fe_inner[k], sur[k]);
  // Measured: peaks 178.76 (FE) and 178.46 C (surrogate); the largest difference, 15 C, is early
  // (0.1-0.5 s), where the coarse mesh's single linear element through each 6.5 mm plate cannot
  // resolve the surface gradient (penetration depth 2 sqrt(kappa t) = 5 mm at 0.5 s) and the FE
  // lags the semi-infinite solution the surrogate follows; from 3 s on they agree within 4 C.
  EXPECT_NEAR(sur_peak, fe_peak, 2.0);
  EXPECT_LT(max_diff, 16.0);
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= 3.0) {
      EXPECT_NEAR(sur[k], fe_inner[k], 4.0) << "t = " << t[k];
    }
}
