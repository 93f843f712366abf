#pragma once
// The thermo-mechanical FE simulation of one stop (paper Section 4), in the shape of deal.II's
// step-26: run() is the lifecycle
//   read_parameters() -> make_grid() -> setup_system() -> setup_coupling_and_outputs()
//   -> for each step { update_contact_pressure(); advance_temperature();
//                      solve_mechanics_if_needed(); output_results(); } -> write_outputs().
// The pieces are their own classes: ThermalSolver (heat equation), ThermoelasticSolver
// (mechanics), FrictionalHeatFlux (the flux boundary condition, one formula for the solve and the
// output), ContactCoupling (the T-M pressure update), ThermalOutputs (samplers, sensors, DTV_T
// rows, face maps, ParaView, files). See docs/fe_thermal.md.
#include "fe_thermal/stop_history.h"

#include "common/parameter_handler.h"
#include <deal.II/grid/tria.h>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fe_thermal {

/// What a run produced, for tests and the pipeline (the files hold the full record).
struct ThermalRunSummary {
  double peak_surface_temperature_C = 0.0;
  /// Lowest nodal temperature over the stop [C], when [s] and where (radius, z [mm]).
  double min_temperature_C = 0.0, min_temperature_time_s = 0.0;
  double min_temperature_radius_mm = 0.0, min_temperature_z_mm = 0.0;
  double final_dtv_second_order_pp_um = 0.0; ///< 2nd-order DTV_T peak-to-peak at R_e, end
  double final_mean_thickness_change_um = 0.0;
  double heat_in_J = 0.0, stored_J = 0.0, lost_J = 0.0, energy_residual_J = 0.0;
  double convected_J = 0.0, radiated_J = 0.0;
  double friction_work_J = 0.0; ///< eta int mu omega (int pbar r dA) dt over both faces
  /// Range of the factor that made the assembled flux equal the exact friction heat rate.
  double min_flux_correction = 1.0, max_flux_correction = 1.0;
  std::size_t n_thermal_dofs = 0, n_mechanical_dofs = 0, n_steps = 0, n_mechanics_solves = 0;
  std::size_t n_cells = 0;
  unsigned long n_mechanics_iterations = 0; ///< CG iterations of all cg-amg mechanics solves
  unsigned long n_heat_iterations = 0;      ///< CG iterations of all heat steps
  unsigned n_mpi_ranks = 1;
  std::string coupling; ///< "thermo-mechanical" or "none"
  std::string mesh;     ///< the mesh file, or "built-in"
  std::string history;  ///< StopHistory::description()
  double heat_partition_disc_share = 0.0;
  /// The up-front hand estimate of the friction faces' peak temperature and its time
  /// (surface_heating_estimate.h: semi-infinite face, the swept ring's mean flux, no cooling),
  /// beside the FE's peak_surface_temperature_C.
  double face_heating_estimate_C = 0.0, face_heating_estimate_time_s = 0.0;
  /// The disc's mean temperature at End time with all the stop's heat kept (no cooling), from the
  /// mesh's volume: the up-front bound of a long stop, which heats the plates through.
  double disc_mean_heating_estimate_C = 0.0;
  double min_pad_contact_fraction = 1.0;
  std::string pad_position_weighting = "uniform"; ///< Coupling/Pad position weighting
  /// Largest |e_k / w_k - 1| of the history weighting over the stop (0: uniform).
  double max_heat_weight_deviation = 0.0;
  /// Pad contact/Pad thermal expansion, and (when on) each pad's state at the end [0 inner,
  /// 1 outer]: the heat its lining absorbed and its growth over the stations
  /// (pad_thermal_growth.h).
  bool pad_thermal_expansion = false;
  struct PadGrowth {
    double absorbed_J = 0.0;
    double mean_um = 0.0, min_um = 0.0, max_um = 0.0;
    double radial_spread_um = 0.0, circumferential_spread_um = 0.0;
    double non_affine_rms_um = 0.0, non_affine_max_um = 0.0;
  } pad_growth[2];
  double pad_growth_per_energy_um_per_MJ_m2 = 0.0; ///< alpha (1+nu)/(1-nu)/(rho c) of the lining
  double wall_time_s = 0.0;
  /// Where the time went [s, wall clock, this rank]: mesh and FE setup, the swept pad contact
  /// solves (T-M updates), the heat steps (flux assembly and solve), the mechanics solves, the
  /// output rows (face sampling) and the ParaView files; cpu_time_s: process CPU time (all
  /// threads), the figure that matters on a loaded machine.
  double setup_s = 0.0, pad_sweep_s = 0.0, heat_s = 0.0, mechanics_s = 0.0, rows_s = 0.0,
         paraview_s = 0.0, cpu_time_s = 0.0, checkpoint_s = 0.0;
  /// The set-up's parts [s, wall]: parameters and mesh, heat equation, mechanics (matrices,
  /// factorisation), samplers (locating every output and coupling point on the faces).
  std::map<std::string, double> setup_phases_s;
  /// Simulated time of the checkpoint this run resumed from [s]; < 0: it started at t = 0.
  double resumed_from_s = -1.0;
  std::vector<double> output_times_s;
  std::vector<std::vector<double>> dtv_um; ///< rows of dtvT.csv (without the closing point)
  std::vector<double> dtv_angles_deg;
};

class ThermalProblem {
public:
  /// Declares every entry (own sections and the physics objects').
  static void declare_parameters(common::ParameterHandler& prm);

  /// prm: declared and parsed. mesh_file / history_file override the parameters when not empty.
  ThermalProblem(common::ParameterHandler& prm, MPI_Comm comm);
  ~ThermalProblem();

  /// Replace reading the mesh file by a builder (tests and benchmarks).
  void set_mesh_builder(std::function<void(dealii::Triangulation<3>&)> builder);
  void set_mesh_file(const std::filesystem::path& file);
  void set_history_file(const std::filesystem::path& file);
  void set_output_folder(const std::filesystem::path& folder);
  /// The folder the results end up in when `set_output_folder` is a staging folder (the
  /// command's OutputFolder renames it on success): the default checkpoint folder
  /// "<final>.checkpoint" is named after it, so that a killed run's rerun (a new staging folder)
  /// finds it. Empty: the output folder.
  void set_final_output_folder(const std::filesystem::path& folder);
  void set_quiet(bool quiet);
  /// Stop entries ("Initial speed", "Line pressure", "Stop duration", "Friction coefficient")
  /// the user named (a --set), whatever their value: with a history, compared with it like a
  /// value off the entry's default.
  void set_stop_entries_given(std::vector<std::string> entries);
  /// What the stop history is, for messages that name it beside its file (under `run`: the
  /// judder stage whose timeseries.csv it is); empty: the file alone.
  void set_history_origin(std::string origin);

  /// Defaults of the constant-deceleration stop's own entries (Stop/Stop duration [s], Stop/
  /// Friction coefficient [-]): the paper's 6.15 s, and the mu derived from it
  /// (declare_parameters).
  static constexpr double default_stop_duration_s = 6.15;
  static constexpr double default_friction_coefficient = 0.413;

  /// Runs the stop and writes the outputs. InputError for bad input (before any output is
  /// written), NumericalError if a solver fails.
  ThermalRunSummary run();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace fe_thermal
