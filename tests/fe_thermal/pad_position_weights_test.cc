// The history weighting of the pad positions (pad_position_weights.h): the angle binning of a
// stop history against closed forms, the whole-revolution window, conservation, a constant
// history giving exactly the uniform revolution average, and a phase-locked 2nd-order pressure
// P (1 + eps cos 2(a - a0)) giving a 2nd-order heat input of the closed-form amplitude
// eps sin(L)/L at the closed-form disc angle. The truths are closed forms of the history and of
// the pad's footprint (PadContactModel::contains), not values of the weighting code.
#include "../support/harmonic.h"
#include "fe_thermal/material_properties.h"
#include "fe_thermal/pad_contact_model.h"
#include "fe_thermal/pad_position_weights.h"
#include "fe_thermal/stop_history.h"
#include "fe_thermal/swept_pad_load.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace fe_thermal;
namespace fs = std::filesystem;

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double clamp_force = 45e5 * 1.96e-3;

PadContactModel default_pad() {
  return PadContactModel(PadContactModel::Options{}, MaterialProperties::paper_table2().lining);
}

/// A judder-like timeseries.csv at constant speed n [rpm] over t_end [s], sampled at `rate`
/// [Hz], with P(a) [bar] as a function of the unwrapped disc angle a [rad] (a(0) = 0), mu 0.4,
/// and, if given, the friction torque M(a) [N m] (column torque_Nm).
fs::path write_history(const std::string& name,
                       double rpm,
                       double t_end,
                       double rate,
                       const std::function<double(double)>& P,
                       const std::function<double(double)>& M = nullptr) {
  const fs::path f = fs::path(BRAKE_TEST_TMP) / "pad_position_weights" / (name + ".csv");
  fs::create_directories(f.parent_path());
  std::ofstream out(f);
  out.precision(17);
  out << "time_s,speed_rpm,angle_deg,revolutions,pressure_bar,mu" << (M ? ",torque_Nm" : "")
      << "\n";
  const double w = rpm * 2 * pi / 60;
  const long n = std::lround(t_end * rate);
  for (long i = 0; i <= n; ++i) {
    const double t = double(i) / rate, a = w * t;
    const double deg = std::fmod(a * 180 / pi, 360.0);
    out << t << "," << rpm << "," << deg << "," << a / (2 * pi) << "," << P(a) << ",0.4";
    if (M)
      out << "," << M(a);
    out << "\n";
  }
  return f;
}

using test_support::harmonic;

double wrap_pm_half_pi(double x) { // for 2nd-order phases: x modulo pi in (-pi/2, pi/2]
  x = std::fmod(x, pi);
  if (x > pi / 2)
    x -= pi;
  if (x <= -pi / 2)
    x += pi;
  return x;
}
} // namespace

TEST(StopHistoryBins, TimeAndPressureImpulsePerArcMatchTheClosedFormOfAPhaseLockedPressure) {
  // Constant speed 1200 rpm, P = 45 (1 + 0.2 cos 2a), sampled every 0.05 deg: over one
  // revolution arc [b0, b1] holds dt = (b1 - b0)/w and int P dt = 45/w [(b1 - b0) + 0.1 (sin 2b1 -
  // sin 2b0)] (the piecewise-linear samples differ from the cosine by O(h^2) ~ 1e-7 relative).
  const double rpm = 1200, w = rpm * 2 * pi / 60;
  const fs::path f = write_history("bins", rpm, 0.2, 144000.0,
                                   [](double a) { return 45.0 * (1 + 0.2 * std::cos(2 * a)); });
  const StopHistory h = StopHistory::read_csv(f, 0.2);
  std::vector<double> starts;
  for (int k = 0; k < 36; ++k)
    starts.push_back(-pi / 36 + k * 2 * pi / 36); // arcs centred on 0, 10, 20, ... deg
  const double T = 2 * pi / w;
  const StopHistory::AngleBins b = h.bin_by_angle(0.01, 0.01 + T, starts);
  double total = 0;
  for (int k = 0; k < 36; ++k) {
    const double b0 = starts[k], b1 = b0 + 2 * pi / 36;
    EXPECT_NEAR(b.time_s[k], (b1 - b0) / w, 1e-12) << k;
    const double impulse = 45.0 / w * ((b1 - b0) + 0.1 * (std::sin(2 * b1) - std::sin(2 * b0)));
    EXPECT_NEAR(b.pressure_bar_s[k], impulse, 2e-7 * impulse) << k;
    // mu P omega dt = mu P da: the energy per arc does not depend on the speed.
    EXPECT_NEAR(b.friction_energy[k], 0.4 * w * impulse, 2e-7 * 0.4 * w * impulse) << k;
    total += b.time_s[k];
  }
  EXPECT_NEAR(total, T, 1e-12);
}

