#include "fe_thermal/thermal_problem.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/mesh_ids.h"
#include "common/msh_precheck.h"
#include "common/parameters.h"
#include "common/progress.h"
#include "common/thermal_dtv_table.h"
#include "fe_thermal/convection_model.h"
#include "fe_thermal/face_sampler.h"
#include "fe_thermal/heat_partition.h"
#include "fe_thermal/material_properties.h"
#include "fe_thermal/pad_contact_model.h"
#include "fe_thermal/radiation_model.h"
#include "fe_thermal/swept_pad_load.h"
#include "fe_thermal/thermal_solver.h"
#include "fe_thermal/thermoelastic_solver.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/numerics/data_out.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <complex>
#include <ctime>
#include <fstream>
#include <set>

namespace fe_thermal {

using namespace dealii;
namespace fs = std::filesystem;

namespace {
using Patterns::Bool;
using Patterns::Double;
using Patterns::Integer;

// Amplitude of harmonic n of samples on a uniform periodic grid: A_n = (2/N) |sum v e^{-i n phi}|.
double harmonic_amplitude(const std::vector<double>& v, unsigned n) {
  std::complex<double> s = 0;
  for (std::size_t j = 0; j < v.size(); ++j)
    s += v[j] * std::polar(1.0, -double(n) * 2 * M_PI * j / v.size());
  return 2.0 * std::abs(s) / v.size();
}
// Periodic linear interpolation on a uniform ring of samples at phi_j = 2 pi j / N.
double ring_value(const std::vector<double>& v, double phi_rad) {
  const double x = phi_rad / (2 * M_PI) * v.size();
  const double f = std::floor(x);
  const double w = x - f;
  const long n = static_cast<long>(v.size());
  const long i = ((static_cast<long>(f) % n) + n) % n;
  return (1 - w) * v[i] + w * v[(i + 1) % n];
}
// Adds the wall time of its scope to `total` [s] (the per-phase profile in summary.json).
class ScopeTimer {
public:
  explicit ScopeTimer(double& total)
      : total_(total)
      , start_(std::chrono::steady_clock::now()) {}
  ~ScopeTimer() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  ScopeTimer(const ScopeTimer&) = delete;
  ScopeTimer& operator=(const ScopeTimer&) = delete;

private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

std::vector<PolarPoint> ring(double r_m, std::size_t n) {
  std::vector<PolarPoint> p(n);
  for (std::size_t j = 0; j < n; ++j)
    p[j] = {r_m, 2 * M_PI * j / n};
  return p;
}
} // namespace

void ThermalProblem::declare_parameters(ParameterHandler& prm) {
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
  prm.declare_entry("Initial speed", "1200", Double(0.1, 30000),
                    "[rpm] Disc speed at brake application (paper: 1200 rpm)");
  prm.declare_entry("Stop duration", "6.15", Double(1e-3, 600),
                    "[s] Time to standstill of the constant-deceleration stop (paper: 6.15 s)");
  prm.declare_entry("Line pressure", "45", Double(0.01, 500),
                    "[bar] Constant brake pressure of the constant-deceleration stop (paper: 45)");
  prm.declare_entry(
      "Friction coefficient", "0.413", Double(0.01, 1.99),
      "[-] Pad-disc mu of the constant-deceleration stop. Default: derived, not calibrated: "
      "the mu that stops I = 34.1 kg m^2 from 1200 rpm in 6.15 s at 45 bar, "
      "mu = I omega0 / (t_s 2 P s R_e) with s = 1.96e-3 m^2, R_e = 95.7 mm");
  prm.declare_entry("Disc angle at start", "0", Double(-1e6, 1e6),
                    "[deg] Disc-frame angle at the pad centre line at t = 0 (when the history has "
                    "no angle_deg column)");
  prm.declare_entry("Initial temperature", "50", Double(-50, 800),
                    "[C] Uniform disc temperature at brake application (paper: 50 C); also the "
                    "stress-free reference temperature");
  prm.declare_entry("Piston area", "1.96e-3", Double(1e-6, 1),
                    "[m^2] s: the clamp force on each pad is P_b s (paper: 1.96e-3 m^2)");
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
  prm.declare_entry("Start-up implicit Euler steps", "2", Integer(0, 100),
                    "[-] Implicit Euler steps at the start (damp Crank-Nicolson's response to the "
                    "sudden heat input)");
  prm.leave_subsection();

  prm.enter_subsection("Coupling");
  prm.declare_entry("Mode", "thermo-mechanical", Patterns::Selection("none|thermo-mechanical"),
                    "[-] none: uniform revolution-averaged pad pressure (no T-M feedback); "
                    "thermo-mechanical: the pads are solved against the current deformed faces");
  prm.declare_entry("Update interval", "5", Integer(1, 100000),
                    "[steps] Contact pressure recomputed every k thermal steps (T-M mode; "
                    "between updates pbar is scaled with the clamp force). Default 5 (50 ms at "
                    "dt = 10 ms): on the default disc k = 5 and k = 10 give the same 2nd-order "
                    "DTV_T at 6 s within 0.1 % and Tmax within 0.3 C (docs/fe_thermal.md)");
  prm.declare_entry("Pressure grid radii", "16", Integer(2, 1000),
                    "[-] Radii of the disc-frame polar grid of the swept pad pressure, from the "
                    "pad's inner to its outer radius");
  prm.declare_entry("Pressure grid angles", "108", Integer(8, 10000),
                    "[-] Angles of that grid (and pad positions per revolution by default)");
  prm.leave_subsection();

  prm.enter_subsection("Mechanics");
  prm.declare_entry("Solver", "direct", Patterns::Selection("direct|cg-amg"),
                    "[-] direct: MUMPS factorisation once (serial and MPI); cg-amg: CG + ML AMG");
  prm.declare_entry("Tolerance", "1e-10", Double(1e-15, 1e-3),
                    "[-] Relative residual of cg-amg (and of the heat equation's CG / 10)");
  prm.leave_subsection();

  prm.enter_subsection("Output");
  prm.declare_entry("DTV radius", "95.7", Double(1, 1000),
                    "[mm] Radius of the DTV_T table (paper: R_e = 95.7 mm)");
  prm.declare_entry("Angles", "108", Integer(8, 10000),
                    "[-] Uniform disc-frame angles of DTV_T and face displacement (paper: 108 + "
                    "the closing point)");
  prm.declare_entry("Extra radii", "80, 115", Patterns::Anything(),
                    "[mm] Further radii of face_displacement.csv (comma-separated, may be empty)");
  prm.declare_entry("Map times", "1, 2, 4, 6", Patterns::Anything(),
                    "[s] Times of the disc-frame face maps in face_maps.csv (temperature and "
                    "axial displacement of both faces, thickness change; the paper's Figs. 7, 8 "
                    "are at 4 s); each at the nearest output row, skipped if after the End "
                    "time; comma-separated, may be empty");
  prm.declare_entry("Map radii", "66, 72, 78, 84, 90, 93, 95.7, 102, 108, 114, 120, 126",
                    Patterns::Anything(),
                    "[mm] Radii of the face maps (on the friction faces; the maps use the "
                    "Output/Angles disc-frame angles)");
  prm.declare_entry("ParaView interval", "1", Double(0, 600),
                    "[s] Interval of the .vtu/.pvtu/.pvd series (0: none; t = 0 and the end "
                    "are always written otherwise)");
  prm.leave_subsection();

  prm.enter_subsection("Sensors");
  prm.declare_entry("Thermocouple radius", "95.7", Double(1, 1000),
                    "[mm] Radius of temp_inner_C and temp_outer_C (paper: at R_e)");
  prm.declare_entry("Thermocouple rig angle", "0", Double(-360, 360),
                    "[deg] Rig angle from the pad centre line, positive with the surface motion");
  prm.declare_entry("Displacement sensor radii", "80, 95.7, 115", Patterns::Anything(),
                    "[mm] Radii of disp_inner_k_um / disp_outer_k_um, k = 1, 2, ...");
  prm.declare_entry("Displacement sensor rig angle", "90", Double(-360, 360),
                    "[deg] Rig angle of the displacement sensors");
  prm.leave_subsection();

  MaterialProperties::declare_parameters(prm);
  PadContactModel::declare_parameters(prm);
  SweptPadLoad::declare_parameters(prm);
  HeatPartition::declare_parameters(prm);
  ConvectionModel::declare_parameters(prm);
  RadiationModel::declare_parameters(prm);
}

struct ThermalProblem::Impl {
  ParameterHandler& prm;
  MPI_Comm comm;
  bool root;
  std::function<void(Triangulation<3>&)> mesh_builder;
  fs::path mesh_file, history_file, output = "results/thermal";
  bool quiet = false;

