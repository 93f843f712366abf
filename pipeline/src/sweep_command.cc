#include "pipeline/sweep_command.h"

#include "pipeline/case_run.h"

#include "common/atomic_file.h"
#include "common/child_process.h"
#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "common/text.h"
#include "fe_thermal/thermal_stage.h"
#include "judder/analysis/compare_command.h"
#include "judder/judder_stage.h"
#include "mesher/mesh_stage.h"
#include "pipeline/case_parameters.h"
#include "pipeline/report_writer.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace pipeline {

namespace fs = std::filesystem;

namespace {

const char* usage =
    "usage: brake-judder sweep [case.prm|.json] [--parameter \"Section/Entry\"]\n"
    "                          [--values \"v1, v2, ...\"] [--jobs N] [--output DIR]\n"
    "                          [--set \"Section/Entry=value\"]... [--force] [--quiet]\n"
    "                          [--print-parameters] [--help]\n\n"
    "Runs `brake-judder run` once per value of one case parameter (default: Stop/Line pressure\n"
    "over the paper's 15, 25, 35, 45 bar; DTV0 amplitude: Inputs/DTV0 scale; initial speed:\n"
    "Stop/Initial speed), N cases at a time as separate processes (default 2), each in\n"
    "DIR/<case>. A stage's own entry is swept as \"<Stage>: Section/Entry\" (Stage: Mesh,\n"
    "Thermal, Judder or Analysis; appended to that stage's Overrides of the case; entries\n"
    "joined by '&' take the same value). Writes\n"
    "DIR/sweep.csv (with the FE's relative energy residual per case), sweep.json and sweep.png.\n"
    "Each case's log: DIR/<case>/run.log.\n\n"
    "examples:\n"
    "  brake-judder sweep --output out/pressures                # 15, 25, 35, 45 bar\n"
    "  brake-judder sweep --parameter \"Stop/Initial speed\" --values \"1200, 2000, 3000\" --output out/speeds\n"
    "  brake-judder sweep --parameter \"Inputs/DTV0 scale\" --values \"0.5, 1, 2\" --jobs 2 --output out/dtv0\n"
    "  brake-judder sweep --parameter \"Thermal: Materials/Disc/Thermal conductivity\" --values \"35, 52, 70\"\n"
    "  brake-judder sweep --print-parameters                    # the case parameters a sweep can vary\n";

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s)
    o += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '-';
  while (o.find("--") != std::string::npos)
    o.erase(o.find("--"), 1);
  return o;
}

double at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k))
      return std::numeric_limits<double>::quiet_NaN();
    p = &p->at(k);
  }
  return p->is_number() ? p->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// A stage's entry as the swept parameter: "Thermal: Materials/Disc/Thermal conductivity" (the
// stage, a colon, the entry of that stage's parameters). Each case then gets the entry appended
// to the stage's Overrides of the case ("Thermal/Overrides=<the case's> | <entry>=<value>").
// Several entries of the stage joined by '&' take the same value (e.g. both plate thicknesses:
// "Mesh: Disc geometry/Inboard plate thickness & Disc geometry/Outboard plate thickness").
struct StageEntry {
  std::string stage; ///< Mesh, Thermal, Judder or Analysis; empty: a case parameter
  std::vector<std::string> entries;
};

void check_stage_entry(const std::string& parameter, const std::string& stage,
                       const std::string& entry) {
  common::require(stage == "Mesh" || stage == "Thermal" || stage == "Judder" ||
                      stage == "Analysis",
                  "sweep --parameter '" + parameter + "': '" + stage +
                      "' before the colon is not a stage; expected Mesh, Thermal, Judder or "
                      "Analysis (e.g. \"Thermal: Materials/Disc/Thermal conductivity\")");
  common::require(!entry.empty() && entry.find('=') == std::string::npos &&
                      entry.find('|') == std::string::npos,
                  "sweep --parameter '" + parameter +
                      "': expected '<stage>: Section/Entry' after the colon");
  common::require(entry.rfind("Stop/", 0) != 0 && entry.rfind("Brake/", 0) != 0,
                  "sweep --parameter '" + parameter + "': " + entry +
                      " is shared by every stage; sweep the case's own '" + entry +
                      "' instead (without a stage prefix)");
}

