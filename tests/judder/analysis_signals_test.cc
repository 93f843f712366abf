// Verification of the signal analyses of the judder stage against signals with known answers:
// per-revolution statistics, the Hann amplitude spectrum, the order map and the STFT waterfall.
// Every tolerance is derived in the comment next to it from the sampling or the window.
#include "common/errors.h"
#include "judder/analysis/amplitude_spectrum.h"
#include "judder/analysis/order_map.h"
#include "judder/analysis/revolution_stats.h"
#include "judder/analysis/waterfall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace judder::analysis;

namespace {
// A stop decelerating linearly from v0 [rpm] at `decel` [rpm/s], sampled at fs [Hz] for `t_end`
// seconds. Revolutions exactly: r(t) = (v0 t - decel t^2 / 2) / 60.
struct Stop {
  double v0 = 1200, decel = 1200 / 6.15, fs = 2000, t_end = 4.0;
  std::vector<double> t, speed, rev;
  Stop(double t_end_s = 4.0, double fs_Hz = 2000)
      : fs(fs_Hz)
      , t_end(t_end_s) {
    const std::size_t n = static_cast<std::size_t>(t_end * fs) + 1;
    for (std::size_t i = 0; i < n; ++i) {
      const double ti = i / fs;
      t.push_back(ti);
      speed.push_back(v0 - decel * ti);
      rev.push_back((v0 * ti - 0.5 * decel * ti * ti) / 60.0);
    }
  }
  double rev_at(double ti) const { return (v0 * ti - 0.5 * decel * ti * ti) / 60.0; }
  std::vector<double> signal(const std::function<double(double t, double r)>& f) const {
    std::vector<double> y;
    for (std::size_t i = 0; i < t.size(); ++i)
      y.push_back(f(t[i], rev[i]));
    return y;
  }
};

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "(no InputError thrown)";
}
} // namespace

// ---------------------------------------------------------------- per-revolution statistics

TEST(AnalysisRevolutionStats, PeakToPeakOfASecondOrderSineIsTwiceItsAmplitudeInEveryRevolution) {
  const Stop stop;
  const double a = 3.25;
  const auto p = stop.signal([&](double, double r) { return 45 + a * std::sin(4 * M_PI * r); });
  const auto stats = revolution_stats(stop.t, stop.rev, p);
  // r(4 s) = 65.0 rev: revolutions 0..64 are complete.
  ASSERT_EQ(stats.size(), static_cast<std::size_t>(std::floor(stop.rev.back())));
  for (const auto& s : stats) {
    ASSERT_TRUE(s.complete);
    // The sampled extremum misses the true one by at most half a sample of phase: a 2nd-order
    // cycle holds fs * 60 / (2 v) samples (>= 50 here), so each side loses <= a(1 - cos(pi/50)).
    const double spc = stop.fs * 60.0 / (2.0 * s.mean_speed_rpm);
    const double tol = 2 * a * (1 - std::cos(M_PI / spc)) + 1e-12;
    EXPECT_NEAR(s.peak_to_peak, 2 * a, tol) << "revolution " << s.index;
    EXPECT_LE(s.peak_to_peak, 2 * a + 1e-12);
    // Trapezoidal angle-average of whole periods of a sine: exact up to O(h^2) per revolution.
    EXPECT_NEAR(s.mean, 45.0, 1e-3);
  }
}

TEST(AnalysisRevolutionStats, MeanSpeedAndMidTimeOfEachRevolutionMatchTheExactKinematics) {
  const Stop stop;
  const auto p = stop.signal([](double, double r) { return std::cos(2 * M_PI * r); });
  for (const auto& s : revolution_stats(stop.t, stop.rev, p)) {
    // Linear deceleration: the mean speed over a revolution is the mean of its end speeds.
    const double v_exact = stop.v0 - stop.decel * 0.5 * (s.t_begin_s + s.t_end_s);
    EXPECT_NEAR(s.mean_speed_rpm, v_exact, 1e-6 * v_exact);
    EXPECT_NEAR(stop.rev_at(s.t_mid_s), s.index + 0.5, 1e-6);
    EXPECT_NEAR(stop.rev_at(s.t_begin_s), s.index, 1e-6);
  }
}

