#include "judder/analysis/waterfall.h"

#include "common/errors.h"
#include "signal_tools.h"

#include <algorithm>
#include <cmath>

namespace judder::analysis {

std::vector<double> Waterfall::peak_frequencies(double min_frequency_Hz) const {
  std::vector<double> out;
  for (const auto& a : amplitude) {
    AmplitudeSpectrum s;
    s.bin_width = frequency_resolution_Hz;
    s.amplitude = a;
    out.push_back(peak_frequency(s, min_frequency_Hz));
  }
  return out;
}

Waterfall compute_waterfall(const std::vector<double>& time_s,
                            const std::vector<double>& speed_rpm,
                            const std::vector<double>& signal,
                            const WaterfallOptions& o) {
  detail::require_strictly_increasing(time_s, "time_s");
  detail::require_size(speed_rpm, time_s.size(), "speed_rpm");
  detail::require_size(signal, time_s.size(), "signal");
  common::require(o.frame_s > 0, common::cat("waterfall: frame ", o.frame_s, " s, expected > 0"));
  common::require(o.hop_s > 0, common::cat("waterfall: hop ", o.hop_s, " s, expected > 0"));
  common::require(
      o.zero_pad_factor >= 1 && o.zero_pad_factor <= 64,
      common::cat("waterfall: zero-pad factor ", o.zero_pad_factor, ", expected 1..64"));
  common::require(o.max_gap_samples >= 1,
                  common::cat("waterfall: max gap ", o.max_gap_samples, " samples, expected >= 1"));

  Waterfall wf;
  const double dt = detail::median_spacing(time_s);
  wf.sample_rate_Hz = 1.0 / dt;
  {
    // The window clipped to the data: a frame longer than it fits nowhere (and is not
    // allocated).
    const double t_first = std::max(time_s.front(), o.t_begin_s);
    const double t_last = std::min(time_s.back(), o.t_end_s);
    common::require(o.frame_s <= t_last - t_first + 0.5 * dt,
                    common::cat("STFT frame of ", o.frame_s,
                                " s is longer than the analysed window [", t_first, ", ", t_last,
                                "] s of the data (Analysis/Start time, End time clipped to the "
                                "record): shorten Analysis/STFT frame"));
  }
  const std::size_t n = static_cast<std::size_t>(std::lround(o.frame_s / dt));
  common::require(n >= 8, common::cat("waterfall: frame of ", o.frame_s, " s holds only ", n,
                                      " samples at ", wf.sample_rate_Hz,
                                      " Hz, expected at least 8 (lengthen the frame)"));
  wf.frequency_resolution_Hz = 1.0 / (static_cast<double>(n * o.zero_pad_factor) * dt);
  const double f_max = std::min(o.max_frequency_Hz, 0.5 * wf.sample_rate_Hz);
  for (std::size_t k = 0; k * wf.frequency_resolution_Hz <= f_max * (1 + 1e-12); ++k)
    wf.frequency_Hz.push_back(k * wf.frequency_resolution_Hz);

  const detail::Samples s = detail::finite_samples(time_s, signal);
  const detail::Samples v = detail::finite_samples(time_s, speed_rpm);
  if (s.size() < 4)
    return wf;
  const double t_first = std::max(time_s.front(), o.t_begin_s);
  const double t_last = std::min(time_s.back(), o.t_end_s);
  std::vector<double> grid(n), y;
  std::vector<char> valid;
  const std::size_t hop =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(o.hop_s / dt)));
  for (std::size_t start = 0;; start += hop) {
    const double t0 = t_first + static_cast<double>(start) * dt;
    if (t0 + static_cast<double>(n - 1) * dt > t_last + 1e-9 * dt)
      break;
    for (std::size_t j = 0; j < n; ++j)
      grid[j] = t0 + static_cast<double>(j) * dt;
    detail::interpolate(s, grid, o.max_gap_samples * dt * (1 + 1e-9), y, valid);
    const std::size_t n_invalid =
        static_cast<std::size_t>(std::count(valid.begin(), valid.end(), 0));
    if (n_invalid > o.max_invalid_fraction * n)
      continue;
    const AmplitudeSpectrum a = hann_amplitude_spectrum(y, dt, o.zero_pad_factor, true);
    std::vector<double> row(wf.frequency_Hz.size(), 0.0);
    for (std::size_t k = 0; k < row.size() && k < a.amplitude.size(); ++k)
      row[k] = a.amplitude[k];
    const auto lo = std::lower_bound(v.x.begin(), v.x.end(), grid.front());
    const auto hi = std::upper_bound(v.x.begin(), v.x.end(), grid.back());
    double speed = 0.0;
    if (hi > lo) {
      for (auto it = lo; it != hi; ++it)
        speed += v.y[static_cast<std::size_t>(it - v.x.begin())];
      speed /= static_cast<double>(hi - lo);
    } else if (v.size() > 0) {
      speed = detail::interpolate_at(v.x, v.y, 0.5 * (grid.front() + grid.back()));
    } else {
      speed = std::numeric_limits<double>::quiet_NaN();
    }
    wf.amplitude.push_back(std::move(row));
    wf.time_s.push_back(0.5 * (grid.front() + grid.back()));
    wf.speed_rpm.push_back(speed);
  }
  return wf;
}

} // namespace judder::analysis
