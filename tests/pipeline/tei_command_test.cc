// `brake-judder tei` through the executable: registered, its exit status on bad input, and its
// material and stop defaults equal to the thermal stage's (the TEI library declares them
// separately because it does not link the FE: fe_thermal/tei/include/tei/tei_parameters.h).
#include "pipeline_test_support.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

using namespace pipeline_test;

namespace {

// "Section/Sub/Entry" -> value of a printed parameter file.
std::map<std::string, std::string> entries(const std::string& prm) {
  std::map<std::string, std::string> out;
  std::vector<std::string> path;
  std::istringstream in(prm);
  std::string line;
  auto trim = [](std::string s) {
    const auto a = s.find_first_not_of(" \t");
    const auto b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (t.rfind("subsection ", 0) == 0)
      path.push_back(trim(t.substr(11)));
    else if (t == "end" && !path.empty())
      path.pop_back();
    else if (t.rfind("set ", 0) == 0) {
      const auto eq = t.find('=');
      std::string key;
      for (const auto& p : path)
        key += p + "/";
      out[key + trim(t.substr(4, eq - 4))] = trim(t.substr(eq + 1));
    }
  }
  return out;
}

Result run(const std::string& args, const std::string& name) {
  const fs::path log = folder(name + ".log");
  fs::create_directories(log.parent_path());
  const int rc = std::system(
      (std::string(BRAKE_JUDDER_EXE) + " " + args + " > '" + log.string() + "' 2>&1").c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(log)};
}

} // namespace

TEST(TeiExecutable, MaterialAndStopDefaultsEqualTheThermalStages) {
  const Result t = run("tei --print-parameters", "tei-prm");
  const Result th = run("thermal --print-parameters", "thermal-prm");
  ASSERT_EQ(t.status, 0) << t.log;
  ASSERT_EQ(th.status, 0) << th.log;
  const auto a = entries(t.log), b = entries(th.log);
  const std::vector<std::pair<std::string, std::string>> same = {
      {"Stop/Initial speed", "Stop/Initial speed"},
      {"Stop/Stop duration", "Stop/Stop duration"},
      {"Stop/Friction coefficient", "Stop/Friction coefficient"},
      {"Geometry/Lining thickness", "Pad contact/Lining thickness"},
      {"Brake/Effective radius", "Brake/Effective radius"}};
  for (const auto& [tei_key, thermal_key] : same) {
    ASSERT_TRUE(a.count(tei_key)) << tei_key;
    ASSERT_TRUE(b.count(thermal_key)) << thermal_key;
    EXPECT_DOUBLE_EQ(std::stod(a.at(tei_key)), std::stod(b.at(thermal_key))) << tei_key;
  }
  for (const char* part : {"Disc", "Lining"})
    for (const char* e : {"Density", "Poisson ratio", "Young modulus", "Specific heat",
                          "Thermal conductivity", "Thermal expansion"}) {
      const std::string key = std::string("Materials/") + part + "/" + e;
      ASSERT_TRUE(a.count(key) && b.count(key)) << key;
      EXPECT_DOUBLE_EQ(std::stod(a.at(key)), std::stod(b.at(key))) << key;
    }
}

TEST(TeiExecutable, IsListedAndExitsWithStatusTwoOnBadInput) {
  const Result help = run("--help", "tei-help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.log.find("  tei "), std::string::npos) << help.log;
  const Result bad =
      run("tei --set 'TEI/Contact fraction=2' --output '" + folder("tei-bad").string() + "'",
          "tei-bad");
  EXPECT_EQ(bad.status, 2) << bad.log;
  EXPECT_NE(bad.log.find("Contact fraction"), std::string::npos) << bad.log;
}
