#include "closeloop/residuals.h"

#include "common/errors.h"
#include "judder/analysis/revolution_stats.h"

#include <algorithm>
#include <cmath>

namespace closeloop {

namespace {
bool is_compared(const std::string& c) {
  return c == "pressure_bar" || c == "torque_Nm" || c == "caliper_accel_ms2" || c == "speed_rpm" ||
         c.rfind("disp_", 0) == 0 || c.rfind("temp_", 0) == 0;
}
bool trend_only(const std::string& c) {
  return c == "speed_rpm" || c.rfind("temp_", 0) == 0;
}

double median(std::vector<double> v) {
  if (v.empty())
    return NAN;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  return v[m];
}
double quantile(std::vector<double> v, double q) {
  if (v.empty())
    return NAN;
  std::sort(v.begin(), v.end());
  const double x = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(x));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (x - i) * (v[j] - v[i]);
}
} // namespace

ResidualFeatures::ResidualFeatures(const MeasuredRun& run, Options options)
    : run_(&run)
    , options_(std::move(options)) {
  common::require(options_.max_order >= 0 && options_.max_order <= 10,
                  common::cat("residuals: max order ", options_.max_order, " outside [0, 10]"));
  const ChannelTable& ch = run.channels();
  if (options_.channels.empty()) {
    for (const auto& n : ch.names())
      if (is_compared(n))
        channels_.push_back(n);
  } else {
    for (const auto& n : options_.channels) {
      common::require(ch.has(n), "residuals: the run has no channel '" + n + "'");
      channels_.push_back(n);
    }
  }
  // Segments: complete revolutions of the unwrapped angle, else time blocks.
  const auto& t = ch.time_s();
  const auto& a = run.disc_angle_deg();
  const std::size_t n = t.size();
  seg_of_row_.assign(n, -1);
  const double a0 = a.front(), a_end = a.back();
  std::map<long, std::vector<std::size_t>> revs;
  for (std::size_t k = 0; k < n; ++k) {
    const long r = static_cast<long>(std::floor((a[k] - a0) / 360.0));
    if (a0 + 360.0 * (r + 1) <= a_end)
      revs[r].push_back(k);
  }
  std::vector<std::vector<std::size_t>> seg_rows;
  for (auto& [r, rows] : revs) {
    if (rows.size() < 4)
      continue;
    const double dt = t[rows.back()] - t[rows.front()];
    const double rpm = dt > 0 ? 60.0 * (a[rows.back()] - a[rows.front()]) / 360.0 / dt : 0.0;
    if (rpm < options_.min_speed_rpm)
      continue;
    for (const auto k : rows)
      seg_of_row_[k] = static_cast<int>(seg_rows.size());
    seg_time_.push_back(0.5 * (t[rows.front()] + t[rows.back()]));
    seg_speed_.push_back(rpm);
    seg_is_rev_.push_back(true);
    seg_rows.push_back(rows);
  }
  std::map<long, std::vector<std::size_t>> blocks;
  for (std::size_t k = 0; k < n; ++k)
    if (seg_of_row_[k] < 0)
      blocks[static_cast<long>(std::floor(t[k] / options_.block_s))].push_back(k);
  for (auto& [b, rows] : blocks) {
    seg_time_.push_back(0.5 * (t[rows.front()] + t[rows.back()]));
    const double dt = t[rows.back()] - t[rows.front()];
    seg_speed_.push_back(dt > 0 ? 60.0 * (a[rows.back()] - a[rows.front()]) / 360.0 / dt : 0.0);
    seg_is_rev_.push_back(false);
    seg_rows.push_back(rows);
  }
  // Per channel and segment: the valid rows, the basis and its least-squares projection.
  for (const auto& name : channels_) {
    const auto& y = ch.values(name);
    Channel c;
    c.name = name;
    for (std::size_t s = 0; s < seg_rows.size(); ++s) {
      std::vector<std::size_t> rows;
      for (const auto k : seg_rows[s])
        if (std::isfinite(y[k]))
          rows.push_back(k);
      const int n_comp = (seg_is_rev_[s] && !trend_only(name)) ? 1 + 2 * options_.max_order : 1;
      if (rows.size() < static_cast<std::size_t>(2 * n_comp + 2))
        continue;
      if (seg_is_rev_[s] && n_comp > 1) {
        // Dropouts may leave a revolution badly covered: the Fourier basis is then ill
        // conditioned; such a revolution keeps its trend only.
        double gap = 0;
        for (std::size_t i = 1; i < rows.size(); ++i)
          gap = std::max(gap, a[rows[i]] - a[rows[i - 1]]);
        if (gap > 36.0)
          continue;
      }
      Eigen::MatrixXd B(rows.size(), n_comp);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        B(i, 0) = 1.0;
        const double phi = a[rows[i]] * M_PI / 180.0;
        for (int m = 1; 2 * m < n_comp + 1; ++m) {
          B(i, 2 * m - 1) = std::cos(m * phi);
          B(i, 2 * m) = std::sin(m * phi);
        }
      }
      const Eigen::MatrixXd BtB = B.transpose() * B;
      const Eigen::MatrixXd inv = BtB.ldlt().solve(Eigen::MatrixXd::Identity(n_comp, n_comp));
      Segment seg;
      seg.index = s;
      seg.rows = rows;
      seg.projection = inv * B.transpose();
      seg.unit_sigma = inv.diagonal().cwiseMax(0.0).cwiseSqrt();
      c.segments.push_back(std::move(seg));
    }
    if (!c.segments.empty())
      layout_.push_back(std::move(c));
  }
  channels_.clear();
  for (const auto& c : layout_)
    channels_.push_back(c.name);
  relabel();
  for (const auto& c : channels_)
    noise_[c] = 1.0;
  update_sigma();
}

