// The measurement chain of the synthetic runs: every artefact is recovered from the data within
// a tolerance derived from its sampling statistics (stated at each assertion).
#include "closeloop/measurement_chain.h"
#include "closeloop/transducer_gain_offset.h"
#include "common/errors.h"
#include "common/face_runout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using closeloop::ChannelTable;
using closeloop::MeasurementChain;
using closeloop::TransducerGainOffset;

namespace {

// 20 s of true signals at 20 kHz: a 40 Hz pressure and torque oscillation on a mean, a speed
// ramp, a temperature ramp and a displacement, the angle of the speed ramp.
ChannelTable truth(double T = 20.0, double rate = 20000.0) {
  const auto n = static_cast<std::size_t>(T * rate) + 1;
  std::vector<double> t(n), sp(n), p(n), m(n), a(n), temp(n), d(n), acc(n);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = k / rate;
    sp[k] = 600.0 - 20.0 * t[k];
    p[k] = 45.0 + 3.0 * std::sin(2 * M_PI * 40 * t[k]);
    m[k] = 600.0 + 50.0 * std::sin(2 * M_PI * 40 * t[k]);
    a[k] = 6.0 * (600.0 * t[k] - 10.0 * t[k] * t[k]);
    temp[k] = 50.0 + 5.0 * t[k];
    d[k] = 10.0 * std::cos(2 * M_PI * t[k]);
    acc[k] = 0.1 * std::sin(2 * M_PI * 900 * t[k]);
  }
  ChannelTable c(t);
  c.add("speed_rpm", sp);
  c.add("pressure_bar", p);
  c.add("torque_Nm", m);
  c.add("angle_unwrapped_deg", a);
  c.add("temp_inner_C", temp);
  c.add("disp_inner_2_um", d);
  c.add("caliper_accel_ms2", acc);
  return c;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  std::size_t n = 0;
  for (double x : v)
    if (!std::isnan(x))
      s += x, ++n;
  return s / n;
}

// Residual measured - truth and its sample standard deviation.
double residual_std(const ChannelTable& m, const ChannelTable& t, const std::string& c) {
  std::vector<double> r;
  for (std::size_t k = 0; k < m.n_samples(); ++k)
    if (!std::isnan(m.values(c)[k]))
      r.push_back(m.values(c)[k] - t.values(c)[k]);
  const double mu = mean(r);
  double s = 0;
  for (double x : r)
    s += (x - mu) * (x - mu);
  return std::sqrt(s / (r.size() - 1));
}

} // namespace

TEST(MeasurementChain, SamplingInstantsAreJitteredButStrictlyIncreasing) {
  MeasurementChain::Options o;
  o.sample_rate_Hz = 2000;
  o.jitter_s = 20e-6;
  const MeasurementChain chain(o);
  std::mt19937_64 rng(7);
  const auto t = chain.sample_times(0.0, 20.0, rng);
  ASSERT_EQ(t.size(), 40001u);
  // Deviation from the nominal grid: std 20 us; its estimate from 40000 samples has a relative
  // standard error 1/sqrt(2 N) = 0.35 %, so 3 % is a > 8 sigma bound.
  double s = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    ASSERT_GT(t[k], t[k - 1]);
    const double e = t[k] - k * 5e-4;
    s += e * e;
  }
  EXPECT_NEAR(std::sqrt(s / (t.size() - 1)), 20e-6, 0.03 * 20e-6);
  // Extreme jitter is clipped to 0.4 / rate: still increasing.
  o.jitter_s = 1.0;
  const auto t2 = MeasurementChain(o).sample_times(0.0, 1.0, rng);
  for (std::size_t k = 1; k < t2.size(); ++k)
    ASSERT_GT(t2[k], t2[k - 1]);
}

