// Plausibility of the material properties (common/material_plausibility.h, docs/fe_thermal.md
// "Plausibility of material properties"): a value inside the declared range but outside every
// brake material's band (a unit slip) is a warning naming the entry, the value, the band and the
// slip; the paper's values are silent; `thermal` prints the warning once and runs on.
#include "thermal_test_support.h"

#include "common/material_plausibility.h"
#include "common/parameter_handler.h"
#include "fe_thermal/material_properties.h"
#include "fe_thermal/thermal_problem.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

fs::path test_tmp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::path(BRAKE_TEST_TMP) / "material_plausibility" / (info ? info->name() : "shared");
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
    ++n;
  return n;
}

// The warnings of the thermal stage's handler with one entry of Materials/<part> set.
std::vector<std::string>
thermal_warnings(const std::string& part, const std::string& entry, const std::string& value) {
  common::ParameterHandler prm;
  fe_thermal::ThermalProblem::declare_parameters(prm);
  prm.enter_subsection("Materials");
  prm.enter_subsection(part);
  prm.set(entry, value);
  prm.leave_subsection();
  prm.leave_subsection();
  return common::material_plausibility_warnings(prm);
}

} // namespace

TEST(MaterialPlausibility, ThePapersPropertiesOfEveryPartAreSilent) {
  common::ParameterHandler prm;
  fe_thermal::ThermalProblem::declare_parameters(prm);
  EXPECT_TRUE(common::material_plausibility_warnings(prm).empty());
  // And the values the mechanism map and the sweeps' examples use (docs/fe_thermal-mechanism-map,
  // README): lining moduli 0.15-5 GPa, disc conductivities 35-86 W/(m K).
  for (const char* e : {"0.15", "0.5", "1.5", "5"})
    EXPECT_TRUE(thermal_warnings("Lining", "Young modulus", e).empty()) << e;
  for (const char* k : {"35", "52", "70", "86"})
    EXPECT_TRUE(thermal_warnings("Disc", "Thermal conductivity", k).empty()) << k;
}

TEST(MaterialPlausibility,
     ADensityInGramsPerCubicCentimetreIsNamedWithItsReadingInKgPerCubicMetre) {
  const auto w = thermal_warnings("Disc", "Density", "7.2");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("Materials/Disc/Density = 7.2 kg/m^3"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("1000 to 25000 kg/m^3"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("is it in g/cm^3? (7.2 g/cm^3 = 7200 kg/m^3)"), std::string::npos) << w[0];
  // A lining's band is its own (a friction material is lighter than steel).
  const auto l = thermal_warnings("Lining", "Density", "3.6");
  ASSERT_EQ(l.size(), 1u);
  EXPECT_NE(l[0].find("friction lining, 1000 to 8000 kg/m^3"), std::string::npos) << l[0];
  EXPECT_NE(l[0].find("(3.6 g/cm^3 = 3600 kg/m^3)"), std::string::npos) << l[0];
  EXPECT_EQ(thermal_warnings("Lining", "Density", "12000").size(), 1u); // no friction material
  EXPECT_TRUE(thermal_warnings("Backplate", "Density", "7860").empty());
}

TEST(MaterialPlausibility, AnExpansionCoefficientInPerKelvinIsNamedWithItsReadingInMicroPerKelvin) {
  for (const char* part : {"Disc", "Lining", "Backplate"}) {
    const auto w = thermal_warnings(part, "Thermal expansion", "1.2e-5");
    ASSERT_EQ(w.size(), 1u) << part;
    EXPECT_NE(w[0].find(std::string("Materials/") + part + "/Thermal expansion = 1.2e-05 x 1e-6/K"),
              std::string::npos)
        << w[0];
    EXPECT_NE(w[0].find("0.5 to 50 x 1e-6/K"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("is it in 1/K? (1.2e-05 1/K = 12 x 1e-6/K)"), std::string::npos) << w[0];
  }
  // No solid has none: 0 is outside too, without a slip to suggest.
  const auto zero = thermal_warnings("Disc", "Thermal expansion", "0");
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_EQ(zero[0].find("is it in"), std::string::npos) << zero[0];
}

TEST(MaterialPlausibility, TheOtherUnitSlipsOfEachEntryAreNamed) {
  struct Case {
    const char *part, *entry, *value, *expected;
  };
  for (const Case& c : {
           Case{"Lining", "Young modulus", "500", "is it in MPa? (500 MPa = 0.5 GPa)"},
           Case{"Lining", "Specific heat", "1.034",
                "is it in kJ/(kg K)? (1.034 kJ/(kg K) = 1034 J/(kg K))"},
           Case{"Disc", "Thermal conductivity", "0.52",
                "is it in W/(cm K)? (0.52 W/(cm K) = 52 W/(m K))"},
           Case{"Lining", "Thermal conductivity", "0.0206",
                "is it in W/(cm K)? (0.0206 W/(cm K) = 2.06 W/(m K))"},
       }) {
    const auto w = thermal_warnings(c.part, c.entry, c.value);
    ASSERT_EQ(w.size(), 1u) << c.part << "/" << c.entry;
    EXPECT_NE(w[0].find(std::string("Materials/") + c.part + "/" + c.entry + " = " + c.value),
              std::string::npos)
        << w[0];
    EXPECT_NE(w[0].find(c.expected), std::string::npos) << w[0];
  }
  // Outside the band with no slip that lands inside it: the band, no guess.
  const auto w = thermal_warnings("Disc", "Young modulus", "2");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("Young modulus = 2 GPa is outside the plausible band"), std::string::npos)
      << w[0];
  EXPECT_EQ(w[0].find("is it in"), std::string::npos) << w[0];
  // Poisson's ratio has no unit to slip: its declared range is the check.
  EXPECT_TRUE(thermal_warnings("Disc", "Poisson ratio", "0.01").empty());
}

// F3 of the hostile-input probe: 7.2 for the disc's density ran the stop at 391 instead of 63 °C
// to exit 0 without a word. Now the run goes on (the value is legal) with one warning on stderr.
TEST(MaterialPlausibility, ThermalWarnsOnceAboutADensityInGramsPerCubicCentimetreAndRunsOn) {
  const fs::path mesh = fe_thermal_test::write_disc_mesh(test_tmp() / "disc.msh");
  const std::string short_run = " --quiet --set \"Time stepping/End time=0.04\""
                                " --set \"Time stepping/Time step=0.02\""
                                " --set \"Time stepping/Output interval=0.02\""
                                " --set \"Stop/Stop duration=0.4\""
                                " --set \"Coupling/Pressure grid angles=36\""
                                " --set \"Output/Angles=36\""
                                " --set \"Output/ParaView interval=0\"";
  const auto r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --output " +
                                                  (test_tmp() / "slip").string() + short_run +
                                                  " --set \"Materials/Disc/Density=7.2\"",
                                              test_tmp() / "slip.log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(count(r.output, "[thermal] warning: Materials/Disc/Density = 7.2 kg/m^3"), 1u)
      << r.output;
  EXPECT_NE(r.output.find("(7.2 g/cm^3 = 7200 kg/m^3)"), std::string::npos) << r.output;
  // The paper's materials: no warning at all.
  const auto d = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --output " +
                                                  (test_tmp() / "paper").string() + short_run,
                                              test_tmp() / "paper.log");
  ASSERT_EQ(d.status, 0) << d.output;
  EXPECT_EQ(d.output.find("warning"), std::string::npos) << d.output;
}
