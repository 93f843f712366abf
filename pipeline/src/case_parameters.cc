#include "pipeline/case_parameters.h"

#include "common/csv_table.h"
#include "common/dtv0_checks.h"
#include "common/errors.h"
#include "common/face_runout.h"
#include "common/file_input_checks.h"
#include "common/text.h"
#include "judder/judder_parameters.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace pipeline {

namespace {

using common::Patterns::Anything;
using common::Patterns::Bool;
using common::Patterns::Double;
using common::Patterns::Selection;

// The judder stage owns the calibrated DTV0 (judder::calibrated_dtv0_harmonics, calibrated
// against the paper's without-T-M max BPV, docs/judder.md); the case file takes it over as its
// default so that mesh and judder share it, without a second copy of the number here.
constexpr const char* judder_default_dtv0 = judder::calibrated_dtv0_harmonics;

void declare_stage(common::ParameterHandler& prm,
                   const std::string& section,
                   const std::string& command) {
  prm.enter_subsection(section);
  prm.declare_entry("Parameter file", "", Anything(),
                    "[-] Parameter file (.prm/.json) of `brake-judder " + command +
                        "`, relative to the case file's folder; empty: that stage's documented "
                        "defaults (`brake-judder " +
                        command + " --print-parameters`)");
  prm.declare_entry("Overrides", "", Anything(),
                    "[-] Entries of that stage set after its parameter file, as "
                    "'Section/Entry=value | Section/Entry=value' (the stage's --set)");
  prm.leave_subsection();
}

StageInputs parse_stage(common::ParameterHandler& prm,
                        const std::string& section,
                        const std::filesystem::path& folder) {
  StageInputs s;
  prm.enter_subsection(section);
  const std::string file = common::trim(prm.get("Parameter file"));
  const std::string overrides = prm.get("Overrides");
  prm.leave_subsection();
  if (!file.empty()) {
    s.file = file;
    if (s.file.is_relative())
      s.file = folder / s.file;
    common::require_regular_file(s.file, section + "/Parameter file");
  }
  s.overrides = split_override_list(overrides, section + "/Overrides");
  // The stage reads a copy of the file (CaseRun::prepare_inputs): messages name the user's.
  if (!s.file.empty())
    s.name = section + "/Parameter file '" + common::printable(s.file.string()) + "'" +
             (s.overrides.empty() ? "" : " or " + section + "/Overrides");
  else if (!s.overrides.empty())
    s.name = section + "/Overrides";
  return s;
}

} // namespace

std::vector<std::string> split_override_list(const std::string& text, const std::string& what) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string item; std::getline(is, item, '|');) {
    item = common::trim(item);
    if (item.empty())
      continue;
    common::require(item.find('=') != std::string::npos,
                    common::cat(what, ": item '", item,
                                "' is not of the form Section/Entry=value (items are separated "
                                "by '|')"));
    out.push_back(item);
  }
  return out;
}

