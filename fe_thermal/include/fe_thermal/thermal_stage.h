#pragma once
// The thermal FE stage as a typed API (docs/architecture.md "Stage API"): `brake-judder thermal`
// maps its command line onto ThermalStage::Inputs, `brake-judder run` fills them from the case
// and the upstream stages, and both call ThermalStage::run. The FE's own entries (mesh
// refinement, time stepping, materials, pads, convection, coupling, output) come from the
// parameter source; the stop conditions and brake geometry shared with the other stages, the
// mesh, the stop history and the stop time are typed fields.
#include "common/parameters.h"
#include "common/stop_conditions.h"
#include "fe_thermal/thermal_problem.h"

#include "common/parameter_handler.h"

#include <filesystem>
#include <optional>
#include <string>

namespace fe_thermal {

struct ThermalStage {
  struct Inputs {
    /// The stage's parameter file and overrides (everything but the fields below).
    common::ParameterSource parameters;
    common::StopConditions stop;
    common::BrakeGeometry brake;
    /// The disc mesh (disc.msh of the mesh stage); nullopt: the parameters' Mesh/File.
    std::optional<std::filesystem::path> mesh;
    /// The judder stage's timeseries.csv driving the FE; nullopt: the parameters' Stop/History
    /// file.
    std::optional<std::filesystem::path> history;
    /// What that history is, for the messages that name it (under `run`: which judder stage
    /// made it); empty: the file alone.
    std::string history_origin;
    /// The stop time of that history [s]: Stop/Stop duration, and the FE ends at the last whole
    /// time step before it (what is lost, < one step at nearly zero speed, carries a negligible
    /// share of the heat: the friction power vanishes with the speed). nullopt: the parameters'
    /// Stop duration and Time stepping/End time.
    std::optional<double> stop_time_s;
    /// Coupling/Mode thermo-mechanical (true) or none; nullopt: the parameters'.
    std::optional<bool> thermo_mechanical;
    /// Coupling/Pad position weighting history (true) or uniform; nullopt: the parameters'.
    std::optional<bool> history_weighting;
    std::filesystem::path output = "results/thermal";
    bool quiet = false;
  };

  struct Outputs {
    std::filesystem::path folder; ///< where the results are (Inputs::output)
    std::filesystem::path dtvT;   ///< folder / dtvT.csv, DTV_T(t, phi) for the judder stage
    ThermalRunSummary summary;
  };

  static void declare_parameters(common::ParameterHandler& prm);
  /// The parameters the stage runs with, into a fresh prm: declared, `stop` and `brake` written,
  /// the parameter source applied (InputError if it sets one of those differently), then the
  /// typed fields.
  static void resolve_parameters(const Inputs& in, common::ParameterHandler& prm);
  /// The resolved parameters as text (what parameters.prm will hold; fingerprints).
  static std::string parameters_text(const Inputs& in);
  /// Runs the FE stop on MPI_COMM_WORLD (MPI initialised here if it is not yet) and writes the
  /// results folder (replaced as a whole when complete; a checkpoint lets a killed run resume).
  static Outputs run(const Inputs& in);
};

} // namespace fe_thermal
