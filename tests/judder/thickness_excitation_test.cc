// The excitation h(t, phi) = DTV0 + DTV_T: exact harmonics, exact Fourier coefficients of a
// sampled (piecewise-linear) profile, and the thermal table's time interpolation and mean.
#include "judder/thickness_excitation.h"

#include "common/atomic_file.h"
#include "common/face_runout.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr double deg = M_PI / 180;

TEST(ThicknessExcitation, HarmonicSpecIsTheExactCosineWithDerivatives) {
  judder::ThicknessExcitation e;
  e.set_dtv0_harmonics(common::parse_harmonics("2:45:30; 5:3:-10", "test"));
  for (double phi : {0.0, 0.7, 2.9, 5.5}) {
    const auto s = e.sample(0, phi);
    const double a = 2 * phi - 30 * deg, b = 5 * phi + 10 * deg;
    EXPECT_NEAR(s.h, 45 * std::cos(a) + 3 * std::cos(b), 1e-12);
    EXPECT_NEAR(s.h_phi, -90 * std::sin(a) - 15 * std::sin(b), 1e-11);
    EXPECT_NEAR(s.h_phiphi, -180 * std::cos(a) - 75 * std::cos(b), 1e-10);
  }
  double lo = 1e9, hi = -1e9; // independent dense evaluation of the same sum
  for (int k = 0; k < 360000; ++k) {
    const double phi = k * 1e-3 * deg;
    const double v = 45 * std::cos(2 * phi - 30 * deg) + 3 * std::cos(5 * phi + 10 * deg);
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  EXPECT_NEAR(e.dtv0_peak_to_peak_um(), hi - lo, 0.01);
  EXPECT_NEAR(e.dtv0_order_amplitude_um(2), 45, 1e-12);
}

TEST(ThicknessExcitation, FourierCoefficientsOfALinearInterpolantAreExact) {
  // cos(n phi) sampled at N equal steps h and interpolated linearly has, at order n < N/2,
  // the coefficient sinc^2(n h / 2) (the linear-spline transfer function).
  const int N = 36, n = 2;
  std::vector<double> ang, val;
  for (int k = 0; k < N; ++k) {
    ang.push_back(k * 360.0 / N);
    val.push_back(std::cos(n * ang.back() * deg) + 0.25);
  }
  std::vector<double> a, b;
  double mean;
  judder::ThicknessExcitation::piecewise_linear_fourier(ang, val, 5, a, b, mean);
  const double x = n * (2 * M_PI / N) / 2;
  const double sinc2 = std::pow(std::sin(x) / x, 2);
  EXPECT_NEAR(a[n - 1], sinc2, 1e-12);
  EXPECT_NEAR(b[n - 1], 0.0, 1e-12);
  EXPECT_NEAR(a[0], 0.0, 1e-12);
  EXPECT_NEAR(mean, 0.25, 1e-12);
}

TEST(ThicknessExcitation, MeasuredRunoutFileGivesItsDtvAtTheRequestedRadius) {
  // A dtv0.csv with a 2nd-order thickness wave split over both faces, at two radii.
  const auto file = std::filesystem::path(BRAKE_TEST_TMP) / "excitation_dtv0.csv";
  common::write_file_atomically(file, [](std::ostream& os) {
    os << "angle_deg,radius_mm,inner_um,outer_um\n";
    for (double r : {80.0, 110.0})
      for (int k = 0; k < 72; ++k) {
        const double phi = 5.0 * k;
        const double h = (r == 80.0 ? 40 : 50) * std::cos(2 * phi * deg);
        os << phi << "," << r << "," << 0.5 * h + 3 << "," << 0.5 * h - 1 << "\n";
      }
  });
  const auto runout = common::FaceRunout::read_csv(file);
  judder::ThicknessExcitation e;
  e.set_dtv0_runout(runout, 95.0, 300);
  // linear across radius: amplitude 45 um at 95 mm, times the 5-degree spline factor
  const double x = 2 * (5 * deg) / 2;
  EXPECT_NEAR(e.dtv0_order_amplitude_um(2), 45 * std::pow(std::sin(x) / x, 2), 1e-3);
  // 300 orders: the truncated aliases (orders > 300) of the 5-degree spline leave 0.015 um at
  // the kink of the crest (phi = 0), less between the samples
  EXPECT_NEAR(e.sample(0, 0).h, runout.dtv_um(0, 95.0), 0.02);
  EXPECT_NEAR(e.sample(0, 1.0).h, runout.dtv_um(1.0 / deg, 95.0), 0.02);
}

TEST(ThicknessExcitation, ThermalTableIsLinearInTimeAndItsMeanIsOptional) {
  std::vector<double> ang;
  for (int k = 0; k <= 12; ++k)
    ang.push_back(30.0 * k);
  auto row = [&](double amp, double mean) {
    std::vector<double> v;
    for (double a : ang)
      v.push_back(mean + amp * std::cos(2 * a * deg));
    return v;
  };
  const common::ThermalDtvTable table(95.7, {0.0, 1.0, 2.0}, ang,
                                      {row(0, 0), row(2, 10), row(6, 30)});
  for (bool mean : {false, true}) {
    judder::ThicknessExcitation e;
    e.set_thermal_table(table, 4, mean);
    const auto s0 = e.sample(1.5, 0.0), s1 = e.sample(1.0, 0.0);
    const double k2 = std::pow(std::sin(30 * deg) / (30 * deg), 2); // spline factor, order 2
    EXPECT_NEAR(s0.h, 4 * k2 + (mean ? 20 : 0), 1e-9);
    EXPECT_NEAR(s0.h_t, 4 * k2 + (mean ? 20 : 0), 1e-9);
    EXPECT_NEAR(s1.h, 2 * k2 + (mean ? 10 : 0), 1e-9);
    EXPECT_NEAR(e.sample(5.0, 0.0).h, 6 * k2 + (mean ? 30 : 0), 1e-9); // held after the end
    EXPECT_EQ(e.sample(5.0, 0.0).h_t, 0.0);
  }
}

} // namespace
