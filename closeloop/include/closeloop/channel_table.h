#pragma once
// A set of time series sharing one time column: the channels of a measured run (channels.csv of
// the measured-run format `brake-dyno-run/1`) or the model's "true" signals before the
// measurement chain. Names carry the unit suffix (`speed_rpm`, `pressure_bar`, `temp_inner_C`).
// A missing sample (a dropout) is a quiet NaN; time itself is never NaN.
#include <string>
#include <vector>

namespace closeloop {

class ChannelTable {
public:
  ChannelTable() = default;
  explicit ChannelTable(std::vector<double> time_s)
      : time_s_(std::move(time_s)) {}

  std::size_t n_samples() const { return time_s_.size(); }
  std::size_t n_channels() const { return names_.size(); }
  const std::vector<double>& time_s() const { return time_s_; }
  std::vector<double>& time_s() { return time_s_; }
  const std::vector<std::string>& names() const { return names_; }

  bool has(const std::string& name) const;
  /// The values of a channel; InputError naming it if absent.
  const std::vector<double>& values(const std::string& name) const;
  std::vector<double>& values(const std::string& name);
  /// Adds a channel (values.size() must equal n_samples(); InputError if the name exists).
  void add(const std::string& name, std::vector<double> values);
  /// Replaces or adds.
  void set(const std::string& name, std::vector<double> values);
  void remove(const std::string& name);
  /// Removes the first n samples of the time column and of every channel (n <= n_samples()).
  void drop_front(std::size_t n);

  /// Linear interpolation of channel `name` at time t [s]; held at the ends. NaN samples are
  /// skipped (the nearest valid neighbours on each side are used). NaN if no valid sample.
  double interpolate(const std::string& name, double t) const;
  /// Fraction of NaN samples in a channel.
  double missing_fraction(const std::string& name) const;

private:
  std::size_t index(const std::string& name) const;

  std::vector<double> time_s_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> values_;
};

/// Linear interpolation of y(x) at xq, x strictly increasing, held outside [x.front(), x.back()].
/// NaN values of y are skipped. Precondition: x.size() == y.size() >= 1.
double interpolate_linear(const std::vector<double>& x, const std::vector<double>& y, double xq);

/// The measured-run format's sensor channels by their names: a thermocouple is
/// `temp_<name>_C` (deg C), a displacement sensor `disp_<name>_um` (um), <name> not empty. The
/// one definition the reader, synth, the measurement chain and the residuals use.
bool is_temperature_channel(const std::string& channel);
bool is_displacement_channel(const std::string& channel);

} // namespace closeloop