TEST(MeasurementChain, NoiseStandardDeviationPerChannelTypeIsRecovered) {
  MeasurementChain::Options o;
  o.noise_speed_rpm = 0.7;
  o.noise_pressure_bar = 0.1;
  o.noise_torque_Nm = 3.0;
  o.noise_temperature_C = 0.4;
  o.noise_displacement_um = 0.25;
  o.noise_accel_ms2 = 0.05;
  o.jitter_s = 5e-6;
  const MeasurementChain chain(o);
  std::mt19937_64 rng(11);
  ChannelTable sampled;
  const ChannelTable m = chain.apply(truth(), {}, rng, &sampled);
  ASSERT_EQ(m.n_samples(), 40001u);
  // 40000 samples: relative standard error of a std estimate 0.35 %; the linear interpolation of
  // the 20 kHz truth adds < 1e-3 of the signal amplitude. Tolerance 3 %.
  for (const auto& [c, s] :
       std::vector<std::pair<std::string, double>>{{"speed_rpm", 0.7},
                                                   {"pressure_bar", 0.1},
                                                   {"torque_Nm", 3.0},
                                                   {"temp_inner_C", 0.4},
                                                   {"disp_inner_2_um", 0.25},
                                                   {"caliper_accel_ms2", 0.05}})
    EXPECT_NEAR(residual_std(m, sampled, c), s, 0.03 * s) << c;
}

TEST(MeasurementChain, TransducerGainAndOffsetAreRecoveredByRegression) {
  MeasurementChain::Options o;
  o.noise_pressure_bar = 0.05;
  o.noise_torque_Nm = 2.0;
  const MeasurementChain chain(o);
  const TransducerGainOffset effect(1.04, -0.8, 0.95, 12.0);
  std::mt19937_64 rng(3);
  ChannelTable sampled;
  const ChannelTable m = chain.apply(truth(), {&effect}, rng, &sampled);
  // Least squares measured = g true + b; with 40000 samples and a 3 bar / 50 N m oscillation the
  // standard errors are ~1e-4 (gain) and ~5e-3 bar / 0.2 N m (offset); tolerances ~10 sigma.
  for (const auto& [c, g, b, tg, tb] :
       std::vector<std::tuple<std::string, double, double, double, double>>{
           {"pressure_bar", 1.04, -0.8, 1e-3, 0.05}, {"torque_Nm", 0.95, 12.0, 1e-3, 1.0}}) {
    const auto& x = sampled.values(c);
    const auto& y = m.values(c);
    const double mx = mean(x), my = mean(y);
    double sxy = 0, sxx = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
      sxy += (x[k] - mx) * (y[k] - my), sxx += (x[k] - mx) * (x[k] - mx);
    const double gain = sxy / sxx, offset = my - gain * mx;
    EXPECT_NEAR(gain, g, tg) << c;
    EXPECT_NEAR(offset, b, tb) << c;
  }
  // The effect is a measurement effect only: speed is untouched.
  EXPECT_NEAR(residual_std(m, sampled, "speed_rpm"), o.noise_speed_rpm, 0.03 * o.noise_speed_rpm);
}

TEST(MeasurementChain, TransducerEffectRejectsValuesOutsideItsPriorRange) {
  try {
    TransducerGainOffset bad(3.0, 0, 1, 0);
    FAIL() << "gain 3 accepted";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pressure_gain = 3"), std::string::npos) << e.what();
  }
  const TransducerGainOffset neutral;
  EXPECT_FALSE(neutral.is_active());
  EXPECT_TRUE(TransducerGainOffset(1, 0.5, 1, 0).is_active());
}

