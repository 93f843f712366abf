#include "closeloop/residuals.h"

#include "common/errors.h"
#include "judder/analysis/revolution_stats.h"

#include <algorithm>
#include <cmath>

namespace closeloop {

namespace {
bool is_compared(const std::string& c) {
  return c == "pressure_bar" || c == "torque_Nm" || c == "caliper_accel_ms2" || c == "speed_rpm" ||
         is_displacement_channel(c) || is_temperature_channel(c);
}
bool trend_only(const std::string& c) {
  return c == "speed_rpm" || is_temperature_channel(c);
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
      // With measured kinematics the model's speed is the measured one: the speed balance
      // (added below) replaces the speed channel.
      if (is_compared(n) && !(options_.kinematics && n == "speed_rpm"))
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
  common::require(options_.validation_windows >= 2,
                  common::cat("residuals: ", options_.validation_windows,
                              " validation windows; at least 2 (fit and held-out)"));
  window_t0_ = t.front();
  window_dt_ = std::max(1e-12, (t.back() - t.front()) / options_.validation_windows);
  seg_of_row_.assign(n, -1);
  // Revolution segments tile the turning part of the record in equal angle spans of at least
  // one revolution (the angle turned while the disc is faster than min_speed_rpm, divided into
  // whole numbers of spans): the last, incomplete revolution before the slow end is covered by
  // a segment with its orders, instead of leaking its orders into time blocks' means.
  const double a0 = a.front();
  double a_turn = a0;
  {
    // The angle at which the disc last turns faster than min_speed_rpm (over 0.05 s).
    std::size_t j = 0;
    for (std::size_t k = 0; k < n; ++k) {
      while (j < k && t[k] - t[j] > 0.05)
        ++j;
      if (k > j && t[k] - t[j] > 0.02 &&
          60.0 * (a[k] - a[j]) / 360.0 / (t[k] - t[j]) >= options_.min_speed_rpm)
        a_turn = a[k];
    }
  }
  const long n_spans = static_cast<long>(std::floor((a_turn - a0) / 360.0));
  const double span = n_spans > 0 ? (a_turn - a0) / static_cast<double>(n_spans) : 360.0;
  std::map<long, std::vector<std::size_t>> revs;
  for (std::size_t k = 0; k < n; ++k) {
    const long r = static_cast<long>(std::floor((a[k] - a0) / span));
    if (r >= 0 && r < n_spans)
      revs[r].push_back(k);
  }
  std::vector<std::vector<std::size_t>> seg_rows;
  for (auto& [r, rows] : revs) {
    if (rows.size() < 4)
      continue;
    const double dt = t[rows.back()] - t[rows.front()];
    const double rpm = dt > 0 ? 60.0 * (a[rows.back()] - a[rows.front()]) / 360.0 / dt : 0.0;
    if (rpm <= 0)
      continue;
    for (const auto k : rows)
      seg_of_row_[k] = static_cast<int>(seg_rows.size());
    seg_time_.push_back(0.5 * (t[rows.front()] + t[rows.back()]));
    seg_speed_.push_back(rpm);
    seg_is_rev_.push_back(true);
    seg_rows.push_back(rows);
  }
  // Around standstill the residual is the stop's timing (known to the angle's resolution, a few
  // ms: at 800 N m a 10 ms error is 80 N m in a 0.1 s block), not a model property: those
  // samples are left out of the time blocks.
  const double t_stop = options_.kinematics ? options_.kinematics->stop_time_s() : NAN;
  std::map<long, std::vector<std::size_t>> blocks;
  for (std::size_t k = 0; k < n; ++k)
    if (seg_of_row_[k] < 0 && !(std::abs(t[k] - t_stop) < options_.stop_guard_s))
      blocks[static_cast<long>(std::floor(t[k] / options_.block_s))].push_back(k);
  for (auto& [b, rows] : blocks) {
    seg_time_.push_back(0.5 * (t[rows.front()] + t[rows.back()]));
    const double dt = t[rows.back()] - t[rows.front()];
    seg_speed_.push_back(dt > 0 ? 60.0 * (a[rows.back()] - a[rows.front()]) / 360.0 / dt : 0.0);
    seg_is_rev_.push_back(false);
    seg_rows.push_back(rows);
  }
  // Folds: the primary segments alternate in the order of time.
  {
    std::vector<std::size_t> order(seg_rows.size());
    for (std::size_t s = 0; s < order.size(); ++s)
      order[s] = s;
    std::sort(order.begin(), order.end(),
              [&](std::size_t x, std::size_t y) { return seg_time_[x] < seg_time_[y]; });
    fold_of_seg_.assign(seg_rows.size(), 0);
    for (std::size_t i = 0; i < order.size(); ++i)
      fold_of_seg_[order[i]] = static_cast<int>(i % 2);
    fold_of_row_.assign(n, -1);
    for (std::size_t s = 0; s < seg_rows.size(); ++s)
      for (const auto k : seg_rows[s])
        fold_of_row_[k] = fold_of_seg_[s];
  }
  // Per channel and segment: the valid rows, the basis and its least-squares projection.
  for (const auto& name : channels_) {
    const auto& y = ch.values(name);
    Channel c;
    c.name = name;
    c.data = name;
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
      seg.extra_sigma = Eigen::VectorXd::Zero(n_comp);
      seg.window = window_of(seg_time_[s]);
      seg.fold = fold_of_seg_[s];
      c.segments.push_back(std::move(seg));
    }
    if (!c.segments.empty())
      layout_.push_back(std::move(c));
  }
  add_speed_balance();
  channels_.clear();
  for (const auto& c : layout_)
    channels_.push_back(c.name);
  relabel();
  for (const auto& c : channels_)
    noise_[c] = 1.0;
  update_sigma();
}

int ResidualFeatures::window_of(double t) const {
  const int w = static_cast<int>(std::floor((t - window_t0_) / window_dt_));
  return std::clamp(w, 0, options_.validation_windows - 1);
}

int ResidualFeatures::sample_window(std::size_t row) const {
  const auto& t = run_->channels().time_s();
  return row < t.size() ? window_of(t[row]) : -1;
}

int ResidualFeatures::sample_fold(std::size_t row) const {
  return row < fold_of_row_.size() ? fold_of_row_[row] : -1;
}

std::string ResidualFeatures::data_column(const std::string& channel) const {
  for (const auto& c : layout_)
    if (c.name == channel)
      return c.data;
  return channel;
}

void ResidualFeatures::add_speed_balance() {
  // The speed balance I domega/dt = -M_b (paper Eq. 14): block means of the measured torque
  // against -I domega/dt of the measured kinematics. A block mean of the residual is the mean
  // torque the deceleration does not account for; its uncertainty is the torque noise's plus
  // I sigma(delta omega) / delta t of the kinematics' fit.
  //
  // While the disc turns, a block is a whole number of revolutions (at least
  // speed_balance_block_s long): the orders of the torque (BTV) average out of its mean, and the
  // speed wobble they cause has the same phase at both ends, so neither side sees the orders
  // whatever part of the wobble the kinematics' spline follows. The last knot interval before
  // standstill is left out (the spline cannot follow the corner of the speed at the stop);
  // after standstill, time blocks (the torque must read 0 there: a zero offset shows).
  const common::DiscKinematics* kin = options_.kinematics;
  const ChannelTable& ch = run_->channels();
  if (!kin || !ch.has("torque_Nm"))
    return;
  if (!options_.channels.empty() && std::find(options_.channels.begin(), options_.channels.end(),
                                              "speed_balance_Nm") == options_.channels.end())
    return;
  const auto& t = ch.time_s();
  const auto& a = run_->disc_angle_deg();
  const auto& y = ch.values("torque_Nm");
  const double h = options_.speed_balance_block_s;
  const double t_stop = std::min(kin->stop_time_s(), t.back());
  const double t_turn_end = t_stop - std::max(h, options_.speed_balance_block_s);
  std::vector<std::pair<double, double>> blocks;
  {
    // Revolution boundaries of the measured angle.
    std::vector<double> bounds = {t.front()};
    double next = a.front() + 360.0;
    for (std::size_t k = 1; k < t.size() && t[k] <= t_turn_end; ++k)
      while (a[k] >= next) {
        const double w = (next - a[k - 1]) / std::max(a[k] - a[k - 1], 1e-12);
        const double tb = t[k - 1] + w * (t[k] - t[k - 1]);
        if (tb - bounds.back() >= h)
          bounds.push_back(tb);
        next += 360.0;
      }
    for (std::size_t b = 0; b + 1 < bounds.size(); ++b)
      blocks.push_back({bounds[b], bounds[b + 1]});
  }
  for (double tb = t_stop + options_.stop_guard_s; tb + h <= t.back() + 1e-9; tb += h)
    blocks.push_back({tb, tb + h});
  Channel c;
  c.name = "speed_balance_Nm";
  c.data = "torque_Nm";
  const double radps_per_rpm = M_PI / 30.0;
  for (const auto& [tb, te] : blocks) {
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= tb && t[k] < te && std::isfinite(y[k]))
        rows.push_back(k);
    if (rows.size() < 4)
      continue;
    Segment seg;
    seg.index = seg_time_.size();
    seg_time_.push_back(0.5 * (tb + te));
    seg_speed_.push_back(kin->speed_rpm(seg_time_.back()));
    seg_is_rev_.push_back(false);
    seg.rows = rows;
    const double m = static_cast<double>(rows.size());
    seg.projection = Eigen::MatrixXd::Constant(1, rows.size(), 1.0 / m);
    seg.unit_sigma = Eigen::VectorXd::Constant(1, 1.0 / std::sqrt(m));
    const double dt = t[rows.back()] - t[rows.front()];
    const double s_dw =
        kin->speed_difference_sigma_rpm(t[rows.front()], t[rows.back()]) * radps_per_rpm;
    // The torque's orders (BTV of amplitude A_n at n x the rotation frequency f) make the disc
    // speed wobble by A_n / (I 2 pi n f), below the encoder's resolution in the angle; the
    // kinematics' spline follows part of it, so the speed change it gives over the block is
    // uncertain by about that much: I x wobble / dt in the block mean.
    double wobble2 = 0;
    {
      const int n_ord = 3;
      Eigen::MatrixXd B(rows.size(), 1 + 2 * n_ord);
      Eigen::VectorXd y(rows.size());
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const double phi = a[rows[i]] * M_PI / 180.0;
        B(static_cast<Eigen::Index>(i), 0) = 1.0;
        for (int q = 1; q <= n_ord; ++q) {
          B(static_cast<Eigen::Index>(i), 2 * q - 1) = std::cos(q * phi);
          B(static_cast<Eigen::Index>(i), 2 * q) = std::sin(q * phi);
        }
        y(static_cast<Eigen::Index>(i)) = ch.values("torque_Nm")[rows[i]];
      }
      const double turned = (a[rows.back()] - a[rows.front()]) / 360.0;
      if (turned >= 0.9 && dt > 0) {
        const Eigen::VectorXd c = B.colPivHouseholderQr().solve(y);
        const double f_rot = turned / dt; // revolutions per second
        for (int q = 1; q <= n_ord; ++q) {
          const double amp = std::hypot(c(2 * q - 1), c(2 * q));
          const double w = amp / (2 * M_PI * q * f_rot * dt);
          wobble2 += w * w;
        }
      }
    }
    const double kin_sigma = dt > 0 ? options_.inertia_kgm2 * s_dw / dt : 0.0;
    seg.extra_sigma = Eigen::VectorXd::Constant(1, std::sqrt(kin_sigma * kin_sigma + wobble2));
    seg.window = window_of(seg_time_.back());
    // The fold of the primary segment under the block's middle (else alternate).
    seg.fold = fold_of_row_[rows[rows.size() / 2]];
    if (seg.fold < 0)
      seg.fold = static_cast<int>(c.segments.size() % 2);
    c.segments.push_back(std::move(seg));
  }
  if (!c.segments.empty())
    layout_.push_back(std::move(c));
}

