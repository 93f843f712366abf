#include "closeloop/close_loop_command.h"

#include "closeloop/campaign.h"
#include "closeloop/effect_library.h"
#include "closeloop/forward_model.h"
#include "closeloop/measured_run.h"
#include "closeloop/model_search.h"
#include "closeloop/residuals.h"
#include "closeloop/rig_calibration.h"
#include "closeloop/run_requirements.h"
#include "closeloop/thermo_mechanical_dtv.h"
#include "common/atomic_file.h"
#include "common/child_process.h"
#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "common/script_path.h"
#include "common/text.h"
#include "common/thermal_dtv_table.h"
#include "judder/judder_parameters.h"

#include "common/parameter_handler.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace closeloop {

namespace fs = std::filesystem;
using common::cat;

namespace {
const char* usage =
    "usage: brake-judder close-loop <run-folder> [<run-folder> ...] [baseline.prm|.json]\n"
    "                               --output DIR [--fast] [--effects a,g,h,i,j]\n"
    "                               [--set \"Section/Entry=value\"]... [--print-parameters]\n"
    "                               [--print-priors] [--quiet]\n\n"
    "Holds the model against measured runs (brake-dyno-run/1) and finds what it misses. The\n"
    "measured kinematics (disc angle and speed) drive the judder model, so it cannot drift in\n"
    "phase against the data. First the baseline is calibrated to the rig (friction curve,\n"
    "caliper stiffness, inertia if run.json does not declare it); then every candidate effect of\n"
    "the library is fitted to what the calibration cannot explain, and one is added only if it is\n"
    "identifiable, significant, physically plausible and predicts held-out revolutions better.\n"
    "Several run folders form a campaign: rig parameters are shared, per-stop ones per run.\n"
    "Writes report.md (+ PNG figures when python3/matplotlib is available), summary.json,\n"
    "calibrated_baseline.prm, fitted_effects.prm and the used parameters to DIR. --fast:\n"
    "screening resolution (model at 2 kHz, integrator tolerance 1e-5). --print-priors: every\n"
    "calibrated and candidate parameter with its search box, physical range and source.\n\n"
    "examples:\n"
    "  brake-judder close-loop closeloop/examples/synthetic-stop-45bar-1200rpm --output out/loop --fast\n"
    "  brake-judder close-loop run-300rpm run-450rpm run-hot --output out/campaign   # one rig, three stops\n"
    "  brake-judder close-loop my-run --effects a,g --output out/loop-ag             # two candidates only\n"
    "  brake-judder close-loop --print-priors                   # what is calibrated and fitted, with ranges\n";

struct LoopSettings {
  ModelSearch::Options search;
  int max_order = 3, validation_windows = 16;
  double output_rate = 10000, tolerance = 0;
  bool plots = true, measured_kinematics = true;
  double knot_spacing_s = 0.1, balance_block_s = 0.2;
  double fe_reference_um = 1.3, fe_reference_dtv0_um = 46, fe_reference_energy_J = 269e3;
};

void declare(common::ParameterHandler& prm) {
  using common::Patterns::Bool;
  using common::Patterns::Double;
  using common::Patterns::Integer;
  judder::JudderRunParameters::declare(prm);
  prm.enter_subsection("Close loop");
  prm.declare_entry("Minimum delta BIC", "10", Double(0, 1e9),
                    "[-] an effect is added only if it lowers the BIC (n ln(RSS/n) + k ln n on "
                    "the weighted features of the fit windows) by more than this (10: very "
                    "strong evidence)");
  prm.declare_entry("Significance", "3", Double(0, 100),
                    "[sigma] ... and a fitted magnitude lies more than this many (cluster-robust) "
                    "standard deviations from its neutral value");
  prm.declare_entry("Maximum effects", "3", Integer(0, 10), "[-] effects added at most");
  prm.declare_entry("Noise excess", "0.5", Double(0, 100),
                    "[-] residual feature excess sqrt(mean(z^2) - 1) below which the residual is "
                    "called noise");
  prm.declare_entry("Minimum own signature", "0.2", Double(0, 1),
                    "[-] a candidate with less than this share of its sensitivity outside the "
                    "calibration's (and the added effects') is not identifiable from the runs");
  prm.declare_entry("Held-out margin", "2", Double(0, 100),
                    "[-] the held-out weighted RSS must fall by more than this times the "
                    "candidate's parameter count (in units of the held-out reduced chi^2)");
  prm.declare_entry("Validation windows", "16", Integer(2, 200),
                    "[-] equal time windows of each run: the clusters of the robust "
                    "uncertainty (the fit and held-out sets alternate segment by segment)");
  prm.declare_entry("Calibrate friction curve", "true", Bool(),
                    "[-] fit the rig's friction curve (level, asymptote, velocity scale, "
                    "curvature of the magic formula) before the search");
  prm.declare_entry("Calibrate caliper stiffness", "true", Bool(),
                    "[-] fit the inner (piston-caliper) and outer (pad-finger) path stiffness "
                    "scales before the search");
  prm.declare_entry("Calibrate inertia", "true", Bool(),
                    "[-] fit the rotating inertia of runs whose run.json does not declare "
                    "inertia_kgm2 (a declared inertia is taken as known)");
  prm.declare_entry("Calibrate angle offset", "true", Bool(),
                    "[-] fit each run's angle reference against dtv0.csv's (encoder zero, the "
                    "half count a truncating encoder lags)");
  prm.declare_entry("Measured kinematics", "true", Bool(),
                    "[-] drive the judder model with the run's measured disc angle and speed "
                    "(false: the model's own speed decay, which drifts in phase when the "
                    "friction level differs)");
  prm.declare_entry("Kinematics knot spacing", "0.1", Double(1e-3, 10),
                    "[s] knot spacing of the least-squares spline of the measured angle");
  prm.declare_entry("Speed balance block", "0.2", Double(1e-3, 10),
                    "[s] block length of the speed balance (measured torque against -I "
                    "domega/dt)");
  prm.declare_entry("Maximum order", "3", Integer(1, 10),
                    "[-] orders 1..N of the per-revolution decomposition");
  prm.declare_entry("Model output rate", "10000", Double(100, 1e6),
                    "[Hz] judder output rate of the forward model (--fast: max(2000, the run's "
                    "sample rate))");
  prm.declare_entry("Relative tolerance", "0", Double(0, 1),
                    "[-] judder integrator tolerance of the forward model, also with --fast; 0: "
                    "Integrator/Relative tolerance (--fast: 1e-5)");
  prm.declare_entry("FE reference DTV_T amplitude", "1.3", Double(0, 1e3),
                    "[um] 2nd-order DTV_T amplitude (half peak-to-peak) at the end of the FE "
                    "stage's default T-M stop (docs/fe_thermal.md: 2.6 um peak-to-peak at 45 bar, "
                    "1200 rpm, DTV0 2:46:0); the report scales it to a run's conditions beside a "
                    "fitted effect (a)");
  prm.declare_entry("FE reference DTV0 amplitude", "46", Double(1e-3, 1e4),
                    "[um] 2nd-order DTV0 amplitude of that FE run");
  prm.declare_entry("FE reference energy", "269e3", Double(1, 1e9),
                    "[J] kinetic energy of that FE run's stop");
  prm.declare_entry("Plots", "true", Bool(),
                    "[-] draw the report's PNG figures with closeloop/scripts/plot_close_loop.py "
                    "(python3 + matplotlib); the report is written without them otherwise");
  prm.leave_subsection();
}

LoopSettings settings(common::ParameterHandler& prm) {
  LoopSettings s;
  prm.enter_subsection("Close loop");
  s.search.min_delta_bic = prm.get_double("Minimum delta BIC");
  s.search.significance = prm.get_double("Significance");
  s.search.max_effects = prm.get_integer("Maximum effects");
  s.search.noise_excess = prm.get_double("Noise excess");
  s.search.min_own_signature = prm.get_double("Minimum own signature");
  s.search.held_out_margin = prm.get_double("Held-out margin");
  s.search.calibrate_friction = prm.get_bool("Calibrate friction curve");
  s.search.calibrate_stiffness = prm.get_bool("Calibrate caliper stiffness");
  s.search.calibrate_inertia = prm.get_bool("Calibrate inertia");
  s.search.calibrate_angle = prm.get_bool("Calibrate angle offset");
  s.validation_windows = prm.get_integer("Validation windows");
  s.measured_kinematics = prm.get_bool("Measured kinematics");
  s.knot_spacing_s = prm.get_double("Kinematics knot spacing");
  s.balance_block_s = prm.get_double("Speed balance block");
  s.max_order = prm.get_integer("Maximum order");
  s.output_rate = prm.get_double("Model output rate");
  s.tolerance = prm.get_double("Relative tolerance");
  s.fe_reference_um = prm.get_double("FE reference DTV_T amplitude");
  s.fe_reference_dtv0_um = prm.get_double("FE reference DTV0 amplitude");
  s.fe_reference_energy_J = prm.get_double("FE reference energy");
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

nlohmann::json num(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
}

nlohmann::json errors_json(const RunErrors& e) {
  nlohmann::json j;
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

nlohmann::json fold_errors_json(const FoldErrors& e) {
  return {{"all", errors_json(e.all)},
          {"fit", errors_json(e.fit)},
          {"held_out", errors_json(e.held_out)}};
}

nlohmann::json estimate_json(const ParameterEstimate& e) {
  return {{"effect", e.effect},
          {"parameter", e.parameter},
          {"unit", e.unit},
          {"run", e.run},
          {"value", e.value},
          {"sigma", num(e.sigma)},
          {"sigma_classical", num(e.sigma_classical)},
          {"sigma_robust", num(e.sigma_robust)},
          {"sigma_split", num(e.sigma_split)},
          {"neutral", e.neutral},
          {"lower", e.lower},
          {"upper", e.upper},
          {"plausible", {e.plausible_lower, e.plausible_upper}},
          {"prior_source", e.prior_source},
          {"unidentified", e.unidentified},
          {"note", e.note}};
}

// The added effects in the shape of the first format (summary.json "added"): one object per
// effect with "parameters": {name: {value, sigma, ...}}.
nlohmann::json added_json(const SearchResult& r) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& name : r.added) {
    nlohmann::json j;
    j["effect"] = name;
    const EffectEntry* entry = find_effect_entry(name);
    j["letter"] = entry ? entry->letter : "";
    for (const auto& e : r.added_parameters)
      if (e.effect == name) {
        const std::string key = e.run.empty() ? e.parameter : e.parameter + "[" + e.run + "]";
        j["parameters"][key] = estimate_json(e);
      }
    out.push_back(j);
  }
  return out;
}

nlohmann::json candidate_json(const CandidateAssessment& a) {
  nlohmann::json j;
  j["effect"] = a.effect;
  const EffectEntry* entry = find_effect_entry(a.effect);
  j["letter"] = entry ? entry->letter : "";
  for (const auto& e : a.parameters) {
    const std::string key = e.run.empty() ? e.parameter : e.parameter + "[" + e.run + "]";
    j["parameters"][key] = estimate_json(e);
  }
  j["delta_bic"] = a.delta_bic;
  j["explained_fraction"] = a.explained_fraction;
  j["rss_before"] = a.rss_before;
  j["rss_after"] = a.rss_after;
  j["n_features"] = a.n_features;
  j["significant"] = a.significant;
  j["plausible"] = a.plausible;
  j["implausible_reason"] = a.implausible_reason;
  j["own_signature"] = a.own_signature;
  j["confounded_with"] = a.confounded_with;
  j["identifiable"] = a.identifiable;
  j["signature_tested"] = a.signature_tested;
  j["signature_ok"] = a.signature_ok;
  j["signature_note"] = a.signature_note;
  j["held_out_tested"] = a.held_out_tested;
  j["held_out_ok"] = a.held_out_ok;
  j["held_out_rss_before"] = a.held_out_rss_before;
  j["held_out_rss_after"] = a.held_out_rss_after;
  j["reduction_by_channel"] = a.reduction_by_channel;
  j["dominant_component"] = a.dominant_component;
  j["outcome"] = a.outcome;
  j["n_evaluations"] = a.n_evaluations;
  return j;
}

fs::path plot_script() {
  return common::find_script("plot_close_loop.py", "closeloop/scripts/plot_close_loop.py");
}

// The series the figures draw: measured, simulated before (calibrated baseline) and after (with
// the added effects), at most ~20000 rows.
void write_series(const fs::path& file,
                  const MeasuredRun& run,
                  const ResidualFeatures& f,
                  const ChannelTable& before,
                  const ChannelTable& after) {
  const auto& t = run.channels().time_s();
  const std::size_t stride = std::max<std::size_t>(1, t.size() / 20000 + 1);
  std::vector<std::string> header = {"time_s", "angle_deg"};
  nlohmann::json channel_columns = nlohmann::json::object();
  for (const auto& c : f.channels())
    for (const char* s : {"measured", "before", "after"}) {
      // A measured run's channel may have any name; the column name is kept portable.
      header.push_back(common::portable_column_name(std::string(s) + "_" + c));
      channel_columns[c][s] = header.back();
    }
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < t.size(); k += stride) {
    std::vector<double> row = {t[k], run.disc_angle_deg()[k]};
    for (const auto& c : f.channels()) {
      row.push_back(run.channels().values(f.data_column(c))[k]);
      row.push_back(before.values(c)[k]);
      row.push_back(after.values(c)[k]);
    }
    rows.push_back(std::move(row));
  }
  common::write_csv(
      file, header, rows,
      common::CsvMetadata(
          {"close-loop: measured and simulated channels: measured_<channel>, "
           "before_<channel> (calibrated baseline), after_<channel> (with the "
           "added effects); speed_balance_Nm: measured torque against -I domega/dt",
           cat("every ", stride, "th sample of the run")},
          {{"channels", f.channels()}, {"channel_columns", channel_columns}, {"stride", stride}}),
      8);
}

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
                    f.segment_is_revolution(l.segment) ? 1.0 : 0.0, static_cast<double>(l.fold),
                    r0(i), r1(i), s(i)});
  }
  common::CsvMetadata meta({"residual features: component 0 trend, 2n-1 / 2n the cos / sin "
                            "coefficients of order n; held_out 1 = a held-out window; channel: "
                            "index into properties.channels"},
                           {{"channels", f.channels()}});
  for (std::size_t c = 0; c < f.channels().size(); ++c)
    meta.description.push_back(cat("channel ", c, " = ", f.channels()[c]));
  common::write_csv(file,
                    {"channel", "time_s", "speed_rpm", "component", "revolution", "held_out",
                     "before", "after", "sigma"},
                    rows, meta, 8);
}