void CaseParameters::declare(common::ParameterHandler& prm) {
  prm.enter_subsection("Case");
  prm.declare_entry("Name", "default", common::Patterns::FileName(),
                    "[-] Case name; the results folder is results/<name> unless --output is given");
  prm.declare_entry("Description",
                    "paper case: ventilated disc, 45 bar, 1200 rpm to stop, 50 C, calibrated DTV0",
                    Anything(), "[-] Free text, copied into the report");
  prm.leave_subsection();

  prm.enter_subsection("Inputs");
  prm.declare_entry(
      "DTV0 file", "", Anything(),
      "[-] Measured face run-out dtv0.csv (measured-run format), relative to the case "
      "file's folder; used by the mesher (disc geometry) AND the judder model "
      "(excitation). Empty: 'DTV0 harmonics'");
  prm.declare_entry("DTV0 harmonics", judder_default_dtv0, Anything(),
                    "[um] DTV0 as 'order:amplitude_um:phase_deg; ...' = A cos(n phi - psi), split "
                    "evenly between the faces (Eq. 13); shared by mesher and judder model. "
                    "Default: the judder stage's DTV0, CALIBRATED against the paper's without-T-M "
                    "max BPV 6.5 bar (Fig. 9 is not available)");
  prm.declare_entry("DTV0 scale", "1", Double(0, 100),
                    "[-] Factor on every DTV0 amplitude (harmonics or file values), for sweeps; 0 "
                    "(no DTV0) only with Chain/Coupling = none");
  prm.leave_subsection();

  // Stop/Line pressure, Initial speed, Initial disc temperature and Brake/Effective radius,
  // Piston area, Pad inner radius, Pad outer radius: one declaration for every stage.
  common::StopConditions::declare(prm);
  common::BrakeGeometry::declare(prm);

  prm.enter_subsection("Chain");
  prm.declare_entry("Coupling", "thermo-mechanical", Selection("thermo-mechanical|none"),
                    "[-] thermo-mechanical: mesh, judder without T-M, thermal FE, judder with T-M "
                    "(DTV0 + DTV_T, Eq. 16), compare, report; none: mesh and judder without T-M");
  prm.declare_entry("Figures", "true", Bool(),
                    "[-] Draw the report's PNG figures with python3/matplotlib (the CSVs are "
                    "written either way)");
  prm.leave_subsection();

  prm.enter_subsection("Coupling");
  prm.declare_entry(
      "Passes", "1", common::Patterns::Integer(1, 50),
      "[-] Passes of the thermo-mechanical loop. 1: the one-way chain (the FE driven by the "
      "judder without T-M). n >= 2: pass k >= 2 drives the FE with pass k-1's with-T-M judder "
      "history, its pad positions weighted by that history's clamp force and friction energy "
      "per disc angle (Thermal 'Coupling/Pad position weighting = history'), and reruns the "
      "judder with the new DTV_T; the passes stop when the 2nd-order DTV_T at the end changes "
      "by less than Tolerance or after n passes (docs/pipeline.md, 'Two-way coupling')");
  prm.declare_entry("Tolerance", "0.01", Double(1e-6, 1),
                    "[-] Relative change of the 2nd-order DTV_T peak-to-peak at the end of the "
                    "stop between two passes below which the passes are converged (0.01 = 1 %)");
  prm.leave_subsection();

  declare_stage(prm, "Mesh", "mesh");
  declare_stage(prm, "Thermal", "thermal");
  declare_stage(prm, "Judder", "judder");
  declare_stage(prm, "Analysis", "compare");
}

void CaseParameters::read_settings(common::ParameterHandler& prm,
                                   const std::filesystem::path& case_file,
                                   const std::vector<std::string>& sets) {
  try {
    if (!case_file.empty())
      common::parse_parameter_file(prm, case_file);
    common::apply_overrides(prm, sets);
  } catch (const common::InputError& e) {
    // "no parameter 'Analysis/Judder order' is declared": the case's stage sections hold only
    // their Parameter file and Overrides.
    std::string m = e.what();
    for (const char* stage : {"Mesh", "Thermal", "Judder", "Analysis"}) {
      const std::string key = std::string("no parameter '") + stage + "/";
      const auto at = m.find(key);
      if (at == std::string::npos)
        continue;
      const auto end = m.find('\'', at + key.size());
      const std::string entry = m.substr(at + key.size(), end - at - key.size());
      if (entry.find('/') != std::string::npos)
        continue;
      m += common::cat(
          "; in a case the ", stage, " stage's own entries go through ", stage, "/Overrides (\"",
          stage, "/Overrides=", std::string(stage) == "Analysis" ? "Analysis" : "<Section>", "/",
          entry, "=value\", its --set) or its ", stage, "/Parameter file: `brake-judder ",
          std::string(stage) == "Mesh"      ? "mesh"
          : std::string(stage) == "Thermal" ? "thermal"
          : std::string(stage) == "Judder"  ? "judder"
                                            : "compare",
          " --print-parameters` lists them");
      break;
    }
    throw common::InputError(m);
  }
}

