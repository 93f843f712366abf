#pragma once
// The case file of `brake-judder run`: what a brake engineer sets for one stop, and how the
// pipeline passes it on to the stages (docs/pipeline.md).
//
//   subsection Case       name, description (name = default results folder results/<name>)
//   subsection Inputs     DTV0 (file or harmonics), shared by the mesher AND the judder model so
//                         that both see one run-out; an amplitude scale for sweeps
//   subsection Stop       line pressure, initial speed, initial disc temperature  } shared by
//   subsection Brake      effective radius, piston area, pad radii               } every stage
//                         (common::StopConditions, common::BrakeGeometry: declared once there)
//   subsection Chain      coupling mode, figures
//   subsection Coupling   two-way passes (FE <-> judder with T-M) and their tolerance
//   subsection Mesh | Thermal | Judder | Analysis
//                         per-stage parameter file (relative to the case file) and overrides
//                         "Section/Entry=value | Section/Entry=value"
//
// The embedded default (no case file) is the paper's case: its disc, 45 bar, 1200 rpm, 50 C and
// the judder stage's calibrated DTV0; it needs no file at run time.
#include "common/parameters.h"
#include "common/stop_conditions.h"

#include "common/parameter_handler.h"

#include <filesystem>
#include <string>
#include <vector>

namespace pipeline {

/// One stage's own parameters from the case file: its parameter file and overrides.
using StageInputs = common::ParameterSource;

struct CaseParameters {
  std::string name = "default";
  std::string description;

  std::filesystem::path dtv0_file; ///< empty: dtv0_harmonics
  std::string dtv0_harmonics;      ///< "order:amplitude_um:phase_deg; ..." (DTV, Eq. 13)
  double dtv0_scale = 1.0;         ///< [-] multiplies every DTV0 amplitude (file or harmonics)

  common::StopConditions stop; ///< P0, omega0, T0 for every stage
  common::BrakeGeometry brake; ///< R_e, s, pad radii for every stage

  bool thermo_mechanical = true; ///< false: mesh + judder without T-M only
  bool figures = true;           ///< PNGs through python3/matplotlib

  /// Coupling/Passes: 1 = the one-way chain; n >= 2: up to n (FE <- judder with T-M) passes.
  unsigned coupling_passes = 1;
  /// Coupling/Tolerance: relative change of the final 2nd-order DTV_T that ends the passes.
  double coupling_tolerance = 0.01;

  StageInputs mesh, thermal, judder, analysis;

  /// Declares every entry (with unit, paper default and range).
  static void declare(common::ParameterHandler& prm);
  /// Reads the entries; relative file names are resolved against case_folder. InputError for a
  /// malformed override list or a missing file, naming the entry.
  /// Reads the case file (if any) and then the --set overrides into prm (declared by
  /// declare()). A stage's own entry given as a case entry (Analysis/Judder order on the
  /// command line of run) is an error that says how the case sets it (through
  /// Analysis/Overrides).
  static void read_settings(common::ParameterHandler& prm,
                            const std::filesystem::path& case_file,
                            const std::vector<std::string>& sets);
  static CaseParameters parse(common::ParameterHandler& prm,
                              const std::filesystem::path& case_folder);
};

/// Splits "a=1 | b=2" at '|' into trimmed, non-empty items; InputError (naming `what`) for an
/// item without '='.
std::vector<std::string> split_override_list(const std::string& text, const std::string& what);

} // namespace pipeline
