#include "closeloop/rig_calibration.h"

#include "closeloop/scalar_effect.h"
#include "common/errors.h"
#include "judder/magic_formula_friction.h"

#include <cmath>

namespace closeloop {

namespace {
constexpr double deg = M_PI / 180.0;

void check_size(const std::string& name, const std::vector<double>& v, std::size_t n) {
  common::require(v.size() == n,
                  common::cat(name, ": ", v.size(), " parameters given, ", n, " expected"));
}
} // namespace

// ---- friction curve --------------------------------------------------------------------------

std::vector<EffectParameter> FrictionCurveCalibration::parameters() const {
  const char* src = "calibration of the rig's pad-disc pair (every rig has its own friction "
                    "curve: not an effect)";
  return {{"friction_level", "-", level_, 0.4, 2.5, 1.0, true, 0.4, 2.5, src},
          {"friction_asymptote_ratio", "-", ratio_, 0.5, 1.5, 1.0, true, 0.5, 1.5, src},
          {"friction_speed_scale_log10", "-", kappa_, -1.5, 1.5, 0.0, true, -1.5, 1.5, src},
          {"friction_curvature_shift", "-", de_, -3.0, 0.1, 0.0, true, -3.0, 0.1, src}};
}

void FrictionCurveCalibration::set_parameters(const std::vector<double>& v) {
  check_size(name(), v, 4);
  const auto p = parameters();
  for (std::size_t i = 0; i < 4; ++i)
    require_in_box(name(), p[i], v[i]);
  level_ = v[0], ratio_ = v[1], kappa_ = v[2], de_ = v[3];
}

void FrictionCurveCalibration::modify_model_inputs(judder::JudderRunParameters& params) const {
  if (!is_active())
    return;
  auto& f = params.friction;
  const double b_scale = std::pow(10.0, kappa_);
  for (std::size_t i = 0; i < f.pressures_bar.size(); ++i) {
    const double y = f.y_s[i], D = f.D[i];
    const double D2 = level_ * D, y2 = level_ * ratio_ * y;
    common::require(y2 < D2 && y2 > 0,
                    common::cat("friction_curve: asymptote ratio ", ratio_, " makes y_s = ", y2,
                                " exceed D = ", D2, " at ", f.pressures_bar[i], " bar"));
    // The slope at x = 0, B C D = tan(alpha), follows the level and the velocity scale and not
    // the asymptote ratio (which changes C and, through B = tan(alpha) / (C D), B with it).
    f.D[i] = D2;
    f.y_s[i] = y2;
    f.alpha_deg[i] = std::atan(level_ * b_scale * std::tan(f.alpha_deg[i] * deg)) / deg;
    f.E[i] = std::min(1.0, f.E[i] + de_);
  }
}

std::string
FrictionCurveCalibration::equivalent_velocity_reading(const judder::JudderRunParameters& b) const {
  using V = judder::MagicFormulaFriction::VelocityVariable;
  judder::MagicFormulaFriction::Options o = b.friction_options();
  const double r_e = o.effective_radius_m, r_t = o.rolling_radius_m;
  auto per_omega = [&](V v) {
    switch (v) {
    case V::sliding_speed_mps:
      return r_e;
    case V::angular_speed_radps:
      return 1.0;
    case V::vehicle_speed_mps:
      return r_t;
    case V::vehicle_speed_kmh:
      return 3.6 * r_t;
    }
    return 1.0;
  };
  const double here = per_omega(o.velocity) * std::pow(10.0, kappa_);
  std::string best;
  double best_err = 0.1;
  for (V v :
       {V::sliding_speed_mps, V::angular_speed_radps, V::vehicle_speed_mps, V::vehicle_speed_kmh}) {
    const double err = std::abs(here / per_omega(v) - 1.0);
    if (err < best_err)
      best_err = err, best = judder::MagicFormulaFriction::to_string(v);
  }
  return best;
}

// ---- caliper stiffness -----------------------------------------------------------------------

std::vector<EffectParameter> CaliperStiffnessCalibration::parameters() const {
  const char* src = "calibration of the rig's caliper: stiffness of the hydraulic column and of "
                    "the finger side known to +-20-50 % before a test";
  return {{"inner_path_stiffness_scale", "-", inner_, 0.4, 2.5, 1.0, true, 0.4, 2.5, src},
          {"outer_path_stiffness_scale", "-", outer_, 0.4, 2.5, 1.0, true, 0.4, 2.5, src}};
}

void CaliperStiffnessCalibration::set_parameters(const std::vector<double>& v) {
  check_size(name(), v, 2);
  const auto p = parameters();
  for (std::size_t i = 0; i < 2; ++i)
    require_in_box(name(), p[i], v[i]);
  inner_ = v[0], outer_ = v[1];
}

void CaliperStiffnessCalibration::modify_model_inputs(judder::JudderRunParameters& params) const {
  params.model.k_hc *= inner_;
  params.model.k_pc *= outer_;
}

// ---- angle offset -------------------------------------------------------------------------------

std::vector<EffectParameter> AngleOffsetCalibration::parameters() const {
  return {{"angle_offset", "deg", offset_deg_, -5.0, 5.0, 0.0, true, -5.0, 5.0,
           "calibration of the angle reference: the encoder's zero against dtv0.csv's and the "
           "half count a truncating encoder lags (each run's own reference)",
           true}};
}

void AngleOffsetCalibration::set_parameters(const std::vector<double>& v) {
  check_size(name(), v, 1);
  require_in_box(name(), parameters()[0], v[0]);
  offset_deg_ = v[0];
}

void AngleOffsetCalibration::modify_model_inputs(judder::JudderRunParameters& params) const {
  if (offset_deg_ == 0.0)
    return;
  if (params.kinematics)
    params.kinematics =
        std::make_shared<const common::DiscKinematics>(params.kinematics->shifted(offset_deg_));
  params.initial_angle_deg += offset_deg_;
}

// ---- friction level per line pressure ---------------------------------------------------------

FrictionPressureLevelCalibration::FrictionPressureLevelCalibration(double reference_bar,
                                                                   std::vector<double> others_bar)
    : reference_bar_(reference_bar)
    , pressures_bar_(std::move(others_bar))
    , levels_(pressures_bar_.size(), 1.0) {}

std::vector<EffectParameter> FrictionPressureLevelCalibration::parameters() const {
  std::vector<EffectParameter> out;
  for (const double p : pressures_bar_)
    out.push_back(
        {common::cat("friction_level_at_", p, "bar"), "-", 1.0, 0.6, 1.6, 1.0, true, 0.6, 1.6,
         common::cat(
             "calibration of the rig's friction against pressure: the level at ", p,
             " bar relative to ", reference_bar_,
             " bar (pad-disc pairs differ from Table 1's pressure dependence by 10-30 %)")});
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i].value = levels_[i];
  return out;
}