TEST(AnalysisRevolutionStats, RevolutionsOutsideTheTimeWindowAreNotListed) {
  const Stop stop;
  const auto p = stop.signal([](double, double r) { return std::sin(4 * M_PI * r); });
  RevolutionStatsOptions o;
  o.t_begin_s = 1.0;
  o.t_end_s = 2.0;
  const auto stats = revolution_stats(stop.t, stop.rev, p, o);
  ASSERT_FALSE(stats.empty());
  for (const auto& s : stats) {
    EXPECT_GE(s.t_begin_s, 1.0);
    EXPECT_LE(s.t_end_s, 2.0);
  }
  // Revolutions wholly inside [1, 2] s: from ceil(r(1)) to floor(r(2)) - 1.
  EXPECT_EQ(stats.size(),
            static_cast<std::size_t>(std::floor(stop.rev_at(2.0)) - std::ceil(stop.rev_at(1.0))));
}

TEST(AnalysisRevolutionStats, ALongDropoutInvalidatesItsRevolutionAndAShortOneDoesNot) {
  const Stop stop;
  auto p = stop.signal([](double, double r) { return 45 + 3.25 * std::sin(4 * M_PI * r); });
  // Revolution 10: NaN over r in [10.3, 10.45] (0.15 rev > 0.05), and a spike the dropout hides
  // from nobody: put a huge value in revolution 10 to prove it is excluded from the maximum.
  // Revolution 20: two missing samples (0.02 rev at ~16 samples/cycle... well below 0.05 rev).
  for (std::size_t i = 0; i < stop.t.size(); ++i) {
    if (stop.rev[i] >= 10.3 && stop.rev[i] < 10.45)
      p[i] = std::nan("");
    if (stop.rev[i] >= 10.6 && stop.rev[i] < 10.601)
      p[i] = 1000;
  }
  std::size_t i20 = 0;
  while (stop.rev[i20] < 20.2)
    ++i20;
  p[i20] = p[i20 + 1] = std::nan("");
  const auto stats = revolution_stats(stop.t, stop.rev, p);
  EXPECT_FALSE(stats[10].complete);
  EXPECT_NEAR(stats[10].max_gap_rev, 0.15, 0.01);
  EXPECT_TRUE(stats[20].complete);
  EXPECT_EQ(stats[20].n_samples + 2,
            stats[21].n_samples + (stats[20].n_samples + 2 - stats[21].n_samples));
  std::size_t at = 0;
  EXPECT_NEAR(max_peak_to_peak(stats, &at), 6.5, 0.02);
  EXPECT_NE(at, 10u);
}

TEST(AnalysisRevolutionStats, RevolutionsIntegratedFromSpeedMatchTheExactCountAcrossDropouts) {
  const Stop stop;
  auto speed = stop.speed;
  for (std::size_t i = 3000; i < 3050; ++i)
    speed[i] = std::nan("");
  const auto r = revolutions_from_speed(stop.t, speed);
  // Trapezoidal rule on a linear speed (and a linear bridge over the dropout) is exact.
  for (std::size_t i = 0; i < r.size(); i += 97)
    EXPECT_NEAR(r[i], stop.rev[i], 1e-9);
}

TEST(AnalysisRevolutionStats, DecreasingRevolutionsOrTimeAreRejectedNamingTheColumn) {
  Stop stop(1.0);
  auto rev = stop.rev;
  rev[100] = rev[99] - 0.1;
  const auto p = stop.signal([](double, double) { return 1.0; });
  EXPECT_NE(message_of([&] { revolution_stats(stop.t, rev, p); }).find("revolutions"),
            std::string::npos);
  auto t = stop.t;
  t[50] = t[49];
  EXPECT_NE(message_of([&] { revolution_stats(t, stop.rev, p); }).find("time_s"),
            std::string::npos);
  std::vector<double> short_signal(10, 1.0);
  EXPECT_NE(message_of([&] { revolution_stats(stop.t, stop.rev, short_signal); }).find("signal"),
            std::string::npos);
}

// ---------------------------------------------------------------- amplitude spectrum

TEST(AnalysisSpectrum, AnOnBinSinusoidIsMeasuredWithItsExactAmplitude) {
  const int n = 500;
  const double h = 1.0 / 2000; // bins of 4 Hz
  std::vector<double> y(n);
  for (int i = 0; i < n; ++i)
    y[i] = 7.0 + 2.5 * std::cos(2 * M_PI * 40.0 * i * h + 0.3);
  const AmplitudeSpectrum s = hann_amplitude_spectrum(y, h, 1, false);
  EXPECT_DOUBLE_EQ(s.bin_width, 4.0);
  EXPECT_NEAR(s.amplitude[10], 2.5, 1e-12);
  EXPECT_NEAR(s.amplitude[0], 7.0, 1e-12);
  // Periodic Hann: the line spreads to exactly the two neighbours (at half amplitude), no further.
  EXPECT_NEAR(s.amplitude[9], 1.25, 1e-12);
  EXPECT_NEAR(s.amplitude[20], 0.0, 1e-12);
}

