// The parameters.json a command writes beside its results is accepted back by that command and
// means the same parameters (docs/formats.md, "Parameter files"). deal.II 9.4 demangles JSON
// keys ("_5f" -> "_"), so names with an underscore ("Table y_s", "Radial divisions ring inside
// R_e", "FE reference DTV_T amplitude") came back as other names and mesh, judder and close-loop
// refused their own parameters.json.
#include "closeloop/close_loop_command.h"
#include "closeloop/synth_command.h"
#include "common/parameters.h"
#include "fe_thermal/thermal_problem.h"
#include "judder/analysis/run_analysis.h"
#include "judder/judder_command.h"
#include "mesher/mesh_command.h"
#include "pipeline/case_parameters.h"
#include "pipeline_test_support.h"

#include "common/parameter_handler.h"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

namespace {

using namespace pipeline_test;
using Declare = std::function<void(common::ParameterHandler&)>;

std::string short_prm(const common::ParameterHandler& prm) {
  std::ostringstream os;
  prm.print_parameters(os, common::ParameterHandler::ShortPRM);
  return os.str();
}

// Declares a command's parameters, moves the given entries off their defaults, writes
// parameters.prm/.json as the command does, reads the .json into a fresh handler: same values.
void expect_round_trip(const std::string& name,
                       const Declare& declare,
                       const std::vector<std::string>& changes) {
  common::ParameterHandler written;
  declare(written);
  const std::string defaults = short_prm(written);
  common::apply_overrides(written, changes);
  if (!changes.empty()) {
    ASSERT_NE(short_prm(written), defaults) << name << ": the changes did not change anything";
  }
  const fs::path dir = folder("parameters-json/" + name);
  fs::create_directories(dir);
  common::write_used_parameters(written, dir, "parameters");

  common::ParameterHandler read;
  declare(read);
  ASSERT_NO_THROW(common::parse_parameter_file(read, dir / "parameters.json"))
      << name << ": its own parameters.json is refused";
  EXPECT_EQ(short_prm(read), short_prm(written)) << name;
  common::ParameterHandler from_prm;
  declare(from_prm);
  common::parse_parameter_file(from_prm, dir / "parameters.prm");
  EXPECT_EQ(short_prm(from_prm), short_prm(written)) << name << " (.prm)";
}

TEST(ParametersJson, MeshReadsItsOwnParametersJsonIncludingTheNamesWithUnderscores) {
  expect_round_trip("mesh", mesher::declare_mesh_parameters,
                    {"Mesh resolution/Radial divisions ring inside R_e=5",
                     "Mesh resolution/Radial divisions ring outside R_e=3"});
}

TEST(ParametersJson, JudderReadsItsOwnParametersJsonIncludingTableYs) {
  expect_round_trip("judder", judder::declare_judder_parameters,
                    {"Friction/Table y_s=0.31, 0.30, 0.29, 0.28", "Stop/Line pressure=30"});
}

TEST(ParametersJson, CompareReadsItsOwnParametersJson) {
  expect_round_trip("compare", judder::analysis::AnalysisOptions::declare_parameters,
                    {"Analysis/Judder order=3"});
}

TEST(ParametersJson, ThermalReadsItsOwnParametersJson) {
  expect_round_trip("thermal", fe_thermal::ThermalProblem::declare_parameters,
                    {"Time stepping/Time step=0.02"});
}

TEST(ParametersJson, SynthReadsItsOwnParametersJson) {
  expect_round_trip("synth", closeloop::declare_synth_parameters,
                    {"Friction/Table y_s=0.31, 0.30, 0.29, 0.28"});
}

TEST(ParametersJson, CloseLoopReadsItsOwnParametersJsonIncludingTheFeReferenceDtvT) {
  expect_round_trip(
      "close-loop", closeloop::declare_close_loop_parameters,
      {"Close loop/FE reference DTV_T amplitude=2.5", "Friction/Table y_s=0.31, 0.30, 0.29, 0.28"});
}

TEST(ParametersJson, RunAndSweepReadTheirOwnParametersJson) {
  expect_round_trip("run", pipeline::CaseParameters::declare, {"Stop/Line pressure=30"});
}

// The parameters.prm/.json a default judder run wrote with deal.II's ParameterHandler (commit
// 32592e6, tests/common/data/dealii-9.4/judder-default-run) are read by today's judder with
// every value as written. (That the writer gives deal.II's bytes is DealiiFiles.* in
// tests/common.)
TEST(ParametersJson, TheFilesADealiiJudderRunWroteAreReadWithTheSameValues) {
  const std::string dir =
      std::string(BRAKE_SOURCE_DIR) + "/tests/common/data/dealii-9.4/judder-default-run/";
  const std::string written = slurp(dir + "parameters.prm");
  // The values by path, from the file's own lines (a reader independent of the one tested).
  std::vector<std::pair<std::string, std::string>> expected;
  std::vector<std::string> path;
  std::istringstream in(written);
  for (std::string line; std::getline(in, line);) {
    const auto t = line.substr(line.find_first_not_of(' '));
    if (t.rfind("subsection ", 0) == 0)
      path.push_back(t.substr(11));
    else if (t == "end")
      path.pop_back();
    else if (t.rfind("set ", 0) == 0) {
      const auto eq = t.find(" = ");
      auto name = t.substr(4, eq - 4);
      name.erase(name.find_last_not_of(' ') + 1);
      std::string p;
      for (const auto& s : path)
        p += s + "/";
      expected.emplace_back(p + name, t.substr(eq + 3));
    }
  }
  ASSERT_EQ(expected.size(), 90u); // the entries judder declared at 32592e6
  for (const char* name : {"parameters.prm", "parameters.json"}) {
    common::ParameterHandler prm;
    judder::declare_judder_parameters(prm);
    common::parse_parameter_file(prm, dir + name);
    for (const auto& [entry, value] : expected) {
      std::size_t depth = 0;
      std::istringstream ps(entry);
      std::vector<std::string> parts;
      for (std::string part; std::getline(ps, part, '/');)
        parts.push_back(part);
      for (; depth + 1 < parts.size(); ++depth)
        prm.enter_subsection(parts[depth]);
      EXPECT_EQ(prm.get(parts.back()), value) << name << ": " << entry;
      for (; depth > 0; --depth)
        prm.leave_subsection();
    }
  }
}

// End to end: a judder run's parameters.json, given back to judder, gives the same run.
TEST(ParametersJson, AJudderRunFromItsOwnParametersJsonRepeatsTheRun) {
  const std::string quick =
      " --quiet --set 'Analysis/Write PNG=false' --set 'Friction/Table y_s=0.31, 0.30, 0.29, 0.28'";
  const Result first = run_subcommand("judder", "parameters-json/judder-first", quick);
  ASSERT_EQ(first.status, 0) << first.log;
  const fs::path json = folder("parameters-json/judder-first/parameters.json");
  const Result again =
      run_subcommand("judder", "parameters-json/judder-again",
                     " '" + json.string() + "' --quiet --set 'Analysis/Write PNG=false'");
  ASSERT_EQ(again.status, 0) << again.log;
  EXPECT_EQ(slurp(folder("parameters-json/judder-again/parameters.prm")),
            slurp(folder("parameters-json/judder-first/parameters.prm")));
  const auto a = json_of(folder("parameters-json/judder-first/summary.json"));
  const auto b = json_of(folder("parameters-json/judder-again/summary.json"));
  EXPECT_EQ(a.at("run").at("stop_time_s"), b.at("run").at("stop_time_s"));
  EXPECT_EQ(a.at("run").at("friction_work_J"), b.at("run").at("friction_work_J"));
}

} // namespace
