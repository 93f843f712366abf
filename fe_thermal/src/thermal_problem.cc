#include "fe_thermal/thermal_problem.h"

#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/material_plausibility.h"
#include "common/mesh_ids.h"
#include "common/msh_precheck.h"
#include "common/parameters.h"
#include "common/progress.h"
#include "common/stop_conditions.h"
#include "fe_thermal/contact_coupling.h"
#include "fe_thermal/convection_model.h"
#include "fe_thermal/frictional_heat_flux.h"
#include "fe_thermal/heat_partition.h"
#include "fe_thermal/material_properties.h"
#include "fe_thermal/mpi_backend.h"
#include "fe_thermal/pad_contact_model.h"
#include "fe_thermal/radiation_model.h"
#include "fe_thermal/surface_heating_estimate.h"
#include "fe_thermal/swept_pad_load.h"
#include "fe_thermal/thermal_checkpoint.h"
#include "fe_thermal/thermal_outputs.h"
#include "fe_thermal/thermal_solver.h"
#include "fe_thermal/thermoelastic_solver.h"

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/grid/grid_in.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

namespace fe_thermal {

using namespace dealii;
// Parameters are the project's own handler (common/parameter_handler.h), not deal.II's.
using common::ParameterHandler;
namespace Patterns = common::Patterns;
namespace fs = std::filesystem;

namespace {
using Patterns::Double;
using Patterns::Integer;
const types::boundary_id face_id[2] = {mesh_ids::inboard_friction_face,
                                       mesh_ids::outboard_friction_face};

// A PolarField as plain vectors (for the checkpoint archive).
struct StoredField {
  std::vector<double> radii, angles, values; // values row-major (radius, angle)
  template <class Archive>
  void serialize(Archive& ar, const unsigned) {
    ar& radii& angles& values;
  }
  static StoredField of(const PolarField& f) {
    StoredField s{f.grid().radii_m, f.grid().angles_rad, {}};
    for (Eigen::Index i = 0; i < f.values().rows(); ++i)
      for (Eigen::Index j = 0; j < f.values().cols(); ++j)
        s.values.push_back(f.values()(i, j));
    return s;
  }
  PolarField field() const {
    if (radii.empty())
      return PolarField();
    Eigen::MatrixXd v(radii.size(), angles.size());
    for (std::size_t i = 0; i < radii.size(); ++i)
      for (std::size_t j = 0; j < angles.size(); ++j)
        v(i, j) = values[i * angles.size() + j];
    return PolarField(PolarGrid{radii, angles}, v);
  }
};
} // namespace

void ThermalProblem::declare_parameters(ParameterHandler& prm) {
  // P0, omega0, T0 (Stop/...), R_e, s and the pads' radii (Brake/...): shared with the other
  // stages. Without a history file the FE runs the constant-deceleration stop from P0 and omega0.
  common::StopConditions::declare(prm);
  common::BrakeGeometry::declare(prm);
  prm.enter_subsection("Mesh");
  prm.declare_entry("File", "disc.msh", Patterns::Anything(),
                    "[-] Gmsh MSH 4.1 ASCII all-hex disc mesh from `brake-judder mesh` (ids of "
                    "common/mesh_ids.h); --mesh overrides it");
  prm.declare_entry("Global refinements", "0", Integer(0, 3),
                    "[-] Uniform refinements of the mesh as read (each one: 8x the cells)");
  prm.declare_entry("Finite element degree", "1", Integer(1, 2),
                    "[-] Polynomial degree of temperature and displacement (Q1 or Q2)");
  prm.leave_subsection();

  prm.enter_subsection("Stop");
  prm.declare_entry("History file", "", Patterns::Anything(),
                    "[-] judder timeseries.csv (time_s, speed_rpm, pressure_bar, mu[, angle_deg]); "
                    "empty: the constant-deceleration stop below; --history overrides it");
  prm.declare_entry("Stop duration", common::cat(ThermalProblem::default_stop_duration_s),
                    Double(1e-3, 600),
                    "[s] Time to standstill of the constant-deceleration stop (paper: 6.15 s)");
  prm.declare_entry(
      "Friction coefficient", common::cat(ThermalProblem::default_friction_coefficient),
      Double(0.01, 1.99),
      "[-] Pad-disc mu of the constant-deceleration stop. Default: derived, not calibrated: "
      "the mu that stops I = 34.1 kg m^2 from 1200 rpm in 6.15 s at 45 bar, "
      "mu = I omega0 / (t_s 2 P s R_e) with the default Brake/Piston area and Effective radius");
  prm.declare_entry("Disc angle at start", "0", Double(-1e6, 1e6),
                    "[deg] Disc-frame angle at the pad centre line at t = 0 (when the history has "
                    "no angle_deg column)");
  prm.leave_subsection();

  prm.enter_subsection("Time stepping");
  prm.declare_entry("Time step", "0.01", Double(0, 10),
                    "[s] Thermal time step dt (> 0); Output interval must be a multiple");
  prm.declare_entry("End time", "6.15", Double(1e-6, 600),
                    "[s] Simulated time (paper: 6.15 s, 615 output rows at 10 ms)");
  prm.declare_entry("Output interval", "0.01", Double(1e-6, 600),
                    "[s] Interval of the DTV_T, face-displacement, sensor and energy rows");
  prm.declare_entry("Theta", "0.5", Double(0.5, 1.0),
                    "[-] Time scheme: 0.5 Crank-Nicolson (second order), 1 implicit Euler");
  prm.declare_entry("Heat matrices", "nodal", Patterns::Selection("gauss|lumped|nodal"),
                    "[-] Integration of the heat capacity, conductivity and convection matrices: "
                    "gauss (consistent Galerkin), lumped (gauss with row-sum lumped capacity and "
                    "convection), nodal (Gauss-Lobatto rule on the nodes: diagonal capacity, "
                    "finite-difference-like conductivity; discrete maximum principle, no "
                    "undershoot below the initial temperature; docs/fe_thermal.md)");
  prm.declare_entry("Heat preconditioner", "jacobi", Patterns::Selection("amg|jacobi"),
                    "[-] Preconditioner of the heat step's CG: ML AMG (built when theta dt "
                    "changes) or Jacobi (the step's diagonal)");
  prm.declare_entry("Start-up implicit Euler steps", "2", Integer(0, 100),
                    "[-] Implicit Euler steps at the start (damp Crank-Nicolson's response to the "
                    "sudden heat input)");
  prm.leave_subsection();

  ContactCoupling::declare_parameters(prm);

  prm.enter_subsection("Mechanics");
  prm.declare_entry("Solver", "direct", Patterns::Selection("direct|cg-amg"),
                    "[-] direct: MUMPS factorisation once (serial and MPI; 3-4x faster per "
                    "step where it fits: 7.8 GB at 634 k dofs, so up to about 600 k dofs in "
                    "8 GB); cg-amg: CG + ML AMG (4.6 GB at 1.09 M dofs; docs/fe_thermal.md, "
                    "\"Cost per step against the mesh size\")");
  prm.declare_entry("Tolerance", "1e-10", Double(1e-15, 1e-3),
                    "[-] Relative residual of cg-amg (and of the heat equation's CG / 10)");
  prm.leave_subsection();

  ThermalOutputs::declare_parameters(prm);
  ThermalCheckpoint::declare_parameters(prm);
  MaterialProperties::declare_parameters(prm);
  PadContactModel::declare_parameters(prm);
  SweptPadLoad::declare_parameters(prm);
  HeatPartition::declare_parameters(prm);
  ConvectionModel::declare_parameters(prm);
  RadiationModel::declare_parameters(prm);
}

struct ThermalProblem::Impl {
  Impl(ParameterHandler& p, MPI_Comm c)
      : prm(p)
      , comm(c)
      , root(Utilities::MPI::this_mpi_process(c) == 0)
      , tria(c, Triangulation<3>::none, false, parallel::shared::Triangulation<3>::partition_metis)
      , timer_stream(std::cout, false)
      , timer(timer_stream, TimerOutput::never, TimerOutput::wall_times) {}