// The free-running check of the calibration: the quasi-static stop I omega' = -2 mu P0 s R_e
// with the model's friction curve and inertia, without the measured kinematics.
double free_running_stop_time(judder::JudderRunParameters p, double inertia_kgm2) {
  p.kinematics.reset();
  p.given_inertia_kgm2 = inertia_kgm2;
  double t_stop = NAN;
  try {
    (void)ThermoMechanicalDtv::energy_fraction(p, {0.0}, &t_stop);
  } catch (const common::InputError&) {
  }
  return t_stop;
}

std::string pm(const ParameterEstimate& e, int digits = 4) {
  std::string s = fmt(e.value, digits);
  if (std::isfinite(e.sigma))
    s += " ± " + fmt(e.sigma, 2);
  else
    s += " (not separable)";
  if (e.unit != "-")
    s += " " + e.unit;
  return s;
}
} // namespace

// The table of every parameter the loop fits: the calibration's and each candidate's, with the
// search box, the physical (plausible) range, whether a campaign shares it, and the source.
static void print_priors(common::ParameterHandler& prm, std::ostream& os) {
  const judder::JudderRunParameters jp = judder::JudderRunParameters::parse(prm);
  common::ParameterHandler eprm;
  declare_effect_parameters(eprm);
  std::vector<std::pair<std::string, std::shared_ptr<Effect>>> rows = {
      {"calibration", std::make_shared<FrictionCurveCalibration>()},
      {"calibration", std::make_shared<CaliperStiffnessCalibration>()},
      {"calibration (campaigns at several pressures; e.g. 25 bar against 45)",
       std::make_shared<FrictionPressureLevelCalibration>(45.0, std::vector<double>{25.0})},
      {"calibration", std::make_shared<AngleOffsetCalibration>()},
      {"calibration (inertia not declared)", std::make_shared<InertiaCalibration>()}};
  for (const auto& e : make_effects(eprm, jp))
    rows.emplace_back("candidate (" + find_effect_entry(e->name())->letter + ")", e);
  os << "| role | effect | parameter [unit] | neutral | search box | physical range | "
        "campaign | source |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& [role, e] : rows)
    for (const auto& q : e->parameters())
      os << "| " << role << " | " << e->name() << " | " << q.name << " [" << q.unit << "] | "
         << fmt(q.neutral, 4) << " | [" << fmt(q.lower, 4) << ", " << fmt(q.upper, 4) << "]"
         << (q.log_scale ? " log" : "") << " | [" << fmt(q.plausible_lo(), 4) << ", "
         << fmt(q.plausible_hi(), 4) << "] | " << (q.per_run ? "per run" : "shared") << " | "
         << q.prior_source << " |\n";
}

