// `brake-judder sweep`: two line pressures of the paper (25 and 45 bar) on the coarse disc and the
// short 300 rpm stop of the smoke test, both cases at once (--jobs 2): one folder per case, the
// summary table with a finite row per case, the physics that must hold between the two cases,
// the summary plot, and bad sweep specifications rejected naming the culprit.
//
// What physics says about the two cases (both stop from 300 rpm, only P0 differs):
// - Energy: both dissipate the same kinetic energy 1/2 I w0^2 (Eq. 14), whatever the pressure,
//   so the FE's friction work and heat into the disc agree between the cases.
// - Stop time: the mean torque is ~ 2 mu P0 s R_e, so the 45 bar stop is shorter (t ~ 1/(mu P0)).
// - Peak face temperature: the same energy E delivered in a shorter stop t_s heats the face more.
//   The two limits bound the ratio of the temperature rises: a lumped plate (conduction much
//   faster than the stop) gives dT ~ E, independent of t_s (ratio 1); a semi-infinite body gives
//   dT ~ q sqrt(t_s) = E / sqrt(t_s), ratio sqrt(t_25 / t_45). The disc plates are in between.
// - BPV without T-M: the pressure variation comes from the DTV0 pushing the pistons back through
//   the linear contact/pad/piston stiffness chain (NOTES §3, 0.0746 bar/um); the applied P0 only
//   shifts the static equilibrium about which the model is written (erratum 6), so the max BPV
//   is, to leading order, independent of P0. It does *not* increase with pressure. The residual
//   dependence comes from the Coulomb auxiliary friction (its normal load follows the friction
//   torque) and the number of revolutions in the analysis window; 3 % allows for these (observed
//   at 300 rpm: 0.05 %).
#include "../support/python_csv_check.h"
#include "common/parameters.h"
#include "fe_thermal/thermal_stage.h"
#include "pipeline_test_support.h"

#include "common/parameter_handler.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

using namespace pipeline_test;

namespace {

Result sweep(const std::string& name, const std::string& extra) {
  return run_subcommand("sweep", name, extra);
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::map<std::string, double>> rows;
};

Table read_table(const fs::path& p) {
  std::ifstream in(p);
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ','))
      cells.push_back(c);
    if (t.header.empty()) {
      t.header = cells;
      continue;
    }
    std::map<std::string, double> row;
    for (std::size_t i = 0; i < cells.size() && i < t.header.size(); ++i)
      row[t.header[i]] = std::strtod(cells[i].c_str(), nullptr); // "nan" -> NaN
    t.rows.push_back(row);
  }
  return t;
}

} // namespace

