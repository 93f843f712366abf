// The thermal effects (b)-(f) of issue 6: each hook changes exactly what it should, is the
// identity at the neutral value, refuses values outside its prior, and has a signature on the
// temperature channel that differs from the others' (identifiability, docs/closeloop.md).
#include "closeloop/convection_error.h"
#include "closeloop/disc_radiation.h"
#include "closeloop/friction_fade.h"
#include "closeloop/heat_share_error.h"
#include "closeloop/temperature_dependent_properties.h"
#include "closeloop/thermal_surrogate.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace closeloop;

namespace {

constexpr double pi = 3.14159265358979323846;

// Every field of the surrogate's parameters an effect may touch, as a vector (the others are
// geometry and discretisation, which no effect touches: compared in the same list).
std::vector<double> fields(const ThermalSurrogateParameters& p) {
  return {p.plate_thickness_m,
          p.vane_height_m,
          double(p.n_vanes),
          p.vane_area_fraction,
          p.band_inner_radius_m,
          p.band_outer_radius_m,
          p.reference_radius_m,
          p.thermocouple_depth_m,
          p.disc.conductivity,
          p.disc.specific_heat,
          p.disc.density,
          p.heat_share_scale,
          p.convection_scale,
          p.emissivity,
          p.conductivity_slope_per_K,
          p.specific_heat_slope_per_K,
          p.ambient_temperature_C,
          p.initial_temperature_C,
          p.convection.multiplier,
          double(p.n_plate_cells),
          p.max_time_step_s};
}
enum Field { heat_share = 11, convection = 12, emissivity = 13, k_slope = 14, c_slope = 15 };

// Applies the thermal hook and returns the indices of the fields that changed.
std::vector<std::size_t> changed_fields(const Effect& e) {
  ThermalSurrogateParameters p;
  const auto before = fields(p);
  if (e.stage() == EffectStage::thermal_inputs)
    static_cast<const ThermalInputEffect&>(e).modify_thermal_inputs(p);
  const auto after = fields(p);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < before.size(); ++i)
    if (before[i] != after[i])
      out.push_back(i);
  return out;
}

// A thermal effect acts on the surrogate's inputs only: its stage, which decides that it never
// reruns the judder (the forward model reuses the cached judder pass).
void expect_no_judder_change(const Effect& e) {
  EXPECT_EQ(e.stage(), EffectStage::thermal_inputs);
  EXPECT_FALSE(e.needs_judder_pass());
}

struct Stop {
  std::vector<double> t, rpm, torque;
};
// A 600 rpm stop in 3 s at 600 N m, then 3 s of cooling at standstill (sampled at 200 Hz).
Stop short_stop() {
  Stop s;
  for (int k = 0; k <= 1200; ++k) {
    const double t = k / 200.0;
    s.t.push_back(t);
    s.rpm.push_back(std::max(0.0, 600.0 * (1 - t / 3.0)));
    s.torque.push_back(t < 3.0 ? 600.0 : 0.0);
  }
  return s;
}

std::vector<double> face_temperature(const std::shared_ptr<ThermalInputEffect>& e) {
  ThermalSurrogateParameters p;
  if (e)
    e->modify_thermal_inputs(p);
  const Stop s = short_stop();
  return ThermalSurrogate(p).run(s.t, s.rpm, s.torque, {}).face_temperature_C;
}

} // namespace

TEST(EffectThermalHooks, DiscRadiationSetsOnlyTheEmissivity) {
  const DiscRadiation e(0.5);
  EXPECT_EQ(changed_fields(e), std::vector<std::size_t>{emissivity});
  ThermalSurrogateParameters p;
  e.modify_thermal_inputs(p);
  EXPECT_EQ(p.emissivity, 0.5);
  expect_no_judder_change(e);
  EXPECT_TRUE(changed_fields(DiscRadiation(0.0)).empty());
  EXPECT_FALSE(DiscRadiation(0.0).is_active());
}

TEST(EffectThermalHooks, ConvectionErrorScalesOnlyTheConvection) {
  const ConvectionError e(1.7);
  EXPECT_EQ(changed_fields(e), std::vector<std::size_t>{convection});
  ThermalSurrogateParameters p;
  e.modify_thermal_inputs(p);
  EXPECT_EQ(p.convection_scale, 1.7);
  expect_no_judder_change(e);
  EXPECT_TRUE(changed_fields(ConvectionError(1.0)).empty());
}

TEST(EffectThermalHooks, HeatShareErrorScalesOnlyTheHeatShareAndKeepsItBelowOne) {
  const HeatShareError e(0.9);
  EXPECT_EQ(changed_fields(e), std::vector<std::size_t>{heat_share});
  expect_no_judder_change(e);
  EXPECT_TRUE(changed_fields(HeatShareError(1.0)).empty());
  // The prior's upper bound is the scale at which eta reaches 1 (Table 2: eta = 0.8364).
  const double top = HeatShareError::max_scale();
  EXPECT_NEAR(top, 1.0 / 0.8364, 1e-3);
  ThermalSurrogateParameters p;
  HeatShareError(top).modify_thermal_inputs(p);
  EXPECT_NEAR(ThermalSurrogate(p).disc_share(), 1.0, 1e-12);
  try {
    HeatShareError(1.2);
    FAIL();
  } catch (const common::InputError& x) {
    EXPECT_NE(std::string(x.what()).find("heat_share_scale = 1.2"), std::string::npos);
  }
}

