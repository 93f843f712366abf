// Whole-stop behaviour of the model: bounded default stop, energy balance, order and phase of
// the response, insensitivity to the pad inertia J and to the integrator's tolerance and step.
#include "judder/judder_simulation.h"
#include "judder_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace {

using judder::testing::parameters;

judder::JudderRun run_with(const std::vector<std::string>& overrides) {
  const auto p = parameters(overrides);
  const judder::JudderSimulation sim(p, judder::make_excitation(p));
  return sim.run();
}

const std::vector<double>& column(const judder::JudderSeries& s, const std::string& name) {
  for (std::size_t k = 0; k < s.extra_names.size(); ++k)
    if (s.extra_names[k] == name)
      return s.extra_columns[k];
  throw std::runtime_error("no column " + name);
}

// Complex amplitude of order n of signal y over the samples with t in [t0, t1]: a least-squares
// fit of c + A cos(n a) + B sin(n a) in the disc angle (an independent, tiny order analysis).
std::complex<double> order_component(
    const judder::JudderSeries& s, const std::vector<double>& y, double n, double t0, double t1) {
  Eigen::MatrixXd A(0, 3);
  std::vector<double> rows_y;
  std::vector<Eigen::RowVector3d> rows;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.time_s[i] < t0 || s.time_s[i] > t1)
      continue;
    const double a = 2 * M_PI * s.revolutions[i] * n;
    rows.emplace_back(1.0, std::cos(a), std::sin(a));
    rows_y.push_back(y[i]);
  }
  A.resize(rows.size(), 3);
  Eigen::VectorXd b(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    A.row(i) = rows[i], b(i) = rows_y[i];
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  return {c(1), c(2)}; // A cos + B sin = Re[(A - iB) e^{i n a}]: phase = atan2(B, A)
}

TEST(JudderRun, DefaultStopIsBoundedEndsAtStandstillAndConservesEnergy) {
  const auto run = run_with({});
  ASSERT_TRUE(run.stopped);
  EXPECT_GT(run.stop_time_s, 4.0);
  EXPECT_LT(run.stop_time_s, 9.0);
  const auto& s = run.series;
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_TRUE(std::isfinite(s.pressure_bar[i]) && std::isfinite(s.torque_Nm[i]));
    ASSERT_LT(std::abs(s.bpv_bar[i]), 10.0) << "t = " << s.time_s[i];
    ASSERT_LT(std::abs(s.btv_Nm[i]), 300.0) << "t = " << s.time_s[i];
  }
  // Eq. (14): int M_b omega dt = 1/2 I (omega0^2 - omega_end^2), from the output samples
  // (trapezoids at 2 kHz; the remaining 1 rpm holds 2e-6 of the energy).
  double w = 0;
  for (std::size_t i = 1; i < s.size(); ++i)
    w += 0.5 * (s.torque_Nm[i] * s.speed_rpm[i] + s.torque_Nm[i - 1] * s.speed_rpm[i - 1]) * M_PI /
         30 * (s.time_s[i] - s.time_s[i - 1]);
  // the last partial sample interval up to the stop time
  w += s.torque_Nm.back() * s.speed_rpm.back() * M_PI / 30 * (run.stop_time_s - s.time_s.back());
  EXPECT_NEAR(w / run.kinetic_energy_J, 1.0, 0.005);
}

