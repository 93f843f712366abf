#include "judder/analysis/amplitude_spectrum.h"

#include "common/errors.h"
#include "signal_tools.h"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <limits>

namespace judder::analysis {

AmplitudeSpectrum hann_amplitude_spectrum(
    std::vector<double> frame, double h, int zero_pad_factor, bool detrend, double max_frequency) {
  const std::size_t n = frame.size();
  common::require(n >= 4, common::cat("spectrum: frame of ", n, " samples, expected at least 4"));
  common::require(h > 0 && std::isfinite(h),
                  common::cat("spectrum: sample spacing ", h, ", expected a positive number"));
  common::require(zero_pad_factor >= 1,
                  common::cat("spectrum: zero-pad factor ", zero_pad_factor, ", expected >= 1"));
  if (detrend)
    detail::remove_linear_trend(frame);

  const std::size_t n_fft = n * static_cast<std::size_t>(zero_pad_factor);
  // The window of the last frame length and the FFT's plans (twiddles per length) are kept: an
  // order map or an STFT takes hundreds of frames of one length. Same values as computed anew.
  thread_local std::vector<double> window;
  thread_local double window_sum = 0.0;
  if (window.size() != n) {
    window.resize(n);
    window_sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      window[i] = 0.5 * (1.0 - std::cos(2.0 * M_PI * static_cast<double>(i) / n));
      window_sum += window[i];
    }
  }
  std::vector<double> x(n_fft, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = window[i] * frame[i];
  const double w_sum = window_sum;
  thread_local Eigen::FFT<double> fft;
  std::vector<std::complex<double>> X;
  fft.fwd(X, x); // kissfft returns the half spectrum for real input unless told otherwise

  AmplitudeSpectrum s;
  s.bin_width = 1.0 / (static_cast<double>(n_fft) * h);
  const std::size_t n_half = n_fft / 2;
  for (std::size_t k = 0; k <= n_half && k < X.size(); ++k) {
    if (max_frequency > 0 && k * s.bin_width > max_frequency * (1 + 1e-12))
      break;
    s.amplitude.push_back((k == 0 ? 1.0 : 2.0) * std::abs(X[k]) / w_sum);
  }
  return s;
}

double hann_response(double delta, int n) {
  std::complex<double> sum = 0.0;
  double w_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * M_PI * i / n));
    sum += w * std::polar(1.0, 2.0 * M_PI * delta * i / n);
    w_sum += w;
  }
  return std::abs(sum) / w_sum;
}

double peak_frequency(const AmplitudeSpectrum& s, double min_frequency) {
  const std::size_t n = s.amplitude.size();
  std::size_t best = n;
  for (std::size_t k = 0; k < n; ++k)
    if (k * s.bin_width >= min_frequency && (best == n || s.amplitude[k] > s.amplitude[best]))
      best = k;
  if (best == n)
    return std::numeric_limits<double>::quiet_NaN();
  if (best == 0 || best + 1 >= n)
    return best * s.bin_width;
  const double a = s.amplitude[best - 1], b = s.amplitude[best], c = s.amplitude[best + 1];
  const double denom = a - 2 * b + c;
  const double shift = denom < 0 ? 0.5 * (a - c) / denom : 0.0;
  return (static_cast<double>(best) + shift) * s.bin_width;
}

} // namespace judder::analysis