CaseParameters CaseParameters::parse(common::ParameterHandler& prm,
                                     const std::filesystem::path& folder) {
  CaseParameters c;
  prm.enter_subsection("Case");
  c.name = common::trim(prm.get("Name"));
  c.description = prm.get("Description");
  prm.leave_subsection();
  {
    // The name is a folder under results/: one plain path component, printable.
    std::string shown;
    bool control = false;
    for (const char ch : c.name) {
      const auto u = static_cast<unsigned char>(ch);
      if (u < 0x20 || u == 0x7f) {
        control = true;
        shown += common::cat("\\x", "0123456789abcdef"[u >> 4], "0123456789abcdef"[u & 15]);
      } else {
        shown += ch;
      }
    }
    common::require(!c.name.empty() && c.name != "." && c.name != ".." &&
                        c.name.find_first_of("/\\") == std::string::npos && !control,
                    "Case/Name: '" + shown +
                        "' is not a usable case name: the results go to results/<Case/Name>, so "
                        "it must be one non-empty folder name, not '.' or '..', without '/', '\\' "
                        "or control characters");
  }

  prm.enter_subsection("Inputs");
  const std::string file = common::trim(prm.get("DTV0 file"));
  c.dtv0_harmonics = common::trim(prm.get("DTV0 harmonics"));
  c.dtv0_scale = prm.get_double("DTV0 scale");
  prm.leave_subsection();
  if (!file.empty()) {
    c.dtv0_file = file;
    if (c.dtv0_file.is_relative())
      c.dtv0_file = folder / c.dtv0_file;
    common::require_regular_file(c.dtv0_file, "Inputs/DTV0 file");
    // The file replaces the harmonics. Harmonics other than the declared default were given on
    // purpose: ignoring them would run a DTV0 the user did not ask for. (The default itself
    // cannot be told from an explicit setting of the same text; it is ignored, as documented.)
    common::require(c.dtv0_harmonics.empty() || c.dtv0_harmonics == judder_default_dtv0,
                    "Inputs/DTV0 file ('" + common::printable(file) +
                        "') and Inputs/DTV0 harmonics ('" + common::printable(c.dtv0_harmonics) +
                        "') are both given: the case has one DTV0, either measured (the file) or "
                        "as harmonics; remove one of them (an empty Inputs/DTV0 harmonics with "
                        "the file is fine)");
  } else if (!c.dtv0_harmonics.empty()) {
    (void)common::parse_harmonics(c.dtv0_harmonics, "Inputs/DTV0 harmonics"); // checks syntax
  }

  c.stop = common::StopConditions::parse(prm);
  c.brake = common::BrakeGeometry::parse(prm);

  prm.enter_subsection("Chain");
  c.thermo_mechanical = prm.get("Coupling") == "thermo-mechanical";
  c.figures = prm.get_bool("Figures");
  prm.leave_subsection();
  prm.enter_subsection("Coupling");
  c.coupling_passes = static_cast<unsigned>(prm.get_integer("Passes"));
  c.coupling_tolerance = prm.get_double("Tolerance");
  prm.leave_subsection();
  {
    // A DTV0 that is zero everywhere leaves the judder without excitation: the run without T-M
    // is a constant pressure and torque, the FE heats an axisymmetric disc (no DTV_T order to
    // feed back), and the comparison has zero excursions to relate (it would fail at the end,
    // naming no parameter). Refused before any stage; with Chain/Coupling = none (no
    // comparison) it is a warning.
    std::string zero;
    if (c.dtv0_scale == 0)
      zero = "Inputs/DTV0 scale = 0 multiplies every DTV0 amplitude by zero";
    else if (c.dtv0_file.empty()) {
      double sum = 0;
      const auto harmonics = common::parse_harmonics(c.dtv0_harmonics, "Inputs/DTV0 harmonics");
      for (const auto& h : harmonics)
        sum += std::abs(h.amplitude_um);
      // What the stages call zero (below 1e-9 um peak-to-peak, mesh and judder), after the
      // scale: Inputs/DTV0 scale = 1e-300 ran the whole chain to fail in the comparison, naming
      // no setting (ninth probe).
      const double pp = c.dtv0_scale * common::max_dtv0_peak_to_peak_um(
                                           common::FaceRunout::from_dtv_harmonics(harmonics));
      // Beyond any disc's DTV0: refused here, before a stage or the folder is touched (the mesh
      // stage refused it after an earlier run's report was gone; tenth probe).
      common::require_plausible_dtv0(
          pp,
          common::cat("Inputs/DTV0 harmonics = ", common::shown_value(c.dtv0_harmonics),
                      c.dtv0_scale != 1.0 ? common::cat(" x Inputs/DTV0 scale = ", c.dtv0_scale)
                                          : std::string()),
          "", "the amplitudes are in um and half the peak-to-peak ('2:45:0' is 90 um)");
      if (sum == 0)
        zero = c.dtv0_harmonics.empty()
                   ? "no DTV0 is given (Inputs/DTV0 file and Inputs/DTV0 harmonics are empty)"
                   : "every amplitude of Inputs/DTV0 harmonics = '" +
                         common::printable(c.dtv0_harmonics) + "' is zero";
      else if (pp < 1e-9)
        zero = common::cat("Inputs/DTV0 harmonics = ", common::shown_value(c.dtv0_harmonics),
                           " x Inputs/DTV0 scale = ", c.dtv0_scale, " give a DTV0 of ", pp,
                           " um peak-to-peak, below the 1e-9 um the stages take for zero");
    } else {
      // A measured file: the judder model is excited by the thickness variation alone
      // (common::FaceRunout::dtv_um, what judder's excitation samples at 0.05 deg), so a file
      // whose thickness inner + outer is the same at every angle of each radius (all zeros, or a
      // pure axial run-out inner = -outer) is a zero DTV0 too. Read here, so that a bad file is
      // reported before any stage runs.
      const common::FaceRunout runout = common::FaceRunout::read_csv(c.dtv0_file);
      double peak_um = 0;
      for (const double r : runout.radii_mm()) {
        const auto [lo, hi] = runout.dtv_range_um(r);
        peak_um = std::max({peak_um, -lo, hi});
      }
      // 1e-9 um: the rounding of the circumferential mean, not a measurable thickness.
      common::require_plausible_dtv0(
          c.dtv0_scale * common::max_dtv0_peak_to_peak_um(runout),
          common::cat("Inputs/DTV0 file = '", common::printable(c.dtv0_file.string()), "'",
                      c.dtv0_scale != 1.0 ? common::cat(" x Inputs/DTV0 scale = ", c.dtv0_scale)
                                          : std::string()),
          " (inner_um + outer_um over the angles of a ring, the largest of its radii)",
          "inner_um and outer_um must be in um (nm? a scaled file?)");
      if (peak_um * c.dtv0_scale < 1e-9 && peak_um >= 1e-9)
        zero =
            common::cat("Inputs/DTV0 file = '", common::printable(c.dtv0_file.string()),
                        "' x Inputs/DTV0 scale = ", c.dtv0_scale, " gives a DTV0 of at most ",
                        peak_um * c.dtv0_scale, " um, below the 1e-9 um the stages take for zero");
      else if (peak_um < 1e-9)
        zero = "Inputs/DTV0 file = '" + common::printable(c.dtv0_file.string()) +
               "' has the same thickness (inner_um + outer_um) at every angle of each of its " +
               std::to_string(runout.radii_mm().size()) +
               " radii (the judder model is excited by the thickness variation only, not by "
               "run-out)";
    }
    if (!zero.empty() && c.thermo_mechanical)
      throw common::InputError(
          zero + ": the DTV0 is zero everywhere, so nothing excites the judder and the "
                 "comparison without/with T-M has zero pressure and torque excursions to relate; "
                 "give a DTV0 (Inputs/DTV0 scale > 0, a non-zero harmonic or a DTV0 file), or "
                 "set Chain/Coupling = none for a run without excitation");
    if (!zero.empty())
      std::cerr << "warning: " << zero
                << ": the judder run has no excitation (constant pressure and torque)\n";
  }
  common::require(c.coupling_passes == 1 || c.thermo_mechanical,
                  common::cat("the case's Coupling/Passes = ", c.coupling_passes,
                              " needs Chain/Coupling = thermo-mechanical (with none there is no "
                              "thermal stage to iterate)"));

  c.mesh = parse_stage(prm, "Mesh", folder);
  c.thermal = parse_stage(prm, "Thermal", folder);
  c.judder = parse_stage(prm, "Judder", folder);
  c.analysis = parse_stage(prm, "Analysis", folder);
  return c;
}

} // namespace pipeline