const std::vector<std::size_t>& ResidualFeatures::indices(Fold fold) const {
  return fold_indices_[static_cast<int>(fold)];
}

Eigen::VectorXd ResidualFeatures::select(const Eigen::VectorXd& v, Fold fold) const {
  if (fold == Fold::all)
    return v;
  const auto& idx = indices(fold);
  Eigen::VectorXd out(idx.size());
  for (std::size_t i = 0; i < idx.size(); ++i)
    out(i) = v(idx[i]);
  return out;
}

void ResidualFeatures::relabel() {
  labels_.clear();
  for (auto& f : fold_indices_)
    f.clear();
  for (std::size_t ci = 0; ci < layout_.size(); ++ci) {
    layout_[ci].offset = labels_.size();
    for (const auto& s : layout_[ci].segments)
      for (int m = 0; m < s.projection.rows(); ++m) {
        fold_indices_[0].push_back(labels_.size());
        fold_indices_[s.fold == 0 ? 1 : 2].push_back(labels_.size());
        labels_.push_back({ci, s.index, m, s.window, s.fold});
      }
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
    const auto& y = ch.values(c.data);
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
    const auto& y = ch.values(c.data);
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
  // The speed balance is measured by the torque transducer: its noise is the torque's (its own
  // residual carries the BTV, which the block means do not see but the differences would).
  if (noise_.count("speed_balance_Nm") && noise_.count("torque_Nm"))
    noise_["speed_balance_Nm"] = noise_["torque_Nm"];
  update_sigma();
}

void ResidualFeatures::update_sigma() {
  sigma_.resize(labels_.size());
  for (const auto& c : layout_) {
    std::size_t off = c.offset;
    for (const auto& s : c.segments) {
      const Eigen::VectorXd u = noise_[c.name] * s.unit_sigma;
      sigma_.segment(off, u.size()) =
          (u.array().square() + s.extra_sigma.array().square()).sqrt().matrix();
      off += u.size();
    }
  }
}

RunErrors compute_errors(const ResidualFeatures& features,
                         const ChannelTable& sim,
                         ResidualFeatures::Fold fold) {
  using Fold = ResidualFeatures::Fold;
  RunErrors e;
  const MeasuredRun& run = features.run();
  const ChannelTable& ch = run.channels();
  const auto& t = ch.time_s();
  auto in_fold = [&](std::size_t k) {
    if (fold == Fold::all)
      return true;
    const int f = features.sample_fold(k);
    return f >= 0 && (f == 0) == (fold == Fold::fit);
  };
  for (const auto& name : features.channels()) {
    const auto& y = ch.values(features.data_column(name));
    const auto& x = sim.values(name);
    ChannelError ce;
    ce.channel = name;
    std::vector<double> v;
    double s2 = 0;
    for (std::size_t k = 0; k < y.size(); ++k)
      if (std::isfinite(y[k]) && in_fold(k)) {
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
    auto stats = judder::analysis::revolution_stats(t, revs, y);
    if (fold != Fold::all) {
      std::vector<judder::analysis::RevolutionStat> kept;
      for (const auto& r : stats) {
        const auto it = std::lower_bound(t.begin(), t.end(), r.t_mid_s);
        const std::size_t k = std::min<std::size_t>(it - t.begin(), t.size() - 1);
        if (in_fold(k))
          kept.push_back(r);
      }
      stats = std::move(kept);
    }
    return judder::analysis::max_peak_to_peak(stats);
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
    if (is_temperature_channel(name)) {
      const auto& y = ch.values(name);
      const auto& x = sim.values(name);
      for (std::size_t k = 0; k < y.size(); ++k)
        if (std::isfinite(y[k]) && in_fold(k)) {
          ts2 += (y[k] - x[k]) * (y[k] - x[k]);
          tmax = std::max(tmax, std::abs(y[k] - x[k]));
          ++tn;
        }
    }
  if (tn) {
    e.temperature_rms_error_C = std::sqrt(ts2 / tn);
    e.temperature_max_error_C = tmax;
  }
  const Eigen::VectorXd z = features.select(features.weighted_residual(sim), fold);
  e.weighted_rss = z.squaredNorm();
  e.feature_excess = z.size() ? std::sqrt(std::max(0.0, z.squaredNorm() / z.size() - 1.0)) : 0.0;
  return e;
}

} // namespace closeloop