TEST(PadPositionWeights, WindowCoversWholeRevolutionsAndTheLastRevolutionAtTheEnd) {
  // 1200 rpm: 50 ms per revolution.
  const fs::path f = write_history("window", 1200, 0.5, 20000.0, [](double) { return 45.0; });
  const StopHistory h = StopHistory::read_csv(f, 0.5);
  auto [a, b] = PadPositionWeights::window(h, 0.1, 0.05); // one revolution
  EXPECT_DOUBLE_EQ(a, 0.1);
  EXPECT_NEAR(b, 0.15, 1e-9);
  std::tie(a, b) = PadPositionWeights::window(h, 0.1, 0.01); // shorter interval: still one
  EXPECT_NEAR(b, 0.15, 1e-9);
  std::tie(a, b) = PadPositionWeights::window(h, 0.1, 0.11); // 2.2 revolutions -> 2
  EXPECT_NEAR(b, 0.2, 1e-9);
  std::tie(a, b) = PadPositionWeights::window(h, 0.48, 0.05); // past the end: the last one
  EXPECT_NEAR(a, 0.45, 1e-9);
  EXPECT_DOUBLE_EQ(b, 0.5);
}

TEST(PadPositionWeights, ConstantHistoryGivesExactlyTheUniformRevolutionAverage) {
  const PadContactModel pad = default_pad();
  const SweptPadLoad sweep(pad, SweptPadLoad::Options{});
  const PolarGrid g = PolarGrid::uniform(0.066, 0.120, 8, 108);
  // A face with a 2nd-order wave (the pad solutions differ from position to position).
  const PolarField face = PolarField::sample(
      g, [](double r, double phi) { return 20e-6 * std::cos(2 * phi) + 5e-6 * (r - 0.09) / 0.03; });
  const SweptPadLoad::Result ref = sweep.compute(face, clamp_force);
  const SweptPadLoad::Positions pos = sweep.positions(g);

  // (a) Constant speed, pressure and mu: every weight is the uniform one.
  const fs::path f = write_history("constant", 1200, 0.3, 10000.0, [](double) { return 45.0; });
  const StopHistory h = StopHistory::read_csv(f, 0.3);
  const auto [w0, w1] = PadPositionWeights::window(h, 0.05, 0.05);
  const PadPositionWeights pw = PadPositionWeights::from_history(h, w0, w1, pos.centre_angles_rad,
                                                                 pos.gap_minus_rad, pos.weights);
  ASSERT_FALSE(pw.uniform);
  for (std::size_t k = 0; k < pos.weights.size(); ++k) {
    EXPECT_NEAR(pw.heat[k], pos.weights[k], 1e-12) << k;
    EXPECT_NEAR(pw.pressure[k], pos.weights[k], 1e-12) << k;
    EXPECT_NEAR(pw.force[k], 1.0, 1e-12) << k;
  }
  const SweptPadLoad::Result res = sweep.compute(face, clamp_force, &pw);
  const double scale = ref.mean_pressure.values().maxCoeff();
  EXPECT_LT((res.mean_pressure.values() - ref.mean_pressure.values()).cwiseAbs().maxCoeff(),
            1e-11 * scale);
  EXPECT_LT((res.heat_pressure.values() - ref.mean_pressure.values()).cwiseAbs().maxCoeff(),
            1e-11 * scale);
  // Without weights pheat is pbar itself.
  EXPECT_EQ(ref.heat_pressure.values(), ref.mean_pressure.values());

  // (b) A decelerating stop at constant pressure and mu: the heat weights are still the uniform
  // ones (the friction energy per unit angle mu P does not depend on the speed), the time
  // shares follow the dwell time.
  const StopHistory d = StopHistory::constant_deceleration(1200, 6.15, 45, 0.4, 0.0);
  for (const double t : {0.0, 3.0, 6.0}) {
    const auto [d0, d1] = PadPositionWeights::window(d, t, 0.05);
    const PadPositionWeights dw = PadPositionWeights::from_history(d, d0, d1, pos.centre_angles_rad,
                                                                   pos.gap_minus_rad, pos.weights);
    ASSERT_FALSE(dw.uniform) << t;
    double max_dev = 0, max_tau_dev = 0;
    for (std::size_t k = 0; k < pos.weights.size(); ++k) {
      max_dev = std::max(max_dev, std::abs(dw.heat[k] / pos.weights[k] - 1));
      max_tau_dev = std::max(max_tau_dev, std::abs(dw.pressure[k] / pos.weights[k] - 1));
      EXPECT_NEAR(dw.force[k], 1.0, 1e-12);
    }
    // Between its samples (1.5 ms) the history's angle is linear while omega is linear too, so
    // the binned mu P omega dt departs from mu P da by O(d omega / omega) per sample interval
    // (2.5e-4 at the start, ~1e-2 near standstill), averaged over the arc's samples.
    EXPECT_LT(max_dev, 1e-3) << t;
    const SweptPadLoad::Result rd = sweep.compute(face, clamp_force, &dw);
    EXPECT_LT((rd.heat_pressure.values() - ref.mean_pressure.values()).cwiseAbs().maxCoeff(),
              1e-3 * scale)
        << t;
    if (t == 6.0) { // near standstill the dwell time varies strongly over the last revolution
      EXPECT_GT(max_tau_dev, 0.1);
    }
  }
}

