// common::DiscKinematics: the measured angle and speed of a stop as a least-squares spline.
// Verified against closed forms (a constant deceleration is a quadratic angle, which a cubic
// spline represents exactly), an encoder's quantisation, the stop's detection on both signals,
// and the fit's covariance against a Monte Carlo estimate.
#include "common/disc_kinematics.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

struct Record {
  std::vector<double> t, angle, speed;
};

// 1200 rpm -> 0 at constant deceleration in T seconds from a0, sampled at rate Hz, followed by
// `tail` seconds at standstill (angle constant, speed 0).
Record constant_deceleration(double T, double a0, double rate, double tail) {
  Record r;
  const double w0 = 1200;
  for (std::size_t k = 0;; ++k) {
    const double t = k / rate;
    if (t > T + tail)
      break;
    const double tt = std::min(t, T);
    r.t.push_back(t);
    r.angle.push_back(a0 + 6.0 * w0 * (tt - tt * tt / (2 * T)));
    r.speed.push_back(t < T ? w0 * (1 - t / T) : 0.0);
  }
  return r;
}

} // namespace

TEST(DiscKinematics, ReproducesAConstantDecelerationExactly) {
  const Record r = constant_deceleration(6.0, 40.0, 2000, 0.5);
  const auto k = common::DiscKinematics::fit(r.t, r.angle, r.speed, {});
  // The stop: the speed signal reads at or below 1 rpm from the last 2.5 ms before T on.
  EXPECT_NEAR(k.stop_time_s(), 6.0, 0.005);
  for (const double t : {0.0, 0.37, 1.5, 3.0, 4.9, 5.8}) {
    EXPECT_NEAR(k.angle_deg(t), 40.0 + 7200 * (t - t * t / 12), 1e-6) << "t = " << t;
    EXPECT_NEAR(k.speed_rpm(t), 1200 * (1 - t / 6), 1e-6) << "t = " << t;
    EXPECT_NEAR(k.acceleration_rpm_s(t), -200, 1e-5) << "t = " << t;
  }
  EXPECT_NEAR(k.initial_speed_rpm(), 1200, 1e-6);
  EXPECT_LT(k.rms_residual_deg(), 1e-8);
  // Standing: speed zero, angle held.
  EXPECT_EQ(k.speed_rpm(6.3), 0.0);
  EXPECT_NEAR(k.angle_deg(6.3), k.angle_deg(k.stop_time_s()), 1e-12);
}

TEST(DiscKinematics, FollowsAQuantisedEncoderToAFractionOfACount) {
  // A 0.1 deg encoder that truncates (lags by half a count on average), noisy speed signal.
  Record r = constant_deceleration(3.0, 10.0, 2000, 0.5);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<double> exact = r.angle;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    r.angle[i] = 0.1 * std::floor(r.angle[i] / 0.1);
    if (r.speed[i] > 0)
      r.speed[i] = std::max(0.0, r.speed[i] + noise(rng));
  }
  const auto k = common::DiscKinematics::fit(r.t, r.angle, r.speed, {});
  double worst = 0;
  for (std::size_t i = 0; i < r.t.size(); i += 7)
    if (r.t[i] > 0.05 && r.t[i] < 2.9)
      worst = std::max(worst, std::abs(k.angle_deg(r.t[i]) - (exact[i] - 0.05)));
  EXPECT_LT(worst, 0.02); // a fifth of a count, against the half-count lag removed
  EXPECT_NEAR(k.speed_rpm(1.5), 600, 0.5);
  EXPECT_NEAR(k.stop_time_s(), 3.0, 0.01);
  // Quantisation noise: sigma = 0.1 / sqrt(12) = 0.029 deg.
  EXPECT_NEAR(k.rms_residual_deg(), 0.1 / std::sqrt(12.0), 0.005);
}

TEST(DiscKinematics, FindsTheStopFromTheAnglePlateauWithoutASpeedZero) {
  // A speed signal that never reads below 5 rpm (an offset sensor): the angle's plateau (the
  // final encoder count) marks the stop.
  Record r = constant_deceleration(2.0, 0.0, 2000, 0.5);
  for (auto& a : r.angle)
    a = 0.1 * std::floor(a / 0.1);
  for (auto& s : r.speed)
    s += 5.0;
  const auto k = common::DiscKinematics::fit(r.t, r.angle, r.speed, {});
  // The last count is reached 0.1 deg before the end of the travel: at the end of a constant
  // deceleration that takes sqrt(2 x 0.1 / 7200 x T) = 7.5 ms.
  EXPECT_NEAR(k.stop_time_s(), 2.0, 0.01);
}

