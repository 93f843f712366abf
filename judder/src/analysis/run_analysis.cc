#include "judder/analysis/run_analysis.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "judder/analysis/revolution_stats.h"
#include "signal_tools.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace judder::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool has_finite(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// The variation column if it carries data, else the signal itself (the analyses that use it
// remove a linear trend per window, so P_b and P_b - P0 give the same spectra).
const std::vector<double>& variation_or(const std::vector<double>& variation,
                                        const std::vector<double>& signal) {
  return variation.size() == signal.size() && has_finite(variation) ? variation : signal;
}

struct Extremes {
  double min = nan, max = nan, mean = nan, rms = nan;
};
Extremes
extremes(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1) {
  Extremes e;
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1 || !std::isfinite(y[i]))
      continue;
    e.min = n == 0 ? y[i] : std::min(e.min, y[i]);
    e.max = n == 0 ? y[i] : std::max(e.max, y[i]);
    sum += y[i];
    sum2 += y[i] * y[i];
    ++n;
  }
  if (n > 0) {
    e.mean = sum / n;
    e.rms = std::sqrt(sum2 / n);
  }
  return e;
}

double max_of(const std::vector<double>& v) {
  double m = nan;
  for (double x : v)
    if (std::isfinite(x) && !(x <= m))
      m = x;
  return m;
}

// Everything compute_figures derives, kept for the CSV writers of analyse_run.
struct RunData {
  RunFigures figures;
  std::vector<double> revolutions;
  std::vector<RevolutionStat> pressure_revs, torque_revs, btv_revs, caliper_revs;
  OrderMap bpv_orders, btv_orders, caliper_orders;
  Waterfall bpv_waterfall, btv_waterfall, caliper_waterfall;
  bool has_caliper = false;
};

