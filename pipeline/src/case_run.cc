#include "pipeline/case_run.h"

#include "common/atomic_file.h"
#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/face_runout.h"
#include "common/file_input_checks.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "fe_thermal/thermal_stage.h"
#include "judder/analysis/compare_command.h"
#include "judder/judder_stage.h"
#include "mesher/mesh_stage.h"
#include "pipeline/coupling_status.h"
#include "pipeline/report_writer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

namespace pipeline {

namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  common::require(in.good(), "cannot read '" + file.string() + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw common::InputError("'" + file.string() + "' is not valid JSON: " + e.what());
  }
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Every regular file of `folder` (not recursive) by name with its contents: the copies of a
// run's input files (small: parameter files and a dtv0.csv). Empty for a missing folder.
std::map<std::string, std::string> folder_texts(const fs::path& folder) {
  std::map<std::string, std::string> texts;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec))
    if (it->is_regular_file(ec))
      texts[it->path().filename().string()] = read_text(it->path());
  return texts;
}

// The parameters a stage runs with, as its fingerprint sees them: quiet or not is not an input.
template <typename Stage>
std::string fingerprinted_parameters(typename Stage::Inputs in) {
  in.quiet = false;
  return Stage::parameters_text(in);
}

// A StageSpec calling Stage::run on `in` (with the runner's quiet flag).
template <typename Stage>
StageSpec stage_spec(const std::string& name, const typename Stage::Inputs& in) {
  StageSpec s;
  s.name = name;
  s.folder = in.output;
  try {
    s.parameters = fingerprinted_parameters<Stage>(in);
  } catch (const common::InputError& e) {
    throw common::InputError("stage '" + name + "' failed: " + e.what());
  }
  s.run = [in](bool quiet) {
    typename Stage::Inputs q = in;
    q.quiet = q.quiet || quiet;
    (void)Stage::run(q);
  };
  return s;
}

} // namespace

CaseRun::CaseRun(CaseParameters parameters,
                 std::string case_text,
                 fs::path output,
                 bool force,
                 std::ostream& log)
    : p_(std::move(parameters))
    , case_text_(std::move(case_text))
    , out_(std::move(output))
    , log_(log)
    , runner_(executable_version(), force, log) {}

