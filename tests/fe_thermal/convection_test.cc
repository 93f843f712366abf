// Convection: Limpert's rotating-face and vent-channel correlations against values computed by
// hand from the cited formulas (air at 100 °C: mu = 2.17331e-5 Pa s, k = 0.0316956 W/mK,
// rho = 0.945966 kg/m^3, Pr = 0.690481), the boundary-id mapping, multiplier, floor, film
// temperature and bad input.
#include "fe_thermal/convection_model.h"

#include "common/errors.h"
#include "common/mesh_ids.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fe_thermal;

namespace {
constexpr double pi = 3.14159265358979323846;
double rpm(double n) {
  return n * pi / 30.0;
}

ConvectionModel fixed_air_model(double multiplier = 1.0) {
  ConvectionModel::Options o;
  o.air_temperature = ConvectionModel::AirTemperature::fixed;
  o.fixed_air_temperature_C = 100.0;
  o.multiplier = multiplier;
  return ConvectionModel(o);
}
} // namespace

TEST(AirProperties, SutherlandValuesAt100CMatchHandValues) {
  const AirProperties a = AirProperties::at(100.0);
  EXPECT_NEAR(a.dynamic_viscosity, 2.17331e-5, 1e-9);
  EXPECT_NEAR(a.conductivity, 0.0316956, 1e-7);
  EXPECT_NEAR(a.density, 0.945966, 1e-6);
  EXPECT_NEAR(a.prandtl(), 0.690481, 1e-6);
  // Handbook air at 300 K: mu 1.846e-5, k 0.0263 (Incropera Table A.4), within 1 %.
  const AirProperties b = AirProperties::at(26.85);
  EXPECT_NEAR(b.dynamic_viscosity, 1.846e-5, 0.01 * 1.846e-5);
  EXPECT_NEAR(b.conductivity, 0.0263, 0.01 * 0.0263);
}

TEST(ConvectionModel, FrictionFaceAt1200RpmIsLimpertLaminar) {
  const ConvectionModel c = fixed_air_model();
  // Re = 0.5 * 125.66 * 0.256^2 / 2.29745e-5 = 1.79231e5 < 2.4e5: h = 0.70 k/D Re^0.55.
  EXPECT_NEAR(c.coefficient(rpm(1200), mesh_ids::inboard_friction_face, 0.0), 67.1792, 1e-3);
  EXPECT_NEAR(c.coefficient(rpm(300), mesh_ids::outboard_friction_face, 0.0), 31.3402, 1e-3);
}

TEST(ConvectionModel, FrictionFaceAt3000RpmIsLimpertTurbulent) {
  const ConvectionModel c = fixed_air_model();
  // Re = 4.48079e5 >= 2.4e5: h = 0.04 k/D Re^0.8.
  EXPECT_NEAR(c.coefficient(rpm(3000), mesh_ids::inboard_friction_face, 0.0), 164.400, 1e-2);
}

TEST(ConvectionModel, VentChannelsUseLimpertsDuctCorrelation) {
  const ConvectionModel c = fixed_air_model();
  // V_in = 0.0158 * 1200 * sqrt(0.256^2 - 0.15^2), V = V_in (1 + D_i/D_o)/2 = 3.11896 m/s,
  // Re = 1452.6 (laminar): h = 1.86 (Re Pr)^(1/3) (d_h/l)^(1/3) k/d_h, l = 53 mm.
  EXPECT_NEAR(c.vent_mean_velocity(rpm(1200)), 3.11896, 1e-5);
  EXPECT_NEAR(c.coefficient(rpm(1200), mesh_ids::vent_channel_walls, 0.0), 32.3542, 1e-3);
  EXPECT_NEAR(c.coefficient(rpm(300), mesh_ids::vent_channel_walls, 0.0), 20.3819, 1e-3);
}

