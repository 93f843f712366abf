#pragma once
// The judder model's results must be physical before anything is written or passed on.
//
// The brake pressure P_b = P0 + k_hc (x_h - x_c) / s (Eq. 12) is the gauge pressure of brake
// fluid: below 0 bar the linear hydraulic spring is outside its validity (the fluid would
// cavitate and the piston lift off), and a negative brake torque would mean the pads pull the
// disc forward. Both happen when the DTV is too large for the clamp load (e.g. DTV0 "2:5000:0",
// 10 mm peak-to-peak). With unilateral disc-pad contact (JudderModel::Parameters, default) the
// pads lift off instead of pulling, which bounds the torque from below but not the hydraulics.
// A run whose pressure or torque goes negative is therefore an InputError naming the extreme,
// its time and the DTV amplitude (the user's setting that caused it), never a result.
#include "judder/judder_parameters.h"
#include "judder/judder_series.h"

namespace judder {

/// InputError if min pressure_bar < 0 or min torque_Nm < 0 in s (see above); the message names
/// the excitation settings of p (Excitation/DTV0 harmonics or file, thermal table) and the line
/// pressure.
void require_physical_results(const JudderSeries& s, const JudderRunParameters& p);

} // namespace judder