void declare_close_loop_parameters(common::ParameterHandler& prm) {
  declare(prm);
}

int close_loop_command(const std::vector<std::string>& args) {
  const auto wall0 = std::chrono::steady_clock::now();
  const common::CommandLine cl(
      args, {"--output", "--set", "--effects"},
      {"--fast", "--print-parameters", "--print-priors", "--help", "--quiet"});
  // Its positional arguments are run folders: --print-parameters applies --set only.
  if (const auto status = common::answer_help_or_print_parameters(cl, usage, declare, false))
    return *status;
  common::ParameterHandler prm;
  declare(prm);
  if (cl.flag("--print-priors")) {
    print_priors(prm, std::cout);
    return 0;
  }
  // Positional: run folders, and at most one parameter file.
  std::vector<fs::path> run_dirs;
  std::vector<std::string> prm_files;
  for (const auto& a : cl.positional()) {
    std::error_code ec;
    if (fs::is_directory(a, ec))
      run_dirs.emplace_back(a);
    else if (fs::is_regular_file(a, ec)) {
      // A file of a measured run (its run.json, channels.csv) named instead of the run's folder
      // was taken for the baseline parameter file ("at least one run folder is required").
      const fs::path parent =
          fs::path(a).parent_path().empty() ? fs::path(".") : fs::path(a).parent_path();
      const bool in_run = fs::is_regular_file(parent / "run.json", ec) &&
                          fs::is_regular_file(parent / "channels.csv", ec);
      const std::string name = fs::path(a).filename().string();
      if (in_run && (name == "run.json" || name == "channels.csv" || name == "dtv0.csv"))
        throw common::InputError("close-loop: '" + common::printable(a) +
                                 "' is a file of the measured run in '" +
                                 common::printable(parent.string()) +
                                 "' (run.json, channels.csv): give the run's folder, '" +
                                 common::printable(parent.string()) + "'\n\n" + usage);
      prm_files.push_back(a);
    } else
      throw common::InputError("close-loop: '" + common::printable(a) +
                               "' is neither a run folder nor a parameter file (it is " +
                               common::describe_file_type(a) + ")\n\n" + usage);
  }
  common::require(!run_dirs.empty(),
                  std::string("close-loop: at least one run folder is required\n\n") + usage);
  {
    // The same run twice (by another spelling or a symbolic link) would count its data twice.
    std::map<std::string, std::string> seen;
    for (const auto& dir : run_dirs) {
      std::error_code ec;
      const std::string key = fs::weakly_canonical(dir, ec).string();
      const auto [it, fresh] = seen.emplace(ec ? dir.string() : key, dir.string());
      common::require(fresh, "run folders '" + it->second + "' and '" + dir.string() +
                                 "' are the same folder: each run may be given once");
    }
  }
  common::require(prm_files.size() <= 1,
                  cat("close-loop: ", prm_files.size(),
                      " parameter files given; at most one baseline (.prm or .json)\n\n", usage));
  common::require(cl.has("--output"),
                  std::string("close-loop: --output DIR is required\n\n") + usage);
  // The stop of each fit is the measured run's (ForwardModel::for_run): a --set of it, or the
  // baseline file's value, would not be used, yet be recorded in the results' parameters as if
  // it had been. The baseline file may hold an entry's default: close-loop's own parameters.prm
  // records it (the file is accepted back), and it is what the results record anyway.
  // Each entry with where the run gives it, and what to change instead.
  struct RunGoverned {
    const char* entry;
    const char* source;
    const char* change;
  };
  const RunGoverned run_governed[] = {
      {"Line pressure", "each measured run's run.json (line_pressure_bar)", "run.json"},
      {"Initial speed", "each measured run's run.json (initial_speed_rpm)", "run.json"},
      {"Initial disc temperature", "each measured run's run.json (initial_disc_temperature_C)",
       "run.json"},
      // The model's a(0) is the run's angle taken back to t = 0 (ForwardModel::for_run), or
      // the phase the pressure's 2nd order gives: the entry was recorded, never used.
      {"Initial disc angle",
       "each measured run's disc angle (channels.csv's angle_deg, or run.json's "
       "disc_angle_at_t0_deg; without either, the phase of the pressure's 2nd order)",
       "the run"}};
  // Likewise the DTV0: each run's dtv0.csv is its DTV0 (ForwardModel::for_run, at the ring
  // nearest R_e), so these Excitation entries would not be used either (a FIFO as DTV0 file, a
  // file in radians, 2:5000:0 were recorded in parameters.prm, never read; a sixth probe).
  const char* run_governed_dtv0[] = {"DTV0 source", "DTV0 harmonics", "DTV0 file", "DTV0 radius"};
  const auto excitation_text = [](common::ParameterHandler& h, const char* entry) {
    h.enter_subsection("Excitation");
    const std::string v = h.get(entry);
    h.leave_subsection();
    return v;
  };
  const auto refuse_dtv0_entry = [&](const std::string& who, const char* entry,
                                     const std::string& value) {
    throw common::InputError(cat(who, " sets Excitation/", entry, " = '", common::printable(value),
                                 "', but close-loop takes each run's DTV0 from its dtv0.csv (at "
                                 "the measured ring nearest Brake/Effective radius), so the "
                                 "entry would not be used (yet be recorded in parameters.prm); "
                                 "drop it, or change the run's dtv0.csv"));
  };
  common::ParameterHandler defaults;
  declare(defaults);
  const auto stop_value = [](common::ParameterHandler& h, const char* entry) {
    h.enter_subsection("Stop");
    const double v = h.get_double(entry);
    h.leave_subsection();
    return v;
  };
  // Stop/Rotating inertia as the user set it (else empty): the inertia of runs whose run.json
  // does not declare inertia_kgm2; against a declared one, an error (below, per run).
  std::optional<double> user_inertia;
  std::string user_inertia_source;
  if (!prm_files.empty()) {
    common::parse_parameter_file(prm, prm_files.front());
    const std::string file = common::printable(prm_files.front());
    std::string sets, defaults_text, to_change = "run.json";
    std::size_t n_set = 0;
    for (const auto& [entry, source, change] : run_governed) {
      const double given = stop_value(prm, entry), def = stop_value(defaults, entry);
      if (given == def)
        continue;
      sets += cat(n_set ? "; and " : "", "Stop/", entry, " = ", given, ": close-loop takes Stop/",
                  entry, " from ", source);
      defaults_text += cat(n_set ? " and " : "", def);
      if (std::string(change) != "run.json")
        to_change = "the run";
      ++n_set;
    }
    const bool one = n_set == 1;
    common::require(
        n_set == 0,
        cat("parameter file '", file, "' sets ", sets, ", so the file's ", one ? "value" : "values",
            " would not be used (yet be recorded in "
            "parameters.prm as if ",
            one ? "it" : "they", " had been); drop the ", one ? "entry" : "entries",
            " from the file (", one ? "its" : "their", " default", one ? "" : "s", ", ",
            defaults_text, ", ", one ? "is" : "are", " accepted), or change ", to_change));
    if (stop_value(prm, "Rotating inertia") != stop_value(defaults, "Rotating inertia")) {
      user_inertia = stop_value(prm, "Rotating inertia");
      user_inertia_source = "parameter file '" + file + "'";
    }
    for (const char* entry : run_governed_dtv0)
      if (excitation_text(prm, entry) != excitation_text(defaults, entry))
        refuse_dtv0_entry("parameter file '" + file + "'", entry, excitation_text(prm, entry));
  }
  common::apply_overrides(prm, cl.values("--set"));
  for (const auto& o : cl.values("--set"))
    for (const char* entry : run_governed_dtv0)
      if (common::override_key(o) == std::string("Excitation/") + entry)
        refuse_dtv0_entry("--set '" + common::printable(o) + "'", entry,
                          excitation_text(prm, entry));
  for (const auto& o : cl.values("--set")) {
    for (const auto& [entry, source, change] : run_governed)
      common::require(common::override_key(o) != std::string("Stop/") + entry,
                      cat("--set '", common::printable(o), "': close-loop takes Stop/", entry,
                          " from ", source, ", so the --set would not be used; drop it, or change ",
                          change));
    if (common::override_key(o) == "Stop/Rotating inertia") {
      user_inertia = stop_value(prm, "Rotating inertia");
      user_inertia_source = "--set '" + common::printable(o) + "'";
    }
  }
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
  common::ParameterHandler eprm;
  declare_effect_parameters(eprm);
  const std::vector<std::string> selection =
      cl.has("--effects") ? split_list(cl.value("--effects")) : std::vector<std::string>{};
  common::require(!cl.has("--effects") || !selection.empty(),
                  "close-loop: --effects " + common::shown_value(cl.value("--effects")) +
                      " names no effect");
  const std::vector<std::shared_ptr<Effect>> candidates = make_effects(eprm, jp, selection);
  for (const auto& dir : run_dirs)
    common::require_output_outside(dir, cl.value("--output"), "close-loop --output", "the run");
  common::require_output_holds_no_input(
      cl.value("--output"), "close-loop --output",
      {{"the parameter file", prm_files.empty() ? fs::path() : fs::path(prm_files.front())},
       {"the DTV0 file (Excitation/DTV0 file)",
        jp.dtv0_source == "file" ? fs::path(jp.dtv0_file) : fs::path()},
       {"the thermal table (Excitation/Thermal table)", fs::path(jp.thermal_file)}});
  common::OutputFolder out_folder(cl.value("--output"), "close-loop");
  const fs::path out = out_folder.path();

  // ---- the campaign: each run with its forward model and features ---------------------------
  std::vector<CampaignRun> runs;
  std::vector<std::string> not_tested;
  // Per run: the reader's warnings (and the friction-ring check's), the defaults it filled.
  std::vector<std::vector<std::string>> input_warnings, input_defaults;
  std::set<std::string> names;
  std::vector<std::shared_ptr<const MeasuredRun>> measured;
  for (const auto& dir : run_dirs) {
    measured.push_back(std::make_shared<const MeasuredRun>(MeasuredRun::read(dir)));
    require_usable_for_close_loop(*measured.back(), dir, ls.max_order);
    // Stop/Standstill speed ends the model's stop (and the measured kinematics' fit): one far
    // above standstill cut the stop short of the measured one, a false "missing effect".
    require_standstill_speed_fits_run(*measured.back(), dir, jp.standstill_speed_rpm);
  }
  // The thermal table's time axis, read once: checked against each run's stop below (the
  // judder stage's span warning; the forward model runs the judder without it).
  std::vector<double> thermal_times_s;
  if (!jp.thermal_file.empty())
    thermal_times_s = common::ThermalDtvTable::read(jp.thermal_file).times_s();
  if (user_inertia) {
    // A declared inertia_kgm2 is the model's (and is not calibrated): the user's
    // Stop/Rotating inertia would not be used for that run, yet be recorded in parameters.prm.
    std::string declaring, others;
    for (std::size_t r = 0; r < measured.size(); ++r) {
      const auto& c = measured[r]->conditions();
      const std::string who = cat("'", c.name, "' (", common::printable(run_dirs[r].string()), ")");
      if (c.inertia_declared)
        declaring += cat(declaring.empty() ? "" : ", ", who, ": ", c.inertia_kgm2, " kg m^2");
      else
        others += (others.empty() ? "" : ", ") + who;
    }
    const std::string set =
        cat(user_inertia_source, " sets Stop/Rotating inertia = ", *user_inertia, " kg m^2, but ");
    common::require(declaring.empty() || !others.empty(),
                    set +
                        "every run's run.json declares inertia_kgm2, which close-loop uses "
                        "instead (" +
                        declaring +
                        "): the entry would not be used; drop it, or remove inertia_kgm2 "
                        "from run.json");
    common::require(declaring.empty(),
                    set + "the run.json of " + declaring +
                        " declares inertia_kgm2, which close-loop uses for it instead: the "
                        "entry would be used only for the runs that do not declare it (" +
                        others +
                        "); drop it, or remove inertia_kgm2 from the declaring runs' run.json");
  }
  for (std::size_t ri = 0; ri < run_dirs.size(); ++ri) {
    const fs::path& dir = run_dirs[ri];
    auto run = measured[ri];
    // The reader's warnings and the ring check's are findings about the input, not progress:
    // printed with --quiet too, and recorded in report.md and summary.json beside the verdict.
    std::vector<std::string> run_warnings = run->warnings();
    for (const auto& w : check_radii_against_friction_ring(*run, dir, jp.brake))
      run_warnings.push_back(w);
    for (const auto& w : check_undeclared_inertia(
             *run, dir, user_inertia ? *user_inertia : run->conditions().inertia_kgm2,
             user_inertia ? cat("Stop/Rotating inertia, ", user_inertia_source)
                          : std::string("the paper rig's default: run.json does not declare it")))
      run_warnings.push_back(w);
    for (const auto& w : run_warnings)
      std::cerr << "[close-loop] warning: " << w << "\n";
    ForwardModel::Options fo = cl.flag("--fast")
                                   ? ForwardModel::Options::fast(run->conditions().sample_rate_Hz)
                                   : ForwardModel::Options{};
    if (!cl.flag("--fast"))
      fo.model_output_rate_Hz = ls.output_rate;
    if (ls.tolerance > 0 || !cl.flag("--fast")) // a tolerance set explicitly applies to --fast too
      fo.relative_tolerance = ls.tolerance;
    fo.measured_kinematics = ls.measured_kinematics;
    fo.kinematics.knot_spacing_s = ls.knot_spacing_s;
    fo.cache_size = 24;
    if (user_inertia)
      fo.undeclared_inertia_kgm2 = *user_inertia;
    auto fm = std::make_shared<ForwardModel>(ForwardModel::for_run(*run, jp, fo));
    // The model's stop: the measured kinematics' (the judder integrates to the lesser of it and
    // Stop/Maximum duration), else the free-running stop the speed channel measures.
    const double kinematics_stop_s = fm->kinematics() ? fm->kinematics()->stop_time_s() : NAN;
    require_duration_covers_stop(*run, dir, jp.max_duration_s, jp.standstill_speed_rpm,
                                 kinematics_stop_s);
    for (const auto& w : check_thermal_table_span(
             thermal_times_s,
             "Excitation/Thermal table = '" + common::printable(jp.thermal_file) + "'",
             run->conditions().name,
             fm->kinematics() ? kinematics_stop_s
                              : measured_stop_time_s(*run, jp.standstill_speed_rpm))) {
      std::cerr << "[close-loop] warning: " << w << "\n";
      run_warnings.push_back(w);
    }
    CampaignRun cr;
    cr.name = run->conditions().name;
    while (names.count(cr.name))
      cr.name += "'";
    names.insert(cr.name);
    cr.folder = dir.string();
    cr.inertia_declared = run->conditions().inertia_declared;
    input_warnings.push_back(run_warnings);
    input_defaults.push_back(run->filled_defaults());
    if (user_inertia && !cr.inertia_declared)
      for (auto& d : input_defaults.back())
        if (d.rfind("inertia_kgm2 =", 0) == 0)
          d = cat("inertia_kgm2: not in run.json; Stop/Rotating inertia = ", *user_inertia,
                  " kg m^2 (", user_inertia_source, "), the start of the inertia calibration");
    for (const auto& m : run->missing_information())
      not_tested.push_back(cr.name + ": " + m);
    if (run->angle_source() == AngleSource::unknown) {
      const double a0 = fm->estimate_phase(*run);
      log(cat(cr.name, ": phase estimated from the pressure's 2nd order: a(0) = ", a0, " deg"));
      not_tested.push_back(cat(cr.name, ": phase estimated from the pressure's 2nd order (a(0) = ",
                               fmt(a0, 5), " deg): a 1st-order effect's phase is relative to it"));
    }
    ForwardModel::Details details;
    const ChannelTable sim0 = fm->simulate_run({}, &details);
    for (const auto& n : details.notes)
      not_tested.push_back(cr.name + ": " + n);
    if (fm->kinematics())
      log(cr.name + ": " + fm->kinematics()->description());
    ResidualFeatures::Options ro;
    ro.max_order = ls.max_order;
    ro.kinematics = fm->kinematics();
    ro.inertia_kgm2 = fm->inertia_kgm2();
    ro.speed_balance_block_s = ls.balance_block_s;
    ro.validation_windows = ls.validation_windows;
    auto features = std::make_shared<ResidualFeatures>(*run, ro);
    for (const auto& c : features->restrict_to(sim0))
      not_tested.push_back(cr.name + ": channel " + c +
                           " not compared: the forward model does not simulate it");
    features->noise_from(sim0);
    cr.run = run;
    cr.model = fm;
    cr.features = features;
    runs.push_back(std::move(cr));
  }
  Campaign campaign(std::move(runs));
  log(cat(campaign.n_runs(), " run(s), ", campaign.n_features(Campaign::Fold::all),
          " residual features (", campaign.n_features(Campaign::Fold::fit),
          " in the fit windows)"));

  // Candidates whose channels no run has cannot be tested.
  std::vector<std::shared_ptr<Effect>> testable;
  for (const auto& e : candidates) {
    bool seen = false;
    for (std::size_t r = 0; r < campaign.n_runs(); ++r)
      for (const auto& c : e->affected_channels())
        for (const auto& have : campaign.run(r).features->channels())
          if (c == have || (c.back() == '*' && have.rfind(c.substr(0, c.size() - 1), 0) == 0))
            seen = true;
    if (seen) {
      testable.push_back(e);
    } else {
      std::string chans;
      for (const auto& c : e->affected_channels())
        chans += (chans.empty() ? "" : ", ") + c;
      not_tested.push_back("effect " + e->name() + " not tested: no run has any of its channels (" +
                           chans + ")");
    }
  }

  // Simulations of the default baseline (for the figures), then the search.
  std::vector<ChannelTable> sim_default;
  for (std::size_t r = 0; r < campaign.n_runs(); ++r)
    sim_default.push_back(campaign.simulate(r));
  ModelSearch search(campaign, ls.search);
  const SearchResult result = search.run(testable, log);
  log("verdict: " + result.verdict);

  // The calibrated baseline without the added effects (figures' "before"), and the final model.
  std::vector<ChannelTable> sim_final, sim_calibrated;
  for (std::size_t r = 0; r < campaign.n_runs(); ++r)
    sim_final.push_back(campaign.simulate(r));
  {
    // Effects are set to neutral one copy at a time; the campaign's instances are restored after.
    std::vector<std::vector<std::vector<double>>> per_run_values;
    for (std::size_t i = 0; i < campaign.effects().size(); ++i) {
      std::vector<std::vector<double>> vr;
      for (const auto& e : campaign.effects()[i].per_run) {
        std::vector<double> v;
        for (const auto& p : e->parameters())
          v.push_back(p.value);
        vr.push_back(v);
      }
      per_run_values.push_back(vr);
    }
    for (std::size_t i = 0; i < campaign.effects().size(); ++i)
      if (!campaign.effects()[i].calibration)
        campaign.set_neutral(i);
    for (std::size_t r = 0; r < campaign.n_runs(); ++r)
      sim_calibrated.push_back(campaign.simulate(r));
    for (std::size_t i = 0; i < campaign.effects().size(); ++i)
      for (std::size_t r = 0; r < campaign.n_runs(); ++r)
        campaign.effects()[i].per_run[r]->set_parameters(per_run_values[i][r]);
  }

  // The calibrated judder parameters (run 1's model with the calibration applied).
  judder::JudderRunParameters calibrated = campaign.run(0).model->judder_parameters();
  double inertia_scale = 1.0;
  const FrictionCurveCalibration* friction_cal = nullptr;
  for (const auto& e : campaign.effects())
    if (e.calibration) {
      if (e.per_run.front()->stage() == EffectStage::judder_inputs)
        static_cast<const JudderInputEffect&>(*e.per_run.front()).modify_model_inputs(calibrated);
      if (e.name == "rotating_inertia")
        for (std::size_t r = 0; r < campaign.n_runs(); ++r)
          if (e.active_in[r])
            inertia_scale = e.per_run[r]->parameters()[0].value;
      if (e.name == "friction_curve")
        friction_cal = dynamic_cast<const FrictionCurveCalibration*>(e.per_run.front().get());
    }

  // ---- outputs -----------------------------------------------------------------------------
  fs::create_directories(out);
  common::write_used_parameters(prm, out, "parameters");
  {
    ForwardModel::Effects added;
    for (const auto& e : campaign.effects())
      if (!e.calibration)
        added.push_back(e.per_run.front());
    common::write_file_atomically(out / "fitted_effects.prm", [&](std::ostream& os) {
      os << "# close-loop: the effects added to the calibrated baseline, at their fitted values\n"
         << "# (run 1's values for per-run parameters; brake-judder synth and close-loop accept "
            "this file)\n"
         << effects_as_prm(added);
    });
  }
  {
    // calibrated_baseline.prm: the entries the calibration changed, as a judder parameter file.
    const auto& f = calibrated.friction;
    auto list = [](const std::vector<double>& v) {
      std::ostringstream os;
      os << std::setprecision(10);
      for (std::size_t i = 0; i < v.size(); ++i)
        os << (i ? ", " : "") << v[i];
      return os.str();
    };
    common::write_file_atomically(out / "calibrated_baseline.prm", [&](std::ostream& os) {
      os << std::setprecision(10)
         << "# close-loop: the baseline calibrated to the rig (friction curve and caliper\n"
            "# stiffness; brake-judder judder / synth / close-loop accept this file)\n"
         << "subsection Caliper\n  set Piston-caliper stiffness = " << calibrated.model.k_hc
         << "\n  set Pad-caliper stiffness = " << calibrated.model.k_pc << "\nend\n"
         << "subsection Friction\n  set Table y_s = " << list(f.y_s)
         << "\n  set Table D = " << list(f.D) << "\n  set Table E = " << list(f.E)
         << "\n  set Table alpha = " << list(f.alpha_deg) << "\nend\n";
      if (inertia_scale != 1.0)
        os << "subsection Stop\n  set Rotating inertia = "
           << inertia_scale * campaign.run(0).model->inertia_kgm2() << "\nend\n";
    });
  }
  for (std::size_t r = 0; r < campaign.n_runs(); ++r) {
    const fs::path dir = r == 0 ? out : out / "runs" / cat(r + 1, "-", campaign.run(r).name);
    fs::create_directories(dir);
    const auto& f = *campaign.run(r).features;
    write_series(dir / "channels_before_after.csv", *campaign.run(r).run, f, sim_calibrated[r],
                 sim_final[r]);
    write_features(dir / "residual_features.csv", f, f.residual(sim_calibrated[r]),
                   f.residual(sim_final[r]));
  }

  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  nlohmann::json sj;
  sj["format"] = "brake-judder-close-loop/2";
  sj["run"] = campaign.run(0).folder;
  sj["run_name"] = campaign.run(0).name;
  sj["fast"] = cl.flag("--fast");
  sj["verdict"] = result.verdict;
  sj["verdict_kind"] = result.verdict_kind;
  sj["signature_default"] = result.signature_default.text;
  sj["signature_before"] = result.signature_calibrated.text;
  sj["signature_after"] = result.signature_final.text;
  sj["excess_default"] = result.excess_default;
  sj["excess_before"] = result.excess_calibrated;
  sj["excess_after"] = result.excess_final;
  sj["excess_before_held_out"] = result.excess_calibrated_held_out;
  sj["excess_after_held_out"] = result.excess_final_held_out;
  sj["channels"] = campaign.run(0).features->channels();
  sj["noise_std"] = campaign.run(0).features->noise_std();
  sj["n_features"] = campaign.n_features(Campaign::Fold::all);
  sj["not_tested"] = not_tested;
  sj["not_identifiable"] = result.not_identifiable;
  sj["notes"] = result.notes;
  {
    nlohmann::json w = nlohmann::json::array(), d = nlohmann::json::array();
    for (std::size_t r = 0; r < campaign.n_runs(); ++r) {
      for (const auto& x : input_warnings[r])
        w.push_back(campaign.run(r).name + ": " + x);
      for (const auto& x : input_defaults[r])
        d.push_back(campaign.run(r).name + ": " + x);
    }
    sj["input_warnings"] = w;
    sj["filled_defaults"] = d;
  }
  sj["removed_at_neutral"] = result.removed;
  sj["judder_runs"] = campaign.n_judder_runs();
  sj["cost"] = {
      {"calibration",
       {{"judder_runs", result.judder_runs_calibration},
        {"wall_time_s", result.wall_calibration_s}}},
      {"screening",
       {{"judder_runs", result.judder_runs_screening}, {"wall_time_s", result.wall_screening_s}}},
      {"validation",
       {{"judder_runs", result.judder_runs_validation}, {"wall_time_s", result.wall_validation_s}}},
      {"final_fit",
       {{"judder_runs", result.judder_runs_final}, {"wall_time_s", result.wall_final_s}}}};
  sj["wall_time_s"] = wall;
  nlohmann::json cal = nlohmann::json::array();
  for (const auto& e : result.calibration)
    cal.push_back(estimate_json(e));
  sj["calibration"] = cal;
  if (friction_cal)
    sj["friction_velocity_reading"] = friction_cal->equivalent_velocity_reading(jp);
  sj["added"] = added_json(result);
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : result.steps) {
    nlohmann::json js;
    js["added"] = s.added.empty() ? nlohmann::json() : nlohmann::json(s.added);
    js["ranking"] = nlohmann::json::array();
    for (const auto& a : s.candidates)
      js["ranking"].push_back(candidate_json(a));
    steps.push_back(js);
  }
  sj["steps"] = steps;
  nlohmann::json jruns = nlohmann::json::array();
  for (std::size_t r = 0; r < campaign.n_runs(); ++r) {
    const auto& cr = campaign.run(r);
    const auto& c = cr.run->conditions();
    judder::JudderRunParameters pr = cr.model->judder_parameters();
    const double t_meas = cr.model->kinematics() ? cr.model->kinematics()->stop_time_s() : NAN;
    for (const auto& e : campaign.effects())
      if (e.calibration && e.per_run[r]->stage() == EffectStage::judder_inputs)
        static_cast<const JudderInputEffect&>(*e.per_run[r]).modify_model_inputs(pr);
    const double inertia_r = cr.model->inertia_kgm2() * (cr.inertia_declared ? 1.0 : inertia_scale);
    nlohmann::json j;
    j["name"] = cr.name;
    j["folder"] = cr.folder;
    j["initial_speed_rpm"] = c.initial_speed_rpm;
    j["line_pressure_bar"] = c.line_pressure_bar;
    j["initial_disc_temperature_C"] = c.initial_disc_temperature_C;
    j["inertia_declared"] = cr.inertia_declared;
    j["input_warnings"] = input_warnings[r];
    j["filled_defaults"] = input_defaults[r];
    j["stop_time_measured_s"] = num(t_meas);
    j["stop_time_free_running_default_s"] =
        num(free_running_stop_time(cr.model->judder_parameters(), cr.model->inertia_kgm2()));
    j["stop_time_free_running_calibrated_s"] = num(free_running_stop_time(pr, inertia_r));
    j["errors_default"] = fold_errors_json(result.errors_default[r]);
    j["errors_before"] = fold_errors_json(result.errors_calibrated[r]);
    j["errors_after"] = fold_errors_json(result.errors_final[r]);
    jruns.push_back(j);
  }
  sj["runs"] = jruns;
  // Compatibility with the first format's keys (run 1, all windows).
  sj["errors_before"] = errors_json(result.errors_calibrated[0].all);
  sj["errors_after"] = errors_json(result.errors_final[0].all);

  sj["figures"] = false;
  common::write_file_atomically(out / "summary.json", [&](std::ostream& os) {
    os << sj.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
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

  // ---- report.md ---------------------------------------------------------------------------
  // Every name and free text (a run's name, a channel's, a warning with a file name) through
  // common::markdown_text: a '|' in a run's name gave its table row an extra cell, a '<' or a
  // backtick opened HTML or a code span.
  const auto T = [](const std::string& text) { return common::markdown_text(text); };
  std::ostringstream md;
  md << "# Close-loop report: " << T(campaign.run(0).name)
     << (campaign.n_runs() > 1 ? cat(" and ", campaign.n_runs() - 1, " more run(s)") : "")
     << "\n\n";
  md << "| run | speed [rpm] | pressure [bar] | disc [C] | samples | phase from | inertia | "
        "stop [s] |\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < campaign.n_runs(); ++r) {
    const auto& cr = campaign.run(r);
    const auto& c = cr.run->conditions();
    md << "| " << T(cr.name) << " | " << fmt(c.initial_speed_rpm) << " | "
       << fmt(c.line_pressure_bar) << " | " << fmt(c.initial_disc_temperature_C) << " | "
       << cr.run->channels().n_samples() << " | " << to_string(cr.run->angle_source()) << " | "
       << (cr.inertia_declared ? fmt(c.inertia_kgm2) + " kg m^2 (declared)" : "not declared")
       << " | "
       << fmt(jruns[r]["stop_time_measured_s"].is_null()
                  ? NAN
                  : jruns[r]["stop_time_measured_s"].get<double>())
       << " |\n";
  }
  md << "\nForward model: " << (cl.flag("--fast") ? "fast (screening)" : "default")
     << " resolution, "
     << (ls.measured_kinematics ? "driven by the measured kinematics" : "free speed decay") << "; "
     << campaign.n_judder_runs() << " judder runs, " << fmt(wall, 3) << " s wall.\n\n"
     << "**Verdict: " << T(result.verdict) << ".**\n\n";
  {
    // The reader's warnings qualify the verdict (an incomplete stop, a contradicted
    // declaration): next to it. The defaults it filled are listed after them.
    bool any_warning = false, any_default = false;
    for (std::size_t r = 0; r < campaign.n_runs(); ++r) {
      any_warning = any_warning || !input_warnings[r].empty();
      any_default = any_default || !input_defaults[r].empty();
    }
    if (any_warning) {
      md << "## Input warnings\n\nWhat the reader found suspicious in the runs (the verdict "
            "is on the data as read):\n\n";
      for (std::size_t r = 0; r < campaign.n_runs(); ++r)
        for (const auto& w : input_warnings[r])
          md << "- " << T(campaign.run(r).name) << ": " << T(w) << "\n";
      md << "\n";
    }
    if (any_default) {
      md << "## Defaults filled\n\nOptional run.json keys the runs did not give, taken from "
            "the paper's rig:\n\n";
      for (std::size_t r = 0; r < campaign.n_runs(); ++r)
        for (const auto& d : input_defaults[r])
          md << "- " << T(campaign.run(r).name) << ": " << T(d) << "\n";
      md << "\n";
    }
  }

  md << "## Calibrated baseline\n\n"
     << "The quantities every rig has its own value of, fitted before any effect is searched "
        "(fit windows), then refitted with the final model on every window. Uncertainty: the "
        "larger of the classical and the cluster-robust (time windows) standard deviation.\n\n"
     << "| calibration | default | calibrated |\n|---|---|---|\n";
  for (const auto& e : result.calibration)
    md << "| " << T(e.effect + "." + e.parameter + (e.run.empty() ? "" : " [" + e.run + "]"))
       << " | " << fmt(e.neutral) << " | " << pm(e) << " |\n";
  if (friction_cal) {
    const std::string reading = friction_cal->equivalent_velocity_reading(jp);
    md << "\nFriction curve's velocity reading after calibration: x of Eq. (15) scaled by "
       << fmt(std::pow(10.0, friction_cal->log10_speed_scale()), 4) << " relative to the "
       << "baseline's (" << judder::MagicFormulaFriction::to_string(jp.friction.velocity) << ")"
       << (reading.empty() ? "" : ": that is the reading " + T(reading)) << ".\n";
  }
  md << "\nFeature excess (model error in noise units; 0 = noise only): default baseline "
     << fmt(result.excess_default) << ", calibrated " << fmt(result.excess_calibrated)
     << " (held-out windows " << fmt(result.excess_calibrated_held_out) << "), final "
     << fmt(result.excess_final) << " (held-out " << fmt(result.excess_final_held_out) << ").\n\n"
     << "Signature of the default baseline's residual: " << T(result.signature_default.text)
     << ".\n\nSignature after calibration: " << T(result.signature_calibrated.text)
     << ".\n\nSignature of the final model: " << T(result.signature_final.text) << ".\n\n";
  md << "Free-running check of the calibration (quasi-static stop I omega' = -2 mu P0 s R_e, "
        "without the measured kinematics): ";
  for (std::size_t r = 0; r < campaign.n_runs(); ++r) {
    const auto& j = jruns[r];
    auto v = [&](const char* k) { return j[k].is_null() ? NAN : j[k].get<double>(); };
    md << (r ? "; " : "") << T(campaign.run(r).name) << " stop " << fmt(v("stop_time_measured_s"))
       << " s measured, " << fmt(v("stop_time_free_running_default_s")) << " s default, "
       << fmt(v("stop_time_free_running_calibrated_s")) << " s calibrated";
  }
  md << ".\n\n";

  if (!not_tested.empty()) {
    md << "## What could not be tested\n\n";
    for (const auto& s : not_tested)
      md << "- " << T(s) << "\n";
    md << "\n";
  }
  if (!result.not_identifiable.empty()) {
    md << "## Not identifiable from these runs\n\n";
    for (const auto& s : result.not_identifiable)
      md << "- " << T(s) << "\n";
    md << "\n";
  }

  md << "## The search\n\n";
  for (std::size_t i = 0; i < result.steps.size(); ++i) {
    const auto& s = result.steps[i];
    md << "Step " << i + 1
       << (s.added.empty() ? " (nothing added)" : " (added: " + T(s.added) + ")")
       << "\n\n| rank | effect | fitted (± 1 sigma) | delta BIC | own signature | held-out "
          "RSS | outcome |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t r = 0; r < s.candidates.size(); ++r) {
      const auto& a = s.candidates[r];
      const EffectEntry* entry = find_effect_entry(a.effect);
      std::string ps;
      for (std::size_t j = 0; j < a.parameters.size(); ++j)
        ps += (j ? "; " : "") + a.parameters[j].parameter +
              (a.parameters[j].run.empty() ? "" : "[" + a.parameters[j].run + "]") + " = " +
              pm(a.parameters[j]);
      md << "| " << r + 1 << " | (" << (entry ? entry->letter : "?") << ") " << T(a.effect) << " | "
         << T(ps) << " | " << fmt(a.delta_bic) << " | " << fmt(a.own_signature, 2) << " | "
         << (a.held_out_tested
                 ? fmt(a.held_out_rss_before, 6) + " -> " + fmt(a.held_out_rss_after, 6)
                 : "-")
         << " | " << T(a.outcome) << " |\n";
    }
    md << "\n";
  }
  md << "Criteria: BIC = n ln(RSS/n) + k ln n on the noise-weighted residual features of the fit "
        "windows, with the calibration (and the effects already added) profiled out; an effect "
        "is added when delta BIC > "
     << fmt(ls.search.min_delta_bic) << ", more than " << fmt(ls.search.min_own_signature * 100)
     << " % of its signature is its own, a magnitude lies more than " << fmt(ls.search.significance)
     << " sigma from neutral, every value is inside its physical prior range, an instrument "
        "effect's gain is the same on trend and orders, and the joint refit lowers the held-out "
        "windows' error.\n\n";

  if (!result.added.empty()) {
    md << "## Added effects (final fit on every window)\n\n| effect | parameter | value ± sigma "
          "(robust; classical; split-sample) | physical range | source |\n|---|---|---|---|---|\n";
    for (const auto& e : result.added_parameters)
      md << "| " << T(e.effect) << " | "
         << T(e.parameter + (e.run.empty() ? "" : " [" + e.run + "]")) << " | " << pm(e) << " ("
         << fmt(e.sigma_robust, 2) << "; " << fmt(e.sigma_classical, 2) << "; "
         << fmt(e.sigma_split, 2) << ") | [" << fmt(e.plausible_lower) << ", "
         << fmt(e.plausible_upper) << "] | " << T(e.prior_source)
         << (e.note.empty() ? "" : " — " + T(e.note)) << " |\n";
    md << "\n";
    for (const auto& e : result.added_parameters)
      if (e.effect == "thermo_mechanical_dtv") {
        // Beside the FE: the FE stage's default-case growth scaled to this run (linear in the
        // 2nd-order DTV0, proportional to the dissipated energy).
        std::size_t r = 0;
        for (std::size_t q = 0; q < campaign.n_runs(); ++q)
          if (campaign.run(q).name == e.run)
            r = q;
        const auto& pr = campaign.run(r).model->judder_parameters();
        const double dtv0_2 = [&] {
          double a2 = 0;
          if (pr.dtv0_source == "harmonics")
            for (const auto& h : common::parse_harmonics(pr.dtv0_harmonics, "DTV0 harmonics"))
              if (h.order == 2)
                a2 = std::hypot(a2, h.amplitude_um);
          return a2;
        }();
        const double w0 = pr.stop.initial_speed_rpm * M_PI / 30.0;
        const double energy = 0.5 * campaign.run(r).model->inertia_kgm2() * w0 * w0;
        const double fe = ls.fe_reference_um * dtv0_2 / ls.fe_reference_dtv0_um * energy /
                          ls.fe_reference_energy_J;
        md << "Beside the FE: the fitted 2nd-order DTV_T amplitude at the end of the stop "
           << (e.run.empty() ? "" : "of " + T(e.run) + " ") << "is " << pm(e)
           << "; the FE stage's default T-M stop (" << fmt(ls.fe_reference_um)
           << " um at a 2nd-order DTV0 of " << fmt(ls.fe_reference_dtv0_um) << " um and "
           << fmt(ls.fe_reference_energy_J / 1e3) << " kJ) scaled to this run (DTV0 2nd order "
           << fmt(dtv0_2) << " um, " << fmt(energy / 1e3) << " kJ) predicts about " << fmt(fe, 3)
           << " um (a scaling estimate, not an FE run of these conditions: `brake-judder run` "
              "with the run's conditions gives the FE's own number).\n\n";
      }
  }
  if (!result.removed.empty()) {
    md << "Removed after the joint refit (back at neutral): ";
    for (std::size_t i = 0; i < result.removed.size(); ++i)
      md << (i ? ", " : "") << T(result.removed[i]);
    md << ".\n\n";
  }
  if (!result.notes.empty()) {
    md << "Notes:\n\n";
    for (const auto& n : result.notes)
      md << "- " << T(n) << "\n";
    md << "\n";
  }

  md << "## Errors\n\nDefault baseline, calibrated baseline, final model; on the fit windows and "
        "on the held-out windows (never fitted by a candidate; the final model's values were "
        "refitted on every window).\n\n";
  for (std::size_t r = 0; r < campaign.n_runs(); ++r) {
    const auto& d = result.errors_default[r];
    const auto& b = result.errors_calibrated[r];
    const auto& a = result.errors_final[r];
    md << "### " << T(campaign.run(r).name)
       << "\n\n| channel | NRMSE default | calibrated (fit / "
          "held-out) | final (fit / held-out) | noise std |\n|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < b.all.channels.size(); ++i) {
      const std::string name = b.all.channels[i].channel;
      double def = NAN;
      for (const auto& c : d.all.channels)
        if (c.channel == name)
          def = c.nrmse;
      md << "| " << T(name) << " | " << fmt(def, 3) << " | " << fmt(b.fit.channels[i].nrmse, 3)
         << " / " << fmt(b.held_out.channels[i].nrmse, 3) << " | "
         << fmt(a.fit.channels[i].nrmse, 3) << " / " << fmt(a.held_out.channels[i].nrmse, 3)
         << " | " << fmt(b.all.channels[i].noise_std, 3) << " |\n";
    }
    const auto& j = jruns[r];
    auto v = [&](const char* k) { return j[k].is_null() ? NAN : j[k].get<double>(); };
    md << "\n| quantity | measured | default | calibrated | final | held-out: measured / "
          "final |\n|---|---|---|---|---|---|\n"
       << "| max BPV (per-revolution peak-to-peak) [bar] | " << fmt(b.all.max_bpv_measured_bar)
       << " | " << fmt(d.all.max_bpv_simulated_bar) << " | " << fmt(b.all.max_bpv_simulated_bar)
       << " | " << fmt(a.all.max_bpv_simulated_bar) << " | " << fmt(a.held_out.max_bpv_measured_bar)
       << " / " << fmt(a.held_out.max_bpv_simulated_bar) << " |\n"
       << "| max BTV [N m] | " << fmt(b.all.max_btv_measured_Nm) << " | "
       << fmt(d.all.max_btv_simulated_Nm) << " | " << fmt(b.all.max_btv_simulated_Nm) << " | "
       << fmt(a.all.max_btv_simulated_Nm) << " | " << fmt(a.held_out.max_btv_measured_Nm) << " / "
       << fmt(a.held_out.max_btv_simulated_Nm) << " |\n"
       << "| temperature RMS error [C] | - | " << fmt(d.all.temperature_rms_error_C) << " | "
       << fmt(b.all.temperature_rms_error_C) << " | " << fmt(a.all.temperature_rms_error_C)
       << " | - |\n"
       << "| stop time [s] (free-running check) | " << fmt(v("stop_time_measured_s")) << " | "
       << fmt(v("stop_time_free_running_default_s")) << " | "
       << fmt(v("stop_time_free_running_calibrated_s")) << " | - | - |\n"
       << "| feature excess | - | " << fmt(d.all.feature_excess) << " | "
       << fmt(b.fit.feature_excess) << " / " << fmt(b.held_out.feature_excess) << " | "
       << fmt(a.fit.feature_excess) << " / " << fmt(a.held_out.feature_excess) << " | - |\n\n";
  }
  md << "NRMSE = RMS(measured - simulated) / measured range (0.5-99.5 % quantiles). The measured "
        "BPV/BTV include the noise's peak-to-peak.\n\n";
  md << "## Cost\n\n| phase | judder runs | time |\n|---|---|---|\n"
     << "| calibration | " << result.judder_runs_calibration << " | "
     << fmt(result.wall_calibration_s, 3) << " s wall |\n"
     << "| screening | " << result.judder_runs_screening << " | " << fmt(result.wall_screening_s, 3)
     << " s wall |\n"
     << "| validation (joint refits, held-out) | " << result.judder_runs_validation << " | "
     << fmt(result.wall_validation_s, 3) << " s wall |\n"
     << "| final fit | " << result.judder_runs_final << " | " << fmt(result.wall_final_s, 3)
     << " s wall |\n\n";
  md << "## Figures\n\n";
  if (have_plots)
    md << "![measured vs simulated](measured_vs_simulated.png)\n\n"
       << "![residuals before and after](residuals.png)\n\n"
       << "![order envelopes of the residual](residual_orders.png)\n\n";
  else
    md << T(plot_note) << ".\n\n";
  md << "Data: `channels_before_after.csv`, `residual_features.csv`"
     << (campaign.n_runs() > 1 ? " (run 1; the others in `runs/`)" : "")
     << ", `summary.json`; `calibrated_baseline.prm`, `fitted_effects.prm`.\n";
  common::write_file_atomically(out / "summary.json", [&](std::ostream& os) {
    os << sj.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
  common::write_file_atomically(out / "report.md", [&](std::ostream& os) { os << md.str(); });
  out_folder.commit();
  if (!quiet)
    std::cout << result.verdict << "\n";
  return 0;
}

} // namespace closeloop
