#include "fe_thermal/thermal_command.h"

#include "common/command_line.h"
#include "common/errors.h"
#include "common/mpi_session.h"
#include "common/parameters.h"
#include "fe_thermal/thermal_stage.h"

#include <deal.II/base/mpi.h>
#include "common/parameter_handler.h"

#include <filesystem>
#include <iostream>

namespace fe_thermal {

namespace {
const char* usage =
    "usage: brake-judder thermal [params.prm|.json] --mesh disc.msh [--history timeseries.csv]\n"
    "                            [--output DIR] [--set \"Section/Entry=value\"]...\n"
    "                            [--print-parameters] [--quiet] [--help]\n"
    "       mpirun -np N brake-judder thermal ...   (mesh partitioned over N ranks)\n\n"
    "Transient thermo-mechanical FE of the stop (paper Section 4). Writes into DIR (default\n"
    "results/thermal): dtvT.csv (brake-judder-dtvT/1), face_displacement.csv, sensors.csv,\n"
    "energy.csv, thermal.pvd + solution-*.pvtu/.vtu, summary.json, parameters.prm/.json.\n\n"
    "examples:\n"
    "  brake-judder thermal --mesh out/mesh/disc.msh --output out/thermal   # constant-deceleration stop\n"
    "  brake-judder thermal --mesh out/mesh/disc.msh --history out/judder/timeseries.csv --output out/thermal\n"
    "  mpirun -np 2 brake-judder thermal --mesh out/mesh/disc.msh --set \"Time stepping/End time=2\"\n"
    "  brake-judder thermal --print-parameters > thermal.prm\n";
}

int thermal_command(const std::vector<std::string>& args) {
  const common::CommandLine cl(args, {"--output", "--set", "--mesh", "--history"},
                               {"--print-parameters", "--help", "--quiet"});
  if (const auto status =
          common::answer_help_or_print_parameters(cl, usage, ThermalStage::declare_parameters))
    return *status;
  cl.require_at_most_positional(1, usage);
  cl.require_files({"--mesh", "--history"});
  // The command line onto the stage's inputs: the file and --set give the stage's parameters
  // (the shared Stop and Brake entries among them), --mesh and --history the input files.
  ThermalStage::Inputs in;
  in.parameters = common::parameter_source(cl);
  {
    common::ParameterHandler prm;
    common::declare_and_apply(prm, ThermalStage::declare_parameters, in.parameters);
    in.stop = common::StopConditions::parse(prm);
    in.brake = common::BrakeGeometry::parse(prm);
  }
  if (cl.has("--mesh"))
    in.mesh = std::filesystem::path(cl.value("--mesh"));
  if (cl.has("--history"))
    in.history = std::filesystem::path(cl.value("--history"));
  in.output = cl.value("--output", "results/thermal");
  in.quiet = cl.flag("--quiet");
  const ThermalStage::Outputs out = ThermalStage::run(in);
  const ThermalRunSummary& s = out.summary;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0) {
    if (!cl.flag("--quiet"))
      std::cout << "thermal: peak surface temperature " << s.peak_surface_temperature_C
                << " C, final DTV_T 2nd order " << s.final_dtv_second_order_pp_um
                << " um peak-to-peak, mean thickness change " << s.final_mean_thickness_change_um
                << " um; heat in " << s.heat_in_J << " J, stored " << s.stored_J << " J, lost "
                << s.lost_J << " J; " << s.wall_time_s << " s wall (" << s.cpu_time_s
                << " s CPU; setup " << s.setup_s << ", pad sweep " << s.pad_sweep_s << ", heat "
                << s.heat_s << ", mechanics " << s.mechanics_s << ", output rows " << s.rows_s
                << ", ParaView " << s.paraview_s << ") -> " << out.folder.string() << "\n";
  }
  return 0;
}

} // namespace fe_thermal
