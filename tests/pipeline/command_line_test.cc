// The executable's command line: --version, -h/--help on every subcommand, --quiet everywhere.
#include "closeloop/close_loop_command.h"
#include "closeloop/synth_command.h"
#include "common/errors.h"
#include "common/parameters.h"
#include "fe_thermal/thermal_stage.h"
#include "judder/analysis/compare_command.h"
#include "judder/judder_stage.h"
#include "mesher/mesh_command.h"
#include "pipeline/case_parameters.h"
#include "pipeline_test_support.h"
#include "tei/tei_parameters.h"

#include "common/parameter_handler.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace pipeline_test;

TEST(CommandLine, VersionPrintsTheProjectVersionAndTheCommit) {
  const Result r = run_command_line("--version", "cli/version");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_TRUE(std::regex_search(
      r.log,
      std::regex(
          R"(^brake-judder [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]{7,}|unknown)(\+changes)?\)\n$)")))
      << r.log;
}

TEST(CommandLine, EverySubcommandAnswersDashHWithItsUsage) {
  for (const std::string c :
       {"mesh", "thermal", "judder", "compare", "run", "sweep", "synth", "close-loop", "tei"}) {
    const Result r = run_command_line(c + " -h", "cli/help-" + c);
    EXPECT_EQ(r.status, 0) << c << ": " << r.log;
    EXPECT_NE(r.log.find("usage: brake-judder " + c), std::string::npos) << c << ": " << r.log;
  }
}

// The lines after "examples:" up to the end of the help text.
std::vector<std::string> example_lines(const std::string& help) {
  std::vector<std::string> out;
  const std::size_t at = help.find("\nexamples:\n");
  if (at == std::string::npos)
    return out;
  std::istringstream in(help.substr(at + 11));
  for (std::string line; std::getline(in, line);)
    if (!line.empty())
      out.push_back(line);
  return out;
}

// True when `--print-parameters` of a command has the entry "A/B/Entry": subsections A, B
// entered in this order (each `subsection X` at the depth of its path) and `set Entry` in B.
bool has_entry(const std::string& printed, const std::string& path) {
  std::vector<std::string> parts;
  std::istringstream p(path);
  for (std::string part; std::getline(p, part, '/');)
    parts.push_back(part);
  std::istringstream in(printed);
  std::vector<std::string> stack;
  for (std::string line; std::getline(in, line);) {
    const std::size_t b = line.find_first_not_of(' ');
    if (b == std::string::npos || line[b] == '#')
      continue;
    const std::string t = line.substr(b);
    if (t.rfind("subsection ", 0) == 0)
      stack.push_back(t.substr(11));
    else if (t == "end" && !stack.empty())
      stack.pop_back();
    else if (t.rfind("set ", 0) == 0) {
      std::string name = t.substr(4, t.find('=') - 4);
      name.erase(name.find_last_not_of(' ') + 1);
      std::vector<std::string> here = stack;
      here.push_back(name);
      if (here == parts)
        return true;
    }
  }
  return false;
}

