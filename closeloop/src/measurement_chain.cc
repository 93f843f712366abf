#include "closeloop/measurement_chain.h"

#include "common/csv_table.h"
#include "common/errors.h"
#include "common/face_runout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace closeloop {

using common::Patterns::Anything;
using common::Patterns::Double;
using common::Patterns::Integer;

namespace {
const char* required[] = {"time_s", "speed_rpm", "pressure_bar", "torque_Nm"};
} // namespace

void MeasurementChain::Options::declare_parameters(common::ParameterHandler& prm) {
  prm.enter_subsection("Measured run");
  prm.declare_entry("Sample rate", "2000", Double(1, 1e6),
                    "[Hz] nominal sampling rate of channels.csv (the spec's example: 2000)");
  prm.declare_entry("Sampling jitter", "5e-6", Double(0, 1),
                    "[s] standard deviation of the sampling instants about k / rate (clipped to "
                    "0.4 / rate so that time stays strictly increasing)");
  prm.declare_entry("Encoder counts", "3600", Integer(0, 10000000),
                    "[-] counts per revolution of the angle_deg encoder (quantisation); 0: exact");
  prm.declare_entry("Omitted channels", "", Anything(),
                    "[-] comma-separated optional channels not recorded (e.g. 'temp_outer_C, "
                    "caliper_accel_ms2'); the required ones cannot be omitted");
  prm.enter_subsection("Noise");
  prm.declare_entry("Speed", "0.5", Double(0, 1000), "[rpm] std of the speed_rpm noise");
  prm.declare_entry("Pressure", "0.05", Double(0, 100), "[bar] std of the pressure_bar noise");
  prm.declare_entry("Torque", "2", Double(0, 10000), "[N m] std of the torque_Nm noise");
  prm.declare_entry("Caliper acceleration", "0.02", Double(0, 1e4),
                    "[m/s^2] std of the caliper_accel_ms2 noise");
  prm.declare_entry("Temperature", "0.3", Double(0, 100), "[C] std of every temp_*_C noise");
  prm.declare_entry("Displacement", "0.3", Double(0, 1000), "[um] std of every disp_*_um noise");
  prm.leave_subsection();
  prm.enter_subsection("Dropouts");
  prm.declare_entry("Rate", "0", Double(0, 1000),
                    "[1/s] mean number of dropouts per second in each channel (Poisson)");
  prm.declare_entry("Mean length", "5e-3", Double(0, 100),
                    "[s] mean duration of a dropout (exponential, at least one sample)");
  prm.leave_subsection();
  prm.leave_subsection();
}

MeasurementChain::Options
MeasurementChain::Options::from_parameters(common::ParameterHandler& prm) {
  Options o;
  prm.enter_subsection("Measured run");
  o.sample_rate_Hz = prm.get_double("Sample rate");
  o.jitter_s = prm.get_double("Sampling jitter");
  o.encoder_counts = prm.get_integer("Encoder counts");
  {
    std::istringstream is(prm.get("Omitted channels"));
    for (std::string item; std::getline(is, item, ',');) {
      const std::string c = common::trim(item);
      if (c.empty())
        continue;
      for (const char* r : required)
        common::require(c != r, "Measured run/Omitted channels: '" + c +
                                    "' is a required channel of the format and cannot be "
                                    "omitted");
      o.omitted_channels.push_back(c);
    }
  }
  prm.enter_subsection("Noise");
  o.noise_speed_rpm = prm.get_double("Speed");
  o.noise_pressure_bar = prm.get_double("Pressure");
  o.noise_torque_Nm = prm.get_double("Torque");
  o.noise_accel_ms2 = prm.get_double("Caliper acceleration");
  o.noise_temperature_C = prm.get_double("Temperature");
  o.noise_displacement_um = prm.get_double("Displacement");
  prm.leave_subsection();
  prm.enter_subsection("Dropouts");
  o.dropout_rate_per_s = prm.get_double("Rate");
  o.dropout_mean_length_s = prm.get_double("Mean length");
  prm.leave_subsection();
  prm.leave_subsection();
  return o;
}

MeasurementChain::MeasurementChain(Options options)
    : options_(std::move(options)) {
  common::require(
      options_.sample_rate_Hz > 0,
      common::cat("Measured run/Sample rate = ", options_.sample_rate_Hz, " Hz must be > 0"));
}

double MeasurementChain::noise_std(const std::string& c) const {
  if (c == "speed_rpm")
    return options_.noise_speed_rpm;
  if (c == "pressure_bar")
    return options_.noise_pressure_bar;
  if (c == "torque_Nm")
    return options_.noise_torque_Nm;
  if (c == "caliper_accel_ms2")
    return options_.noise_accel_ms2;
  if (is_temperature_channel(c))
    return options_.noise_temperature_C;
  if (is_displacement_channel(c))
    return options_.noise_displacement_um;
  return 0.0;
}

