#pragma once
// A fast disc-thermal surrogate for the close-loop (issue 6): the friction-face temperature of a
// ventilated disc from the friction power M_b omega of a judder run, in milliseconds per stop
// instead of the FE stage's minutes (docs/closeloop.md, "Thermal surrogate and thermal effects").
//
// Model. Per radius r of the swept band, 1-D transient conduction through one friction plate and
// half a vane, from the friction face (x = 0) to the disc mid-plane (x = L_p + h_v/2):
//   phi(x) rho c(T) dT/dt = d/dx (phi(x) k(T) dT/dx) - s(x) h_vent (T - T_amb),
//   phi = 1 in the plate (0 < x < L_p), phi = phi_v (vane area fraction) in the vane,
//   s = side-wall area of the vanes per unit face area and unit depth = n_vanes / (pi r) in the
//   vane, 0 in the plate; at x = L_p the channel bottom (area fraction 1 - phi_v) sees h_vent;
//   -k dT/dx = q(r, t) - h_face (T - T_amb) - eps sigma (T^4 - T_amb^4)      at x = 0,
//   dT/dx = 0                                                                 at the mid-plane.
// The mid-plane is adiabatic by symmetry: both plates have the same thickness and both faces the
// same heat input (one clamp force), so the vanes join two identical half-problems.
// Heat input: the revolution-averaged flux of a uniform pad pressure,
//   q(r, t) = eta M_b(t) omega(t) r / (2 * (2 pi / 3)(r_o^3 - r_i^3))   on r_i <= r <= r_o,
// i.e. eta M_b omega / (2 A_swept) at the band's centroid radius, the total over both faces being
// exactly eta M_b omega; eta from fe_thermal::HeatPartition (Charron's effusivity partition by
// default). h_face, h_vent from fe_thermal::ConvectionModel (the FE's speed-dependent
// correlations, film-temperature air), eps sigma (T^4 - T_amb^4) from fe_thermal::RadiationModel.
// Radial and circumferential conduction are neglected (the radial diffusion length over a 6 s stop
// is ~9 mm against the 54 mm band); so are the hat and neck (they draw heat only near r_i).
//
// Discretisation: linear finite elements on a geometrically graded grid (finest at the face),
// lumped capacity, theta scheme: two implicit-Euler start-up steps, then Crank-Nicolson; the
// temperature-dependent properties and the radiation are linearised about the temperature
// extrapolated to the step's mid-point (second order). Steps at every input interval, subdivided
// to at most max_time_step_s. The flux of a step is the trapezoidal mean of M_b omega over it.
#include "closeloop/measured_run.h"
#include "fe_thermal/convection_model.h"
#include "fe_thermal/heat_partition.h"
#include "fe_thermal/material_properties.h"

#include <map>
#include <string>
#include <vector>

namespace closeloop {

/// Inputs of the surrogate. Defaults: the paper's disc (mesher meshes/paper-disc*.prm: 22 mm
/// thick, 6.5 mm plates, 36 vanes of 3 deg; pad band 66-120 mm of fe_thermal's pad), Table 2
/// materials, fe_thermal's convection defaults, no radiation (the paper neglects it).
struct ThermalSurrogateParameters {
  // ---- geometry
  double plate_thickness_m = 6.5e-3;  ///< L_p [m] friction plate (each; the plates are equal)
  double vane_height_m = 9.0e-3;      ///< h_v [m] vent height between the plates
  int n_vanes = 36;                   ///< [-]
  double vane_area_fraction = 0.3;    ///< phi_v [-] vane width / pitch (3 deg of 10 deg)
  double band_inner_radius_m = 0.066; ///< r_i [m] swept band (pad inner radius)
  double band_outer_radius_m = 0.120; ///< r_o [m] swept band (pad outer radius)
  double reference_radius_m = 0.0957; ///< [m] radius of Result::face_temperature_C (R_e)
  double pad_arc_deg = 2 * 38.317;    ///< [deg] pad arc (area ratio of the partition variant)
  double thermocouple_depth_m = 0.0;  ///< [m] below the face (0: rubbing/surface thermocouple)
  // ---- materials (paper Table 2) and heat partition
  fe_thermal::SolidProperties disc = fe_thermal::MaterialProperties::paper_table2().disc;
  fe_thermal::SolidProperties lining = fe_thermal::MaterialProperties::paper_table2().lining;
  fe_thermal::HeatPartition::Method partition = fe_thermal::HeatPartition::Method::effusivity;
  double fixed_disc_share = 1.0; ///< eta [-] when partition == fixed
  // ---- effect knobs (neutral values = the paper's model)
  double heat_share_scale = 1.0;                  ///< (e) [-] eta -> scale * eta; scale * eta <= 1
  double convection_scale = 1.0;                  ///< (d) [-] factor on every h (ConvectionModel)
  double emissivity = 0.0;                        ///< (b) [-] grey-body emissivity of the faces
  double conductivity_slope_per_K = 0.0;          ///< (f) [1/K] k = k0 (1 + a_k (T - T_ref))
  double specific_heat_slope_per_K = 0.0;         ///< (f) [1/K] c = c0 (1 + a_c (T - T_ref))
  double property_reference_temperature_C = 50.0; ///< T_ref [C] at which k = k0, c = c0
  // ---- conditions
  double ambient_temperature_C = 25.0;             ///< [C] air and radiation sink
  double initial_temperature_C = 50.0;             ///< [C] uniform disc temperature at t = 0
  fe_thermal::ConvectionModel::Options convection; ///< ambient and multiplier set from the above
  // ---- discretisation
  int n_plate_cells = 30;        ///< [-] elements through the plate
  double plate_grading = 1.12;   ///< [-] ratio of neighbouring element sizes (face finest)
  int n_vane_cells = 4;          ///< [-] elements over the half vane
  double max_time_step_s = 2e-3; ///< [s]
  int n_startup_euler_steps = 2; ///< [-] implicit-Euler steps before Crank-Nicolson