RunData analyse(const JudderSeries& s, const AnalysisOptions& o) {
  o.check();
  const std::size_t n = s.size();
  detail::require_strictly_increasing(s.time_s, "time_s");
  detail::require_size(s.speed_rpm, n, "speed_rpm");
  detail::require_size(s.pressure_bar, n, "pressure_bar");
  detail::require_size(s.torque_Nm, n, "torque_Nm");
  common::require(has_finite(s.speed_rpm), "speed_rpm: no finite sample");
  common::require(has_finite(s.pressure_bar), "pressure_bar: no finite sample");
  common::require(has_finite(s.torque_Nm), "torque_Nm: no finite sample");

  RunData d;
  RunFigures& f = d.figures;
  d.revolutions = revolutions_of(s);
  d.has_caliper = s.caliper_accel_ms2.size() == n && has_finite(s.caliper_accel_ms2);

  f.t_begin_s = std::max(o.t_begin_s, s.time_s.front());
  f.t_end_s = std::min(o.t_end_s, s.time_s.back());
  common::require(f.t_end_s > f.t_begin_s,
                  common::cat("analysis window [", o.t_begin_s, ", ", o.t_end_s,
                              "] s does not overlap the series' time span [", s.time_s.front(),
                              ", ", s.time_s.back(), "] s"));

  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(s.speed_rpm[i])) {
      f.initial_speed_rpm = s.speed_rpm[i];
      break;
    }
  f.stopped = false;
  f.stop_time_s = nan;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(s.speed_rpm[i]) && s.speed_rpm[i] <= o.stop_speed_rpm) {
      f.stopped = true;
      f.stop_time_s = s.time_s[i];
      break;
    }

  RevolutionStatsOptions ro;
  ro.t_begin_s = f.t_begin_s;
  ro.t_end_s = f.t_end_s;
  ro.max_gap_rev = o.max_gap_rev;
  d.pressure_revs = revolution_stats(s.time_s, d.revolutions, s.pressure_bar, ro);
  d.torque_revs = revolution_stats(s.time_s, d.revolutions, s.torque_Nm, ro);
  // BPV and BTV: the variation columns when present (P_b - P0; M_b - 2 mu P0 s R_e, which removes
  // the friction-driven torque trend that would otherwise enter a slow revolution's p2p).
  const std::vector<double>& bpv = variation_or(s.bpv_bar, s.pressure_bar);
  const std::vector<double>& btv = variation_or(s.btv_Nm, s.torque_Nm);
  d.btv_revs = revolution_stats(s.time_s, d.revolutions, btv, ro);
  for (std::size_t k = 0; k < d.pressure_revs.size(); ++k) {
    if (d.pressure_revs[k].complete && d.torque_revs[k].complete)
      ++f.n_revolutions;
    else
      ++f.n_incomplete_revolutions;
  }
  if (f.n_revolutions == 0) {
    // A record whose samples lie further apart than Analysis/Max gap: every sample interval is
    // a "dropout" (Max gap = 1e-6 rev said "no complete revolution without dropouts" naming
    // neither).
    double widest = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (s.time_s[i] >= f.t_begin_s && s.time_s[i - 1] <= f.t_end_s)
        widest = std::max(widest, std::abs(d.revolutions[i] - d.revolutions[i - 1]));
    const std::string why =
        widest > o.max_gap_rev
            ? common::cat("; its samples lie up to ", widest,
                          " rev apart and Analysis/Max gap = ", o.max_gap_rev,
                          " rev counts any longer interval between samples as a dropout: raise "
                          "Analysis/Max gap above ",
                          widest, " rev or sample the record faster")
            : std::string();
    throw common::InputError(
        common::cat("analysis window [", f.t_begin_s, ", ", f.t_end_s,
                    "] s holds no complete revolution without dropouts (", d.pressure_revs.size(),
                    " revolutions, revolutions column from ", d.revolutions.front(), " to ",
                    d.revolutions.back(), ")", why));
  }

  const auto per_rev = [](const std::vector<RevolutionStat>& revs, double& max_p2p,
                          double& mean_p2p, double& t_at, double& v_at) {
    std::size_t at = 0;
    max_p2p = max_peak_to_peak(revs, &at);
    t_at = std::isfinite(max_p2p) ? revs[at].t_mid_s : nan;
    v_at = std::isfinite(max_p2p) ? revs[at].mean_speed_rpm : nan;
    double sum = 0;
    std::size_t m = 0;
    for (const auto& r : revs)
      if (r.complete) {
        sum += r.peak_to_peak;
        ++m;
      }
    mean_p2p = m > 0 ? sum / m : nan;
  };

  const Extremes p = extremes(s.time_s, s.pressure_bar, f.t_begin_s, f.t_end_s);
  f.pressure_min_bar = p.min;
  f.pressure_max_bar = p.max;
  f.pressure_mean_bar = p.mean;
  per_rev(d.pressure_revs, f.max_bpv_bar, f.mean_bpv_bar, f.max_bpv_time_s, f.max_bpv_speed_rpm);

  const Extremes bpv_x = extremes(s.time_s, bpv, f.t_begin_s, f.t_end_s);
  f.bpv_range_bar = bpv_x.max - bpv_x.min;
  const Extremes m = extremes(s.time_s, s.torque_Nm, f.t_begin_s, f.t_end_s);
  const Extremes btv_x = extremes(s.time_s, btv, f.t_begin_s, f.t_end_s);
  f.btv_range_Nm = btv_x.max - btv_x.min;
  f.torque_min_Nm = m.min;
  f.torque_max_Nm = m.max;
  f.torque_mean_Nm = m.mean;
  per_rev(d.btv_revs, f.max_btv_Nm, f.mean_btv_Nm, f.max_btv_time_s, f.max_btv_speed_rpm);

  OrderMapOptions oo = o.order_map_options();
  oo.t_begin_s = f.t_begin_s;
  oo.t_end_s = f.t_end_s;
  WaterfallOptions wo = o.waterfall_options();
  wo.t_begin_s = f.t_begin_s;
  wo.t_end_s = f.t_end_s;

  const auto orders = [&](const OrderMap& map, double& dominant, double& max_amplitude,
                          double& fraction) {
    dominant = map.dominant_order();
    max_amplitude = std::isfinite(dominant) ? max_of(map.track(dominant)) : nan;
    fraction = std::isfinite(dominant) ? map.power_fraction_near(dominant) : nan;
  };
  d.bpv_orders = compute_order_map(s.time_s, d.revolutions, bpv, oo);
  d.btv_orders = compute_order_map(s.time_s, d.revolutions, btv, oo);
  orders(d.bpv_orders, f.bpv_dominant_order, f.bpv_dominant_order_max_amplitude_bar,
         f.bpv_order_power_fraction);
  orders(d.btv_orders, f.btv_dominant_order, f.btv_dominant_order_max_amplitude_Nm,
         f.btv_order_power_fraction);

  d.bpv_waterfall = compute_waterfall(s.time_s, s.speed_rpm, bpv, wo);
  d.btv_waterfall = compute_waterfall(s.time_s, s.speed_rpm, btv, wo);
  f.btv_dominant_frequency_at_start_Hz = nan;
  f.speed_at_start_frame_rpm = nan;
  if (d.btv_waterfall.n_frames() > 0) {
    // Above 1 Hz: the detrended frame still holds some of a curved trend at the lowest bins.
    f.btv_dominant_frequency_at_start_Hz = d.btv_waterfall.peak_frequencies(1.0).front();
    f.speed_at_start_frame_rpm = d.btv_waterfall.speed_rpm.front();
  }

  f.caliper_accel_min_ms2 = f.caliper_accel_max_ms2 = f.caliper_accel_rms_ms2 = nan;
  f.max_caliper_accel_p2p_ms2 = f.caliper_accel_dominant_order = nan;
  f.caliper_accel_order_power_fraction = f.caliper_accel_dominant_frequency_Hz = nan;
  if (d.has_caliper) {
    const Extremes c = extremes(s.time_s, s.caliper_accel_ms2, f.t_begin_s, f.t_end_s);
    f.caliper_accel_min_ms2 = c.min;
    f.caliper_accel_max_ms2 = c.max;
    f.caliper_accel_rms_ms2 = c.rms;
    d.caliper_revs = revolution_stats(s.time_s, d.revolutions, s.caliper_accel_ms2, ro);
    f.max_caliper_accel_p2p_ms2 = max_peak_to_peak(d.caliper_revs);
    d.caliper_orders = compute_order_map(s.time_s, d.revolutions, s.caliper_accel_ms2, oo);
    double unused = 0;
    orders(d.caliper_orders, f.caliper_accel_dominant_order, unused,
           f.caliper_accel_order_power_fraction);
    d.caliper_waterfall = compute_waterfall(s.time_s, s.speed_rpm, s.caliper_accel_ms2, wo);
    if (d.caliper_waterfall.n_frames() > 0) {
      AmplitudeSpectrum mean;
      mean.bin_width = d.caliper_waterfall.frequency_resolution_Hz;
      mean.amplitude.assign(d.caliper_waterfall.frequency_Hz.size(), 0.0);
      for (const auto& row : d.caliper_waterfall.amplitude)
        for (std::size_t k = 0; k < row.size(); ++k)
          mean.amplitude[k] += row[k] / d.caliper_waterfall.n_frames();
      f.caliper_accel_dominant_frequency_Hz = peak_frequency(mean, 1.0);
    }
  }
  return d;
}

