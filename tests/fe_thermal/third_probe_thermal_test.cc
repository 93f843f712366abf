// A third hostile-input probe (e5d11e7): a stop history that does not brake, and face-map times
// after the run's end, were accepted without a word (docs/hardening.md, "The third probe").
#include "thermal_test_support.h"

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

namespace fs = std::filesystem;

namespace {

fs::path tmp(const std::string& name) {
  return fs::path(BRAKE_TEST_TMP) / "third_probe_thermal" / name;
}

// A 0.3 s history at 300 rpm: zero pressure (or zero speed) at every row.
fs::path write_history(const fs::path& file, double pressure_bar, double speed_rpm) {
  fs::create_directories(file.parent_path());
  std::ofstream f(file);
  f << "time_s,speed_rpm,pressure_bar,mu\n";
  for (int k = 0; k <= 30; ++k)
    f << 0.01 * k << ',' << speed_rpm << ',' << pressure_bar << ",0.4\n";
  return file;
}

const std::string short_run = " --quiet --set 'Time stepping/End time=0.2'"
                              " --set 'Time stepping/Time step=0.05'"
                              " --set 'Time stepping/Output interval=0.05'"
                              " --set 'Coupling/Pressure grid angles=36' --set 'Output/Angles=36'";

} // namespace

TEST(ThirdProbeThermal, AHistoryThatDoesNotBrakeAndMapTimesAfterTheEndWarn) {
  // (Each test clears only its own files: ctest runs them in parallel in this folder.)
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("disc.msh"));
  for (const auto& [name, p, n] :
       {std::tuple<const char*, double, double>{"no_pressure", 0.0, 300.0},
        {"no_speed", 45.0, 0.0}}) {
    const fs::path h = write_history(tmp(std::string(name) + ".csv"), p, n);
    const auto r = fe_thermal_test::run_thermal(
        "--mesh " + mesh.string() + " --history " + h.string() + " --output " +
            tmp(std::string("out-") + name).string() + short_run + " --set 'Output/Map times=3'",
        tmp(std::string(name) + ".log"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("mu x pressure_bar x speed_rpm is 0 at every row: the history does "
                            "not brake"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("Output/Map times 3 s lie after the run's end (0.2 s"),
              std::string::npos)
        << r.output;
  }
  // A braking history and the default map times (the paper's 1, 2, 4, 6 s, dropped quietly
  // from a shortened run): no warning.
  const fs::path h = write_history(tmp("braking.csv"), 45.0, 300.0);
  const auto r =
      fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " + h.string() +
                                       " --output " + tmp("out-braking").string() + short_run,
                                   tmp("braking.log"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
}

// A history whose torque_Nm column was negated (a rig's sign convention) was read as a history
// of no friction power (max(0, M)) and gave the same result as the braking one, without a word:
// a friction work int M omega dt below zero is now an error naming the column. A torque that
// dips below zero by noise near standstill stays legal.
TEST(ThirdProbeThermal, AHistoryWhoseTorqueIsReversedIsAnError) {
  fs::remove_all(tmp("torque"));
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("torque/disc.msh"));
  const auto write = [&](const std::string& name, double sign) {
    const fs::path file = tmp("torque/" + name + ".csv");
    std::ofstream f(file);
    f << "time_s,speed_rpm,pressure_bar,mu,torque_Nm\n";
    for (int k = 0; k <= 30; ++k) {
      const double n = 300.0 * (1 - k / 30.0);
      // 2 N m of noise: the last rows of the braking history dip below zero near standstill.
      const double noise = (k % 2 ? 2.0 : -2.0);
      f << 0.01 * k << ',' << n << ",45,0.4," << sign * (k < 28 ? 500.0 : 0.0) + noise << '\n';
    }
    return file;
  };
  auto r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " +
                                            write("reversed", -1).string() + " --output " +
                                            tmp("torque/out-reversed").string() + short_run,
                                        tmp("torque/reversed.log"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("reversed.csv, column 'torque_Nm': the friction work int M omega dt "
                          "is -"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("is the column's sign reversed?"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp("torque/out-reversed")));
  r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " +
                                       write("braking", 1).string() + " --output " +
                                       tmp("torque/out-braking").string() + short_run,
                                   tmp("torque/braking.log"));
  EXPECT_EQ(r.status, 0) << r.output;
}

// Stops in range but extreme (500 bar at 3000 rpm) ran the FE until "the disc surface reached
// X °C" ended it part-way. A hand estimate of the faces' heating (surface_heating_estimate.h)
// now refuses such a stop before the mesh is read, naming the stop settings; a stop whose faces
// pass grey iron's melting gets a warning; summary.json carries the estimate beside the FE's
// peak.
TEST(ThirdProbeThermal, AStopTooHotForTheModelIsRefusedBeforeTheFe) {
  fs::remove_all(tmp("hot"));
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("hot/disc.msh"));
  auto r = fe_thermal_test::run_thermal(
      "--mesh " + mesh.string() + " --output " + tmp("hot/out-refused").string() +
          " --quiet --set 'Stop/Line pressure=500' --set 'Stop/Initial speed=3000'",
      tmp("hot/refused.log"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("error: the stop's frictional heat alone raises the friction faces to "
                          "about 3054 °C at t = 3.08 s"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("check the stop's energy (Stop/Line pressure, Stop/Initial speed"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(tmp("hot/out-refused")));

  r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --output " +
                                       tmp("hot/out-warned").string() +
                                       " --quiet --set 'Time stepping/End time=0.6'"
                                       " --set 'Time stepping/Time step=0.05'"
                                       " --set 'Time stepping/Output interval=0.05'"
                                       " --set 'Coupling/Pressure grid angles=36'"
                                       " --set 'Output/Angles=36'"
                                       " --set 'Stop/Line pressure=500' --set 'Stop/Initial "
                                       "speed=3000' --set 'Stop/Stop duration=1'",
                                   tmp("hot/warned.log"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("above grey iron's melting near 1150 °C"), std::string::npos) << r.output;

  r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --output " +
                                       tmp("hot/out-paper").string() + short_run,
                                   tmp("hot/paper.log"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  std::ifstream in(tmp("hot/out-paper/summary.json"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"face_heating_estimate\""), std::string::npos) << text;
}

// ------------------------------------------------------------------ found by the fourth probe
// A mesh of flat cells (every node at z = 0) made the elasticity's factorisation fail asking "is
// the body supported?"; a history whose speed_rpm was in rad/s (the angle columns intact) heated
// the disc from the wrong speed without a word; one written in reverse likewise.
TEST(ThirdProbeThermal, DegenerateMeshesAndHistoriesThatContradictThemselvesAreNamed) {
  fs::remove_all(tmp("probe4"));
  fs::create_directories(tmp("probe4"));
  fe_thermal_test::write_disc_mesh(tmp("probe4/flat.msh"), false, [](const dealii::Point<3>& p) {
    return dealii::Point<3>(p[0], p[1], 0.0);
  });
  auto r = fe_thermal_test::run_thermal("--mesh " + tmp("probe4/flat.msh").string() + " --output " +
                                            tmp("probe4/out-flat").string() + short_run,
                                        tmp("probe4/flat.log"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("flat.msh': cell 1 (material id "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("m^3: a degenerate (flat or inverted) hexahedron"), std::string::npos)
      << r.output;

  // 300 rpm for 0.3 s (1.5 revolutions in angle_deg and revolutions), speed_rpm in rad/s.
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("probe4/disc.msh"));
  const auto write = [&](const std::string& name, double speed_factor, bool reversed) {
    const fs::path file = tmp("probe4/" + name + ".csv");
    std::ofstream f(file);
    f << "time_s,speed_rpm,angle_deg,revolutions,pressure_bar,mu\n";
    for (int k = 0; k <= 30; ++k) {
      // (the rising history's revolutions integrate its speed: 0.5 t + 7.5 t^2)
      const double t = 0.01 * k, rev = reversed ? 0.5 * t + 7.5 * t * t : 5.0 * t;
      const double n = reversed ? 300.0 * (0.1 + 0.9 * t / 0.3) : 300.0 * speed_factor;
      f << t << ',' << n << ',' << std::fmod(360.0 * rev, 360.0) << ',' << rev << ",45,0.4\n";
    }
    return file;
  };
  r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " +
                                       write("rad_s", 2 * M_PI / 60, false).string() +
                                       " --output " + tmp("probe4/out-rad").string() + short_run,
                                   tmp("probe4/rad.log"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("rad_s.csv: column 'speed_rpm' integrates over time_s to 0.15"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("the angle columns (angle_deg, revolutions) to 1.5"), std::string::npos)
      << r.output;
  r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " +
                                       write("rising", 1, true).string() + " --output " +
                                       tmp("probe4/out-rising").string() + short_run,
                                   tmp("probe4/rising.log"));
  EXPECT_NE(r.output.find("rising.csv: the disc speed rises from 30 rpm (line 2) to 300 rpm"),
            std::string::npos)
      << r.output;
}

// ------------------------------------------------------------------ found by the fifth probe
// A history whose mu column (1.99) contradicts its torque_Nm (a mu of 0.437 at its pressure)
// heated the disc from mu without a word (104 °C instead of 62 °C). The two columns' friction
// work must agree within a factor 2.
TEST(ThirdProbeThermal, AHistoryWhoseMuContradictsItsTorqueIsAnError) {
  fs::remove_all(tmp("probe5_mu"));
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("probe5_mu/disc.msh"));
  const auto write = [&](const std::string& name, double mu, double mu_of_torque) {
    const fs::path file = tmp("probe5_mu/" + name + ".csv");
    std::ofstream f(file);
    f << "time_s,speed_rpm,pressure_bar,mu,torque_Nm\n";
    for (int k = 0; k <= 30; ++k) {
      const double n = 300.0 * (1 - k / 30.0);
      f << 0.01 * k << ',' << n << ",45," << mu << ',' << mu_of_torque * 2 * 45e5 * 1.96e-3 * 0.0957
        << '\n';
    }
    return file;
  };
  auto r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " +
                                            write("mu_199", 1.99, 0.437).string() + " --output " +
                                            tmp("probe5_mu/out-199").string() + short_run,
                                        tmp("probe5_mu/199.log"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("mu_199.csv': the friction work of its torque_Nm column over [0, 0.2] "
                          "s is 0.2"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("contradict each other; expected within a factor 2"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(tmp("probe5_mu/out-199")));
  // The same mu in both (the pads' centroid radius is not exactly R_e): accepted.
  r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " +
                                       write("agree", 0.437, 0.437).string() + " --output " +
                                       tmp("probe5_mu/out-agree").string() + short_run,
                                   tmp("probe5_mu/agree.log"));
  EXPECT_EQ(r.status, 0) << r.output;
}

// A 200 s stop at the paper's pressure and speed ran the FE to t = 99 s, then ended with "the
// disc surface reached 1975 °C" (a 150 s one reported 1940 °C as a result): the semi-infinite
// estimate (545 °C) misses a stop that heats the plates through. The disc's mean temperature
// with all the heat kept, from the mesh's volume, now refuses it before the FE.
TEST(ThirdProbeThermal, ALongStopThatHeatsTheDiscThroughIsRefusedBeforeTheFe) {
  fs::remove_all(tmp("probe5_long"));
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("probe5_long/disc.msh"));
  auto r = fe_thermal_test::run_thermal(
      "--mesh " + mesh.string() + " --output " + tmp("probe5_long/out-200").string() +
          " --quiet --set 'Stop/Stop duration=200' --set 'Time stepping/End time=200'"
          " --set 'Time stepping/Time step=0.5' --set 'Time stepping/Output interval=0.5'",
      tmp("probe5_long/200.log"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("raises the whole disc ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("where the convection's air-property correlations end"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(tmp("probe5_long/out-200")));
  EXPECT_FALSE(fs::exists(tmp("probe5_long/out-200.checkpoint")));
}

// The disc-mean estimate against a truth built without the code: the friction work of a stop
// whose speed falls linearly (300 rpm to 0 in 0.3 s, 45 bar, mu 0.4, the trapezoid of the
// history exact), in closed form over the run's 0.2 s, W = mu P s (2 R_c) omega_0 (0.2 - 0.2^2 /
// 0.6), with the torque arm of a uniform pressure on the 66-120 mm pad, R_c = 2/3 (R_o^3 - R_i^3)
// / (R_o^2 - R_i^2) = 95.61 mm, and the disc's share from Table 2's effusivities, eta = e_d /
// (e_d + e_p) = 0.8364; the mean rise eta W / (rho c V) with V the volume of the mesh as deal.II
// reads it. The code takes R_c from the pad's faces on the mesh and the work from the history's
// samples: within 1 % (the coarse disc's 36-gon faces).
TEST(ThirdProbeThermal, TheDiscMeanEstimateIsTheStopsFrictionWorkOverTheDiscsHeatCapacity) {
  fs::remove_all(tmp("disc_mean"));
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("disc_mean/disc.msh"));
  const fs::path history = tmp("disc_mean/linear.csv");
  {
    std::ofstream f(history);
    f << "time_s,speed_rpm,pressure_bar,mu\n";
    for (int k = 0; k <= 30; ++k)
      f << 0.01 * k << ',' << 300.0 * (1 - k / 30.0) << ",45,0.4\n";
  }
  const auto r =
      fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " + history.string() +
                                       " --output " + tmp("disc_mean/out").string() + short_run,
                                   tmp("disc_mean/run.log"));
  ASSERT_EQ(r.status, 0) << r.output;
  nlohmann::json j;
  std::ifstream(tmp("disc_mean/out/summary.json")) >> j;
  ASSERT_TRUE(j.contains("face_heating_estimate")) << j.dump();

  dealii::Triangulation<3> tria;
  dealii::GridIn<3> grid_in;
  grid_in.attach_triangulation(tria);
  std::ifstream msh(mesh);
  grid_in.read_msh(msh);
  const double V = dealii::GridTools::volume(tria);

  const double Ri = 0.066, Ro = 0.120;
  const double Rc = 2.0 / 3.0 * (Ro * Ro * Ro - Ri * Ri * Ri) / (Ro * Ro - Ri * Ri);
  const double e_disc = std::sqrt(52.0 * 7200.0 * 535.0),
               e_lining = std::sqrt(2.06 * 3600.0 * 1034.0);
  const double eta = e_disc / (e_disc + e_lining);
  EXPECT_NEAR(eta, 0.8364, 1e-4);
  EXPECT_NEAR(j["heat_partition_disc_share"].get<double>(), eta, 1e-4);
  const double omega0 = 300.0 * M_PI / 30.0;
  const double W = 0.4 * 45e5 * 1.96e-3 * 2.0 * Rc * omega0 * (0.2 - 0.2 * 0.2 / 0.6);
  const double rise = eta * W / (7200.0 * 535.0 * V);
  const double code_rise = j["face_heating_estimate"]["disc_mean_value_C"].get<double>() - 50.0;
  EXPECT_NEAR(code_rise, rise, 0.01 * rise) << "V = " << V << " m^3, R_c = " << Rc << " m";
}

// ------------------------------------------------------------------ found by the sixth probe
// Brake/Pad outer radius = 2000 mm with a history whose torque and mu agree: the history check
// blamed the history's columns and the piston area; it names the pads' mean radius and the
// entries now. Pad contact/Leading half angle = 179 (in range) blamed the load-point offset the
// user never set; it names the half angles now.
TEST(ThirdProbeThermal, PadGeometryThatContradictsTheStopIsNamedNotTheHistoryOrTheOffset) {
  fs::remove_all(tmp("probe6_pad"));
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("probe6_pad/disc.msh"));
  const fs::path history = tmp("probe6_pad/h.csv");
  {
    std::ofstream f(history);
    f << "time_s,speed_rpm,pressure_bar,mu,torque_Nm\n";
    for (int k = 0; k <= 30; ++k)
      f << 0.01 * k << ',' << 300.0 * (1 - k / 30.0) << ",45,0.4,"
        << 0.4 * 2 * 45e5 * 1.96e-3 * 0.0957 << '\n';
  }
  auto r = fe_thermal_test::run_thermal(
      "--mesh " + mesh.string() + " --history " + history.string() + " --output " +
          tmp("probe6_pad/out").string() + short_run + " --set 'Brake/Pad outer radius=2000'",
      tmp("probe6_pad/outer.log"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("mm from Brake/Pad inner radius and Pad outer radius): the columns, or "
                          "the pads, contradict each other"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(tmp("probe6_pad/out")));
  r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " + history.string() +
                                       " --output " + tmp("probe6_pad/out").string() + short_run +
                                       " --set 'Pad contact/Leading half angle=179'",
                                   tmp("probe6_pad/angle.log"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("Pad contact/Leading half angle = 179°, Trailing half angle = 38.317°: a "
                          "pad face spanning 217.317° has its area centroid"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("load point offset"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp("probe6_pad/out")));
}
