#include "closeloop/synth_command.h"

#include "closeloop/discrepant_truth.h"
#include "closeloop/effect_library.h"
#include "closeloop/measurement_chain.h"
#include "closeloop/run_requirements.h"
#include "closeloop/synthetic_run.h"
#include "closeloop/transducer_gain_offset.h"
#include "common/atomic_file.h"
#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "judder/dtv0_option.h"
#include "judder/judder_parameters.h"
#include "judder/physical_validity.h"

#include "common/parameter_handler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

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
// The settings that make a run the reader (or close-loop) must refuse, checked before the
// stop is simulated, naming the setting.
void require_readable_settings(const MeasurementChain::Options& chain,
                               const SyntheticRun::Options& options,
                               const judder::JudderRunParameters& jp) {
  using common::cat;
  // The run-out rings (and the displacement sensors placed on them) on the friction ring
  // close-loop checks them against (closeloop/run_requirements.h, the same margin).
  const double ri = jp.brake.pad_inner_radius_mm, ro = jp.brake.pad_outer_radius_mm;
  for (const double r : options.runout_radii_mm)
    common::require(r >= ri - friction_ring_margin_mm && r <= ro + friction_ring_margin_mm,
                    cat("Measured run/Run-out radii: radius ", r, " mm is more than ",
                        friction_ring_margin_mm, " mm ", r < ri ? "inside" : "outside",
                        " the friction ring [", ri, ", ", ro,
                        "] mm (Brake/Pad inner radius, Brake/Pad outer radius): off the disc's "
                        "friction face, where the run-out is measured"));
  const double n0 = jp.stop.initial_speed_rpm;
  // The model's stop ends at Stop/Standstill speed and the data tail after it reads 0 rpm: a
  // standstill speed far above 0 made a disc that drops from it to 0 in one sample, a run
  // close-loop refuses to model (require_standstill_speed_fits_run, the same limit).
  common::require(jp.standstill_speed_rpm <= max_standstill_speed_rpm(n0),
                  cat("Stop/Standstill speed = ", jp.standstill_speed_rpm,
                      " rpm would end the synthetic stop while the disc turns (from Stop/Initial "
                      "speed = ",
                      n0,
                      " rpm), and its record would drop from there to 0 rpm in one sample; "
                      "expected at most ",
                      max_standstill_speed_rpm(n0), " rpm (", 100.0 * standstill_speed_fraction,
                      " % of the initial speed, at least the default 1 rpm)"));
  // The reader compares the median of the first 0.1 s (at least 5 samples) with
  // initial_speed_rpm; close-loop decomposes per revolution up to its Close loop/Maximum order
  // (at least 1: 2 (2 + 1) = 6 samples per revolution at the initial speed).
  const double min_rate = std::max(5.0 / 0.1, 6.0 * n0 / 60.0);
  common::require(chain.sample_rate_Hz >= min_rate,
                  cat("Measured run/Sample rate = ", chain.sample_rate_Hz, " Hz is below the ",
                      min_rate,
                      " Hz a measured run needs: the reader compares the first 0.1 s (at least "
                      "5 samples) with the declared initial speed, and close-loop needs at least "
                      "6 samples per revolution (its decomposition up to Close loop/Maximum "
                      "order = 1) at Stop/Initial speed = ",
                      n0, " rpm (", 6.0 * n0 / 60.0,
                      " Hz); at the default Maximum order 3: ", 14.0 * n0 / 60.0, " Hz"));
  // Speed noise beyond half the initial speed: the measured speed is clipped at 0 (no negative
  // speed), which biases its integral by about sigma^2 / (2 n0^2) of the revolutions (12.5 % at
  // half), toward the 25 % the reader allows against the encoder: a signal swamped by noise.
  common::require(chain.noise_speed_rpm <= 0.5 * n0,
                  cat("Measured run/Noise/Speed = ", chain.noise_speed_rpm,
                      " rpm swamps the speed: it exceeds half of Stop/Initial speed = ", n0,
                      " rpm (the speed channel is clipped at 0, so such noise biases the disc's "
                      "revolutions by sigma^2 / (2 n0^2), more than the measured-run reader "
                      "tolerates against the encoder); at most ",
                      0.5 * n0, " rpm"));
  // Dropouts start as a Poisson process of rate lambda, each lasting max(L_exp, dt): the
  // expected fraction of a channel lost is 1 - exp(-lambda E[len]), E[len] = dt + L e^(-dt/L)
  // (E[max(X, dt)] of an exponential X of mean L). Beyond half, the record is mostly gaps: no
  // revolution survives whole and close-loop has nothing to fit.
  if (chain.dropout_rate_per_s > 0) {
    const double dt = 1.0 / chain.sample_rate_Hz, L = chain.dropout_mean_length_s;
    const double mean_len = dt + (L > 0 ? L * std::exp(-dt / L) : 0.0);
    const double lost = 1.0 - std::exp(-chain.dropout_rate_per_s * mean_len);
    common::require(lost <= 0.5,
                    cat("Measured run/Dropouts/Rate = ", chain.dropout_rate_per_s,
                        " 1/s with Mean length = ", L, " s at Sample rate ", chain.sample_rate_Hz,
                        " Hz loses about ", std::round(1000 * lost) / 10,
                        " % of every channel (1 - exp(-rate x mean dropout length)): a record "
                        "that is mostly gaps; expected at most 50 % (lower the rate or the mean "
                        "length)"));
  }
}