void ResidualFeatures::relabel() {
  labels_.clear();
  for (std::size_t ci = 0; ci < layout_.size(); ++ci) {
    layout_[ci].offset = labels_.size();
    for (const auto& s : layout_[ci].segments)
      for (int m = 0; m < s.projection.rows(); ++m)
        labels_.push_back({ci, s.index, m});
  }
}

std::vector<std::string> ResidualFeatures::restrict_to(const ChannelTable& simulated) {
  std::vector<std::string> removed;
  std::vector<Channel> kept;
  for (auto& c : layout_)
    if (simulated.has(c.name))
      kept.push_back(std::move(c));
    else
      removed.push_back(c.name);
  layout_ = std::move(kept);
  channels_.clear();
  for (const auto& c : layout_)
    channels_.push_back(c.name);
  relabel();
  std::map<std::string, double> noise;
  for (const auto& c : channels_)
    noise[c] = noise_.count(c) ? noise_[c] : 1.0;
  noise_ = noise;
  update_sigma();
  return removed;
}

Eigen::VectorXd ResidualFeatures::residual(const ChannelTable& sim) const {
  Eigen::VectorXd f(labels_.size());
  const ChannelTable& ch = run_->channels();
  for (const auto& c : layout_) {
    common::require(sim.has(c.name), "residuals: the simulation has no channel '" + c.name + "'");
    const auto& y = ch.values(c.name);
    const auto& x = sim.values(c.name);
    common::require(x.size() == y.size(),
                    "residuals: simulated channel '" + c.name + "' not at the run's instants");
    std::size_t off = c.offset;
    for (const auto& s : c.segments) {
      Eigen::VectorXd r(s.rows.size());
      for (std::size_t i = 0; i < s.rows.size(); ++i)
        r(i) = y[s.rows[i]] - x[s.rows[i]];
      f.segment(off, s.projection.rows()) = s.projection * r;
      off += s.projection.rows();
    }
  }
  return f;
}

Eigen::VectorXd ResidualFeatures::weighted_residual(const ChannelTable& sim) const {
  return residual(sim).cwiseQuotient(sigma_);
}

void ResidualFeatures::noise_from(const ChannelTable& sim) {
  const ChannelTable& ch = run_->channels();
  const auto& a = run_->disc_angle_deg();
  for (auto& c : layout_) {
    const auto& y = ch.values(c.name);
    const auto& x = sim.values(c.name);
    std::vector<double> r(y.size());
    for (std::size_t k = 0; k < y.size(); ++k)
      r[k] = y[k] - x[k];
    // Remove each segment's fitted trend and orders (the smooth part of the residual) before
    // differencing, so that a large order residual does not inflate the noise estimate.
    for (const auto& s : c.segments) {
      Eigen::VectorXd rr(s.rows.size());
      for (std::size_t i = 0; i < s.rows.size(); ++i)
        rr(i) = r[s.rows[i]];
      const Eigen::VectorXd coef = s.projection * rr;
      for (std::size_t i = 0; i < s.rows.size(); ++i) {
        const double phi = a[s.rows[i]] * M_PI / 180.0;
        double fit = coef(0);
        for (int m = 1; 2 * m < coef.size() + 1; ++m)
          fit += coef(2 * m - 1) * std::cos(m * phi) + coef(2 * m) * std::sin(m * phi);
        r[s.rows[i]] -= fit;
      }
    }
    // Triples of exactly equal readings carry no noise information (a sensor that reads an
    // exact constant: the speed of a standing disc, no encoder pulses); left in, they would pull
    // the median towards 0 on a run with a long tail after standstill.
    std::vector<double> d;
    for (std::size_t k = 1; k + 1 < r.size(); ++k)
      if (std::isfinite(r[k - 1]) && std::isfinite(r[k]) && std::isfinite(r[k + 1]) &&
          !(y[k - 1] == y[k] && y[k] == y[k + 1]))
        d.push_back(std::abs(r[k + 1] - 2 * r[k] + r[k - 1]));
    double sigma = d.empty() ? NAN : 1.4826 * median(d) / std::sqrt(6.0);
    // A floor for channels without noise (exact synthetic data, quantised values): 1e-6 of the
    // channel's range, so that the weights stay finite.
    std::vector<double> v;
    for (const double yk : y)
      if (std::isfinite(yk))
        v.push_back(yk);
    const double range = v.empty() ? 1.0 : quantile(v, 0.995) - quantile(v, 0.005);
    if (!std::isfinite(sigma) || sigma < 1e-6 * std::max(range, 1e-12))
      sigma = 1e-6 * std::max(range, 1e-12);
    noise_[c.name] = sigma;
  }
  update_sigma();
}

