#include "fe_thermal/thermal_stage.h"

#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/mpi_session.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "fe_thermal/mpi_backend.h"
#include "fe_thermal/problem_size.h"

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace fe_thermal {

namespace {
// The Stop entries a history governs that a --set names: the user's, even at the entry's
// default (ThermalProblem::set_stop_entries_given compares them with the history).
std::vector<std::string> stop_entries_given(const common::ParameterSource& parameters) {
  std::vector<std::string> given;
  for (const auto& o : parameters.overrides)
    for (const char* entry :
         {"Initial speed", "Line pressure", "Stop duration", "Friction coefficient"})
      if (common::override_key(o) == std::string("Stop/") + entry)
        given.push_back(entry);
  return given;
}
} // namespace

void ThermalStage::declare_parameters(common::ParameterHandler& prm) {
  ThermalProblem::declare_parameters(prm); // also the shared Stop and Brake entries
}

void ThermalStage::resolve_parameters(const Inputs& in, common::ParameterHandler& prm) {
  declare_parameters(prm);
  in.stop.write(prm);
  in.brake.write(prm);
  in.parameters.apply(prm);
  common::require_shared_quantities_unchanged(prm, &in.stop, &in.brake,
                                              "thermal: " + in.parameters.describe());
  if (in.mesh) {
    prm.enter_subsection("Mesh");
    prm.set("File", in.mesh->string());
    prm.leave_subsection();
  }
  prm.enter_subsection("Stop");
  if (in.history)
    prm.set("History file", in.history->string());
  if (in.stop_time_s) {
    common::require(std::isfinite(*in.stop_time_s) && *in.stop_time_s > 0,
                    common::cat("thermal: the stop time ", *in.stop_time_s,
                                " s of the history is not positive; nothing for the FE to do"));
    // The history's stop time, for the record, unless the user set the entry: then it stays,
    // for ThermalProblem to compare with the history (a Thermal/Overrides of Stop/Stop
    // duration = 3 under `run` was replaced by the judder's 6 s without a word).
    const auto given = stop_entries_given(in.parameters);
    const bool user_set =
        prm.get_double("Stop duration") != ThermalProblem::default_stop_duration_s ||
        std::find(given.begin(), given.end(), "Stop duration") != given.end();
    if (!user_set)
      prm.set("Stop duration", common::cat(*in.stop_time_s));
  }
  prm.leave_subsection();
  if (in.stop_time_s) {
    // The FE's end time is a whole number of its time steps inside the history.
    prm.enter_subsection("Time stepping");
    const double dt = prm.get_double("Time step");
    if (dt > 0)
      prm.set("End time", common::cat(std::max(dt, std::floor(*in.stop_time_s / dt + 1e-6) * dt)));
    prm.leave_subsection();
  }
  if (in.thermo_mechanical) {
    prm.enter_subsection("Coupling");
    prm.set("Mode", *in.thermo_mechanical ? "thermo-mechanical" : "none");
    prm.leave_subsection();
  }
  if (in.history_weighting) {
    prm.enter_subsection("Coupling");
    prm.set("Pad position weighting", *in.history_weighting ? "history" : "uniform");
    prm.leave_subsection();
  }
}

std::string ThermalStage::parameters_text(const Inputs& in) {
  common::ParameterHandler prm;
  resolve_parameters(in, prm);
  return common::parameters_as_text(prm);
}

ThermalStage::Outputs ThermalStage::run(const Inputs& in) {
  common::ParameterHandler prm;
  resolve_parameters(in, prm);
  {
    // The output folder is replaced as a whole: it must not hold an input (it would be deleted).
    prm.enter_subsection("Mesh");
    const std::filesystem::path mesh = prm.get("File");
    prm.leave_subsection();
    prm.enter_subsection("Stop");
    const std::filesystem::path history = prm.get("History file");
    prm.leave_subsection();
    // Named by its parameter before the mesh is read (the reader would say "file ..." only).
    if (!history.empty())
      common::require_regular_file(history, "Stop/History file");
    common::require_output_holds_no_input(
        in.output, "thermal --output",
        {{"the parameter file", in.parameters.file},
         {"the mesh (--mesh / Mesh/File)", mesh},
         {"the history (--history / Stop/History file)", history}});
  }
  install_mpi_backend(); // (also links the backend into every program that runs the stage)
  common::mpi::ensure_initialized(); // the FE's collective calls start here
  common::OutputFolder out_folder(in.output, "thermal");
  const std::filesystem::path out = out_folder.path();
  require_problem_fits(prm); // a refinement that cannot fit: refused now, not by bad_alloc
  ThermalProblem problem(prm, MPI_COMM_WORLD);
  problem.set_output_folder(out);
  problem.set_final_output_folder(out_folder.final_path()); // the checkpoint's name
  problem.set_quiet(in.quiet);
  problem.set_stop_entries_given(stop_entries_given(in.parameters));
  problem.set_history_origin(in.history_origin);
  Outputs o;
  o.summary = problem.run();
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    common::write_used_parameters(prm, out, "parameters");
  out_folder.commit(); // collective
  o.folder = out_folder.final_path();
  o.dtvT = o.folder / "dtvT.csv";
  return o;
}

} // namespace fe_thermal
