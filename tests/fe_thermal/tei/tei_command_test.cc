// `brake-judder tei` in-process: documented parameters, the results folder, bad input.
#include "../../support/python_csv_check.h"
#include "tei/tei_command.h"

#include "common/errors.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

std::string capture_stdout(const std::vector<std::string>& args, int* status = nullptr) {
  std::ostringstream captured;
  auto* old = std::cout.rdbuf(captured.rdbuf());
  int rc = -1;
  try {
    rc = tei::tei_command(args);
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  if (status)
    *status = rc;
  return captured.str();
}

std::string input_error(const std::vector<std::string>& args) {
  try {
    capture_stdout(args);
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "no InputError";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(BRAKE_TEST_TMP) / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

} // namespace

TEST(TeiCommand, PrintsDocumentedParametersWithUnits) {
  const std::string p = capture_stdout({"--print-parameters"});
  for (const char* entry :
       {"subsection Materials", "subsection Disc", "subsection Lining", "Thermal conductivity",
        "[mm] Thickness 2a", "Contact fraction", "Pad model", "Last order", "Friction coefficient"})
    EXPECT_NE(p.find(entry), std::string::npos) << entry;
}

TEST(TeiCommand, WritesTheTableForOrdersOneToTwenty) {
  const fs::path out = scratch("tei-default");
  int status = -1;
  const std::string text =
      capture_stdout({"--output", out.string(), "--set", "Output/Figures=false"}, &status);
  EXPECT_EQ(status, 0);
  EXPECT_NE(text.find("symmetric (DTV)"), std::string::npos);
  for (const char* f : {"tei.csv", "summary.json", "parameters.prm", "parameters.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::istringstream csv(slurp(out / "tei.csv"));
  std::string line;
  int rows = 0;
  bool header = false;
  while (std::getline(csv, line)) {
    if (!header) { // the first line (its metadata are in tei.meta.json)
      header = true;
      EXPECT_EQ(line.rfind("order,wavenumber_1pm,wavelength_mm,sym_critical_speed_ms", 0), 0u);
      continue;
    }
    ++rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    EXPECT_EQ(line.find("inf"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 20);
  const auto meta = nlohmann::json::parse(slurp(out / "tei.meta.json"));
  EXPECT_EQ(meta["n_rows"], 20);
  EXPECT_GT(meta["properties"]["initial_sliding_speed_ms"].get<double>(), 0.0);
  const auto loads = test_support::python_csv_check(out, "tei.csv");
  if (loads.available) {
    EXPECT_EQ(loads.status, 0) << loads.log;
  }
}

TEST(TeiCommand, BadInputIsAnInputErrorNamingTheEntry) {
  const fs::path out = scratch("tei-bad");
  EXPECT_NE(input_error({"--output", out.string(), "--set", "TEI/Contact fraction=1.5"})
                .find("Contact fraction"),
            std::string::npos);
  EXPECT_NE(input_error({"--output", out.string(), "--set", "TEI/First order=5", "--set",
                         "TEI/Last order=3"})
                .find("Last order"),
            std::string::npos);
  EXPECT_NE(input_error({"--output", out.string(), "--set", "Materials/Disc/Thermal expansion=0"})
                .find("Thermal expansion"),
            std::string::npos);
  EXPECT_NE(
      input_error({"--output", out.string(), "--set", "TEI/No such entry=1"}).find("No such entry"),
      std::string::npos);
  EXPECT_NE(input_error({"--bogus"}).find("--bogus"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "tei.csv"));
}

// U4 of the hostile-input probe: Thermal expansion = 1.2e-5 (SI, where the entry is in 1e-6/K)
// ended in "neither Newton ... converged; with the disc's conductivity 52 W/(m K), diffusivity
// ...", quoting the properties that were right. Now the plausibility warning the thermal stage
// gives names the slip up front, and the failure names the expansion coefficient, the quantity
// that drives the instability.
TEST(TeiCommand, AnExpansionCoefficientInPerKelvinIsWarnedAboutAndNamedByTheFailure) {
  const fs::path out = scratch("tei-alpha-si");
  std::ostringstream err;
  auto* old = std::cerr.rdbuf(err.rdbuf());
  std::string failure = "no NumericalError";
  try {
    capture_stdout({"--quiet", "--output", out.string(), "--set", "Output/Figures=false", "--set",
                    "Materials/Disc/Thermal expansion=1.2e-5"});
  } catch (const common::NumericalError& e) {
    failure = e.what();
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  const std::string warnings = err.str();
  EXPECT_EQ(warnings.rfind("[tei] warning: Materials/Disc/Thermal expansion = 1.2e-05 x 1e-6/K", 0),
            0u)
      << warnings;
  EXPECT_NE(warnings.find("is it in 1/K? (1.2e-05 1/K = 12 x 1e-6/K)"), std::string::npos)
      << warnings;
  EXPECT_NE(failure.find("the disc's thermal expansion 1.2e-11 1/K (Materials/Disc/Thermal "
                         "expansion = 1.2e-05 x 1e-6/K)"),
            std::string::npos)
      << failure;
  EXPECT_FALSE(fs::exists(out / "tei.csv"));
}

// A disc expansion inside the plausible band (0.5 x 1e-6/K, a carbon disc's) puts the onset near
// 518 m/s, where the frequency's root search does not converge (tenth probe): the failure said
// "properties far from a brake's" of plausible ones. It now gives the bracketed onset speed and
// says the search, not the input, is at its limit.
TEST(TeiCommand, ARootSearchLimitWithPlausibleMaterialsIsNotBlamedOnThem) {
  const fs::path out = scratch("tei-alpha-low");
  std::string failure = "no NumericalError";
  try {
    capture_stdout({"--quiet", "--output", out.string(), "--set", "Output/Figures=false", "--set",
                    "Materials/Disc/Thermal expansion=0.5"});
  } catch (const common::NumericalError& e) {
    failure = e.what();
  }
  if (failure == "no NumericalError")
    GTEST_SKIP() << "the root search converged for this disc: nothing to check";
  EXPECT_NE(failure.find("m/s (bracketed by counting the unstable roots), but its frequency was "
                         "not found"),
            std::string::npos)
      << failure;
  EXPECT_NE(failure.find("a limit of the root search at such a speed, not an input error"),
            std::string::npos)
      << failure;
  EXPECT_EQ(failure.find("far from a brake's"), std::string::npos) << failure;
}

TEST(TeiCommand, ThePapersMaterialsGiveNoWarning) {
  const fs::path out = scratch("tei-paper-silent");
  std::ostringstream err;
  auto* old = std::cerr.rdbuf(err.rdbuf());
  int status = -1;
  try {
    capture_stdout({"--quiet", "--output", out.string(), "--set", "Output/Figures=false"}, &status);
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(err.str(), "");
}