void write_revolutions(const std::filesystem::path& file, const RunData& d) {
  std::vector<std::string> header = {
      "revolution",    "t_begin_s",        "t_mid_s",          "t_end_s",           "speed_rpm",
      "complete",      "pressure_min_bar", "pressure_max_bar", "pressure_mean_bar", "bpv_p2p_bar",
      "torque_min_Nm", "torque_max_Nm",    "torque_mean_Nm",   "btv_p2p_Nm"};
  if (d.has_caliper)
    for (const char* c :
         {"caliper_accel_min_ms2", "caliper_accel_max_ms2", "caliper_accel_p2p_ms2"})
      header.push_back(c);
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < d.pressure_revs.size(); ++k) {
    const RevolutionStat& p = d.pressure_revs[k];
    const RevolutionStat& m = d.torque_revs[k];
    std::vector<double> row = {static_cast<double>(p.index),
                               p.t_begin_s,
                               p.t_mid_s,
                               p.t_end_s,
                               p.mean_speed_rpm,
                               (p.complete && m.complete) ? 1.0 : 0.0,
                               p.min,
                               p.max,
                               p.mean,
                               p.peak_to_peak,
                               m.min,
                               m.max,
                               m.mean,
                               d.btv_revs[k].peak_to_peak};
    if (d.has_caliper) {
      const RevolutionStat& c = d.caliper_revs[k];
      row.insert(row.end(), {c.min, c.max, c.peak_to_peak});
    }
    rows.push_back(std::move(row));
  }
  common::write_csv(file, header, rows,
                    common::CsvMetadata(
                        {"per complete revolution of the disc (revolutions column in [k, k+1))",
                         "complete = 0: dropouts left a gap > max gap; excluded from the maxima"}));
}