void ResidualFeatures::update_sigma() {
  sigma_.resize(labels_.size());
  for (const auto& c : layout_) {
    std::size_t off = c.offset;
    for (const auto& s : c.segments) {
      sigma_.segment(off, s.unit_sigma.size()) = noise_[c.name] * s.unit_sigma;
      off += s.unit_sigma.size();
    }
  }
}

RunErrors compute_errors(const ResidualFeatures& features, const ChannelTable& sim) {
  RunErrors e;
  const MeasuredRun& run = features.run();
  const ChannelTable& ch = run.channels();
  const auto& t = ch.time_s();
  for (const auto& name : features.channels()) {
    const auto& y = ch.values(name);
    const auto& x = sim.values(name);
    ChannelError ce;
    ce.channel = name;
    std::vector<double> v;
    double s2 = 0;
    for (std::size_t k = 0; k < y.size(); ++k)
      if (std::isfinite(y[k])) {
        const double r = y[k] - x[k];
        s2 += r * r;
        ce.max_abs = std::max(ce.max_abs, std::abs(r));
        v.push_back(y[k]);
        ++ce.n_samples;
      }
    ce.rms = ce.n_samples ? std::sqrt(s2 / ce.n_samples) : NAN;
    ce.range = quantile(v, 0.995) - quantile(v, 0.005);
    ce.noise_std = features.noise_std().at(name);
    const double scale = ce.range > 0 ? ce.range : 1.0;
    ce.nrmse = ce.rms / scale;
    ce.excess_nrmse =
        std::sqrt(std::max(0.0, ce.rms * ce.rms - ce.noise_std * ce.noise_std)) / scale;
    e.channels.push_back(ce);
  }
  // BPV / BTV: the paper's per-revolution peak-to-peak (judder analysis), on both.
  std::vector<double> revs(t.size());
  const auto& a = run.disc_angle_deg();
  for (std::size_t k = 0; k < t.size(); ++k)
    revs[k] = (a[k] - a.front()) / 360.0;
  auto max_p2p = [&](const std::vector<double>& y) {
    return judder::analysis::max_peak_to_peak(judder::analysis::revolution_stats(t, revs, y));
  };
  if (sim.has("pressure_bar")) {
    e.max_bpv_measured_bar = max_p2p(ch.values("pressure_bar"));
    e.max_bpv_simulated_bar = max_p2p(sim.values("pressure_bar"));
    e.max_bpv_error_bar = std::abs(e.max_bpv_measured_bar - e.max_bpv_simulated_bar);
  }
  if (sim.has("torque_Nm")) {
    e.max_btv_measured_Nm = max_p2p(ch.values("torque_Nm"));
    e.max_btv_simulated_Nm = max_p2p(sim.values("torque_Nm"));
    e.max_btv_error_Nm = std::abs(e.max_btv_measured_Nm - e.max_btv_simulated_Nm);
  }
  double ts2 = 0, tmax = 0;
  std::size_t tn = 0;
  for (const auto& name : features.channels())
    if (name.rfind("temp_", 0) == 0) {
      const auto& y = ch.values(name);
      const auto& x = sim.values(name);
      for (std::size_t k = 0; k < y.size(); ++k)
        if (std::isfinite(y[k])) {
          ts2 += (y[k] - x[k]) * (y[k] - x[k]);
          tmax = std::max(tmax, std::abs(y[k] - x[k]));
          ++tn;
        }
    }
  if (tn) {
    e.temperature_rms_error_C = std::sqrt(ts2 / tn);
    e.temperature_max_error_C = tmax;
  }
  const Eigen::VectorXd z = features.weighted_residual(sim);
  e.weighted_rss = z.squaredNorm();
  e.feature_excess = z.size() ? std::sqrt(std::max(0.0, z.squaredNorm() / z.size() - 1.0)) : 0.0;
  return e;
}

} // namespace closeloop
