#include "judder/judder_stage.h"

#include "judder/dtv0_option.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/dtv0_checks.h"
#include "common/errors.h"
#include "common/face_runout.h"
#include "common/output_folder.h"
#include "common/text.h"
#include "judder/analysis/run_analysis.h"
#include "judder/judder_parameters.h"
#include "judder/judder_simulation.h"
#include "judder/physical_validity.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace judder {

namespace {
// The paper's "without T-M" simulation (Section 5.2; NOTES 1), for the summary's comparison.
struct PaperFigure {
  const char* key;
  const char* figure_key;
  double value;
};
const PaperFigure paper_without_tm[] = {{"pressure_min_bar", "pressure_min_bar", 42.1},
                                        {"pressure_max_bar", "pressure_max_bar", 48.9},
                                        {"max_bpv_bar", "max_bpv_bar", 6.5},
                                        {"torque_min_Nm", "torque_min_Nm", 464.1},
                                        {"torque_max_Nm", "torque_max_Nm", 800.4},
                                        {"max_btv_Nm", "max_btv_Nm", 114.2},
                                        {"stop_time_s", "stop_time_s", 6.15}};

double friction_work(const JudderSeries& s) {
  // int M_b omega dt by trapezoids over the samples [J].
  double w = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double p0 = s.torque_Nm[i - 1] * s.speed_rpm[i - 1] * M_PI / 30;
    const double p1 = s.torque_Nm[i] * s.speed_rpm[i] * M_PI / 30;
    w += 0.5 * (p0 + p1) * (s.time_s[i] - s.time_s[i - 1]);
  }
  return w;
}

void require_finite(const JudderSeries& s) {
  const std::vector<double>* cols[] = {
      &s.time_s,  &s.speed_rpm, &s.angle_deg, &s.revolutions,       &s.pressure_bar,
      &s.bpv_bar, &s.torque_Nm, &s.btv_Nm,    &s.caliper_accel_ms2, &s.mu};
  for (const auto* c : cols)
    for (std::size_t i = 0; i < c->size(); ++i)
      if (!std::isfinite((*c)[i]))
        throw common::NumericalError(common::cat("judder: non-finite output at t = ", s.time_s[i],
                                                 " s; nothing was written"));
}
} // namespace

void JudderStage::declare_parameters(common::ParameterHandler& prm) {
  JudderRunParameters::declare(prm); // also the shared Stop and Brake entries
  analysis::AnalysisOptions::declare_parameters(prm);
}

void JudderStage::resolve_parameters(const Inputs& in, common::ParameterHandler& prm) {
  declare_parameters(prm);
  in.stop.write(prm);
  in.brake.write(prm);
  in.parameters.apply(prm);
  common::require_shared_quantities_unchanged(prm, &in.stop, &in.brake,
                                              "judder: " + in.parameters.describe());
  if (in.dtv0)
    require_dtv0_entries_agree(prm, *in.dtv0,
                               in.dtv0->origin.empty() ? std::string("the DTV0 given to judder")
                                                       : in.dtv0->origin,
                               "the judder's " + in.parameters.describe(), "drop");
  if (in.thermal_table)
    require_thermal_table_entry_agrees(
        prm, *in.thermal_table,
        in.thermal_table->empty()
            ? std::string("the judder stage without T-M (run gives the judder stages their "
                          "tables: none without T-M, the thermal stage's with T-M)")
            : "the DTV_T table '" + common::printable(in.thermal_table->string()) +
                  "' given to judder",
        "the judder's " + in.parameters.describe(), "drop");
  prm.enter_subsection("Excitation");
  if (in.dtv0) {
    using S = common::Dtv0Input::Source;
    const common::Dtv0Input& d = *in.dtv0;
    prm.set("DTV0 source", d.source == S::file        ? "file"
                           : d.source == S::harmonics ? "harmonics"
                                                      : "none");
    if (d.source == S::file)
      prm.set("DTV0 file", d.file.string());
    if (d.source == S::harmonics)
      prm.set("DTV0 harmonics", d.harmonics);
  }
  if (in.thermal_table)
    prm.set("Thermal table", in.thermal_table->string());
  prm.leave_subsection();
  if (in.quiet) {
    prm.enter_subsection("Output");
    prm.set("Quiet", "true");
    prm.leave_subsection();
  }
}