TEST(PipelineSweep, TwoPressuresRunConcurrentlyWithOneFolderAndOneFiniteTableRowPerCase) {
  fs::remove_all(folder("sweep"));
  const Result r =
      sweep("sweep", short_case_args() + " --parameter 'Stop/Line pressure' --values '25, 45' "
                                         "--jobs 2");
  ASSERT_EQ(r.status, 0) << r.log;
  const fs::path d = folder("sweep");

  // Concurrency: both cases started before the first one finished.
  const std::size_t first_finish = r.log.find("finished");
  ASSERT_NE(first_finish, std::string::npos) << r.log;
  std::size_t n_started_before = 0;
  for (std::size_t at = r.log.find("starting case"); at != std::string::npos && at < first_finish;
       at = r.log.find("starting case", at + 1))
    ++n_started_before;
  EXPECT_EQ(n_started_before, 2u) << r.log;

  // One folder per case, each a complete run with its own log.
  const nlohmann::json sj = json_of(d / "sweep.json");
  EXPECT_EQ(sj["parameter"], "Stop/Line pressure");
  ASSERT_EQ(sj["cases"].size(), 2u);
  std::map<double, nlohmann::json> summary;
  std::map<double, nlohmann::json> judder;
  for (const auto& c : sj["cases"]) {
    const fs::path f = c["folder"].get<std::string>();
    EXPECT_EQ(f.parent_path(), d);
    EXPECT_EQ(c["status"].get<int>(), 0);
    for (const char* file : {"run.log", "summary.json", "report/report.md", "thermal/dtvT.csv",
                             "judder/with_tm/timeseries.csv"})
      EXPECT_TRUE(fs::exists(f / file)) << f / file;
    const nlohmann::json s = json_of(f / "summary.json");
    summary[c["value"].get<double>()] = s;
    judder[c["value"].get<double>()] = json_of(f / "judder" / "without_tm" / "summary.json");
  }
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_NE(sj["cases"][0]["folder"], sj["cases"][1]["folder"]);

  // The table: a row per case, every figure finite.
  const Table t = read_table(d / "sweep.csv");
  for (const char* col :
       {"value", "status", "max_bpv_without_bar", "max_bpv_with_bar", "max_btv_without_Nm",
        "max_btv_with_Nm", "c_pressure_max_pct", "c_torque_max_pct"})
    EXPECT_NE(std::find(t.header.begin(), t.header.end(), col), t.header.end()) << col;
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[0].at("value"), 25.0);
  EXPECT_DOUBLE_EQ(t.rows[1].at("value"), 45.0);
  for (const auto& row : t.rows)
    for (const auto& [col, v] : row)
      EXPECT_TRUE(std::isfinite(v)) << col << " at " << row.at("value") << " bar";
  for (const auto& row : t.rows) {
    EXPECT_EQ(row.at("status"), 0.0);
    EXPECT_GT(row.at("max_bpv_without_bar"), 1.0);
    EXPECT_GT(row.at("max_btv_without_Nm"), 1.0);
    EXPECT_GE(row.at("c_pressure_max_pct"), 0.0);
    EXPECT_LE(row.at("c_pressure_max_pct"), 100.0);
    EXPECT_GE(row.at("c_torque_max_pct"), 0.0);
    EXPECT_LE(row.at("c_torque_max_pct"), 100.0);
  }
  // The table is the cases' own summaries (written with 10 significant digits).
  for (const auto& row : t.rows) {
    const double s = summary.at(row.at("value"))["figures"]["with_tm"]["max_bpv_bar"];
    EXPECT_NEAR(row.at("max_bpv_with_bar"), s, 1e-9 * std::abs(s));
  }

  // Physics between the cases (header comment).
  const auto& s25 = summary.at(25.0);
  const auto& s45 = summary.at(45.0);
  const double t25 = judder.at(25.0)["run"]["stop_time_s"].get<double>();
  const double t45 = judder.at(45.0)["run"]["stop_time_s"].get<double>();
  EXPECT_LT(t45, t25); // more torque, shorter stop
  const double w25 = s25["figures"]["thermal"]["energy_J"]["friction_heat"].get<double>();
  const double w45 = s45["figures"]["thermal"]["energy_J"]["friction_heat"].get<double>();
  EXPECT_NEAR(w45 / w25, 1.0, 0.01) << "same kinetic energy, same heat: " << w25 << " " << w45;
  const double dT25 = s25["figures"]["thermal"]["peak_surface_temperature_C"].get<double>() - 50;
  const double dT45 = s45["figures"]["thermal"]["peak_surface_temperature_C"].get<double>() - 50;
  EXPECT_GT(dT45, dT25) << "same energy in a shorter stop heats the face more";
  EXPECT_LT(dT45 / dT25, std::sqrt(t25 / t45)) << "above the semi-infinite-body bound";
  const double bpv25 = t.rows[0].at("max_bpv_without_bar");
  const double bpv45 = t.rows[1].at("max_bpv_without_bar");
  EXPECT_NEAR(bpv45 / bpv25, 1.0, 0.03) << "BPV from DTV0 is set by stiffness, not by P0";
  // sweep.csv and every table of both cases' run folders load with pandas and numpy as they are.
  const auto csv = test_support::python_csv_check(d, "sweep.csv");
  if (csv.available) {
    EXPECT_EQ(csv.status, 0) << csv.log;
  }

  if (python_has_matplotlib())
    EXPECT_TRUE(fs::exists(d / "sweep.png"));
  else
    GTEST_SKIP() << "no /usr/bin/python3 with matplotlib: sweep.png not checked";
}

