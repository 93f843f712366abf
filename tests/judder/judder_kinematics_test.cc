// The judder model driven by prescribed disc kinematics (the close-loop's measured angle and
// speed): a free stop's own kinematics reproduce its pressure and torque, the angle does not
// drift, the inertia no longer enters, and the free stop obeys the speed balance that the
// close-loop checks measured runs against.
#include "judder_test_support.h"

#include "common/disc_kinematics.h"
#include "judder/analysis/revolution_stats.h"
#include "judder/judder_simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace {

using judder::testing::parameters;

const std::vector<std::string> short_stop = {"Stop/Initial speed=300", "Output/Sample rate=4000",
                                             "Output/Extra columns=false",
                                             "Stop/Initial disc angle=30"};

judder::JudderRun run(const judder::JudderRunParameters& p) {
  const judder::JudderSimulation sim(p, judder::make_excitation(p));
  return sim.run();
}

// The kinematics of a run, as the close-loop builds them from a measured record.
std::shared_ptr<const common::DiscKinematics> kinematics_of(const judder::JudderRun& r,
                                                            double a0_deg) {
  const auto& s = r.series;
  std::vector<double> angle(s.size());
  for (std::size_t k = 0; k < s.size(); ++k)
    angle[k] = a0_deg + 360.0 * s.revolutions[k];
  // The record goes on at standstill for 0.2 s (as a dynamometer's does).
  std::vector<double> t = s.time_s, w = s.speed_rpm;
  const double dt = t[1] - t[0];
  for (int j = 1; j <= 800; ++j) {
    t.push_back(s.time_s.back() + j * dt);
    angle.push_back(angle.back());
    w.push_back(0.0);
  }
  return std::make_shared<const common::DiscKinematics>(
      common::DiscKinematics::fit(t, angle, w, {}));
}

double max_bpv(const judder::JudderSeries& s) {
  return judder::analysis::max_peak_to_peak(
      judder::analysis::revolution_stats(s.time_s, s.revolutions, s.pressure_bar));
}

} // namespace

TEST(JudderKinematics, AFreeStopIsReproducedByItsOwnKinematics) {
  const auto p = parameters(short_stop);
  const judder::JudderRun free = run(p);
  auto q = p;
  q.kinematics = kinematics_of(free, 30.0);
  const judder::JudderRun driven = run(q);
  // Same pressure and torque, sample by sample, to a small fraction of their variation (the
  // spline smooths the 40 Hz speed wobble the free stop's BTV causes).
  const double bpv = max_bpv(free.series);
  ASSERT_GT(bpv, 1.0);
  EXPECT_NEAR(max_bpv(driven.series), bpv, 0.005 * bpv);
  double worst_p = 0, worst_m = 0;
  const std::size_t n = std::min(free.series.size(), driven.series.size());
  for (std::size_t k = 0; k + 20 < n; ++k) {
    worst_p =
        std::max(worst_p, std::abs(free.series.pressure_bar[k] - driven.series.pressure_bar[k]));
    // Torque up to 0.2 s before the stop: near standstill the friction law's slope d mu / dv
    // grows without bound and turns the spline's last ~0.01 rpm into N m (the close-loop leaves
    // that time out of its residual for the same reason).
    if (free.series.time_s[k] < free.stop_time_s - 0.2)
      worst_m = std::max(worst_m, std::abs(free.series.torque_Nm[k] - driven.series.torque_Nm[k]));
  }
  EXPECT_LT(worst_p, 0.01 * bpv);
  const double btv = judder::analysis::max_peak_to_peak(judder::analysis::revolution_stats(
      free.series.time_s, free.series.revolutions, free.series.torque_Nm));
  // The torque sees the speed through mu(v): the spline's smoothing of the BTV's speed wobble
  // shows there, at a small fraction of the BTV (159 N m peak to peak here).
  EXPECT_LT(worst_m, 0.02 * btv);
  // The stop ends at the kinematics' standstill.
  EXPECT_TRUE(driven.stopped);
  EXPECT_NEAR(driven.stop_time_s, q.kinematics->stop_time_s(), 1e-9);
  EXPECT_NEAR(driven.stop_time_s, free.stop_time_s, 0.01);
}

TEST(JudderKinematics, TheAngleFollowsTheKinematicsWithoutDrift) {
  const auto p = parameters(short_stop);
  const judder::JudderRun free = run(p);
  auto q = p;
  q.kinematics = kinematics_of(free, 30.0);
  const judder::JudderRun driven = run(q);
  const auto& s = driven.series;
  double worst = 0;
  for (std::size_t k = 0; k < s.size(); ++k)
    worst = std::max(worst, std::abs(q.kinematics->angle_deg(s.time_s[k]) -
                                     (q.kinematics->angle_deg(0.0) + 360.0 * s.revolutions[k])));
  EXPECT_LT(worst, 1e-3); // deg, over a 1.7 s stop of 4 revolutions
}

TEST(JudderKinematics, WithPrescribedKinematicsTheInertiaDoesNotEnter) {
  const auto p = parameters(short_stop);
  const judder::JudderRun free = run(p);
  auto q = p;
  q.kinematics = kinematics_of(free, 30.0);
  auto heavy = q;
  heavy.given_inertia_kgm2 = 3 * p.inertia();
  const auto a = run(q), b = run(heavy);
  ASSERT_EQ(a.series.size(), b.series.size());
  for (std::size_t k = 0; k < a.series.size(); k += 50)
    EXPECT_NEAR(a.series.pressure_bar[k], b.series.pressure_bar[k], 1e-9);
}

TEST(JudderKinematics, AFreeStopObeysTheSpeedBalance) {
  // I domega/dt = -M_b (Eq. 14): the kinematics' deceleration against the stop's own torque,
  // block means over whole revolutions (the orders average out), within 0.5 %: the spline
  // (knots 0.1 s) follows part of the 10 Hz speed wobble that the BTV (~160 N m peak to peak)
  // causes, whose bound in a one-revolution mean is BTV / 2 pi ~ 25 N m (3 %); the close-loop
  // gives its speed balance this uncertainty.
  const auto p = parameters(short_stop);
  const judder::JudderRun free = run(p);
  const auto k = kinematics_of(free, 30.0);
  const auto& s = free.series;
  long rev = 0;
  double sum_m = 0, sum_b = 0;
  std::size_t n = 0, blocks = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (static_cast<long>(std::floor(s.revolutions[i])) != rev) {
      if (n > 100 && s.time_s[i] < k->stop_time_s() - 0.2) {
        EXPECT_NEAR(sum_b / n, sum_m / n, 0.005 * sum_m / n) << "revolution " << rev;
        ++blocks;
      }
      rev = static_cast<long>(std::floor(s.revolutions[i]));
      sum_m = sum_b = 0, n = 0;
    }
    sum_m += s.torque_Nm[i];
    sum_b += -p.inertia() * k->omega_dot_radps2(s.time_s[i]);
    ++n;
  }
  EXPECT_GE(blocks, 3u);
}