std::string JudderStage::parameters_text(const Inputs& in) {
  common::ParameterHandler prm;
  resolve_parameters(in, prm);
  return common::parameters_as_text(prm);
}

// A line pressure outside the friction table's pressures is legal (the factors are extended
// linearly, and the brake pressure varies a few bar around it anyway), but the further it lies
// the more the friction curve is a guess: say so, with the peak mu it comes to.
static void warn_if_friction_table_extended(const JudderRunParameters& params) {
  if (params.model.constant_mu)
    return;
  const auto& P = params.friction.pressures_bar;
  const double p = params.stop.line_pressure_bar;
  if (P.empty() || (p >= P.front() && p <= P.back()))
    return;
  const MagicFormulaFriction law(params.friction);
  const double p_end = p > P.back() ? P.back() : P.front();
  std::cerr << common::cat("[judder] warning: Stop/Line pressure = ", p,
                           " bar lies outside Friction/Table pressures (", P.front(), "-", P.back(),
                           " bar): the friction factors are extended linearly, to a "
                           "peak mu D = ",
                           law.factors(p).D, " against ", law.factors(p_end).D, " at ", p_end,
                           " bar; give the table at that pressure if it is known\n");
}

// The analysis needs the orders it maps resolved and at least one revolution: checked before the
// integration, naming the settings (after it, "no complete revolution" named none of them).
static void require_analysable_output(const JudderRunParameters& params,
                                      const analysis::AnalysisOptions& aopt) {
  const double n0 = params.stop.initial_speed_rpm;
  const double f_max = aopt.max_order * n0 / 60.0;
  common::require(params.sample_rate_Hz > 2.0 * f_max,
                  common::cat("Output/Sample rate = ", params.sample_rate_Hz,
                              " Hz cannot resolve Analysis/Max order = ", aopt.max_order,
                              " at Stop/Initial speed = ", n0, " rpm (", f_max,
                              " Hz): expected above twice that, ", 2.0 * f_max,
                              " Hz (default 2000 Hz), or Output/Write analysis = false"));
  // One stop, one definition: the record ends at Stop/Standstill speed, and the figures call the
  // disc stopped at Analysis/Stop speed; above it, the run would say stopped and the figures not.
  common::require(params.standstill_speed_rpm <= aopt.stop_speed_rpm,
                  common::cat("Stop/Standstill speed = ", params.standstill_speed_rpm,
                              " rpm is above Analysis/Stop speed = ", aopt.stop_speed_rpm,
                              " rpm: the record ends before the speed the analysis calls "
                              "stopped; expected Analysis/Stop speed >= Stop/Standstill speed "
                              "(defaults: 1 rpm both), or Output/Write analysis = false"));
  const double t_rev = 60.0 / n0;
  common::require(params.max_duration_s >= t_rev,
                  common::cat("Stop/Maximum duration = ", params.max_duration_s,
                              " s ends the run before the disc's first revolution (", t_rev,
                              " s at Stop/Initial speed = ", n0,
                              " rpm): the analysis needs whole revolutions; expected at least ",
                              t_rev, " s, or Output/Write analysis = false"));
}

// Findings about the stop as it ran, printed with --quiet too: a stop that did not end within
// Stop/Maximum duration (before, only the progress line "NOT ended", which --quiet hid), and a
// thermal table whose time axis does not span the stop (another stop's table, or time_s in ms:
// its last row held over most of the stop, or only its first microseconds used, without a word).
static void warn_about_the_stop(const JudderRun& run,
                                const ThicknessExcitation& excitation,
                                const JudderRunParameters& params) {
  if (!run.stopped)
    std::cerr << common::cat(
        "[judder] warning: the stop did not end within Stop/Maximum duration = ",
        params.max_duration_s, " s (the disc still at ", run.final_speed_rpm,
        " rpm, above Stop/Standstill speed = ", params.standstill_speed_rpm,
        " rpm): the results are of a partial stop; check the brake torque (Stop/Line pressure, "
        "the friction coefficient) against the rotating inertia, or raise the duration\n");
  if (!excitation.has_thermal() || !(run.stop_time_s > 0))
    return;
  const std::string table = params.thermal_table ? std::string("the in-memory DTV_T table")
                                                 : "Excitation/Thermal table = '" +
                                                       common::printable(params.thermal_file) + "'";
  for (const auto& w : thermal_table_span_warnings(
           excitation.thermal_start_s(), excitation.thermal_end_s(), run.stop_time_s, table,
           common::cat("the stop lasts ", run.stop_time_s, " s")))
    std::cerr << "[judder] warning: " << w << "\n";
}

