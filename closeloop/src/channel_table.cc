#include "closeloop/channel_table.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace closeloop {

namespace {
constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

// prefix + a non-empty name + suffix
bool is_named_channel(const std::string& c, const std::string& prefix, const std::string& suffix) {
  return c.size() > prefix.size() + suffix.size() && c.compare(0, prefix.size(), prefix) == 0 &&
         c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0;
}
} // namespace

bool is_temperature_channel(const std::string& channel) {
  return is_named_channel(channel, "temp_", "_C");
}
bool is_displacement_channel(const std::string& channel) {
  return is_named_channel(channel, "disp_", "_um");
}

std::size_t ChannelTable::index(const std::string& name) const {
  for (std::size_t j = 0; j < names_.size(); ++j)
    if (names_[j] == name)
      return j;
  return npos;
}

bool ChannelTable::has(const std::string& name) const {
  return index(name) != npos;
}

const std::vector<double>& ChannelTable::values(const std::string& name) const {
  const auto j = index(name);
  common::require(j != npos, "channel '" + name + "' is not present");
  return values_[j];
}

std::vector<double>& ChannelTable::values(const std::string& name) {
  const auto j = index(name);
  common::require(j != npos, "channel '" + name + "' is not present");
  return values_[j];
}

void ChannelTable::add(const std::string& name, std::vector<double> values) {
  common::require(!has(name), "channel '" + name + "' added twice");
  common::require(values.size() == time_s_.size(),
                  common::cat("channel '", name, "' has ", values.size(), " samples, the time has ",
                              time_s_.size()));
  names_.push_back(name);
  values_.push_back(std::move(values));
}

void ChannelTable::set(const std::string& name, std::vector<double> values) {
  if (has(name))
    remove(name);
  add(name, std::move(values));
}

void ChannelTable::remove(const std::string& name) {
  const auto j = index(name);
  if (j == npos)
    return;
  names_.erase(names_.begin() + static_cast<std::ptrdiff_t>(j));
  values_.erase(values_.begin() + static_cast<std::ptrdiff_t>(j));
}

void ChannelTable::drop_front(std::size_t n) {
  n = std::min(n, time_s_.size());
  time_s_.erase(time_s_.begin(), time_s_.begin() + static_cast<std::ptrdiff_t>(n));
  for (auto& v : values_)
    v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
}

double interpolate_linear(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  const std::size_t n = x.size();
  if (n == 0)
    return std::numeric_limits<double>::quiet_NaN();
  // Bracket: the last index with x <= xq and the first with x > xq, then walk outwards past NaN.
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  std::ptrdiff_t hi = it - x.begin();
  std::ptrdiff_t lo = hi - 1;
  while (lo >= 0 && std::isnan(y[static_cast<std::size_t>(lo)]))
    --lo;
  while (hi < static_cast<std::ptrdiff_t>(n) && std::isnan(y[static_cast<std::size_t>(hi)]))
    ++hi;
  const bool has_lo = lo >= 0, has_hi = hi < static_cast<std::ptrdiff_t>(n);
  if (!has_lo && !has_hi)
    return std::numeric_limits<double>::quiet_NaN();
  if (!has_lo)
    return y[static_cast<std::size_t>(hi)];
  if (!has_hi)
    return y[static_cast<std::size_t>(lo)];
  const double x0 = x[static_cast<std::size_t>(lo)], x1 = x[static_cast<std::size_t>(hi)];
  const double w = (xq - x0) / (x1 - x0);
  return (1 - w) * y[static_cast<std::size_t>(lo)] + w * y[static_cast<std::size_t>(hi)];
}

double ChannelTable::interpolate(const std::string& name, double t) const {
  return interpolate_linear(time_s_, values(name), t);
}

double ChannelTable::missing_fraction(const std::string& name) const {
  const auto& v = values(name);
  if (v.empty())
    return 0.0;
  const auto n_nan = std::count_if(v.begin(), v.end(), [](double x) { return std::isnan(x); });
  return static_cast<double>(n_nan) / static_cast<double>(v.size());
}

} // namespace closeloop
