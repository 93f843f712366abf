#include "closeloop/synth_command.h"

#include "closeloop/discrepant_truth.h"
#include "closeloop/effect_library.h"
#include "closeloop/synthetic_run.h"
#include "closeloop/transducer_gain_offset.h"
#include "common/atomic_file.h"
#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "judder/judder_parameters.h"
#include "judder/physical_validity.h"

#include "common/parameter_handler.h"

#include <iostream>

namespace closeloop {

namespace {
const char* usage =
    "usage: brake-judder synth [synth.prm|.json] --output RUN_DIR [--dtv dtv0.csv]\n"
    "                          [--dtvT dtvT.csv] [--sensors sensors.csv] [--record DIR]\n"
    "                          [--set \"Section/Entry=value\"]... [--print-parameters] "
    "[--quiet]\n\n"
    "Simulates one stop with the 8-DOF judder model (all judder parameters apply; DTV0 from\n"
    "harmonics or --dtv, DTV_T from --dtvT; thermocouples from the disc-thermal surrogate, or\n"
    "temperatures and displacements from the thermal stage's virtual sensors --sensors) and\n"
    "writes it as a measured run in the format\n"
    "brake-dyno-run/1 (run.json, channels.csv, dtv0.csv) with measurement artefacts: sampling\n"
    "with jitter, noise, transducer gain/offset, dropouts, omitted channels, the data tail\n"
    "after standstill. The ground truth (parameters.prm/.json, truth.json and the true signals\n"
    "at the sampling instants, truth_channels.csv) goes into the record folder (default\n"
    "RUN_DIR.synth), never into the run folder itself.\n\n"
    "examples:\n"
    "  brake-judder synth --output out/synthetic-run            # truth in out/synthetic-run.synth\n"
    "  brake-judder synth --set \"Discrepant truth/Seed=3\" --output out/other-rig   # a rig unlike the defaults\n"
    "  brake-judder synth closeloop/examples/synthetic-stop-45bar-1200rpm.prm --dtvT out/thermal/dtvT.csv --output out/tm-run\n";

void declare(common::ParameterHandler& prm) {
  judder::JudderRunParameters::declare(prm);
  MeasurementChain::Options::declare_parameters(prm);
  SyntheticRun::Options::declare_parameters(prm);
  DiscrepantTruth::Options::declare_parameters(prm);
  declare_effect_parameters(prm);
}
} // namespace

void declare_synth_parameters(common::ParameterHandler& prm) {
  declare(prm);
}

int synth_command(const std::vector<std::string>& args) {
  const common::CommandLine cl(args,
                               {"--output", "--set", "--dtv", "--dtvT", "--sensors", "--record"},
                               {"--print-parameters", "--help", "--quiet"});
  if (const auto status = common::answer_help_or_print_parameters(cl, usage, declare))
    return *status;
  cl.require_at_most_positional(1, usage);
  cl.require_files({"--dtv", "--dtvT", "--sensors"});
  common::require(cl.has("--output"),
                  std::string("synth: --output RUN_DIR is required\n\n") + usage);
  common::ParameterHandler prm;
  common::declare_and_apply(prm, declare, common::parameter_source(cl));
  prm.enter_subsection("Excitation");
  if (cl.has("--dtv")) {
    prm.set("DTV0 source", "file");
    prm.set("DTV0 file", cl.value("--dtv"));
  }
  if (cl.has("--dtvT"))
    prm.set("Thermal table", cl.value("--dtvT"));
  prm.leave_subsection();
  prm.enter_subsection("Output");
  if (cl.flag("--quiet"))
    prm.set("Quiet", "true");
  prm.set("Write analysis", "false"); // the synth writes a run folder, not a judder analysis
  prm.leave_subsection();

  judder::JudderRunParameters jp = judder::JudderRunParameters::parse(prm);
  std::filesystem::path out = std::filesystem::path(cl.value("--output")).lexically_normal();
  if (out.filename().empty())
    out = out.parent_path();
  const std::filesystem::path record = cl.has("--record")
                                           ? std::filesystem::path(cl.value("--record"))
                                           : std::filesystem::path(out.string() + ".synth");
  common::require_output_outside(out, record, "synth --record", "the run folder (--output)");
  {
    // Both output folders are replaced as a whole: neither may hold an input.
    const std::vector<common::CommandInput> inputs = {
        {"the parameter file", common::parameter_source(cl).file},
        {"the DTV0 file (--dtv / Excitation/DTV0 file)",
         jp.dtv0_source == "file" ? std::filesystem::path(jp.dtv0_file) : std::filesystem::path()},
        {"the thermal table (--dtvT / Excitation/Thermal table)", jp.thermal_file},
        {"--sensors", cl.has("--sensors") ? cl.value("--sensors") : std::string()}};
    common::require_output_holds_no_input(out, "synth --output", inputs);
    common::require_output_holds_no_input(record, "synth --record", inputs);
  }
  const auto chain = MeasurementChain::Options::from_parameters(prm);
  auto options = SyntheticRun::Options::from_parameters(prm);
  // A truth that differs from the baseline the way a real rig does (off by default).
  const DiscrepantTruth discrepant(DiscrepantTruth::Options::from_parameters(prm));
  const nlohmann::json discrepant_record = discrepant.apply(jp);
  options.declare_inertia = discrepant.declare_inertia();
  // Every effect of the library, each at its parameters (neutral by default: identity).
  std::vector<std::shared_ptr<Effect>> effects = make_effects(prm, jp, {}, true);
  SyntheticRun synth(jp, options, chain, effects);
  if (cl.has("--sensors"))
    synth.set_virtual_sensors(common::read_csv(cl.value("--sensors")));
  SyntheticRun::Result r = synth.generate();
  for (const auto& w : r.warnings)
    std::cerr << "[synth] warning: " << w << "\n";
  judder::require_physical_results(r.model.series, jp); // a negative pressure is no measurement
  r.record["discrepant_truth"] = discrepant_record;

  common::OutputFolder staged_run(out, "synth"), staged_record(record, "synth --record");
  r.run.write(staged_run.path(), options.digits);
  // Read back what was written: the folder must pass the reader's validation.
  const MeasuredRun check = MeasuredRun::read(staged_run.path());

  common::write_used_parameters(prm, staged_record.path(), "parameters");
  common::write_file_atomically(staged_record.path() / "truth.json",
                                [&](std::ostream& os) { os << r.record.dump(2) << "\n"; });
  {
    std::vector<std::string> header = {"time_s"};
    for (const auto& n : r.truth.names())
      header.push_back(n);
    std::vector<std::vector<double>> rows(r.truth.n_samples());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      rows[k].push_back(r.truth.time_s()[k]);
      for (const auto& n : r.truth.names())
        rows[k].push_back(r.truth.values(n)[k]);
    }
    common::write_csv(staged_record.path() / "truth_channels.csv", header, rows,
                      common::CsvMetadata({"true signals at the sampling instants of channels.csv "
                                           "(before transducer effects, noise, dropouts and "
                                           "omissions)"}),
                      10);
  }
  staged_run.commit();
  staged_record.commit();
  if (!jp.quiet) {
    std::cerr << "[synth] wrote " << out.string() << " (" << check.channels().n_samples()
              << " samples, " << check.channels().n_channels() + 1 << " columns, stop at "
              << r.model.stop_time_s << " s); ground truth in " << record.string() << "\n";
    for (const auto& w : check.warnings())
      std::cerr << "[synth] reader: warning: " << w << "\n";
  }
  return 0;
}

} // namespace closeloop
