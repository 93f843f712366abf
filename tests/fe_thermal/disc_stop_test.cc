// The disc-level stop simulation (ThermalProblem) on a small solid annular disc: energy
// conservation over a stop, and the DTV_T content with and without thermo-mechanical coupling.
#include "fe_thermal/annular_disc.h"
#include "fe_thermal/thermal_problem.h"

#include "common/thermal_dtv_table.h"

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>

using namespace fe_thermal;
namespace fs = std::filesystem;

namespace {

double second_order_pp(const std::vector<double>& v) {
  std::complex<double> s = 0;
  for (std::size_t j = 0; j < v.size(); ++j)
    s += v[j] * std::polar(1.0, -2.0 * 2 * M_PI * j / v.size());
  return 4.0 * std::abs(s) / v.size();
}

struct Case {
  std::string mode = "none";
  double dtv0_pp_um = 0.0; // 2nd-order DTV0, peak-to-peak, split evenly between the faces
  double stop_s = 1.0;
  double end_s = 1.0;
  double dt = 0.02;
};

ThermalRunSummary run_case(const Case& c, const std::string& name) {
  dealii::ParameterHandler prm;
  ThermalProblem::declare_parameters(prm);
  prm.enter_subsection("Stop");
  prm.set("Stop duration", c.stop_s);
  prm.leave_subsection();
  prm.enter_subsection("Time stepping");
  prm.set("Time step", c.dt);
  prm.set("End time", c.end_s);
  prm.set("Output interval", 2 * c.dt);
  prm.leave_subsection();
  prm.enter_subsection("Coupling");
  prm.set("Mode", c.mode);
  prm.set("Pressure grid radii", "8");
  prm.set("Pressure grid angles", "72");
  prm.leave_subsection();
  prm.enter_subsection("Output");
  prm.set("Angles", "72");
  prm.set("ParaView interval", "0");
  prm.leave_subsection();
  ThermalProblem problem(prm, MPI_COMM_WORLD);
  AnnularDiscGeometry g;
  g.inner_radius_m = 0.060;
  g.outer_radius_m = 0.128;
  g.thickness_m = 0.022;
  g.n_radial = 6;
  g.n_circumferential = 72;
  g.n_axial = 4;
  if (c.dtv0_pp_um > 0) {
    const double a = 0.25 * c.dtv0_pp_um * 1e-6; // each face carries half of DTV0
    g.inner_runout = [a](double, double phi) { return a * std::cos(2 * phi); };
    g.outer_runout = [a](double, double phi) { return a * std::cos(2 * phi); };
  }
  problem.set_mesh_builder([g](dealii::Triangulation<3>& tria) { make_annular_disc(tria, g); });
  problem.set_output_folder(fs::path(BRAKE_TEST_TMP) / ("disc_stop_" + name));
  problem.set_quiet(true);
  return problem.run();
}

} // namespace

TEST(DiscStop, EnergyIsConservedOverAStopWithinHalfAPercent) {
  Case c;
  const ThermalRunSummary s = run_case(c, "energy");
  // Independent value: for uniform pressure the frictional heat into the disc is
  // eta mu P s omega0 t_s / 2 * (R_c,in + R_c,out), R_c the centroid radius of the pad band,
  // (2/3)(r_o^3 - r_i^3)/(r_o^2 - r_i^2). eta from Charron's partition (Table 2): 0.8364.
  const double ri = 0.066, ro = 0.120;
  const double Rc = 2.0 / 3.0 * (ro * ro * ro - ri * ri * ri) / (ro * ro - ri * ri);
  const double omega0 = 1200 * 2 * M_PI / 60;
  const double expected = 0.8364 * 0.413 * 45e5 * 1.96e-3 * omega0 * 1.0 / 2 * 2 * Rc;
  EXPECT_NEAR(s.heat_in_J, expected, 0.005 * expected);
  EXPECT_NEAR(s.stored_J + s.lost_J, s.heat_in_J, 0.005 * s.heat_in_J);
  EXPECT_GT(s.lost_J, 0.0);
  EXPECT_NEAR(s.friction_work_J, s.heat_in_J, 0.005 * s.heat_in_J);
  // The assembled flux (composite Gauss rule on the faceted faces) needs < 1 % correction to
  // carry the exact friction heat: the load's placement is right, not only its total.
  EXPECT_NEAR(s.min_flux_correction, 1.0, 0.01);
  EXPECT_NEAR(s.max_flux_correction, 1.0, 0.01);
}

TEST(DiscStop, FlatDiscWithoutCouplingHasNoSecondOrderDtvT) {
  Case c;
  const ThermalRunSummary s = run_case(c, "flat_none");
  double mean_growth = 0;
  for (const double v : s.dtv_um.back())
    mean_growth += v / s.dtv_um.back().size();
  EXPECT_GT(mean_growth, 1.0); // the disc does thicken
  for (const auto& row : s.dtv_um)
    EXPECT_LT(second_order_pp(row), 1e-6 * std::max(1.0, mean_growth));
}

TEST(DiscStop, SecondOrderDtv0GrowsSecondOrderDtvTFasterWithThermoMechanicalCoupling) {
  Case c;
  c.dtv0_pp_um = 60;
  c.mode = "thermo-mechanical";
  const ThermalRunSummary tm = run_case(c, "dtv_tm");
  c.mode = "none";
  const ThermalRunSummary none = run_case(c, "dtv_none");
  const std::size_t n = tm.dtv_um.size();
  const double tm_mid = second_order_pp(tm.dtv_um[n / 2]);
  const double tm_end = second_order_pp(tm.dtv_um[n - 1]);
  const double none_end = second_order_pp(none.dtv_um[n - 1]);
  EXPECT_GT(tm_end, tm_mid); // it grows during the stop
  EXPECT_GT(tm_mid, 0.0);
  EXPECT_GT(tm_end, 2.0 * none_end) << "T-M " << tm_end << " um, none " << none_end << " um";
  // Hotter where the disc is thicker: the 2nd-order thermal growth is in phase with DTV0
  // (cos 2 phi peaks at phi = 0 and 180 deg).
  const auto& row = tm.dtv_um.back();
  EXPECT_GT(row[0] + row[row.size() / 2], row[row.size() / 4] + row[3 * row.size() / 4]);
}
