// `brake-judder run` with Coupling/Passes >= 2 (two-way thermo-mechanical coupling) on the coarse
// disc and the short 300 rpm stop: pass 1 is the one-way chain, number for number and file for
// file; the passes stop below the tolerance; the pass table in summary.json and the report; the
// reuse of every pass's stages; bad coupling input.
#include "pipeline_test_support.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

using namespace pipeline_test;

namespace {
Result run(const std::string& name, const std::string& extra) {
  return run_subcommand("run", name, extra);
}
const std::string no_figures = " --set 'Chain/Figures=false'";
} // namespace

TEST(PipelineTwoWay, PassOneEqualsTheOneWayRunAndThePassesConvergeBelowTheTolerance) {
  fs::remove_all(folder("twoway-oneway"));
  fs::remove_all(folder("twoway"));
  const Result one = run("twoway-oneway", short_case_args() + no_figures);
  ASSERT_EQ(one.status, 0) << one.log;
  const Result two = run("twoway", short_case_args() + no_figures + " --set 'Coupling/Passes=5'");
  ASSERT_EQ(two.status, 0) << two.log;
  const fs::path a = folder("twoway-oneway"), b = folder("twoway");

  // Pass 1 is today's one-way chain: the same FE table and the same with-T-M series, byte for
  // byte, in the same folders.
  for (const char* f : {"thermal/dtvT.csv", "thermal/energy.csv", "judder/with_tm/timeseries.csv",
                        "judder/without_tm/timeseries.csv"}) {
    ASSERT_TRUE(fs::exists(b / f)) << f;
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
  const nlohmann::json s1 = json_of(a / "summary.json");
  const nlohmann::json s = json_of(b / "summary.json");
  const nlohmann::json& passes = s["coupling_passes"];
  ASSERT_TRUE(passes.is_array());
  ASSERT_GE(passes.size(), 2u) << s["coupling"].dump();
  EXPECT_EQ(passes[0]["pad_position_weighting"], "uniform");
  EXPECT_EQ(passes[0]["max_bpv_bar"].get<double>(),
            s1["figures"]["with_tm"]["max_bpv_bar"].get<double>());
  EXPECT_EQ(passes[0]["max_btv_Nm"].get<double>(),
            s1["figures"]["with_tm"]["max_btv_Nm"].get<double>());
  EXPECT_EQ(passes[0]["final_dtv_T_second_order_peak_to_peak_um"].get<double>(),
            s1["figures"]["thermal"]["final_dtv_T_second_order_peak_to_peak_um"].get<double>());
  EXPECT_TRUE(passes[0]["relative_change"].is_null());

  // Passes >= 2: the FE on the previous pass's with-T-M history with history weights, in their
  // own folders; the change of each pass is its DTV_T against the previous one's.
  for (std::size_t k = 1; k < passes.size(); ++k) {
    const int pass = static_cast<int>(k) + 1;
    EXPECT_EQ(passes[k]["pass"].get<int>(), pass);
    EXPECT_EQ(passes[k]["pad_position_weighting"], "history");
    EXPECT_TRUE(fs::exists(b / ("thermal_pass" + std::to_string(pass)) / "dtvT.csv"));
    EXPECT_TRUE(
        fs::exists(b / "judder" / ("with_tm_pass" + std::to_string(pass)) / "timeseries.csv"));
    const double d = passes[k]["final_dtv_T_second_order_peak_to_peak_um"].get<double>();
    const double d0 = passes[k - 1]["final_dtv_T_second_order_peak_to_peak_um"].get<double>();
    EXPECT_NEAR(passes[k]["relative_change"].get<double>(), (d - d0) / d0, 1e-12);
    EXPECT_GT(passes[k]["wall_time_s"].get<double>(), 0.0);
  }
  // The judder's DTV0-driven pressure variation now enters the heat input at the thick places:
  // DTV_T grows from pass 1 to pass 2 (it was the uniform average before).
  EXPECT_GT(passes[1]["final_dtv_T_second_order_peak_to_peak_um"].get<double>(),
            passes[0]["final_dtv_T_second_order_peak_to_peak_um"].get<double>());
  // Converged: the last change is below the 1 % default tolerance, and the loop says so.
  const nlohmann::json& last = passes.back();
  EXPECT_LT(std::abs(last["relative_change"].get<double>()), 0.01);
  const std::string status = s["coupling"]["status"];
  EXPECT_EQ(status.rfind("converged after " + std::to_string(passes.size()) + " passes", 0), 0u)
      << status;
  EXPECT_EQ(s["coupling"]["passes_requested"].get<int>(), 5);
  // The with-T-M figures and the comparison are the last pass's.
  EXPECT_EQ(s["figures"]["with_tm"]["max_bpv_bar"].get<double>(),
            last["max_bpv_bar"].get<double>());
  EXPECT_EQ(s["coupling"]["with_tm_folder"].get<std::string>(),
            last["judder_folder"].get<std::string>());
  const std::string md = slurp(b / "report" / "report.md");
  EXPECT_NE(md.find("## Two-way coupling"), std::string::npos);
  EXPECT_NE(md.find("| 2 | history |"), std::string::npos) << md;
  EXPECT_NE(two.log.find("[run] coupling: converged after"), std::string::npos) << two.log;
  EXPECT_EQ(slurp(a / "report" / "report.md").find("## Two-way coupling"), std::string::npos);
  // The report's outlook sets the two-way gain against the factor the FE misses by.
  const nlohmann::json& gain = s["growth_outlook"]["two_way"];
  ASSERT_TRUE(gain.is_object()) << s["growth_outlook"].dump();
  EXPECT_EQ(gain["passes"].get<std::size_t>(), passes.size());
  EXPECT_NEAR(gain["gain"].get<double>(),
              last["final_dtv_T_second_order_peak_to_peak_um"].get<double>() /
                  passes[0]["final_dtv_T_second_order_peak_to_peak_um"].get<double>(),
              1e-12);
  EXPECT_NE(md.find(std::to_string(passes.size()) + " passes: 2nd-order DTV_T"), std::string::npos)
      << md;
  EXPECT_TRUE(json_of(a / "summary.json")["growth_outlook"]["two_way"].is_null());

  // A rerun reuses every pass's stages.
  const Result again = run("twoway", short_case_args() + no_figures + " --set 'Coupling/Passes=5'");
  ASSERT_EQ(again.status, 0) << again.log;
  for (std::size_t k = 1; k < passes.size(); ++k) {
    const std::string p = " pass " + std::to_string(k + 1) + " (inputs unchanged)";
    EXPECT_NE(again.log.find("reusing finished stage thermal" + p), std::string::npos) << again.log;
    EXPECT_NE(again.log.find("reusing finished stage judder (with T-M)" + p), std::string::npos);
  }
  EXPECT_EQ(json_of(b / "summary.json")["coupling_passes"].size(), passes.size());
}

TEST(PipelineTwoWay, BadCouplingInputIsRejectedNamingTheEntry) {
  Result r = run("twoway-bad0", " --set 'Coupling/Passes=0'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("Passes"), std::string::npos) << r.log;
  r = run("twoway-bad-none", " --set 'Coupling/Passes=3' --set 'Chain/Coupling=none'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("Coupling/Passes = 3"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(folder("twoway-bad-none") / "mesh"));
  r = run("twoway-bad-tol", " --set 'Coupling/Tolerance=0'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("Tolerance"), std::string::npos) << r.log;
}