// The run reads copies of its input files inside the results folder, so that the folder alone
// reproduces the run (and a later edit of the original file is seen as a changed input only
// when the case is run again).
void CaseRun::prepare_inputs() {
  const fs::path in = out_ / "inputs";
  const auto copy = [&](const StageInputs& s, const std::string& stem) {
    StageInputs c = s;
    if (!s.file.empty()) {
      c.file = in / (stem + s.file.extension().string());
      const std::string text = read_text(s.file);
      common::write_file_atomically(c.file, [&](std::ostream& os) { os << text; });
    }
    return c;
  };
  mesh_ = copy(p_.mesh, "mesh");
  thermal_ = copy(p_.thermal, "thermal");
  judder_ = copy(p_.judder, "judder");
  analysis_ = copy(p_.analysis, "analysis");

  if (!p_.dtv0_file.empty()) {
    // The user's file is checked by the reader itself first, so that a bad file is reported
    // under its own name, not as the copy the stages read.
    (void)common::FaceRunout::read_csv(p_.dtv0_file);
    // DTV0 scale applies to both faces' values: the run-out, hence DTV0, scales with it.
    common::CsvTable t = common::read_csv(p_.dtv0_file);
    for (const char* col : {"inner_um", "outer_um"}) {
      const std::size_t j = t.column(col);
      for (auto& row : t.rows)
        row[j] *= p_.dtv0_scale;
    }
    // The four columns of the format (a user's further columns may have any name).
    const std::vector<std::string> columns = {"angle_deg", "radius_mm", "inner_um", "outer_um"};
    std::vector<std::vector<double>> rows;
    for (const auto& row : t.rows) {
      rows.emplace_back();
      for (const auto& c : columns)
        rows.back().push_back(row[t.column(c)]);
    }
    common::CsvMetadata meta(
        t.comments, {{"source_file", p_.dtv0_file.string()}, {"dtv0_scale", p_.dtv0_scale}});
    meta.description.push_back(
        common::cat("copied by brake-judder run from ", p_.dtv0_file.string(),
                    ", values scaled by Inputs/DTV0 scale = ", p_.dtv0_scale));
    const fs::path copy_path = in / "dtv0.csv";
    common::write_csv(copy_path, columns, rows, meta, 12);
    dtv0_ = common::Dtv0Input::from_file(copy_path);
    // The stages' warnings name the case's setting, not the copy (probes 4 and 5).
    dtv0_.origin = p_.dtv0_scale == 1.0
                       ? common::cat("Inputs/DTV0 file = '", p_.dtv0_file.string(), "'")
                       : common::cat("Inputs/DTV0 file = '", p_.dtv0_file.string(),
                                     "' x Inputs/DTV0 scale = ", p_.dtv0_scale);
  } else if (!p_.dtv0_harmonics.empty()) {
    std::ostringstream os;
    os.precision(12);
    const auto h = common::parse_harmonics(p_.dtv0_harmonics, "Inputs/DTV0 harmonics");
    for (std::size_t i = 0; i < h.size(); ++i)
      os << (i ? "; " : "") << h[i].order << ":" << h[i].amplitude_um * p_.dtv0_scale << ":"
         << h[i].phase_deg;
    dtv0_ = common::Dtv0Input::from_harmonics(os.str());
    // How a stage names it when its own parameters contradict it (mesh, judder).
    dtv0_.origin =
        p_.dtv0_scale == 1.0
            ? common::cat("Inputs/DTV0 harmonics = '", common::printable(p_.dtv0_harmonics), "'")
            : common::cat("Inputs/DTV0 harmonics = '", common::printable(p_.dtv0_harmonics),
                          "' x Inputs/DTV0 scale = ", p_.dtv0_scale);
  } else {
    dtv0_ = common::Dtv0Input::none();
    dtv0_.origin = "Inputs/DTV0 file and Inputs/DTV0 harmonics (both empty)";
  }
}

StageOutcome CaseRun::run_dtv0_stage(const StageSpec& spec) {
  // The mesh and judder stages' messages name their own entries (Face run-out/..., Excitation/
  // DTV0 ...) or the copy inputs/dtv0.csv, all set from the case's Inputs: say which case setting
  // that is, so that the user knows what to change.
  try {
    return runner_.run(spec);
  } catch (const common::InputError& e) {
    throw common::InputError(with_dtv0_setting(e.what()));
  }
}

std::string CaseRun::with_dtv0_setting(std::string m) const {
  const bool from_file = dtv0_.source == common::Dtv0Input::Source::file;
  if (m.find("Excitation/DTV0") != std::string::npos ||
      m.find("Face run-out") != std::string::npos ||
      (from_file && m.find(dtv0_.file.string()) != std::string::npos))
    m += " [" + case_dtv0_setting() + "]";
  return m;
}

std::string CaseRun::case_dtv0_setting() const {
  return p_.dtv0_file.empty()
             ? common::cat("the case's Inputs/DTV0 harmonics = '", p_.dtv0_harmonics,
                           "' times Inputs/DTV0 scale = ", p_.dtv0_scale)
             : common::cat("the case's Inputs/DTV0 file = '", p_.dtv0_file.string(),
                           "' times Inputs/DTV0 scale = ", p_.dtv0_scale);
}

