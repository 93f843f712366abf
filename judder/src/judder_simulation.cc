#include "judder/judder_simulation.h"

#include "common/dtv0_checks.h"
#include "common/errors.h"
#include "common/face_runout.h"
#include "common/file_input_checks.h"
#include "common/progress.h"
#include "common/thermal_dtv_table.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>

namespace judder {

namespace {
constexpr double rpm = 2 * M_PI / 60;
constexpr double deg = M_PI / 180;
} // namespace

namespace {
// A measured DTV0 that cannot be what was meant: legal (the run goes on), but said. The judder
// is excited by the thickness variation at r_mm alone (FaceRunout::dtv_um, sampled at 0.05 deg).
void warn_about_dtv0_file(const common::FaceRunout& runout,
                          const JudderRunParameters& p,
                          double r_mm) {
  const auto [lo, hi] = runout.dtv_range_um(r_mm);
  const std::string file = p.dtv0_file_origin.empty()
                               ? "Excitation/DTV0 file = '" + common::printable(p.dtv0_file) + "'"
                               : common::printable(p.dtv0_file_origin);
  // The bound the mesher and the measured-run reader apply (common/dtv0_checks.h): a DTV0 of
  // 1200 um ran to exit 0 with the contacts lifting off every turn (ninth probe).
  {
    const auto all_radii = runout.radii_mm();
    common::require_plausible_dtv0(
        common::max_dtv0_peak_to_peak_um(runout), file,
        all_radii.size() > 1
            ? common::cat(" (inner_um + outer_um over the angles of a ring; the largest of its ",
                          all_radii.size(), " radii)")
            : std::string(" (inner_um + outer_um over the angles of its ring)"),
        "inner_um and outer_um must be in um (nm? a scaled file?)");
  }
  if (hi - lo < 1e-9)
    std::cerr << "[judder] warning: " << file << ": the thickness (inner_um + outer_um) is the "
              << "same at every angle at r = " << r_mm
              << " mm: a zero DTV0, nothing excites the judder (run-out alone does not)\n";
  else if (const auto w =
               common::dtv0_resolution_warning(hi - lo, file, common::cat(" at r = ", r_mm, " mm"));
           !w.empty())
    std::cerr << "[judder] warning: " << w << "\n";
  const auto radii = runout.radii_mm();
  const double ri = p.brake.pad_inner_radius_mm, ro = p.brake.pad_outer_radius_mm;
  // A radius set on the ring but beyond the measured rings: the nearest ring's DTV0 is held.
  if (p.dtv0_radius_mm > 0 && !radii.empty() &&
      (p.dtv0_radius_mm < radii.front() - 0.5 || p.dtv0_radius_mm > radii.back() + 0.5))
    std::cerr << common::cat("[judder] warning: Excitation/DTV0 radius = ", p.dtv0_radius_mm,
                             " mm lies outside the measured radii of ", file, " (", radii.front(),
                             "-", radii.back(), " mm): the DTV0 of the nearest ring (",
                             p.dtv0_radius_mm < radii.front() ? radii.front() : radii.back(),
                             " mm) is used there\n");
  if (const auto w = common::dtv0_radii_warning(
          radii, ri, ro, file,
          common::cat("the DTV0 at r = ", r_mm, " mm is held from the nearest ring"));
      !w.empty())
    std::cerr << "[judder] warning: " << w << "\n";
}
// The integration's work limit for a phase (the start-up run, the stop): 1e6 steps (accepted
// and rejected) and 2e6 per simulated second of the phase (its known or estimated length, or
// the time reached if later), beyond the output samples the steps end on. The paper's stop
// takes 2 600 steps per second, its start-up 3 400; the stiffest contact the model is for
// (Caliper/Disc-pad stiffness 1e10 N/m) 9 400; Geometry/L5 = 0.5 m (its declared maximum)
// about 1e6 in a burst of 3e-10 s steps late in its start-up (9-14 s of CPU for a 300 rpm stop).
// At ~12-25 us a step the limit is under a minute per simulated second. Beyond it an in-range
// setting (Geometry/L3 = 0.5 m: steps of 5e-11 s; Friction/Coulomb regularisation velocity =
// 1e-8 m/s: 446 s for a 300 rpm stop) would run for hours: an error naming the state that
// limits the step.
constexpr double max_steps_per_second = 2e6;
constexpr double min_step_budget = 1e6;

// Checked as the run goes: the steps so far against the allowance of the phase's length.
bool over_step_budget(std::size_t n_steps, double t_reached_s, double output_rate_Hz = 0) {
  return static_cast<double>(n_steps) >
         min_step_budget + (max_steps_per_second + output_rate_Hz) * t_reached_s;
}

[[noreturn]] void throw_step_budget(const char* phase,
                                    double t,
                                    double t_end,
                                    std::size_t n_steps,
                                    double dt,
                                    const std::array<std::size_t, 18>& dominated_by) {
  // The settings that make each state's motion fast.
  const auto hint = [](int i) -> std::string {
    switch (i) {
    case 0:
    case 3:
    case 8:
    case 11:
      return "the pads' normal motion: Caliper/Disc-pad stiffness, Pad-piston stiffness, "
             "Pad-caliper stiffness, Inner/Outer pad mass";
    case 1:
    case 4:
    case 9:
    case 12:
      return "the pads' tangential motion: Caliper/Pad-carrier stiffness, Friction/Coulomb "
             "regularisation velocity and the back-plate friction, Inner/Outer pad mass";
    case 2:
    case 5:
    case 10:
    case 13:
      return "the pads' rotation: Caliper/Inner pad inertia, Outer pad inertia against the "
             "contact stiffnesses at the lever arms Geometry/L1, L2i, L2o, L3, L4, L5, and the "
             "back-plate friction's Friction/Coulomb regularisation velocity";
    case 6:
    case 14:
      return "the piston: Caliper/Piston mass, Piston-caliper stiffness, Pad-piston stiffness";
    case 7:
    case 15:
      return "the caliper: Caliper/Caliper mass, Caliper-carrier stiffness";
    default:
      return "the disc: Stop/Rotating inertia against the brake torque";
    }
  };
  int worst = 0;
  for (int i = 1; i < 18; ++i)
    if (dominated_by[i] > dominated_by[worst])
      worst = i;
  throw common::InputError(common::cat(
      "judder: the ", phase, " took ", n_steps, " integration steps to reach t = ", t, " of ~",
      t_end, " s (the last of ", dt, " s): more than the model is meant to need (", min_step_budget,
      " and ", max_steps_per_second,
      " per simulated second beyond the output samples; the paper's stop takes 2600 per second): a "
      "setting makes the model "
      "too stiff "
      "or its friction too sharp to integrate. The step size is set by ",
      state_names[worst], " (", dominated_by[worst], " of the steps), i.e. ", hint(worst),
      "; check those settings near the ends of their ranges, and Integrator/Relative tolerance, "
      "Displacement tolerance (far below their defaults 1e-5, 1e-9 m they make small steps "
      "everywhere)"));
}
} // namespace

const std::array<const char*, 18> state_names = {
    "x_ni", "x_ti",    "theta_i", "x_no", "x_to",    "theta_o", "x_h", "x_c",   "v_ni",
    "v_ti", "omega_i", "v_no",    "v_to", "omega_o", "v_h",     "v_c", "angle", "speed"};

std::shared_ptr<ThicknessExcitation> make_excitation(const JudderRunParameters& p) {
  auto e = std::make_shared<ThicknessExcitation>();
  const double r_mm = p.dtv0_radius_mm > 0 ? p.dtv0_radius_mm : p.brake.effective_radius_mm;
  if (p.dtv0_source == "harmonics") {
    e->set_dtv0_harmonics(common::parse_harmonics(p.dtv0_harmonics, "Excitation/DTV0 harmonics"));
  } else if (p.dtv0_source == "file") {
    common::require(!p.dtv0_file.empty(),
                    "Excitation/DTV0 source = file but no file given (Excitation/DTV0 file or "
                    "--dtv)");
    // The DTV0 the pads see is the file's at one radius on their friction ring: one off the
    // ring (2000 mm on a 128 mm disc) held the outermost measured ring without a word.
    const double ri = p.brake.pad_inner_radius_mm, ro = p.brake.pad_outer_radius_mm;
    common::require(
        !(p.dtv0_radius_mm > 0) || (p.dtv0_radius_mm >= ri && p.dtv0_radius_mm <= ro),
        common::cat("Excitation/DTV0 radius = ", p.dtv0_radius_mm,
                    " mm lies outside the pads' friction ring (Brake/Pad inner radius, Pad "
                    "outer radius: ",
                    ri, "-", ro,
                    " mm): the DTV0 the pads see is taken at that radius; expected a radius on "
                    "the ring, or 0 for R_e (Brake/Effective radius = ",
                    p.brake.effective_radius_mm, " mm)"));
    common::require_regular_file(p.dtv0_file, "Excitation/DTV0 file");
    const auto runout = common::FaceRunout::read_csv(p.dtv0_file);
    warn_about_dtv0_file(runout, p, r_mm);
    e->set_dtv0_runout(runout, r_mm, p.dtv0_file_harmonics);
    // The orders kept (Excitation/DTV0 file harmonics) against the file's own DTV0 at r: keeping
    // order 1 of an order-2 file ran a zero excitation to exit 0 (tenth probe). Less than half
    // of the file's peak-to-peak kept: the filter removed what drives the judder.
    const auto [lo, hi] = runout.dtv_range_um(r_mm);
    const double kept = e->dtv0_peak_to_peak_um();
    if (hi - lo >= 1e-9 && kept < 0.5 * (hi - lo))
      std::cerr << common::cat(
          "[judder] warning: Excitation/DTV0 file harmonics = ", p.dtv0_file_harmonics, " keeps ",
          kept, " um of the DTV0 file's ", hi - lo, " um peak-to-peak at r = ", r_mm,
          " mm: its orders above ", p.dtv0_file_harmonics,
          " carry the rest and are dropped; raise the entry (the default ",
          default_dtv0_file_harmonics, ", at most 500)\n");
  }
  common::require(!(p.thermal_table && !p.thermal_file.empty()),
                  common::cat("judder: both an in-memory thermal table (thermal_table) and "
                              "Excitation/Thermal table = '",
                              p.thermal_file, "' are set; give one DTV_T source"));
  if (!p.thermal_table && !p.thermal_file.empty())
    common::require_regular_file(p.thermal_file, "Excitation/Thermal table");
  if (p.thermal_table || !p.thermal_file.empty()) {
    const auto table =
        p.thermal_table ? *p.thermal_table : common::ThermalDtvTable::read(p.thermal_file);
    const std::string name = p.thermal_table ? "in-memory DTV_T table" : p.thermal_file;
    if (std::abs(table.radius_mm() - p.brake.effective_radius_mm) > 1.0)
      std::cerr << "warning: " << name << ": DTV_T at r = " << table.radius_mm()
                << " mm, but the model's R_e (Brake/Effective radius) is "
                << p.brake.effective_radius_mm << " mm\n";
    // Thermal growth of a disc's thickness is tens of micrometres: b alpha dT is 0.36 mm for a
    // 30 mm cast-iron disc (alpha = 12e-6 /K) 1000 K above ambient, beyond any stop. A table
    // reaching a millimetre is in another unit or scaled, whether or not its mean is used.
    double peak_um = 0;
    for (const auto& row : table.values_um())
      for (const double v : row)
        peak_um = std::max(peak_um, std::abs(v));
    if (peak_um > 1000.0)
      std::cerr << common::cat(
          "[judder] warning: ", common::printable(name), ": DTV_T reaches ", peak_um,
          " um, beyond any thermal thickness change (a 30 mm cast-iron disc grows 360 um at "
          "1000 K above ambient): are the values in um (nm, or a scaled table)?\n");
    e->set_thermal_table(table, p.thermal_harmonics, p.thermal_include_mean);
  }
  return e;
}

JudderSimulation::JudderSimulation(const JudderRunParameters& params,
                                   std::shared_ptr<const ThicknessExcitation> excitation)
    : params_(params)
    , excitation_(std::move(excitation)) {
  // The one place where the stop conditions and the brake geometry enter the model.
  params_.model = params_.model_parameters();
  params_.friction = params_.friction_options();
  params_.model.friction_scale_time_s = params_.friction_scale_time_s;
  params_.model.friction_scale = params_.friction_scale;
  params_.model.kinematics = params_.kinematics;
  if (params_.kinematics) {
    const auto& k = *params_.kinematics;
    common::require(k.stop_time_s() > 0 && k.initial_speed_rpm() > params_.standstill_speed_rpm,
                    common::cat("judder: the prescribed kinematics start at ",
                                k.initial_speed_rpm(), " rpm and stand at t = ", k.stop_time_s(),
                                " s: no stop to simulate (Stop/Standstill speed = ",
                                params_.standstill_speed_rpm, " rpm)"));
    params_.stop.initial_speed_rpm = k.initial_speed_rpm();
    params_.initial_angle_deg = k.angle_deg(0.0);
  }
  if (!params_.model.constant_mu)
    friction_ = std::make_shared<MagicFormulaFriction>(params_.friction);
  model_ = std::make_unique<JudderModel>(params_.model, friction_, excitation_);
}

namespace {
// The model with the disc speed frozen and the explicit time held at t = 0: the operator of the
// start-up run (the brake applied, the disc turning at omega_0, the inputs as at t = 0).
class FrozenSpeedOperator : public OdeOperator<18> {
public:
  explicit FrozenSpeedOperator(const JudderModel& model)
      : model_(model) {}
  void rhs(double, const Eigen::Ref<const Vector>& x, Eigen::Ref<Vector> dxdt) const override {
    model_.rhs(0.0, x, dxdt);
    dxdt(JudderModel::speed_index) = 0.0;
  }
  void jacobian(double, const Eigen::Ref<const Vector>& x, Eigen::Ref<Matrix> J) const override {
    model_.jacobian(0.0, x, J);
    J.row(JudderModel::speed_index).setZero();
  }
  std::vector<std::pair<int, int>> kinematic_pairs() const override {
    return model_.kinematic_pairs();
  }

private:
  const JudderModel& model_;
};
} // namespace

JudderModel::Vector JudderSimulation::quasi_static_state(double angle_rad) const {
  JudderModel::Vector x = JudderModel::Vector::Zero();
  x(JudderModel::angle_index) = angle_rad;
  x(JudderModel::speed_index) = params_.stop.initial_speed_rpm * rpm;
  // The quasi-static response to the DTV under the pads: positions K q = F(inputs) by Newton
  // on the acceleration equations (linear in q apart from the Coulomb terms); velocities: the
  // time derivative of that static response, dq/dt = -K_qq^-1 (df_v/da) omega. Two passes let
  // the velocity-dependent forces settle.
  JudderModel::Matrix J;
  JudderModel::Vector f;
  for (int pass = 0; pass < 3; ++pass) {
    model_->jacobian(0.0, x, J);
    model_->rhs(0.0, x, f);
    const Eigen::Matrix<double, 8, 8> Kqq = J.block<8, 8>(8, 0);
    const Eigen::PartialPivLU<Eigen::Matrix<double, 8, 8>> lu(Kqq);
    const Eigen::Matrix<double, 8, 1> dq = lu.solve(f.segment<8>(8));
    x.head<8>() -= dq;
    const Eigen::Matrix<double, 8, 1> da = J.block<8, 1>(8, JudderModel::angle_index);
    x.segment<8>(8) = -lu.solve(da) * x(JudderModel::speed_index);
  }
  return x;
}

JudderModel::Vector JudderSimulation::initial_state(std::size_t* n_startup_steps) const {
  // The stop starts with the brake applied and the disc turning at omega_0 (the paper's
  // constant-pressure stop): the consistent state at t = 0 is the steady response to the DTV at
  // omega_0. Without the Coulomb auxiliary friction that is the quasi-static response above
  // (all modes >> the judder frequency). With it, the tangential pad motion is hysteretic (the
  // back-plate friction F_rh, F_rc holds the pads in stick-slip cycles of +-3.6 / +-6.6 um
  // instead of the +-14 um a frictionless abutment would give): the state at t = 0 depends on
  // the history, and starting on the frictionless response put x_ti, x_to 20-40 um off their
  // cycle, a start-up transient that raised the max BPV from 6.50 to 6.61 bar. So the model is
  // run at the frozen speed omega_0, with the inputs of t = 0, over Stop/Start-up revolutions
  // ending exactly at a(0); its end state is the initial state (docs/judder.md, Integrator).
  const double omega0 = params_.stop.initial_speed_rpm * rpm;
  const double a0 = params_.initial_angle_deg * deg;
  const double n_rev = params_.startup_revolutions;
  JudderModel::Vector x = quasi_static_state(a0 - 2 * M_PI * n_rev);
  if (n_startup_steps)
    *n_startup_steps = 0;
  if (n_rev <= 0)
    return x;
  const FrozenSpeedOperator frozen(*model_);
  RosenbrockIntegrator<18> integrator(frozen, integrator_options());
  const double t_end = 2 * M_PI * n_rev / omega0;
  // Progress lines once it takes longer than 2 s (usually it takes 0.1 s and stays silent): a
  // stiff contact (Caliper/Disc-pad stiffness near its maximum) makes the integrator resolve a
  // lightly damped mode of 100s of kHz here, for minutes.
  const auto wall0 = std::chrono::steady_clock::now();
  common::Progress progress("judder start-up", t_end, 1.0, params_.quiet);
  bool reporting = false;
  double t = 0, dt = params_.initial_step_s;
  std::array<std::size_t, 18> dominated_by{};
  for (std::size_t k = 1; t < t_end * (1 - 1e-14); ++k) {
    const double h = std::min(dt, t_end - t);
    const StepResult r = integrator.step(x, t, h); // on rejection x, t unchanged
    dt = r.dt_next;                                // and a smaller dt
    if (r.dominant_component >= 0)
      ++dominated_by[r.dominant_component];
    if (over_step_budget(k, std::max(t, t_end)))
      throw_step_budget("start-up run (Stop/Start-up revolutions at the initial speed)", t, t_end,
                        k, h, dominated_by);
    if (!reporting && k % 256 == 0)
      reporting = std::chrono::steady_clock::now() - wall0 > std::chrono::seconds(2);
    if (reporting && progress.due(t))
      progress.update(integrator.n_accepted(), t,
                      common::cat("revolution ", omega0 * t / (2 * M_PI), " of ", n_rev,
                                  " at the frozen speed before t = 0, step ", dt, " s"));
  }
  if (reporting)
    progress.finish(common::cat(integrator.n_accepted(), " steps"));
  // The angle advanced by omega_0 t_end = 2 pi n_rev: exact up to rounding; set it exactly.
  x(JudderModel::angle_index) = a0;
  x(JudderModel::speed_index) = omega0;
  if (n_startup_steps)
    *n_startup_steps = integrator.n_accepted();
  return x;
}

IntegratorOptions JudderSimulation::integrator_options() const {
  IntegratorOptions o;
  o.relative_tolerance = params_.relative_tolerance;
  o.max_step = params_.max_step_s;
  o.absolute_tolerance.resize(JudderModel::n_states);
  // Consistent scales: displacement d [m]; rotations d / L1 [rad]; velocities d times
  // 1e4 1/s, the velocity error that makes the same force error through the dampers as d
  // through the springs (k/c = 5.8e3 1/s for the hydraulic column, 7.4e4 1/s for the disc
  // contacts); angle and speed are large and controlled relatively (their absolute floors only
  // matter at standstill). A tighter velocity scale (d times the judder frequency) only makes
  // the controller resolve the stiff, heavily damped pad modes' velocity transients at ~10 us
  // steps without changing P_b or M_b (docs/judder.md, "Integrator").
  const double d = params_.displacement_tolerance_m;
  const double w = 1e4;
  const double L = params_.model.L1;
  const double scale[8] = {d, d, d / L, d, d, d / L, d, d};
  for (int i = 0; i < 8; ++i) {
    o.absolute_tolerance(i) = scale[i];
    o.absolute_tolerance(8 + i) = scale[i] * w;
  }
  o.absolute_tolerance(JudderModel::angle_index) = 1e-6;
  o.absolute_tolerance(JudderModel::speed_index) = 1e-6 * params_.stop.initial_speed_rpm * rpm;
  return o;
}

JudderRun JudderSimulation::run() const {
  const auto wall0 = std::chrono::steady_clock::now();
  const JudderModel& model = *model_;
  RosenbrockIntegrator<18> integrator(model, integrator_options());
  JudderRun run;
  JudderModel::Vector x = initial_state(&run.n_startup_steps);
  const double omega0 = x(JudderModel::speed_index);
  const double omega_stop = params_.standstill_speed_rpm * rpm;
  const double a0 = x(JudderModel::angle_index);
  const double dt_out = 1.0 / params_.sample_rate_Hz;
  // Prescribed kinematics end the stop at their standstill (the speed is an input, so the
  // standstill event below does not apply).
  const common::DiscKinematics* kin = params_.kinematics.get();
  const double t_max =
      kin ? std::min(params_.max_duration_s, kin->stop_time_s()) : params_.max_duration_s;

  run.kinetic_energy_J = 0.5 * model.parameters().inertia * omega0 * omega0;
  JudderSeries& s = run.series;
  const std::size_t n_est = static_cast<std::size_t>(std::min(t_max, 15.0) / dt_out) + 2;
  s.reserve(n_est);
  if (params_.extra_columns) {
    s.extra_names = {"x_ni_um",      "x_ti_um",      "theta_i_urad", "x_no_um",      "x_to_um",
                     "theta_o_urad", "x_h_um",       "x_c_um",       "N_inner_N",    "N_outer_N",
                     "f_inner_P1_N", "f_inner_P2_N", "f_inner_P3_N", "f_outer_P1_N", "f_outer_P2_N",
                     "f_outer_P3_N", "h_P1_um",      "h_P2_um",      "h_P3_um",      "F_pci_N",
                     "F_pco_N",      "F_rh_N",       "F_rc_N"};
    s.extra_columns.assign(s.extra_names.size(), {});
  }
  auto record = [&](double t, const JudderModel::Vector& xs) {
    const auto o = model.outputs(t, xs);
    const double a = xs(JudderModel::angle_index);
    s.time_s.push_back(t);
    s.speed_rpm.push_back(kin ? kin->speed_rpm(t) : xs(JudderModel::speed_index) / rpm);
    s.angle_deg.push_back(common::wrap_degrees(a / deg));
    s.revolutions.push_back((a - a0) / (2 * M_PI));
    s.pressure_bar.push_back(o.pressure_Pa / 1e5);
    s.bpv_bar.push_back(o.pressure_Pa / 1e5 - params_.stop.line_pressure_bar);
    s.torque_Nm.push_back(o.torque_Nm);
    s.btv_Nm.push_back(o.btv_Nm);
    s.caliper_accel_ms2.push_back(o.caliper_accel);
    s.mu.push_back(o.mu);
    if (!params_.extra_columns)
      return;
    const double sc[8] = {1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6};
    std::size_t k = 0;
    for (int i = 0; i < 8; ++i)
      s.extra_columns[k++].push_back(xs(i) * sc[i]);
    s.extra_columns[k++].push_back(o.N_i);
    s.extra_columns[k++].push_back(o.N_o);
    for (int j = 0; j < 3; ++j)
      s.extra_columns[k++].push_back(o.contact_inner[j]);
    for (int j = 0; j < 3; ++j)
      s.extra_columns[k++].push_back(o.contact_outer[j]);
    for (int j = 0; j < 3; ++j)
      s.extra_columns[k++].push_back(o.h_um[j]);
    s.extra_columns[k++].push_back(o.F_pci);
    s.extra_columns[k++].push_back(o.F_pco);
    s.extra_columns[k++].push_back(o.F_rh);
    s.extra_columns[k++].push_back(o.F_rc);
  };

  // A rough stop-time estimate for the progress display only.
  const auto o0 = model.outputs(0.0, x);
  const double t_est =
      kin ? t_max
          : std::min(t_max, model.parameters().inertia * omega0 / std::max(o0.torque_Nm, 1e-9));
  common::Progress progress("judder", t_est, 1.0, params_.quiet);

  double t = 0;
  record(t, x);
  std::size_t k_out = 1;
  double dt = params_.initial_step_s;
  const double speed_tol = 1e-9 * omega0;
  while (true) {
    if (over_step_budget(integrator.n_accepted() + integrator.n_rejected(), std::max(t, t_est),
                         params_.sample_rate_Hz))
      throw_step_budget("stop", t, t_est, integrator.n_accepted() + integrator.n_rejected(), dt,
                        run.error_dominated_by);
    const double t_next = std::min(k_out * dt_out, t_max);
    // End the step on the output grid; keep the controller's proposal for the step after.
    const bool clipped = t + dt >= t_next - 1e-12 * t_next;
    const double h = clipped ? t_next - t : dt;
    const JudderModel::Vector x_old = x;
    const double t_old = t;
    StepResult r = integrator.step(x, t, h);
    if (r.dominant_component >= 0)
      ++run.error_dominated_by[r.dominant_component];
    if (!r.accepted) {
      dt = r.dt_next;
      continue;
    }
    const double w_new = x(JudderModel::speed_index);
    // The standstill event lands the stop in [omega_stop - speed_tol, omega_stop]: at or below
    // the standstill speed, so the recorded last sample itself counts as stopped (the analysis'
    // Stop speed test, speed <= Analysis/Stop speed).
    if (!kin && w_new < omega_stop - speed_tol) {
      // Overshot standstill: repeat the step with the secant estimate of the crossing.
      const double w_old = x_old(JudderModel::speed_index);
      x = x_old;
      t = t_old;
      dt = std::max(h * (w_old - omega_stop) / (w_old - w_new), 1e-12);
      // The crossing lies inside this step: never let the retry reach the output time.
      if (dt >= h)
        dt = 0.5 * h;
      continue;
    }
    if (!clipped || r.dt_next > dt)
      dt = r.dt_next;
    if (std::abs(t - t_next) <= 1e-12 * std::max(1.0, t_next)) {
      t = t_next;
      if (t <= t_max && k_out * dt_out <= t_max * (1 + 1e-12))
        record(t, x);
      ++k_out;
    }
    if (progress.due(std::min(t, t_est)))
      progress.update(integrator.n_accepted(), std::min(t, t_est),
                      common::cat("speed = ", x(JudderModel::speed_index) / rpm, " rpm"));
    if (!kin && w_new <= omega_stop) {
      run.stopped = true;
      break;
    }
    if (t >= t_max * (1 - 1e-12)) {
      run.stopped = kin && t_max == kin->stop_time_s();
      break;
    }
  }
  // The stop ends between two output samples (at standstill, or at the prescribed kinematics'
  // end): its last state is the series' last row, so the record reaches the stop time the run
  // reports (the rows before it stay on the Output/Sample rate grid).
  if (t > s.time_s.back() + 1e-9 * dt_out)
    record(t, x);
  run.stop_time_s = t;
  run.final_speed_rpm = kin ? kin->speed_rpm(t) : x(JudderModel::speed_index) / rpm;
  run.n_steps = integrator.n_accepted();
  run.n_rejected = integrator.n_rejected();
  run.n_rhs = integrator.n_rhs();
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  progress.finish(common::cat(run.stopped ? "stopped at t = " : "ended at t = ", t, " s, ",
                              run.n_steps, " steps (", run.n_rejected, " rejected)"));
  return run;
}

} // namespace judder
