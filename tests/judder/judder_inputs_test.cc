// Programmatic inputs of a judder run that have no .prm entry (used by the close-loop effects):
// an in-memory DTV_T table and a friction-scale history mu_pd(t) = s(t) mu_pd.
#include "common/errors.h"
#include "common/thermal_dtv_table.h"
#include "judder/judder_simulation.h"
#include "judder_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace {

using judder::testing::parameters;

// A 2nd-order DTV_T growing linearly from 0 to 20 um peak-to-peak over 0.3 s at 36 angles.
common::ThermalDtvTable growing_table() {
  std::vector<double> times = {0.0, 0.1, 0.2, 0.3};
  std::vector<double> angles;
  for (int j = 0; j <= 36; ++j)
    angles.push_back(10.0 * j);
  std::vector<std::vector<double>> values;
  for (double t : times) {
    std::vector<double> row;
    for (double a : angles)
      row.push_back(10.0 * t / 0.3 * std::cos(2 * a * M_PI / 180));
    values.push_back(row);
  }
  return common::ThermalDtvTable(95.7, times, angles, values, "test table");
}

judder::JudderRun run(const judder::JudderRunParameters& p) {
  const judder::JudderSimulation sim(p, judder::make_excitation(p));
  return sim.run();
}

TEST(JudderInputs, InMemoryThermalTableGivesTheSameRunAsTheSameTableReadFromFile) {
  const auto table = growing_table();
  const auto file = std::filesystem::path(BRAKE_TEST_TMP) / "judder_inputs_dtvT.csv";
  table.write(file);
  auto from_file = parameters({"Stop/Maximum duration=0.3", "Output/Extra columns=false"});
  from_file.thermal_file = file.string();
  // The file holds 9 significant digits, and a different last digit changes the step sequence
  // (differences at the integrator's accuracy, ~1e-5 bar): the in-memory run gets the table as
  // read back, so the two runs must be identical.
  auto in_memory = parameters({"Stop/Maximum duration=0.3", "Output/Extra columns=false"});
  in_memory.thermal_table = common::ThermalDtvTable::read(file);
  const auto a = run(from_file), b = run(in_memory);
  ASSERT_EQ(a.series.size(), b.series.size());
  double d = 0;
  for (std::size_t i = 0; i < a.series.size(); ++i)
    d = std::max(d, std::abs(a.series.bpv_bar[i] - b.series.bpv_bar[i]));
  EXPECT_EQ(d, 0.0);
  // and the table is really used: the thermal growth changes the BPV
  const auto cold = run(parameters({"Stop/Maximum duration=0.3", "Output/Extra columns=false"}));
  double dc = 0;
  for (std::size_t i = 0; i < cold.series.size(); ++i)
    dc = std::max(dc, std::abs(cold.series.bpv_bar[i] - b.series.bpv_bar[i]));
  EXPECT_GT(dc, 0.3);
}

TEST(JudderInputs, ThermalTableInMemoryAndFromFileTogetherIsAnInputErrorNamingBoth) {
  auto p = parameters();
  p.thermal_table = growing_table();
  p.thermal_file = "some_dtvT.csv";
  try {
    (void)judder::make_excitation(p);
    FAIL() << "no error";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("thermal_table"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("some_dtvT.csv"), std::string::npos) << e.what();
  }
}

TEST(JudderInputs, FrictionScaleHistoryMultipliesMuByItsLinearInterpolant) {
  // Huge inertia: the speed (and so the magic formula's mu) is the same in both runs to ~1e-5;
  // the scaled run's mu must be the reference mu times s(t) with s = 1 before 0.1 s, linear to
  // 0.6 at 0.2 s, then 0.6 (held after the last point).
  const std::vector<std::string> o = {"Stop/Rotating inertia=1e5", "Stop/Maximum duration=0.3",
                                      "Output/Extra columns=false"};
  const auto ref = run(parameters(o));
  auto p = parameters(o);
  p.friction_scale_time_s = {0.1, 0.2};
  p.friction_scale = {1.0, 0.6};
  const auto scaled = run(p);
  ASSERT_EQ(ref.series.size(), scaled.series.size());
  for (std::size_t i = 0; i < ref.series.size(); ++i) {
    const double t = ref.series.time_s[i];
    const double s = t <= 0.1 ? 1.0 : (t >= 0.2 ? 0.6 : 1.0 - 0.4 * (t - 0.1) / 0.1);
    ASSERT_NEAR(scaled.series.mu[i] / ref.series.mu[i], s, 1e-4) << "t = " << t;
  }
  // the torque follows: its mean over the last 0.05 s drops to ~0.6 of the reference
  double m_ref = 0, m_sc = 0;
  for (std::size_t i = 0; i < ref.series.size(); ++i)
    if (ref.series.time_s[i] >= 0.25)
      m_ref += ref.series.torque_Nm[i], m_sc += scaled.series.torque_Nm[i];
  EXPECT_NEAR(m_sc / m_ref, 0.6, 0.01);
}

void expect_friction_scale_error(const std::vector<double>& t,
                                 const std::vector<double>& s,
                                 const std::string& culprit) {
  auto p = parameters();
  p.friction_scale_time_s = t;
  p.friction_scale = s;
  try {
    const judder::JudderSimulation sim(p, judder::make_excitation(p));
    FAIL() << "no error for " << culprit;
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(culprit), std::string::npos) << e.what();
  }
}

TEST(JudderInputs, BadFrictionScaleHistoryIsAnInputErrorNamingTheFieldAndValue) {
  expect_friction_scale_error({0.0, 1.0}, {1.0}, "friction_scale has 1");
  expect_friction_scale_error({0.0, 1.0, 1.0}, {1.0, 0.9, 0.8}, "friction_scale_time_s[2] = 1");
  expect_friction_scale_error({0.0, 1.0}, {1.0, -0.5}, "friction_scale[1] = -0.5");
  expect_friction_scale_error({0.0, 1.0}, {0.0, 1.0}, "friction_scale[0] = 0");
}

} // namespace