// Every stage's parameters resolved before the first stage runs: an unknown entry or a bad
// value in Judder/, Thermal/ or Analysis/Overrides failed only when that stage started, after
// the mesh (and the judder, and the FE) had run. The paths the stages will be given are named,
// not read; the stages resolve their parameters again when they run, with the real ones.
void CaseRun::precheck_later_stages() const {
  const auto check = [](const std::string& name, auto resolve) {
    try {
      resolve();
    } catch (const common::InputError& e) {
      throw common::InputError("stage '" + name +
                               "' (its parameters, checked before any stage runs): " + e.what());
    }
  };
  mesher::MeshStage::Inputs mesh_in;
  mesh_in.parameters = mesh_;
  mesh_in.brake = p_.brake;
  mesh_in.dtv0 = dtv0_;
  mesh_in.output = out_ / "mesh";
  try {
    check("mesh", [&] { (void)fingerprinted_parameters<mesher::MeshStage>(mesh_in); });
  } catch (const common::InputError& e) {
    throw common::InputError(with_dtv0_setting(e.what()));
  }
  judder::JudderStage::Inputs j;
  j.parameters = judder_;
  j.stop = p_.stop;
  j.brake = p_.brake;
  j.dtv0 = dtv0_;
  j.thermal_table = fs::path(); // the judder without T-M
  j.output = out_ / "judder" / "without_tm";
  try {
    check("judder (without T-M)", [&] { (void)fingerprinted_parameters<judder::JudderStage>(j); });
  } catch (const common::InputError& e) {
    throw common::InputError(with_dtv0_setting(e.what()));
  }
  if (!p_.thermo_mechanical)
    return;
  fe_thermal::ThermalStage::Inputs th;
  th.parameters = thermal_;
  th.stop = p_.stop;
  th.brake = p_.brake;
  th.mesh = out_ / "mesh" / "disc.msh";
  th.history = j.output / "timeseries.csv";
  th.thermo_mechanical = true;
  th.output = out_ / "thermal";
  check("thermal", [&] { (void)fingerprinted_parameters<fe_thermal::ThermalStage>(th); });
  judder::analysis::CompareStage::Inputs cmp;
  cmp.parameters = analysis_;
  cmp.without = j.output / "timeseries.csv";
  cmp.with = out_ / "judder" / "with_tm" / "timeseries.csv";
  cmp.output = out_ / "compare";
  check("compare", [&] { (void)fingerprinted_parameters<judder::analysis::CompareStage>(cmp); });
}

// A rerun into the folder of an earlier run with other settings (an edited case, another --set):
// the record written next describes the new settings, while the earlier summary.json and
// report/ describe the old ones until this run's replace them. A rerun that failed or was
// interrupted left the two side by side (ninth probe: parameters.prm said Judder order = 3 beside
// the order-2 report). They go first, when the settings differ; the stage folders stay (each
// holds its own parameters and is reused where its inputs match).
void CaseRun::retire_results_of_other_settings(const common::ParameterHandler& used,
                                               bool inputs_changed) const {
  const bool has_results = fs::exists(out_ / "summary.json") || fs::exists(out_ / "report");
  if (!has_results)
    return;
  std::ostringstream now;
  used.print_parameters(now, common::ParameterHandler::ShortPRM);
  const bool same = !inputs_changed && fs::exists(out_ / "original.prm") &&
                    fs::exists(out_ / "parameters.prm") &&
                    read_text(out_ / "original.prm") == case_text_ &&
                    read_text(out_ / "parameters.prm") == now.str();
  if (same)
    return;
  // Said under --quiet too: results are removed.
  std::cerr
      << "[run] the settings " << (inputs_changed ? "or input files " : "")
      << "differ from those of the earlier run in " << out_.string()
      << ": its summary.json and report/ are removed before the new settings are recorded (its "
         "finished stages are kept, and reused where their inputs match)\n";
  fs::remove(out_ / "summary.json");
  fs::remove_all(out_ / "report");
  fs::remove(out_ / "report-figures.log");
}