TEST(ConvectionModel, EveryAirExposedBoundaryHasACoefficientAndTheMountingFaceIsAdiabatic) {
  const ConvectionModel c = fixed_air_model();
  for (const auto& b : mesh_ids::boundaries) {
    const double h = c.coefficient(rpm(1200), b.id, 150.0);
    if (b.id == mesh_ids::mounting_face)
      EXPECT_EQ(h, 0.0) << b.name;
    else
      EXPECT_GT(h, 10.0) << b.name;
  }
}

TEST(ConvectionModel, MultiplierScalesEveryCoefficient) {
  const ConvectionModel c1 = fixed_air_model(1.0), c2 = fixed_air_model(1.7);
  for (const auto id : {mesh_ids::inboard_friction_face, mesh_ids::vent_channel_walls,
                        mesh_ids::outer_rim, mesh_ids::hat_neck_surfaces})
    EXPECT_NEAR(c2.coefficient(rpm(900), id, 0.0), 1.7 * c1.coefficient(rpm(900), id, 0.0), 1e-12);
}

TEST(ConvectionModel, StandstillFallsBackToTheNaturalConvectionFloor) {
  const ConvectionModel c = fixed_air_model();
  EXPECT_DOUBLE_EQ(c.coefficient(0.0, mesh_ids::inboard_friction_face, 100.0), 5.0);
  EXPECT_DOUBLE_EQ(c.coefficient(0.0, mesh_ids::vent_channel_walls, 100.0), 5.0);
}

TEST(ConvectionModel, CoefficientGrowsMonotonicallyWithSpeedWithinEachRegime) {
  const ConvectionModel c = fixed_air_model();
  double last = 0.0;
  for (double n = 100; n <= 2000; n += 100) {
    const double h = c.coefficient(rpm(n), mesh_ids::inboard_friction_face, 0.0);
    EXPECT_GT(h, last);
    last = h;
  }
}

TEST(ConvectionModel, FilmTemperatureAirLowersTheCoefficientOfAHotterSurface) {
  ConvectionModel::Options o;
  o.ambient_temperature_C = 25.0;
  const ConvectionModel c(o);
  const double cold = c.coefficient(rpm(1200), mesh_ids::inboard_friction_face, 25.0);
  const double hot = c.coefficient(rpm(1200), mesh_ids::inboard_friction_face, 175.0);
  // Film at 100 °C: identical to fixed air at 100 °C.
  EXPECT_NEAR(hot, 67.1792, 1e-3);
  EXPECT_GT(cold, hot); // nu grows faster than k with temperature
}

TEST(ConvectionModel, UnknownBoundaryIdIsRejectedNamingTheId) {
  const ConvectionModel c = fixed_air_model();
  try {
    c.coefficient(rpm(1200), 42, 100.0);
    FAIL() << "expected InputError";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("boundary id 42"), std::string::npos) << e.what();
  }
}

TEST(ConvectionModel, VentDiametersInTheWrongOrderAreRejected) {
  common::ParameterHandler prm;
  ConvectionModel::declare_parameters(prm);
  prm.enter_subsection("Convection");
  prm.set("Vent inner diameter", "300");
  prm.leave_subsection();
  try {
    ConvectionModel::from_parameters(prm);
    FAIL() << "expected InputError";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vent inner diameter 300"), std::string::npos) << e.what();
  }
}

// A surface far beyond what a brake survives (a stop of 1e5 bar, in the probe): the message says
// that the disc is too hot and what to check, not only "air properties requested at ... °C".
TEST(ConvectionModel, ASurfaceBeyondTheCorrelationsNamesTheDiscTemperatureAndTheStopsEnergy) {
  ConvectionModel::Options o;
  o.air_temperature = ConvectionModel::AirTemperature::film;
  const ConvectionModel c(o);
  EXPECT_NO_THROW((void)c.coefficient(rpm(1200), mesh_ids::inboard_friction_face, 900.0));
  try {
    (void)c.coefficient(rpm(1200), mesh_ids::inboard_friction_face, 2500.0);
    FAIL() << "no error at 2500 °C";
  } catch (const common::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the disc surface reached 2500 °C"), std::string::npos) << m;
    EXPECT_NE(m.find("Stop/Line pressure"), std::string::npos) << m;
  }
}
