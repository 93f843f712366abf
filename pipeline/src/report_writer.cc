#include "pipeline/report_writer.h"

#include "common/atomic_file.h"
#include "common/child_process.h"
#include "common/errors.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "common/script_path.h"
#include "fe_thermal/thermal_stage.h"
#include "pipeline/growth_outlook.h"
#include "pipeline/tei_margin.h"

#include "common/parameter_handler.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace pipeline {

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  common::require(in.good(), "report: cannot read '" + file.string() + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw common::InputError("report: '" + file.string() + "' is not valid JSON: " + e.what());
  }
}

double num(const nlohmann::json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_number())
    return nan;
  return j.at(key).get<double>();
}

nlohmann::json jnum(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nullptr;
}

std::string fmt(double x, int digits = 3) {
  if (!std::isfinite(x))
    return "–";
  std::ostringstream os;
  os << std::setprecision(digits) << std::fixed << x;
  std::string s = os.str();
  // trim trailing zeros of the fixed format (1.500 -> 1.5) but keep one digit
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0')
      s.pop_back();
    if (s.back() == '.')
      s.pop_back();
  }
  return s;
}

std::string pct(double x) {
  return std::isfinite(x) ? fmt(100 * x, 1) + " %" : "–";
}

struct Row {
  std::string group; // "without T-M", "with T-M", "thermal"
  std::string quantity;
  std::string unit;
  double paper = nan;      // the paper's simulation
  double experiment = nan; // the paper's measurement
  double ours = nan;
  std::string status; // calibrated | predicted
  std::string note;
  double deviation() const {
    return std::isfinite(paper) && std::isfinite(ours) && paper != 0 ? (ours - paper) / paper : nan;
  }
};

} // namespace

fs::path pipeline_script_folder() {
  if (const char* env = std::getenv("BRAKE_PIPELINE_SCRIPTS"); env && *env)
    return env;
  // The installed tree's share/brake-judder/, or <source>/pipeline/scripts.
  const fs::path script = common::find_script("plot_report.py", "pipeline/scripts/plot_report.py");
  return script.empty() ? common::source_tree() / "pipeline" / "scripts" : script.parent_path();
}

ReportWriter::ReportWriter(const CaseParameters& p, fs::path run_folder)
    : p_(p)
    , out_(std::move(run_folder)) {}

void ReportWriter::set_coupling_passes(fs::path thermal_folder,
                                       fs::path with_tm_folder,
                                       nlohmann::json passes,
                                       std::string status) {
  thermal_folder_ = std::move(thermal_folder);
  with_tm_folder_ = std::move(with_tm_folder);
  passes_ = std::move(passes);
  coupling_status_ = std::move(status);
}

