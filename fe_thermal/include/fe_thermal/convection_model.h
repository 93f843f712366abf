#pragma once
// Speed-dependent forced convection from the air-exposed disc surfaces to ambient air,
//   q_out = h(omega, boundary, T) (T - T_amb)   [W/m^2],
// with h from the correlations Limpert gives for brake rotors (paper ref. [39]: "the heat
// convection coefficient between disc and surrounding environment is referred by empirical
// formula", Section 4.1). Correlations (docs/fe_thermal-physics.md has the derivation, source
// and validity):
//  - rotating faces (friction faces, outer rim, plate inner edges, hat/neck surfaces), Reynolds
//    number on the disc outer diameter D with the rim speed, Re = (omega D / 2) D / nu_air:
//      laminar   Re < 2.4e5:  h = 0.70 (k_air / D) Re^0.55
//      turbulent Re >= 2.4e5: h = 0.04 (k_air / D) Re^0.8
//  - vent channels (ducts between the vanes), hydraulic diameter d_h, channel length l, mean
//    velocity from Limpert's pumping estimate V_in = 0.0158 n sqrt(D_o^2 - D_i^2) [m/s; n in rpm,
//    diameters in m], V_out = V_in A_in/A_out (= V_in D_i/D_o for channels of constant height),
//    V = (V_in + V_out)/2, Re = V d_h / nu_air:
//      laminar   Re < 1e4:  h = 1.86 (Re Pr)^(1/3) (d_h / l)^(1/3) (k_air / d_h)
//      turbulent Re >= 1e4: h = 0.023 (1 + (d_h / l)^0.67) Re^0.8 Pr^(1/3) (k_air / d_h)
//  - mounting face: adiabatic by default (bolted to the hub), or a given constant h.
// Each coefficient is multiplied by "Coefficient multiplier" (one global factor, the handle the
// model-correction loop fits for "error in the convection coefficients"), and a floor
// "Natural convection floor" keeps h from vanishing at standstill.
// Air: dry air at 1 atm, properties either at a fixed temperature or at the film temperature
// (T_surface + T_amb)/2 (Sutherland's laws for viscosity and conductivity, ideal gas density).
#include "common/parameter_handler.h"

#include <array>
#include <cstdint>

namespace fe_thermal {

/// Dry air at atmospheric pressure.
struct AirProperties {
  double density;                                                            ///< [kg/m^3]
  double dynamic_viscosity;                                                  ///< [Pa s]
  double conductivity;                                                       ///< [W/(m K)]
  double specific_heat;                                                      ///< [J/(kg K)]
  double kinematic_viscosity() const { return dynamic_viscosity / density; } ///< [m^2/s]
  double prandtl() const { return dynamic_viscosity * specific_heat / conductivity; }

  /// Sutherland's laws (mu: C = 110.4 K, k: C = 194 K) and the ideal gas at 101325 Pa.
  /// temperature_C in [-50, 1000].
  static AirProperties at(double temperature_C);
};

class ConvectionModel {
public:
  enum class Correlation { rotating_face, vent_channel, constant, adiabatic };
  enum class AirTemperature { fixed, film };

  struct Geometry {
    double disc_outer_diameter_m = 0.256;      ///< D for the face correlation
    double vent_inner_diameter_m = 0.150;      ///< D_i: vent inlet
    double vent_outer_diameter_m = 0.256;      ///< D_o: vent outlet
    double vent_hydraulic_diameter_m = 0.0107; ///< d_h = 4 A / P of one channel
  };

  struct Options {
    Geometry geometry;
    double ambient_temperature_C = 25.0;
    AirTemperature air_temperature = AirTemperature::film;
    double fixed_air_temperature_C = 100.0; ///< used when air_temperature == fixed
    double multiplier = 1.0;                ///< global factor on every h
    double floor_W_m2K = 5.0;               ///< natural-convection lower bound
    double mounting_face_h_W_m2K = 0.0;     ///< 0: adiabatic
  };

  explicit ConvectionModel(const Options& options);

  /// Convective coefficient h [W/(m^2 K)] on the boundary with mesh id boundary_id
  /// (mesh_ids.h) at disc speed omega [rad/s, >= 0] and local surface temperature [°C] (used
  /// only for film-temperature air properties). InputError for an unknown boundary id.
  /// Cheap: a few pow() calls.
  double coefficient(double omega, std::uint8_t boundary_id, double surface_temperature_C) const;
  /// The correlation used on a boundary id.
  Correlation correlation(std::uint8_t boundary_id) const;

  /// The same two correlations without multiplier or floor (for tests and reports).
  double face_coefficient_raw(double omega, const AirProperties& air) const;
  double vent_coefficient_raw(double omega, const AirProperties& air) const;
  /// Mean vent velocity (V_in + V_out)/2 [m/s] from Limpert's pumping estimate.
  double vent_mean_velocity(double omega) const;

  double ambient_temperature_C() const { return options_.ambient_temperature_C; }
  const Options& options() const { return options_; }
  /// The hottest surface the film-temperature air properties take (their correlations end at a
  /// 1000 °C film): 2000 °C - ambient; no bound (infinity) with a fixed air temperature.
  double max_surface_temperature_C() const;

  /// Declares subsection "Convection".
  static void declare_parameters(common::ParameterHandler& prm);
  static ConvectionModel from_parameters(common::ParameterHandler& prm);

private:
  AirProperties air(double surface_temperature_C) const;
  Options options_;
  double vent_length_m_;
};

} // namespace fe_thermal