// Every subcommand's help ends with examples of its own command line: they use only options its
// usage names and only parameters it declares (a renamed option or entry breaks this test).
TEST(CommandLine, EverySubcommandsHelpHasExamplesThatUseItsOwnOptionsAndParameters) {
  const std::regex option(R"((^|\s)(--[a-z][a-z-]*))");
  const std::regex set_entry(R"re(--set "([^"=]+)=)re");
  const std::regex set_value(R"re(--set "([^"]+)")re");
  // Each command's parameter declaration: an example's --set must also pass its value's check.
  const std::map<std::string, std::function<void(common::ParameterHandler&)>> declare = {
      {"mesh", mesher::declare_mesh_parameters},
      {"thermal", fe_thermal::ThermalStage::declare_parameters},
      {"judder", judder::JudderStage::declare_parameters},
      {"compare", judder::analysis::CompareStage::declare_parameters},
      {"run", pipeline::CaseParameters::declare},
      {"sweep", pipeline::CaseParameters::declare},
      {"synth", closeloop::declare_synth_parameters},
      {"close-loop", closeloop::declare_close_loop_parameters},
      {"tei", tei::TeiParameters::declare}};
  for (const std::string c :
       {"mesh", "thermal", "judder", "compare", "run", "sweep", "synth", "close-loop", "tei"}) {
    const Result h = run_command_line(c + " --help", "cli/examples-help-" + c);
    ASSERT_EQ(h.status, 0) << c << ": " << h.log;
    const std::string synopsis = h.log.substr(0, h.log.find("\n\n"));
    const auto examples = example_lines(h.log);
    EXPECT_GE(examples.size(), 2u) << c << ": no 'examples:' section with two lines\n" << h.log;
    const Result p = run_command_line(c + " --print-parameters", "cli/examples-prm-" + c);
    ASSERT_EQ(p.status, 0) << c << ": " << p.log;
    for (const auto& e : examples) {
      EXPECT_NE(e.find("brake-judder " + c), std::string::npos) << c << ": example '" << e << "'";
      const std::string cmd = e.substr(0, e.find("  #")); // without the trailing comment
      for (std::sregex_iterator it(cmd.begin(), cmd.end(), option), end; it != end; ++it) {
        const std::string o = (*it)[2];
        EXPECT_NE(synopsis.find(o), std::string::npos)
            << c << ": example '" << e << "' uses " << o << ", which the usage does not name";
      }
      for (std::sregex_iterator it(cmd.begin(), cmd.end(), set_entry), end; it != end; ++it)
        EXPECT_TRUE(has_entry(p.log, (*it)[1]))
            << c << ": example '" << e << "' sets '" << (*it)[1]
            << "', which --print-parameters does not declare";
      for (std::sregex_iterator it(cmd.begin(), cmd.end(), set_value), end; it != end; ++it) {
        common::ParameterHandler prm;
        declare.at(c)(prm);
        EXPECT_NO_THROW(common::apply_overrides(prm, {(*it)[1]}))
            << c << ": example '" << e << "': --set \"" << (*it)[1] << "\" is refused";
      }
    }
  }
}

TEST(CommandLine, SweepPrintsTheCaseParametersItSweeps) {
  const Result r = run_command_line("sweep --print-parameters", "cli/sweep-parameters");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_NE(r.log.find("set Line pressure"), std::string::npos) << r.log;
}

TEST(CommandLine, QuietJudderAndMeshPrintNothingAndStillWriteTheirResults) {
  const Result j = run_subcommand("judder", "cli/judder-quiet", " --quiet");
  EXPECT_EQ(j.status, 0) << j.log;
  EXPECT_EQ(j.log, "") << "judder --quiet printed something";
  EXPECT_TRUE(fs::exists(folder("cli/judder-quiet/timeseries.csv")));
  if (python_has_matplotlib()) {
    EXPECT_TRUE(fs::exists(folder("cli/judder-quiet/analysis/fig12_time.png")));
  }
  EXPECT_FALSE(fs::exists(folder("cli/judder-quiet/analysis/plot.log")));

  const Result m = run_subcommand("mesh", "cli/mesh-quiet",
                                  std::string(" '") + BRAKE_SOURCE_DIR +
                                      "/meshes/paper-disc-coarse.prm' --quiet");
  EXPECT_EQ(m.status, 0) << m.log;
  EXPECT_EQ(m.log, "") << "mesh --quiet printed something";
  EXPECT_TRUE(fs::exists(folder("cli/mesh-quiet/disc.msh")));
}

// The executable users call does not load deal.II, MPI, VTK or Gmsh (docs/architecture.md,
// "Start-up and MPI"); the FE part next to it does, and answers the commands it is given.
std::string shared_libraries_of(const std::string& exe) {
  const std::string log = folder("cli/ldd.log").string();
  fs::create_directories(folder("cli"));
  const int rc = std::system(("ldd '" + exe + "' > '" + log + "' 2>&1").c_str());
  EXPECT_EQ(rc, 0) << slurp(log);
  return slurp(log);
}

TEST(CommandLine, TheSerialExecutableLoadsNoFeLibraryAndTheFePartDoes) {
  const std::string front = shared_libraries_of(BRAKE_JUDDER_EXE);
  for (const char* lib : {"libdeal", "libmpi", "libvtk", "libgmsh", "libpetsc", "libtrilinos",
                          "libp4est", "libboost"})
    EXPECT_EQ(front.find(lib), std::string::npos) << lib << " in\n" << front;
  const fs::path fe = fs::path(BRAKE_JUDDER_EXE).parent_path() / "brake-judder-fe";
  const std::string back = shared_libraries_of(fe.string());
  for (const char* lib : {"libdeal", "libmpi", "libgmsh"})
    EXPECT_NE(back.find(lib), std::string::npos) << lib << " not in\n" << back;
}

TEST(CommandLine, TheFeCommandsAnswerThroughTheSerialExecutableAsTheFePartDoes) {
  const fs::path fe = fs::path(BRAKE_JUDDER_EXE).parent_path() / "brake-judder-fe";
  for (const std::string c : {"mesh", "thermal", "run", "sweep", "judder"}) {
    const Result front = run_command_line(c + " --print-parameters", "cli/front-" + c);
    const std::string log = folder("cli/fe-" + c + ".log").string();
    const int rc =
        std::system((fe.string() + " " + c + " --print-parameters > '" + log + "' 2>&1").c_str());
    EXPECT_EQ(front.status, 0) << c << ": " << front.log;
    EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 0) << c;
    EXPECT_EQ(front.log, slurp(log)) << c;
    EXPECT_NE(front.log.find("# Listing of Parameters"), std::string::npos) << c;
  }
  // An input error of an FE command comes back with the FE part's message and status.
  const Result bad = run_command_line("thermal --bogus", "cli/front-thermal-bogus");
  EXPECT_EQ(bad.status, 2) << bad.log;
  EXPECT_NE(bad.log.find("brake-judder thermal: error:"), std::string::npos) << bad.log;
}

} // namespace