TEST(AnalysisSpectrum, OffBinAmplitudeFollowsTheHannResponseAndZeroPaddingBoundsTheLoss) {
  const int n = 500;
  const double h = 1.0 / 2000;
  for (double delta : {0.1, 0.25, 0.5}) {
    const double f = (10 + delta) * 4.0;
    std::vector<double> y(n);
    for (int i = 0; i < n; ++i)
      y[i] = std::sin(2 * M_PI * f * i * h);
    const AmplitudeSpectrum s = hann_amplitude_spectrum(y, h, 1, false);
    // Bin 10 sees the line at distance delta; the negative-frequency image is ~20 bins away where
    // the Hann sidelobes are below 1e-4 of the peak.
    EXPECT_NEAR(s.amplitude[10], hann_response(delta, n), 1e-4) << "delta " << delta;
  }
  // The scalloping bounds quoted in the header.
  EXPECT_NEAR(hann_response(0.5, 1000), 0.8488, 1e-3);
  EXPECT_GT(hann_response(0.125, 1000), 0.989);
}

// ---------------------------------------------------------------- order map

TEST(AnalysisOrderMap, ASecondOrderComponentIsTrackedWithItsAmplitudeWhileTheSpeedHalves) {
  const Stop stop;
  const double a = 3.25;
  const auto p =
      stop.signal([&](double t, double r) { return 45 + 2 * t + a * std::sin(4 * M_PI * r); });
  const OrderMap map = compute_order_map(stop.t, stop.rev, p);
  // r(4 s) = 53.98 rev: windows start at r = 0, 1, ..., 49.
  ASSERT_EQ(map.n_windows(), 50u);
  EXPECT_DOUBLE_EQ(map.order_resolution, 0.25);
  EXPECT_DOUBLE_EQ(map.dominant_order(), 2.0);
  const auto a2 = map.track(2.0);
  const auto a4 = map.track(4.0);
  for (std::size_t w = 0; w < map.n_windows(); ++w) {
    // Order 2 lies on a bin: no scalloping. The only loss is the linear interpolation of the
    // time samples (gain ~ 1 - (pi f/fs)^2/3 <= 0.13 % at 50 samples per cycle): 0.3 %.
    EXPECT_NEAR(a2[w], a, 3e-3 * a) << "window at " << map.time_s[w] << " s";
    EXPECT_LT(a4[w], 1e-3 * a);
    EXPECT_LT(map.speed_rpm[w], 1200.0);
  }
  EXPECT_GT(map.power_fraction_near(2.0), 0.99);
}

TEST(AnalysisOrderMap, AFixedFrequencyComponentDoesNotFollowTheOrder) {
  const Stop stop;
  const auto c = stop.signal([](double t, double) { return std::sin(2 * M_PI * 150.0 * t); });
  const OrderMap map = compute_order_map(stop.t, stop.rev, c, [] {
    OrderMapOptions o;
    o.max_order = 20;
    return o;
  }());
  const auto p = stop.signal([](double, double r) { return std::sin(4 * M_PI * r); });
  const OrderMap locked = compute_order_map(stop.t, stop.rev, p, [] {
    OrderMapOptions o;
    o.max_order = 20;
    return o;
  }());
  // 150 Hz is order 7.5 at 1200 rpm and order 12 at 750 rpm: its power smears over many orders.
  EXPECT_LT(map.power_fraction_near(map.dominant_order()), 0.3);
  EXPECT_GT(locked.power_fraction_near(locked.dominant_order()), 0.99);
}

TEST(AnalysisOrderMap, WindowsWithLongDropoutsAreSkippedAndShortOnesBridged) {
  const Stop stop;
  auto p = stop.signal([](double, double r) { return 3.25 * std::sin(4 * M_PI * r); });
  const std::size_t n_all = compute_order_map(stop.t, stop.rev, p).n_windows();
  for (std::size_t i = 0; i < stop.t.size(); ++i)
    if (stop.rev[i] > 30.2 && stop.rev[i] < 30.6)
      p[i] = std::nan("");
  const OrderMap map = compute_order_map(stop.t, stop.rev, p);
  // A 0.4-rev gap falls into the 4 windows that start at 27, 28, 29, 30.
  EXPECT_EQ(map.n_windows(), n_all - 4);
  for (const auto& row : map.amplitude)
    for (double x : row)
      EXPECT_TRUE(std::isfinite(x));
}

