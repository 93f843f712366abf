#pragma once
// Residuals of a measured run against a simulation (issue 6, step 2), as a feature vector that
// the fit and the ranking work on, and the error metrics of the report.
//
// Every compared channel y is cut into segments: complete disc revolutions (from the run's
// unwrapped angle a(t); mean speed >= Options::min_speed_rpm) and, where the disc turns slower or
// stands (the tail), time blocks of Options::block_s. In a revolution the residual
// r = y_measured - y_simulated at the measured instants (NaN dropouts skipped) is projected by
// least squares on
//   r(t) ~ c_0 + sum_{n=1..3} [a_n cos(n a(t)) + b_n sin(n a(t))]
// (trend = per-revolution mean c_0, and the 1st/2nd/3rd-order Fourier coefficients in the disc
// angle: their sequence over the revolutions is the order envelope over time); in a block only
// c_0. Temperatures and the speed keep c_0 only (no order content is expected).
//
// The features are linear in the data: F(measured) - F(simulated) = F(r). Each is weighted by
// its standard error under white noise, sigma_c sqrt([(B^T B)^-1]_ii) with B the segment's basis
// and sigma_c the channel's noise level, estimated once from the data (noise_from()): the
// robust (median-based) standard deviation of the second difference of the residual,
// sigma = 1.4826 median|r_{k+1} - 2 r_k + r_{k-1}| / sqrt(6), which the smooth part of a
// residual hardly touches at the run's sample rate. The weights then stay fixed for every model
// compared, so residual sums of squares are comparable (the information criterion needs that).
//
// With measured kinematics (the close-loop's default) the speed channel is not compared (the
// model's speed is the measured one) and the speed balance takes its place: speed_balance_Nm,
// the measured torque against -I domega/dt of the measured kinematics, as block means over
// Options::speed_balance_block_s (revolutions are too short to resolve a change of speed); its
// weights add the kinematics' own uncertainty (the spline's covariance) to the torque noise.
//
// Validation: the segments (revolution spans, then time blocks) alternate between the fit set
// and the held-out set in the order of time (every channel of one segment in the same set; a
// speed-balance block goes with the segment under its middle), so that even a stop of four
// revolutions has two of them in each set. The record is also cut into
// Options::validation_windows equal time windows, the clusters of the cluster-robust
// covariance.
#include "closeloop/channel_table.h"
#include "closeloop/measured_run.h"
#include "common/disc_kinematics.h"

#include <Eigen/Dense>

#include <map>
#include <string>
#include <vector>

namespace closeloop {

class ResidualFeatures {
public:
  struct Options {
    int max_order = 3;                 ///< orders 1..max_order per revolution
    double min_speed_rpm = 20;         ///< [rpm] slower revolutions become time blocks
    double block_s = 0.1;              ///< [s] time blocks outside revolutions
    std::vector<std::string> channels; ///< empty: every comparable channel of the run
    /// The measured kinematics driving the model (null: free speed decay, speed compared).
    const common::DiscKinematics* kinematics = nullptr;
    double inertia_kgm2 = 34.0;         ///< [kg m^2] of the speed balance
    double speed_balance_block_s = 0.2; ///< [s] blocks of the speed balance
    int validation_windows = 16;        ///< time windows (fit / held-out alternate)
    /// [s] with kinematics: samples this close to standstill are not compared (the stop's
    /// timing, not the model, would dominate their residual)
    double stop_guard_s = 0.05;
  };

  /// Which features a quantity is computed on.
  enum class Fold { all, fit, held_out };

  /// One feature: channel index, segment index, component (0 trend, 2n-1 cos n, 2n sin n), its
  /// time window (the robust covariance's cluster) and its fold (0 fit, 1 held-out).
  struct Label {
    std::size_t channel;
    std::size_t segment;
    int component;
    int window = 0;
    int fold = 0;
  };

  /// The layout of a run (channels present, segments, projections). Channels compared:
  /// pressure_bar, torque_Nm, caliper_accel_ms2, speed_rpm, disp_* (displacement sensors),
  /// temp_* (thermocouples) that the run has with enough valid samples.
  ResidualFeatures(const MeasuredRun& run, Options options);

  /// Removes channels the simulation does not provide (e.g. temperatures without a thermal
  /// model); returns the names removed.
  std::vector<std::string> restrict_to(const ChannelTable& simulated);