nlohmann::json ReportWriter::write(const std::vector<StageOutcome>& stages,
                                   double elapsed_s) const {
  // The report folder is replaced as a whole once complete (figures of an earlier run that this
  // run does not draw cannot survive beside the new report).
  common::OutputFolder report_folder(out_ / "report", "run (report)");
  const fs::path report = report_folder.path();
  const nlohmann::json mesh = read_json(out_ / "mesh" / "mesh_report.json");
  const nlohmann::json jwo = read_json(out_ / "judder" / "without_tm" / "summary.json");
  const bool tm = p_.thermo_mechanical;
  const nlohmann::json jw =
      tm ? read_json(out_ / with_tm_folder_ / "summary.json") : nlohmann::json::object();
  const nlohmann::json th =
      tm ? read_json(out_ / thermal_folder_ / "summary.json") : nlohmann::json::object();
  const bool two_way = tm && passes_.size() > 1;
  const nlohmann::json cmp =
      tm ? read_json(out_ / "compare" / "comparison.json") : nlohmann::json::object();
  const nlohmann::json fwo = jwo.value("figures", nlohmann::json::object());
  const nlohmann::json fw = jw.value("figures", nlohmann::json::object());

  // Is this the paper's case with the calibrated DTV0? (Then the without-T-M max BPV is the
  // calibration target, not a prediction.)
  bool dtv0_calibrated = false;
  for (const auto& c : jwo.value("calibrated_inputs", nlohmann::json::array()))
    if (c.value("parameter", "") == "Excitation/DTV0 harmonics" &&
        c.value("used_in_this_run", false))
      dtv0_calibrated = true;
  const bool paper_case = std::abs(p_.stop.line_pressure_bar - 45) < 1e-9 &&
                          std::abs(p_.stop.initial_speed_rpm - 1200) < 1e-9 &&
                          std::abs(p_.stop.initial_temperature_C - 50) < 1e-9 &&
                          p_.brake == common::BrakeGeometry(); // the paper's R_e and s

  std::vector<Row> rows;
  const auto add = [&](const std::string& g, const std::string& q, const std::string& u,
                       double paper, double exp, double ours, const std::string& status,
                       const std::string& note = "") {
    rows.push_back({g, q, u, paper, exp, ours, status, note});
  };
  const std::string pred_wo = dtv0_calibrated ? "predicted (DTV0 calibrated)" : "predicted";
  const std::string wo = "without T-M", w = "with T-M";
  add(wo, "brake pressure min", "bar", 42.1, nan, num(fwo, "pressure_min_bar"), pred_wo);
  add(wo, "brake pressure max", "bar", 48.9, nan, num(fwo, "pressure_max_bar"), pred_wo);
  add(wo, "max BPV (per-rev p-p)", "bar", 6.5, nan, num(fwo, "max_bpv_bar"),
      dtv0_calibrated ? "calibrated" : "predicted",
      dtv0_calibrated ? "DTV0 amplitude fitted to it (Fig. 9 not available)" : "");
  add(wo, "brake torque min", "N·m", 464.1, nan, num(fwo, "torque_min_Nm"), pred_wo);
  add(wo, "brake torque max", "N·m", 800.4, nan, num(fwo, "torque_max_Nm"), pred_wo);
  add(wo, "max BTV (per-rev p-p)", "N·m", 114.2, nan, num(fwo, "max_btv_Nm"), pred_wo);
  add(wo, "stop time", "s", 6.15, nan,
      num(jwo.value("run", nlohmann::json::object()), "stop_time_s"), "predicted",
      "friction-law variant chosen by fit, docs/judder.md");
  add(wo, "BPV dominant order", "-", 2, nan, num(fwo, "bpv_dominant_order"), "predicted");
  add(wo, "BTV frequency at start", "Hz", 40, nan, num(fwo, "btv_dominant_frequency_at_start_Hz"),
      "predicted");
  double c_p = nan, c_m = nan;
  if (tm) {
    add(w, "brake pressure min", "bar", 39.6, 39.9, num(fw, "pressure_min_bar"), "predicted");
    add(w, "brake pressure max", "bar", 51.9, 51.5, num(fw, "pressure_max_bar"), "predicted");
    add(w, "max BPV (per-rev p-p)", "bar", 12.3, 11.3, num(fw, "max_bpv_bar"), "predicted");
    add(w, "brake torque min", "N·m", 463.5, 499.4, num(fw, "torque_min_Nm"), "predicted");
    add(w, "brake torque max", "N·m", 854.4, 818.5, num(fw, "torque_max_Nm"), "predicted");
    add(w, "max BTV (per-rev p-p)", "N·m", 215.8, 199.8, num(fw, "max_btv_Nm"), "predicted");
    const std::string def = cmp.value("contribution_definition", "");
    c_p = num(cmp["contribution_pressure"].value(def, nlohmann::json::object()),
              "max_c_average_smoothed_pct");
    c_m = num(cmp["contribution_torque"].value(def, nlohmann::json::object()),
              "max_c_average_smoothed_pct");
    add(w, "T-M contribution C_a, pressure (max)", "%", 45, nan, c_p, "predicted",
        "definition: " + def);
    add(w, "T-M contribution C_a, torque (max)", "%", 50, nan, c_m, "predicted",
        "definition: " + def);
    add("thermal", "peak friction-face temperature", "°C", 300, nan,
        num(th, "peak_surface_temperature_C"), "predicted",
        "paper: stays within 100-300 °C; the deviation is to the upper bound");
    // Like with like: the paper's 269 kJ is the energy the brake dissipates (the kinetic energy
    // 1/2 I w0^2 of the 1200 rpm stop, NOTES §3), so it is set beside our friction work
    // int mu P_b s w (R_c,i + R_c,o) dt (the FE's friction heat divided by the disc share eta);
    // the heat into the disc (eta times that) is a row of its own, the paper giving no number.
    const nlohmann::json energy = th.value("energy_J", nlohmann::json::object());
    const double eta = num(th, "heat_partition_disc_share");
    add("thermal", "energy dissipated by friction over the stop", "kJ", 269, nan,
        num(energy, "friction_heat") / eta / 1e3, "predicted",
        "paper: kinetic energy 1/2 I w0^2 at 1200 rpm (NOTES §3); ours: FE friction work "
        "int mu P_b s w (R_c,i + R_c,o) dt on the judder history");
    add("thermal", "heat partition, disc share eta", "-", nan, nan, eta, "predicted",
        "paper: 'nearly all into the disc', no number; ours: partition of docs/fe_thermal.md");
    add("thermal", "heat into the disc over the stop", "kJ", nan, nan, num(energy, "heat_in") / 1e3,
        "predicted", "eta x energy dissipated");
  }

  // The traced cause of with-T-M misses (NOTES §3), from this run's own numbers. The judder model
  // is linear in the thickness excitation to a good approximation, so this run's own gain
  // g = BPV / DTV0 (per um of 2nd-order peak-to-peak) tells which DTV_T the paper's with-T-M BPV
  // would need, to compare with what the FE predicts.
  const double dtv0_pp = num(jwo.value("inputs", nlohmann::json::object()), "dtv0_peak_to_peak_um");
  const double dtvT2 = num(th, "final_dtv_T_second_order_peak_to_peak_um");
  const double g_p = num(fwo, "max_bpv_bar") / dtv0_pp;
  const double g_m = num(fwo, "max_btv_Nm") / dtv0_pp;
  nlohmann::json trace;
  std::ostringstream cause;
  if (tm) {
    const double need_p = 12.3 / g_p - dtv0_pp, need_m = 215.8 / g_m - dtv0_pp;
    trace = {{"dtv0_peak_to_peak_um", jnum(dtv0_pp)},
             {"fe_final_dtv_T_second_order_peak_to_peak_um", jnum(dtvT2)},
             {"bpv_gain_bar_per_um", jnum(g_p)},
             {"btv_gain_Nm_per_um", jnum(g_m)},
             {"dtv_T_needed_for_paper_bpv_um", jnum(need_p)},
             {"dtv_T_needed_for_paper_btv_um", jnum(need_m)},
             {"in_phase_superposition_bpv_bar", jnum(g_p * (dtv0_pp + dtvT2))},
             {"in_phase_superposition_btv_Nm", jnum(g_m * (dtv0_pp + dtvT2))},
             {"dtv_T_share_of_total", jnum(dtvT2 / (dtv0_pp + dtvT2))}};
    cause << "This run's without-T-M gain is " << fmt(g_p, 4) << " bar and " << fmt(g_m, 3)
          << " N·m of max BPV/BTV per µm of 2nd-order DTV (DTV0 = " << fmt(dtv0_pp, 1)
          << " µm peak-to-peak). The FE stage predicts a 2nd-order DTV_T of " << fmt(dtvT2, 2)
          << " µm peak-to-peak at the end of the stop. Even added in phase with DTV0 that gives "
          << "at most " << fmt(g_p * (dtv0_pp + dtvT2), 2) << " bar BPV and "
          << fmt(g_m * (dtv0_pp + dtvT2), 1)
          << " N·m BTV (this run with T-M: " << fmt(num(fw, "max_bpv_bar"), 2) << " bar, "
          << fmt(num(fw, "max_btv_Nm"), 1)
          << " N·m). The paper's with-T-M 12.3 bar / 215.8 N·m would need a 2nd-order DTV_T of "
          << fmt(need_p, 1) << " / " << fmt(need_m, 1) << " µm peak-to-peak, "
          << fmt(need_p / dtvT2, 1)
          << " times what the FE predicts. The T-M contributions follow the same ratio: DTV_T is "
          << pct(dtvT2 / (dtv0_pp + dtvT2))
          << " of the total 2nd-order thickness variation, against the ≈ 45-50 % the paper "
             "reports. The gap is therefore in the thermally induced thickness variation (the FE "
             "stage's prediction, docs/fe_thermal.md), not in the judder model or the analysis; "
             "NOTES §3 estimates a few µm to ≈ 25 µm for the paper's stated mechanism.";
  }

  // Figures: the judder analysis's PNGs (Figs. 12-14), and the thermal ones drawn here.
  std::vector<std::pair<std::string, std::string>> figures; // file, caption
  std::string figure_note;
  const auto copy_png = [&](const fs::path& from, const std::string& to,
                            const std::string& caption) {
    std::error_code ec;
    if (fs::exists(from, ec)) {
      fs::copy_file(from, report / to, fs::copy_options::overwrite_existing, ec);
      common::require(!ec, "report: cannot copy '" + from.string() + "' to '" +
                               (report / to).string() + "': " + ec.message());
      figures.emplace_back(to, caption);
    }
  };
  if (p_.figures) {
    if (tm) {
      copy_png(out_ / "compare" / "compare_time.png", "fig12_time.png",
               "Fig. 12-like: speed, caliper acceleration, pressure, BPV, torque, BTV — without "
               "and with T-M");
      copy_png(out_ / "compare" / "envelopes.png", "envelopes.png",
               "Envelopes of pressure and torque (Section 5.2)");
      copy_png(out_ / "compare" / "fig14_contribution.png", "fig14_contribution.png",
               "Fig. 14-like: T-M contributions C_u, C_l, C_a over time");
    } else {
      copy_png(out_ / "judder" / "without_tm" / "analysis" / "fig12_time.png", "fig12_time.png",
               "Fig. 12-like: time histories without T-M");
    }
    copy_png(out_ / "judder" / "without_tm" / "analysis" / "fig13_waterfall.png",
             "fig13_waterfall_without_tm.png", "Fig. 13-like: waterfall without T-M");
    if (tm)
      copy_png(out_ / with_tm_folder_ / "analysis" / "fig13_waterfall.png",
               "fig13_waterfall_with_tm.png",
               two_way ? "Fig. 13-like: waterfall with T-M (last coupling pass)"
                       : "Fig. 13-like: waterfall with T-M");
    if (tm) {
      const fs::path script = pipeline_script_folder() / "plot_report.py";
      // matplotlib missing: a warning; any other failure or an interruption: an error.
      // Its output goes beside the report: kept when the script fails, removed when it worked.
      const fs::path log = out_ / "report-figures.log";
      std::error_code exists_ec;
      if (!fs::is_regular_file(script, exists_ec)) {
        // A build tree whose checkout moved, an installed tree without share/: the CSVs and
        // the report are complete, only the thermal figures are missing.
        figure_note = common::cat("thermal figures not drawn (", script.string(),
                                  " not found; set BRAKE_PIPELINE_SCRIPTS to the folder holding "
                                  "plot_report.py)");
        std::cerr << "[run] warning: " << figure_note << "\n";
      } else if (!common::run_plot_script(script, {out_.string(), report.string()}, log)) {
        figure_note = common::cat("thermal figures not drawn (", script.string(),
                                  ": python3-matplotlib missing)");
        std::cerr << "[run] warning: " << figure_note << "\n";
      }
      std::error_code ec;
      fs::remove(log, ec);
      for (const auto& [f, c] : std::vector<std::pair<std::string, std::string>>{
               {"fig07_temperature.png",
                "Figs. 7-like: friction-face temperatures at the thermocouples over the stop"},
               {"fig08_thickness_radii.png",
                "Fig. 8-like: thermal thickness change around the disc at several radii, 4 s"},
               {"fig10_dtvT.png",
                "Fig. 10-like: DTV_T at R_e around the disc at several times, and its map"}})
        if (fs::exists(report / f))
          // The plotting script reads thermal/, i.e. coupling pass 1.
          figures.emplace_back(f, two_way ? c + " (coupling pass 1, thermal/)" : c);
    }
  }

  // summary.json
  nlohmann::json s;
  s["format"] = "brake-judder-run-summary/1";
  s["case"] = {{"name", p_.name},
               {"description", p_.description},
               {"line_pressure_bar", p_.stop.line_pressure_bar},
               {"initial_speed_rpm", p_.stop.initial_speed_rpm},
               {"initial_disc_temperature_C", p_.stop.initial_temperature_C},
               {"effective_radius_mm", p_.brake.effective_radius_mm},
               {"piston_area_m2", p_.brake.piston_area_m2},
               {"pad_radii_mm", {p_.brake.pad_inner_radius_mm, p_.brake.pad_outer_radius_mm}},
               {"dtv0", p_.dtv0_file.empty() ? p_.dtv0_harmonics : p_.dtv0_file.string()},
               {"dtv0_scale", p_.dtv0_scale},
               {"coupling", tm ? "thermo-mechanical" : "none"}};
  for (const auto& st : stages)
    s["stages"][st.name] = {{"reused", st.reused},
                            {"elapsed_s", st.elapsed_s},
                            {"elapsed_when_run_s", st.run_elapsed_s},
                            {"fingerprint", st.fingerprint}};
  s["figures"]["without_tm"] = fwo;
  if (tm) {
    s["figures"]["with_tm"] = fw;
    s["figures"]["thermal"] = {
        {"peak_surface_temperature_C", th.value("peak_surface_temperature_C", nlohmann::json())},
        {"final_dtv_T_second_order_peak_to_peak_um", jnum(dtvT2)},
        {"final_mean_thickness_change_um",
         th.value("final_mean_thickness_change_um", nlohmann::json())},
        {"energy_J", th.value("energy_J", nlohmann::json())}};
    s["figures"]["contribution_pressure_max_pct"] = jnum(c_p);
    s["figures"]["contribution_torque_max_pct"] = jnum(c_m);
    s["trace_with_tm"] = trace;
    s["coupling_passes"] = passes_;
    s["coupling"] = {
        {"passes_requested", p_.coupling_passes},     {"passes_run", passes_.size()},
        {"tolerance", p_.coupling_tolerance},         {"status", coupling_status_},
        {"thermal_folder", thermal_folder_.string()}, {"with_tm_folder", with_tm_folder_.string()}};
  }
  // What could produce the paper's growth, for this run's conditions: the TEI margin with the
  // thermal stage's materials as it used them (its echoed parameters.prm) and the judder's stop.
  GrowthOutlook outlook;
  if (tm) {
    common::ParameterHandler thermal_prm;
    fe_thermal::ThermalStage::declare_parameters(thermal_prm);
    common::parse_parameter_file(thermal_prm, out_ / "thermal" / "parameters.prm");
    const double stop_time =
        num(jwo.value("run", nlohmann::json::object()), "stop_time_s");
    // The TEI margin is the report's reading of the run, not a stage: where its root search
    // fails (a probe: a disc expansion of 0.5 x 1e-6/K puts the onset near 518 m/s), the run's
    // results stand and the section says why it is missing; the run failed after every stage.
    try {
      const TeiMargin margin = tei_margin(p_.stop, p_.brake, stop_time, thermal_prm);
      outlook = growth_outlook(margin, trace, s.value("coupling_passes", nlohmann::json()));
    } catch (const common::NumericalError& e) {
      std::cerr << "[run] warning: report: the TEI margin could not be computed: " << e.what()
                << "\n";
      outlook.json = {{"status", "not computed"}, {"reason", e.what()}};
      outlook.markdown = std::string("The TEI margin could not be computed for this run's "
                                     "materials and stop: ") +
                         e.what() + "\n";
    }
    s["growth_outlook"] = outlook.json;
  }
  nlohmann::json table = nlohmann::json::array();
  for (const auto& r : rows)
    table.push_back({{"group", r.group},
                     {"quantity", r.quantity},
                     {"unit", r.unit},
                     {"paper_simulation", jnum(r.paper)},
                     {"paper_experiment", jnum(r.experiment)},
                     {"this_run", jnum(r.ours)},
                     {"relative_deviation", jnum(r.deviation())},
                     {"status", r.status},
                     {"note", r.note}});
  s["paper_comparison"] = table;
  s["paper_case"] = paper_case;

  // report.md
  std::ostringstream md;
  md << "# Brake judder with thermo-mechanical coupling — case `" << p_.name << "`\n\n"
     << p_.description << "\n\n"
     << "P0 = " << fmt(p_.stop.line_pressure_bar) << " bar, initial speed "
     << fmt(p_.stop.initial_speed_rpm) << " rpm, initial disc temperature "
     << fmt(p_.stop.initial_temperature_C) << " °C, DTV0: "
     << (p_.dtv0_file.empty() ? "harmonics `" + p_.dtv0_harmonics + "`"
                              : "file `" + p_.dtv0_file.string() + "`")
     << (p_.dtv0_scale != 1 ? " × " + fmt(p_.dtv0_scale) : std::string()) << ", DTV0 at R_e "
     << fmt(dtv0_pp, 1)
     << " µm peak-to-peak. Mesh: " << mesh.value("n_cells", nlohmann::json(nullptr)).dump()
     << " hexahedra.\n\n"
     << "Chain: mesh → judder without T-M (DTV0) → thermal FE driven by that run's speed, "
        "pressure and friction history → judder with T-M (DTV0 + DTV_T, Eq. 16) → compare → "
        "report. Reproduce with `brake-judder run original.prm` (inputs in `inputs/`).\n\n";
  md << "## Stages\n\n| stage | status | wall-clock [s] |\n|---|---|---|\n";
  for (const auto& st : stages)
    md << "| " << st.name << " | " << (st.reused ? "reused (inputs unchanged)" : "run") << " | "
       << fmt(st.reused ? st.run_elapsed_s : st.elapsed_s, 2) << (st.reused ? " (when run)" : "")
       << " |\n";
  md << "| total of this invocation | | " << fmt(elapsed_s, 2) << " |\n\n";

  md << "## The paper's numbers beside ours\n\n"
     << (paper_case ? ""
                    : "**This is not the paper's case** (45 bar, 1200 rpm, 50 °C): the paper's "
                      "numbers are shown for orientation only.\n\n")
     << "BPV/BTV: largest per-revolution peak-to-peak in the analysis window (NOTES §1). "
        "Deviation: (ours − paper simulation) / paper simulation. *calibrated*: an input was "
        "fitted to this number; *predicted*: not fitted.\n\n"
     << "| group | quantity | paper (sim.) | paper (exp.) | this run | deviation | status | "
        "note |\n|---|---|---|---|---|---|---|---|\n";
  bool any_miss = false;
  for (const auto& r : rows) {
    const double d = r.deviation();
    const bool miss = r.group == w && std::isfinite(d) && std::abs(d) > 0.15;
    any_miss = any_miss || miss;
    md << "| " << r.group << " | " << r.quantity << " [" << r.unit << "] | " << fmt(r.paper, 2)
       << " | " << fmt(r.experiment, 2) << " | " << fmt(r.ours, 2) << " | "
       << (std::isfinite(d) ? (miss ? "**" + pct(d) + "**" : pct(d)) : "–") << " | " << r.status
       << " | " << r.note << " |\n";
  }
  if (tm) {
    md << "\n## With T-M: where the prediction misses, and why\n\n";
    md << (any_miss ? "Rows in bold miss the paper's with-T-M simulation by more than 15 %. "
                    : "Every with-T-M row is within 15 % of the paper. ")
       << cause.str() << "\n";
    md << "\n## What could produce the paper's with-T-M growth\n\n" << outlook.markdown;
  }
  if (two_way) {
    md << "\n## Two-way coupling\n\n"
       << "Pass 1 is the one-way chain (the FE on the judder without T-M); pass k >= 2 drives the "
          "FE with pass k-1's with-T-M judder history, its pad positions weighted by that "
          "history's clamp force and friction energy per disc angle, and reruns the judder with "
          "the new DTV_T. The with-T-M rows above and the comparison are the last pass's ("
       << with_tm_folder_.string() << ", " << thermal_folder_.string()
       << "). Change: relative change of the final 2nd-order DTV_T against the previous pass "
          "(tolerance "
       << pct(p_.coupling_tolerance) << "). **" << coupling_status_ << ".**\n\n"
       << "| pass | weighting | DTV_T 2nd order at the end [µm p-p] | max BPV [bar] | max BTV "
          "[N·m] | change | wall-clock [s] |\n|---|---|---|---|---|---|---|\n";
    for (const auto& r : passes_) {
      const nlohmann::json& c = r.at("relative_change");
      md << "| " << r.at("pass").get<int>() << " | " << r.value("pad_position_weighting", "")
         << " | " << fmt(num(r, "final_dtv_T_second_order_peak_to_peak_um"), 3) << " | "
         << fmt(num(r, "max_bpv_bar"), 3) << " | " << fmt(num(r, "max_btv_Nm"), 2) << " | "
         << (c.is_number()   ? fmt(100 * c.get<double>(), 3) + " %"
             : c.is_string() ? c.get<std::string>()
                             : "–")
         << " | " << fmt(num(r, "wall_time_s"), 1) << (r.value("reused", false) ? " (reused)" : "")
         << " |\n";
    }
  }
  md << "\n## Figures\n\n";
  if (!figure_note.empty())
    md << "*" << figure_note << "*\n\n";
  for (const auto& [f, c] : figures)
    md << "### " << c << "\n\n![" << c << "](" << f << ")\n\n";
  if (tm)
    md << "## ParaView\n\n`thermal/thermal.pvd` holds the FE series in physical time with named "
          "fields (`temperature_C`, `displacement_m`, ...; cell field `material_id`), "
          "`thermal/thermal_faces.pvd` the boundary faces (cell field `boundary_id`: Threshold "
          "10-11 for the friction faces; `thickness_change_um`). `/usr/bin/python3 "
          "pipeline/scripts/render_views.py <run folder>` renders the standard views "
          "(temperature and thickness change at 4 s) to PNG offscreen with VTK's python.\n";
  const std::string text = md.str();
  common::write_file_atomically(report / "report.md", [&](std::ostream& os) { os << text; });
  report_folder.commit();
  return s;
}

} // namespace pipeline
