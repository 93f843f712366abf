#pragma once
// Plausibility of a cold run-out / DTV0 given to a stage (a measured dtv0.csv or harmonics): the
// bounds and messages the mesher, the judder model and close-loop share, so that one input is
// judged the same way by every stage that takes it.
//
// DTV0 is the thickness variation inner + outer minus its circumferential mean
// (common::FaceRunout::dtv_um); its peak-to-peak is taken over the angles of each radius.
#include "common/face_runout.h"

#include <string>
#include <vector>

namespace common {

/// The largest DTV0 peak-to-peak of any brake disc [um]: a disc is reworked at ~15-20 um,
/// judder studies use up to ~100 um. A millimetre is nm in the *_um columns, a scaled input or
/// a typo; the judder model is far outside its validity there (pad lift-off).
constexpr double max_plausible_dtv0_pp_um = 1000.0;
/// The smallest DTV0 peak-to-peak a run-out gauge resolves [um] (dial gauges and capacitive
/// sensors on a turning disc: ~0.1 um). A measured DTV0 below it is a file in mm.
constexpr double min_resolved_dtv0_pp_um = 0.1;

/// The largest DTV0 peak-to-peak of `runout` [um]: over its measured radii, or (harmonics, the
/// same at every radius) at any radius; 0 for flat faces.
double max_dtv0_peak_to_peak_um(const FaceRunout& runout);

/// InputError if pp_um > max_plausible_dtv0_pp_um: "<what>: DTV0 is <pp> um peak-to-peak<detail>,
/// beyond any brake disc's thickness variation (at most 1000 um; ...): <hint>".
void require_plausible_dtv0(double pp_um,
                            const std::string& what,
                            const std::string& detail,
                            const std::string& hint);

/// A warning (without prefix or newline) if 0 < pp_um < min_resolved_dtv0_pp_um:
/// "<what>: DTV0 is <pp> um peak-to-peak<where>, below what a run-out gauge resolves (0.1 um):
/// <hint>"; empty otherwise. The hint's default is a measured file's.
std::string
dtv0_resolution_warning(double pp_um,
                        const std::string& what,
                        const std::string& where,
                        const std::string& hint = "are the inner_um, outer_um values in mm?");

/// A warning (without prefix or newline) if every radius of a measured run-out (ascending, mm)
/// lies outside the pads' friction ring [pad_inner_mm, pad_outer_mm]: "<what>: its radii (a-b mm)
/// lie outside the pads' (Brake/Pad inner radius, Pad outer radius: ...): <consequence>;
/// radius_mm in another unit?" (naming metres when x 1000 puts them on the ring); empty otherwise.
std::string dtv0_radii_warning(const std::vector<double>& radii_mm,
                               double pad_inner_mm,
                               double pad_outer_mm,
                               const std::string& what,
                               const std::string& consequence);

} // namespace common