TEST(PadPositionWeights, PhaseLockedSecondOrderPressureGivesTheClosedFormHeatPatternAndConserves) {
  // P = 45 (1 + eps cos 2(a - a0)) at constant speed and mu. On a flat face every position is in
  // full contact (p_k = F_k / F p_1), so the heat input at disc angle phi is the footprint
  // average of the positions' energy shares: with the pad on psi in [-th_l, th_t],
  //   pheat(r, phi) ~ int_{footprint(r)} (1 + eps s cos 2(phi + psi - a0)) dpsi,
  // s = sin(d)/d the bin average of the 2nd order over a position's arc d. Its 2nd-order
  // amplitude relative to the mean is eps s sin(L)/L (L = th_l + th_t), its maximum at
  // phi = a0 - psi_c, psi_c = (th_t - th_l)/2: where the disc point was under the pad's centre
  // when the pad centre line was at the pressure maximum a0.
  const double eps = 0.2, a0 = 40.0 * pi / 180.0, rpm = 1200;
  const PadContactModel pad = default_pad();
  const auto& geo = pad.geometry();
  const SweptPadLoad sweep(pad, SweptPadLoad::Options{});
  const std::size_t n_a = 216;
  const PolarGrid g = PolarGrid::uniform(geo.inner_radius_m, geo.outer_radius_m, 6, n_a);
  const PolarField flat(g, Eigen::MatrixXd::Zero(6, n_a));
  const SweptPadLoad::Positions pos = sweep.positions(g);
  const fs::path f = write_history("phase", rpm, 0.3, 100000.0, [&](double a) {
    return 45.0 * (1 + eps * std::cos(2 * (a - a0)));
  });
  const StopHistory h = StopHistory::read_csv(f, 0.3);
  const auto [w0, w1] = PadPositionWeights::window(h, 0.1, 0.05);
  const PadPositionWeights pw = PadPositionWeights::from_history(h, w0, w1, pos.centre_angles_rad,
                                                                 pos.gap_minus_rad, pos.weights);
  const SweptPadLoad::Result res = sweep.compute(flat, clamp_force, &pw);

  // Conservation: both fields carry the clamp force, the sweep corrects nothing on a flat face.
  EXPECT_NEAR(res.heat_pressure.integral(), clamp_force, 1e-10 * clamp_force);
  EXPECT_NEAR(res.mean_pressure.integral(), clamp_force, 1e-10 * clamp_force);
  EXPECT_NEAR(res.heat_force_correction, 1.0, 1e-9);

  const double d = 2 * pi / n_a, s = std::sin(d) / d;
  const double L = geo.leading_angle_rad + geo.trailing_angle_rad;
  const double psi_c = 0.5 * (geo.trailing_angle_rad - geo.leading_angle_rad);
  const double expected_rel = eps * s * std::sin(L) / L;
  for (const std::size_t i : {std::size_t(1), std::size_t(3), std::size_t(4)}) {
    const double r = g.radii_m[i];
    ASSERT_TRUE(pad.contains(r, 0.0));
    std::vector<double> heat(n_a), pressure(n_a);
    for (std::size_t j = 0; j < n_a; ++j) {
      heat[j] = res.heat_pressure.values()(i, j);
      pressure[j] = res.mean_pressure.values()(i, j);
    }
    double mean = 0;
    for (const double v : heat)
      mean += v / n_a;
    const auto [A2, ph2] = harmonic(heat, 2);
    EXPECT_NEAR(A2 / mean, expected_rel, 2e-3 * eps) << "radius " << r;
    // cos(2 phi - ph2) peaks at phi = ph2 / 2.
    EXPECT_NEAR(wrap_pm_half_pi(ph2 / 2 - (a0 - psi_c)), 0.0, 0.2 * pi / 180) << "radius " << r;
    // No other order than the 2nd (and the mean) is excited.
    EXPECT_LT(harmonic(heat, 1).first / mean, 1e-6);
    EXPECT_LT(harmonic(heat, 4).first / mean, 1e-3 * eps);
    // Constant speed: the time-mean pressure has the same pattern.
    const auto [P2, pp2] = harmonic(pressure, 2);
    EXPECT_NEAR(P2 / mean, expected_rel, 2e-3 * eps);
    EXPECT_NEAR(wrap_pm_half_pi(pp2 / 2 - (a0 - psi_c)), 0.0, 0.2 * pi / 180);
  }
}

