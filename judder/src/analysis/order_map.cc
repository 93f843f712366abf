#include "judder/analysis/order_map.h"

#include "common/errors.h"
#include "signal_tools.h"

#include <algorithm>
#include <cmath>

namespace judder::analysis {

std::vector<double> OrderMap::mean_amplitude() const {
  std::vector<double> m(orders.size(), 0.0);
  for (const auto& a : amplitude)
    for (std::size_t k = 0; k < m.size(); ++k)
      m[k] += a[k];
  for (auto& v : m)
    v /= std::max<std::size_t>(1, amplitude.size());
  return m;
}

double OrderMap::dominant_order(double min_order) const {
  if (amplitude.empty())
    return std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> m = mean_amplitude();
  std::size_t best = orders.size();
  for (std::size_t k = 0; k < orders.size(); ++k)
    if (orders[k] >= min_order - 1e-12 && (best == orders.size() || m[k] > m[best]))
      best = k;
  return best == orders.size() ? std::numeric_limits<double>::quiet_NaN() : orders[best];
}

std::vector<double> OrderMap::track(double order) const {
  std::vector<double> out;
  if (orders.empty())
    return out;
  const long k = std::lround(order / order_resolution);
  const std::size_t kk = static_cast<std::size_t>(std::clamp<long>(k, 0, orders.size() - 1));
  for (const auto& a : amplitude)
    out.push_back(a[kk]);
  return out;
}

double OrderMap::power_fraction_near(double order, double min_order) const {
  double near = 0.0, total = 0.0;
  for (const auto& a : amplitude)
    for (std::size_t k = 0; k < orders.size(); ++k) {
      if (orders[k] < min_order - 1e-12)
        continue;
      const double p = a[k] * a[k];
      total += p;
      if (std::abs(orders[k] - order) <= order_resolution * (1 + 1e-9))
        near += p;
    }
  return total > 0 ? near / total : std::numeric_limits<double>::quiet_NaN();
}

OrderMap compute_order_map(const std::vector<double>& time_s,
                           const std::vector<double>& revolutions,
                           const std::vector<double>& signal,
                           const OrderMapOptions& o) {
  detail::require_strictly_increasing(time_s, "time_s");
  detail::require_size(revolutions, time_s.size(), "revolutions");
  detail::require_size(signal, time_s.size(), "signal");
  detail::require_non_decreasing(revolutions, "revolutions");
  common::require(o.window_revolutions >= 1, common::cat("order map: window ", o.window_revolutions,
                                                         " revolutions, expected >= 1"));
  common::require(o.hop_revolutions > 0,
                  common::cat("order map: hop ", o.hop_revolutions, " revolutions, expected > 0"));
  common::require(o.max_order > 0,
                  common::cat("order map: max order ", o.max_order, ", expected > 0"));

  OrderMap map;
  map.order_resolution = 1.0 / o.window_revolutions;
  const std::size_t n_orders =
      static_cast<std::size_t>(std::floor(o.max_order / map.order_resolution + 1e-9)) + 1;
  for (std::size_t k = 0; k < n_orders; ++k)
    map.orders.push_back(k * map.order_resolution);

  const detail::Samples s = detail::finite_samples(revolutions, signal);
  if (s.size() < 4)
    return map;
  const double w = o.window_revolutions;
  std::vector<double> grid, y;
  std::vector<char> valid;
  for (double r0 = std::ceil(revolutions.front()); r0 + w <= revolutions.back() + 1e-12;
       r0 += o.hop_revolutions) {
    const double t0 = detail::time_at_revolution(time_s, revolutions, r0);
    const double t1 = detail::time_at_revolution(time_s, revolutions, r0 + w);
    if (t0 < o.t_begin_s || t1 > o.t_end_s)
      continue;
    const double speed = 60.0 * w / (t1 - t0);
    if (speed < o.min_speed_rpm)
      continue;
    // Angle grid at least twice as dense as the time samples inside the window.
    const auto lo = std::lower_bound(s.x.begin(), s.x.end(), r0);
    const auto hi = std::upper_bound(s.x.begin(), s.x.end(), r0 + w);
    const double per_rev = static_cast<double>(hi - lo) / w;
    std::size_t m = 8;
    while (m < 2 * per_rev || m < 4 * o.max_order)
      m *= 2;
    m = std::min<std::size_t>(m, 1u << 15);
    const std::size_t n = static_cast<std::size_t>(std::lround(w * m));
    grid.resize(n);
    for (std::size_t j = 0; j < n; ++j)
      grid[j] = r0 + static_cast<double>(j) / m;
    detail::interpolate(s, grid, o.max_gap_rev, y, valid);
    const std::size_t n_invalid =
        static_cast<std::size_t>(std::count(valid.begin(), valid.end(), 0));
    if (n_invalid > o.max_invalid_fraction * n)
      continue;
    const AmplitudeSpectrum a = hann_amplitude_spectrum(y, 1.0 / m, 1, true);
    std::vector<double> row(n_orders, 0.0);
    for (std::size_t k = 0; k < n_orders && k < a.amplitude.size(); ++k)
      row[k] = a.amplitude[k];
    map.amplitude.push_back(std::move(row));
    map.time_s.push_back(detail::time_at_revolution(time_s, revolutions, r0 + 0.5 * w));
    map.speed_rpm.push_back(speed);
    map.revolution_begin.push_back(r0);
  }
  return map;
}

} // namespace judder::analysis
