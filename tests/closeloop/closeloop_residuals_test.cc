// Residual features: exact recovery of a known trend and order content per revolution, noise
// level estimated from the data, feature weights that make white noise unit-variance.
#include "closeloop/least_squares.h"
#include "closeloop/measured_run.h"
#include "closeloop/residuals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

using namespace closeloop;
namespace fs = std::filesystem;

namespace {
// A run at constant 600 rpm for 2 s (20 revolutions), 1 kHz, with an encoder channel; pressure
// = 45 + trend + orders (+ noise). Written and read back so that the reader computes a(t).
MeasuredRun make_run(double noise, const std::string& tag) {
  const std::size_t n = 2000;
  std::vector<double> t(n), speed(n, 600.0), p(n), m(n, 500.0), ang(n);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = k * 1e-3;
    const double a = 3600.0 * t[k] + 10.0; // deg
    ang[k] = std::fmod(a, 360.0);
    const double phi = a * M_PI / 180;
    p[k] = 45.0 + 0.5 + 2.0 * std::cos(2 * phi) + 0.3 * std::sin(phi) + 0.05 * std::cos(3 * phi) +
           noise * g(rng);
  }
  ChannelTable ch(t);
  ch.add("speed_rpm", speed);
  ch.add("pressure_bar", p);
  ch.add("torque_Nm", m);
  ch.add("angle_deg", ang);
  RunConditions c;
  c.name = "residual-test";
  c.initial_speed_rpm = 600;
  c.sample_rate_Hz = 1000;
  std::vector<std::array<double, 4>> dtv;
  for (int i = 0; i < 36; ++i)
    dtv.push_back({{10.0 * i, 95.7, 0.0, 0.0}});
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / ("residuals-" + tag);
  MeasuredRun(c, ch, dtv).write(dir, 17); // 17 digits: the file is exact to round-off
  return MeasuredRun::read(dir);
}

ChannelTable flat_simulation(const MeasuredRun& run) {
  ChannelTable s(run.channels().time_s());
  const std::size_t n = s.n_samples();
  s.add("speed_rpm", std::vector<double>(n, 600.0));
  s.add("pressure_bar", std::vector<double>(n, 45.0));
  s.add("torque_Nm", std::vector<double>(n, 500.0));
  return s;
}
} // namespace

TEST(ResidualFeatures, RecoverTrendAndOrderCoefficientsPerRevolutionExactly) {
  const MeasuredRun run = make_run(0.0, "exact");
  ResidualFeatures f(run, {});
  const Eigen::VectorXd r = f.residual(flat_simulation(run));
  const auto& labels = f.labels();
  std::size_t checked = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (f.channels()[labels[i].channel] != "pressure_bar" ||
        !f.segment_is_revolution(labels[i].segment))
      continue;
    const double tm = f.segment_time_s()[labels[i].segment];
    // Least squares on the exact basis: exact up to round-off (file and angle unwrapping).
    const double expected[] = {0.5, 0.0, 0.3, 2.0, 0.0, 0.05, 0.0};
    EXPECT_NEAR(r(i), expected[labels[i].component], 1e-8)
        << "component " << labels[i].component << " at t = " << tm;
    ++checked;
  }
  EXPECT_GE(checked, 19u * 7u); // 19 or 20 complete revolutions
}

TEST(ResidualFeatures, NoiseLevelIsEstimatedFromTheDataAndWhitensTheFeatures) {
  const MeasuredRun run = make_run(0.05, "noisy");
  ResidualFeatures f(run, {});
  const ChannelTable sim = flat_simulation(run);
  f.noise_from(sim);
  // Bias: the per-revolution projection removes 7 of ~100 degrees of freedom (-3.5 % in sigma);
  // the MAD of ~2000 correlated second differences has a standard error of ~3 %: 12 % is 2.5
  // standard errors beyond the bias.
  EXPECT_NEAR(f.noise_std().at("pressure_bar"), 0.05, 0.05 * 0.12);
  // Against the exact simulation (the noise-free run) the weighted residual is white noise of
  // unit variance: mean of z^2 close to 1 (n ~ 135 pressure features: standard error
  // sqrt(2 / 135) = 0.12, plus the noise estimate's bias of +7 % in variance; 0.35 ~ 2.3 sigma).
  const MeasuredRun exact = make_run(0.0, "exact2");
  ChannelTable truth(run.channels().time_s());
  for (const auto& c : {"speed_rpm", "pressure_bar", "torque_Nm"})
    truth.add(c, exact.channels().values(c));
  const Eigen::VectorXd z = f.weighted_residual(truth);
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.labels().size(); ++i)
    if (f.channels()[f.labels()[i].channel] == "pressure_bar")
      s += z(i) * z(i), ++n;
  EXPECT_NEAR(s / n, 1.0, 0.35);
}
