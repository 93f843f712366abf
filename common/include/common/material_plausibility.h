#pragma once
// Plausibility of a brake's material properties (docs/fe_thermal.md, "Plausibility of material
// properties"). The declared ranges of Materials/<part>/<entry> (the thermal stage's
// fe_thermal/src/material_properties.cc, the TEI's fe_thermal/tei/src/tei_parameters.cc) only
// refuse the impossible; a value inside them can still be a unit slip that no brake material
// has: a density of 7.2 (g/cm^3 written for kg/m^3) ran the stop at 391 instead of 63 °C, a
// thermal expansion of 1.2e-5 (1/K written where the entry is in 1e-6/K, the paper's NOTES
// erratum 11) removed the thermo-mechanical effect, both to exit 0 without a word. Such a value
// is legal, so it is warned about, not refused: the warning names the entry, the value, the
// plausible band of the part's material and, where a common unit slip lands the value inside
// that band, the slip and the corrected reading.
#include "common/parameter_handler.h"

#include <string>
#include <vector>

namespace common {

/// What a Materials/<part> subsection describes, for its plausible bands.
enum class BrakeMaterial {
  disc_or_backplate_metal, ///< a disc (cast iron, steel, Al/Ti/Mg alloy, C/C, C/SiC) or backplate
  friction_lining          ///< a pad's friction material (organic, semi-metallic, sintered)
};

/// The part's material by the subsection's name: "Lining" a friction lining, anything else
/// ("Disc", "Backplate") a disc's or backplate's metal.
BrakeMaterial brake_material_of(const std::string& part);

/// The warning (no prefix; empty if the value is plausible) for one entry of Materials/<part>
/// as the parameter file writes it: entry one of "Density" [kg/m^3], "Young modulus" [GPa],
/// "Specific heat" [J/(kg K)], "Thermal conductivity" [W/(m K)], "Thermal expansion" [1e-6/K];
/// any other entry (Poisson ratio: dimensionless, no unit to slip) has no band.
/// `shown`: how the message names the entry (empty: "Materials/<part>/<entry>"), for an entry
/// of another subsection with the same meaning (the mesher's Disc geometry/Density).
std::string material_plausibility_warning(const std::string& part,
                                          const std::string& entry,
                                          double value,
                                          const std::string& shown = "");

/// The warnings for every Materials/<part> that prm declares (prm in the subsection holding
/// "Materials"; the thermal stage declares Disc, Lining, Backplate, the TEI Disc and Lining),
/// one per implausible entry, in declaration order. The one check every command that reads
/// these entries calls (thermal, `run`'s thermal stage, tei), so that each warns the same way.
std::vector<std::string> material_plausibility_warnings(ParameterHandler& prm);

} // namespace common