nlohmann::json CaseRun::run(const common::ParameterHandler& used) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(out_);
  // The stages' inputs are copied and every stage's parameters checked before anything of an
  // earlier run is touched: a command refused for its parameters leaves that run as it was
  // (tenth probe: a typo in Judder/Overrides removed a finished run's report). Then the earlier
  // results of other settings go, and the new settings are recorded.
  const auto inputs_before = folder_texts(out_ / "inputs");
  prepare_inputs();
  precheck_later_stages();
  // An edited DTV0 file or stage parameter file, the settings' text unchanged, is another run
  // too (tenth probe: an interrupted rerun left the new inputs/ and mesh/ beside the old report).
  retire_results_of_other_settings(used, inputs_before != folder_texts(out_ / "inputs"));
  common::write_file_atomically(out_ / "original.prm", [&](std::ostream& os) { os << case_text_; });
  common::write_used_parameters(used, out_, "parameters");

  std::vector<StageOutcome> outcomes;
  // The files a stage reads: its parameter file and the given ones (their contents enter its
  // fingerprint; its parameters text names them).
  const auto files_of = [](const StageInputs& s, std::vector<fs::path> more) {
    if (!s.file.empty())
      more.insert(more.begin(), s.file);
    return more;
  };
  std::vector<fs::path> dtv_files;
  if (dtv0_.source == common::Dtv0Input::Source::file)
    dtv_files.push_back(dtv0_.file);

  // 1. Mesh: the paper's disc with DTV0 on its faces (the FE stage sees the run-out).
  mesher::MeshStage::Inputs mesh_in;
  mesh_in.parameters = mesh_;
  mesh_in.brake = p_.brake;
  mesh_in.dtv0 = dtv0_;
  mesh_in.output = out_ / "mesh";
  StageSpec mesh = stage_spec<mesher::MeshStage>("mesh", mesh_in);
  mesh.input_files = files_of(mesh_, dtv_files);
  mesh.outputs = {"disc.msh", "mesh_report.json", "parameters.prm"};
  outcomes.push_back(run_dtv0_stage(mesh));

  // 2. Judder without T-M: DTV0 only. Its speed/pressure/friction history drives the FE stage.
  const auto judder_spec = [&](const std::string& name, const fs::path& folder,
                               const fs::path& dtvT) {
    judder::JudderStage::Inputs in;
    in.parameters = judder_;
    in.stop = p_.stop;
    in.brake = p_.brake;
    in.dtv0 = dtv0_;
    in.thermal_table = dtvT; // empty: without T-M
    in.output = folder;
    StageSpec j = stage_spec<judder::JudderStage>(name, in);
    std::vector<fs::path> files = dtv_files;
    if (!dtvT.empty())
      files.push_back(dtvT);
    j.input_files = files_of(judder_, files);
    j.outputs = {"timeseries.csv", "summary.json", "parameters.prm"};
    return j;
  };
  const fs::path without_dir = out_ / "judder" / "without_tm";
  const fs::path with_dir = out_ / "judder" / "with_tm";
  outcomes.push_back(run_dtv0_stage(judder_spec("judder (without T-M)", without_dir, {})));

  // The two-way loop's record: one entry per pass (summary.json's coupling_passes).
  nlohmann::json passes = nlohmann::json::array();
  std::string loop_status;
  fs::path last_thermal_dir, last_with_dir;
  if (p_.thermo_mechanical) {
    // 3./4. Pass 1: the thermal FE over the without-T-M stop, then the judder with T-M
    // (DTV0 + DTV_T, Eq. 16). Pass k >= 2 (Coupling/Passes): the FE driven by pass k-1's with-T-M
    // history with its pad positions weighted by that history (the judder's phase-locked
    // pressure and torque variation enters the heat input per disc angle), then the judder with
    // the new DTV_T; until the final 2nd-order DTV_T changes by less than the tolerance.
    const std::size_t mesh_outcome = 0;
    std::size_t history_outcome = 1; // the stage whose timeseries drives the next FE
    fs::path history_dir = without_dir;
    double previous_dtv = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> changes;
    for (unsigned pass = 1; pass <= p_.coupling_passes; ++pass) {
      const std::string tag = pass == 1 ? "" : common::cat(" pass ", pass);
      const fs::path thermal_dir =
          pass == 1 ? out_ / "thermal" : out_ / common::cat("thermal_pass", pass);
      const fs::path with_pass_dir =
          pass == 1 ? with_dir : out_ / "judder" / common::cat("with_tm_pass", pass);
      if (p_.coupling_passes > 1)
        log_ << common::cat("[run] ---- coupling pass ", pass, " of at most ", p_.coupling_passes,
                            pass == 1 ? ": thermal FE on the judder without T-M"
                                      : ": thermal FE on the judder with T-M of pass " +
                                            std::to_string(pass - 1) +
                                            " (pad positions weighted by its history)",
                            " ----\n");
      const nlohmann::json js = read_json(history_dir / "summary.json");
      fe_thermal::ThermalStage::Inputs th_in;
      th_in.parameters = thermal_;
      th_in.stop = p_.stop;
      th_in.brake = p_.brake;
      th_in.mesh = mesh_in.output / "disc.msh";
      th_in.history = history_dir / "timeseries.csv";
      // A Thermal/Overrides Stop entry the stop contradicts is named against that history (the
      // eighth probe read the bare intermediate file as the project's own fault).
      th_in.history_origin =
          pass == 1 ? "the stop of this run's judder stage without T-M, which run gives the "
                      "thermal stage: the case's Stop entries set it"
                    : common::cat("the stop of this run's judder stage with T-M of pass ", pass - 1,
                                  ", which run gives the thermal stage: the case's Stop entries "
                                  "set it");
      th_in.stop_time_s = js.at("run").at("stop_time_s").get<double>();
      th_in.thermo_mechanical = true;
      if (pass >= 2)
        th_in.history_weighting = true; // pass 1 keeps the thermal parameters' (default uniform)
      th_in.output = thermal_dir;
      StageSpec th = stage_spec<fe_thermal::ThermalStage>("thermal" + tag, th_in);
      th.input_files = files_of(thermal_, {*th_in.mesh, *th_in.history});
      th.upstream_fingerprints = {outcomes[mesh_outcome].fingerprint,
                                  outcomes[history_outcome].fingerprint};
      th.outputs = {"dtvT.csv",   "summary.json", "sensors.csv",
                    "energy.csv", "thermal.pvd",  "parameters.prm"};
      outcomes.push_back(runner_.run(th));
      const StageOutcome th_out = outcomes.back();

      StageSpec jw =
          judder_spec("judder (with T-M)" + tag, with_pass_dir, th_in.output / "dtvT.csv");
      jw.upstream_fingerprints = {th_out.fingerprint};
      outcomes.push_back(run_dtv0_stage(jw));
      const StageOutcome& jw_out = outcomes.back();
      history_outcome = outcomes.size() - 1;
      history_dir = with_pass_dir;
      last_thermal_dir = thermal_dir;
      last_with_dir = with_pass_dir;

      // The pass's figures: the FE's final 2nd-order DTV_T, the judder's max BPV/BTV.
      const nlohmann::json ths = read_json(thermal_dir / "summary.json");
      const nlohmann::json jws = read_json(with_pass_dir / "summary.json");
      const nlohmann::json fig = jws.value("figures", nlohmann::json::object());
      const double dtv = ths.at("final_dtv_T_second_order_peak_to_peak_um").get<double>();
      const auto number = [](const nlohmann::json& j, const char* key) {
        return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>()
                                                        : std::numeric_limits<double>::quiet_NaN();
      };
      const double cost = (th_out.reused ? th_out.run_elapsed_s : th_out.elapsed_s) +
                          (jw_out.reused ? jw_out.run_elapsed_s : jw_out.elapsed_s);
      nlohmann::json row = {
          {"pass", pass},
          {"thermal_folder", fs::relative(thermal_dir, out_).string()},
          {"judder_folder", fs::relative(with_pass_dir, out_).string()},
          {"pad_position_weighting",
           ths.value("pad_position_weighting", nlohmann::json::object()).value("mode", "uniform")},
          {"final_dtv_T_second_order_peak_to_peak_um", dtv},
          {"max_bpv_bar", number(fig, "max_bpv_bar")},
          {"max_btv_Nm", number(fig, "max_btv_Nm")},
          {"stop_time_s", jws.at("run").at("stop_time_s")},
          {"wall_time_s", cost},
          {"reused", th_out.reused && jw_out.reused},
          {"relative_change", nullptr}};
      if (pass >= 2) {
        // Relative change of the final 2nd-order DTV_T against the previous pass.
        const double change = coupling_change(previous_dtv, dtv);
        changes.push_back(change);
        row["relative_change"] =
            std::isfinite(change) ? nlohmann::json(change) : nlohmann::json("inf");
      }
      passes.push_back(row);
      if (p_.coupling_passes > 1)
        log_ << common::cat(
            "[run] coupling pass ", pass, ": DTV_T 2nd order at the end ", dtv, " um pp, max BPV ",
            row["max_bpv_bar"].dump(), " bar, max BTV ", row["max_btv_Nm"].dump(), " N m",
            pass >= 2 ? common::cat(", change ", 100 * changes.back(), " %") : std::string(), ", ",
            cost, " s\n");
      previous_dtv = dtv;
      if (coupling_converged(changes, p_.coupling_tolerance))
        break;
    }
    loop_status = coupling_status(changes, p_.coupling_passes, p_.coupling_tolerance);
    if (p_.coupling_passes > 1)
      log_ << "[run] coupling: " << loop_status << "\n";

    // 5. Compare: envelopes and T-M contributions (Section 5.2, Fig. 14), of the last pass.
    judder::analysis::CompareStage::Inputs cmp_in;
    cmp_in.parameters = analysis_;
    cmp_in.without = without_dir / "timeseries.csv";
    cmp_in.with = last_with_dir / "timeseries.csv";
    cmp_in.output = out_ / "compare";
    StageSpec cmp = stage_spec<judder::analysis::CompareStage>("compare", cmp_in);
    cmp.input_files = files_of(analysis_, {cmp_in.without, cmp_in.with});
    cmp.outputs = {"comparison.json", "contribution_pressure.csv", "contribution_torque.csv"};
    try {
      outcomes.push_back(runner_.run(cmp));
    } catch (const common::InputError& e) {
      // Runs without excursions to relate: a DTV0 that is no zero the case check refuses (below
      // 1e-9 um) but too small for the written series to vary (tenth probe: 2:1e-9:0 failed here
      // naming no setting).
      std::string m = e.what();
      if (m.find("no grid point where the contribution is defined") != std::string::npos)
        m += " [" + case_dtv0_setting() +
             ": a DTV0 too small to excite the judder? the judder warns below 0.1 um "
             "peak-to-peak]";
      throw common::InputError(m);
    }
  }

  // 6. Report (always redone: cheap, and it reads every stage's current results).
  log_ << "[run] ---- report ----\n";
  const auto r0 = std::chrono::steady_clock::now();
  ReportWriter report(p_, out_);
  if (p_.thermo_mechanical)
    report.set_coupling_passes(fs::relative(last_thermal_dir, out_),
                               fs::relative(last_with_dir, out_), passes, loop_status);
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json summary = report.write(outcomes, total_s);
  const double report_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
  summary["stages"]["report"] = {{"reused", false}, {"elapsed_s", report_s}};
  summary["wall_time_s"] = total_s + report_s;
  common::write_file_atomically(out_ / "summary.json", [&](std::ostream& os) {
    os << summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
  log_ << common::cat("[run] done in ", total_s + report_s,
                      " s; report: ", (out_ / "report" / "report.md").string(), "\n");
  return summary;
}

std::vector<common::CommandInput> case_inputs(const CaseParameters& p,
                                              const fs::path& case_file) {
  return {{"the case file", case_file},
          {"the case's Inputs/DTV0 file", p.dtv0_file},
          {"the case's Mesh/Parameter file", p.mesh.file},
          {"the case's Thermal/Parameter file", p.thermal.file},
          {"the case's Judder/Parameter file", p.judder.file},
          {"the case's Analysis/Parameter file", p.analysis.file}};
}

namespace {

// Is `name` (an entry at the top of a folder) one that `run` or its sweep writes there?
bool run_entry(const std::string& name, bool is_folder) {
  if (name.find(".tmp-") != std::string::npos)
    return true; // a staging folder or an atomic write's temporary (of this tool's pid)
  if (!is_folder)
    return name == "original.prm" || name == "parameters.prm" || name == "parameters.json" ||
           name == "summary.json" || name == "report-figures.log" || name == "run.log";
  std::string stem = name;
  const std::string cp = ".checkpoint";
  if (stem.size() > cp.size() && stem.compare(stem.size() - cp.size(), cp.size(), cp) == 0)
    stem.resize(stem.size() - cp.size());
  if (stem == "thermal")
    return true;
  if (stem.rfind("thermal_pass", 0) == 0 && stem.size() > 12 &&
      stem.find_first_not_of("0123456789", 12) == std::string::npos)
    return true;
  return name == "inputs" || name == "mesh" || name == "judder" || name == "compare" ||
         name == "report";
}

std::vector<std::string> foreign_entries(const fs::path& folder,
                                         const std::function<bool(const fs::directory_entry&)>& own) {
  std::vector<std::string> foreign;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec))
    if (!own(*it))
      foreign.push_back(it->path().filename().string() + (it->is_directory(ec) ? "/" : ""));
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

bool is_run_folder_entry(const fs::directory_entry& e) {
  std::error_code ec;
  return run_entry(e.path().filename().string(), e.is_directory(ec));
}

void require_folder_of(const fs::path& folder,
                       const std::string& what,
                       const std::string& kind,
                       const std::function<bool(const fs::directory_entry&)>& own) {
  std::error_code ec;
  const auto st = fs::status(folder, ec);
  if (!fs::exists(st))
    return;
  common::require(fs::is_directory(st),
                  what + " '" + folder.string() + "' exists and is not a folder");
  const auto foreign = foreign_entries(folder, own);
  if (foreign.empty())
    return;
  std::string names;
  for (std::size_t i = 0; i < foreign.size() && i < 3; ++i)
    names += (i ? ", '" : "'") + foreign[i] + "'";
  if (foreign.size() > 3)
    names += common::cat(" and ", foreign.size() - 3, " more");
  // Another command's results (its manifest says which): named as such, as the other commands
  // name them (seventh probe: "files that brake-judder did not write" for a judder folder).
  if (const std::string owner = common::output_folder_command(folder); !owner.empty())
    throw common::InputError(what + " '" + folder.string() + "' holds the results of " + owner +
                             " (its " + common::OutputFolder::manifest_name + " record; " + names +
                             "), not " + kind +
                             ": the results would be mixed with them; choose a new or empty "
                             "folder for --output, or remove that folder first");
  throw common::InputError(what + " '" + folder.string() + "' is not empty and not " + kind +
                           ": it holds files that brake-judder did not write there (" + names +
                           "); the results would be mixed with them and a rerun replaces its "
                           "folders; choose a new or empty folder, or move those files");
}

} // namespace