// Seventh probe: entries the DTV0 source does not read were recorded and ignored without a word
// (DTV0 radius = 2000 mm, DTV0 file harmonics = 1 beside the default harmonics), as a DTV0 file
// the source does not select is refused (JudderRunParameters::parse); and harmonics in metres
// (2:4.6e-5:0, 0.0001 um peak-to-peak) ran without the unit warning a file in mm gets.
static void check_dtv0_entries(const JudderRunParameters& params) {
  if (params.dtv0_source != "file") {
    const std::string source = "Excitation/DTV0 source = " + params.dtv0_source;
    common::require(params.dtv0_radius_mm == 0,
                    common::cat("Excitation/DTV0 radius = ", params.dtv0_radius_mm,
                                " mm is set, but ", source,
                                " would ignore it: the radius selects the ring of a DTV0 file; "
                                "leave it at 0, or set Excitation/DTV0 source = file (or give the "
                                "file with --dtv)"));
    common::require(params.dtv0_file_harmonics == default_dtv0_file_harmonics,
                    common::cat("Excitation/DTV0 file harmonics = ", params.dtv0_file_harmonics,
                                " is set, but ", source,
                                " would ignore it: it counts the orders kept of a DTV0 file; "
                                "leave it at ",
                                default_dtv0_file_harmonics,
                                ", or set Excitation/DTV0 source = file (or give the file with "
                                "--dtv)"));
  }
  if (params.dtv0_source == "harmonics") {
    const double pp = common::max_dtv0_peak_to_peak_um(common::FaceRunout::from_dtv_harmonics(
        common::parse_harmonics(params.dtv0_harmonics, "Excitation/DTV0 harmonics")));
    // Beyond any disc's DTV0: the mesher's and the measured-run reader's bound (ninth probe:
    // 2:900:0, 1800 um, ran to exit 0 with the contacts lifting off every turn).
    common::require_plausible_dtv0(
        pp, "Excitation/DTV0 harmonics = " + common::shown_value(params.dtv0_harmonics), "",
        "the amplitudes are in um and half the peak-to-peak ('2:45:0' is 90 um peak-to-peak)");
    // Harmonics that sum to no DTV0 at all (one order of 0 um: eighth probe) excite nothing,
    // as a DTV0 file of zero DTV warns and a case's Inputs/DTV0 scale = 0 is refused.
    if (pp < 1e-9)
      std::cerr << "[judder] warning: Excitation/DTV0 harmonics = "
                << common::shown_value(params.dtv0_harmonics)
                << " give a zero DTV0: nothing excites the judder (Excitation/DTV0 source = none "
                   "says so)\n";
    if (const auto w = common::dtv0_resolution_warning(
            pp, "Excitation/DTV0 harmonics = " + common::shown_value(params.dtv0_harmonics), "",
            "are the amplitudes in m or mm? They are in um, each half its order's "
            "peak-to-peak");
        !w.empty())
      std::cerr << "[judder] warning: " << w << "\n";
  }
}

// Geometry/Contact spacing (the disc angle between the DTV sampling points P1, P2, P3) and
// Geometry/L1 (their tangential distance, the lever arms) describe one distance at R_e: 12 deg
// and 20 mm / 95.7 mm = 11.97 deg by default. Beyond a factor 2 apart they are not one geometry
// (seventh probe: 0.21, in radians, beside 11.97 deg ran without a word). Within it a caliper of
// another disc size (R_e of 60-150 mm with the default L1: 19-7.6 deg) keeps its defaults.
static void warn_if_contact_spacing_contradicts_l1(const JudderRunParameters& params) {
  const double from_l1_deg =
      params.model.L1 / (params.brake.effective_radius_mm * 1e-3) * 180.0 / M_PI;
  const double spacing = params.model.contact_spacing_deg;
  // 0 (its declared minimum: the three contacts at one angle) is the widest contradiction of all
  // (eighth probe: it was let through).
  if (spacing >= 0.5 * from_l1_deg && spacing <= 2.0 * from_l1_deg)
    return;
  const double as_deg = spacing * 180.0 / M_PI;
  std::cerr << common::cat("[judder] warning: Geometry/Contact spacing = ", spacing,
                           " deg, but Geometry/L1 = ", params.model.L1,
                           " m at Brake/Effective radius = ", params.brake.effective_radius_mm,
                           " mm puts the disc contacts ", from_l1_deg,
                           " deg apart (L1 / R_e): the two describe one distance",
                           std::abs(as_deg / from_l1_deg - 1) < 0.15
                               ? "; is the spacing in radians? (it is in deg)"
                               : "; check both",
                           "\n");
}

