#include "judder/judder_command.h"

#include "judder/dtv0_option.h"

#include "common/command_line.h"
#include "common/errors.h"
#include "common/parameters.h"
#include "judder/judder_stage.h"

#include "common/parameter_handler.h"

#include <iostream>

namespace judder {

namespace {
const char* usage =
    "usage: brake-judder judder [params.prm|.json] [--dtv dtv0.csv] [--dtvT dtvT.csv]\n"
    "                           [--output DIR] [--set \"Section/Entry=value\"]...\n"
    "                           [--print-parameters] [--quiet] [--help]\n\n"
    "Integrates the 8-DOF caliper/pad judder model (paper Eqs. 1-16) over one stop, driven by\n"
    "DTV0 (harmonics or --dtv dtv0.csv) and optionally the thermal table DTV_T (--dtvT).\n"
    "Writes into DIR (default results/judder): timeseries.csv, parameters.prm/.json,\n"
    "summary.json and analysis/ (per-revolution BPV/BTV, order maps, STFT, plots).\n\n"
    "examples:\n"
    "  brake-judder judder --output out/judder                  # the paper's 45 bar / 1200 rpm stop\n"
    "  brake-judder judder --set \"Stop/Line pressure=35\" --output out/35bar\n"
    "  brake-judder judder --dtv meshes/dtv0-example.csv --dtvT out/thermal/dtvT.csv --output out/judder-tm\n"
    "  brake-judder judder --print-parameters > my.prm && brake-judder judder my.prm --output out/mine\n";

} // namespace

int judder_command(const std::vector<std::string>& args) {
  const common::CommandLine cl(args, {"--output", "--set", "--dtv", "--dtvT"},
                               {"--print-parameters", "--help", "--quiet"});
  if (const auto status =
          common::answer_help_or_print_parameters(cl, usage, JudderStage::declare_parameters))
    return *status;
  cl.require_at_most_positional(1, usage);
  cl.require_files({"--dtv", "--dtvT"});
  // The command line onto the stage's inputs: the file and --set give the stage's parameters
  // (the shared Stop and Brake entries among them), --dtv DTV0, --dtvT the thermal table.
  JudderStage::Inputs in;
  in.parameters = common::parameter_source(cl);
  {
    common::ParameterHandler prm;
    common::declare_and_apply(prm, JudderStage::declare_parameters, in.parameters);
    in.stop = common::StopConditions::parse(prm);
    in.brake = common::BrakeGeometry::parse(prm);
    if (cl.has("--dtv"))
      require_dtv_option_agrees(prm, cl.value("--dtv"), in.parameters.describe());
    if (cl.has("--dtvT"))
      require_thermal_table_entry_agrees(prm, cl.value("--dtvT"),
                                         "--dtvT '" + common::printable(cl.value("--dtvT")) + "'",
                                         in.parameters.describe(), "drop --dtvT, or");
  }
  if (cl.has("--dtv"))
    in.dtv0 = common::Dtv0Input::from_file(cl.value("--dtv"));
  if (cl.has("--dtvT"))
    in.thermal_table = std::filesystem::path(cl.value("--dtvT"));
  in.output = cl.value("--output", "results/judder");
  in.quiet = cl.flag("--quiet");
  (void)JudderStage::run(in);
  return 0;
}

void declare_judder_parameters(common::ParameterHandler& prm) {
  JudderStage::declare_parameters(prm);
}

} // namespace judder
