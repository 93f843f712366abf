#include "signal_tools.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>

namespace judder::analysis::detail {

// The messages are built only for a sample that fails: building them for every sample (number
// formatting through the stream's locale) took 46 % of a default judder run with its analysis.
void require_strictly_increasing(const std::vector<double>& x, const std::string& what) {
  common::require(x.size() >= 2, common::cat(what, ": need at least 2 samples, got ", x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw common::InputError(
          common::cat(what, ": sample ", i, " is ", x[i], ", expected a finite number"));
    if (i > 0 && !(x[i] > x[i - 1]))
      throw common::InputError(common::cat(what, ": not strictly increasing at sample ", i, " (",
                                           x[i - 1], " then ", x[i], ")"));
  }
}

void require_non_decreasing(const std::vector<double>& x, const std::string& what) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw common::InputError(
          common::cat(what, ": sample ", i, " is ", x[i], ", expected a finite number"));
    if (i > 0 && !(x[i] >= x[i - 1]))
      throw common::InputError(common::cat(what, ": decreasing at sample ", i, " (", x[i - 1],
                                           " then ", x[i], "), expected non-decreasing"));
  }
}

void require_size(const std::vector<double>& y, std::size_t n, const std::string& what) {
  common::require(y.size() == n,
                  common::cat(what, ": has ", y.size(), " samples, expected ", n, " (as time_s)"));
}

Samples finite_samples(const std::vector<double>& x, const std::vector<double>& y) {
  Samples s;
  s.x.reserve(x.size());
  s.y.reserve(x.size());
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      s.x.push_back(x[i]);
      s.y.push_back(y[i]);
    }
  return s;
}

void interpolate(const Samples& s,
                 const std::vector<double>& xq,
                 double max_gap,
                 std::vector<double>& yq,
                 std::vector<char>& valid) {
  yq.assign(xq.size(), 0.0);
  valid.assign(xq.size(), 0);
  if (s.size() == 0)
    return;
  std::size_t j = 0;
  for (std::size_t i = 0; i < xq.size(); ++i) {
    const double x = xq[i];
    if (x <= s.x.front()) {
      yq[i] = s.y.front();
      valid[i] = x == s.x.front();
      continue;
    }
    if (x >= s.x.back()) {
      yq[i] = s.y.back();
      valid[i] = x == s.x.back();
      continue;
    }
    while (j + 1 < s.size() && s.x[j + 1] < x)
      ++j;
    const double h = s.x[j + 1] - s.x[j];
    const double w = h > 0 ? (x - s.x[j]) / h : 0.0;
    yq[i] = (1.0 - w) * s.y[j] + w * s.y[j + 1];
    valid[i] = h <= max_gap;
  }
}

double interpolate_at(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (xq <= x.front())
    return y.front();
  if (xq >= x.back())
    return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  const std::size_t j = static_cast<std::size_t>(it - x.begin()) - 1;
  const double h = x[j + 1] - x[j];
  const double w = h > 0 ? (xq - x[j]) / h : 0.0;
  return (1.0 - w) * y[j] + w * y[j + 1];
}

double
time_at_revolution(const std::vector<double>& t, const std::vector<double>& r, double target) {
  const auto it = std::lower_bound(r.begin(), r.end(), target);
  if (it == r.begin())
    return t.front();
  if (it == r.end())
    return t.back();
  const std::size_t i = static_cast<std::size_t>(it - r.begin());
  const double h = r[i] - r[i - 1];
  const double w = h > 0 ? (target - r[i - 1]) / h : 1.0;
  return t[i - 1] + w * (t[i] - t[i - 1]);
}

void remove_linear_trend(std::vector<double>& y) {
  const std::size_t n = y.size();
  if (n < 2)
    return;
  // Least squares a + b (i - c) with c the centre: the normal equations decouple.
  const double c = 0.5 * static_cast<double>(n - 1);
  double sy = 0, sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = static_cast<double>(i) - c;
    sy += y[i];
    sxy += xi * y[i];
    sxx += xi * xi;
  }
  const double a = sy / static_cast<double>(n);
  const double b = sxy / sxx;
  for (std::size_t i = 0; i < n; ++i)
    y[i] -= a + b * (static_cast<double>(i) - c);
}

} // namespace judder::analysis::detail
