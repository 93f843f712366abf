#pragma once
// The mesh stage as a typed API (docs/architecture.md "Stage API"): `brake-judder mesh` maps its
// command line onto MeshStage::Inputs, `brake-judder run` fills them from the case, and both call
// MeshStage::run. The stage's own entries (disc geometry, resolution, output) come from its
// parameter source; the quantities it shares with the other stages (R_e, the pads' radii) and
// the run-out are typed fields.
#include "common/face_runout.h"
#include "common/parameters.h"
#include "common/stop_conditions.h"
#include "mesher/mesh_report.h"

#include "common/parameter_handler.h"

#include <filesystem>
#include <optional>
#include <string>

namespace mesher {

struct MeshStage {
  struct Inputs {
    /// The stage's parameter file and overrides (geometry, resolution, output; Face run-out when
    /// `dtv0` is not set).
    common::ParameterSource parameters;
    /// R_e (a node circle) and the pads' radii (node circles at the pad edges).
    common::BrakeGeometry brake;
    /// The face run-out; nullopt: the parameters' Face run-out section.
    std::optional<common::Dtv0Input> dtv0;
    std::filesystem::path output = "results/mesh";
    bool quiet = false;
  };

  struct Outputs {
    std::filesystem::path folder; ///< where the results are (Inputs::output)
    std::filesystem::path msh;    ///< folder / disc.msh
    MeshReport report;
    std::size_t n_cells = 0, n_nodes = 0, n_boundary_faces = 0;
  };

  /// Every entry of the stage (what --print-parameters lists).
  static void declare_parameters(common::ParameterHandler& prm);
  /// The parameters the stage runs with, into a fresh prm: declared, `brake` written, the
  /// parameter source applied (InputError if it sets a Brake entry differently from `brake`), the
  /// run-out set from `dtv0`.
  static void resolve_parameters(const Inputs& in, common::ParameterHandler& prm);
  /// The resolved parameters as text (what parameters.prm will hold; fingerprints).
  static std::string parameters_text(const Inputs& in);
  /// Builds the mesh and writes the results folder (replaced as a whole when complete).
  static Outputs run(const Inputs& in);
};

/// When the run-out comes from outside the parameters (`d`: `mesh --dtv`, the case's DTV0 under
/// `run`), the Face run-out entries of prm (as `parameters` set them) must not give another one,
/// which it would replace without a word: each entry empty, or the same file / harmonics as d.
/// InputError naming the entries, their values, `given_by` (how d is named: "--dtv 'x.csv'",
/// "Inputs/DTV0 harmonics = '2:46:0'") and the remedy ("drop --dtv, or" + " that entry").
void require_runout_entries_agree(common::ParameterHandler& prm,
                                  const common::Dtv0Input& d,
                                  const common::ParameterSource& parameters,
                                  const std::string& given_by,
                                  const std::string& remedy_prefix);

} // namespace mesher
