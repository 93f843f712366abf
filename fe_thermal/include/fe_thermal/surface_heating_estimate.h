#pragma once
// An up-front estimate of how hot a stop makes the friction faces, before the FE runs: the disc
// face as a semi-infinite solid under the swept ring's mean frictional flux, with no cooling.
// Duhamel's integral of the constant-flux solution dT = 2 q sqrt(t) / (e sqrt(pi)) (Carslaw &
// Jaeger, sec. 2.9) for the flux held constant on each of n intervals of [0, t_end]:
//   dT(t) = 2 / (e sqrt(pi)) sum_k q_k (sqrt(t - t_k) - sqrt(max(0, t - t_{k+1}))),
// e = sqrt(k rho c) the disc's effusivity. It is the size of the stop's heating, not a
// prediction of the FE: the FE's faces run hotter where the plate's finite thickness and the
// pad's footprint (a local flux above the ring mean) matter (the paper's stop on the coarse
// mesh: 183 °C against 150 °C; 200 bar at 2000 rpm in 3 s: 633 against 569 °C), cooler by the
// cooling and where the mesh does not resolve the heated layer sqrt(kappa t) (500 bar at
// 3000 rpm in 1 s, a 2.5 mm layer on the coarse mesh: 1021 against 1174 °C).
#include "fe_thermal/stop_history.h"

namespace fe_thermal {

struct SurfaceHeatingEstimate {
  double peak_rise_K = 0.0; ///< max over [0, t_end] of the face temperature rise [K]
  double time_s = 0.0;      ///< when it is reached [s]
};

/// flux_per_power_factor: the ring-mean flux [W/m^2] per unit of the history's friction power
/// factor mu P_b omega [bar rad/s] (eta 1e5 s R_c / A_swept); effusivity [W s^0.5/(m^2 K)] > 0;
/// n_intervals >= 1 (the flux's resolution; the cost is n^2 / 2).
SurfaceHeatingEstimate estimate_surface_heating(const StopHistory& history,
                                                double t_end_s,
                                                double flux_per_power_factor,
                                                double effusivity,
                                                unsigned n_intervals = 400);

} // namespace fe_thermal
