#pragma once
// Short-time Fourier transform waterfall: amplitude versus frequency per time frame, with the
// frame's mean speed, as in the paper's Fig. 13 (abscissa frequency, ordinate speed). An
// order-locked component draws a line f = order * speed / 60 (BTV: 40 Hz at 1200 rpm for the 2nd
// order); a fixed-frequency component (the caliper's acceleration) a vertical line.
//
// The (possibly jittery, gappy) samples are first interpolated linearly onto a uniform grid at
// the nominal rate 1 / median(dt); then frames of `frame_s`, hopping by `hop_s`, are detrended,
// Hann-windowed, zero-padded and transformed (amplitude_spectrum.h).
#include "judder/analysis/amplitude_spectrum.h"

#include <limits>
#include <vector>

namespace judder::analysis {

struct WaterfallOptions {
  double frame_s = 0.25;              ///< [s] frame length; resolution 1/frame_s = 4 Hz
  double hop_s = 0.05;                ///< [s] frame step
  double max_frequency_Hz = 200;      ///< [Hz] highest frequency kept (<= Nyquist)
  int zero_pad_factor = 4;            ///< [-] FFT length / frame length (scalloping loss <= 1 %)
  double max_gap_samples = 3.0;       ///< [-] a grid point bridging a longer gap (in dt) is invalid
  double max_invalid_fraction = 0.05; ///< [-] frames with more invalid points are skipped
  double t_begin_s = -std::numeric_limits<double>::infinity(); ///< [s]
  double t_end_s = std::numeric_limits<double>::infinity();    ///< [s]
};

struct Waterfall {
  double frequency_resolution_Hz = 0; ///< grid spacing of frequency_Hz (1 / (frame * padding))
  double sample_rate_Hz = 0;          ///< nominal rate used for the uniform grid
  std::vector<double> frequency_Hz;   ///< evaluated frequencies
  std::vector<double> time_s;         ///< per frame: centre time [s]
  std::vector<double> speed_rpm;      ///< per frame: mean of the finite speed samples [rpm]
  std::vector<std::vector<double>> amplitude; ///< [frame][frequency]: peak amplitude

  std::size_t n_frames() const { return time_s.size(); }
  /// Frequency of the largest amplitude >= min_frequency_Hz in each frame (parabolic refinement).
  std::vector<double> peak_frequencies(double min_frequency_Hz = 0.0) const;
};

/// Waterfall of `signal` (NaN = missing); speed_rpm may contain NaN (frame speed from the finite
/// ones). InputError naming the column or option on bad input.
Waterfall compute_waterfall(const std::vector<double>& time_s,
                            const std::vector<double>& speed_rpm,
                            const std::vector<double>& signal,
                            const WaterfallOptions& options = {});

} // namespace judder::analysis
