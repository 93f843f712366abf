#pragma once
// Hann-windowed single-sided amplitude spectrum of one uniformly sampled frame: the common kernel
// of the order map (frames in the angle domain) and of the STFT waterfall (frames in time).
//
// Definitions. Frame y_n, n = 0..N-1, spacing h (seconds or revolutions). Periodic Hann window
// w_n = (1 - cos(2 pi n / N)) / 2, zero-padded to N_fft = N * zero_pad_factor points (FFT by
// Eigen's unsupported FFT module, kissfft backend). Amplitude at f_k = k / (N_fft h):
//     A_k = c_k |sum_n w_n y_n exp(-2 pi i k n / N_fft)| / sum_n w_n,   c_0 = 1, c_k = 2 (k > 0),
// so that y_n = a cos(2 pi f n h + psi) with f on a bin of the unpadded frame (f = m / (N h))
// gives A = a exactly (a peak amplitude: half the peak-to-peak). Off-bin, the peak is reduced by
// the window's response hann_response(delta, N) at the distance delta (in unpadded bins) between
// f and the nearest evaluated frequency: at most 15.1 % without padding (delta = 1/2) and 1.0 %
// with zero_pad_factor = 4 (delta <= 1/8). Tests derive their tolerances from that function.
#include <vector>

namespace judder::analysis {

struct AmplitudeSpectrum {
  double bin_width = 0.0;        ///< 1 / (N_fft h) [1/unit of h: Hz or order]
  std::vector<double> amplitude; ///< A_k, k = 0 .. N_fft/2 (unit of the signal)
};

/// Spectrum of `frame` (finite values, N >= 4) sampled with spacing h > 0. If detrend, the
/// least-squares straight line is removed first (a slow trend, e.g. the torque's rise with the
/// friction coefficient, would otherwise leak into the low bins). zero_pad_factor >= 1.
/// Only bins with f_k <= max_frequency are returned (all if max_frequency <= 0).
AmplitudeSpectrum hann_amplitude_spectrum(std::vector<double> frame,
                                          double h,
                                          int zero_pad_factor,
                                          bool detrend,
                                          double max_frequency = 0.0);

/// |W(delta)| / W(0) of the periodic Hann window of length N: the factor by which the measured
/// amplitude of a sinusoid drops when its frequency is delta unpadded bins away from the
/// evaluated frequency (exact discrete sum; ~ sinc(delta) / (1 - delta^2) for large N).
double hann_response(double delta, int n);

/// Frequency of the largest A_k with f_k >= min_frequency, refined by a parabola through the
/// three bins around it (returns the bin frequency at the ends). NaN for an empty spectrum.
double peak_frequency(const AmplitudeSpectrum& s, double min_frequency = 0.0);

} // namespace judder::analysis