void FrictionPressureLevelCalibration::set_parameters(const std::vector<double>& v) {
  check_size(name(), v, levels_.size());
  const auto p = parameters();
  for (std::size_t i = 0; i < v.size(); ++i)
    require_in_box(name(), p[i], v[i]);
  levels_ = v;
}

void FrictionPressureLevelCalibration::modify_model_inputs(
    judder::JudderRunParameters& params) const {
  double level = 1.0;
  for (std::size_t i = 0; i < pressures_bar_.size(); ++i)
    if (std::abs(params.stop.line_pressure_bar - pressures_bar_[i]) <= 0.5)
      level = levels_[i];
  if (level == 1.0)
    return;
  auto& f = params.friction;
  for (std::size_t i = 0; i < f.pressures_bar.size(); ++i) {
    f.D[i] *= level;
    f.y_s[i] *= level;
    f.alpha_deg[i] = std::atan(level * std::tan(f.alpha_deg[i] * deg)) / deg;
  }
}

// ---- inertia -----------------------------------------------------------------------------------

std::vector<EffectParameter> InertiaCalibration::parameters() const {
  return {{"inertia_scale", "-", scale_, 0.5, 2.0, 1.0, true, 0.5, 2.0,
           "calibration of the rig's rotating inertia (run.json did not declare it)"}};
}

void InertiaCalibration::set_parameters(const std::vector<double>& v) {
  check_size(name(), v, 1);
  require_in_box(name(), parameters()[0], v[0]);
  scale_ = v[0];
}

void InertiaCalibration::modify_true_signals(ChannelTable& s, const TrueSignalContext&) const {
  if (scale_ == 1.0 || !s.has("speed_balance_Nm"))
    return;
  for (double& x : s.values("speed_balance_Nm"))
    x *= scale_;
}

} // namespace closeloop