TEST(PipelineSweep, NonNumericValueInTheListIsRejectedNamingItBeforeAnyCaseStarts) {
  fs::remove_all(folder("sweep-bad-value"));
  const Result r = sweep("sweep-bad-value", " --values '25, fourty-five'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("sweep --values"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("fourty-five"), std::string::npos) << r.log;
  EXPECT_EQ(r.log.find("starting case"), std::string::npos) << r.log;
}

TEST(PipelineSweep, UnknownSweptParameterIsRejectedNamingIt) {
  const Result r = sweep("sweep-bad-parameter", " --parameter 'Stop/Line presure' --values '25'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("sweep --parameter 'Stop/Line presure'"), std::string::npos) << r.log;
  EXPECT_EQ(r.log.find("starting case"), std::string::npos) << r.log;
}

TEST(PipelineSweep, ValueOutsideTheParametersRangeIsRejectedNamingIt) {
  const Result r = sweep("sweep-bad-range", " --values '25, -45'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("Line pressure"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("with value -45 from --values"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("0.1...500"), std::string::npos) << r.log; // the range expected
  EXPECT_EQ(r.log.find("starting case"), std::string::npos) << r.log;
}

TEST(PipelineSweep, BadJobCountIsRejectedNamingIt) {
  const Result r = sweep("sweep-bad-jobs", " --values '25' --jobs 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("--jobs"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("'0'"), std::string::npos) << r.log;
}

TEST(PipelineSweep, EmptyValueListIsRejectedNamingIt) {
  const Result r = sweep("sweep-no-values", " --values ''");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("--values"), std::string::npos) << r.log;
}

// A stage's own entry swept: "Thermal: Materials/Disc/Thermal conductivity" reaches each case's
// thermal stage through its Overrides, after the case's own overrides for that stage (kept), and
// the table carries the FE's energy balance per case. Physics: a disc that conducts better
// spreads the friction heat into its depth faster, so its faces stay cooler (the same heat, a
// larger effusivity sqrt(k rho c)).
TEST(PipelineSweep, AThermalEntryIsSweptThroughTheStagesOverridesKeepingTheCasesOwn) {
  fs::remove_all(folder("sweep-k"));
  const Result r = sweep("sweep-k", short_case_args() +
                                        " --parameter 'Thermal: Materials/Disc/Thermal "
                                        "conductivity' --values '30, 90' --jobs 2");
  ASSERT_EQ(r.status, 0) << r.log;
  const fs::path d = folder("sweep-k");
  const nlohmann::json sj = json_of(d / "sweep.json");
  ASSERT_EQ(sj["cases"].size(), 2u);
  std::map<double, double> peak;
  for (const auto& c : sj["cases"]) {
    const fs::path f = c["folder"].get<std::string>();
    const double k = c["value"].get<double>();
    common::ParameterHandler used;
    fe_thermal::ThermalStage::declare_parameters(used);
    common::parse_parameter_file(used, f / "thermal" / "parameters.prm");
    used.enter_subsection("Materials");
    used.enter_subsection("Disc");
    EXPECT_DOUBLE_EQ(used.get_double("Thermal conductivity"), k);
    used.leave_subsection();
    used.leave_subsection();
    used.enter_subsection("Time stepping");
    EXPECT_DOUBLE_EQ(used.get_double("Time step"), 0.05) << "the case's own override was lost";
    used.leave_subsection();
    peak[k] = json_of(f / "summary.json")["figures"]["thermal"]["peak_surface_temperature_C"]
                  .get<double>();
  }
  EXPECT_LT(peak.at(90.0), peak.at(30.0));
  const Table t = read_table(d / "sweep.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  for (const auto& row : t.rows) {
    ASSERT_TRUE(row.count("energy_residual_rel"));
    EXPECT_TRUE(std::isfinite(row.at("energy_residual_rel")));
    EXPECT_LT(std::abs(row.at("energy_residual_rel")), 0.005) << "energy balance off at k = "
                                                             << row.at("value");
  }
}

TEST(PipelineSweep, ABadStageEntryIsRejectedNamingItBeforeAnyCaseStarts) {
  const Result bogus =
      sweep("sweep-bad-stage", " --parameter 'Brakes: Materials/Disc/Density' --values '7000'");
  EXPECT_EQ(bogus.status, 2);
  EXPECT_NE(bogus.log.find("'Brakes' before the colon is not a stage"), std::string::npos)
      << bogus.log;
  const Result shared =
      sweep("sweep-bad-shared", " --parameter 'Thermal: Stop/Line pressure' --values '30'");
  EXPECT_EQ(shared.status, 2);
  EXPECT_NE(shared.log.find("shared by every stage"), std::string::npos) << shared.log;
  const Result range = sweep("sweep-bad-k", " --parameter 'Thermal: Materials/Disc/Thermal "
                                            "conductivity' --values '50, 1e9'");
  EXPECT_EQ(range.status, 2);
  EXPECT_NE(range.log.find("with value 1000000000 from --values"), std::string::npos) << range.log;
  EXPECT_NE(range.log.find("0.001...10000"), std::string::npos) << range.log; // the range
  // Entries joined by '&' are each checked: the second of these does not exist.
  const Result two = sweep("sweep-bad-two", " --parameter 'Mesh: Disc geometry/Inboard plate "
                                            "thickness & Disc geometry/Outbord plate thickness' "
                                            "--values '6'");
  EXPECT_EQ(two.status, 2);
  EXPECT_NE(two.log.find("Outbord plate thickness"), std::string::npos) << two.log;
  for (const Result* x : {&bogus, &shared, &range, &two})
    EXPECT_EQ(x->log.find("starting case"), std::string::npos) << x->log;
}