  ThermalRunSummary run();

  // The lifecycle, in the order run() calls it.
  void read_parameters();
  void check_stop_heating();
  void check_history_torque() const;
  void check_history_against_stop(const common::StopConditions& stop,
                                  double stop_duration_s,
                                  double friction_coefficient) const;
  void check_disc_heating(double disc_volume_m3);
  void refuse_or_warn_heating(double T_C, const std::string& what) const;
  void make_grid();
  void check_pads_lie_on_the_friction_faces(const std::string& name) const;
  void setup_system();
  void setup_coupling_and_outputs();
  unsigned resume_or_start();
  void output_initial_state();
  void update_contact_pressure(unsigned n, double t);
  void advance_temperature(double t);
  void solve_mechanics_if_needed(unsigned n);
  void output_results(unsigned n, double t);
  void write_checkpoint(unsigned next_step, double t);
  ThermalRunSummary write_outputs();

  // Checkpoint and resume: what identifies the inputs, and the whole state of the stop.
  std::string checkpoint_key() const;
  std::string save_state() const;
  void load_state(const std::string& bytes);

  bool rows_due(unsigned n) const { return n % out_every == 0 || n == n_steps; }
  bool paraview_due(unsigned n) const { return vtu_every && (n % vtu_every == 0 || n == n_steps); }
  double max_flux() const { // largest frictional flux of the current step [W/m^2]
    double q = 0;
    for (const double v : flux->values_at_points())
      q = std::max(q, v);
    return Utilities::MPI::max(q, comm);
  }
  double clamp_force(double t) const { // mean clamp force P_b s over [t, t + dt] [N]
    return history->mean_pressure_bar(t, t + dt) * 1e5 * piston_area;
  }
  // One pad's friction torque per unit of mu P_b [N m per bar]: 1e5 s R_m, its clamp force per
  // bar at the face's area-mean radius (a uniform pressure's torque arm; the centroid's
  // distance from the axis, used before, is 7.3 % shorter on the paper's pad and made every
  // estimate below that much too low). The stop's checks below sum it over the two pads.
  static double torque_per_bar(const PadContactModel& pad, double piston_area_m2) {
    return 1e5 * piston_area_m2 * pad.mean_radius_m();
  }
  double torque_per_bar_both_pads() const {
    return torque_per_bar(*pad_in, piston_area) + torque_per_bar(*pad_out, piston_area);
  }

  // ---- inputs
  ParameterHandler& prm;
  MPI_Comm comm;
  bool root;
  std::function<void(Triangulation<3>&)> mesh_builder;
  fs::path mesh_file, history_file, output = "results/thermal", final_output;
  bool quiet = false;
  std::vector<std::string> stop_entries_given; // set_stop_entries_given
  std::string history_origin;                  // set_history_origin

  // ---- parameters (read_parameters)
  unsigned degree = 1, n_steps = 0, out_every = 1, vtu_every = 0, n_startup = 2;
  double T0 = 50, piston_area = 1.96e-3, dt = 0.01, t_end = 0, theta = 0.5;
  ThermalSolver::Settings::Quadrature heat_quadrature = ThermalSolver::Settings::Quadrature::gauss;
  ThermalSolver::Settings::Preconditioner heat_preconditioner =
      ThermalSolver::Settings::Preconditioner::amg;
  ThermoelasticSolver::Settings mech_settings;
  ContactCoupling::Settings coupling_settings;
  ThermalOutputs::Settings output_settings;
  ThermalCheckpoint::Settings checkpoint_settings;

  // ---- physics objects
  std::unique_ptr<MaterialProperties> materials;
  std::unique_ptr<PadContactModel> pad_in, pad_out;
  std::unique_ptr<SweptPadLoad> sweep_in, sweep_out;
  std::unique_ptr<ConvectionModel> convection;
  std::unique_ptr<RadiationModel> radiation;
  std::unique_ptr<StopHistory> history;
  double eta = 1.0;
  double face_estimate_C = 0, face_estimate_time_s = 0; // check_stop_heating()
  double disc_mean_estimate_C = 0;                      // check_disc_heating()
  bool pad_growth = false; // Pad contact/Pad thermal expansion

  // ---- discretisation, coupling, outputs
  parallel::shared::Triangulation<3> tria;
  ThermalSolver::Boundaries boundaries;
  std::unique_ptr<ThermalSolver> thermal;
  std::unique_ptr<ThermoelasticSolver> mechanics;
  std::unique_ptr<FrictionalHeatFlux> flux;
  std::unique_ptr<ContactCoupling> coupling;
  std::unique_ptr<ThermalOutputs> outputs;
  std::unique_ptr<ThermalCheckpoint> checkpoint;