void write_order_map(const std::filesystem::path& file,
                     const OrderMap& map,
                     const std::string& amplitude_name) {
  std::vector<std::vector<double>> rows;
  for (std::size_t w = 0; w < map.n_windows(); ++w)
    for (std::size_t k = 0; k < map.orders.size(); ++k)
      rows.push_back({map.time_s[w], map.speed_rpm[w], map.orders[k], map.amplitude[w][k]});
  common::write_csv(
      file, {"time_s", "speed_rpm", "order", amplitude_name}, rows,
      common::CsvMetadata(
          {common::cat("order map (long format: one row per window and order): "
                       "angle-domain Hann windows, order resolution ",
                       map.order_resolution, "; amplitude = peak (half peak-to-peak)")},
          {{"order_resolution", map.order_resolution},
           {"n_windows", map.n_windows()},
           {"n_orders", map.orders.size()}}),
      8);
}

void write_waterfall(const std::filesystem::path& file,
                     const Waterfall& wf,
                     const std::string& amplitude_name) {
  std::vector<std::vector<double>> rows;
  for (std::size_t w = 0; w < wf.n_frames(); ++w)
    for (std::size_t k = 0; k < wf.frequency_Hz.size(); ++k)
      rows.push_back({wf.time_s[w], wf.speed_rpm[w], wf.frequency_Hz[k], wf.amplitude[w][k]});
  common::write_csv(
      file, {"time_s", "speed_rpm", "frequency_Hz", amplitude_name}, rows,
      common::CsvMetadata(
          {common::cat("STFT waterfall (long format: one row per frame and "
                       "frequency): Hann frames, frequency grid ",
                       wf.frequency_resolution_Hz, " Hz, sample rate ", wf.sample_rate_Hz,
                       " Hz; amplitude = peak (half peak-to-peak)")},
          {{"frequency_resolution_Hz", wf.frequency_resolution_Hz},
           {"sample_rate_Hz", wf.sample_rate_Hz},
           {"n_frames", wf.n_frames()},
           {"n_frequencies", wf.frequency_Hz.size()}}),
      8);
}

void write_signals(const std::filesystem::path& file, const JudderSeries& s, const RunData& d) {
  const RunFigures& f = d.figures;
  const auto col = [&](const std::vector<double>& v, std::size_t i) {
    return v.size() == s.size() ? v[i] : nan;
  };
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.time_s[i] < f.t_begin_s || s.time_s[i] > f.t_end_s)
      continue;
    rows.push_back({s.time_s[i], col(s.speed_rpm, i), d.revolutions[i], col(s.pressure_bar, i),
                    col(s.bpv_bar, i), col(s.torque_Nm, i), col(s.btv_Nm, i),
                    col(s.caliper_accel_ms2, i)});
  }
  common::write_csv(
      file,
      {"time_s", "speed_rpm", "revolutions", "pressure_bar", "bpv_bar", "torque_Nm", "btv_Nm",
       "caliper_accel_ms2"},
      rows, common::CsvMetadata({"the analysed window of the run; nan = missing sample"}), 10);
}
} // namespace

std::vector<double> revolutions_of(const JudderSeries& s) {
  detail::require_strictly_increasing(s.time_s, "time_s");
  if (s.revolutions.size() == s.size() && std::all_of(s.revolutions.begin(), s.revolutions.end(),
                                                      [](double x) { return std::isfinite(x); })) {
    detail::require_non_decreasing(s.revolutions, "revolutions");
    return s.revolutions;
  }
  return revolutions_from_speed(s.time_s, s.speed_rpm);
}

std::string to_string(ContributionDefinition d) {
  switch (d) {
  case ContributionDefinition::literal:
    return "literal";
  case ContributionDefinition::share_of_with:
    return "share of with";
  case ContributionDefinition::relative_to_without:
    return "relative to without";
  }
  return "?";
}

