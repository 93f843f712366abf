// pipeline::tei_margin: the TEI check for a run's own conditions. Against the `tei` command on
// the same conditions: the same TEI library behind both, so this proves the wiring (the run's
// stop, R_e and the thermal stage's materials reach the check as `tei`'s own parameters would),
// not the TEI physics, which tests/fe_thermal/tei/ verifies against closed forms.
#include "fe_thermal/thermal_stage.h"
#include "pipeline/tei_margin.h"
#include "pipeline_test_support.h"

#include "common/parameter_handler.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace {

using namespace pipeline_test;

pipeline::TeiMargin margin_for(const common::StopConditions& stop, double stop_time,
                               const std::vector<std::string>& thermal_overrides) {
  fe_thermal::ThermalStage::Inputs in;
  in.stop = stop;
  in.parameters.overrides = thermal_overrides;
  common::ParameterHandler prm;
  fe_thermal::ThermalStage::resolve_parameters(in, prm);
  return pipeline::tei_margin(stop, common::BrakeGeometry(), stop_time, prm);
}

TEST(TeiMargin, TheDefaultRunsMarginIsTheTeiCommandsTableForTheSameStop) {
  const pipeline::TeiMargin m = margin_for(common::StopConditions(), 6.15, {});
  const Result r = run_command_line(
      "tei --quiet --set 'Output/Figures=false' --output '" + folder("tei-margin/tei").string() +
          "'",
      "tei-margin/tei");
  ASSERT_EQ(r.status, 0) << r.log;
  const nlohmann::json s =
      nlohmann::json::parse(std::ifstream(folder("tei-margin/tei") / "summary.json"));
  ASSERT_EQ(m.orders.size(), 20u);
  EXPECT_NEAR(m.initial_sliding_speed_m_s, 1200 * 2 * M_PI / 60 * 0.0957, 1e-9);
  const std::string dump = s.dump();
  // The same table: the command's summary holds every order's critical speed of both modes.
  ASSERT_TRUE(s.contains("orders")) << dump.substr(0, 400);
  for (const auto& o : s["orders"]) {
    const int n = o["order"].get<int>();
    for (const char* mode : {"symmetric", "antisymmetric"}) {
      const tei::ModeResult& mine =
          std::string(mode) == "symmetric" ? m.order(n).symmetric : m.order(n).antisymmetric;
      const auto& theirs = o[mode];
      const bool found = theirs["onset_found"].get<bool>();
      EXPECT_EQ(mine.onset_found, found) << "order " << n << " " << mode;
      if (found && mine.onset_found) {
        EXPECT_NEAR(mine.onset.speed, theirs["critical_speed_ms"].get<double>(),
                    1e-9 * mine.onset.speed)
            << "order " << n << " " << mode;
      }
    }
  }
}

TEST(TeiMargin, TheRunsDiscConductivityAndInitialSpeedReachTheCheck) {
  const pipeline::TeiMargin base = margin_for(common::StopConditions(), 6.15, {});
  // The thermal stage's disc conductivity reaches the check: the same onset as the `tei`
  // command given that conductivity, and not the default one.
  const pipeline::TeiMargin k2 =
      margin_for(common::StopConditions(), 6.15, {"Materials/Disc/Thermal conductivity=86"});
  const Result r = run_command_line(
      "tei --quiet --set 'Output/Figures=false' --set 'Materials/Disc/Thermal conductivity=86' "
      "--output '" + folder("tei-margin/tei-k86").string() + "'",
      "tei-margin/tei-k86");
  ASSERT_EQ(r.status, 0) << r.log;
  const nlohmann::json s =
      nlohmann::json::parse(std::ifstream(folder("tei-margin/tei-k86") / "summary.json"));
  const double theirs = s["orders"][1]["symmetric"]["critical_speed_ms"].get<double>();
  ASSERT_TRUE(base.order(2).symmetric.onset_found && k2.order(2).symmetric.onset_found);
  EXPECT_NEAR(k2.order(2).symmetric.onset.speed, theirs, 1e-9 * theirs);
  EXPECT_GT(std::abs(k2.order(2).symmetric.onset.speed / base.order(2).symmetric.onset.speed - 1),
            0.1);
  common::StopConditions fast;
  fast.initial_speed_rpm = 3000;
  const pipeline::TeiMargin f = margin_for(fast, 6.15, {});
  EXPECT_NEAR(f.initial_sliding_speed_m_s, 2.5 * base.initial_sliding_speed_m_s, 1e-9);
  // The onset is a property of the pair, not of the stop: the same critical speeds.
  EXPECT_NEAR(f.order(2).symmetric.onset.speed, base.order(2).symmetric.onset.speed, 1e-9);
  // At 3000 rpm (30 m/s at R_e) the 2nd symmetric order (onset 19.6 m/s on the paper's disc) is
  // unstable at the start of the stop; at 1200 rpm (12 m/s) it is not.
  const auto unstable = f.unstable_orders(true);
  EXPECT_NE(std::find(unstable.begin(), unstable.end(), 2), unstable.end());
  const auto stable = base.unstable_orders(true);
  EXPECT_EQ(std::find(stable.begin(), stable.end(), 2), stable.end());
  EXPECT_EQ(base.defaults_used.size(), 5u);
}

} // namespace
