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
//
// The applied line pressure P0 defines the stop: the brake pressure varies about it by the BPV
// (a few bar at 45 bar). A mean brake pressure while the disc turns outside
// [max_mean_pressure_ratio_low, max_mean_pressure_ratio_high] x P0 is a model that no longer
// holds the stop asked for (a disc-pad damping of 1e8 N s/m drags the pads with the faces and
// the opened contacts rectify the dashpot force: 13 500 bar mean at 45 bar) -- an InputError
// naming the caliper's contact parameters and the excitation.
#include "judder/judder_parameters.h"
#include "judder/judder_series.h"

namespace judder {

/// Bounds of the mean brake pressure while the disc turns, as fractions of the line pressure.
constexpr double max_mean_pressure_ratio_low = 0.5;
constexpr double max_mean_pressure_ratio_high = 2.0;

/// InputError if min pressure_bar < 0 or min torque_Nm < 0 in s, or if the mean pressure_bar
/// while the disc turns (> 1 rpm) is outside the bounds above (see above); the message names
/// the excitation settings of p (Excitation/DTV0 harmonics or file, thermal table), the line
/// pressure and, for the mean, the disc-pad stiffness and damping.
void require_physical_results(const JudderSeries& s, const JudderRunParameters& p);

} // namespace judder