ContributionDefinition parse_contribution_definition(const std::string& s,
                                                     const std::string& what) {
  for (auto d : {ContributionDefinition::literal, ContributionDefinition::share_of_with,
                 ContributionDefinition::relative_to_without})
    if (s == to_string(d))
      return d;
  throw common::InputError(common::cat(what, ": '", s,
                                       "', expected 'literal', 'share of with' or 'relative to "
                                       "without'"));
}

OrderMapOptions AnalysisOptions::order_map_options() const {
  OrderMapOptions o;
  o.window_revolutions = order_window_revolutions;
  o.hop_revolutions = order_hop_revolutions;
  o.max_order = max_order;
  o.min_speed_rpm = order_min_speed_rpm;
  o.max_gap_rev = max_gap_rev;
  o.t_begin_s = t_begin_s;
  o.t_end_s = t_end_s;
  return o;
}

WaterfallOptions AnalysisOptions::waterfall_options() const {
  WaterfallOptions o;
  o.frame_s = stft_frame_s;
  o.hop_s = stft_hop_s;
  o.max_frequency_Hz = stft_max_frequency_Hz;
  o.zero_pad_factor = stft_zero_pad_factor;
  o.t_begin_s = t_begin_s;
  o.t_end_s = t_end_s;
  return o;
}

void AnalysisOptions::check() const {
  using common::cat;
  using common::require;
  require(std::isfinite(t_begin_s) && std::isfinite(t_end_s) && t_end_s > t_begin_s,
          cat("Analysis/Start time, End time: [", t_begin_s, ", ", t_end_s,
              "] s, expected start < end"));
  require(max_gap_rev > 0 && max_gap_rev <= 1,
          cat("Analysis/Max gap: ", max_gap_rev, " rev, expected in (0, 1]"));
  require(order_window_revolutions >= 1,
          cat("Analysis/Order window: ", order_window_revolutions, " rev, expected >= 1"));
  require(order_hop_revolutions > 0,
          cat("Analysis/Order hop: ", order_hop_revolutions, " rev, expected > 0"));
  require(max_order > 0, cat("Analysis/Max order: ", max_order, ", expected > 0"));
  require(stft_frame_s > 0, cat("Analysis/STFT frame: ", stft_frame_s, " s, expected > 0"));
  require(stft_hop_s > 0, cat("Analysis/STFT hop: ", stft_hop_s, " s, expected > 0"));
  // A frame (or a step between frames, or the envelopes' grid) longer than the analysed window
  // fits no frame; refused before the integration (a frame of 1e9 s would be allocated).
  for (const auto& [name, value] : {std::pair<const char*, double>{"STFT frame", stft_frame_s},
                                    {"STFT hop", stft_hop_s},
                                    {"Contribution grid", contribution_grid_s}})
    require(value <= t_end_s - t_begin_s,
            cat("Analysis/", name, " = ", value,
                " s is longer than the analysed window (Analysis/Start time, End time = [",
                t_begin_s, ", ", t_end_s, "] s): expected at most ", t_end_s - t_begin_s, " s"));
  require(stft_max_frequency_Hz > 0,
          cat("Analysis/STFT max frequency: ", stft_max_frequency_Hz, " Hz, expected > 0"));
  require(stft_zero_pad_factor >= 1 && stft_zero_pad_factor <= 64,
          cat("Analysis/STFT zero padding: ", stft_zero_pad_factor, ", expected 1..64"));
  require(judder_order >= 0, cat("Analysis/Judder order: ", judder_order, ", expected >= 0"));
  require(contribution_grid_s > 0,
          cat("Analysis/Contribution grid: ", contribution_grid_s, " s, expected > 0"));
  require(contribution_smoothing_s >= 0,
          cat("Analysis/Contribution smoothing: ", contribution_smoothing_s, " s, expected >= 0"));
}

