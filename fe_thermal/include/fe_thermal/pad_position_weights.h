#pragma once
// How much each pad position of the revolution average (SweptPadLoad) counts, taken from the
// stop history: the judder's pressure and torque fluctuation is phase-locked to the disc angle,
// so it enters the heat input per disc-frame position (docs/fe_thermal-physics.md, "Pad
// position weighting").
//
// Derivation. With the pad centre line at disc-frame angle a(t) and the clamp force F(t) =
// P_b(t) s, the disc point (r, phi) sees the pressure p(r, phi, t) = p_pad(r, a(t) - phi; F(t))
// and the frictional flux eta mu(t) omega(t) r p(r, phi, t). Averaged over a window W of whole
// revolutions (length T; the FE step, 10 ms, is shorter than a revolution, the 2nd order at
// 1200 rpm is 40 Hz: a step mean cannot see the phase, a bin of the disc angle can):
//   qbar(r, phi) = (eta r / T) int_W mu omega p dt = (eta r / T) int_W mu p_pad(r, a - phi; F) da
// (dt = da / omega). Split the angle range into the positions' arcs A_k = [a_k - g_k^-,
// a_k + g_k^+] (SweptPadLoad: half the gaps to the neighbours, w_k = |A_k| / 2 pi) and hold the
// pad solution inside an arc at the arc's mean clamp force F_k, the shape scaled with the force
// (first order in the fluctuation inside one arc, 3.3 deg wide against the 90 deg half-period of
// the 2nd order): p_pad(.; F(t)) ~ (F(t) / F_k) p_k with p_k = p_pad(.; F_k). Then
//   qbar(r, phi) = eta r sum_k (1/T) int_{A_k} mu F omega dt  p_k(r, phi) / F_k
// and, normalised by the window's mean friction power, the heat-weighted pressure field
//   pheat(r, phi) = sum_k e_k (F / F_k) p_k(r, phi),   e_k = E_k / sum_j E_j,
//   E_k = int_{t in W, a(t) in A_k} M_b omega dt   (the friction energy of arc k),
// M_b the friction torque of the history (column torque_Nm: the judder's M_b = mu R_e (2 P0 s +
// N_i + N_o), the friction of its contact forces, whose 2nd-order variation on the default case
// is ~1.4 times the hydraulic pressure's), or mu P_b s 2 R_e if it has none (then
// E_k = int mu P_b omega dt, up to a constant factor that cancels in e_k),
// with int pheat dA = sum_k e_k F = F: the window's heat is unchanged, only its distribution
// over the disc angle follows the history (FrictionalHeatFlux still scales it with each step's
// exact mean friction power). The time-mean contact pressure (output only) is likewise
//   pbar(r, phi) = sum_k tau_k p_k(r, phi),  tau_k = T_k / T,  F_k = F (I_k / T_k) / (I / T),
//   T_k = int_{A_k} dt,  I_k = int_{A_k} P_b dt,
// and int pbar dA = sum_k tau_k F_k = F. A constant history (P, mu, omega constant) gives
// e_k = tau_k = w_k and F_k = F, i.e. exactly the uniform revolution average; a decelerating
// one still gives e_k = w_k exactly (E_k = mu P |A_k| per revolution: the energy per unit
// angle does not depend on the speed), while tau_k then follows the dwell time 1/omega.
// Example (tested): P_b = P (1 + eps cos 2a), mu, omega constant: e_k = w_k (1 + eps sinc(|A_k|)
// cos 2 a_k), so on a flat face (p_k = F_k / F p_1 shape) the heat input at disc angle phi is the
// pad's footprint averaged over (1 + eps cos 2(phi + psi)): a 2nd-order pattern of relative
// amplitude eps sin(L) / L (L the pad's angular length) with its maximum where the pad centre
// was at a = 0, i.e. at phi = -psi_c (psi_c the footprint's angular centre).
//
// The window: the whole revolutions nearest the update interval (at least one) from the update
// time; near the end of the stop, where fewer remain, the last revolution of the history.
// Whole revolutions: a window ending mid-revolution would count some positions twice and put a
// spurious pattern where its ends fall.
#include "fe_thermal/stop_history.h"

#include <vector>

namespace fe_thermal {

struct PadPositionWeights {
  std::vector<double> heat;     ///< e_k [-], sum 1 (the friction-energy share of arc k)
  std::vector<double> pressure; ///< tau_k [-], sum 1 (the time share of arc k)
  std::vector<double> force;    ///< F_k / F [-]
  double window_start_s = 0.0, window_end_s = 0.0;
  bool uniform = true; ///< true: e = tau = w, F_k = F (the history covered no whole revolution)

  /// The weights of the positions with centres a_k and gaps (g^-, g^+) [rad] (ascending centres,
  /// arcs tiling the revolution) and uniform shares w_k, over `window` of `history`.
  static PadPositionWeights from_history(const StopHistory& history,
                                         double window_start_s,
                                         double window_end_s,
                                         const std::vector<double>& centre_angles_rad,
                                         const std::vector<double>& gap_minus_rad,
                                         const std::vector<double>& weights);
  /// The window of an update at t_s covering interval_s: [t, t_end] over the whole revolutions
  /// nearest to the interval's (>= 1); the last revolution of the history if fewer remain;
  /// {t, t} (none) if the history turns less than one revolution.
  static std::pair<double, double>
  window(const StopHistory& history, double t_s, double interval_s);

  /// Largest |e_k / w_k - 1| (how far the heat input departs from the uniform average).
  double max_heat_deviation(const std::vector<double>& weights) const;
};

} // namespace fe_thermal
