#include "fe_thermal/convection_model.h"

#include "common/errors.h"
#include "common/mesh_ids.h"

#include <cmath>
#include <limits>

namespace fe_thermal {

namespace {
constexpr double kelvin = 273.15;
constexpr double pi = 3.14159265358979323846;
// Transition Reynolds numbers of the two Limpert correlations.
constexpr double face_transition_re = 2.4e5;
constexpr double vent_transition_re = 1.0e4;
} // namespace

AirProperties AirProperties::at(double temperature_C) {
  common::require(std::isfinite(temperature_C) && temperature_C >= -50.0 && temperature_C <= 1000.0,
                  common::cat("air properties requested at ", temperature_C,
                              " °C: expected a temperature in [-50, 1000] °C"));
  const double t = temperature_C + kelvin;
  const double t0 = kelvin;
  AirProperties a;
  // Sutherland: mu = mu0 (T/T0)^1.5 (T0 + S)/(T + S), mu0 = 1.716e-5 Pa s, S = 110.4 K;
  // k = k0 (T/T0)^1.5 (T0 + S_k)/(T + S_k), k0 = 0.0241 W/(m K), S_k = 194 K (White, Viscous
  // Fluid Flow, Table 1-2/1-3). Ideal gas rho = p / (R T), R = 287.05 J/(kg K), p = 101325 Pa.
  a.dynamic_viscosity = 1.716e-5 * std::pow(t / t0, 1.5) * (t0 + 110.4) / (t + 110.4);
  a.conductivity = 0.0241 * std::pow(t / t0, 1.5) * (t0 + 194.0) / (t + 194.0);
  a.density = 101325.0 / (287.05 * t);
  a.specific_heat = 1007.0;
  return a;
}

ConvectionModel::ConvectionModel(const Options& o)
    : options_(o) {
  const auto& g = o.geometry;
  common::require(g.disc_outer_diameter_m > 0.0,
                  common::cat("Convection/Disc outer diameter = ", g.disc_outer_diameter_m * 1e3,
                              " mm: expected > 0"));
  common::require(g.vent_inner_diameter_m > 0.0 &&
                      g.vent_outer_diameter_m > g.vent_inner_diameter_m,
                  common::cat("Convection: vent inner diameter ", g.vent_inner_diameter_m * 1e3,
                              " mm must be > 0 and below the vent outer diameter ",
                              g.vent_outer_diameter_m * 1e3, " mm"));
  common::require(g.vent_hydraulic_diameter_m > 0.0,
                  common::cat("Convection/Vent hydraulic diameter = ",
                              g.vent_hydraulic_diameter_m * 1e3, " mm: expected > 0"));
  common::require(o.multiplier > 0.0, common::cat("Convection/Coefficient multiplier = ",
                                                  o.multiplier, ": expected > 0"));
  common::require(o.floor_W_m2K >= 0.0 && o.mounting_face_h_W_m2K >= 0.0,
                  "Convection: the natural-convection floor and the mounting-face coefficient "
                  "must be >= 0");
  vent_length_m_ = 0.5 * (g.vent_outer_diameter_m - g.vent_inner_diameter_m);
  (void)AirProperties::at(o.ambient_temperature_C);
  (void)AirProperties::at(o.fixed_air_temperature_C);
}

namespace {
constexpr double max_film_temperature_C = 1000.0; // the air-property correlations' end
} // namespace

double ConvectionModel::max_surface_temperature_C() const {
  if (options_.air_temperature == AirTemperature::fixed)
    return std::numeric_limits<double>::infinity();
  return 2 * max_film_temperature_C - options_.ambient_temperature_C;
}

AirProperties ConvectionModel::air(double surface_temperature_C) const {
  if (options_.air_temperature == AirTemperature::fixed)
    return AirProperties::at(options_.fixed_air_temperature_C);
  const double film = 0.5 * (surface_temperature_C + options_.ambient_temperature_C);
  // Inside a stop the film temperature leaves the correlations' range only when the disc is far
  // beyond anything a brake survives: say that, not just which air property failed.
  common::require(!(film > max_film_temperature_C),
                  common::cat("the disc surface reached ", surface_temperature_C,
                              " °C (air film at ", film,
                              " °C, beyond the air-property correlations' 1000 °C; grey iron "
                              "melts near 1150 °C): the stop puts more energy into the disc than "
                              "the model is meant for; check the stop's energy (Stop/Line "
                              "pressure, Stop/Initial speed, the rotating inertia, or the "
                              "pressure_bar and speed_rpm of the stop history)"));
  return AirProperties::at(film);
}

double ConvectionModel::face_coefficient_raw(double omega, const AirProperties& a) const {
  const double d = options_.geometry.disc_outer_diameter_m;
  const double re = 0.5 * omega * d * d / a.kinematic_viscosity();
  if (re < face_transition_re)
    return 0.70 * (a.conductivity / d) * std::pow(re, 0.55);
  return 0.04 * (a.conductivity / d) * std::pow(re, 0.8);
}

double ConvectionModel::vent_mean_velocity(double omega) const {
  const auto& g = options_.geometry;
  const double n_rpm = omega * 30.0 / pi;
  const double v_in = 0.0158 * n_rpm *
                      std::sqrt(g.vent_outer_diameter_m * g.vent_outer_diameter_m -
                                g.vent_inner_diameter_m * g.vent_inner_diameter_m);
  // Channels of constant height: A_in / A_out = D_i / D_o.
  const double v_out = v_in * g.vent_inner_diameter_m / g.vent_outer_diameter_m;
  return 0.5 * (v_in + v_out);
}

double ConvectionModel::vent_coefficient_raw(double omega, const AirProperties& a) const {
  const double dh = options_.geometry.vent_hydraulic_diameter_m;
  const double re = vent_mean_velocity(omega) * dh / a.kinematic_viscosity();
  const double pr = a.prandtl();
  const double ratio = dh / vent_length_m_;
  if (re < vent_transition_re)
    return 1.86 * std::cbrt(re * pr) * std::cbrt(ratio) * a.conductivity / dh;
  return 0.023 * (1.0 + std::pow(ratio, 0.67)) * std::pow(re, 0.8) * std::cbrt(pr) *
         a.conductivity / dh;
}

ConvectionModel::Correlation ConvectionModel::correlation(std::uint8_t id) const {
  switch (id) {
  case mesh_ids::inboard_friction_face:
  case mesh_ids::outboard_friction_face:
  case mesh_ids::outer_rim:
  case mesh_ids::plate_inner_edges:
  case mesh_ids::hat_neck_surfaces:
    return Correlation::rotating_face;
  case mesh_ids::vent_channel_walls:
    return Correlation::vent_channel;
  case mesh_ids::mounting_face:
    return options_.mounting_face_h_W_m2K > 0.0 ? Correlation::constant : Correlation::adiabatic;
  default:
    throw common::InputError(common::cat("ConvectionModel: boundary id ", int(id),
                                         " is not a boundary id of common/mesh_ids.h"));
  }
}

double
ConvectionModel::coefficient(double omega, std::uint8_t id, double surface_temperature_C) const {
  const Correlation c = correlation(id);
  if (c == Correlation::adiabatic)
    return 0.0;
  if (c == Correlation::constant)
    return options_.multiplier * options_.mounting_face_h_W_m2K;
  common::require(
      std::isfinite(omega) && omega >= 0.0,
      common::cat("ConvectionModel: disc speed ", omega, " rad/s: expected a finite value >= 0"));
  const AirProperties a = air(surface_temperature_C);
  const double h = c == Correlation::vent_channel ? vent_coefficient_raw(omega, a)
                                                  : face_coefficient_raw(omega, a);
  return options_.multiplier * std::max(h, options_.floor_W_m2K);
}

void ConvectionModel::declare_parameters(common::ParameterHandler& prm) {
  using common::Patterns::Double;
  const Options d;
  prm.enter_subsection("Convection");
  prm.declare_entry("Ambient temperature", "25", Double(-50.0, 200.0),
                    "[°C] Temperature of the surrounding air (also the radiation sink).");
  prm.declare_entry("Air properties", "film temperature",
                    common::Patterns::Selection("film temperature|fixed"),
                    "[-] Air properties at the film temperature (T_surface + T_ambient)/2 "
                    "(Sutherland's laws), or at 'Fixed air temperature'.");
  prm.declare_entry("Fixed air temperature", "100", Double(-50.0, 1000.0),
                    "[°C] Air temperature for the properties when 'Air properties' = fixed.");
  prm.declare_entry("Disc outer diameter", "256", Double(1.0, 2000.0),
                    "[mm] D in the Reynolds number of Limpert's rotating-face correlation "
                    "(keep equal to the mesh's disc).");
  prm.declare_entry("Vent inner diameter", "150", Double(1.0, 2000.0),
                    "[mm] Inlet diameter of the vent channels (Limpert's vent velocity).");
  prm.declare_entry("Vent outer diameter", "256", Double(1.0, 2000.0),
                    "[mm] Outlet diameter of the vent channels.");
  prm.declare_entry("Vent hydraulic diameter", "10.7", Double(0.1, 200.0),
                    "[mm] Hydraulic diameter 4 A / P of one vent channel (default: 10 mm high, "
                    "11.5 mm wide at the mean radius).");
  prm.declare_entry("Coefficient multiplier", "1", Double(0.01, 100.0),
                    "[-] Factor on every convective coefficient (the model-correction handle "
                    "for errors in the convection coefficients).");
  prm.declare_entry("Natural convection floor", "5", Double(0.0, 100.0),
                    "[W/(m^2 K)] Lower bound of the speed-dependent coefficients (natural "
                    "convection near standstill).");
  prm.declare_entry("Mounting face coefficient", "0", Double(0.0, 1e5),
                    "[W/(m^2 K)] Coefficient on the hub's mounting face; 0 = adiabatic.");
  prm.leave_subsection();
  (void)d;
}

ConvectionModel ConvectionModel::from_parameters(common::ParameterHandler& prm) {
  Options o;
  prm.enter_subsection("Convection");
  o.ambient_temperature_C = prm.get_double("Ambient temperature");
  o.air_temperature =
      prm.get("Air properties") == "fixed" ? AirTemperature::fixed : AirTemperature::film;
  o.fixed_air_temperature_C = prm.get_double("Fixed air temperature");
  o.geometry.disc_outer_diameter_m = prm.get_double("Disc outer diameter") * 1e-3;
  o.geometry.vent_inner_diameter_m = prm.get_double("Vent inner diameter") * 1e-3;
  o.geometry.vent_outer_diameter_m = prm.get_double("Vent outer diameter") * 1e-3;
  o.geometry.vent_hydraulic_diameter_m = prm.get_double("Vent hydraulic diameter") * 1e-3;
  o.multiplier = prm.get_double("Coefficient multiplier");
  o.floor_W_m2K = prm.get_double("Natural convection floor");
  o.mounting_face_h_W_m2K = prm.get_double("Mounting face coefficient");
  prm.leave_subsection();
  return ConvectionModel(o);
}

} // namespace fe_thermal
