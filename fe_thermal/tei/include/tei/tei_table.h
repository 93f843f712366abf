#pragma once
// The TEI check of a stop, per circumferential order n: the wavenumber m = n / R_e at the
// effective radius, the critical sliding speed of both disc modes, the growth rate at the
// stop's initial speed and the amplification over the stop. For a stop from V0 to rest at
// constant deceleration in t_s, V(t) = V0 (1 - t / t_s), a perturbation grows by
//     ln A = int_0^t_s Re b(V(t)) dt = (t_s / V0) int_0^V0 Re b(V) dV
// (quasi-static in V: the instantaneous growth rate of the frozen-speed problem, which holds
// while |d ln V / dt| is small against |b|; docs/fe_thermal-tei.md), evaluated by 16-point
// Gauss-Legendre quadrature along the root branch that crosses Re b = 0 at V_c.
#include "tei/disc_pad_tei.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace tei {

struct StopConditions {
  double effective_radius = 0.0; ///< R_e [m]
  double initial_speed = 0.0;    ///< disc speed at brake application [rad/s]
  double duration = 0.0;         ///< t_s [s]
  void check() const;
};

/// One disc mode of one order. If no onset was found up to the speed limit, the mode is stable
/// over the whole stop (onset_found = false) and the growth figures are not computed.
struct ModeResult {
  bool onset_found = false;
  CriticalPoint onset;             ///< V_c [m/s], omega [rad/s]
  double critical_rpm = 0.0;       ///< V_c / R_e in rpm
  int unstable_roots_at_start = 0; ///< roots with Re b > 0 at V0 (argument principle)
  Complex initial_growth;          ///< b at V0 [1/s] of the branch that crosses at V_c
  double log_amplification = 0;    ///< ln A over the stop [-] of that branch
};

struct OrderResult {
  int order = 0;
  double wavenumber = 0.0; ///< m [1/m]
  ModeResult symmetric;
  ModeResult antisymmetric;
};

/// A mode as `brake-judder tei`'s summary.json writes it (docs/fe_thermal-tei.md): onset_found,
/// unstable_roots_at_start and, with an onset, critical_speed_ms, critical_rpm,
/// onset_frequency_radps, growth_rate_at_start_1ps, frequency_at_start_radps, log_amplification.
nlohmann::json to_json(const ModeResult& m);

/// Orders first ... last (>= 1); onsets searched up to max_speed [m/s].
std::vector<OrderResult> tei_table(const DiscPadTei& tei,
                                   const StopConditions& stop,
                                   int first_order,
                                   int last_order,
                                   double max_speed = 1e3);

} // namespace tei
