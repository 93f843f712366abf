#pragma once
// `brake-judder compare`: two runs of the same stop, without and with thermo-mechanical coupling,
// side by side; their envelopes and the T-M contributions C_u, C_l, C_a (paper Section 5.2,
// Fig. 14).
//
//   brake-judder compare [analysis.prm] --without A/timeseries.csv --with B/timeseries.csv
//                        [--output DIR] [--set "Analysis/Entry=value"] [--print-parameters]
//
// DIR (default "compare") receives: without/ and with/ (each run's analysis, run_analysis.h),
// envelopes_pressure.csv, envelopes_torque.csv, contribution_pressure.csv,
// contribution_torque.csv, comparison.json (both runs' figures and the contributions under every
// definition), parameters.prm/.json, and the PNGs of judder/scripts/plot_judder.py.
#include "common/parameters.h"
#include "judder/analysis/tm_contribution.h"
#include "judder/judder_series.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace judder::analysis {

struct Comparison {
  RunFigures without, with;
  double judder_order = 0;
  Envelope pressure_without, pressure_with, torque_without, torque_with;
  ContributionCurves pressure, torque; ///< under options.contribution
  nlohmann::json json;                 ///< what comparison.json holds
};

/// Two runs differing in their stop by more than this fraction (initial speed, line pressure)
/// are not compared; below it, and beyond the files' precision, a warning.
inline constexpr double max_stop_difference = 0.01;

/// Up-front checks of the two series that compare_runs() would otherwise accept without a word
/// (`*_name` name the files in the messages): InputError if they are not of the same stop
/// (initial speed, the line pressure P0 = pressure_bar - bpv_bar, more than max_stop_difference
/// apart; a smaller difference beyond the files' 10 digits is a warning on stderr), or if
/// options.judder_order is set and its frequency at the highest speed of a series in the
/// analysed window reaches that series' Nyquist frequency.
void require_comparable_runs(const JudderSeries& without,
                             const JudderSeries& with,
                             const AnalysisOptions& options,
                             const std::string& without_name,
                             const std::string& with_name);

/// Computes the comparison (no files). InputError for malformed series, a window without complete
/// revolutions or judder cycles, or an undeterminable judder order.
Comparison
compare_runs(const JudderSeries& without, const JudderSeries& with, const AnalysisOptions& options);

/// compare_runs() and all files listed above into out_dir.
Comparison write_comparison(const JudderSeries& without,
                            const JudderSeries& with,
                            const AnalysisOptions& options,
                            const std::filesystem::path& out_dir);

/// The compare stage as a typed API (docs/architecture.md "Stage API"): `brake-judder compare`
/// maps its command line onto CompareStage::Inputs, `brake-judder run` fills them from the two
/// judder stages, both call CompareStage::run.
struct CompareStage {
  struct Inputs {
    common::ParameterSource parameters; ///< the Analysis entries (file and overrides)
    std::filesystem::path without;      ///< timeseries.csv of the stop without T-M
    std::filesystem::path with;         ///< timeseries.csv of the stop with T-M
    std::filesystem::path output = "compare";
    bool quiet = false;
  };
  struct Outputs {
    std::filesystem::path folder;
    AnalysisOptions options; ///< the analysis options it ran with
    Comparison comparison;
  };
  static void declare_parameters(common::ParameterHandler& prm);
  static void resolve_parameters(const Inputs& in, common::ParameterHandler& prm);
  static std::string parameters_text(const Inputs& in);
  /// Reads both series (InputError naming the file), compares them, writes the folder.
  static Outputs run(const Inputs& in);
};

/// The subcommand; returns the exit status, throws common::InputError for bad input.
int compare_command(const std::vector<std::string>& args);

} // namespace judder::analysis