TEST(EffectThermalHooks, TemperatureDependentPropertiesSetOnlyTheTwoSlopes) {
  const TemperatureDependentProperties e(-4e-4, 5e-4);
  EXPECT_EQ(changed_fields(e), (std::vector<std::size_t>{k_slope, c_slope}));
  expect_no_judder_change(e);
  EXPECT_TRUE(changed_fields(TemperatureDependentProperties(0, 0)).empty());
  EXPECT_THROW(TemperatureDependentProperties(-2e-3, 0), common::InputError);
  EXPECT_THROW(TemperatureDependentProperties(0, 2e-3), common::InputError);
}

TEST(EffectThermalHooks, FrictionFadeScalesMuWithTheFaceTemperatureRiseOnly) {
  const FrictionFade e(1e-3);
  EXPECT_TRUE(changed_fields(e).empty()); // no thermal input changes
  EXPECT_EQ(e.stage(), EffectStage::temperature_feedback);
  EXPECT_TRUE(e.needs_judder_pass());
  EXPECT_TRUE(e.is_active());
  judder::JudderRunParameters j;
  j.stop.initial_temperature_C = 50;
  const judder::JudderRunParameters j0 = j;
  std::vector<double> t, temp;
  for (int k = 0; k <= 5000; ++k)
    t.push_back(k * 1e-3 * 0.5), temp.push_back(50 + 40 * t.back());
  e.modify_model_inputs_with_temperature(j, t, temp);
  ASSERT_EQ(j.friction_scale.size(), j.friction_scale_time_s.size());
  ASSERT_GE(j.friction_scale.size(), 2u);
  for (std::size_t k = 0; k < j.friction_scale.size(); ++k) {
    const double tk = j.friction_scale_time_s[k];
    EXPECT_NEAR(j.friction_scale[k], 1 - 1e-3 * 40 * tk, 1e-12);
  }
  EXPECT_EQ(j.friction_scale_time_s.back(), t.back()); // the end is kept
  EXPECT_TRUE(j.stop == j0.stop);
  // Neutral: no temperature needed, no history set.
  const FrictionFade off(0.0);
  EXPECT_FALSE(off.is_active()); // the forward model runs no second pass for it
  judder::JudderRunParameters j2;
  off.modify_model_inputs_with_temperature(j2, t, temp);
  EXPECT_TRUE(j2.friction_scale.empty());
  EXPECT_THROW(FrictionFade(2.5e-3), common::InputError);
  EXPECT_THROW(FrictionFade(-1.5e-3), common::InputError); // below the search box
}

TEST(EffectThermalHooks, EachThermalEffectLowersOrRaisesTheTemperatureTheWayItsPhysicsSays) {
  const auto base = face_temperature(nullptr);
  const auto rad = face_temperature(std::make_shared<DiscRadiation>(0.8));
  const auto conv = face_temperature(std::make_shared<ConvectionError>(2.0));
  const auto eta = face_temperature(std::make_shared<HeatShareError>(0.9));
  const auto prop = face_temperature(std::make_shared<TemperatureDependentProperties>(-5e-4, 5e-4));
  const std::size_t peak =
      std::max_element(base.begin(), base.end()) - base.begin(); // mid/late stop
  EXPECT_LT(rad[peak], base[peak]);
  EXPECT_LT(conv[peak], base[peak]);
  // The heat share scales the rise from the start: at t = 0.1 s, rise ratio 0.9 (convection is
  // negligible that early: within 1 %).
  EXPECT_NEAR((eta[20] - 50) / (base[20] - 50), 0.9, 0.01);
  // The properties act only once the temperature has moved: at 0.1 s (rise ~15 K) the slopes
  // change the effusivity by < 1 %.
  EXPECT_NEAR(prop[20], base[20], 0.01 * (base[20] - 50));
}

TEST(EffectThermalHooks, RadiationAndConvectionErrorsHaveDifferentSignatures) {
  // The shape of the change each effect makes to the face temperature over the stop and the
  // cooling after it, normalised: radiation ~ T^4 (speed-independent), convection ~ h(omega)
  // (T - T_amb). Cosine similarity of the two change curves, and of each with the heat-share
  // change, must stay clearly below 1 for the loop to tell them apart.
  const auto base = face_temperature(nullptr);
  auto change = [&](const std::shared_ptr<ThermalInputEffect>& e) {
    const auto t = face_temperature(e);
    std::vector<double> d(t.size());
    for (std::size_t k = 0; k < t.size(); ++k)
      d[k] = t[k] - base[k];
    return d;
  };
  auto cosine = [](const std::vector<double>& a, const std::vector<double>& b) {
    double ab = 0, aa = 0, bb = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
      ab += a[k] * b[k], aa += a[k] * a[k], bb += b[k] * b[k];
    return ab / std::sqrt(aa * bb);
  };
  const auto rad = change(std::make_shared<DiscRadiation>(0.8));
  const auto conv = change(std::make_shared<ConvectionError>(2.0));
  const auto eta = change(std::make_shared<HeatShareError>(0.9));
  const double c_rd = cosine(rad, conv), c_re = cosine(rad, eta), c_de = cosine(conv, eta);
  RecordProperty("cos_radiation_convection", std::to_string(c_rd));
  RecordProperty("cos_radiation_heatshare", std::to_string(c_re));
  RecordProperty("cos_convection_heatshare", std::to_string(c_de));
  std::cout << "cosines: radiation-convection " << c_rd << ", radiation-heat share " << c_re
            << ", convection-heat share " << c_de << "\n";
  EXPECT_LT(c_rd, 0.999);
  EXPECT_LT(c_re, 0.999);
  EXPECT_LT(c_de, 0.999);
}
