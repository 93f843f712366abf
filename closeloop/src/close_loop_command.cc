#include "closeloop/close_loop_command.h"

#include "closeloop/effect_library.h"
#include "closeloop/effect_ranking.h"
#include "closeloop/forward_model.h"
#include "closeloop/measured_run.h"
#include "closeloop/residuals.h"
#include "closeloop/run_requirements.h"
#include "common/atomic_file.h"
#include "common/child_process.h"
#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "judder/judder_parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace closeloop {

namespace fs = std::filesystem;
using common::cat;

namespace {
const char* usage =
    "usage: brake-judder close-loop <run-folder> [baseline.prm|.json] --output DIR [--fast]\n"
    "                               [--effects a,g,h,i,j] [--set \"Section/Entry=value\"]...\n"
    "                               [--print-parameters] [--quiet]\n\n"
    "Simulates the measured run (brake-dyno-run/1) with the baseline model (the judder\n"
    "parameters of baseline.prm, the run's conditions, its dtv0 and phase), decomposes the\n"
    "residual per channel into per-revolution trend and 1st-3rd order components, fits each\n"
    "candidate effect of the library to it (Levenberg-Marquardt, noise-weighted), ranks them by\n"
    "the information criterion (BIC) and adds the significant ones one at a time. Writes\n"
    "report.md (+ PNG figures when python3/matplotlib is available), summary.json,\n"
    "fitted_effects.prm and the used parameters to DIR. --fast: screening resolution (model at\n"
    "2 kHz, integrator tolerance 1e-5).\n";

struct LoopSettings {
  double min_delta_bic = 10, significance = 3, noise_excess = 0.5;
  int max_effects = 3, max_order = 3;
  double output_rate = 10000, tolerance = 0;
  bool plots = true;
};

void declare(dealii::ParameterHandler& prm) {
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  judder::JudderRunParameters::declare(prm);
  prm.enter_subsection("Close loop");
  prm.declare_entry("Minimum delta BIC", "10", Double(0, 1e9),
                    "[-] an effect is added only if it lowers the BIC (n ln(RSS/n) + k ln n on "
                    "the weighted feature vector) by more than this (10: very strong evidence)");
  prm.declare_entry("Significance", "3", Double(0, 100),
                    "[sigma] ... and a fitted parameter lies more than this many standard "
                    "deviations from its neutral value");
  prm.declare_entry("Maximum effects", "3", Integer(0, 10), "[-] effects added at most");
  prm.declare_entry("Noise excess", "0.5", Double(0, 100),
                    "[-] residual feature excess sqrt(mean(z^2) - 1) below which the residual is "
                    "called noise");
  prm.declare_entry("Maximum order", "3", Integer(1, 10),
                    "[-] orders 1..N of the per-revolution decomposition");
  prm.declare_entry("Model output rate", "10000", Double(100, 1e6),
                    "[Hz] judder output rate of the forward model (--fast: max(2000, the run's "
                    "sample rate))");
  prm.declare_entry("Relative tolerance", "0", Double(0, 1),
                    "[-] judder integrator tolerance of the forward model, also with --fast; 0: "
                    "Integrator/Relative tolerance (--fast: 1e-5)");
  prm.declare_entry("Plots", "true", Bool(),
                    "[-] draw the report's PNG figures with closeloop/scripts/plot_close_loop.py "
                    "(python3 + matplotlib); the report is written without them otherwise");
  prm.leave_subsection();
}

LoopSettings settings(dealii::ParameterHandler& prm) {
  LoopSettings s;
  prm.enter_subsection("Close loop");
  s.min_delta_bic = prm.get_double("Minimum delta BIC");
  s.significance = prm.get_double("Significance");
  s.max_effects = prm.get_integer("Maximum effects");
  s.noise_excess = prm.get_double("Noise excess");
  s.max_order = prm.get_integer("Maximum order");
  s.output_rate = prm.get_double("Model output rate");
  s.tolerance = prm.get_double("Relative tolerance");
  s.plots = prm.get_bool("Plots");
  prm.leave_subsection();
  return s;
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!common::trim(item).empty())
      out.push_back(common::trim(item));
  return out;
}

std::string fmt(double x, int digits = 4) {
  if (!std::isfinite(x))
    return std::isnan(x) ? "-" : "inf";
  std::ostringstream os;
  os << std::setprecision(digits) << x;
  return os.str();
}

