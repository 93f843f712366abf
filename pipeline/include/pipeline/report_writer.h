#pragma once
// The report of one case run: report/report.md (GitHub-readable Markdown) with PNG figures, and
// the key figures as JSON (the content of the run's summary.json).
//
// The table sets every number the paper reports (NOTES §1) beside ours, with the relative
// deviation and whether our number is calibrated (an input was fitted to it) or predicted. For a
// predicted with-T-M row that misses by more than 15 %, the report traces the cause from the run's
// own numbers: the FE's 2nd-order DTV_T against the DTV_T the paper's with-T-M BPV would need
// given this run's measured BPV-per-um gain (NOTES §3).
#include "pipeline/case_parameters.h"
#include "pipeline/stage_runner.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace pipeline {

class ReportWriter {
public:
  ReportWriter(const CaseParameters& parameters, std::filesystem::path run_folder);

  /// Reads the stages' summaries, draws figures (if enabled; a missing python3/matplotlib is a
  /// warning), writes report/report.md and returns the summary JSON. InputError if a stage's
  /// summary is missing or malformed.
  nlohmann::json write(const std::vector<StageOutcome>& stages, double elapsed_s) const;

  /// The two-way loop's result: the last pass's thermal and with-T-M judder folders (relative to
  /// the run folder; the report's with-T-M and thermal numbers come from them), the per-pass
  /// table (summary.json's coupling_passes) and the loop's outcome in words. Without the call:
  /// thermal/ and judder/with_tm/, no pass table.
  void set_coupling_passes(std::filesystem::path thermal_folder,
                           std::filesystem::path with_tm_folder,
                           nlohmann::json passes,
                           std::string status);

private:
  const CaseParameters& p_;
  std::filesystem::path out_;
  std::filesystem::path thermal_folder_ = "thermal", with_tm_folder_ = "judder/with_tm";
  nlohmann::json passes_ = nlohmann::json::array();
  std::string coupling_status_;
};

/// The folder of the pipeline's python/pvpython scripts (BRAKE_PIPELINE_SCRIPTS, the source
/// tree's pipeline/scripts, or <exe>/../share/brake-judder).
std::filesystem::path pipeline_script_folder();

} // namespace pipeline