nlohmann::json RunFigures::to_json() const {
  const auto v = [](double x) -> nlohmann::json {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
  };
  nlohmann::json j;
  j["window_begin_s"] = v(t_begin_s);
  j["window_end_s"] = v(t_end_s);
  j["initial_speed_rpm"] = v(initial_speed_rpm);
  j["stopped"] = stopped;
  j["stop_time_s"] = stopped ? v(stop_time_s) : nlohmann::json(nullptr);
  j["n_revolutions"] = n_revolutions;
  j["n_incomplete_revolutions"] = n_incomplete_revolutions;
  j["pressure_min_bar"] = v(pressure_min_bar);
  j["pressure_max_bar"] = v(pressure_max_bar);
  j["pressure_mean_bar"] = v(pressure_mean_bar);
  j["max_bpv_bar"] = v(max_bpv_bar);
  j["mean_bpv_bar"] = v(mean_bpv_bar);
  j["bpv_range_bar"] = v(bpv_range_bar);
  j["max_bpv_time_s"] = v(max_bpv_time_s);
  j["max_bpv_speed_rpm"] = v(max_bpv_speed_rpm);
  j["bpv_dominant_order"] = v(bpv_dominant_order);
  j["bpv_dominant_order_max_amplitude_bar"] = v(bpv_dominant_order_max_amplitude_bar);
  j["bpv_order_power_fraction"] = v(bpv_order_power_fraction);
  j["torque_min_Nm"] = v(torque_min_Nm);
  j["torque_max_Nm"] = v(torque_max_Nm);
  j["torque_mean_Nm"] = v(torque_mean_Nm);
  j["max_btv_Nm"] = v(max_btv_Nm);
  j["mean_btv_Nm"] = v(mean_btv_Nm);
  j["btv_range_Nm"] = v(btv_range_Nm);
  j["max_btv_time_s"] = v(max_btv_time_s);
  j["max_btv_speed_rpm"] = v(max_btv_speed_rpm);
  j["btv_dominant_order"] = v(btv_dominant_order);
  j["btv_dominant_order_max_amplitude_Nm"] = v(btv_dominant_order_max_amplitude_Nm);
  j["btv_order_power_fraction"] = v(btv_order_power_fraction);
  j["btv_dominant_frequency_at_start_Hz"] = v(btv_dominant_frequency_at_start_Hz);
  j["speed_at_start_frame_rpm"] = v(speed_at_start_frame_rpm);
  j["caliper_accel_min_ms2"] = v(caliper_accel_min_ms2);
  j["caliper_accel_max_ms2"] = v(caliper_accel_max_ms2);
  j["caliper_accel_rms_ms2"] = v(caliper_accel_rms_ms2);
  j["max_caliper_accel_p2p_ms2"] = v(max_caliper_accel_p2p_ms2);
  j["caliper_accel_dominant_order"] = v(caliper_accel_dominant_order);
  j["caliper_accel_order_power_fraction"] = v(caliper_accel_order_power_fraction);
  j["caliper_accel_dominant_frequency_Hz"] = v(caliper_accel_dominant_frequency_Hz);
  return j;
}

RunFigures compute_figures(const JudderSeries& series, const AnalysisOptions& options) {
  return analyse(series, options).figures;
}

RunFigures analyse_run(const JudderSeries& series,
                       const AnalysisOptions& options,
                       const std::filesystem::path& out_dir) {
  const RunData d = analyse(series, options);
  write_signals(out_dir / "signals.csv", series, d);
  write_revolutions(out_dir / "revolutions.csv", d);
  write_order_map(out_dir / "order_map_bpv.csv", d.bpv_orders, "amplitude_bar");
  write_order_map(out_dir / "order_map_btv.csv", d.btv_orders, "amplitude_Nm");
  write_waterfall(out_dir / "waterfall_bpv.csv", d.bpv_waterfall, "amplitude_bar");
  write_waterfall(out_dir / "waterfall_btv.csv", d.btv_waterfall, "amplitude_Nm");
  if (d.has_caliper) {
    write_order_map(out_dir / "order_map_caliper_accel.csv", d.caliper_orders, "amplitude_ms2");
    write_waterfall(out_dir / "waterfall_caliper_accel.csv", d.caliper_waterfall, "amplitude_ms2");
  }
  common::write_file_atomically(out_dir / "figures.json", [&](std::ostream& out) {
    out << d.figures.to_json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
        << "\n";
  });
  if (options.write_png)
    run_plot_script("run", out_dir);
  return d.figures;
}

} // namespace judder::analysis