nlohmann::json errors_json(const RunErrors& e) {
  nlohmann::json j;
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  for (const auto& c : e.channels)
    j["channels"][c.channel] = {{"rms", num(c.rms)},
                                {"range", num(c.range)},
                                {"nrmse", num(c.nrmse)},
                                {"excess_nrmse", num(c.excess_nrmse)},
                                {"noise_std", num(c.noise_std)},
                                {"max_abs", num(c.max_abs)},
                                {"n_samples", c.n_samples}};
  j["max_bpv_measured_bar"] = num(e.max_bpv_measured_bar);
  j["max_bpv_simulated_bar"] = num(e.max_bpv_simulated_bar);
  j["max_bpv_error_bar"] = num(e.max_bpv_error_bar);
  j["max_btv_measured_Nm"] = num(e.max_btv_measured_Nm);
  j["max_btv_simulated_Nm"] = num(e.max_btv_simulated_Nm);
  j["max_btv_error_Nm"] = num(e.max_btv_error_Nm);
  j["temperature_rms_error_C"] = num(e.temperature_rms_error_C);
  j["temperature_max_error_C"] = num(e.temperature_max_error_C);
  j["feature_excess"] = e.feature_excess;
  j["weighted_rss"] = e.weighted_rss;
  return j;
}

nlohmann::json fit_json(const EffectFit& f) {
  nlohmann::json j;
  j["effect"] = f.effect;
  const EffectEntry* entry = find_effect_entry(f.effect);
  j["letter"] = entry ? entry->letter : "";
  for (std::size_t i = 0; i < f.parameters.size(); ++i) {
    const auto& p = f.parameters[i];
    j["parameters"][p.name] = {
        {"value", p.value},
        {"sigma", std::isfinite(f.sigma[i]) ? nlohmann::json(f.sigma[i]) : nlohmann::json()},
        {"unit", p.unit},
        {"neutral", p.neutral},
        {"lower", p.lower},
        {"upper", p.upper}};
  }
  j["rss_before"] = f.rss_before;
  j["rss_after"] = f.rss_after;
  j["explained_fraction"] = f.explained_fraction;
  j["delta_bic"] = f.delta_bic;
  j["significant"] = f.significant;
  j["n_features"] = f.n_features;
  j["n_evaluations"] = f.n_evaluations;
  j["reduction_by_channel"] = f.reduction_by_channel;
  return j;
}

fs::path plot_script() {
  const fs::path here(__FILE__);
  return here.is_absolute() ? here.parent_path().parent_path() / "scripts" / "plot_close_loop.py"
                            : fs::path();
}

// The series the figures draw: measured, simulated before and after, at most ~20000 rows.
void write_series(const fs::path& file,
                  const MeasuredRun& run,
                  const std::vector<std::string>& channels,
                  const ChannelTable& before,
                  const ChannelTable& after) {
  const auto& t = run.channels().time_s();
  const std::size_t stride = std::max<std::size_t>(1, t.size() / 20000 + 1);
  std::vector<std::string> header = {"time_s", "angle_deg"};
  for (const auto& c : channels)
    for (const char* s : {"measured", "before", "after"})
      header.push_back(c + ":" + s);
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < t.size(); k += stride) {
    std::vector<double> row = {t[k], run.disc_angle_deg()[k]};
    for (const auto& c : channels) {
      row.push_back(run.channels().values(c)[k]);
      row.push_back(before.values(c)[k]);
      row.push_back(after.values(c)[k]);
    }
    rows.push_back(std::move(row));
  }
  common::write_csv(file, header, rows,
                    {"close-loop: measured and simulated channels (before: baseline; after: with "
                     "the added effects)"},
                    8);
}

// Per segment and component: the residual features before and after (unweighted and in noise
// units), for the envelope figures.
void write_features(const fs::path& file,
                    const ResidualFeatures& f,
                    const Eigen::VectorXd& r0,
                    const Eigen::VectorXd& r1) {
  std::vector<std::vector<double>> rows;
  const Eigen::VectorXd& s = f.feature_sigma();
  for (std::size_t i = 0; i < f.labels().size(); ++i) {
    const auto& l = f.labels()[i];
    rows.push_back({static_cast<double>(l.channel), f.segment_time_s()[l.segment],
                    f.segment_speed_rpm()[l.segment], static_cast<double>(l.component),
                    f.segment_is_revolution(l.segment) ? 1.0 : 0.0, r0(i), r1(i), s(i)});
  }
  std::vector<std::string> comments = {"residual features: component 0 trend, 2n-1 / 2n the cos / "
                                       "sin coefficients of order n; channel index into:"};
  for (std::size_t c = 0; c < f.channels().size(); ++c)
    comments.push_back(cat("channel ", c, " = ", f.channels()[c]));
  common::write_csv(
      file,
      {"channel", "time_s", "speed_rpm", "component", "revolution", "before", "after", "sigma"},
      rows, comments, 8);
}
} // namespace

