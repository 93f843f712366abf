// The typed stage API (docs/architecture.md "Stage API"): the quantities every stage shares are
// declared once (common/stop_conditions.h) and carried as typed fields; the pipeline and the
// close-loop set stage inputs through the stages' Inputs structs, not through entry strings.
#include "closeloop/close_loop_command.h"
#include "closeloop/synth_command.h"
#include "common/parameters.h"
#include "common/stop_conditions.h"
#include "fe_thermal/thermal_stage.h"
#include "judder/judder_stage.h"
#include "mesher/mesh_stage.h"
#include "pipeline/case_parameters.h"
#include "pipeline_test_support.h"
#include "tei/tei_parameters.h"

#include "common/parameter_handler.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <regex>

namespace {

using namespace pipeline_test;
using Declare = std::function<void(common::ParameterHandler&)>;

struct Shared {
  const char* section;
  const char* entry;
  const char* below; ///< just outside the range (refused)
  const char* low;   ///< the range's ends (accepted)
  const char* high;
  const char* above;
};
const Shared shared[] = {{"Stop", "Line pressure", "0.09", "0.1", "500", "501"},
                         {"Stop", "Initial speed", "0.9", "1", "30000", "30001"},
                         {"Stop", "Initial disc temperature", "-51", "-50", "800", "801"},
                         {"Brake", "Effective radius", "0.9", "1", "2000", "2001"},
                         {"Brake", "Piston area", "9e-7", "1e-6", "1", "1.1"},
                         {"Brake", "Pad inner radius", "0.9", "1", "2000", "2001"},
                         {"Brake", "Pad outer radius", "0.9", "1", "2000", "2001"}};

bool accepts(common::ParameterHandler& prm, const Shared& s, const char* value) {
  prm.enter_subsection(s.section);
  bool ok = true;
  try {
    prm.set(s.entry, value);
  } catch (const common::InputError&) {
    ok = false;
  }
  prm.leave_subsection();
  return ok;
}

std::string get(common::ParameterHandler& prm, const Shared& s) {
  prm.enter_subsection(s.section);
  const std::string v = prm.get(s.entry);
  prm.leave_subsection();
  return v;
}

TEST(StageApi, EveryStageSeesTheSharedQuantitiesWithOneDefaultAndOneRange) {
  common::ParameterHandler reference;
  common::StopConditions::declare(reference);
  common::BrakeGeometry::declare(reference);
  const std::vector<std::pair<std::string, Declare>> stages = {
      {"judder", judder::JudderStage::declare_parameters},
      {"thermal", fe_thermal::ThermalStage::declare_parameters},
      {"tei", tei::TeiParameters::declare},
      {"synth", closeloop::declare_synth_parameters},
      {"close-loop", closeloop::declare_close_loop_parameters},
      {"run", pipeline::CaseParameters::declare}};
  for (const auto& [name, declare] : stages) {
    common::ParameterHandler prm;
    declare(prm);
    for (const Shared& s : shared) {
      SCOPED_TRACE(name + ": " + s.section + "/" + s.entry);
      ASSERT_NO_THROW((void)get(prm, s));
      EXPECT_EQ(get(prm, s), get(reference, s));
      EXPECT_FALSE(accepts(prm, s, s.below));
      EXPECT_TRUE(accepts(prm, s, s.low));
      EXPECT_TRUE(accepts(prm, s, s.high));
      EXPECT_FALSE(accepts(prm, s, s.above));
    }
  }
  // The mesher needs only the brake geometry (R_e and the pad edges are node circles): the stop
  // conditions do not enter its parameters, so that a pressure sweep reuses the mesh.
  common::ParameterHandler mesh;
  mesher::MeshStage::declare_parameters(mesh);
  for (const Shared& s : shared)
    if (std::string(s.section) == "Brake") {
      EXPECT_EQ(get(mesh, s), get(reference, s)) << s.entry;
    }
  const std::string mesh_text = common::parameters_as_text(mesh);
  EXPECT_EQ(mesh_text.find("Line pressure"), std::string::npos) << mesh_text;
  EXPECT_NE(mesh_text.find("Effective radius"), std::string::npos) << mesh_text;
}

// The project's C++ sources (not the tests).
std::vector<fs::path> sources(const std::vector<std::string>& folders) {
  std::vector<fs::path> files;
  for (const auto& f : folders)
    for (const auto& e : fs::recursive_directory_iterator(fs::path(BRAKE_SOURCE_DIR) / f))
      if (e.is_regular_file() && (e.path().extension() == ".cc" || e.path().extension() == ".h"))
        files.push_back(e.path());
  return files;
}

TEST(StageApi, EachSharedQuantityIsDeclaredOnceInTheSource) {
  const auto files = sources({"common", "mesher", "judder", "fe_thermal", "closeloop", "pipeline"});
  ASSERT_GT(files.size(), 50u);
  for (const char* name :
       {"Line pressure", "Initial speed", "Initial disc temperature", "Initial temperature",
        "Effective radius", "Piston area", "Pad inner radius", "Pad outer radius"}) {
    std::vector<std::string> where;
    const std::string needle = std::string("declare_entry(\"") + name + "\"";
    for (const auto& f : files) {
      const std::string text = slurp(f);
      for (auto p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1))
        where.push_back(fs::relative(f, BRAKE_SOURCE_DIR).string());
    }
    const std::vector<std::string> expected =
        std::string(name) == "Initial temperature"
            ? std::vector<std::string>{}
            : std::vector<std::string>{"common/src/stop_conditions.cc"};
    EXPECT_EQ(where, expected) << name;
  }
}