  /// Features in a fold (indices into the feature vector), and the selection of a vector.
  const std::vector<std::size_t>& indices(Fold fold) const;
  Eigen::VectorXd select(const Eigen::VectorXd& v, Fold fold) const;
  /// Validation window of a sample of the run (-1 outside).
  int sample_window(std::size_t row) const;
  /// Fold of a sample of the run: 0 fit, 1 held-out (the fold of its segment; -1: in none).
  int sample_fold(std::size_t row) const;
  /// The column of the run that a compared channel is measured in (speed_balance_Nm: torque_Nm).
  std::string data_column(const std::string& channel) const;

  const std::vector<std::string>& channels() const { return channels_; }
  std::size_t n_features() const { return labels_.size(); }
  const std::vector<Label>& labels() const { return labels_; }
  /// Segment mid-times [s] and mean speeds [rpm] (per segment index, shared by all channels).
  const std::vector<double>& segment_time_s() const { return seg_time_; }
  const std::vector<double>& segment_speed_rpm() const { return seg_speed_; }
  bool segment_is_revolution(std::size_t s) const { return seg_is_rev_[s]; }

  /// F(measured - simulated), unweighted (unit of each channel). simulated must hold every
  /// channel in channels() at the run's instants.
  Eigen::VectorXd residual(const ChannelTable& simulated) const;
  /// The weighted residual W F(r) (noise units; white noise gives unit variance per entry).
  Eigen::VectorXd weighted_residual(const ChannelTable& simulated) const;

  /// Sets the channels' noise levels from the residual against `simulated` (see header).
  void noise_from(const ChannelTable& simulated);
  const std::map<std::string, double>& noise_std() const { return noise_; }
  /// Standard error of each feature [unit of its channel].
  const Eigen::VectorXd& feature_sigma() const { return sigma_; }

  const MeasuredRun& run() const { return *run_; }

private:
  struct Segment {
    std::size_t index;             // into seg_time_
    std::vector<std::size_t> rows; // samples of the run
    Eigen::MatrixXd projection;    // (n_comp x rows)
    Eigen::VectorXd unit_sigma;    // sqrt(diag (B^T B)^-1)
    Eigen::VectorXd extra_sigma;   // independent of the channel noise (kinematics) [unit]
    int window = 0, fold = 0;
  };
  struct Channel {
    std::string name, data; // simulated column, run column
    std::vector<Segment> segments;
    std::size_t offset = 0; // first feature
  };
  void relabel();
  void update_sigma();
  void add_speed_balance();
  int window_of(double t) const;

  const MeasuredRun* run_;
  Options options_;
  std::vector<std::string> channels_;
  std::vector<Channel> layout_;
  std::vector<Label> labels_;
  std::vector<double> seg_time_, seg_speed_;
  std::vector<bool> seg_is_rev_;
  std::vector<int> seg_of_row_;                // revolution segment of each run row, -1 if none
  std::vector<int> fold_of_seg_, fold_of_row_; // primary segments' folds; rows' (-1: none)
  std::map<std::string, double> noise_;
  Eigen::VectorXd sigma_;
  double window_t0_ = 0, window_dt_ = 1;
  std::vector<std::size_t> fold_indices_[3];
};

/// Error metrics of one simulation against the run (the report's error table).
struct ChannelError {
  std::string channel;
  std::size_t n_samples = 0;
  double rms = 0;          ///< RMS of measured - simulated [unit]
  double range = 0;        ///< measured range (0.5 %..99.5 % quantiles) [unit]
  double nrmse = 0;        ///< rms / range
  double noise_std = 0;    ///< the channel's estimated noise [unit]
  double excess_nrmse = 0; ///< sqrt(max(0, rms^2 - noise^2)) / range: the model's part
  double max_abs = 0;      ///< largest |measured - simulated| [unit]
};

struct RunErrors {
  std::vector<ChannelError> channels;
  /// Paper measure: max over complete revolutions of the per-revolution peak-to-peak
  /// (judder::analysis::revolution_stats), measured and simulated, and |difference|.
  double max_bpv_measured_bar = NAN, max_bpv_simulated_bar = NAN, max_bpv_error_bar = NAN;
  double max_btv_measured_Nm = NAN, max_btv_simulated_Nm = NAN, max_btv_error_Nm = NAN;
  double temperature_rms_error_C = NAN, temperature_max_error_C = NAN;
  /// sqrt(max(0, mean(z^2) - 1)) of the weighted feature residual z: the model error in noise
  /// units (0 when the residual is noise alone).
  double feature_excess = 0;
  double weighted_rss = 0;
};

/// The errors on the samples (and features) of one fold: all, the fit windows or the held-out
/// windows (max BPV / BTV over the revolutions whose middle lies in the fold's windows).
RunErrors compute_errors(const ResidualFeatures& features,
                         const ChannelTable& simulated,
                         ResidualFeatures::Fold fold = ResidualFeatures::Fold::all);

} // namespace closeloop
