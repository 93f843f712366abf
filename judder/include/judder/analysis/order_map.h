#pragma once
// Order tracking: the amplitude of each order (cycles per disc revolution) over the stop.
//
// The signal is resampled in the angle domain: windows of `window_revolutions` complete turns,
// hopping by `hop_revolutions`, each linearly interpolated in the cumulative revolution count r(t)
// onto M points per revolution (M a power of two, at least twice the densest time sampling in the
// window, so the resampling adds no aliasing), detrended, Hann-windowed and transformed
// (amplitude_spectrum.h). Order k / window_revolutions falls exactly on bin k: an order-locked
// component of constant amplitude is measured without scalloping loss however the speed varies.
// The window's speed is 60 * window_revolutions / duration, its time the time at its centre.
#include "judder/analysis/amplitude_spectrum.h"

#include <limits>
#include <vector>

namespace judder::analysis {

struct OrderMapOptions {
  double window_revolutions = 4.0;    ///< [rev] window length; order resolution 1 / this
  double hop_revolutions = 1.0;       ///< [rev] window step
  double max_order = 10.0;            ///< [-] highest order kept
  double min_speed_rpm = 60.0;        ///< [rpm] windows slower than this (stop tail) are skipped
  double max_gap_rev = 0.05;          ///< [rev] a resampled point bridging a larger gap is invalid
  double max_invalid_fraction = 0.05; ///< [-] windows with more invalid points are skipped
  double t_begin_s = -std::numeric_limits<double>::infinity(); ///< [s] window must start after
  double t_end_s = std::numeric_limits<double>::infinity();    ///< [s] window must end before
};

struct OrderMap {
  double order_resolution = 0.0;              ///< [-] = 1 / window_revolutions
  std::vector<double> orders;                 ///< [-] k * order_resolution, k = 0 .. max_order
  std::vector<double> time_s;                 ///< per window: time at the window centre [s]
  std::vector<double> speed_rpm;              ///< per window: mean speed [rpm]
  std::vector<double> revolution_begin;       ///< per window: r at its start [rev]
  std::vector<std::vector<double>> amplitude; ///< [window][order]: peak amplitude (signal unit)

  std::size_t n_windows() const { return time_s.size(); }
  /// Amplitude averaged over the windows, per order.
  std::vector<double> mean_amplitude() const;
  /// Order of the largest mean amplitude with order >= min_order (NaN if no window).
  double dominant_order(double min_order = 0.5) const;
  /// Amplitude of the order nearest to `order` in every window.
  std::vector<double> track(double order) const;
  /// Share of the spectral power (sum of A^2 over windows and orders >= min_order) that lies
  /// within one bin of `order`: close to 1 for an order-locked signal (the Hann window spreads an
  /// on-bin line over three bins), small for a fixed-frequency or broadband one.
  double power_fraction_near(double order, double min_order = 0.5) const;
};

/// Order map of `signal` (NaN = missing). Preconditions as revolution_stats(); options checked
/// (InputError naming the option).
OrderMap compute_order_map(const std::vector<double>& time_s,
                           const std::vector<double>& revolutions,
                           const std::vector<double>& signal,
                           const OrderMapOptions& options = {});

} // namespace judder::analysis