  Impl(ParameterHandler& p, MPI_Comm c)
      : prm(p)
      , comm(c)
      , root(Utilities::MPI::this_mpi_process(c) == 0) {}

  void make_grid(parallel::shared::Triangulation<3>& tria) const;
  ThermalRunSummary run();
};

ThermalProblem::ThermalProblem(ParameterHandler& prm, MPI_Comm comm)
    : impl_(std::make_unique<Impl>(prm, comm)) {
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
void ThermalProblem::set_quiet(bool q) {
  impl_->quiet = q;
}
ThermalRunSummary ThermalProblem::run() {
  return impl_->run();
}

void ThermalProblem::Impl::make_grid(parallel::shared::Triangulation<3>& tria) const {
  if (mesh_builder) {
    mesh_builder(tria);
  } else {
    std::ifstream in(mesh_file);
    common::require(fs::is_regular_file(mesh_file) && in.good(),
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
  std::set<types::boundary_id> present;
  for (const auto& cell : tria.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        present.insert(cell->face(f)->boundary_id());
  const std::string name = mesh_builder ? std::string("built-in mesh") : mesh_file.string();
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
  prm.enter_subsection("Mesh");
  const unsigned n_ref = prm.get_integer("Global refinements");
  prm.leave_subsection();
  if (n_ref > 0)
    tria.refine_global(n_ref);
}

ThermalRunSummary ThermalProblem::Impl::run() {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  ThermalRunSummary summary;
  // ---------------------------------------------------------------- parameters
  prm.enter_subsection("Mesh");
  const unsigned degree = prm.get_integer("Finite element degree");
  prm.leave_subsection();
  prm.enter_subsection("Stop");
  const double T0 = prm.get_double("Initial temperature");
  const double piston_area = prm.get_double("Piston area");
  const double speed0 = prm.get_double("Initial speed"), t_stop = prm.get_double("Stop duration");
  const double P0 = prm.get_double("Line pressure"), mu0 = prm.get_double("Friction coefficient");
  const double angle0 = prm.get_double("Disc angle at start");
  prm.leave_subsection();
  prm.enter_subsection("Time stepping");
  const double dt = prm.get_double("Time step");
  const double t_end = prm.get_double("End time");
  const double out_dt = prm.get_double("Output interval");
  const double theta = prm.get_double("Theta");
  const unsigned n_startup = prm.get_integer("Start-up implicit Euler steps");
  prm.leave_subsection();
  prm.enter_subsection("Coupling");
  const bool coupled = prm.get("Mode") == "thermo-mechanical";
  const unsigned update_interval = prm.get_integer("Update interval");
  const unsigned n_grid_r = prm.get_integer("Pressure grid radii");
  const unsigned n_grid_phi = prm.get_integer("Pressure grid angles");
  prm.leave_subsection();
  prm.enter_subsection("Mechanics");
  ThermoelasticSolver::Settings mech_settings;
  mech_settings.degree = degree;
  mech_settings.solver = prm.get("Solver");
  mech_settings.relative_tolerance = prm.get_double("Tolerance");
  prm.leave_subsection();
  prm.enter_subsection("Output");
  const double R_dtv = prm.get_double("DTV radius") * 1e-3;
  const unsigned n_angles = prm.get_integer("Angles");
  std::vector<double> radii_mm = {prm.get_double("DTV radius")};
  for (double r : common::parse_double_list(prm.get("Extra radii"), "Output/Extra radii"))
    radii_mm.push_back(r);
  const double vtu_dt = prm.get_double("ParaView interval");
  std::vector<double> map_times;
  for (const double tm : common::parse_double_list(prm.get("Map times"), "Output/Map times")) {
    common::require(tm >= 0, common::cat("Output/Map times: ", tm, " s; expected times >= 0"));
    if (tm <= t_end * (1 + 1e-12)) // a map after the end of a shortened run is not written
      map_times.push_back(tm);
  }
  const std::vector<double> map_radii_mm =
      common::parse_double_list(prm.get("Map radii"), "Output/Map radii");
  prm.leave_subsection();
  prm.enter_subsection("Sensors");
  const double R_tc = prm.get_double("Thermocouple radius") * 1e-3;
  const double tc_angle = prm.get_double("Thermocouple rig angle");
  const std::vector<double> disp_radii_mm = common::parse_double_list(
      prm.get("Displacement sensor radii"), "Sensors/Displacement sensor radii");
  const double disp_angle = prm.get_double("Displacement sensor rig angle");
  prm.leave_subsection();

  common::require(dt > 0, common::cat("Time stepping/Time step = ", dt, " s: expected > 0"));
  const unsigned n_steps = static_cast<unsigned>(std::lround(t_end / dt));
  common::require(map_times.empty() || !map_radii_mm.empty(),
                  "Output/Map radii is empty but Output/Map times asks for face maps");
  common::require(n_steps >= 1 && std::abs(n_steps * dt - t_end) < 1e-9 * t_end,
                  common::cat("Time stepping/End time = ", t_end,
                              " s is not a multiple of the time step ", dt, " s"));
  const unsigned out_every = static_cast<unsigned>(std::lround(out_dt / dt));
  common::require(out_every >= 1 && std::abs(out_every * dt - out_dt) < 1e-9 * out_dt,
                  common::cat("Time stepping/Output interval = ", out_dt,
                              " s is not a multiple of the time step ", dt, " s"));
  const unsigned vtu_every =
      vtu_dt > 0 ? std::max(1u, static_cast<unsigned>(std::lround(vtu_dt / dt))) : 0;

  const MaterialProperties materials = MaterialProperties::from_parameters(prm);
  const PadContactModel pad_in =
      PadContactModel::from_parameters(prm, materials.lining, PadSide::inner);
  const PadContactModel pad_out =
      PadContactModel::from_parameters(prm, materials.lining, PadSide::outer);
  const SweptPadLoad::Options sweep_options = SweptPadLoad::options_from_parameters(prm);
  const SweptPadLoad sweep_in(pad_in, sweep_options), sweep_out(pad_out, sweep_options);
  const HeatPartition partition =
      HeatPartition::from_parameters(prm, materials, pad_in.swept_area_fraction());
  const ConvectionModel convection = ConvectionModel::from_parameters(prm);
  const RadiationModel radiation =
      RadiationModel::from_parameters(prm, convection.ambient_temperature_C());
  const double eta = partition.disc_share();

  const StopHistory history =
      history_file.empty() ? StopHistory::constant_deceleration(speed0, t_stop, P0, mu0, angle0)
                           : StopHistory::read_csv(history_file, t_end);

  // ---------------------------------------------------------------- mesh and FE systems
  parallel::shared::Triangulation<3> tria(comm, Triangulation<3>::none, false,
                                          parallel::shared::Triangulation<3>::partition_metis);
  make_grid(tria);

  std::map<types::material_id, ThermalMaterial> thermal_materials;
  std::map<types::material_id, ElasticMaterial> elastic_materials;
  for (const auto& cell : tria.active_cell_iterators()) {
    // All five parts (hat, neck, plates, vanes) are the disc's grey iron (paper Table 2).
    thermal_materials[cell->material_id()] = {materials.disc.conductivity, materials.disc.density,
                                              materials.disc.specific_heat};
    elastic_materials[cell->material_id()] = {materials.disc.youngs_modulus,
                                              materials.disc.poisson_ratio,
                                              materials.disc.thermal_expansion};
  }
  std::set<types::boundary_id> present;
  for (const auto& cell : tria.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        present.insert(cell->face(f)->boundary_id());

  ThermalSolver::Boundaries boundaries;
  boundaries.flux = {mesh_ids::inboard_friction_face, mesh_ids::outboard_friction_face};
  for (const auto b : present)
    if (b != mesh_ids::mounting_face || convection.options().mounting_face_h_W_m2K > 0)
      boundaries.convection.insert(b);
  if (radiation.enabled())
    for (const auto b : present)
      if (b != mesh_ids::mounting_face)
        boundaries.radiation.insert(b);
  ThermalSolver::Settings thermal_settings;
  thermal_settings.degree = degree;
  thermal_settings.theta = theta;
  thermal_settings.n_startup_steps = n_startup;
  thermal_settings.relative_tolerance = 0.1 * mech_settings.relative_tolerance;
  ThermalSolver thermal(tria, comm, thermal_materials, boundaries, thermal_settings);
  thermal.setup_system();
  thermal.set_initial_temperature(T0);

  ThermoelasticSolver::Supports supports;
  supports.fixed = {mesh_ids::mounting_face};
  ThermoelasticSolver mechanics(thermal.dof_handler(), comm, elastic_materials, supports,
                                mech_settings, T0);
  mechanics.setup_system();
  mechanics.solve(thermal.owned_temperature());

  // ---------------------------------------------------------------- face samplers
  const PolarGrid grid = PolarGrid::uniform(pad_in.geometry().inner_radius_m,
                                            pad_in.geometry().outer_radius_m, n_grid_r, n_grid_phi);
  std::vector<PolarPoint> grid_points;
  for (const double r : grid.radii_m)
    for (const double a : grid.angles_rad)
      grid_points.push_back({r, a});
  const types::boundary_id face_id[2] = {mesh_ids::inboard_friction_face,
                                         mesh_ids::outboard_friction_face};
  const double away[2] = {-1.0, 1.0}; // axial direction away from the mid-plane per face
  const char* face_name[2] = {"inner", "outer"};
  std::vector<std::unique_ptr<FaceSampler>> grid_sampler, tc_sampler;
  std::vector<std::vector<std::unique_ptr<FaceSampler>>> ring_sampler(2), disp_sampler(2);
  const unsigned n_sensor_ring = 720;
  for (unsigned s = 0; s < 2; ++s) {
    grid_sampler.push_back(std::make_unique<FaceSampler>(
        tria, face_id[s], grid_points, comm,
        common::cat("pressure grid of the ", face_name[s], " pad (Pad contact radii)")));
    for (const double r : radii_mm)
      ring_sampler[s].push_back(std::make_unique<FaceSampler>(
          tria, face_id[s], ring(r * 1e-3, n_angles), comm,
          common::cat("Output radius ", r, " mm on the ", face_name[s], " face")));
    tc_sampler.push_back(std::make_unique<FaceSampler>(
        tria, face_id[s], ring(R_tc, n_sensor_ring), comm,
        common::cat("Sensors/Thermocouple radius on the ", face_name[s], " face")));
    for (const double r : disp_radii_mm)
      disp_sampler[s].push_back(
          std::make_unique<FaceSampler>(tria, face_id[s], ring(r * 1e-3, n_sensor_ring), comm,
                                        common::cat("Sensors/Displacement sensor radius ", r,
                                                    " mm on the ", face_name[s], " face")));
  }
  std::vector<std::unique_ptr<FaceSampler>> map_sampler;
  if (!map_times.empty()) {
    std::vector<PolarPoint> map_points;
    for (const double r : map_radii_mm) {
      const std::vector<PolarPoint> rp = ring(r * 1e-3, n_angles);
      map_points.insert(map_points.end(), rp.begin(), rp.end());
    }
    for (unsigned s = 0; s < 2; ++s)
      map_sampler.push_back(std::make_unique<FaceSampler>(
          tria, face_id[s], map_points, comm,
          common::cat("Output/Map radii on the ", face_name[s], " face")));
  }
  // Cold face positions, away from the mid-plane, and their ring means (sensor zero).
  auto away_position = [&](const FaceSampler& sampler, unsigned s) {
    const std::vector<double> uz =
        sampler.evaluate(mechanics.dof_handler(), mechanics.displacement(), 2);
    std::vector<double> p(uz.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      p[i] = away[s] * (sampler.mesh_z(i) + uz[i]);
    return p;
  };
  std::vector<std::vector<double>> disp_zero(2);
  for (unsigned s = 0; s < 2; ++s)
    for (const auto& sampler : disp_sampler[s]) {
      double mean = 0;
      for (const double z : sampler->mesh_z())
        mean += away[s] * z / sampler->n_points();
      disp_zero[s].push_back(mean);
    }

  // ---------------------------------------------------------------- contact pressure
  // pbar per face on the polar grid [Pa], computed for the clamp force force_at_update.
  PolarField pressure[2];
  double force_at_update = 0.0;
  const PadContactModel* pads[2] = {&pad_in, &pad_out};
  const SweptPadLoad* sweeps[2] = {&sweep_in, &sweep_out};
  double min_contact_fraction = 1.0;
  auto update_pressure = [&](double F) {
    const ScopeTimer timer(summary.pad_sweep_s);
    for (unsigned s = 0; s < 2; ++s) {
      if (!coupled) {
        pressure[s] = SweptPadLoad::uniform(*pads[s], F, n_grid_phi);
        continue;
      }
      const std::vector<double> p = away_position(*grid_sampler[s], s);
      Eigen::MatrixXd values(grid.n_radii(), grid.n_angles());
      for (std::size_t i = 0; i < grid.n_radii(); ++i)
        for (std::size_t j = 0; j < grid.n_angles(); ++j)
          values(i, j) = p[i * grid.n_angles() + j];
      const SweptPadLoad::Result r = sweeps[s]->compute(PolarField(grid, values), F);
      pressure[s] = r.mean_pressure;
      min_contact_fraction = std::min(min_contact_fraction, r.min_contact_fraction);
    }
    force_at_update = F;
  };

  // ---------------------------------------------------------------- outputs in memory
  std::vector<double> out_times;
  std::vector<std::vector<double>> dtv_rows, face_rows, sensor_rows, energy_rows, map_rows;
  std::vector<bool> map_done(map_times.size(), false);
  std::vector<double> map_written_s;
  std::vector<std::pair<double, std::string>> pvd;
  double peak_T = T0, last_dtv2 = 0, last_mean = 0;
  double friction_work = 0; // eta int mu P s omega (R_c,in + R_c,out) dt, R_c: pbar's centroid

  auto record = [&](unsigned step, double t) {
    const ScopeTimer timer(summary.rows_s);
    // DTV_T and face displacement rings.
    std::vector<double> dtv(n_angles, 0.0);
    for (std::size_t k = 0; k < radii_mm.size(); ++k) {
      std::vector<double> u[2];
      for (unsigned s = 0; s < 2; ++s) {
        const std::vector<double> uz =
            ring_sampler[s][k]->evaluate(mechanics.dof_handler(), mechanics.displacement(), 2);
        u[s].resize(n_angles);
        for (unsigned j = 0; j < n_angles; ++j)
          u[s][j] = away[s] * uz[j] * 1e6;
        std::vector<double> row = {t, radii_mm[k], away[s]};
        row.insert(row.end(), u[s].begin(), u[s].end());
        row.push_back(u[s][0]);
        face_rows.push_back(row);
      }
      if (k == 0)
        for (unsigned j = 0; j < n_angles; ++j)
          dtv[j] = u[0][j] + u[1][j];
    }
    last_dtv2 = 2 * harmonic_amplitude(dtv, 2);
    last_mean = 0;
    for (const double v : dtv)
      last_mean += v / n_angles;
    dtv_rows.push_back(dtv);
    out_times.push_back(t);

    // Virtual sensors in the rig frame: a sensor at rig angle theta sees a(t) - theta.
    const double a_deg = history.angle_deg(t);
    std::vector<double> srow = {t, a_deg - 360.0 * std::floor(a_deg / 360.0)};
    for (unsigned s = 0; s < 2; ++s) {
      const std::vector<double> T =
          tc_sampler[s]->evaluate(thermal.dof_handler(), thermal.temperature());
      srow.push_back(ring_value(T, (a_deg - tc_angle) * M_PI / 180));
    }
    for (unsigned s = 0; s < 2; ++s)
      for (std::size_t k = 0; k < disp_sampler[s].size(); ++k) {
        const std::vector<double> p = away_position(*disp_sampler[s][k], s);
        srow.push_back((ring_value(p, (a_deg - disp_angle) * M_PI / 180) - disp_zero[s][k]) * 1e6);
      }
    sensor_rows.push_back(srow);

    const EnergyBalance& e = thermal.energy();
    energy_rows.push_back({t, e.heat_in, e.stored, e.convected, e.radiated, e.residual(),
                           thermal.heat_input_rate(), friction_work});

    // Face maps at the output row nearest each requested time.
    for (std::size_t m = 0; m < map_times.size(); ++m) {
      if (map_done[m] || std::abs(t - map_times[m]) > 0.5 * out_dt * (1 + 1e-9))
        continue;
      map_done[m] = true;
      map_written_s.push_back(t);
      std::vector<double> T[2], u[2];
      for (unsigned s = 0; s < 2; ++s) {
        T[s] = map_sampler[s]->evaluate(thermal.dof_handler(), thermal.temperature());
        u[s] = map_sampler[s]->evaluate(mechanics.dof_handler(), mechanics.displacement(), 2);
      }
      for (std::size_t k = 0; k < map_radii_mm.size(); ++k)
        for (unsigned j = 0; j < n_angles; ++j) {
          const std::size_t i = k * n_angles + j;
          const double ui = away[0] * u[0][i] * 1e6, uo = away[1] * u[1][i] * 1e6;
          map_rows.push_back(
              {t, map_radii_mm[k], 360.0 * j / n_angles, T[0][i], T[1][i], ui, uo, ui + uo});
        }
    }
    (void)step;
  };

  auto write_vtu = [&](unsigned step, double t) {
    const ScopeTimer timer(summary.paraview_s);
    const unsigned n_ranks = Utilities::MPI::n_mpi_processes(comm);
    const unsigned rank = Utilities::MPI::this_mpi_process(comm);
    // Nodal surface fields on the temperature dofs: pbar and the frictional flux on the faces.
    const IndexSet& owned = thermal.dof_handler().locally_owned_dofs();
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(thermal.dof_handler(), relevant);
    TrilinosWrappers::MPI::Vector p_owned(owned, comm), q_owned(owned, comm);
    std::map<types::global_dof_index, Point<3>> support;
    DoFTools::map_dofs_to_support_points(MappingQ1<3>(), thermal.dof_handler(), support);
    const double scale = force_at_update > 0 ? 1.0 : 0.0;
    const double factor = history.mean_friction_power_factor(t, t) /
                          std::max(1e-300, history.mean_pressure_bar(t, t));
    std::vector<types::global_dof_index> dofs(thermal.dof_handler().get_fe().n_dofs_per_face());
    for (const auto& cell : thermal.dof_handler().active_cell_iterators()) {
      if (!cell->is_locally_owned())
        continue;
      for (const auto f : cell->face_indices()) {
        if (!cell->face(f)->at_boundary())
          continue;
        const auto b = cell->face(f)->boundary_id();
        if (b != face_id[0] && b != face_id[1])
          continue;
        const unsigned s = b == face_id[0] ? 0 : 1;
        cell->face(f)->get_dof_indices(dofs);
        for (const auto i : dofs)
          if (owned.is_element(i)) {
            const Point<3>& x = support.at(i);
            const double r = std::hypot(x[0], x[1]);
            const double p = scale * pressure[s](r, std::atan2(x[1], x[0]));
            p_owned(i) = p;
            q_owned(i) = eta * factor * p * r;
          }
      }
    }
    p_owned.compress(VectorOperation::insert);
    q_owned.compress(VectorOperation::insert);
    TrilinosWrappers::MPI::Vector p_ghost(owned, relevant, comm), q_ghost(owned, relevant, comm);
    p_ghost = p_owned;
    q_ghost = q_owned;
    const Vector<float> von_mises = mechanics.von_mises_per_cell(thermal.temperature());
    Vector<float> subdomain(tria.n_active_cells());
    for (const auto& cell : tria.active_cell_iterators())
      subdomain(cell->active_cell_index()) = cell->subdomain_id();

    DataOut<3> data_out;
    data_out.attach_triangulation(tria);
    data_out.add_data_vector(thermal.dof_handler(), thermal.temperature(), "temperature_C");
    data_out.add_data_vector(thermal.dof_handler(), p_ghost, "contact_pressure_Pa");
    data_out.add_data_vector(thermal.dof_handler(), q_ghost, "heat_flux_W_m2");
    const std::vector<std::string> u_names(3, "displacement_m");
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> u_kind(
        3, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(mechanics.dof_handler(), mechanics.displacement(), u_names, u_kind);
    data_out.add_data_vector(von_mises, "von_mises_Pa", DataOut<3>::type_cell_data);
    data_out.add_data_vector(subdomain, "mpi_rank", DataOut<3>::type_cell_data);
    data_out.build_patches();
    DataOutBase::VtkFlags flags(t, step);
    flags.physical_units = {{"temperature_C", "C"},
                            {"contact_pressure_Pa", "Pa"},
                            {"heat_flux_W_m2", "W/m^2"},
                            {"displacement_m", "m"},
                            {"von_mises_Pa", "Pa"}};
    data_out.set_flags(flags);
    const std::string stem = common::cat("solution-", Utilities::int_to_string(step, 5));
    common::write_file_atomically(
        output / common::cat(stem, ".", Utilities::int_to_string(rank, 4), ".vtu"),
        [&](std::ostream& os) { data_out.write_vtu(os); });
    if (rank == 0) {
      std::vector<std::string> pieces;
      for (unsigned r = 0; r < n_ranks; ++r)
        pieces.push_back(common::cat(stem, ".", Utilities::int_to_string(r, 4), ".vtu"));
      common::write_file_atomically(output / (stem + ".pvtu"), [&](std::ostream& os) {
        data_out.write_pvtu_record(os, pieces);
      });
      pvd.emplace_back(t, stem + ".pvtu");
      common::write_file_atomically(output / "thermal.pvd", [&](std::ostream& os) {
        DataOutBase::write_pvd_record(os, pvd);
      });
    }
  };

  // First moment of a pbar field over the true annulus, int pbar r dA [N m]: the friction
  // heat rate of a face is eta mu omega times it. Integrated as the exact integral of the
  // bilinear interpolant of pbar r (exact for the uniform band; O(h^2) otherwise).
  auto first_moment = [&](const PolarField& f) {
    PolarField fr = f;
    for (std::size_t i = 0; i < f.grid().n_radii(); ++i)
      fr.values().row(i) *= f.grid().radii_m[i];
    return fr.integral();
  };
  double min_flux_correction = 1e300, max_flux_correction = 0;

  // The frictional flux q = factor pbar(r, phi) r at the heat solver's fixed face quadrature
  // points: their polar coordinates and their stencils in the current pbar grid are computed
  // once (again only if a face's pbar grid changes), so a step costs one bilinear sum per point.
  const std::vector<Point<3>>& flux_points = thermal.flux_quadrature_points();
  const std::size_t n_flux_points = flux_points.size();
  std::vector<unsigned> flux_face(n_flux_points);
  std::vector<double> flux_radius(n_flux_points), flux_angle(n_flux_points);
  std::vector<PolarStencil> flux_stencil(n_flux_points);
  std::vector<double> flux_values(n_flux_points, 0.0);
  for (std::size_t k = 0; k < n_flux_points; ++k) {
    const Point<3>& x = flux_points[k];
    flux_face[k] = thermal.flux_quadrature_boundaries()[k] == face_id[0] ? 0 : 1;
    flux_radius[k] = std::hypot(x[0], x[1]);
    flux_angle[k] = std::atan2(x[1], x[0]);
  }
  PolarGrid stencil_grid[2];
  auto tabulate_flux = [&](double factor) {
    for (unsigned s = 0; s < 2; ++s) {
      if (pressure[s].grid() == stencil_grid[s])
        continue;
      stencil_grid[s] = pressure[s].grid();
      for (std::size_t k = 0; k < n_flux_points; ++k)
        if (flux_face[k] == s)
          flux_stencil[k] = stencil_grid[s].locate(flux_radius[k], flux_angle[k]);
    }
    for (std::size_t k = 0; k < n_flux_points; ++k)
      flux_values[k] = factor * pressure[flux_face[k]](flux_stencil[k]) * flux_radius[k];
  };

  // ---------------------------------------------------------------- time loop
  fs::create_directories(output);
  summary.setup_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  common::Progress progress("thermal", t_end, 1.0, quiet || !root);
  update_pressure(std::max(1e-9, history.mean_pressure_bar(0, dt) * 1e5 * piston_area));
  record(0, 0.0);
  if (vtu_every)
    write_vtu(0, 0.0);

  for (unsigned n = 0; n < n_steps; ++n) {
    const double t = n * dt;
    const double P_mean = history.mean_pressure_bar(t, t + dt); // [bar]
    const double F = P_mean * 1e5 * piston_area;                // [N]
    if (coupled && n % update_interval == 0 && F > 0)
      update_pressure(F);
    // q = eta mu pbar omega r, with mu P omega averaged over the step and pbar scaled to the
    // step's mean clamp force (exact for `none`; between T-M updates a linear scaling).
    const double power_factor =
        P_mean > 0 ? history.mean_friction_power_factor(t, t + dt) / P_mean : 0.0; // [rad/s]
    const double scale = (force_at_update > 0 && F > 0) ? F / force_at_update : 0.0;
    if (!coupled && F > 0)
      update_pressure(F), (void)0;
    const double load_scale = coupled ? scale : (F > 0 ? 1.0 : 0.0);
    const double heat_rate = eta * power_factor * load_scale *
                             (first_moment(pressure[0]) + first_moment(pressure[1])); // [W]
    friction_work += dt * heat_rate;

    ThermalSolver::Loads loads;
    loads.ambient_C = convection.ambient_temperature_C();
    tabulate_flux(eta * power_factor * load_scale);
    loads.flux_at_points = &flux_values;
    std::map<types::boundary_id, double> surface_T;
    for (const auto b : boundaries.convection)
      surface_T[b] = thermal.mean_boundary_temperature(b);
    loads.convection = [&](types::boundary_id b, double time) {
      return convection.coefficient(history.omega(time), b, surface_T.at(b));
    };
    if (radiation.enabled())
      loads.radiation = [&](double T, types::boundary_id) { return radiation.flux(T); };
    loads.flux_total_W = heat_rate;
    {
      const ScopeTimer timer(summary.heat_s);
      thermal.advance(t, dt, loads);
    }
    if (heat_rate > 0) {
      min_flux_correction = std::min(min_flux_correction, thermal.last_flux_correction());
      max_flux_correction = std::max(max_flux_correction, thermal.last_flux_correction());
    }

    const bool output_now = (n + 1) % out_every == 0 || n + 1 == n_steps;
    const bool vtu_now = vtu_every && ((n + 1) % vtu_every == 0 || n + 1 == n_steps);
    const bool coupling_needs = coupled && (n + 1) % update_interval == 0;
    if (output_now || vtu_now || coupling_needs) {
      const ScopeTimer timer(summary.mechanics_s);
      mechanics.solve(thermal.owned_temperature());
    }
    peak_T = std::max(peak_T, thermal.max_temperature());
    if (output_now)
      record(n + 1, t + dt);
    if (vtu_now)
      write_vtu(n + 1, t + dt);
    progress.update(n + 1, t + dt,
                    common::cat("Tmax = ", std::round(thermal.max_temperature() * 10) / 10,
                                " C  DTV_T2 = ", std::round(last_dtv2 * 1000) / 1000, " um pp"));
  }
  progress.finish(common::cat("peak T = ", peak_T, " C"));

  // ---------------------------------------------------------------- files
  std::vector<double> angles(n_angles + 1);
  for (unsigned j = 0; j <= n_angles; ++j)
    angles[j] = 360.0 * j / n_angles;
  std::vector<std::vector<double>> table_rows = dtv_rows;
  for (auto& row : table_rows)
    row.push_back(row.front());
  const EnergyBalance& e = thermal.energy();
  if (root) {
    const common::ThermalDtvTable table(R_dtv * 1e3, out_times, angles, table_rows, "dtvT");
    table.write(output / "dtvT.csv",
                {common::cat("coupling = ", coupled ? "thermo-mechanical" : "none"),
                 common::cat("history = ", history.description())});
    std::vector<std::string> header = {"time_s", "radius_mm", "side"};
    for (const double a : angles)
      header.push_back(common::cat(a));
    common::write_csv(output / "face_displacement.csv", header, face_rows,
                      {"format = brake-judder-face-displacement/1",
                       "axial displacement of each friction face away from the mid-plane [um]",
                       "side = -1: inner (piston) face, +1: outer (finger) face; columns: "
                       "disc-frame angle [deg], last = closing point"});
    std::vector<std::string> sensor_header = {"time_s", "angle_deg", "temp_inner_C",
                                              "temp_outer_C"};
    for (unsigned s = 0; s < 2; ++s)
      for (std::size_t k = 0; k < disp_radii_mm.size(); ++k)
        sensor_header.push_back(common::cat("disp_", face_name[s], "_", k + 1, "_um"));
    std::vector<std::string> sensor_comments = {
        "virtual sensors fixed in the rig frame: a sensor at rig angle theta sees disc angle "
        "a(t) - theta (measured-run format)",
        common::cat("thermocouples: radius ", R_tc * 1e3, " mm, rig angle ", tc_angle, " deg"),
        common::cat("displacement sensors: rig angle ", disp_angle,
                    " deg; face position away from the mid-plane minus its cold ring mean")};
    for (std::size_t k = 0; k < disp_radii_mm.size(); ++k)
      sensor_comments.push_back(
          common::cat("disp_*_", k + 1, "_um: radius ", disp_radii_mm[k], " mm"));
    common::write_csv(output / "sensors.csv", sensor_header, sensor_rows, sensor_comments);
    if (!map_times.empty())
      common::write_csv(output / "face_maps.csv",
                        {"time_s", "radius_mm", "angle_deg", "temp_inner_C", "temp_outer_C",
                         "u_inner_um", "u_outer_um", "thickness_change_um"},
                        map_rows,
                        {"format = brake-judder-face-maps/1",
                         "disc-frame maps of the friction faces at Output/Map times: "
                         "temperature, axial displacement away from the mid-plane (thermal, "
                         "cold run-out excluded), thickness change = inner + outer"});
    common::write_csv(output / "energy.csv",
                      {"time_s", "heat_in_J", "stored_J", "convected_J", "radiated_J", "residual_J",
                       "heat_input_W", "friction_heat_J"},
                      energy_rows,
                      {"cumulative energies since t = 0; heat_in = stored + convected + "
                       "radiated + residual",
                       "friction_heat_J: eta int mu P_b s omega (R_c,inner + R_c,outer) dt from "
                       "the history (R_c: centroid radius of the revolution-averaged pressure)"});
  }
  summary.peak_surface_temperature_C = peak_T;
  summary.final_dtv_second_order_pp_um = last_dtv2;
  summary.final_mean_thickness_change_um = last_mean;
  summary.heat_in_J = e.heat_in;
  summary.stored_J = e.stored;
  summary.lost_J = e.convected + e.radiated;
  summary.energy_residual_J = e.residual();
  summary.friction_work_J = friction_work;
  summary.min_flux_correction = min_flux_correction;
  summary.max_flux_correction = max_flux_correction;
  summary.n_thermal_dofs = thermal.dof_handler().n_dofs();
  summary.n_mechanical_dofs = mechanics.dof_handler().n_dofs();
  summary.n_steps = n_steps;
  summary.n_mechanics_solves = mechanics.n_solves();
  summary.output_times_s = out_times;
  summary.dtv_um = dtv_rows;
  summary.dtv_angles_deg.assign(angles.begin(), angles.end() - 1);
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.cpu_time_s = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  if (root) {
    nlohmann::json j;
    j["format"] = "brake-judder-thermal-summary/1";
    j["coupling"] = coupled ? "thermo-mechanical" : "none";
    j["mesh"] = mesh_builder ? "built-in" : mesh_file.string();
    j["history"] = history.description();
    j["n_cells"] = tria.n_active_cells();
    j["n_thermal_dofs"] = summary.n_thermal_dofs;
    j["n_mechanical_dofs"] = summary.n_mechanical_dofs;
    j["n_mpi_ranks"] = Utilities::MPI::n_mpi_processes(comm);
    j["n_steps"] = n_steps;
    j["n_mechanics_solves"] = summary.n_mechanics_solves;
    j["peak_surface_temperature_C"] = peak_T;
    j["final_dtv_T_second_order_peak_to_peak_um"] = last_dtv2;
    j["final_mean_thickness_change_um"] = last_mean;
    j["heat_partition_disc_share"] = eta;
    j["min_pad_contact_fraction"] = min_contact_fraction;
    j["flux_quadrature_correction"] = {{"min", min_flux_correction}, {"max", max_flux_correction}};
    j["energy_J"] = {{"heat_in", e.heat_in},     {"stored", e.stored},
                     {"convected", e.convected}, {"radiated", e.radiated},
                     {"residual", e.residual()}, {"friction_heat", friction_work}};
    j["face_map_times_s"] = map_written_s;
    j["wall_time_s"] = summary.wall_time_s;
    j["cpu_time_s"] = summary.cpu_time_s;
    j["time_per_phase_s"] = {{"setup", summary.setup_s},      {"pad_sweep", summary.pad_sweep_s},
                             {"heat_steps", summary.heat_s},  {"mechanics", summary.mechanics_s},
                             {"output_rows", summary.rows_s}, {"paraview", summary.paraview_s}};
    common::write_file_atomically(output / "summary.json",
                                  [&](std::ostream& os) { os << j.dump(2) << "\n"; });
  }
  return summary;
}

} // namespace fe_thermal
