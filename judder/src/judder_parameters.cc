#include "judder/judder_parameters.h"

#include "common/errors.h"
#include "common/face_runout.h"
#include "common/parameters.h"

#include <cmath>

namespace judder {

using common::Patterns::Anything;
using common::Patterns::Bool;
using common::Patterns::Double;
using common::Patterns::Integer;
using common::Patterns::Selection;

namespace {

std::string list(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + common::cat(v[i]);
  return s;
}
} // namespace

JudderRunParameters::JudderRunParameters() {
  // Derived members: model_parameters() / friction_options() fill them; NaN here so that a use
  // of the raw copy cannot pass for a value.
  const double nan = std::nan("");
  model.P0 = model.R_e = model.s = model.inertia = nan;
  friction.effective_radius_m = friction.rolling_radius_m = nan;
}

JudderModel::Parameters JudderRunParameters::model_parameters() const {
  JudderModel::Parameters m = model;
  m.P0 = stop.line_pressure_Pa();
  m.R_e = brake.effective_radius_m();
  m.s = brake.piston_area_m2;
  m.inertia = inertia();
  return m;
}

MagicFormulaFriction::Options JudderRunParameters::friction_options() const {
  MagicFormulaFriction::Options f = friction;
  f.effective_radius_m = brake.effective_radius_m();
  f.rolling_radius_m = rolling_radius_m;
  return f;
}

double JudderRunParameters::inertia() const {
  return given_inertia_kgm2 > 0 ? given_inertia_kgm2
                                : quarter_vehicle_mass_kg * rolling_radius_m * rolling_radius_m;
}

double JudderRunParameters::max_friction_coefficient() const {
  double mu_max = model.mu_constant;
  if (!model.constant_mu)
    for (std::size_t i = 0; i < friction.D.size(); ++i)
      mu_max = std::max({mu_max, friction.D[i], friction.y_s[i]});
  return mu_max;
}

double JudderRunParameters::max_clamped_torque_Nm() const {
  return max_friction_coefficient() * 2 * stop.line_pressure_Pa() * brake.piston_area_m2 *
         brake.effective_radius_m();
}

void JudderRunParameters::declare(common::ParameterHandler& prm) {
  // P0, omega0, T0 (Stop/...) and R_e, s (Brake/...): shared with the other stages.
  common::StopConditions::declare(prm);
  common::BrakeGeometry::declare(prm);
  const JudderModel::Parameters m;
  const MagicFormulaFriction::Options f;
  prm.enter_subsection("Caliper");
  {
    prm.declare_entry("Inner pad mass", "0.48", Double(1e-4, 100), "[kg] m_pi (paper: 0.48)");
    prm.declare_entry("Outer pad mass", "0.48", Double(1e-4, 100), "[kg] m_po (paper: 0.48)");
    prm.declare_entry("Inner pad inertia", "9e-7", Double(1e-12, 1),
                      "[kg m^2] J_pi, pad rotation about its mass centre (paper: 9e-7, NOTES "
                      "12: a 1.4 mm radius of gyration; a 128 mm pad would give ~6e-4)");
    prm.declare_entry("Outer pad inertia", "9e-7", Double(1e-12, 1), "[kg m^2] J_po (paper: 9e-7)");
    prm.declare_entry("Piston mass", "0.77", Double(1e-4, 100), "[kg] m_h (paper: 0.77)");
    prm.declare_entry("Caliper mass", "2.65", Double(1e-3, 1000), "[kg] m_c (paper: 2.65)");
    // The maximum: 1e10 N/m is just above the stiffest pad a compressibility test gives
    // (80 kN on a 50 cm^2 pad at 160 bar over ~10 um: 8e9 N/m). Beyond it the back-plate
    // stick-slip on the stiff contact takes sub-microsecond steps (300 rpm stop: 0.2 s of
    // integration at 1e10, 2.3 s at 3e10, 74 s at 1e11 with the torque dropping to 0 and the
    // BTV 12 times that of 1e10; 1e12: ~10 min for the start-up alone): outside the model's use.
    prm.declare_entry("Disc-pad stiffness", "7.4e7", Double(1e3, 1e10),
                      "[N/m] k_p1 = k_p2 = k_p3 = k_pd/3, each of the 3 disc contacts per pad "
                      "(at most 1e10: docs/judder.md)");
    prm.declare_entry("Disc-pad damping", "1e3", Double(0, 1e8),
                      "[N s/m] c_p1 = c_p2 = c_p3 = c_pd/3");
    prm.declare_entry("Unilateral pad contact", m.unilateral_contact ? "true" : "false", Bool(),
                      "[-] true: a disc-pad contact opens instead of pulling when its total "
                      "force (the preload P0 s / 3 plus the dynamic force) would become "
                      "tensile (pad lift-off at a large DTV); false: the paper's linear "
                      "contact, valid only while every contact stays compressed");
    prm.declare_entry("Pad-piston stiffness", "4e8", Double(1e3, 1e12),
                      "[N/m] k_ph1 = k_ph2 = k_ph/2, each of the 2 piston contacts (P4, P5)");
    prm.declare_entry("Pad-piston damping", "10", Double(0, 1e8), "[N s/m] c_ph1 = c_ph2");
    prm.declare_entry("Pad-caliper stiffness", "3.48e7", Double(1e3, 1e12),
                      "[N/m] k_pc1 = k_pc2 = k_pc/2, each of the 2 finger contacts (P4, P5)");
    prm.declare_entry("Pad-caliper damping", "20", Double(0, 1e8), "[N s/m] c_pc1 = c_pc2");
    prm.declare_entry("Piston-caliper stiffness", "3.48e7", Double(1e3, 1e12),
                      "[N/m] k_hc (hydraulic column and seal)");
    prm.declare_entry("Piston-caliper damping", "6e3", Double(0, 1e8), "[N s/m] c_hc");
    prm.declare_entry("Pad-carrier stiffness", "1.93e7", Double(1e3, 1e12),
                      "[N/m] k_pci = k_pco, tangential abutment of each pad");
    prm.declare_entry("Pad-carrier damping", "12", Double(0, 1e8), "[N s/m] c_pci = c_pco");
    prm.declare_entry("Caliper-carrier stiffness", "7.5e8", Double(0, 1e13),
                      "[N/m] k_cc1 = k_cc2 = k_cc/2 (guide pins); Eq. (4) uses 2 x_c (k_cc1 + "
                      "k_cc2), i.e. 3e9 N/m to ground: a rigidly fixed caliper (erratum 3)");
    prm.declare_entry("Caliper-carrier damping", "10", Double(0, 1e8), "[N s/m] c_cc1 = c_cc2");
  }
  prm.leave_subsection();
  prm.enter_subsection("Geometry");
  {
    prm.declare_entry("L1", "0.02", Double(1e-4, 0.5),
                      "[m] tangential distance P1-P2 and P2-P3 (disc contacts)");
    prm.declare_entry("L2i", "0.0162", Double(1e-4, 0.5),
                      "[m] tangential distance of the piston contacts P4, P5 from the centre line");
    prm.declare_entry("L2o", "0.0325", Double(1e-4, 0.5),
                      "[m] tangential distance of the finger contacts P4, P5 from the centre line");
    prm.declare_entry("L3", "0.0075", Double(0, 0.5),
                      "[m] normal distance from the pad mass centre to its back face");
    prm.declare_entry("L4", "0.0125", Double(0, 0.5),
                      "[m] normal distance from the pad mass centre to its friction face");
    prm.declare_entry("L5", "0.064", Double(0, 0.5),
                      "[m] tangential distance from the centre line to the leading abutment lug");
    prm.declare_entry("Contact spacing", "12", Double(0, 90),
                      "[deg] disc angle between P1, P2, P3 at R_e (L1 / R_e = 11.97 deg)");
  }
  prm.leave_subsection();
  prm.enter_subsection("Friction");
  {
    prm.declare_entry("Disc-pad model", "magic formula", Selection("magic formula|constant"),
                      "[-] mu_pd: the magic-formula law of Eq. (15) or a constant");
    prm.declare_entry("Constant coefficient", "0.4", Double(0, 2),
                      "[-] mu_pd when Disc-pad model = constant");
    prm.declare_entry("Velocity variable", "sliding speed m/s",
                      Selection("sliding speed m/s|angular speed rad/s|vehicle speed m/s|"
                                "vehicle speed km/h"),
                      "[-] the x of Eq. (15), whose unit the paper does not give (erratum 9): "
                      "omega R_e [m/s], omega [rad/s], omega R_t [m/s] or 3.6 omega R_t [km/h]");
    prm.declare_entry("Pressure source", "applied", Selection("applied|instantaneous"),
                      "[-] which pressure selects the factors of Table 1: the applied line "
                      "pressure P0 or the instantaneous brake pressure P_b");
    prm.declare_entry("Pressure interpolation", "piecewise linear",
                      Selection("piecewise linear|quadratic fit"),
                      "[-] factors between the table pressures: piecewise linear (extended "
                      "linearly beyond the ends) or a least-squares quadratic in P");
    prm.declare_entry("Table pressures", list(f.pressures_bar), Anything(),
                      "[bar] pressures of Table 1 (comma-separated, increasing)");
    prm.declare_entry("Table y_s", list(f.y_s), Anything(), "[-] y_s per table pressure");
    prm.declare_entry("Table D", list(f.D), Anything(), "[-] D per table pressure");
    prm.declare_entry("Table E", list(f.E), Anything(), "[-] E per table pressure");
    prm.declare_entry("Table alpha", list(f.alpha_deg), Anything(),
                      "[deg] alpha per table pressure (45 bar: 71.169, erratum 10; the printed "
                      "91.169 makes tan(alpha) < 0)");
    prm.declare_entry("c1", "-2", Double(-10, 10),
                      "[-] c1 of C = 1 + [1 + c1/pi asin(y_s/D)]; -2 makes mu -> y_s at large x "
                      "(erratum 9)");
    prm.declare_entry("Piston-pad coefficient", "0.43", Double(0, 2), "[-] mu_ph");
    prm.declare_entry("Caliper-pad coefficient", "0.43", Double(0, 2), "[-] mu_pc");
    prm.declare_entry("Inner pad-carrier coefficient", "0.43", Double(0, 2), "[-] mu_pci");
    prm.declare_entry("Outer pad-carrier coefficient", "0.43", Double(0, 2), "[-] mu_pco");
    prm.declare_entry("Auxiliary friction model", "coulomb", Selection("coulomb|linear"),
                      "[-] F_rh, F_rc, F_pci, F_pco: regularised Coulomb opposing the sliding "
                      "velocity (dissipative, erratum 2) or Eqs. (7)-(10) as printed (linear, "
                      "non-conservative: can flutter)");
    prm.declare_entry("Coulomb regularisation velocity", "1e-4", Double(1e-8, 1),
                      "[m/s] v_eps of F = mu |N| tanh(v / v_eps)");
  }
  prm.leave_subsection();
  prm.enter_subsection("Stop");
  {
    prm.declare_entry("Quarter vehicle mass", "435", Double(1, 1e5),
                      "[kg] m_v of Eq. (14) (paper: 435)");
    prm.declare_entry("Rolling radius", "0.28", Double(0.05, 5), "[m] R_t of Eq. (14)");
    prm.declare_entry("Rotating inertia", "0", Double(0, 1e5),
                      "[kg m^2] I of I omega' = -M_b; 0 = m_v R_t^2 (34.1, the dynamometer's 34)");
    prm.declare_entry("Standstill speed", "1", Double(0, 1000),
                      "[rpm] the stop ends when the disc speed falls to this value (the magic "
                      "formula's mu -> 0 at x = 0 makes the last rpm decay exponentially)");
    prm.declare_entry("Maximum duration", "30", Double(1e-3, 3600),
                      "[s] the run ends here if the disc has not stopped");
    prm.declare_entry("Initial disc angle", "0", Double(-360, 360),
                      "[deg] a(0), disc-frame angle at the pad centre line at t = 0");
    prm.declare_entry("Start-up revolutions", "3", Double(0, 100),
                      "[rev] the initial state is the end of a run of this many revolutions at "
                      "the frozen initial speed (brake applied, inputs of t = 0), started on the "
                      "quasi-static response: the steady judder response at t = 0, with the "
                      "hysteretic Coulomb-held tangential pad motion on its cycle; 0 = start on "
                      "the frictionless quasi-static response (a start-up transient)");
  }
  prm.leave_subsection();
  prm.enter_subsection("Excitation");
  {
    prm.declare_entry("DTV0 source", "harmonics", Selection("harmonics|file|none"),
                      "[-] initial DTV0 from a harmonic spec or a dtv0.csv (--dtv), or none");
    prm.declare_entry("DTV0 harmonics", calibrated_dtv0_harmonics, Anything(),
                      "[um] 'order:amplitude_um:phase_deg; ...' of DTV0 = sum A cos(n phi - psi) "
                      "(A = half the peak-to-peak). Default 2:46:0 is CALIBRATED to the paper's "
                      "without-T-M max BPV 6.5 bar (Fig. 9 is not available)");
    prm.declare_entry("DTV0 file", "", Anything(),
                      "[-] dtv0.csv (measured-run format); used when DTV0 source = file");
    prm.declare_entry("DTV0 radius", "0", Double(0, 2000),
                      "[mm] radius at which the file's DTV0 is taken (linear across the measured "
                      "radii); 0 = R_e");
    prm.declare_entry("DTV0 file harmonics", std::to_string(default_dtv0_file_harmonics),
                      Integer(1, 500),
                      "[-] orders of the file's DTV0 kept (Fourier series of its periodic "
                      "linear interpolant)");
    prm.declare_entry("Thermal table", "", Anything(),
                      "[-] dtvT.csv (brake-judder-dtvT/1), DTV_T(t, phi) of Eq. (16); empty = "
                      "without T-M");
    prm.declare_entry("Thermal harmonics", "30", Integer(1, 500),
                      "[-] orders of DTV_T kept per table row");
    prm.declare_entry("Include thermal mean", "false", Bool(),
                      "[-] whether the circumferential mean of DTV_T (uniform growth) enters the "
                      "contacts; default false: at constant applied pressure a slow uniform "
                      "thickening is absorbed by the fluid, not turned into pressure");
  }
  prm.leave_subsection();
  prm.enter_subsection("Integrator");
  {
    prm.declare_entry("Relative tolerance", "1e-5", Double(1e-12, 1e-1),
                      "[-] local error tolerance of the RODAS3 step-size control (1e-5: BPV and "
                      "BTV within 0.1 % of a 1000x tighter run, docs/judder.md)");
    prm.declare_entry("Displacement tolerance", "1e-9", Double(1e-16, 1e-3),
                      "[m] absolute tolerance of the displacements (velocities, rotations, "
                      "angle and speed get consistent scales); 1 nm against 20 um responses");
    prm.declare_entry("Maximum step", "5e-4", Double(1e-8, 0.1), "[s] upper bound of the step");
    prm.declare_entry("Initial step", "1e-6", Double(1e-12, 0.1), "[s] first trial step");
  }
  prm.leave_subsection();
  prm.enter_subsection("Output");
  {
    prm.declare_entry("Sample rate", "2000", Double(1, 1e6),
                      "[Hz] rate of the rows of timeseries.csv");
    prm.declare_entry("Extra columns", "true", Bool(),
                      "[-] write model states, contact and friction forces after the standard "
                      "columns");
    prm.declare_entry("Write analysis", "true", Bool(),
                      "[-] write the analysis folder (per-revolution statistics, order maps, STFT; "
                      "subsection Analysis)");
    prm.declare_entry("Quiet", "false", Bool(), "[-] no progress lines on stderr");
  }
  prm.leave_subsection();
}

JudderRunParameters JudderRunParameters::parse(common::ParameterHandler& prm) {
  JudderRunParameters r;
  auto& m = r.model;
  prm.enter_subsection("Caliper");
  m.m_pi = prm.get_double("Inner pad mass");
  m.m_po = prm.get_double("Outer pad mass");
  m.J_pi = prm.get_double("Inner pad inertia");
  m.J_po = prm.get_double("Outer pad inertia");
  m.m_h = prm.get_double("Piston mass");
  m.m_c = prm.get_double("Caliper mass");
  m.k_p = prm.get_double("Disc-pad stiffness");
  m.c_p = prm.get_double("Disc-pad damping");
  m.unilateral_contact = prm.get_bool("Unilateral pad contact");
  m.k_ph = prm.get_double("Pad-piston stiffness");
  m.c_ph = prm.get_double("Pad-piston damping");
  m.k_pc = prm.get_double("Pad-caliper stiffness");
  m.c_pc = prm.get_double("Pad-caliper damping");
  m.k_hc = prm.get_double("Piston-caliper stiffness");
  m.c_hc = prm.get_double("Piston-caliper damping");
  m.k_pci = m.k_pco = prm.get_double("Pad-carrier stiffness");
  m.c_pci = m.c_pco = prm.get_double("Pad-carrier damping");
  m.k_cc = prm.get_double("Caliper-carrier stiffness");
  m.c_cc = prm.get_double("Caliper-carrier damping");
  prm.leave_subsection();
  prm.enter_subsection("Geometry");
  m.L1 = prm.get_double("L1");
  m.L2i = prm.get_double("L2i");
  m.L2o = prm.get_double("L2o");
  m.L3 = prm.get_double("L3");
  m.L4 = prm.get_double("L4");
  m.L5 = prm.get_double("L5");
  m.contact_spacing_deg = prm.get_double("Contact spacing");
  prm.leave_subsection();
  prm.enter_subsection("Friction");
  m.constant_mu = prm.get("Disc-pad model") == "constant";
  m.mu_constant = prm.get_double("Constant coefficient");
  auto& f = r.friction;
  f.velocity = MagicFormulaFriction::parse_velocity_variable(prm.get("Velocity variable"));
  m.friction_pressure = prm.get("Pressure source") == "instantaneous"
                            ? JudderModel::FrictionPressure::instantaneous
                            : JudderModel::FrictionPressure::applied;
  f.interpolation = prm.get("Pressure interpolation") == "quadratic fit"
                        ? MagicFormulaFriction::PressureInterpolation::quadratic_fit
                        : MagicFormulaFriction::PressureInterpolation::piecewise_linear;
  f.pressures_bar =
      common::parse_double_list(prm.get("Table pressures"), "Friction/Table pressures");
  f.y_s = common::parse_double_list(prm.get("Table y_s"), "Friction/Table y_s");
  f.D = common::parse_double_list(prm.get("Table D"), "Friction/Table D");
  f.E = common::parse_double_list(prm.get("Table E"), "Friction/Table E");
  f.alpha_deg = common::parse_double_list(prm.get("Table alpha"), "Friction/Table alpha");
  f.c1 = prm.get_double("c1");
  m.mu_ph = prm.get_double("Piston-pad coefficient");
  m.mu_pc = prm.get_double("Caliper-pad coefficient");
  m.mu_pci = prm.get_double("Inner pad-carrier coefficient");
  m.mu_pco = prm.get_double("Outer pad-carrier coefficient");
  m.auxiliary = prm.get("Auxiliary friction model") == "linear"
                    ? JudderModel::AuxiliaryFriction::linear
                    : JudderModel::AuxiliaryFriction::coulomb;
  m.v_eps = prm.get_double("Coulomb regularisation velocity");
  prm.leave_subsection();
  r.stop = common::StopConditions::parse(prm);
  r.brake = common::BrakeGeometry::parse(prm);
  prm.enter_subsection("Stop");
  r.quarter_vehicle_mass_kg = prm.get_double("Quarter vehicle mass");
  r.rolling_radius_m = prm.get_double("Rolling radius");
  r.given_inertia_kgm2 = prm.get_double("Rotating inertia");
  r.standstill_speed_rpm = prm.get_double("Standstill speed");
  r.max_duration_s = prm.get_double("Maximum duration");
  r.initial_angle_deg = prm.get_double("Initial disc angle");
  r.startup_revolutions = prm.get_double("Start-up revolutions");
  prm.leave_subsection();
  common::require(r.standstill_speed_rpm < r.stop.initial_speed_rpm,
                  common::cat("Stop/Standstill speed = ", r.standstill_speed_rpm,
                              " rpm must be below Stop/Initial speed = ", r.stop.initial_speed_rpm,
                              " rpm"));
  // mu -> 0 at zero slip (the magic formula's x = 0, and the Coulomb regularisation's tanh) makes
  // the last rpm decay exponentially: a standstill of 0 rpm is never reached (300 rpm with 0 rpm
  // simulated the full Maximum duration, 30 s, down to 3e-186 rpm). A constant mu reaches 0.
  common::require(r.standstill_speed_rpm > 0 || m.constant_mu,
                  common::cat("Stop/Standstill speed = ", r.standstill_speed_rpm,
                              " rpm is never reached: the magic formula's mu -> 0 at zero slip "
                              "makes the speed decay exponentially near standstill; expected "
                              "above 0 rpm (default 1 rpm), or Friction/Disc-pad model = "
                              "constant"));
  // The friction table first (its counts and ranges, naming the entries): the bound below reads
  // it (a Table D of 1e308 was blamed on the rotating inertia).
  if (!m.constant_mu)
    (void)MagicFormulaFriction(r.friction);
  {
    // The disc must turn at least once before it stops, or there is no judder to compute (a
    // rotating inertia of 1e-12 kg m^2 stopped it in 1e-14 s: the integrator failed naming no
    // parameter). Bound from below: the largest mu the friction law can give.
    const double mu_max = r.max_friction_coefficient();
    // No friction at all: no brake torque, the disc coasts for Stop/Maximum duration and the
    // run ended "NOT ended" with exit 0 (Constant coefficient = 0, in its range).
    common::require(mu_max > 0,
                    common::cat("Friction/Constant coefficient = ", m.mu_constant,
                                " with Friction/Disc-pad model = constant: no friction, no brake "
                                "torque; the disc would never slow (expected a friction "
                                "coefficient above 0; the paper's pads: about 0.4)"));
    const double torque = r.max_clamped_torque_Nm();
    const double omega0 = r.stop.initial_speed_rpm * 2 * M_PI / 60;
    const double t_stop = r.inertia() * omega0 / torque;
    const double t_rev = 2 * M_PI / omega0;
    // Under the largest torque the speed falls at most linearly: the disc turns omega0 t_stop / 2
    // before it stops (the bound compared t_stop with one revolution's time, which let through a
    // stop of 0.79 revolutions: mu = 2 at 300 rpm, then "no complete revolution" after the run).
    const double revolutions = omega0 * t_stop / 2 / (2 * M_PI);
    common::require(
        revolutions >= 1.0,
        common::cat(
            "the disc would stop within ", t_stop, " s, before its first revolution (at most ",
            revolutions, " revolutions; one takes ", t_rev, " s at Stop/Initial speed = ",
            r.stop.initial_speed_rpm, " rpm): the rotating inertia ", r.inertia(),
            " kg m^2 (Stop/Rotating inertia, or Stop/Quarter vehicle mass x Stop/Rolling "
            "radius^2 when it is 0) against a brake torque of up to ",
            torque, " N m (mu up to ", mu_max, " x 2 x Stop/Line pressure = ",
            r.stop.line_pressure_bar, " bar x Brake/Piston area = ", r.brake.piston_area_m2,
            " m^2 x Brake/Effective radius = ", r.brake.effective_radius_mm,
            " mm); a stop of one revolution needs I omega0^2 >= 4 pi x torque: raise the "
            "inertia or the initial "
            "speed, or lower the line pressure, the piston area or the friction (the paper: 34.1 "
            "kg m^2, 1200 rpm, 45 bar, 1.96e-3 m^2)"));
  }
  prm.enter_subsection("Excitation");
  r.dtv0_source = prm.get("DTV0 source");
  r.dtv0_harmonics = prm.get("DTV0 harmonics");
  r.dtv0_file = prm.get("DTV0 file");
  r.dtv0_radius_mm = prm.get_double("DTV0 radius");
  r.dtv0_file_harmonics = prm.get_integer("DTV0 file harmonics");
  r.thermal_file = prm.get("Thermal table");
  r.thermal_harmonics = prm.get_integer("Thermal harmonics");
  r.thermal_include_mean = prm.get_bool("Include thermal mean");
  prm.leave_subsection();
  if (r.dtv0_source == "harmonics")
    (void)common::parse_harmonics(r.dtv0_harmonics, "Excitation/DTV0 harmonics");
  // A file the source does not select would be ignored without a word.
  common::require(r.dtv0_source == "file" || r.dtv0_file.empty(),
                  common::cat("Excitation/DTV0 file = '", common::printable(r.dtv0_file),
                              "' is set, but Excitation/DTV0 source = ", r.dtv0_source,
                              " would ignore it: set Excitation/DTV0 source = file (or give the "
                              "file with --dtv), or leave Excitation/DTV0 file empty"));
  prm.enter_subsection("Integrator");
  r.relative_tolerance = prm.get_double("Relative tolerance");
  r.displacement_tolerance_m = prm.get_double("Displacement tolerance");
  r.max_step_s = prm.get_double("Maximum step");
  r.initial_step_s = prm.get_double("Initial step");
  prm.leave_subsection();
  common::require(r.initial_step_s <= r.max_step_s,
                  common::cat("Integrator/Initial step = ", r.initial_step_s,
                              " s exceeds Integrator/Maximum step = ", r.max_step_s, " s"));
  prm.enter_subsection("Output");
  r.sample_rate_Hz = prm.get_double("Sample rate");
  r.extra_columns = prm.get_bool("Extra columns");
  r.write_analysis = prm.get_bool("Write analysis");
  r.quiet = prm.get_bool("Quiet");
  prm.leave_subsection();
  return r;
}

} // namespace judder
