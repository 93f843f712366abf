#pragma once
// Fourier analysis of test signals sampled at uniform angles (shared by the fe_thermal tests).
#include <cmath>
#include <utility>
#include <vector>

namespace test_support {

/// Harmonic n of f sampled at m uniform angles 2 pi j / m: (amplitude, phase [rad]) with
/// f ~ A cos(n phi - phase).
inline std::pair<double, double> harmonic(const std::vector<double>& f, int n) {
  constexpr double pi = 3.14159265358979323846;
  double c = 0.0, s = 0.0;
  const std::size_t m = f.size();
  for (std::size_t j = 0; j < m; ++j) {
    const double phi = 2.0 * pi * j / m;
    c += 2.0 / m * f[j] * std::cos(n * phi);
    s += 2.0 / m * f[j] * std::sin(n * phi);
  }
  return {std::hypot(c, s), std::atan2(s, c)};
}

} // namespace test_support