std::vector<double>
MeasurementChain::sample_times(double t_begin, double t_end, std::mt19937_64& rng) const {
  const double dt = 1.0 / options_.sample_rate_Hz;
  const double clip = 0.4 * dt;
  std::normal_distribution<double> jitter(0.0, 1.0);
  const auto n = static_cast<std::size_t>(std::floor((t_end - t_begin) / dt + 1e-9)) + 1;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) {
    double e = options_.jitter_s > 0 ? options_.jitter_s * jitter(rng) : 0.0;
    e = std::clamp(e, -clip, clip);
    // The first sample is the trigger (no jitter); later ones stay inside [t_begin, t_end].
    t[k] = k == 0 ? t_begin : std::min(t_begin + static_cast<double>(k) * dt + e, t_end);
  }
  // Clipping to t_end may make the last two equal: drop the duplicate.
  while (t.size() > 1 && !(t.back() > t[t.size() - 2]))
    t.pop_back();
  return t;
}

ChannelTable MeasurementChain::apply(const ChannelTable& truth,
                                     const std::vector<const Effect*>& effects,
                                     std::mt19937_64& rng,
                                     ChannelTable* resampled_truth) const {
  common::require(truth.n_samples() >= 2, "measurement chain: the true signals have fewer than "
                                          "2 samples");
  const std::vector<double> t = sample_times(truth.time_s().front(), truth.time_s().back(), rng);

  // 1. Sampling.
  ChannelTable m(t);
  for (const auto& name : truth.names()) {
    std::vector<double> v(t.size());
    for (std::size_t k = 0; k < t.size(); ++k)
      v[k] = truth.interpolate(name, t[k]);
    m.add(name == "angle_unwrapped_deg" ? "angle_deg" : name, std::move(v));
  }
  if (resampled_truth) {
    *resampled_truth = m;
    if (resampled_truth->has("angle_deg"))
      for (double& a : resampled_truth->values("angle_deg"))
        a = common::wrap_degrees(a);
  }

  // 2. Instrument effects.
  for (const Effect* e : effects)
    if (e->stage() == EffectStage::measurement)
      static_cast<const MeasurementEffect&>(*e).modify_measurement(m);

  // 3. Noise, physical clipping, quantisation.
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (const auto& name : m.names()) {
    auto& v = m.values(name);
    if (name == "angle_deg") {
      const double q = options_.encoder_counts > 0 ? 360.0 / options_.encoder_counts : 0.0;
      for (double& a : v) {
        if (q > 0)
          a = std::floor(a / q) * q; // an incremental encoder reports the last count passed
        a = common::wrap_degrees(a);
      }
      continue;
    }
    const double s = noise_std(name);
    // The speed comes from encoder pulse timing: a standing disc gives no pulses and reads
    // exactly 0 (no noise; clipping noise at 0 instead would bias the tail's mean speed by
    // 0.4 sigma, a trend no physical effect explains).
    const bool speed = name == "speed_rpm";
    if (s > 0)
      for (double& x : v)
        if (!speed || x > 0)
          x += s * gauss(rng);
    if (speed || name == "pressure_bar")
      for (double& x : v)
        x = std::max(x, 0.0);
  }

  // 4. Dropouts: events at exponential intervals, each a NaN run.
  if (options_.dropout_rate_per_s > 0) {
    const double T = t.back() - t.front();
    const double dt = 1.0 / options_.sample_rate_Hz;
    std::exponential_distribution<double> gap(options_.dropout_rate_per_s);
    std::exponential_distribution<double> length(
        options_.dropout_mean_length_s > 0 ? 1.0 / options_.dropout_mean_length_s : 1e12);
    for (const auto& name : m.names()) {
      auto& v = m.values(name);
      for (double s = gap(rng); s < T; s += gap(rng)) {
        const double len = std::max(length(rng), dt);
        const auto k0 = static_cast<std::size_t>(std::lround(s / dt));
        const auto k1 = static_cast<std::size_t>(std::lround((s + len) / dt));
        for (std::size_t k = k0; k < std::min(k1, v.size()); ++k)
          v[k] = std::numeric_limits<double>::quiet_NaN();
      }
    }
  }

  // 5. Omitted channels.
  for (const auto& c : options_.omitted_channels) {
    if (!m.has(c)) {
      std::string have;
      for (const auto& n : m.names())
        have += (have.empty() ? "" : ", ") + n;
      throw common::InputError("Measured run/Omitted channels: '" + c +
                               "' is not a channel of this run (channels: " + have + ")");
    }
    m.remove(c);
  }
  return m;
}

} // namespace closeloop