TEST(MeasurementChain, DropoutFractionMatchesThePoissonModel) {
  MeasurementChain::Options o;
  o.dropout_rate_per_s = 20;
  o.dropout_mean_length_s = 3e-3;
  const MeasurementChain chain(o);
  std::mt19937_64 rng(5);
  const ChannelTable m = chain.apply(truth(), {}, rng);
  // Covered fraction of a Poisson process (rate lambda) of runs of mean length
  // E[max(L, dt)] = dt + L exp(-dt / L): 1 - exp(-lambda E). Over 7 channels x 400 events the
  // relative standard error of the fraction is ~ 3 %; tolerance 12 %.
  const double dt = 5e-4;
  const double expected = 1 - std::exp(-20 * (dt + 3e-3 * std::exp(-dt / 3e-3)));
  double f = 0;
  for (const auto& c : m.names())
    f += m.missing_fraction(c);
  f /= m.n_channels();
  EXPECT_NEAR(f, expected, 0.12 * expected);
  // Time is never missing.
  for (double t : m.time_s())
    ASSERT_FALSE(std::isnan(t));
}

TEST(MeasurementChain, EncoderAngleIsWrappedAndQuantised) {
  MeasurementChain::Options o;
  o.encoder_counts = 360;
  const MeasurementChain chain(o);
  std::mt19937_64 rng(2);
  ChannelTable sampled;
  const ChannelTable m = chain.apply(truth(2.0), {}, rng, &sampled);
  for (std::size_t k = 0; k < m.n_samples(); ++k) {
    const double a = m.values("angle_deg")[k];
    ASSERT_GE(a, 0.0);
    ASSERT_LT(a, 360.0);
    EXPECT_NEAR(a, std::round(a), 1e-9); // whole counts of 1 deg
    // Behind the true angle by less than one count (modulo a turn).
    const double lag = common::wrap_degrees(sampled.values("angle_deg")[k] - a);
    EXPECT_LT(lag, 1.0 + 1e-9);
  }
}

TEST(MeasurementChain, OmittedChannelsAreNotRecordedAndSpeedNeverNegative) {
  MeasurementChain::Options o;
  o.omitted_channels = {"temp_inner_C", "caliper_accel_ms2"};
  o.noise_speed_rpm = 5.0;
  const MeasurementChain chain(o);
  ChannelTable t = truth(1.0);
  for (double& s : t.values("speed_rpm"))
    s = 0.0; // a standing disc: noise must not make the speed negative
  std::mt19937_64 rng(4);
  const ChannelTable m = chain.apply(t, {}, rng);
  EXPECT_FALSE(m.has("temp_inner_C"));
  EXPECT_FALSE(m.has("caliper_accel_ms2"));
  EXPECT_TRUE(m.has("disp_inner_2_um"));
  for (double s : m.values("speed_rpm"))
    ASSERT_GE(s, 0.0);
}

TEST(MeasurementChain, SameSeedGivesTheSameRunAndAnotherSeedAnother) {
  MeasurementChain::Options o;
  o.dropout_rate_per_s = 5;
  const MeasurementChain chain(o);
  std::mt19937_64 a(42), b(42), c(43);
  const ChannelTable ta = truth(1.0);
  const ChannelTable ma = chain.apply(ta, {}, a), mb = chain.apply(ta, {}, b),
                     mc = chain.apply(ta, {}, c);
  for (const auto& n : ma.names())
    for (std::size_t k = 0; k < ma.n_samples(); ++k) {
      const double x = ma.values(n)[k], y = mb.values(n)[k];
      ASSERT_TRUE((std::isnan(x) && std::isnan(y)) || x == y) << n << " " << k;
    }
  EXPECT_NE(ma.values("torque_Nm")[10], mc.values("torque_Nm")[10]);
}

TEST(MeasurementChain, OmittingAChannelTheRunDoesNotHaveIsAnErrorNamingIt) {
  MeasurementChain::Options o;
  o.omitted_channels = {"temp_outr_C"};
  const MeasurementChain chain(o);
  std::mt19937_64 rng(1);
  try {
    (void)chain.apply(truth(0.1), {}, rng);
    FAIL() << "unknown omitted channel accepted";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'temp_outr_C'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Omitted channels"), std::string::npos) << e.what();
  }
}