StageEntry stage_entry_of(const std::string& parameter) {
  const std::size_t colon = parameter.find(':');
  if (colon == std::string::npos)
    return {};
  StageEntry e;
  e.stage = common::trim(parameter.substr(0, colon));
  std::istringstream list(parameter.substr(colon + 1));
  for (std::string item; std::getline(list, item, '&');)
    e.entries.push_back(common::trim(item));
  for (const std::string& entry : e.entries)
    check_stage_entry(parameter, e.stage, entry);
  return e;
}

common::DeclareParameters stage_declaration(const std::string& stage) {
  if (stage == "Mesh")
    return mesher::MeshStage::declare_parameters;
  if (stage == "Thermal")
    return fe_thermal::ThermalStage::declare_parameters;
  if (stage == "Judder")
    return judder::JudderStage::declare_parameters;
  return judder::analysis::CompareStage::declare_parameters;
}

const StageInputs& stage_inputs(const CaseParameters& c, const std::string& stage) {
  return stage == "Mesh" ? c.mesh : stage == "Thermal" ? c.thermal : stage == "Judder" ? c.judder
                                                                                      : c.analysis;
}

} // namespace

int sweep_command(const std::vector<std::string>& args) {
  const common::CommandLine cl(args, {"--output", "--set", "--parameter", "--values", "--jobs"},
                               {"--help", "--force", "--quiet", "--print-parameters"});
  // --print-parameters: the case parameters every swept run takes.
  if (const auto status =
          common::answer_help_or_print_parameters(cl, usage, CaseParameters::declare))
    return *status;
  const bool quiet = cl.flag("--quiet");
  cl.require_at_most_positional(1, usage);
  const std::string parameter = cl.value("--parameter", "Stop/Line pressure");
  const std::vector<double> values =
      common::parse_double_list(cl.value("--values", "15, 25, 35, 45"), "sweep --values");
  common::require(!values.empty(), "sweep --values: no value given");
  const std::string jobs_text = cl.value("--jobs", "2");
  // The whole text a whole number: std::stoi read a prefix, so '1e3' ran 1 process, '2x' 2
  // and '1.9' 1 without a word (ninth probe).
  int jobs = 0;
  {
    const std::string t = common::trim(jobs_text);
    if (!t.empty() && t.size() <= 2 && t.find_first_not_of("0123456789") == std::string::npos)
      jobs = std::stoi(t);
  }
  common::require(jobs >= 1 && jobs <= 64, "sweep --jobs: " + common::shown_value(jobs_text) +
                                               " is not a whole number of processes in [1, 64]");

  // Check the case file, the overrides and every value before the first process starts.
  common::ParameterHandler prm;
  CaseParameters::declare(prm);
  fs::path case_file;
  if (!cl.positional().empty()) {
    case_file = fs::absolute(cl.positional()[0]);
    common::require_regular_file(case_file, "case file");
  }
  const auto sets = cl.values("--set");
  CaseParameters::read_settings(prm, case_file, sets);
  // Each value is checked against the swept entry's declared range; the message names the sweep
  // option, not the --set it is passed as.
  const StageEntry swept = stage_entry_of(parameter);
  if (swept.stage.empty()) {
    // The sweep sets the entry for each case: a --set of it too would be set twice.
    for (const auto& s : sets)
      common::require(common::override_key(s) != common::override_key(parameter),
                      "sweep --parameter '" + common::printable(parameter) +
                          "' is also given by --set '" + common::printable(s) +
                          "': the sweep sets it for each case from --values; drop the --set");
    for (double v : values) {
      try {
        common::apply_overrides(prm, {parameter + "=" + common::cat(v)});
      } catch (const common::InputError& e) {
        throw common::InputError("sweep --parameter '" + parameter + "' with value " +
                                 common::cat(v) + " from --values: " + e.what());
      }
    }
  }
  const CaseParameters base =
      CaseParameters::parse(prm, case_file.empty() ? fs::current_path() : case_file.parent_path());
  // A stage's entry: checked against that stage's declaration, on top of the case's file and
  // overrides for the stage; the case's override text the entry is appended to.
  std::string stage_overrides;
  if (!swept.stage.empty()) {
    prm.enter_subsection(swept.stage);
    stage_overrides = common::trim(prm.get("Overrides"));
    prm.leave_subsection();
    for (double v : values) {
      try {
        common::ParameterHandler stage_prm;
        common::declare_and_apply(stage_prm, stage_declaration(swept.stage),
                                  stage_inputs(base, swept.stage));
        for (const std::string& entry : swept.entries)
          common::apply_overrides(stage_prm, {entry + "=" + common::cat(v)});
      } catch (const common::InputError& e) {
        throw common::InputError("sweep --parameter '" + parameter + "' with value " +
                                 common::cat(v) + " from --values: " + e.what());
      }
    }
  }
  // The --set that gives a case its value.
  const auto case_setting = [&](double v) {
    if (swept.stage.empty())
      return parameter + "=" + common::cat(v);
    // The case's own setting of a swept entry (its base value) gives way to the swept one:
    // dropped from the list, which may set each entry once.
    std::string list;
    for (const std::string& item :
         split_override_list(stage_overrides, swept.stage + "/Overrides")) {
      bool is_swept = false;
      for (const std::string& entry : swept.entries)
        is_swept = is_swept || common::override_key(item) == common::override_key(entry);
      if (!is_swept)
        list += (list.empty() ? "" : " | ") + item;
    }
    for (const std::string& entry : swept.entries)
      list += (list.empty() ? "" : " | ") + entry + "=" + common::cat(v);
    return swept.stage + "/Overrides=" + list;
  };
  const fs::path out = fs::absolute(
      cl.value("--output", (fs::path("results") / ("sweep-" + slug(parameter))).string()));
  // Before any case starts: the sweep folder holds no input of the cases, and it is empty or
  // an earlier sweep's (its case folders are run folders).
  common::require_output_holds_no_input(out, "sweep --output", case_inputs(base, case_file));
  // One process per sweep folder: a second `sweep` into it stops here, naming the first one.
  common::require_output_not_a_link(out, "sweep --output");
  const common::FolderLock lock(out, "sweep --output", "sweep");
  require_sweep_folder(out, "sweep --output");

  std::error_code ec;
  const std::string exe = fs::read_symlink("/proc/self/exe", ec).string();
  common::require(!ec, "sweep: cannot locate the brake-judder executable (/proc/self/exe)");

  struct Case {
    double value;
    std::string name;
    fs::path folder;
    int status = -1;
  };
  std::vector<Case> cases;
  std::map<std::string, double> seen; // case name -> value: one folder, one process per case
  for (double v : values) {
    Case c;
    c.value = v;
    c.name = base.name + "_" + slug(parameter) + "_" + common::cat(v);
    c.folder = out / c.name;
    if (const auto it = seen.find(c.name); it != seen.end())
      throw common::InputError(
          common::cat("sweep --values: ", v,
                      it->second == v ? " appears twice"
                                      : " and " + common::cat(it->second) + " name the same case",
                      " (case '", c.name,
                      "'): two processes would write one case folder; give each value once"));
    seen.emplace(c.name, v);
    cases.push_back(c);
  }
  fs::create_directories(out); // after the checks: a refused sweep leaves no folder

  // Each case is a `brake-judder run` process in its own process group (common::ChildProcess):
  // an interruption of the sweep terminates them all, and so does the sweep's death.
  std::vector<std::pair<std::size_t, std::unique_ptr<common::ChildProcess>>> running;
  std::size_t next = 0;
  while (next < cases.size() || !running.empty()) {
    while (next < cases.size() && static_cast<int>(running.size()) < jobs) {
      Case& c = cases[next];
      fs::create_directories(c.folder);
      std::vector<std::string> argv = {exe, "run"};
      if (!case_file.empty())
        argv.push_back(case_file.string());
      // The user's --set, less those the case's own settings below replace (each entry may be
      // set once): Case/Name (the case name is derived from it) and the swept stage's
      // Overrides (merged into the case's list).
      for (const auto& s : sets) {
        const std::string key = common::override_key(s);
        if (key == "Case/Name" || (!swept.stage.empty() && key == swept.stage + "/Overrides"))
          continue;
        argv.insert(argv.end(), {"--set", s});
      }
      argv.insert(argv.end(), {"--set", case_setting(c.value), "--set", "Case/Name=" + c.name,
                               "--output", c.folder.string()});
      if (cl.flag("--force"))
        argv.push_back("--force");
      if (quiet)
        argv.push_back("--quiet");
      else
        std::cerr << "[sweep] starting case " << c.name << "\n";
      common::ChildOptions o;
      o.log = c.folder / "run.log";
      running.emplace_back(next, std::make_unique<common::ChildProcess>(argv, o));
      ++next;
    }
    bool any = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      if (it->second->poll(&status)) {
        Case& c = cases[it->first];
        c.status = status;
        if (!quiet || c.status != 0)
          std::cerr << "[sweep] case " << c.name << (c.status == 0 ? " finished" : " FAILED")
                    << " (status " << c.status << "; log " << (c.folder / "run.log").string()
                    << ")\n";
        it = running.erase(it);
        any = true;
      } else {
        ++it;
      }
    }
    if (!any && !running.empty())
      ::usleep(100000);
  }

  // The summary table.
  const std::vector<std::string> header = {"value",
                                           "status",
                                           "max_bpv_without_bar",
                                           "max_bpv_with_bar",
                                           "max_btv_without_Nm",
                                           "max_btv_with_Nm",
                                           "c_pressure_max_pct",
                                           "c_torque_max_pct",
                                           "peak_temperature_C",
                                           "dtv_T2_pp_um",
                                           "energy_residual_rel",
                                           "wall_time_s"};
  std::vector<std::vector<double>> rows;
  nlohmann::json js;
  js["format"] = "brake-judder-sweep/1";
  js["parameter"] = parameter;
  int n_failed = 0;
  for (const auto& c : cases) {
    nlohmann::json s;
    if (c.status == 0) {
      std::ifstream in(c.folder / "summary.json");
      try {
        s = nlohmann::json::parse(in);
      } catch (const std::exception&) {
      }
    }
    n_failed += c.status != 0;
    rows.push_back({c.value, static_cast<double>(c.status),
                    at(s, {"figures", "without_tm", "max_bpv_bar"}),
                    at(s, {"figures", "with_tm", "max_bpv_bar"}),
                    at(s, {"figures", "without_tm", "max_btv_Nm"}),
                    at(s, {"figures", "with_tm", "max_btv_Nm"}),
                    at(s, {"figures", "contribution_pressure_max_pct"}),
                    at(s, {"figures", "contribution_torque_max_pct"}),
                    at(s, {"figures", "thermal", "peak_surface_temperature_C"}),
                    at(s, {"figures", "thermal", "final_dtv_T_second_order_peak_to_peak_um"}),
                    // The FE's energy balance: residual / heat input over the stop.
                    at(s, {"figures", "thermal", "energy_J", "residual"}) /
                        at(s, {"figures", "thermal", "energy_J", "heat_in"}),
                    at(s, {"wall_time_s"})});
    js["cases"].push_back({{"value", c.value},
                           {"name", c.name},
                           {"folder", c.folder.string()},
                           {"status", c.status}});
  }
  common::write_csv(out / "sweep.csv", header, rows,
                    common::CsvMetadata({"brake-judder sweep over " + parameter,
                                         "value: the swept parameter's value; status: exit status "
                                         "of the case (cases and folders in sweep.json)"},
                                        {{"parameter", parameter}}));
  common::write_file_atomically(out / "sweep.json", [&](std::ostream& os) {
    os << js.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
  if (base.figures && !common::run_plot_script(pipeline_script_folder() / "plot_report.py",
                                               {"sweep", out.string()}))
    std::cerr << "[sweep] warning: sweep.png not drawn (python3-matplotlib missing)\n";
  if (!quiet)
    std::cerr << "[sweep] " << cases.size() - n_failed << " of " << cases.size()
              << " cases finished; table " << (out / "sweep.csv").string() << "\n";
  if (n_failed > 0) {
    std::string names;
    for (const auto& c : cases)
      if (c.status != 0)
        names += " " + c.name;
    throw common::InputError(common::cat("sweep: ", n_failed, " case(s) failed:", names,
                                         " (see run.log in each case folder)"));
  }
  return 0;
}

} // namespace pipeline