TEST(PadPositionWeights, WithATorqueColumnTheHeatFollowsTheFrictionTorqueAndTheLoadThePressure) {
  // The judder's friction torque M_b (its contact forces) varies, the hydraulic pressure does
  // not: M = 650 (1 + eps cos 2(a - a0)) N m, P = 45 bar, constant speed. The friction energy per
  // arc is int M omega dt = int M da (closed form), the heat input gets the closed-form pattern
  // eps sinc sin(L)/L at phi = a0 - psi_c, the time-mean pressure and the clamp forces none.
  const double eps = 0.15, a0 = -25.0 * pi / 180.0, rpm = 1200, w = rpm * 2 * pi / 60;
  const fs::path f = write_history(
      "torque", rpm, 0.3, 100000.0, [](double) { return 45.0; },
      [&](double a) { return 650.0 * (1 + eps * std::cos(2 * (a - a0))); });
  const StopHistory h = StopHistory::read_csv(f, 0.3);
  ASSERT_TRUE(h.has_torque());
  std::vector<double> starts;
  for (int k = 0; k < 24; ++k)
    starts.push_back(k * 2 * pi / 24);
  const StopHistory::AngleBins b = h.bin_by_angle(0.1, 0.1 + 2 * pi / w, starts);
  for (int k = 0; k < 24; ++k) {
    const double b0 = starts[k], b1 = b0 + 2 * pi / 24;
    const double energy =
        650.0 * ((b1 - b0) + 0.5 * eps * (std::sin(2 * (b1 - a0)) - std::sin(2 * (b0 - a0))));
    EXPECT_NEAR(b.friction_energy[k], energy, 1e-6 * energy) << k;
  }

  const PadContactModel pad = default_pad();
  const auto& geo = pad.geometry();
  const SweptPadLoad sweep(pad, SweptPadLoad::Options{});
  const std::size_t n_a = 216;
  const PolarGrid g = PolarGrid::uniform(geo.inner_radius_m, geo.outer_radius_m, 6, n_a);
  const SweptPadLoad::Positions pos = sweep.positions(g);
  const auto [w0, w1] = PadPositionWeights::window(h, 0.1, 0.05);
  const PadPositionWeights pw = PadPositionWeights::from_history(h, w0, w1, pos.centre_angles_rad,
                                                                 pos.gap_minus_rad, pos.weights);
  for (std::size_t k = 0; k < pos.weights.size(); ++k) {
    EXPECT_NEAR(pw.force[k], 1.0, 1e-9);
    EXPECT_NEAR(pw.pressure[k], pos.weights[k], 1e-9);
  }
  const SweptPadLoad::Result res =
      sweep.compute(PolarField(g, Eigen::MatrixXd::Zero(6, n_a)), clamp_force, &pw);
  const double d = 2 * pi / n_a;
  const double L = geo.leading_angle_rad + geo.trailing_angle_rad;
  const double psi_c = 0.5 * (geo.trailing_angle_rad - geo.leading_angle_rad);
  std::vector<double> heat(n_a), pressure(n_a);
  for (std::size_t j = 0; j < n_a; ++j) {
    heat[j] = res.heat_pressure.values()(3, j);
    pressure[j] = res.mean_pressure.values()(3, j);
  }
  double mean = 0;
  for (const double v : heat)
    mean += v / n_a;
  const auto [A2, ph2] = harmonic(heat, 2);
  EXPECT_NEAR(A2 / mean, eps * std::sin(d) / d * std::sin(L) / L, 2e-3 * eps);
  EXPECT_NEAR(wrap_pm_half_pi(ph2 / 2 - (a0 - psi_c)), 0.0, 0.2 * pi / 180);
  EXPECT_LT(harmonic(pressure, 2).first / mean, 1e-9);
  EXPECT_NEAR(res.heat_pressure.integral(), clamp_force, 1e-10 * clamp_force);
}