TEST(StageApi, ThePipelineAndTheCloseLoopSetNoStageEntryByName) {
  // A stage input written as "Section/Entry=value" text in the pipeline or the close-loop would
  // be a second way into the stage, unchecked by the compiler: they fill the Inputs structs.
  // A string literal opens with an unescaped quote; an escaped one (\") is inside a literal's
  // text, e.g. a usage example `--set \"Stop/Line pressure=35\"`, which is documentation. A
  // message quoting an entry's value writes "Stop/Line pressure = 45" (spaces round '='): an
  // override is written without them.
  const std::regex entry_string(
      "(^|[^\\\\])\"(Stop|Brake|Excitation|Mesh|Time stepping|Coupling|Face "
      "run-out|Output|Integrator|"
      "Caliper|Geometry|Friction|Analysis|Pad contact|Materials|Disc geometry|Mesh resolution)/"
      "[^\"=]*[^\" =]=");
  // The pattern itself: a literal that sets an entry is found, an example inside a text is not.
  EXPECT_TRUE(std::regex_search(std::string(R"(o.push_back("Stop/Line pressure=" + v);)"),
                                entry_string));
  EXPECT_FALSE(std::regex_search(std::string(R"("  run --set \"Stop/Line pressure=35\"\n")"),
                                 entry_string));
  EXPECT_FALSE(
      std::regex_search(std::string(R"(cat("Stop/Maximum duration = ", t, " s"))"), entry_string));
  for (const auto& f : sources({"pipeline", "closeloop"})) {
    const std::string text = slurp(f);
    std::smatch m;
    EXPECT_FALSE(std::regex_search(text, m, entry_string))
        << fs::relative(f, BRAKE_SOURCE_DIR).string() << ": " << m.str();
  }
}

TEST(StageApiRun, TheCommandLineAndTheTypedInputsGiveTheSameParameters) {
  // `judder --set Stop/Initial speed=300` and Inputs{stop.initial_speed_rpm = 300}: one stage,
  // two ways in, the same resolved parameters (what parameters.prm holds).
  const auto r = run_subcommand("judder", "stage-api-judder",
                                " --quiet --set 'Stop/Initial speed=300' --set 'Output/Write "
                                "analysis=false'");
  ASSERT_EQ(r.status, 0) << r.log;
  judder::JudderStage::Inputs in;
  in.stop.initial_speed_rpm = 300;
  in.parameters.overrides = {"Output/Write analysis=false"};
  in.quiet = true;
  common::ParameterHandler written;
  judder::JudderStage::declare_parameters(written);
  common::parse_parameter_file(written, folder("stage-api-judder") / "parameters.prm");
  EXPECT_EQ(common::parameters_as_text(written), judder::JudderStage::parameters_text(in));
  in.stop.initial_speed_rpm = 301;
  EXPECT_NE(common::parameters_as_text(written), judder::JudderStage::parameters_text(in));
}

TEST(StageApiRun, RunRefusesAStageFileThatContradictsTheCasesStopConditions) {
  const auto r =
      run_subcommand("run", "stage-api-conflict",
                     short_case_args({{"Judder/Overrides", "Stop/Line pressure=30"}}) + " --quiet");
  EXPECT_EQ(r.status, 2) << r.log;
  for (const char* s : {"judder", "Stop/Line pressure = 30", "Stop/Line pressure = 45", "case"})
    EXPECT_NE(r.log.find(s), std::string::npos) << s << " in " << r.log;
}

TEST(StageApiRun, TheCasesStopAndBrakeReachEveryStageItRuns) {
  const fs::path out = folder("stage-api-run");
  const auto r = run_command_line("run --output '" + out.string() + "'" + short_case_args() +
                                      " --quiet --set 'Stop/Line pressure=40' --set "
                                      "'Brake/Effective radius=97' --set 'Chain/Figures=false'",
                                  "stage-api-run");
  ASSERT_EQ(r.status, 0) << r.log;
  const auto read = [&](const fs::path& prm_file, const Declare& declare) {
    auto prm = std::make_unique<common::ParameterHandler>();
    declare(*prm);
    common::parse_parameter_file(*prm, prm_file);
    return prm;
  };
  for (const auto& [stage, declare] : std::vector<std::pair<std::string, Declare>>{
           {"judder/without_tm", judder::JudderStage::declare_parameters},
           {"judder/with_tm", judder::JudderStage::declare_parameters},
           {"thermal", fe_thermal::ThermalStage::declare_parameters}}) {
    auto prm = read(out / stage / "parameters.prm", declare);
    EXPECT_EQ(common::StopConditions::parse(*prm).line_pressure_bar, 40) << stage;
    EXPECT_EQ(common::StopConditions::parse(*prm).initial_speed_rpm, 300) << stage;
    EXPECT_EQ(common::BrakeGeometry::parse(*prm).effective_radius_mm, 97) << stage;
  }
  auto mesh = read(out / "mesh" / "parameters.prm", mesher::MeshStage::declare_parameters);
  EXPECT_EQ(common::BrakeGeometry::parse(*mesh).effective_radius_mm, 97);
  const auto report = json_of(out / "mesh" / "mesh_report.json");
  EXPECT_DOUBLE_EQ(report.at("effective_radius_mm").get<double>(), 97.0);
  // The judder's torque arm is the case's R_e: M_b = 2 mu P s R_e (the summary's inputs say so).
  const auto summary = json_of(out / "judder" / "without_tm" / "summary.json");
  EXPECT_EQ(summary.at("inputs").at("line_pressure_bar").get<double>(), 40);
}

} // namespace