JudderStage::Outputs JudderStage::run(const Inputs& in) {
  common::ParameterHandler prm;
  resolve_parameters(in, prm);
  JudderRunParameters params = JudderRunParameters::parse(prm);
  if (in.dtv0 && in.dtv0->source == common::Dtv0Input::Source::file)
    params.dtv0_file_origin = in.dtv0->origin;
  analysis::AnalysisOptions aopt = analysis::AnalysisOptions::from_parameters(prm);
  aopt.check();
  if (params.write_analysis)
    require_analysable_output(params, aopt);
  warn_if_friction_table_extended(params);
  check_dtv0_entries(params);
  warn_if_contact_spacing_contradicts_l1(params);
  // The output folder is replaced as a whole: it must not hold an input (it would be deleted).
  common::require_output_holds_no_input(
      in.output, "judder --output",
      {{"the parameter file", in.parameters.file},
       {"the DTV0 file (--dtv / Excitation/DTV0 file)",
        params.dtv0_source == "file" ? std::filesystem::path(params.dtv0_file)
                                     : std::filesystem::path()},
       {"the thermal table (--dtvT / Excitation/Thermal table)", params.thermal_file}});
  common::OutputFolder out_folder(in.output, "judder");
  const std::filesystem::path out = out_folder.path();

  const auto excitation = make_excitation(params);
  const JudderSimulation sim(params, excitation);
  const JudderRun run = sim.run();
  require_finite(run.series);
  require_physical_results(run.series, params); // never a negative pressure or torque
  warn_about_the_stop(run, *excitation, params);

  // The figures first (they can fail on a too-short run), then the files.
  analysis::RunFigures figures;
  bool have_figures = false;
  if (params.write_analysis) {
    figures = analysis::compute_figures(run.series, aopt);
    have_figures = true;
  }

  common::CsvMetadata series_meta;
  series_meta.table_format = "brake-judder-timeseries/1";
  series_meta.description = {"brake-judder judder: 8-DOF model time series (docs/judder.md, "
                             "columns in docs/formats.md)",
                             "excitation: " + excitation->description()};
  series_meta.properties = {{"line_pressure_bar", params.stop.line_pressure_bar},
                            {"initial_speed_rpm", params.stop.initial_speed_rpm},
                            {"stop_time_s", run.stop_time_s},
                            {"excitation", excitation->description()}};
  run.series.write_csv(out / "timeseries.csv", series_meta);
  common::write_used_parameters(prm, out, "parameters");

  nlohmann::json j;
  j["format"] = "brake-judder-judder-summary/1";
  nlohmann::json inputs;
  inputs["excitation"] = excitation->description();
  inputs["dtv0_source"] = params.dtv0_source;
  inputs["dtv0_file"] = params.dtv0_file;
  inputs["thermal_table"] = params.thermal_file;
  inputs["with_thermo_mechanical_coupling"] = !params.thermal_file.empty() || params.thermal_table;
  inputs["dtv0_peak_to_peak_um"] = excitation->dtv0_peak_to_peak_um();
  inputs["line_pressure_bar"] = params.stop.line_pressure_bar;
  inputs["initial_speed_rpm"] = params.stop.initial_speed_rpm;
  inputs["initial_disc_temperature_C"] = params.stop.initial_temperature_C;
  inputs["rotating_inertia_kgm2"] = params.inertia();
  inputs["friction_model"] = params.model.constant_mu ? "constant" : "magic formula";
  inputs["friction_velocity_variable"] = MagicFormulaFriction::to_string(params.friction.velocity);
  inputs["friction_pressure_source"] =
      params.model.friction_pressure == JudderModel::FrictionPressure::applied ? "applied"
                                                                               : "instantaneous";
  inputs["auxiliary_friction"] =
      params.model.auxiliary == JudderModel::AuxiliaryFriction::coulomb ? "coulomb" : "linear";
  j["inputs"] = inputs;

  // Which inputs are calibrated rather than taken from the paper.
  nlohmann::json cal = nlohmann::json::array();
  {
    const bool uses_default =
        params.dtv0_source == "harmonics" && params.dtv0_harmonics == calibrated_dtv0_harmonics;
    cal.push_back({{"parameter", "Excitation/DTV0 harmonics"},
                   {"value", params.dtv0_harmonics},
                   {"used_in_this_run", uses_default},
                   {"calibrated_against",
                    "paper Section 5.2, without T-M: max BPV 6.5 bar (per-revolution "
                    "peak-to-peak, 45 bar, 1200 rpm); the paper's Fig. 9 DTV0 is not available"},
                   {"figures_affected",
                    {"max_bpv_bar", "pressure_min_bar", "pressure_max_bar", "max_btv_Nm",
                     "torque_min_Nm", "torque_max_Nm"}}});
  }
  j["calibrated_inputs"] = cal;

  nlohmann::json r;
  r["stop_time_s"] = run.stop_time_s;
  r["stopped"] = run.stopped;
  r["final_speed_rpm"] = run.final_speed_rpm;
  r["n_samples"] = run.series.size();
  r["n_steps"] = run.n_steps;
  r["n_rejected_steps"] = run.n_rejected;
  r["n_startup_steps"] = run.n_startup_steps; // the revolutions at frozen speed before t = 0
  r["n_rhs_evaluations"] = run.n_rhs;
  r["wall_time_s"] = run.wall_time_s;
  r["kinetic_energy_J"] = run.kinetic_energy_J;
  r["friction_work_J"] = friction_work(run.series);
  {
    nlohmann::json e;
    for (int i = 0; i < 18; ++i)
      if (run.error_dominated_by[i] > 0)
        e[state_names[i]] = run.error_dominated_by[i];
    r["steps_error_dominated_by"] = e;
  }
  j["run"] = r;

  if (have_figures) {
    j["figures"] = figures.to_json();
    nlohmann::json cmp = nlohmann::json::array();
    for (const auto& pf : paper_without_tm) {
      const double v = pf.key == std::string("stop_time_s")
                           ? run.stop_time_s
                           : j["figures"].value(pf.figure_key, std::nan(""));
      cmp.push_back({{"figure", pf.key},
                     {"paper_without_tm", pf.value},
                     {"this_run", v},
                     {"relative_deviation", (v - pf.value) / pf.value}});
    }
    j["comparison_with_paper_without_tm"] = cmp;
    j["note"] = "max_bpv_bar / max_btv_Nm: largest per-revolution peak-to-peak in the analysis "
                "window (the paper's 'max BPV', NOTES 1); bpv_range_bar / btv_range_Nm: global "
                "max - min";
  }
  common::write_file_atomically(out / "summary.json", [&](std::ostream& os) {
    os << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
  if (params.write_analysis)
    (void)analysis::analyse_run(run.series, aopt, out / "analysis");
  out_folder.commit();

  if (!params.quiet) {
    std::cerr << "[judder] stop " << (run.stopped ? "ended" : "NOT ended")
              << " at t = " << run.stop_time_s << " s; results in "
              << out_folder.final_path().string() << "\n";
    if (have_figures)
      std::cerr << common::cat(
          "[judder] P_b ", figures.pressure_min_bar, " - ", figures.pressure_max_bar,
          " bar, max BPV (per rev p-p) ", figures.max_bpv_bar, " bar; M_b ", figures.torque_min_Nm,
          " - ", figures.torque_max_Nm, " N m, max BTV ", figures.max_btv_Nm, " N m\n");
  }
  Outputs o;
  o.folder = out_folder.final_path();
  o.timeseries = o.folder / "timeseries.csv";
  o.summary = std::move(j);
  o.stop_time_s = run.stop_time_s;
  o.stopped = run.stopped;
  return o;
}

} // namespace judder