TEST(JudderRun, SecondOrderDtvGivesBpvAndBtvAtTwiceTheRotationFrequency) {
  // Huge inertia: the speed stays at 1200 rpm (-0.2 % in 0.5 s), frequency = order x 20 Hz.
  for (int order : {1, 2}) {
    const auto run = run_with({"Stop/Rotating inertia=1e5", "Stop/Maximum duration=0.5",
                               "Excitation/DTV0 harmonics=" + std::to_string(order) + ":46:0"});
    const auto& s = run.series;
    // DFT magnitude of BPV and BTV over the last 0.4 s, on a 1 Hz grid 5-100 Hz.
    for (const auto* y : {&s.bpv_bar, &s.btv_Nm}) {
      double best_f = 0, best = 0;
      for (double f = 5; f <= 100; f += 1) {
        std::complex<double> acc = 0;
        for (std::size_t i = 0; i < s.size(); ++i)
          if (s.time_s[i] >= 0.1)
            acc += (*y)[i] * std::exp(std::complex<double>(0, -2 * M_PI * f * s.time_s[i]));
        if (std::abs(acc) > best)
          best = std::abs(acc), best_f = f;
      }
      EXPECT_NEAR(best_f, 20.0 * order, 0.5) << "order " << order;
    }
  }
}

TEST(JudderRun, ContactPointsSeeTheWaveInTurnAndPressureFollowsTheirMean) {
  const auto run = run_with({"Stop/Maximum duration=0.6"});
  const auto& s = run.series;
  const auto c1 = order_component(s, column(s, "h_P1_um"), 2, 0.2, 0.6);
  const auto c2 = order_component(s, column(s, "h_P2_um"), 2, 0.2, 0.6);
  const auto c3 = order_component(s, column(s, "h_P3_um"), 2, 0.2, 0.6);
  auto phase_deg = [](std::complex<double> c) {
    return std::atan2(c.imag(), c.real()) * 180 / M_PI;
  };
  // h = A cos(2 (a + offset)): in the disc angle a, P1 is 2 x 12 deg ahead of P2, P3 24 behind.
  EXPECT_NEAR(phase_deg(c2) - phase_deg(c1), 24.0, 0.1);
  EXPECT_NEAR(phase_deg(c3) - phase_deg(c2), 24.0, 0.1);
  EXPECT_NEAR(std::abs(c1), 46.0, 0.05);
  // BPV is quasi-static at 40 Hz (modes >> 40 Hz): in phase with the mean of the three inputs
  // (that of P2, by symmetry) up to the small lead of the hydraulic damping c_hc (~2.5 deg),
  // and of amplitude gain x (1 + 2 cos 24 deg) / 3 x 46 um.
  const auto cp = order_component(s, s.bpv_bar, 2, 0.2, 0.6);
  EXPECT_NEAR(phase_deg(cp) - phase_deg(c2), 0.0, 6.0);
  const double mean_factor = (1 + 2 * std::cos(24 * M_PI / 180)) / 3;
  EXPECT_NEAR(std::abs(cp) / (0.0746 * mean_factor * 46.0), 1.0, 0.05);
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

TEST(JudderRun, ResultsAreInsensitiveToPadInertiaAndIntegratorSettings) {
  const std::vector<std::string> base = {"Stop/Maximum duration=0.5"};
  const auto ref = run_with(base);
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), base.begin(), base.end());
    return run_with(extra);
  };
  const double bpv_pp = 6.5, btv_pp = 100.0; // scales of the judder signals [bar], [N m]
  // J x 100 (radius of gyration 14 mm) and J / 10: the rotation mode moves, the judder doesn't.
  for (const char* J : {"9e-5", "9e-8"}) {
    const auto r = with({std::string("Caliper/Inner pad inertia=") + J,
                         std::string("Caliper/Outer pad inertia=") + J});
    EXPECT_LT(max_abs_difference(r.series.bpv_bar, ref.series.bpv_bar), 0.005 * bpv_pp) << J;
    EXPECT_LT(max_abs_difference(r.series.btv_Nm, ref.series.btv_Nm), 0.005 * btv_pp) << J;
  }
  // 100 x tighter tolerance, and a 10 x smaller maximum step.
  for (const auto& o : std::vector<std::vector<std::string>>{
           {"Integrator/Relative tolerance=1e-8", "Integrator/Displacement tolerance=1e-12"},
           {"Integrator/Maximum step=5e-5"}}) {
    const auto r = with(o);
    EXPECT_LT(max_abs_difference(r.series.bpv_bar, ref.series.bpv_bar), 1e-3 * bpv_pp);
    EXPECT_LT(max_abs_difference(r.series.btv_Nm, ref.series.btv_Nm), 1e-3 * btv_pp);
  }
}