int close_loop_command(const std::vector<std::string>& args) {
  const auto wall0 = std::chrono::steady_clock::now();
  const common::CommandLine cl(args, {"--output", "--set", "--effects"},
                               {"--fast", "--print-parameters", "--help", "--quiet"});
  if (cl.flag("--help")) {
    std::cout << usage;
    return 0;
  }
  dealii::ParameterHandler prm;
  declare(prm);
  if (cl.flag("--print-parameters")) {
    common::print_default_parameters(prm, std::cout);
    return 0;
  }
  cl.require_at_most_positional(2, usage);
  common::require(!cl.positional().empty(),
                  std::string("close-loop: the run folder is required\n\n") + usage);
  common::require(cl.has("--output"),
                  std::string("close-loop: --output DIR is required\n\n") + usage);
  const fs::path run_dir = cl.positional()[0];
  common::require(fs::is_directory(run_dir), "close-loop: run folder '" + run_dir.string() +
                                                 "' does not exist or is not a "
                                                 "folder");
  if (cl.positional().size() == 2)
    common::parse_parameter_file(prm, cl.positional()[1]);
  common::apply_overrides(prm, cl.values("--set"));
  prm.enter_subsection("Output");
  prm.set("Quiet", "true");
  prm.set("Write analysis", "false");
  prm.leave_subsection();
  const bool quiet = cl.flag("--quiet");
  auto log = [&](const std::string& s) {
    if (!quiet)
      std::cerr << "[close-loop] " << s << "\n";
  };

  const judder::JudderRunParameters jp = judder::JudderRunParameters::parse(prm);
  const LoopSettings ls = settings(prm);
  // Candidates (validated before any long computation).
  dealii::ParameterHandler eprm;
  declare_effect_parameters(eprm);
  const std::vector<std::string> selection =
      cl.has("--effects") ? split_list(cl.value("--effects")) : std::vector<std::string>{};
  common::require(!cl.has("--effects") || !selection.empty(),
                  "close-loop: --effects '" + cl.value("--effects") + "' names no effect");
  std::vector<std::shared_ptr<Effect>> candidates = make_effects(eprm, jp, selection);

  const MeasuredRun run = MeasuredRun::read(run_dir);
  require_usable_for_close_loop(run, run_dir, ls.max_order);
  for (const auto& w : run.warnings())
    log("reader: warning: " + w);
  common::require_output_outside(run_dir, cl.value("--output"), "close-loop --output", "the run");
  common::OutputFolder out_folder(cl.value("--output"), "close-loop");
  const fs::path out = out_folder.path();

  ForwardModel::Options fo = cl.flag("--fast")
                                 ? ForwardModel::Options::fast(run.conditions().sample_rate_Hz)
                                 : ForwardModel::Options{};
  if (!cl.flag("--fast"))
    fo.model_output_rate_Hz = ls.output_rate;
  if (ls.tolerance > 0 || !cl.flag("--fast")) // a tolerance set explicitly applies to --fast too
    fo.relative_tolerance = ls.tolerance;
  ForwardModel fm = ForwardModel::for_run(run, jp, fo);
  std::vector<std::string> not_tested = run.missing_information();
  if (run.angle_source() == AngleSource::unknown) {
    const double a0 = fm.estimate_phase(run);
    log(cat("phase estimated from the pressure's 2nd order: a(0) = ", a0, " deg"));
    not_tested.push_back(cat("phase estimated from the pressure's 2nd order (a(0) = ", fmt(a0, 5),
                             " deg): a 1st-order effect's phase is relative to it"));
  }
  ForwardModel::Details details;
  const ChannelTable sim0 = fm.simulate_run({}, &details);
  for (const auto& n : details.notes)
    not_tested.push_back(n);

  ResidualFeatures::Options ro;
  ro.max_order = ls.max_order;
  ResidualFeatures features(run, ro);
  for (const auto& c : features.restrict_to(sim0))
    not_tested.push_back("channel " + c + " not compared: the forward model does not simulate it");
  features.noise_from(sim0);
  log(cat("baseline simulated (", fm.n_judder_runs(), " judder run), ", features.n_features(),
          " residual features on ", features.channels().size(), " channels"));
  // Candidates whose channels the run does not have cannot be tested.
  std::vector<std::shared_ptr<Effect>> testable;
  for (const auto& e : candidates) {
    bool seen = false;
    for (const auto& c : e->affected_channels())
      for (const auto& have : features.channels())
        if (c == have || (c.back() == '*' && have.rfind(c.substr(0, c.size() - 1), 0) == 0))
          seen = true;
    if (seen)
      testable.push_back(e);
    else {
      std::string chans;
      for (const auto& c : e->affected_channels())
        chans += (chans.empty() ? "" : ", ") + c;
      not_tested.push_back("effect " + e->name() +
                           " not tested: the run has none of its channels (" + chans + ")");
    }
  }

  EffectRanking::Options rk;
  rk.min_delta_bic = ls.min_delta_bic;
  rk.max_effects = ls.max_effects;
  rk.noise_excess = ls.noise_excess;
  rk.fit.significance_sigmas = ls.significance;
  const EffectRanking ranking(fm, features, rk);
  const LoopResult result = ranking.run(testable, log);
  const ChannelTable sim1 = fm.simulate_run(result.added);
  const RunErrors e0 = compute_errors(features, sim0), e1 = compute_errors(features, sim1);
  log(result.verdict);

  // ---- outputs -----------------------------------------------------------------------------
  fs::create_directories(out);
  common::write_used_parameters(prm, out, "parameters");
  common::write_file_atomically(out / "fitted_effects.prm", [&](std::ostream& os) {
    os << "# close-loop: the effects added to the baseline, at their fitted values\n"
       << "# (brake-judder synth and close-loop accept this file)\n"
       << effects_as_prm(result.added);
  });
  write_series(out / "channels_before_after.csv", run, features.channels(), sim0, sim1);
  write_features(out / "residual_features.csv", features, features.residual(sim0),
                 features.residual(sim1));

  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  nlohmann::json sj;
  sj["format"] = "brake-judder-close-loop/1";
  sj["run"] = run_dir.string();
  sj["run_name"] = run.conditions().name;
  sj["fast"] = cl.flag("--fast");
  sj["verdict"] = result.verdict;
  sj["signature_before"] = result.signature_before.text;
  sj["signature_after"] = result.signature_after.text;
  sj["excess_before"] = result.excess_before;
  sj["excess_after"] = result.excess_after;
  sj["n_features"] = features.n_features();
  sj["channels"] = features.channels();
  sj["noise_std"] = features.noise_std();
  sj["not_tested"] = not_tested;
  sj["judder_runs"] = fm.n_judder_runs();
  sj["wall_time_s"] = wall;
  sj["errors_before"] = errors_json(e0);
  sj["errors_after"] = errors_json(e1);
  nlohmann::json added = nlohmann::json::array();
  for (const auto& f : result.added_fits)
    added.push_back(fit_json(f));
  sj["added"] = added;
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : result.steps) {
    nlohmann::json js;
    js["added"] = s.added ? nlohmann::json(s.added_effect) : nlohmann::json();
    for (const auto& f : s.candidates)
      js["ranking"].push_back(fit_json(f));
    steps.push_back(js);
  }
  sj["steps"] = steps;

  // Figures (python + matplotlib) from the files written so far; the report says when they
  // could not be drawn.
  sj["figures"] = false;
  common::write_file_atomically(out / "summary.json",
                                [&](std::ostream& os) { os << sj.dump(2) << "\n"; });
  bool have_plots = false;
  std::string plot_note;
  if (ls.plots) {
    const fs::path script = plot_script();
    std::error_code ec;
    if (script.empty() || !fs::exists(script, ec)) {
      plot_note = "figures not drawn: plot script " + script.string() + " not found";
    } else {
      have_plots = common::run_plot_script(script, {out.string()}, out / "plot.log") &&
                   fs::exists(out / "measured_vs_simulated.png", ec);
      if (!have_plots)
        plot_note = "figures not drawn: python3/matplotlib failed or is absent (see plot.log); "
                    "the numbers below are complete";
    }
  } else {
    plot_note = "figures not drawn (Close loop/Plots = false)";
  }
  sj["figures"] = have_plots;

  std::ostringstream md;
  md << "# Close-loop report: " << run.conditions().name << "\n\n"
     << "Run `" << run_dir.string() << "`: " << fmt(run.conditions().initial_speed_rpm) << " rpm, "
     << fmt(run.conditions().line_pressure_bar) << " bar, "
     << fmt(run.conditions().initial_disc_temperature_C) << " C, " << run.channels().n_samples()
     << " samples; phase from " << to_string(run.angle_source())
     << ". Forward model: " << (cl.flag("--fast") ? "fast (screening)" : "default")
     << " resolution, " << fm.n_judder_runs() << " judder runs, " << fmt(wall, 3) << " s wall.\n\n"
     << "**Verdict: " << result.verdict << ".**\n\n";
  md << "## Residual of the baseline\n\n"
     << "Feature excess (model error in noise units, 0 = noise only): " << fmt(result.excess_before)
     << " before, " << fmt(result.excess_after) << " after.\n\n"
     << "Signature before: " << result.signature_before.text << ".\n\n"
     << "Signature after: " << result.signature_after.text << ".\n\n";
  md << "Channels compared (noise std estimated from the data): ";
  for (const auto& [c, s] : features.noise_std())
    md << "`" << c << "` " << fmt(s, 3) << "; ";
  md << "\n\n";
  if (!not_tested.empty()) {
    md << "## What could not be tested\n\n";
    for (const auto& s : not_tested)
      md << "- " << s << "\n";
    md << "\n";
  }
  md << "## Ranking\n\n";
  for (std::size_t i = 0; i < result.steps.size(); ++i) {
    const auto& s = result.steps[i];
    md << "Step " << i + 1 << (s.added ? " (added: " + s.added_effect + ")" : " (nothing added)")
       << "\n\n| rank | effect | fitted parameters (± 1 sigma) | explained | delta BIC | "
          "significant |\n|---|---|---|---|---|---|\n";
    for (std::size_t r = 0; r < s.candidates.size(); ++r) {
      const auto& f = s.candidates[r];
      const EffectEntry* entry = find_effect_entry(f.effect);
      std::string ps;
      for (std::size_t j = 0; j < f.parameters.size(); ++j)
        ps += (j ? "; " : "") + f.parameters[j].name + " = " + fmt(f.parameters[j].value) + " ± " +
              fmt(f.sigma[j], 2) + " " + f.parameters[j].unit;
      md << "| " << r + 1 << " | (" << (entry ? entry->letter : "?") << ") " << f.effect << " | "
         << ps << " | " << fmt(100 * f.explained_fraction, 3) << " % | " << fmt(f.delta_bic)
         << " | " << (f.significant ? "yes" : "no") << " |\n";
    }
    md << "\n";
  }
  md << "Criterion: BIC = n ln(RSS/n) + k ln n on the n = " << features.n_features()
     << " noise-weighted residual features; an effect is added when it lowers the BIC by more "
     << "than " << fmt(ls.min_delta_bic) << " and a parameter lies more than "
     << fmt(ls.significance) << " sigma from its neutral value.\n\n";
  md << "## Errors before and after\n\n| channel | NRMSE before | NRMSE after | excess NRMSE "
        "before | excess NRMSE after | noise std |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < e0.channels.size(); ++i)
    md << "| `" << e0.channels[i].channel << "` | " << fmt(e0.channels[i].nrmse, 3) << " | "
       << fmt(e1.channels[i].nrmse, 3) << " | " << fmt(e0.channels[i].excess_nrmse, 3) << " | "
       << fmt(e1.channels[i].excess_nrmse, 3) << " | " << fmt(e0.channels[i].noise_std, 3)
       << " |\n";
  md << "\n| quantity | measured | before | after |\n|---|---|---|---|\n"
     << "| max BPV (per-revolution peak-to-peak) [bar] | " << fmt(e0.max_bpv_measured_bar) << " | "
     << fmt(e0.max_bpv_simulated_bar) << " | " << fmt(e1.max_bpv_simulated_bar)
     << " |\n| max BTV [N m] | " << fmt(e0.max_btv_measured_Nm) << " | "
     << fmt(e0.max_btv_simulated_Nm) << " | " << fmt(e1.max_btv_simulated_Nm) << " |\n"
     << "| temperature RMS error [C] | - | " << fmt(e0.temperature_rms_error_C) << " | "
     << fmt(e1.temperature_rms_error_C) << " |\n\n"
     << "NRMSE = RMS(measured - simulated) / measured range (0.5-99.5 % quantiles); excess "
        "NRMSE removes the estimated noise variance. The measured BPV/BTV include the noise's "
        "peak-to-peak.\n\n";
  md << "## Figures\n\n";
  if (have_plots)
    md << "![measured vs simulated](measured_vs_simulated.png)\n\n"
       << "![residuals before and after](residuals.png)\n\n"
       << "![order envelopes of the residual](residual_orders.png)\n\n";
  else
    md << plot_note << ".\n\n";
  md << "Data: `channels_before_after.csv`, `residual_features.csv`, `summary.json`; fitted "
        "effects: `fitted_effects.prm`.\n";
  common::write_file_atomically(out / "summary.json",
                                [&](std::ostream& os) { os << sj.dump(2) << "\n"; });
  common::write_file_atomically(out / "report.md", [&](std::ostream& os) { os << md.str(); });
  out_folder.commit();
  if (!quiet)
    std::cout << result.verdict << "\n";
  return 0;
}

} // namespace closeloop
