#include "tei/tei_command.h"

#include "common/atomic_file.h"
#include "common/child_process.h"
#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/material_plausibility.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "common/script_path.h"
#include "tei/tei_parameters.h"

#include "common/parameter_handler.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace tei {

namespace {

const char* usage =
    "usage: brake-judder tei [params.prm|.json] [--output DIR] [--set \"Section/Entry=value\"]...\n"
    "                        [--print-parameters] [--quiet] [--help]\n\n"
    "Thermoelastic instability (TEI) of the disc sliding between its two pads: the 2D eigenvalue\n"
    "problem of Lee and Barber (1993) with the pad as a lining bonded to its backplate (or as a\n"
    "half-plane). For each circumferential order n (wavenumber n / R_e) and for both disc modes\n"
    "(symmetric: thickness variation; antisymmetric: waviness) it prints the critical sliding\n"
    "speed, the growth rate at the stop's initial speed and the amplification over the stop.\n"
    "Writes into DIR (default results/tei): tei.csv, summary.json, parameters.prm/.json and\n"
    "tei.png. docs/fe_thermal-tei.md has the model and its verification.\n\n"
    "examples:\n"
    "  brake-judder tei --output out/tei                        # the paper's disc and pads\n"
    "  brake-judder tei --set \"Stop/Initial speed=3000\" --output out/tei-3000rpm\n"
    "  brake-judder tei --print-parameters > tei.prm\n";

// An installed tree's <prefix>/share/brake-judder/plot_tei.py, else the checkout's
// fe_thermal/tei/scripts/plot_tei.py (common/script_path.h). BRAKE_JUDDER_TEI_PLOT_SCRIPT wins.
std::filesystem::path plot_script() {
  std::error_code ec;
  if (const char* env = std::getenv("BRAKE_JUDDER_TEI_PLOT_SCRIPT"); env && *env)
    return std::filesystem::exists(env, ec) ? std::filesystem::path(env) : std::filesystem::path();
  return common::find_script("plot_tei.py", "fe_thermal/tei/scripts/plot_tei.py");
}

std::string number(double v, const char* format = "%.6g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

const char* mode_name(DiscMode m) {
  return m == DiscMode::symmetric ? "symmetric" : "antisymmetric";
}

} // namespace

int tei_command(const std::vector<std::string>& args) {
  const common::CommandLine cl(args, {"--output", "--set"},
                               {"--print-parameters", "--help", "--quiet"});
  if (const auto status = common::answer_help_or_print_parameters(cl, usage, TeiParameters::declare))
    return *status;
  cl.require_at_most_positional(1, usage);
  common::ParameterHandler prm;
  common::declare_and_apply(prm, TeiParameters::declare, common::parameter_source(cl));
  const TeiParameters params = TeiParameters::parse(prm);
  // Up front: a unit slip (Thermal expansion = 1.2e-5 in 1/K where the entry is in 1e-6/K) moves
  // the onsets beyond any brake's and may stop the root search (common/material_plausibility.h).
  for (const auto& w : common::material_plausibility_warnings(prm))
    std::cerr << "[tei] warning: " << w << "\n";
  // The output folder is replaced as a whole: it must not hold the parameter file.
  common::require_output_holds_no_input(cl.value("--output", "results/tei"), "tei --output",
                                        {{"the parameter file", common::parameter_source(cl).file}});
  common::OutputFolder out_folder(cl.value("--output", "results/tei"), "tei");
  const std::filesystem::path out = out_folder.path();

  const auto t0 = std::chrono::steady_clock::now();
  const DiscPadTei tei(params.configuration);
  const std::vector<OrderResult> table =
      tei_table(tei, params.stop, params.first_order, params.last_order, params.max_speed);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double v0 = params.stop.initial_speed * params.stop.effective_radius;

  // tei.csv: one row per order; the figures of a mode without onset below the speed limit are
  // empty cells (stable over the whole stop).
  // Its metadata (speeds, duration) in the sidecar tei.meta.json: the header is the first line.
  std::vector<std::string> header = {"order", "wavenumber_1pm", "wavelength_mm"};
  for (const std::string p : {"sym", "anti"})
    for (const char* c : {"_critical_speed_ms", "_critical_rpm", "_onset_frequency_radps",
                          "_unstable_roots_at_start", "_growth_rate_at_start_1ps",
                          "_frequency_at_start_radps", "_log_amplification"})
      header.push_back(p + c);
  common::write_file_atomically(out / "tei.csv", [&](std::ostream& os) {
    for (std::size_t k = 0; k < header.size(); ++k)
      os << (k ? "," : "") << header[k];
    os << "\n";
    for (const auto& o : table) {
      os << o.order << "," << number(o.wavenumber, "%.10g") << ","
         << number(2e3 * M_PI / o.wavenumber, "%.10g");
      for (const ModeResult* r : {&o.symmetric, &o.antisymmetric}) {
        if (r->onset_found)
          os << "," << number(r->onset.speed, "%.10g") << "," << number(r->critical_rpm, "%.10g")
             << "," << number(r->onset.frequency, "%.10g") << "," << r->unstable_roots_at_start
             << "," << number(r->initial_growth.real(), "%.10g") << ","
             << number(r->initial_growth.imag(), "%.10g") << ","
             << number(r->log_amplification, "%.10g");
        else
          os << ",,,," << r->unstable_roots_at_start << ",,,";
      }
      os << "\n";
    }
  });
  common::write_csv_sidecar(
      out / "tei.csv", header, table.size(),
      common::CsvMetadata({"brake-judder tei: thermoelastic instability per circumferential order "
                           "(docs/fe_thermal-tei.md)",
                           "initial sliding speed at R_e: " + number(v0) + " m/s; stop duration " +
                               number(params.stop.duration) + " s; empty cells: no onset below " +
                               number(params.max_speed) + " m/s"},
                          {{"initial_sliding_speed_ms", v0},
                           {"stop_duration_s", params.stop.duration},
                           {"maximum_speed_ms", params.max_speed}},
                          "brake-judder-tei/1"));
  common::write_used_parameters(prm, out, "parameters");

  nlohmann::json j;
  j["format"] = "brake-judder-tei/1";
  j["inputs"] = {{"initial_sliding_speed_ms", v0},
                 {"initial_speed_rpm", params.stop.initial_speed * 30.0 / M_PI},
                 {"stop_duration_s", params.stop.duration},
                 {"effective_radius_m", params.stop.effective_radius},
                 {"contact_fraction", params.configuration.contact_fraction},
                 {"maximum_speed_ms", params.max_speed}};
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& o : table)
    rows.push_back({{"order", o.order},
                    {"wavenumber_1pm", o.wavenumber},
                    {"symmetric", to_json(o.symmetric)},
                    {"antisymmetric", to_json(o.antisymmetric)}});
  j["orders"] = rows;
  j["compute_time_s"] = wall;
  common::write_file_atomically(out / "summary.json", [&](std::ostream& os) {
    os << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
  if (params.figures) {
    const auto script = plot_script();
    if (script.empty())
      std::cerr << "warning: plot_tei.py not found (set BRAKE_JUDDER_TEI_PLOT_SCRIPT); tei.png "
                   "not drawn, tei.csv is complete\n";
    else if (!common::run_plot_script(script,
                                      {(out / "tei.csv").string(), (out / "tei.png").string()}))
      std::cerr << "warning: python3-matplotlib missing; tei.png not drawn, tei.csv is complete\n";
  }
  out_folder.commit();

  if (!cl.flag("--quiet")) {
    std::cout << "TEI of the disc-pad pair: sliding speed at R_e at the start "
              << number(v0, "%.4g") << " m/s, stop " << number(params.stop.duration, "%.4g")
              << " s\n"
              << "  n   m [1/m] | symmetric (DTV): V_c [m/s]   rpm     b0 [1/s]  ln A |"
                 " antisymmetric: V_c [m/s]   rpm     b0 [1/s]  ln A\n";
    for (const auto& o : table) {
      std::cout << number(o.order, "%3.0f") << " " << number(o.wavenumber, "%9.2f") << " |";
      for (const ModeResult* r : {&o.symmetric, &o.antisymmetric}) {
        if (r->onset_found)
          std::cout << "               " << number(r->onset.speed, "%9.3g") << " "
                    << number(r->critical_rpm, "%7.0f") << " "
                    << number(r->initial_growth.real(), "%10.3g") << " "
                    << number(r->log_amplification, "%5.2f") << " |";
        else
          std::cout << "                  > " << number(params.max_speed, "%.3g")
                    << "  (stable)        "
                    << "       |";
      }
      std::cout << "\n";
    }
    // The most amplified order of each mode over the stop.
    for (const DiscMode mode : {DiscMode::symmetric, DiscMode::antisymmetric}) {
      auto of = [&](const OrderResult& o) -> const ModeResult& {
        return mode == DiscMode::symmetric ? o.symmetric : o.antisymmetric;
      };
      const OrderResult* best = nullptr;
      for (const auto& o : table)
        if (of(o).onset_found && (!best || of(o).log_amplification > of(*best).log_amplification))
          best = &o;
      std::cout << mode_name(mode) << " modes: ";
      if (!best) {
        std::cout << "no onset below " << number(params.max_speed, "%.3g") << " m/s\n";
        continue;
      }
      const double la = of(*best).log_amplification;
      std::cout << "most amplified over the stop: order " << best->order << ", A = exp("
                << number(la, "%.2f") << ") = " << number(std::exp(la), "%.3g")
                << (la > 0 ? " (grows)\n" : " (decays)\n");
    }
    std::cout
        << "(b0: growth rate at the initial speed, > 0 unstable; ln A: log amplification over "
           "the stop; "
        << mode_name(DiscMode::symmetric) << " = thickness variation)\n"
        << "results in " << out_folder.final_path().string() << " (" << number(wall, "%.3f")
        << " s)\n";
  }
  return 0;
}

} // namespace tei