double
max_abs_in(const judder::JudderSeries& s, const std::vector<double>& y, double t0, double t1) {
  double m = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.time_s[i] >= t0 && s.time_s[i] <= t1)
      m = std::max(m, std::abs(y[i]));
  return m;
}

TEST(JudderRun, StartsOnTheSteadyJudderResponseWithoutStartUpTransient) {
  // The tangential pad motion is held by the Coulomb back-plate friction in a stick-slip cycle
  // (+-3.7 um inner, +-6.6 um outer at 1200 rpm); the frictionless quasi-static start put it
  // 20-40 um off that cycle. With the start-up revolutions the first 50 ms look like the next.
  const std::vector<std::string> o = {"Stop/Maximum duration=0.15", "Stop/Rotating inertia=1e5"};
  const auto run = run_with(o);
  const auto& s = run.series;
  for (const char* name : {"x_ti_um", "x_to_um"}) {
    const double first = max_abs_in(s, column(s, name), 0.0, 0.05);
    const double later = max_abs_in(s, column(s, name), 0.1, 0.15);
    EXPECT_NEAR(first / later, 1.0, 0.03) << name;
  }
  EXPECT_NEAR(max_abs_in(s, s.bpv_bar, 0.0, 0.05) / max_abs_in(s, s.bpv_bar, 0.1, 0.15), 1.0,
              0.005);
  // The start-up state is converged: 3 (default) and 6 revolutions give the same stop start.
  auto p3 = parameters(o), p6 = parameters(o);
  p6.startup_revolutions = 6;
  const judder::JudderSimulation s3(p3, judder::make_excitation(p3)),
      s6(p6, judder::make_excitation(p6));
  const judder::JudderModel::Vector x3 = s3.initial_state(), x6 = s6.initial_state();
  // To 3 % of the smallest cycle amplitude (x_ti: 3.7 um; rotations 100 urad), the bound of the
  // transient check above: the Coulomb-held stick state still creeps by ~1 % of x_ti's cycle
  // between 3 and 6 revolutions (44 nm), without visible effect on the figures (< 1e-4 bar).
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(x3(i), x6(i), i == 2 || i == 5 ? 3e-6 : 1.1e-7) << "state " << i;
  EXPECT_DOUBLE_EQ(x3(judder::JudderModel::speed_index), 1200 * M_PI / 30);
  EXPECT_DOUBLE_EQ(x3(judder::JudderModel::angle_index), 0.0);
  // Without start-up revolutions the old transient is back: the test can fail.
  const auto cold = run_with(
      {"Stop/Maximum duration=0.15", "Stop/Rotating inertia=1e5", "Stop/Start-up revolutions=0"});
  EXPECT_GT(max_abs_in(cold.series, column(cold.series, "x_ti_um"), 0.0, 0.05),
            2 * max_abs_in(cold.series, column(cold.series, "x_ti_um"), 0.1, 0.15));
}

TEST(JudderRun, StopTimeIsLocatedAtTheStandstillSpeed) {
  const auto run = run_with({"Friction/Disc-pad model=constant", "Excitation/DTV0 source=none",
                             "Stop/Standstill speed=0"});
  ASSERT_TRUE(run.stopped);
  // constant mu, no DTV: M_b = 2 mu P0 s R_e exactly, so t_stop = I omega0 / M_b
  const auto p = parameters();
  const double Mb = 2 * 0.4 * 45e5 * 1.96e-3 * 0.0957;
  EXPECT_NEAR(run.stop_time_s, p.inertia() * 1200 * M_PI / 30 / Mb, 1e-6);
  EXPECT_NEAR(run.final_speed_rpm, 0.0, 1e-6);
}

} // namespace