TEST(DiscKinematics, SpeedChangeSigmaMatchesMonteCarlo) {
  // White angle noise of 0.05 deg: the fit's covariance predicts the scatter of a speed change
  // over 0.4 s; 200 realisations estimate it within ~10 %.
  const Record r0 = constant_deceleration(3.0, 0.0, 1000, 0.0);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> d;
  double predicted = 0;
  for (int m = 0; m < 200; ++m) {
    Record r = r0;
    for (auto& a : r.angle)
      a += noise(rng);
    common::DiscKinematics::Options o;
    o.standstill_speed_rpm = -1; // never stands: the record ends while turning
    const auto k =
        common::DiscKinematics::fit(r.t, r.angle, std::vector<double>(r.t.size(), 100.0), o);
    d.push_back(k.speed_rpm(1.6) - k.speed_rpm(1.2));
    predicted += k.speed_difference_sigma_rpm(1.2, 1.6) / 200;
  }
  double mean = 0, var = 0;
  for (const double x : d)
    mean += x / d.size();
  for (const double x : d)
    var += (x - mean) * (x - mean) / (d.size() - 1);
  // 1200 rpm over 3 s: -400 rpm/s, -160 rpm in 0.4 s.
  EXPECT_NEAR(mean, -160.0, 0.2);
  EXPECT_NEAR(std::sqrt(var), predicted, 0.15 * predicted);
}

TEST(DiscKinematics, ShiftedMovesEveryAngleAndNothingElse) {
  const Record r = constant_deceleration(2.0, 5.0, 1000, 0.3);
  const auto k = common::DiscKinematics::fit(r.t, r.angle, r.speed, {});
  const auto s = k.shifted(-1.5);
  for (const double t : {0.0, 0.7, 1.9, 2.2}) {
    EXPECT_NEAR(s.angle_deg(t), k.angle_deg(t) - 1.5, 1e-12);
    EXPECT_EQ(s.speed_rpm(t), k.speed_rpm(t));
  }
  EXPECT_EQ(s.stop_time_s(), k.stop_time_s());
}

TEST(DiscKinematics, BadInputIsAnErrorNamingWhatIsWrong) {
  const Record r = constant_deceleration(1.0, 0.0, 100, 0.0);
  const std::vector<double> few(r.t.begin(), r.t.begin() + 5);
  try {
    (void)common::DiscKinematics::fit(few, few, few, {});
    FAIL() << "no error";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 8"), std::string::npos) << e.what();
  }
  const std::vector<double> still(r.t.size(), 3.0);
  EXPECT_THROW((void)common::DiscKinematics::fit(r.t, still, r.speed, {}), common::InputError);
  EXPECT_THROW((void)common::DiscKinematics::fit(r.t, r.angle, few, {}), common::InputError);
}

TEST(DiscKinematics, UnwrapsAnEncoderSampledBelowTwicePerRevolution) {
  // 31 ms samples at 1200 rpm (223 deg per sample): the speed integral picks the turns.
  std::vector<double> t, a, w;
  for (int k = 0; k < 100; ++k) {
    t.push_back(0.031 * k);
    w.push_back(1200);
    a.push_back(std::fmod(7200.0 * t.back() + 3.0, 360.0));
  }
  const auto u = common::unwrap_encoder_angle(t, a, common::integrate_speed_deg(t, w));
  for (int k = 0; k < 100; ++k)
    EXPECT_NEAR(u[k], 7200.0 * t[k] + 3.0, 1e-9);
}

// The trapezoid is exact for a linear integrand on any grid: a t + b t^2 / 2 at every sample.
TEST(DiscKinematics, CumulativeTrapezoidIsExactForALinearIntegrandOnAnUnevenGrid) {
  const std::vector<double> t{0.0, 0.013, 0.05, 0.051, 0.3, 1.7};
  std::vector<double> y;
  for (const double x : t)
    y.push_back(40.0 - 7.0 * x);
  const auto I = common::cumulative_trapezoid(t, y);
  const auto deg = common::integrate_speed_deg(t, y); // y as a speed in rpm: 6 deg/s per rpm
  ASSERT_EQ(I.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(I[k], 40.0 * t[k] - 3.5 * t[k] * t[k], 1e-12);
    EXPECT_NEAR(deg[k], 6.0 * I[k], 1e-12);
  }
  EXPECT_TRUE(common::cumulative_trapezoid({}, {}).empty());
}

// The speed-against-angle tolerance every reader with both channels shares: [0.8, 1.25] times
// the angle's revolutions, checked only over at least one revolution of angle.
TEST(DiscKinematics, SpeedContradictsAngleOutsideItsToleranceOverOneRevolutionOrMore) {
  EXPECT_FALSE(common::speed_contradicts_angle(10.0, 10.0));
  EXPECT_FALSE(common::speed_contradicts_angle(8.0, 10.0));
  EXPECT_FALSE(common::speed_contradicts_angle(12.5, 10.0));
  EXPECT_TRUE(common::speed_contradicts_angle(7.99, 10.0));
  EXPECT_TRUE(common::speed_contradicts_angle(12.51, 10.0));
  EXPECT_TRUE(common::speed_contradicts_angle(10.0 / (30.0 / M_PI), 10.0)); // rad/s read as rpm
  EXPECT_TRUE(common::speed_contradicts_angle(1000.0 * 10.0, 10.0));        // time_s in ms
  EXPECT_TRUE(common::speed_contradicts_angle(std::nan(""), 10.0));
  EXPECT_FALSE(common::speed_contradicts_angle(0.1, 0.99)); // under a revolution: not checked
}