// channels.csv is written with `digits` significant digits: time_s must stay strictly
// increasing after that rounding (the reader requires it), which needs the time's resolution
// at the record's end below the sampling interval.
void require_digits_resolve_time(const std::vector<double>& t, int digits, double rate_Hz) {
  using common::cat;
  const auto rounded = [](double x, int d) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", d, x);
    return std::strtod(buf, nullptr);
  };
  const auto resolves = [&](int d) {
    for (std::size_t k = 1; k < t.size(); ++k)
      if (!(rounded(t[k], d) > rounded(t[k - 1], d)))
        return k;
    return std::size_t(0);
  };
  const std::size_t k = resolves(digits);
  if (k == 0)
    return;
  int needed = digits + 1;
  while (needed < 17 && resolves(needed) != 0)
    ++needed;
  throw common::InputError(cat("Measured run/Digits = ", digits,
                               " significant digits cannot hold time_s: the "
                               "samples at t = ",
                               t[k - 1], " s and ", t[k], " s (", 1.0 / rate_Hz,
                               " s apart at Measured run/Sample rate = ", rate_Hz,
                               " Hz) would both be written as ", rounded(t[k], digits),
                               " s, which the measured-run reader refuses (time_s strictly "
                               "increasing); the record of ",
                               t.back() - t.front(), " s needs at least ", needed, " digits"));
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
  if (cl.has("--dtv"))
    judder::require_dtv_option_agrees(prm, cl.value("--dtv"),
                                      common::parameter_source(cl).describe());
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
  require_readable_settings(chain, options, jp);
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

  require_digits_resolve_time(r.run.channels().time_s(), options.digits, chain.sample_rate_Hz);

  common::OutputFolder staged_run(out, "synth"), staged_record(record, "synth --record");
  r.run.write(staged_run.path(), options.digits);
  // Read back what was written: the folder must pass the reader's validation. Its messages
  // name the staging folder, which is gone after an error: they are given the final one's
  // name, and an error says that the synth settings made the run the reader refuses.
  const std::string staged = staged_run.path().string();
  const auto final_name = [&](std::string m) {
    for (std::size_t at = m.find(staged); at != std::string::npos;
         at = m.find(staged, at + out.string().size()))
      m.replace(at, staged.size(), out.string());
    return m;
  };
  std::optional<MeasuredRun> read_back;
  try {
    read_back.emplace(MeasuredRun::read(staged_run.path()));
  } catch (const common::InputError& e) {
    throw common::InputError(
        "the run synth would write to " + out.string() +
        " fails the measured-run reader because of the synth settings (Measured run/..., "
        "Stop/..., the effects" +
        (cl.has("--sensors") ? ", or the --sensors table " + cl.value("--sensors") : "") +
        "; nothing was written): " + final_name(e.what()));
  }
  const MeasuredRun& check = *read_back;

  common::write_used_parameters(prm, staged_record.path(), "parameters");
  common::write_file_atomically(staged_record.path() / "truth.json", [&](std::ostream& os) {
    os << r.record.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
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
  }
  // The reader's findings on the run written are the settings' doing: printed with --quiet too.
  for (const auto& w : check.warnings())
    std::cerr << "[synth] reader: warning: " << final_name(w) << "\n";
  return 0;
}

} // namespace closeloop
