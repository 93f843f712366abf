#include "mesher/mesh_command.h"

#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/face_runout.h"
#include "common/file_input_checks.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "common/text.h"
#include "mesher/disc_geometry.h"
#include "mesher/disc_mesh_builder.h"
#include "mesher/mesh_report.h"
#include "mesher/mesh_stage.h"

#include "common/parameter_handler.h"

#include <filesystem>
#include <iostream>

namespace mesher {

namespace {

const char* usage =
    "usage: brake-judder mesh [parameters.prm|.json] [--dtv dtv0.csv] [--output DIR]\n"
    "                         [--set \"Section/Entry=value\"]... [--print-parameters] [--quiet]\n\n"
    "Builds the structured all-hex mesh of the ventilated disc with the face run-out applied and\n"
    "writes DIR (default results/mesh): disc.msh (Gmsh MSH 4.1), disc.vtu and disc_boundary.vtu\n"
    "(ParaView), face_runout.csv (exact face values), mesh_report.md/.json, parameters.prm/.json.\n"
    "--dtv takes a measured dtv0.csv (../shared/spec/measured-run-format.md) as the faces'\n"
    "run-out: the parameters then leave the Face run-out entries empty (or name the same file).\n\n"
    "examples:\n"
    "  brake-judder mesh --output out/mesh                       # the paper's disc, no run-out\n"
    "  brake-judder mesh meshes/paper-disc.prm --dtv meshes/dtv0-example.csv --output out/mesh\n"
    "  brake-judder mesh meshes/paper-disc-coarse.prm --set \"Face run-out/DTV harmonics=2:46:0\"\n"
    "  brake-judder mesh --print-parameters > disc.prm          # documented defaults, units, "
    "ranges\n";

} // namespace

void declare_mesh_parameters(common::ParameterHandler& prm) {
  MeshStage::declare_parameters(prm);
}

int mesh_command(const std::vector<std::string>& args) {
  const common::CommandLine cl(args, {"--dtv", "--output", "--set"},
                               {"--print-parameters", "--help", "--quiet"});
  if (const auto status =
          common::answer_help_or_print_parameters(cl, usage, MeshStage::declare_parameters))
    return *status;
  cl.require_at_most_positional(1, usage);
  cl.require_files({"--dtv"});
  // The command line onto the stage's inputs: the file and --set give the stage's parameters
  // (the shared Brake entries among them), --dtv the run-out.
  MeshStage::Inputs in;
  in.parameters = common::parameter_source(cl);
  {
    common::ParameterHandler prm;
    common::declare_and_apply(prm, MeshStage::declare_parameters, in.parameters);
    in.brake = common::BrakeGeometry::parse(prm);
    if (cl.has("--dtv"))
      require_runout_entries_agree(
          prm, common::Dtv0Input::from_file(std::filesystem::absolute(cl.value("--dtv"))),
          in.parameters, "--dtv '" + common::printable(cl.value("--dtv")) + "'", "drop --dtv, or");
  }
  if (cl.has("--dtv"))
    in.dtv0 = common::Dtv0Input::from_file(std::filesystem::absolute(cl.value("--dtv")));
  in.output = cl.value("--output", "results/mesh");
  in.quiet = cl.flag("--quiet");
  const MeshStage::Outputs out = MeshStage::run(in);

  if (in.quiet)
    return 0;
  const MeshReport& report = out.report;
  std::cout << "brake-judder mesh: " << out.n_cells << " hexahedra, " << out.n_nodes << " nodes, "
            << out.n_boundary_faces << " boundary faces\n"
            << "  volume " << report.volume * 1e6 << " cm^3 (analytic "
            << report.analytic_volume * 1e6 << "), mass " << report.mass << " kg\n"
            << "  scaled Jacobian min " << report.min_scaled_jacobian << "\n"
            << "  run-out: " << report.runout_source << "\n"
            << "  DTV at R_e: " << report.dtv_pp_applied_um << " um peak-to-peak (input "
            << report.dtv_pp_input_um << "), max error " << report.max_dtv_error_um << " um\n"
            << "  written to " << out.folder.string() << "/\n";
  return 0;
}

} // namespace mesher