void require_run_folder(const fs::path& folder, const std::string& what) {
  require_folder_of(folder, what, "a folder of an earlier `run`", is_run_folder_entry);
}

void require_sweep_folder(const fs::path& folder, const std::string& what) {
  require_folder_of(folder, what, "a folder of an earlier `sweep`",
                    [](const fs::directory_entry& e) {
                      std::error_code ec;
                      const std::string name = e.path().filename().string();
                      if (name.find(".tmp-") != std::string::npos)
                        return true;
                      if (!e.is_directory(ec))
                        return name == "sweep.csv" || name == "sweep.meta.json" ||
                               name == "sweep.json" || name == "sweep.png";
                      // A case folder: a run folder itself.
                      return foreign_entries(e.path(), is_run_folder_entry).empty();
                    });
}

int run_command(const std::vector<std::string>& args) {
  static const char* usage =
      "usage: brake-judder run [case.prm|.json] [--output DIR] [--set \"Section/Entry=value\"]...\n"
      "                        [--force] [--quiet] [--print-parameters] [--help]\n\n"
      "Runs the whole chain on one case: mesh -> judder without T-M -> thermal FE (T-M coupling)\n"
      "-> judder with T-M (DTV0 + DTV_T) -> compare -> report. Without a case file: the embedded\n"
      "default (the paper's disc, 45 bar, 1200 rpm, 50 C, calibrated DTV0). Results in DIR\n"
      "(default results/<Case/Name>): new, empty or an earlier run's folder (anything else is\n"
      "refused); finished stages whose inputs are unchanged are reused\n"
      "(--force reruns everything). Stage parameters: Mesh|Thermal|Judder|Analysis/Overrides,\n"
      "e.g. --set \"Judder/Overrides=Output/Sample rate=1000 | Integrator/Maximum step=1e-3\".\n"
      "Two-way coupling (FE <-> judder with T-M until DTV_T settles): --set "
      "'Coupling/Passes=4'.\n\n"
      "examples:\n"
      "  brake-judder run --output out/default          # the paper's 45 bar / 1200 rpm stop\n"
      "  brake-judder run --set \"Stop/Line pressure=35\" --output out/35bar\n"
      "  brake-judder run --set \"Coupling/Passes=4\" --output out/two-way   # two-way coupling\n"
      "  brake-judder run --set \"Judder/Overrides=Output/Sample rate=1000\" --output out/1kHz\n"
      "  brake-judder run --print-parameters > case.prm && brake-judder run case.prm --force\n";
  const common::CommandLine cl(args, {"--output", "--set"},
                               {"--print-parameters", "--help", "--force", "--quiet"});
  if (const auto status =
          common::answer_help_or_print_parameters(cl, usage, CaseParameters::declare))
    return *status;
  common::ParameterHandler prm;
  CaseParameters::declare(prm);
  cl.require_at_most_positional(1, usage);
  std::string case_text;
  fs::path case_folder = fs::current_path();
  if (!cl.positional().empty()) {
    const fs::path file = cl.positional()[0];
    common::require_regular_file(file, "case file");
    case_text = read_text(file);
    case_folder = file.parent_path().empty() ? fs::current_path() : file.parent_path();
  } else {
    case_text = "# brake-judder run: the embedded default case (no case file given)\n";
  }
  const auto sets = cl.values("--set");
  CaseParameters::read_settings(
      prm, cl.positional().empty() ? fs::path() : fs::path(cl.positional()[0]), sets);
  if (!sets.empty()) {
    case_text += "\n# command-line overrides (--set):\n";
    for (const auto& s : sets)
      case_text += "#   " + s + "\n";
  }
  const CaseParameters p = CaseParameters::parse(prm, case_folder);
  const fs::path out = cl.value("--output", (fs::path("results") / p.name).string());
  // Before any work: the run folder holds no input, and it is empty or an earlier run's.
  common::require_output_holds_no_input(
      out, "run --output",
      case_inputs(p, cl.positional().empty() ? fs::path() : fs::path(cl.positional()[0])));
  common::require_output_not_a_link(out, "run --output");
  // One process per run folder: a second `run` into it stops here, naming the first one.
  const common::FolderLock lock(out, "run --output", "run");
  require_run_folder(out, "run --output");
  // --quiet: no progress lines of the chain or its stages; warnings and errors still appear.
  std::ostream null_stream(nullptr);
  CaseRun run(p, case_text, out, cl.flag("--force"), cl.flag("--quiet") ? null_stream : std::cerr);
  run.set_quiet(cl.flag("--quiet"));
  (void)run.run(prm);
  return 0;
}

} // namespace pipeline