  /// The defaults with the run's initial disc and ambient temperatures.
  static ThermalSurrogateParameters from_run(const RunConditions& run);
  /// InputError naming the member and its value if anything is out of range.
  void validate() const;
};

class ThermalSurrogate {
public:
  /// Validates the parameters (InputError).
  explicit ThermalSurrogate(ThermalSurrogateParameters params);

  /// Energy per unit face area at the reference radius [J/m^2], cumulative to the last instant.
  struct Energy {
    double heat_in = 0;   ///< integral of q dt
    double stored = 0;    ///< the scheme's enthalpy change (sum over steps of C (T^{n+1} - T^n))
    double convected = 0; ///< faces and vents
    double radiated = 0;
  };

  struct Result {
    std::vector<double> time_s;             ///< the input instants [s]
    std::vector<double> face_temperature_C; ///< face temperature at the reference radius [C]
    std::map<std::string, std::vector<double>> sensor_C; ///< thermocouple channel -> [C]
    Energy energy;                                       ///< at the reference radius
    std::vector<double> depth_m;         ///< node depths from the face [m] (reference radius)
    std::vector<double> final_profile_C; ///< temperature at the nodes at the last instant [C]
    std::vector<std::string> notes;      ///< e.g. a thermocouple outside the swept band
  };

  /// Pre: the three series have the same length >= 2, time_s strictly increasing, all finite,
  /// speed_rpm >= 0 (InputError otherwise, naming the series and the index). A negative torque
  /// (transducer zero drift at standstill) puts no heat in: the power is max(M_b omega, 0).
  /// Thermocouples: each channel's radius [mm] (face: both faces are the same in this symmetric
  /// model; angle: irrelevant for the revolution-averaged flux). A thermocouple outside the swept
  /// band is computed at the nearest band edge and a note says so.
  Result run(const std::vector<double>& time_s,
             const std::vector<double>& speed_rpm,
             const std::vector<double>& brake_torque_Nm,
             const std::vector<SensorPosition>& thermocouples) const;

  /// eta * heat_share_scale: the share of M_b omega that enters the disc.
  double disc_share() const { return eta_; }
  /// Swept area of one face pi (r_o^2 - r_i^2) [m^2].
  double swept_area_m2() const;
  /// q / (M_b omega) at radius r [1/m^2]: eta r / (2 (2 pi / 3)(r_o^3 - r_i^3)).
  double flux_per_power(double radius_m) const;
  const ThermalSurrogateParameters& parameters() const { return params_; }

private:
  struct Column; // the 1-D grid of one radius
  Energy run_column(double radius_m,
                    const std::vector<double>& time_s,
                    const std::vector<double>& power_W,
                    const std::vector<double>& omega,
                    double depth_m,
                    std::vector<double>& temperature_C,
                    std::vector<double>* depth_out,
                    std::vector<double>* profile_out) const;

  ThermalSurrogateParameters params_;
  double eta_;
};

} // namespace closeloop
