#pragma once
// The calibration of the close-loop's baseline: the quantities every rig has its own value of,
// which are therefore not "missing effects" (docs/closeloop.md, "Calibrated baseline"):
//
//   FrictionCurveCalibration   the disc-pad friction curve mu(v, p): the paper's magic formula
//                              (Eq. 15, Table 1) with its level, its asymptote-to-peak ratio, its
//                              velocity scale (the reading of x: m/s at R_e, rad/s, vehicle
//                              speed, ... are all a scale of B) and its curvature E corrected;
//                              Table 1's pressure dependence is kept (campaigns at several
//                              pressures share the four corrections);
//   CaliperStiffnessCalibration the stiffness of the inner (piston-caliper, k_hc) and outer
//                              (pad-finger, k_pc) load paths, which set how much pressure and
//                              torque a micrometre of DTV makes (the disc-pad contact and the
//                              pad-piston stiffness act in series with them and are absorbed);
//   FrictionPressureLevelCalibration  (campaigns at several line pressures) the friction level at
//                              each further pressure relative to the first run's: a rig's
//                              mu(p) is its own, not Table 1's;
//   InertiaCalibration         the rotating inertia of the speed balance I domega/dt = -M_b
//                              (only when run.json does not declare it).
//
// They are effects (the same hooks, the same caching) that the close-loop always fits before it
// searches the library; their parameters are shared by all runs of a campaign.
#include "closeloop/effect.h"

#include <memory>

namespace closeloop {

class FrictionCurveCalibration : public JudderInputEffect {
public:
  /// Neutral: the baseline's table unchanged.
  FrictionCurveCalibration() = default;

  std::string name() const override { return "friction_curve"; }
  std::vector<EffectParameter> parameters() const override;
  void set_parameters(const std::vector<double>& values) override;
  std::vector<std::string> affected_channels() const override {
    return {"torque_Nm", "speed_balance_Nm", "temp_inner_C", "temp_outer_C"};
  }
  std::shared_ptr<Effect> clone() const override {
    return std::make_shared<FrictionCurveCalibration>(*this);
  }
  /// Applies the corrections to params.friction (every table pressure):
  ///   D' = l D,  y_s' = l r y_s,  tan(alpha') = l 10^kappa tan(alpha),  E' = E + dE,
  /// so that the slope at x = 0 (B C D = tan alpha) follows the level and the velocity scale:
  /// l scales mu at every speed (exactly at the table's pressures), kappa stretches the curve
  /// along x (B' = 10^kappa B at r = 1), r moves the asymptote relative to the peak at a kept
  /// slope, and dE changes the curvature. InputError if a corrected factor
  /// leaves the friction law's valid range (naming it).
  void modify_model_inputs(judder::JudderRunParameters& params) const override;

  /// The velocity variable whose reading this scale corresponds to, if 10^kappa is within 10 %
  /// of a named conversion relative to `baseline` (e.g. "angular speed rad/s"); else empty.
  std::string equivalent_velocity_reading(const judder::JudderRunParameters& baseline) const;

  double level() const { return level_; }
  double ratio() const { return ratio_; }
  double log10_speed_scale() const { return kappa_; }
  double curvature_shift() const { return de_; }

private:
  double level_ = 1.0, ratio_ = 1.0, kappa_ = 0.0, de_ = 0.0;
};

class CaliperStiffnessCalibration : public JudderInputEffect {
public:
  CaliperStiffnessCalibration() = default;

  std::string name() const override { return "caliper_stiffness"; }
  std::vector<EffectParameter> parameters() const override;
  void set_parameters(const std::vector<double>& values) override;
  std::vector<std::string> affected_channels() const override {
    return {"pressure_bar", "torque_Nm", "caliper_accel_ms2"};
  }
  std::shared_ptr<Effect> clone() const override {
    return std::make_shared<CaliperStiffnessCalibration>(*this);
  }
  /// k_hc <- s_in k_hc, k_pc <- s_out k_pc.
  void modify_model_inputs(judder::JudderRunParameters& params) const override;

private:
  double inner_ = 1.0, outer_ = 1.0;
};

/// The zero of the run's disc angle relative to dtv0.csv's: the encoder's (or the trigger's)
/// mounting, and the half count by which an encoder that truncates lags the true angle. It moves
/// the excitation's phase against the data; a few tenths of a degree already show in the
/// displacement sensors' and the pressure's 2nd order.
class AngleOffsetCalibration : public JudderInputEffect {
public:
  AngleOffsetCalibration() = default;
  std::string name() const override { return "angle_offset"; }
  std::vector<EffectParameter> parameters() const override;
  void set_parameters(const std::vector<double>& values) override;
  std::vector<std::string> affected_channels() const override {
    return {"pressure_bar", "torque_Nm", "disp_*"};
  }
  std::shared_ptr<Effect> clone() const override {
    return std::make_shared<AngleOffsetCalibration>(*this);
  }
  /// The prescribed kinematics and the initial angle moved by the offset.
  void modify_model_inputs(judder::JudderRunParameters& params) const override;

private:
  double offset_deg_ = 0.0;
};

/// The friction level at each line pressure of a campaign relative to the level at the first
/// run's pressure (which FrictionCurveCalibration sets): one shared parameter per further
/// distinct pressure, applied in the runs at that pressure (runs at one pressure share it, so
/// that a fade or a T-M growth stays separable between them). Added only to campaigns with more
/// than one line pressure (a single pressure gives it nothing to see).
class FrictionPressureLevelCalibration : public JudderInputEffect {
public:
  /// reference_bar: the first run's pressure; others_bar: the other distinct pressures.
  FrictionPressureLevelCalibration(double reference_bar, std::vector<double> others_bar);

  std::string name() const override { return "friction_pressure_level"; }
  std::vector<EffectParameter> parameters() const override;
  void set_parameters(const std::vector<double>& values) override;
  std::vector<std::string> affected_channels() const override {
    return {"torque_Nm", "speed_balance_Nm", "temp_inner_C", "temp_outer_C"};
  }
  std::shared_ptr<Effect> clone() const override {
    return std::make_shared<FrictionPressureLevelCalibration>(*this);
  }
  /// mu scaled by the level of the run's pressure (the one of others_bar within 0.5 bar of the
  /// run's line pressure; 1 at the reference): D, y_s and tan(alpha) of every table pressure.
  void modify_model_inputs(judder::JudderRunParameters& params) const override;

private:
  double reference_bar_;
  std::vector<double> pressures_bar_, levels_;
};

class InertiaCalibration : public TrueSignalEffect {
public:
  /// reference_kgm2: the inertia the forward model's speed balance uses (run.json or the
  /// project's default), which this scale multiplies.
  explicit InertiaCalibration(double reference_kgm2 = 34.0)
      : reference_(reference_kgm2) {}

  std::string name() const override { return "rotating_inertia"; }
  std::vector<EffectParameter> parameters() const override;
  void set_parameters(const std::vector<double>& values) override;
  std::vector<std::string> affected_channels() const override { return {"speed_balance_Nm"}; }
  std::shared_ptr<Effect> clone() const override {
    return std::make_shared<InertiaCalibration>(*this);
  }
  /// speed_balance_Nm (= -I_ref omega') scaled by the inertia scale.
  void modify_true_signals(ChannelTable& signals, const TrueSignalContext& context) const override;
  double inertia_kgm2() const { return scale_ * reference_; }

private:
  double reference_ = 34.0, scale_ = 1.0;
};

} // namespace closeloop
