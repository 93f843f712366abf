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
// naming the caliper's contact parameters and the excitation. Likewise a mean brake torque above
// what the pads can transmit at that pressure (mu_max x 2 x P_b x s x R_e, max_mean_torque_ratio):
// in-range stiffnesses of 1e12 (pad-caliper) and 1e10 N/m (disc-pad) averaged 1.75 times it at
// 45 bar (peaks of 3453 N m, the stop 2.8 s instead of 6.4 s).
#include "judder/judder_parameters.h"
#include "judder/judder_series.h"

#include <string>
#include <vector>

namespace judder {

/// Bounds of the mean brake pressure while the disc turns, as fractions of the line pressure.
constexpr double max_mean_pressure_ratio_low = 0.5;
constexpr double max_mean_pressure_ratio_high = 2.0;
/// Bound of the mean brake torque while the disc turns, as a multiple of the most the pads can
/// transmit at the mean brake pressure, JudderRunParameters::max_clamped_torque_Nm() x mean P_b /
/// P0. Friction cannot exceed mu_max times the normal load, and the pads' mean normal load is the
/// clamp load unless the caliper self-energises; the 50 % margin covers the rectification of the
/// dynamic contact forces by lift-off and the auxiliary friction's lever arms (the paper's stop:
/// docs/judder.md, "Physical validity").
constexpr double max_mean_torque_ratio = 1.5;
/// Above this multiple of the bound (and within max_mean_torque_ratio) a warning: the pads'
/// mean normal load exceeds the clamp load by a few per cent through the judder's own
/// rectification of the contact forces even with a constant mu, where the torque is mu times
/// the normal load by construction (seventh probe: 1.0055 times at 152 rpm, 1.000017 at
/// mu = 0.01, each warned of as a self-energising caliper); a self-energising caliper is far
/// beyond (pad-caliper 1e11 with disc-pad 1e9 N/m: 1.16 times).
constexpr double warn_mean_torque_ratio = 1.05;

/// InputError if min pressure_bar < 0 or min torque_Nm < 0 in s, or if the mean pressure_bar
/// while the disc turns (> 1 rpm) is outside the bounds above (see above); the message names
/// the excitation settings of p (Excitation/DTV0 harmonics or file, thermal table), the line
/// pressure and, for the mean, the disc-pad stiffness and damping. Then InputError if the mean
/// torque_Nm while the disc turns exceeds max_mean_torque_ratio x the clamp's torque bound,
/// naming the caliper's stiffnesses; a mean above warn_mean_torque_ratio x the bound (but within
/// the margin) is a warning on stderr.
void require_physical_results(const JudderSeries& s, const JudderRunParameters& p);

/// A thermal table DTV_T(t) whose rows span [t0_s, t1_s] (named by `table`) against a stop of
/// stop_time_s (`stop`: how messages name it, "the stop lasts 1.53 s"): the judder holds the
/// first row before the table starts and the last after it ends (formats.md), so a table of
/// another stop, or with time_s in ms, is applied without a word. Warnings, without prefix or
/// newline: a table ending before 90 % of the stop, or spanning more than 10 times it; one
/// starting after 10 % of the stop (its first row held back to t = 0). The judder stage and
/// close-loop (once per run) print them.
std::vector<std::string> thermal_table_span_warnings(double t0_s,
                                                     double t1_s,
                                                     double stop_time_s,
                                                     const std::string& table,
                                                     const std::string& stop);

} // namespace judder