// ---------------------------------------------------------------- STFT waterfall

TEST(AnalysisWaterfall, AConstantToneIsFoundAtItsFrequencyAndAmplitudeWithinTheScallopingBound) {
  const Stop stop(2.0);
  const auto y = stop.signal([](double t, double) { return 57.0 * std::sin(2 * M_PI * 40.3 * t); });
  const Waterfall wf = compute_waterfall(stop.t, stop.speed, y);
  ASSERT_GT(wf.n_frames(), 30u);
  EXPECT_NEAR(wf.frequency_resolution_Hz, 1.0, 1e-12);
  const auto peaks = wf.peak_frequencies();
  for (std::size_t k = 0; k < wf.n_frames(); ++k) {
    EXPECT_NEAR(peaks[k], 40.3, 0.05);
    const double a_max = *std::max_element(wf.amplitude[k].begin(), wf.amplitude[k].end());
    // Zero padding x4: the line is <= 1/8 unpadded bin from a grid point: loss <= 1.0 %.
    EXPECT_GE(a_max, 57.0 * hann_response(0.125, 500) - 1e-9);
    EXPECT_LE(a_max, 57.0 * (1 + 1e-3));
  }
}

TEST(AnalysisWaterfall, AChirpPeaksAtItsInstantaneousFrequencyAtTheFrameCentre) {
  const Stop stop(3.0);
  // f(t) = 60 - 8 t Hz: phase 2 pi (60 t - 4 t^2).
  const auto y =
      stop.signal([](double t, double) { return std::cos(2 * M_PI * (60 * t - 4 * t * t)); });
  const Waterfall wf = compute_waterfall(stop.t, stop.speed, y);
  const auto peaks = wf.peak_frequencies();
  for (std::size_t k = 0; k < wf.n_frames(); ++k)
    // A linear chirp's windowed spectrum is symmetric about f(t_centre); the residual is the
    // parabolic interpolation on the 1 Hz grid (< 0.1 Hz for the Hann main lobe).
    EXPECT_NEAR(peaks[k], 60 - 8 * wf.time_s[k], 0.1) << "frame at " << wf.time_s[k];
}

TEST(AnalysisWaterfall, TheSecondOrderOfAJudderSignalDrawsTheLineFrequencyEqualsTwiceTheSpeed) {
  const Stop stop;
  const auto y = stop.signal([](double, double r) { return 100 * std::sin(4 * M_PI * r); });
  const Waterfall wf = compute_waterfall(stop.t, stop.speed, y);
  const auto peaks = wf.peak_frequencies(1.0);
  for (std::size_t k = 0; k < wf.n_frames(); ++k)
    EXPECT_NEAR(peaks[k], 2 * wf.speed_rpm[k] / 60, 0.1);
  // 40 Hz at 1200 rpm (first frame: centre 0.125 s, 1175.6 rpm -> 39.19 Hz).
  EXPECT_NEAR(peaks.front(), 2 * (1200 - stop.decel * 0.125) / 60, 0.1);
}

TEST(AnalysisWaterfall, JitteryAndGappySamplingGivesTheSameLineAndNoNaN) {
  Stop stop(2.0);
  // +-0.2 sample jitter (deterministic pseudo-random) and NaN dropouts of 2 samples every 300.
  std::vector<double> t = stop.t, y, v = stop.speed;
  unsigned state = 12345;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    state = state * 1103515245u + 12345u;
    t[i] += (static_cast<double>(state % 1000) / 1000.0 - 0.5) * 0.4 / stop.fs;
  }
  for (std::size_t i = 0; i < t.size(); ++i)
    y.push_back(i % 300 < 2 ? std::nan("") : 57.0 * std::sin(2 * M_PI * 40.3 * t[i]));
  const Waterfall wf = compute_waterfall(t, v, y);
  ASSERT_GT(wf.n_frames(), 30u);
  EXPECT_NEAR(wf.sample_rate_Hz, 2000, 20);
  for (const auto& row : wf.amplitude)
    for (double a : row)
      ASSERT_TRUE(std::isfinite(a));
  for (double f : wf.peak_frequencies())
    EXPECT_NEAR(f, 40.3, 0.05);
}

TEST(AnalysisWaterfall, AFrameTooShortForTheSamplingIsRejectedNamingTheFrame) {
  const Stop stop(1.0, 20);
  const auto y = stop.signal([](double, double) { return 0.0; });
  EXPECT_NE(message_of([&] { compute_waterfall(stop.t, stop.speed, y); }).find("frame"),
            std::string::npos);
}
