#pragma once
// One case through the whole chain (paper Sections 3-5):
//
//   mesh -> judder without T-M (DTV0 only) -> thermal FE (driven by that run's speed, pressure and
//   friction history; thermo-mechanical coupling) -> judder with T-M (DTV0 + DTV_T, Eq. 16)
//   -> compare (envelopes, C_u, C_l, C_a) -> report
//
// and, with Coupling/Passes = n >= 2, passes k = 2..n of (thermal FE driven by pass k-1's with-T-M
// judder history, pad positions weighted by it -> judder with T-M) until the final 2nd-order
// DTV_T changes by less than Coupling/Tolerance (docs/pipeline.md "Two-way coupling"),
// into one results folder:
//   original.prm            the case file as given (or the embedded default)
//   parameters.prm/.json    every case entry as used
//   inputs/                 copies of the files the case refers to (the run reads these)
//   mesh/ thermal/ judder/without_tm/ judder/with_tm/ compare/   one folder per stage, each
//                           with the stage's own parameters.prm/.json and stage.json
//   thermal_pass<k>/ judder/with_tm_pass<k>/   the passes k >= 2 (Coupling/Passes >= 2)
//   report/report.md + PNGs, summary.json (key figures, per-stage wall-clock)
// Finished stages whose inputs did not change are reused (StageRunner).
#include "common/face_runout.h"
#include "pipeline/case_parameters.h"
#include "pipeline/stage_runner.h"

#include <nlohmann/json.hpp>

#include "common/output_folder.h"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace pipeline {

class CaseRun {
public:
  /// case_text: the case file's text as given (written to original.prm).
  CaseRun(CaseParameters parameters,
          std::string case_text,
          std::filesystem::path output,
          bool force,
          std::ostream& log);

  /// Runs the chain; returns summary.json's content. Stage failures propagate as the
  /// StageRunner's errors (naming the stage); earlier stages' folders stay intact.
  nlohmann::json run(const common::ParameterHandler& used_parameters);
  /// The stages run with --quiet (StageRunner::set_quiet).
  void set_quiet(bool quiet) { runner_.set_quiet(quiet); }

private:
  void prepare_inputs();
  /// runner_.run(spec), a DTV0 error annotated with the case setting it came from.
  StageOutcome run_dtv0_stage(const StageSpec& spec);
  /// A stage's message about its DTV0 entries, with the case setting they come from appended.
  std::string with_dtv0_setting(std::string message) const;
  /// "the case's Inputs/DTV0 harmonics = '...' (or file = '...') times Inputs/DTV0 scale = s".
  std::string case_dtv0_setting() const;
  /// Resolves the parameters of the stages after the mesh before any stage runs (InputError
  /// naming the stage and the entry).
  void precheck_later_stages() const;
  /// Removes an earlier run's summary.json and report/ from the folder when `used` or the case
  /// text differ from the record it left (parameters.prm, original.prm).
  void retire_results_of_other_settings(const common::ParameterHandler& used,
                                        bool inputs_changed) const;

  CaseParameters p_;
  std::string case_text_;
  std::filesystem::path out_;
  std::ostream& log_;
  StageRunner runner_;
  common::Dtv0Input dtv0_; ///< the case's DTV0, scaled: inputs/dtv0.csv or harmonics
  StageInputs mesh_, thermal_, judder_, analysis_; ///< with parameter files copied to inputs/
};

/// The inputs of a case (case file, Inputs/DTV0 file, the stages' parameter files), for
/// common::require_output_holds_no_input.
std::vector<common::CommandInput> case_inputs(const CaseParameters& p,
                                              const std::filesystem::path& case_file);

/// InputError unless `folder` may take a run's results: absent, empty, or a run folder (every
/// entry one `run` writes: original.prm, parameters.*, summary.json, inputs/, mesh/, judder/,
/// thermal*/, compare/, report/, the sweep's run.log, temporaries). A rerun reuses the finished
/// stages of its own folder; any other folder is refused, naming the foreign entries. what:
/// the option ("run --output").
void require_run_folder(const std::filesystem::path& folder, const std::string& what);

/// The same for a sweep's folder: sweep.csv (+ .meta.json), sweep.json, sweep.png, temporaries
/// and run folders (its cases).
void require_sweep_folder(const std::filesystem::path& folder, const std::string& what);

/// `brake-judder run [case.prm|.json] [--output DIR] [--set "S/E=v"]... [--force]
///  [--print-parameters]`; returns the exit status.
int run_command(const std::vector<std::string>& args);

} // namespace pipeline
