#include "mesher/mesh_command.h"

#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/face_runout.h"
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
    "--dtv takes a measured dtv0.csv (../shared/spec/measured-run-format.md) and replaces any\n"
    "run-out given in the parameters.\n\n"
    "examples:\n"
    "  brake-judder mesh --output out/mesh                       # the paper's disc, no run-out\n"
    "  brake-judder mesh meshes/paper-disc.prm --dtv meshes/dtv0-example.csv --output out/mesh\n"
    "  brake-judder mesh meshes/paper-disc-coarse.prm --set \"Face run-out/DTV harmonics=2:46:0\"\n"
    "  brake-judder mesh --print-parameters > disc.prm          # documented defaults, units, ranges\n";

// `--dtv file` replaces the Face run-out section (MeshStage::resolve_parameters): an entry of
// it the parameters (`prm`, as the parameter file and --set gave them; `parameters` names those)
// set to another run-out would be dropped without a word (sixth probe: --dtv with --set 'Face
// run-out/DTV harmonics=2:46:0' meshed the file's and recorded the harmonics empty). As judder's
// require_dtv_option_agrees: an InputError naming the entries, their values and the file.
void require_dtv_option_agrees(common::ParameterHandler& prm,
                               const std::string& file,
                               const common::ParameterSource& parameters) {
  prm.enter_subsection("Face run-out");
  const std::string given_file = common::trim(prm.get("Measured run-out file"));
  std::vector<std::string> conflicts;
  for (const char* entry : {"DTV harmonics", "Inboard face harmonics", "Outboard face harmonics"})
    if (const std::string v = common::trim(prm.get(entry)); !v.empty())
      conflicts.push_back(common::cat("Face run-out/", entry, " = ", common::shown_value(v)));
  prm.leave_subsection();
  if (!given_file.empty()) {
    // The same file named twice is no conflict (a relative entry is relative to the parameter
    // file's folder, --dtv to the working directory).
    std::filesystem::path p(given_file);
    if (p.is_relative() && !parameters.file.empty())
      p = parameters.file.parent_path() / p;
    std::error_code ec;
    const auto a = std::filesystem::weakly_canonical(std::filesystem::absolute(p), ec);
    const auto b = std::filesystem::weakly_canonical(std::filesystem::absolute(file), ec);
    if (a != b)
      conflicts.push_back("Face run-out/Measured run-out file = '" + common::printable(given_file) +
                          "'");
  }
  if (conflicts.empty())
    return;
  std::string sets;
  for (std::size_t i = 0; i < conflicts.size(); ++i)
    sets += (i == 0 ? "" : i + 1 == conflicts.size() ? " and " : ", ") + conflicts[i];
  // Paths whole (printable, not shown_value's 60 bytes): the file name is at their end.
  throw common::InputError("--dtv '" + common::printable(file) + "'" +
                           " makes the faces' run-out the file's, but " + parameters.describe() +
                           " sets " + sets +
                           ", which it would drop: give the run-out once (drop --dtv, or " +
                           (conflicts.size() > 1 ? "those entries" : "that entry") + ")");
}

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
      require_dtv_option_agrees(prm, cl.value("--dtv"), in.parameters);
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