  // ---- run state
  double peak_T = 0.0;
  double min_T = 0.0, min_T_time = 0.0; // lowest nodal temperature of the stop, and when
  Point<3> min_T_point;
  double friction_work = 0.0; // eta int mu P s omega (R_c,in + R_c,out) dt, R_c: pbar's centroid
  double min_flux_correction = 1e300, max_flux_correction = 0.0;
  std::chrono::steady_clock::time_point wall_start;
  std::clock_t cpu_start = 0;
  double setup_s = 0.0;
  double resumed_from = -1.0;          // simulated time of the checkpoint this run resumed from
  unsigned long n_heat_iterations = 0; // CG iterations of all heat steps
  ConditionalOStream timer_stream;
  TimerOutput timer; // wall time per phase (this rank), summary.json time_per_phase_s
};

ThermalProblem::ThermalProblem(ParameterHandler& prm, MPI_Comm comm)
    : impl_(std::make_unique<Impl>(prm, comm)) {
  install_mpi_backend(); // common::mpi (output folders) on this program's MPI
  prm.enter_subsection("Mesh");
  impl_->mesh_file = prm.get("File");
  prm.leave_subsection();
  prm.enter_subsection("Stop");
  impl_->history_file = prm.get("History file");
  prm.leave_subsection();
}
ThermalProblem::~ThermalProblem() = default;
void ThermalProblem::set_mesh_builder(std::function<void(Triangulation<3>&)> b) {
  impl_->mesh_builder = std::move(b);
}
void ThermalProblem::set_mesh_file(const fs::path& f) {
  impl_->mesh_file = f;
}
void ThermalProblem::set_history_file(const fs::path& f) {
  impl_->history_file = f;
}
void ThermalProblem::set_output_folder(const fs::path& f) {
  impl_->output = f;
}
void ThermalProblem::set_final_output_folder(const fs::path& f) {
  impl_->final_output = f;
}
void ThermalProblem::set_quiet(bool q) {
  impl_->quiet = q;
}
void ThermalProblem::set_stop_entries_given(std::vector<std::string> entries) {
  impl_->stop_entries_given = std::move(entries);
}
void ThermalProblem::set_history_origin(std::string origin) {
  impl_->history_origin = std::move(origin);
}
ThermalRunSummary ThermalProblem::run() {
  return impl_->run();
}

// The stop, as a table of contents (step-26).
ThermalRunSummary ThermalProblem::Impl::run() {
  wall_start = std::chrono::steady_clock::now();
  cpu_start = std::clock();
  {
    TimerOutput::Scope scope(timer, "setup: parameters and mesh");
    read_parameters();
    make_grid();
  }
  setup_system();
  {
    TimerOutput::Scope scope(timer, "setup: samplers");
    setup_coupling_and_outputs();
  }
  fs::create_directories(output);
  setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  common::Progress progress("thermal", t_end, 1.0, quiet || !root);
  const unsigned first_step = resume_or_start();
  for (unsigned n = first_step; n < n_steps; ++n) {
    const double t = n * dt; // step n: [t, t + dt]
    update_contact_pressure(n, t);
    advance_temperature(t);
    solve_mechanics_if_needed(n);
    output_results(n + 1, t + dt);
    if (checkpoint->due(t, t + dt) && n + 1 < n_steps)
      write_checkpoint(n + 1, t + dt);
    progress.update(
        n + 1, t + dt,
        common::cat("Tmax = ", std::round(thermal->max_temperature() * 10) / 10, " C  DTV_T2 = ",
                    std::round(outputs->last_dtv_second_order_pp_um() * 1000) / 1000, " um pp"));
  }
  progress.finish(common::cat("peak T = ", peak_T, " C"));
  // The up-front estimate is a semi-infinite face's: a long stop heats the plates through and
  // runs far hotter (150 s at the paper's pressure and speed: 1940 °C against an estimate below
  // 1150 °C). The FE's own peak says so when the estimate did not.
  if (root && peak_T > 1150.0 && !(std::max(face_estimate_C, disc_mean_estimate_C) > 1150.0))
    std::cerr << common::cat(
        "[thermal] warning: the disc reached ", std::round(peak_T),
        " °C, above grey iron's melting near 1150 °C: the results are outside what the model "
        "describes; check the stop's energy (Stop/Line pressure, Stop/Initial speed, Stop/Stop "
        "duration, the rotating inertia, or the stop history)\n");
  const ThermalRunSummary summary = write_outputs();
  checkpoint->remove();
  return summary;
}

void ThermalProblem::Impl::read_parameters() {
  const common::StopConditions stop = common::StopConditions::parse(prm);
  const common::BrakeGeometry brake = common::BrakeGeometry::parse(prm);
  T0 = stop.initial_temperature_C;
  piston_area = brake.piston_area_m2;
  const double speed0 = stop.initial_speed_rpm, P0 = stop.line_pressure_bar;
  prm.enter_subsection("Mesh");
  degree = prm.get_integer("Finite element degree");
  prm.leave_subsection();
  prm.enter_subsection("Stop");
  const double t_stop = prm.get_double("Stop duration");
  const double mu0 = prm.get_double("Friction coefficient");
  const double angle0 = prm.get_double("Disc angle at start");
  prm.leave_subsection();
  prm.enter_subsection("Time stepping");
  dt = prm.get_double("Time step");
  t_end = prm.get_double("End time");
  const double out_dt = prm.get_double("Output interval");
  theta = prm.get_double("Theta");
  n_startup = prm.get_integer("Start-up implicit Euler steps");
  heat_preconditioner = prm.get("Heat preconditioner") == "jacobi"
                            ? ThermalSolver::Settings::Preconditioner::jacobi
                            : ThermalSolver::Settings::Preconditioner::amg;
  const std::string matrices = prm.get("Heat matrices");
  heat_quadrature = matrices == "nodal"    ? ThermalSolver::Settings::Quadrature::nodal
                    : matrices == "lumped" ? ThermalSolver::Settings::Quadrature::lumped
                                           : ThermalSolver::Settings::Quadrature::gauss;
  prm.leave_subsection();
  coupling_settings = ContactCoupling::from_parameters(prm);
  prm.enter_subsection("Mechanics");
  mech_settings.degree = degree;
  mech_settings.solver = prm.get("Solver");
  mech_settings.relative_tolerance = prm.get_double("Tolerance");
  prm.leave_subsection();
  output_settings = ThermalOutputs::from_parameters(prm, t_end);
  checkpoint_settings =
      ThermalCheckpoint::from_parameters(prm, final_output.empty() ? output : final_output);

  common::require(dt > 0, common::cat("Time stepping/Time step = ", dt, " s: expected > 0"));
  // Refused before anything is built: a time step many orders below the stop's time scales
  // (1e-9 s: 6e9 steps) would run for days with nothing to show, and the count would not fit.
  constexpr double max_steps = 1e6;
  common::require(t_end / dt <= max_steps,
                  common::cat("Time stepping/Time step = ", dt, " s makes ", t_end / dt,
                              " steps for End time = ", t_end, " s; at most ", max_steps,
                              " steps are accepted (the stop's heating and diffusion need time "
                              "steps of 1 ms to 0.1 s; the default is 0.01 s)"));
  n_steps = static_cast<unsigned>(std::lround(t_end / dt));
  common::require(n_steps >= 1 && std::abs(n_steps * dt - t_end) < 1e-9 * t_end,
                  common::cat("Time stepping/End time = ", t_end,
                              " s is not a multiple of the time step ", dt, " s"));
  out_every = static_cast<unsigned>(std::lround(out_dt / dt));
  common::require(out_every >= 1 && std::abs(out_every * dt - out_dt) < 1e-9 * out_dt,
                  common::cat("Time stepping/Output interval = ", out_dt,
                              " s is not a multiple of the time step ", dt, " s"));
  const double vtu_dt = output_settings.paraview_interval_s;
  vtu_every = vtu_dt > 0 ? std::max(1u, static_cast<unsigned>(std::lround(vtu_dt / dt))) : 0;

  materials = std::make_unique<MaterialProperties>(MaterialProperties::from_parameters(prm));
  // Legal but no brake's material (a unit slip: 7.2 kg/m^3 for 7.2 g/cm^3, 1.2e-5 x 1e-6/K for
  // 12e-6 1/K): a warning naming the entry (common/material_plausibility.h).
  if (root)
    for (const auto& w : common::material_plausibility_warnings(prm))
      std::cerr << "[thermal] warning: " << w << "\n";
  pad_in = std::make_unique<PadContactModel>(
      PadContactModel::from_parameters(prm, materials->lining, PadSide::inner));
  pad_out = std::make_unique<PadContactModel>(
      PadContactModel::from_parameters(prm, materials->lining, PadSide::outer));
  const SweptPadLoad::Options sweep_options = SweptPadLoad::options_from_parameters(prm);
  sweep_in = std::make_unique<SweptPadLoad>(*pad_in, sweep_options);
  sweep_out = std::make_unique<SweptPadLoad>(*pad_out, sweep_options);
  eta = HeatPartition::from_parameters(prm, *materials, pad_in->swept_area_fraction()).disc_share();
  prm.enter_subsection("Pad contact");
  pad_growth = prm.get_bool("Pad thermal expansion");
  prm.leave_subsection();
  convection = std::make_unique<ConvectionModel>(ConvectionModel::from_parameters(prm));
  radiation = std::make_unique<RadiationModel>(
      RadiationModel::from_parameters(prm, convection->ambient_temperature_C()));
  history = std::make_unique<StopHistory>(
      history_file.empty() ? StopHistory::constant_deceleration(speed0, t_stop, P0, mu0, angle0)
                           : StopHistory::read_csv(history_file, t_end));
  check_history_torque();
  check_history_against_stop(stop, t_stop, mu0);
  check_stop_heating();
}

// A history is the stop: Stop/Initial speed, Line pressure, Stop duration and Friction
// coefficient set only the constant-deceleration stop without one. Set (off their defaults, or
// named by a --set: not the defaults many a history leaves untouched, nor a parameters.prm that
// echoes them) and contradicted by the history, they were dropped without a word (1200 rpm beside
// a 300 rpm history gave the 300 rpm stop's results, exit 0). Compared as the measured-run reader
// compares run.json with its channels (closeloop/src/measured_run.cc): beyond [2/3, 1.5] times
// the setting an error, beyond +-15 % a warning. The history's speed is its first row's; its
// pressure and mu the medians while braking (pressure above half its 99th percentile, the disc
// above 5 % of its start speed), time-weighted on a fine uniform grid of the piecewise-linear
// samples; its stop duration the time the disc first falls to 1 % of its start speed (none if
// it does not: a cut or dragging history).
void ThermalProblem::Impl::check_history_against_stop(const common::StopConditions& stop,
                                                      double stop_duration_s,
                                                      double friction_coefficient) const {
  if (history_file.empty())
    return;
  const common::StopConditions defaults;
  const double n_start = history->omega(history->start_time()) * 30.0 / M_PI;
  double p_braking = std::numeric_limits<double>::quiet_NaN();
  double mu_braking = std::numeric_limits<double>::quiet_NaN();
  double t_standstill = std::numeric_limits<double>::quiet_NaN();
  {
    constexpr unsigned n = 20001;
    const double t0 = history->start_time(), span = history->end_time() - t0;
    std::vector<double> p(n), w(n), mu(n);
    for (unsigned i = 0; i < n; ++i) {
      const double t = t0 + span * i / (n - 1);
      p[i] = history->pressure_bar(t);
      w[i] = history->omega(t) * 30.0 / M_PI;
      mu[i] = history->mu(t);
      if (std::isnan(t_standstill) && w[i] <= 0.01 * n_start)
        t_standstill = t - t0;
    }
    std::vector<double> sorted = p;
    std::sort(sorted.begin(), sorted.end());
    const double p99 = sorted[static_cast<std::size_t>(0.99 * (n - 1))];
    std::vector<double> braked, braked_mu;
    for (unsigned i = 0; i < n; ++i)
      if (p[i] >= 0.5 * p99 && w[i] > 0.05 * n_start) {
        braked.push_back(p[i]);
        braked_mu.push_back(mu[i]);
      }
    const auto median = [](std::vector<double>& v) {
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    if (p99 > 0 && !braked.empty()) { // (a history that does not brake is named by the reader)
      p_braking = median(braked);
      mu_braking = median(braked_mu);
    }
  }
  std::vector<std::string> errors, warnings;
  const auto compare = [&](const char* entry, double set, double def, double in_history,
                           const char* unit, const char* verb, const char* where) {
    const bool given = std::find(stop_entries_given.begin(), stop_entries_given.end(), entry) !=
                       stop_entries_given.end();
    if ((set == def && !given) || !std::isfinite(in_history))
      return;
    const double r = in_history / set;
    const std::string msg = common::cat(
        "Stop/", entry, " = ", set, unit, " (default ", def, "), but the stop history '",
        history_file.string(), "'", history_origin.empty() ? "" : " (" + history_origin + ")", " ",
        verb, " ", in_history, unit, " (", where, "; ", r,
        " times the setting): the history governs the stop, the setting is not used");
    if (!(r >= 2.0 / 3.0 && r <= 1.5))
      errors.push_back(msg);
    else if (!(r >= 0.85 && r <= 1.0 / 0.85))
      warnings.push_back(msg);
  };
  compare("Initial speed", stop.initial_speed_rpm, defaults.initial_speed_rpm, n_start, " rpm",
          "starts at", "column speed_rpm, first row");
  compare("Line pressure", stop.line_pressure_bar, defaults.line_pressure_bar, p_braking, " bar",
          "brakes at", "column pressure_bar, median while braking");
  compare("Stop duration", stop_duration_s, default_stop_duration_s, t_standstill, " s", "stops at",
          "column speed_rpm, first at 1 % of its start");
  compare("Friction coefficient", friction_coefficient, default_friction_coefficient, mu_braking,
          "", "brakes with mu", "column mu, median while braking");
  if (root)
    for (const auto& w : warnings)
      std::cerr << "[thermal] warning: " << w << "\n";
  if (!errors.empty()) {
    std::string all;
    for (const auto& e : errors)
      all += (all.empty() ? "" : "; and ") + e;
    throw common::InputError(all + ". Drop the setting (the history's stop is run), or give the "
                                   "history of the stop the setting describes");
  }
}

// A history's torque_Nm and its mu, pressure_bar describe one friction: the torque shapes the heat
// per disc angle (history weighting), mu P_b the heat itself. Columns that disagree by more than a
// factor 2 in their friction work are a contradiction, not a judder (the judder's own histories
// agree within its BTV: docs/fe_thermal.md); a mu column of 1.99 beside a torque of mu 0.437
// heated the disc to 104 °C instead of 62 °C without a word.
void ThermalProblem::Impl::check_history_torque() const {
  if (history_file.empty() || !history->has_torque())
    return;
  const double from_mu =
      torque_per_bar_both_pads() * history->mean_friction_power_factor(0.0, t_end);
  const double from_torque = history->mean_torque_power_W(0.0, t_end);
  if (!(from_mu > 0) || !(from_torque > 0))
    return; // a history without friction power is named by the reader
  const double ratio = from_torque / from_mu;
  common::require(
      ratio >= 0.5 && ratio <= 2.0,
      common::cat(
          "stop history '", history_file.string(),
          "': the friction work of its torque_Nm column over [0, ", t_end, "] s is ", ratio,
          " times the work of its mu x pressure_bar (x 2 pads x Brake/Piston area = ", piston_area,
          " m^2 x the pads' mean radius, ", pad_in->mean_radius_m() * 1e3, " and ",
          pad_out->mean_radius_m() * 1e3,
          " mm from Brake/Pad inner radius and Pad outer radius): the columns, or the pads, "
          "contradict each other; expected within a factor 2 (check the mu and torque_Nm "
          "columns, the torque's units, N m, Brake/Piston area and the pad radii, whose mean "
          "radius is the torque arm: the judder's is Brake/Effective radius)"));
}

// Before the mesh is read: a stop whose heat alone (a semi-infinite face under the swept ring's
// mean flux, no cooling; surface_heating_estimate.h) takes the faces past what the convection's
// air properties hold would end the FE part-way with "the disc surface reached ..."; a face
// past grey iron's melting is outside what the model describes.
void ThermalProblem::Impl::check_stop_heating() {
  // The hotter face of the two (their pads may differ).
  double flux_factor = 0;
  for (const PadContactModel* pad : {pad_in.get(), pad_out.get()})
    flux_factor = std::max(flux_factor, eta * torque_per_bar(*pad, piston_area) /
                                            (pad->area() / pad->swept_area_fraction()));
  const SurfaceHeatingEstimate e =
      estimate_surface_heating(*history, t_end, flux_factor, materials->disc.effusivity());
  const double T_face = T0 + e.peak_rise_K;
  face_estimate_C = T_face;
  face_estimate_time_s = e.time_s;
  const double q0 = flux_factor * history->mu(0) * history->pressure_bar(0) * history->omega(0);
  const std::string what =
      common::cat("the stop's frictional heat alone raises the friction faces to about ",
                  std::round(T_face), " °C at t = ", std::round(100 * e.time_s) / 100,
                  " s (a semi-infinite disc face under the swept ring's mean flux, ",
                  std::round(q0 * 1e-4) / 100, " MW/m^2 at the start, no cooling)");
  refuse_or_warn_heating(T_face, what);
}

// The semi-infinite face misses a long stop, which heats the plates through (150 s at the
// paper's pressure and speed: 1940 °C in the FE against 545 °C estimated): once the mesh is read,
// the disc's mean temperature with all the stop's heat kept (no cooling) bounds the faces from
// below, and the larger of the two estimates is checked.
void ThermalProblem::Impl::check_disc_heating(double disc_volume_m3) {
  // The disc's heat input [W] per unit of mu P_b omega [bar rad/s].
  const double power_per_factor = eta * torque_per_bar_both_pads();
  const double heat_J = power_per_factor * history->mean_friction_power_factor(0.0, t_end) * t_end;
  const double rise =
      heat_J / (materials->disc.density * materials->disc.specific_heat * disc_volume_m3);
  disc_mean_estimate_C = T0 + rise;
  // Checked only where it says more than the face's estimate, which has warned above 1150 °C.
  if (!(disc_mean_estimate_C > face_estimate_C) ||
      (face_estimate_C > 1150.0 && disc_mean_estimate_C <= convection->max_surface_temperature_C()))
    return;
  refuse_or_warn_heating(
      disc_mean_estimate_C,
      common::cat("the stop's frictional heat, ", std::round(heat_J * 1e-3),
                  " kJ into the disc by t = ", t_end, " s, raises the whole disc (",
                  std::round(disc_volume_m3 * 1e6) / 1e3, " dm^3 of the mesh) to a mean of ",
                  std::round(disc_mean_estimate_C),
                  " °C with no cooling, and its friction faces are hotter still"));
}

void ThermalProblem::Impl::refuse_or_warn_heating(double T_C, const std::string& what) const {
  const std::string energy = "the stop's energy (Stop/Line pressure, Stop/Initial speed, Stop/"
                             "Stop duration, the rotating inertia, or the pressure_bar and "
                             "speed_rpm of the stop history)";
  common::require(T_C <= convection->max_surface_temperature_C(),
                  common::cat(what, ", beyond the ", convection->max_surface_temperature_C(),
                              " °C where the convection's air-property correlations end (grey "
                              "iron melts near 1150 °C): the stop puts more energy into the disc "
                              "than the model is meant for; check ",
                              energy));
  if (T_C > 1150.0 && root)
    std::cerr << "[thermal] warning: " << what
              << ", above grey iron's melting near 1150 °C: the results are outside what the "
                 "model describes; check "
              << energy << "\n";
}

void ThermalProblem::Impl::make_grid() {
  if (mesh_builder) {
    mesh_builder(tria);
  } else {
    common::require_regular_file(mesh_file, "mesh file (Mesh/File or --mesh)");
    std::ifstream in(mesh_file);
    common::require(in.good(),
                    common::cat("mesh file '", mesh_file.string(),
                                "' does not exist or cannot be read (Mesh/File or --mesh)"));
    common::check_msh_structure(mesh_file); // deal.II's reader trusts the file: msh_precheck.h
    GridIn<3> grid_in(tria);
    try {
      grid_in.read_msh(in);
    } catch (const std::exception& e) {
      throw common::InputError(common::cat("mesh file '", mesh_file.string(),
                                           "': not a readable Gmsh MSH 4.1 hex mesh: ", e.what()));
    }
  }
  const std::string name = mesh_builder ? std::string("built-in mesh") : mesh_file.string();
  // Every cell a proper hexahedron: a node at x = 1e308, or every node at z = 0 (cells of no
  // volume), made the elasticity's MUMPS factorisation fail asking "is the body supported?".
  double disc_volume_m3 = 0;
  {
    unsigned index = 0;
    for (const auto& cell : tria.active_cell_iterators()) {
      ++index;
      for (const auto v : cell->vertex_indices()) {
        const Point<3>& x = cell->vertex(v);
        common::require(
            std::isfinite(x.norm()) && x.norm() < 1e4,
            common::cat("mesh '", name, "': cell ", index, " (material id ",
                        int(cell->material_id()), ") has a vertex at (", x[0], ", ", x[1], ", ",
                        x[2],
                        ") m: expected a disc near the origin (the coordinates are metres; "
                        "a millimetre mesh is named by the pad check)"));
      }
      const double volume = cell->measure();
      common::require(std::isfinite(volume) && volume > 0,
                      common::cat("mesh '", name, "': cell ", index, " (material id ",
                                  int(cell->material_id()), ", centre (", cell->center()[0], ", ",
                                  cell->center()[1], ", ", cell->center()[2],
                                  ") m) has a volume of ", volume,
                                  " m^3: a degenerate (flat or inverted) hexahedron; expected "
                                  "every cell of positive volume"));
      disc_volume_m3 += volume;
    }
  }
  std::set<types::boundary_id> present;
  for (const auto& cell : tria.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        present.insert(cell->face(f)->boundary_id());
  for (const auto id : {mesh_ids::inboard_friction_face, mesh_ids::outboard_friction_face,
                        mesh_ids::mounting_face}) {
    std::string id_name;
    for (const auto& b : mesh_ids::boundaries)
      if (b.id == id)
        id_name = std::string(b.name);
    common::require(present.count(id) > 0,
                    common::cat("mesh '", name, "' has no boundary faces with id ", int(id), " (",
                                id_name, "); expected the ids of common/mesh_ids.h"));
  }
  for (const auto id : present) {
    bool known = false;
    for (const auto& b : mesh_ids::boundaries)
      known = known || b.id == id;
    common::require(known, common::cat("mesh '", name, "' has boundary faces with id ", int(id),
                                       ", which is not one of common/mesh_ids.h (10 ... 16)"));
  }
  check_pads_lie_on_the_friction_faces(name);
  check_disc_heating(disc_volume_m3);
  prm.enter_subsection("Mesh");
  const unsigned n_ref = prm.get_integer("Global refinements");
  prm.leave_subsection();
  if (n_ref > 0)
    tria.refine_global(n_ref);
}

// The pads (Brake/Pad inner radius, Pad outer radius) must lie on each friction face of the
// mesh, whose coordinates are metres. Checked on the coarse mesh, before anything is
// assembled: a mesh written in millimetres failed only when the first pad grid point was looked
// up ("not on the mesh face"), with no word about units.
void ThermalProblem::Impl::check_pads_lie_on_the_friction_faces(const std::string& name) const {
  for (const auto id : {mesh_ids::inboard_friction_face, mesh_ids::outboard_friction_face}) {
    double r_min = std::numeric_limits<double>::infinity(), r_max = 0;
    for (const auto& cell : tria.active_cell_iterators())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == id)
          for (const auto v : cell->face(f)->vertex_indices()) {
            const Point<3>& x = cell->face(f)->vertex(v);
            const double r = std::hypot(x[0], x[1]);
            r_min = std::min(r_min, r), r_max = std::max(r_max, r);
          }
    // Only a gross mismatch here (the pads' mean radius off the face): a pad that overhangs the
    // face's edge is the samplers' to name, point by point.
    const PadContactModel::Geometry& g = pad_in->geometry();
    const double r_pad = 0.5 * (g.inner_radius_m + g.outer_radius_m);
    if (r_min <= r_pad && r_pad <= r_max)
      continue;
    const double ratio = r_max / g.outer_radius_m;
    const std::string hint =
        ratio > 300 && ratio < 3000 ? ": a mesh in millimetres? MSH coordinates are read as metres"
        : ratio > 15 && ratio < 80  ? ": a mesh in inches? MSH coordinates are read as metres"
        : ratio > 3 && ratio < 30   ? ": a mesh in centimetres? MSH coordinates are read as metres"
                                    : ": check Brake/Pad inner radius and Pad outer radius against "
                                      "the mesh (coordinates in metres)";
    throw common::InputError(common::cat("mesh '", name, "': the friction face with boundary id ",
                                         int(id), " spans radii ", r_min * 1e3, " to ", r_max * 1e3,
                                         " mm (coordinates taken as metres), but the pads cover ",
                                         g.inner_radius_m * 1e3, " to ", g.outer_radius_m * 1e3,
                                         " mm (Brake/Pad inner radius, Pad outer radius)", hint));
  }
}

// All five mesh materials (hat, neck, plates, vanes) are the disc's grey iron (paper Table 2).
// The heat equation gets the frictional flux on the friction faces, convection on every
// air-exposed boundary present (the mounting face only with a coefficient), radiation if on;
// the mechanics is fixed on the mounting face.
void ThermalProblem::Impl::setup_system() {
  std::map<types::material_id, ThermalMaterial> thermal_materials;
  std::map<types::material_id, ElasticMaterial> elastic_materials;
  for (const auto& cell : tria.active_cell_iterators()) {
    thermal_materials[cell->material_id()] = {materials->disc.conductivity, materials->disc.density,
                                              materials->disc.specific_heat};
    elastic_materials[cell->material_id()] = {materials->disc.youngs_modulus,
                                              materials->disc.poisson_ratio,
                                              materials->disc.thermal_expansion};
  }
  std::set<types::boundary_id> present;
  for (const auto& cell : tria.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        present.insert(cell->face(f)->boundary_id());

  boundaries.flux = {mesh_ids::inboard_friction_face, mesh_ids::outboard_friction_face};
  for (const auto b : present)
    if (b != mesh_ids::mounting_face || convection->options().mounting_face_h_W_m2K > 0)
      boundaries.convection.insert(b);
  if (radiation->enabled())
    for (const auto b : present)
      if (b != mesh_ids::mounting_face)
        boundaries.radiation.insert(b);
  ThermalSolver::Settings thermal_settings;
  thermal_settings.degree = degree;
  thermal_settings.theta = theta;
  thermal_settings.n_startup_steps = n_startup;
  thermal_settings.quadrature = heat_quadrature;
  thermal_settings.preconditioner = heat_preconditioner;
  thermal_settings.relative_tolerance = 0.1 * mech_settings.relative_tolerance;
  {
    TimerOutput::Scope scope(timer, "setup: heat equation");
    thermal = std::make_unique<ThermalSolver>(tria, comm, thermal_materials, boundaries,
                                              thermal_settings);
    thermal->setup_system();
    thermal->set_initial_temperature(T0);
  }
  TimerOutput::Scope scope(timer, "setup: mechanics");
  ThermoelasticSolver::Supports supports;
  supports.fixed = {mesh_ids::mounting_face};
  mechanics = std::make_unique<ThermoelasticSolver>(thermal->dof_handler(), comm, elastic_materials,
                                                    supports, mech_settings, T0);
  mechanics->setup_system();
  mechanics->solve(thermal->owned_temperature());
}

void ThermalProblem::Impl::setup_coupling_and_outputs() {
  coupling = std::make_unique<ContactCoupling>(coupling_settings, tria, comm, *sweep_in, *sweep_out,
                                               *history, dt);
  if (pad_growth)
    coupling->enable_pad_growth(materials->lining);
  outputs = std::make_unique<ThermalOutputs>(output_settings, tria, comm, *history, output);
  checkpoint = std::make_unique<ThermalCheckpoint>(checkpoint_settings, comm, checkpoint_key());
  flux = std::make_unique<FrictionalHeatFlux>(eta, *history);
  std::vector<unsigned> point_face;
  for (const auto b : thermal->flux_quadrature_boundaries())
    point_face.push_back(b == face_id[0] ? 0 : 1);
  flux->set_points(thermal->flux_quadrature_points(), point_face);
  peak_T = T0;
  min_T = T0;
}

// The step to start from: after the checkpoint of an interrupted run with the same inputs, or
// 0 (the initial state and its outputs).
unsigned ThermalProblem::Impl::resume_or_start() {
  std::string why_not;
  const std::optional<ThermalCheckpoint::Loaded> loaded = checkpoint->load(output, &why_not);
  if (!loaded) {
    if (root && !quiet && why_not != "no checkpoint")
      std::cout << "thermal: not resuming from '" << checkpoint->folder().string()
                << "': " << why_not << "\n";
    output_initial_state();
    return 0;
  }
  load_state(loaded->state);
  resumed_from = loaded->time_s;
  if (root && !quiet)
    std::cout << "thermal: resuming from the checkpoint at t = " << loaded->time_s << " s (step "
              << loaded->next_step << " of " << n_steps << ") in '" << checkpoint->folder().string()
              << "'\n";
  return loaded->next_step;
}

void ThermalProblem::Impl::write_checkpoint(unsigned next_step, double t) {
  TimerOutput::Scope scope(timer, "checkpoint");
  const std::string state = save_state();
  checkpoint->write(next_step, t, state, output, outputs->written_files());
}

// The inputs a checkpoint must match: the code, every parameter as used, the mesh (vertices,
// cells, ids) and the history file's contents.
std::string ThermalProblem::Impl::checkpoint_key() const {
  std::ostringstream key;
  key << "brake-judder-thermal-checkpoint/1\n" << ThermalCheckpoint::code_identity() << "\n";
  std::ostringstream parameters;
  prm.print_parameters(parameters, ParameterHandler::PRM);
  key << ThermalCheckpoint::hash(parameters.str()) << "\n";
  std::ostringstream mesh;
  mesh.precision(17);
  for (const auto& v : tria.get_vertices())
    mesh << v << "\n";
  for (const auto& cell : tria.active_cell_iterators()) {
    mesh << int(cell->material_id());
    for (const auto v : cell->vertex_indices())
      mesh << " " << cell->vertex_index(v);
    for (const auto f : cell->face_indices())
      mesh << " " << (cell->face(f)->at_boundary() ? int(cell->face(f)->boundary_id()) : -1);
    mesh << "\n";
  }
  key << ThermalCheckpoint::hash(mesh.str()) << "\n";
  key << (history_file.empty() ? std::string("constant deceleration")
                               : ThermalCheckpoint::file_hash(history_file))
      << "\n";
  return ThermalCheckpoint::hash(key.str());
}

namespace {
// Everything a resumed stop needs, as one archive.
struct ResumeState {
  std::vector<double> T, T_old;
  ThermalSolver::State thermal;
  ThermoelasticSolver::State mechanics;
  StoredField pressure[2], heat_pressure[2];
  double force_at_update = 0, min_contact_fraction = 1, max_heat_deviation = 0;
  std::vector<double> pad_energy[2], station_heat_pressure[2];
  ThermalOutputs::Rows rows;
  double peak_T = 0, min_T = 0, min_T_time = 0, friction_work = 0;
  double min_flux_correction = 0, max_flux_correction = 0;
  std::vector<double> min_T_point;
  unsigned long n_heat_iterations = 0;

  template <class Archive>
  void serialize(Archive& ar, const unsigned) {
    ar& T& T_old;
    ar& mechanics.u& mechanics.n_solves& mechanics.n_iterations& mechanics.history_u& mechanics
        .history_b;
    ar& thermal.step& thermal.previous_dt& thermal.T0& thermal.last_heat_rate& thermal
        .last_flux_correction;
    ar& thermal.energy.heat_in& thermal.energy.stored& thermal.energy.convected& thermal.energy
        .radiated;
    ar& pressure[0] & pressure[1] & force_at_update& min_contact_fraction;
    ar& heat_pressure[0] & heat_pressure[1] & max_heat_deviation;
    ar& pad_energy[0] & pad_energy[1] & station_heat_pressure[0] & station_heat_pressure[1];
    ar& rows.times& rows.dtv& rows.face& rows.sensor& rows.energy& rows.map& rows.map_written& rows
        .pvd& rows.last_dtv2& rows.last_mean;
    ar& peak_T& min_T& min_T_time& friction_work& min_flux_correction& max_flux_correction&
        min_T_point& n_heat_iterations;
  }
};
} // namespace

std::string ThermalProblem::Impl::save_state() const {
  ResumeState r;
  r.T = to_cell_order(thermal->dof_handler(), thermal->owned_temperature(), comm);
  r.T_old = to_cell_order(thermal->dof_handler(), thermal->old_owned_temperature(), comm);
  r.thermal = thermal->state();
  r.mechanics = mechanics->state();
  const ContactCoupling::State c = coupling->state();
  r.pressure[0] = StoredField::of(c.pressure[0]);
  r.pressure[1] = StoredField::of(c.pressure[1]);
  r.heat_pressure[0] = StoredField::of(c.heat_pressure[0]);
  r.heat_pressure[1] = StoredField::of(c.heat_pressure[1]);
  r.force_at_update = c.force_at_update;
  r.min_contact_fraction = c.min_contact_fraction;
  r.max_heat_deviation = c.max_heat_deviation;
  for (unsigned p = 0; p < 2; ++p) {
    r.pad_energy[p] = c.pad_energy[p];
    r.station_heat_pressure[p] = c.station_heat_pressure[p];
  }
  r.rows = outputs->rows();
  r.peak_T = peak_T;
  r.min_T = min_T;
  r.min_T_time = min_T_time;
  r.min_T_point = {min_T_point[0], min_T_point[1], min_T_point[2]};
  r.friction_work = friction_work;
  r.min_flux_correction = min_flux_correction;
  r.max_flux_correction = max_flux_correction;
  r.n_heat_iterations = n_heat_iterations;
  std::ostringstream os(std::ios::binary);
  {
    boost::archive::binary_oarchive archive(os);
    archive << r;
  }
  return os.str();
}

void ThermalProblem::Impl::load_state(const std::string& bytes) {
  ResumeState r;
  try {
    std::istringstream is(bytes, std::ios::binary);
    boost::archive::binary_iarchive archive(is);
    archive >> r;
  } catch (const std::exception& e) {
    throw common::InputError(common::cat("checkpoint in '", checkpoint->folder().string(),
                                         "': unreadable state (", e.what(),
                                         "); remove the folder to start afresh"));
  }
  thermal->set_state(r.thermal, r.T, r.T_old);
  mechanics->set_state(r.mechanics);
  ContactCoupling::State c;
  c.pressure[0] = r.pressure[0].field();
  c.pressure[1] = r.pressure[1].field();
  c.heat_pressure[0] = r.heat_pressure[0].field();
  c.heat_pressure[1] = r.heat_pressure[1].field();
  c.force_at_update = r.force_at_update;
  c.min_contact_fraction = r.min_contact_fraction;
  c.max_heat_deviation = r.max_heat_deviation;
  for (unsigned p = 0; p < 2; ++p) {
    c.pad_energy[p] = r.pad_energy[p];
    c.station_heat_pressure[p] = r.station_heat_pressure[p];
  }
  coupling->set_state(c);
  outputs->set_rows(r.rows);
  peak_T = r.peak_T;
  min_T = r.min_T;
  min_T_time = r.min_T_time;
  min_T_point = Point<3>(r.min_T_point[0], r.min_T_point[1], r.min_T_point[2]);
  friction_work = r.friction_work;
  min_flux_correction = r.min_flux_correction;
  max_flux_correction = r.max_flux_correction;
  n_heat_iterations = r.n_heat_iterations;
}

// t = 0: the pads on the cold faces with the first step's clamp force; the first rows and files.
void ThermalProblem::Impl::output_initial_state() {
  const double F = clamp_force(0.0);
  {
    TimerOutput::Scope scope(timer, "pad sweep");
    coupling->update(0.0, std::max(1e-9, F), *mechanics);
  }
  flux->set_step(0, dt, coupling->pressure(0), coupling->pressure(1), coupling->heat_pressure(0),
                 coupling->heat_pressure(1), coupling->load_scale(F));
  {
    TimerOutput::Scope scope(timer, "output rows");
    outputs->record_row(0.0, *thermal, *mechanics, friction_work, max_flux());
  }
  if (vtu_every) {
    TimerOutput::Scope scope(timer, "paraview");
    outputs->write_paraview(0, 0.0, *thermal, *mechanics, *flux);
  }
}

// pbar for step n (the pad sweep if due) and the step's frictional flux.
void ThermalProblem::Impl::update_contact_pressure(unsigned n, double t) {
  const double F = clamp_force(t);
  {
    TimerOutput::Scope scope(timer, "pad sweep");
    coupling->prepare_step(n, t, F, *mechanics);
  }
  flux->set_step(t, t + dt, coupling->pressure(0), coupling->pressure(1),
                 coupling->heat_pressure(0), coupling->heat_pressure(1), coupling->load_scale(F));
  friction_work += dt * flux->heat_rate_W();
  // The pads' share 1 - eta of the step's frictional power, per station (pad growth only).
  coupling->add_pad_heat((1.0 - eta) * flux->friction_factor(), dt);
}

// One theta step of the heat equation under the step's flux, convection and radiation. The
// convection's film temperature is each boundary's area-mean temperature of the previous step.
void ThermalProblem::Impl::advance_temperature(double t) {
  ThermalSolver::Loads loads;
  loads.ambient_C = convection->ambient_temperature_C();
  loads.flux_at_points = &flux->values_at_points();
  loads.flux_total_W = flux->heat_rate_W();
  std::map<types::boundary_id, double> surface_T;
  for (const auto b : boundaries.convection)
    surface_T[b] = thermal->mean_boundary_temperature(b);
  loads.convection = [&](types::boundary_id b, double time) {
    return convection->coefficient(history->omega(time), b, surface_T.at(b));
  };
  if (radiation->enabled())
    loads.radiation = [&](double T, types::boundary_id) { return radiation->flux(T); };
  {
    TimerOutput::Scope scope(timer, "heat steps");
    thermal->advance(t, dt, loads);
  }
  n_heat_iterations += thermal->n_linear_iterations();
  if (flux->heat_rate_W() > 0) {
    min_flux_correction = std::min(min_flux_correction, thermal->last_flux_correction());
    max_flux_correction = std::max(max_flux_correction, thermal->last_flux_correction());
  }
}

// The mechanics is quasi-static and linear in T: solved only where its result is used (output
// rows, ParaView files, the next contact update).
void ThermalProblem::Impl::solve_mechanics_if_needed(unsigned n) {
  if (rows_due(n + 1) || paraview_due(n + 1) || coupling->needs_mechanics_after(n)) {
    TimerOutput::Scope scope(timer, "mechanics");
    mechanics->solve(thermal->owned_temperature());
  }
}

void ThermalProblem::Impl::output_results(unsigned n, double t) {
  peak_T = std::max(peak_T, thermal->max_temperature());
  if (thermal->min_temperature() < min_T) {
    const auto [value, x] = thermal->min_temperature_and_location();
    min_T = value;
    min_T_time = t;
    min_T_point = x;
  }
  if (rows_due(n)) {
    TimerOutput::Scope scope(timer, "output rows");
    outputs->record_row(t, *thermal, *mechanics, friction_work, max_flux());
  }
  if (paraview_due(n)) {
    TimerOutput::Scope scope(timer, "paraview");
    outputs->write_paraview(n, t, *thermal, *mechanics, *flux);
  }
}

ThermalRunSummary ThermalProblem::Impl::write_outputs() {
  const std::string coupling_name = coupling->thermo_mechanical() ? "thermo-mechanical" : "none";
  outputs->write_tables(coupling_name, history->description());
  const EnergyBalance& e = thermal->energy();
  ThermalRunSummary s;
  s.peak_surface_temperature_C = peak_T;
  s.min_temperature_C = min_T;
  s.min_temperature_time_s = min_T_time;
  s.min_temperature_radius_mm = std::hypot(min_T_point[0], min_T_point[1]) * 1e3;
  s.min_temperature_z_mm = min_T_point[2] * 1e3;
  s.final_dtv_second_order_pp_um = outputs->last_dtv_second_order_pp_um();
  s.final_mean_thickness_change_um = outputs->last_mean_thickness_change_um();
  s.heat_in_J = e.heat_in;
  s.stored_J = e.stored;
  s.convected_J = e.convected;
  s.radiated_J = e.radiated;
  s.lost_J = e.convected + e.radiated;
  s.energy_residual_J = e.residual();
  s.friction_work_J = friction_work;
  s.min_flux_correction = min_flux_correction;
  s.max_flux_correction = max_flux_correction;
  s.n_thermal_dofs = thermal->dof_handler().n_dofs();
  s.n_mechanical_dofs = mechanics->dof_handler().n_dofs();
  s.n_steps = n_steps;
  s.n_mechanics_solves = mechanics->n_solves();
  s.n_mechanics_iterations = mechanics->n_iterations();
  s.n_heat_iterations = n_heat_iterations;
  s.n_cells = tria.n_active_cells();
  s.n_mpi_ranks = Utilities::MPI::n_mpi_processes(comm);
  s.coupling = coupling_name;
  s.mesh = mesh_builder ? "built-in" : mesh_file.string();
  s.history = history->description();
  s.heat_partition_disc_share = eta;
  s.face_heating_estimate_C = face_estimate_C;
  s.face_heating_estimate_time_s = face_estimate_time_s;
  s.disc_mean_heating_estimate_C = disc_mean_estimate_C;
  s.min_pad_contact_fraction = coupling->min_contact_fraction();
  s.pad_position_weighting = coupling->settings().history_weighting ? "history" : "uniform";
  s.max_heat_weight_deviation = coupling->max_heat_weight_deviation();
  s.pad_thermal_expansion = coupling->pad_growth_enabled();
  for (unsigned p = 0; p < 2 && s.pad_thermal_expansion; ++p) {
    const PadThermalGrowth& g = *coupling->pad_growth(p);
    const PadThermalGrowth::Statistics st = g.statistics();
    s.pad_growth[p] = {g.absorbed_energy_J(),
                       st.mean * 1e6,
                       st.min * 1e6,
                       st.max * 1e6,
                       st.radial_spread * 1e6,
                       st.circumferential_spread * 1e6,
                       st.non_affine_rms * 1e6,
                       st.non_affine_max * 1e6};
    s.pad_growth_per_energy_um_per_MJ_m2 = g.growth_per_energy() * 1e12;
  }
  s.output_times_s = outputs->row_times();
  s.dtv_um = outputs->dtv_rows();
  s.dtv_angles_deg = outputs->dtv_angles_deg();
  const auto phase = timer.get_summary_data(TimerOutput::total_wall_time);
  const auto time_of = [&](const char* name) {
    const auto it = phase.find(name);
    return it == phase.end() ? 0.0 : it->second;
  };
  s.setup_s = setup_s;
  s.pad_sweep_s = time_of("pad sweep");
  s.heat_s = time_of("heat steps");
  s.mechanics_s = time_of("mechanics");
  s.rows_s = time_of("output rows");
  s.paraview_s = time_of("paraview");
  s.checkpoint_s = time_of("checkpoint");
  s.setup_phases_s = {{"parameters and mesh", time_of("setup: parameters and mesh")},
                      {"heat equation", time_of("setup: heat equation")},
                      {"mechanics", time_of("setup: mechanics")},
                      {"samplers", time_of("setup: samplers")}};
  s.resumed_from_s = resumed_from;
  s.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  s.cpu_time_s = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  outputs->write_summary(s);
  return s;
}

} // namespace fe_thermal
