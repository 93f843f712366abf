#include "judder/analysis/compare_command.h"

#include "common/atomic_file.h"
#include "common/command_line.h"
#include "common/csv_table.h"
#include "common/disc_kinematics.h"
#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/output_folder.h"
#include "common/parameters.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <tuple>

namespace judder::analysis {

namespace {
constexpr ContributionDefinition all_definitions[] = {ContributionDefinition::share_of_with,
                                                      ContributionDefinition::literal,
                                                      ContributionDefinition::relative_to_without};

nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json summary(const ContributionCurves& c) {
  return {{"max_c_average_pct", number(c.max_average_pct())},
          {"mean_c_average_pct", number(c.mean_average_pct())},
          {"max_c_average_smoothed_pct", number(c.max_smoothed_pct())},
          {"final_c_average_smoothed_pct", number(c.final_smoothed_pct())},
          {"n_points", c.size()}};
}

nlohmann::json values(const ContributionValues& v) {
  return {{"c_upper_pct", number(v.upper_pct)},
          {"c_lower_pct", number(v.lower_pct)},
          {"c_average_pct", number(v.average_pct)}};
}

ContributionOptions contribution_options(const AnalysisOptions& o, ContributionDefinition d) {
  ContributionOptions c;
  c.definition = d;
  c.t_begin_s = o.t_begin_s;
  c.t_end_s = o.t_end_s;
  c.grid_s = o.contribution_grid_s;
  c.smoothing_s = o.contribution_smoothing_s;
  return c;
}

void write_envelopes(const std::filesystem::path& file,
                     const Envelope& without,
                     const Envelope& with,
                     const std::string& unit) {
  std::vector<std::vector<double>> rows;
  for (const auto* e : {&without, &with})
    for (std::size_t k = 0; k < e->n_cycles(); ++k)
      rows.push_back({e == &with ? 1.0 : 0.0, e->upper_time_s[k], e->upper[k], e->lower_time_s[k],
                      e->lower[k], e->trend_time_s[k], e->trend[k]});
  common::write_csv(
      file,
      {"with_tm", "upper_time_s", "upper_" + unit, "lower_time_s", "lower_" + unit, "trend_time_s",
       "trend_" + unit},
      rows,
      common::CsvMetadata({common::cat("envelopes: one point per judder cycle of 1/", with.order,
                                       " revolution (max, min, angle-average); with_tm = 0 "
                                       "without T-M, 1 with")},
                          {{"judder_order", with.order}}));
}

void write_contribution(const std::filesystem::path& file,
                        const ContributionCurves& c,
                        const std::string& unit) {
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < c.size(); ++i)
    rows.push_back({c.time_s[i], c.upper_with[i], c.lower_with[i], c.trend_with[i],
                    c.upper_without[i], c.lower_without[i], c.trend_without[i], c.upper_pct[i],
                    c.lower_pct[i], c.average_pct[i], c.average_smoothed_pct[i]});
  common::write_csv(file,
                    {"time_s", "upper_with_" + unit, "lower_with_" + unit, "trend_with_" + unit,
                     "upper_without_" + unit, "lower_without_" + unit, "trend_without_" + unit,
                     "c_upper_pct", "c_lower_pct", "c_average_pct", "c_average_smoothed_pct"},
                    rows,
                    common::CsvMetadata({"T-M contribution (paper Section 5.2), definition '" +
                                         to_string(c.definition) + "' (docs/judder-analysis.md)"},
                                        {{"definition", to_string(c.definition)}}));
}
} // namespace

void require_comparable_runs(const JudderSeries& without,
                             const JudderSeries& with,
                             const AnalysisOptions& o,
                             const std::string& without_name,
                             const std::string& with_name) {
  using common::cat;
  // The T-M contributions are differences between the same stop without and with the coupling:
  // two runs of different stops would put the difference of the stops into them. The judder
  // writes the stop's initial speed (speed_rpm at t = 0) and its line pressure P0
  // (pressure_bar - bpv_bar) exactly (10 digits): a difference beyond the file's precision is a
  // warning, beyond 1 % an error.
  const auto initial_speed = [](const JudderSeries& s) {
    return s.speed_rpm.empty() ? std::nan("") : s.speed_rpm.front();
  };
  const auto line_pressure = [](const JudderSeries& s) {
    std::vector<double> p0;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (std::isfinite(s.pressure_bar[k]) && std::isfinite(s.bpv_bar[k]))
        p0.push_back(s.pressure_bar[k] - s.bpv_bar[k]);
    if (p0.empty())
      return std::nan("");
    std::nth_element(p0.begin(), p0.begin() + static_cast<std::ptrdiff_t>(p0.size() / 2), p0.end());
    return p0[p0.size() / 2];
  };
  const auto same = [&](const char* what, const char* how, const char* entry, const char* unit,
                        double a, double b) {
    if (!(std::isfinite(a) && std::isfinite(b)))
      return;
    const double d = std::abs(a - b) / std::max(std::abs(a), std::abs(b));
    if (!(d > 1e-6))
      return;
    const std::string msg = cat("compare: the two runs are not of the same stop: ", what, " (", how,
                                ") ", a, " ", unit, " in --without ", without_name, ", ", b, " ",
                                unit, " in --with ", with_name, " (", 100.0 * d, " % apart)");
    if (d > max_stop_difference)
      throw common::InputError(msg +
                               ": the T-M contributions compare one stop without and with "
                               "the coupling; run both judder runs with the same " +
                               std::string(entry));
    std::cerr << "warning: " << msg
              << ": the T-M contributions include the difference of the stops\n";
  };
  same("initial speed", "speed_rpm at the first sample", "Stop/Initial speed", "rpm",
       initial_speed(without), initial_speed(with));
  same("line pressure P0", "pressure_bar - bpv_bar", "Stop/Line pressure", "bar",
       line_pressure(without), line_pressure(with));

  // A judder order the series cannot resolve: its frequency at the window's highest speed above
  // the Nyquist frequency of the samples (the envelope would follow an alias).
  if (o.judder_order > 0)
    for (const auto& [s, name, option] :
         {std::tuple<const JudderSeries&, const std::string&, const char*>{without, without_name,
                                                                           "--without"},
          {with, with_name, "--with"}}) {
      double n_max = 0;
      for (std::size_t k = 0; k < s.size(); ++k)
        if (s.time_s[k] >= o.t_begin_s && s.time_s[k] <= o.t_end_s && std::isfinite(s.speed_rpm[k]))
          n_max = std::max(n_max, s.speed_rpm[k]);
      const double dt = common::median_spacing(s.time_s);
      if (!(dt > 0) || !(n_max > 0))
        continue;
      const double nyquist = 0.5 / dt;
      const double f = o.judder_order * n_max / 60.0;
      if (f >= nyquist)
        throw common::InputError(cat(
            "Analysis/Judder order = ", o.judder_order, ": at ", n_max,
            " rpm (the highest speed of ", option, " ", name,
            " in the analysed window) its frequency is ", f,
            " Hz, at or above the Nyquist frequency ", nyquist, " Hz of that series (samples ", dt,
            " s apart): the series cannot resolve that order; expected an order "
            "below ",
            60.0 * nyquist / n_max,
            " (or a series written at a higher Output/Sample "
            "rate)"));
    }
}

Comparison
compare_runs(const JudderSeries& without, const JudderSeries& with, const AnalysisOptions& o) {
  Comparison c;
  try {
    c.without = compute_figures(without, o);
  } catch (const common::InputError& e) {
    throw common::InputError(std::string("run without T-M: ") + e.what());
  }
  try {
    c.with = compute_figures(with, o);
  } catch (const common::InputError& e) {
    throw common::InputError(std::string("run with T-M: ") + e.what());
  }
  c.judder_order = o.judder_order;
  if (c.judder_order == 0)
    c.judder_order = std::isfinite(c.with.btv_dominant_order) ? c.with.btv_dominant_order
                                                              : c.without.btv_dominant_order;
  if (!(std::isfinite(c.judder_order) && c.judder_order > 0)) {
    const std::vector<double> r = revolutions_of(with);
    const double revs = r.empty() ? 0.0 : r.back() - r.front();
    throw common::InputError(common::cat(
        "compare: the judder order could not be determined from the BTV order maps: they have no "
        "window of Analysis/Order window = ",
        o.order_window_revolutions, " revolutions at or above Analysis/Order min speed = ",
        o.order_min_speed_rpm, " rpm (the run with T-M turns ", revs,
        " revolutions in all); set Analysis/Judder order (e.g. 2), or a shorter Order window"));
  }

  EnvelopeOptions eo;
  eo.t_begin_s = o.t_begin_s;
  eo.t_end_s = o.t_end_s;
  eo.max_gap_rev = o.max_gap_rev;
  const std::vector<double> r_wo = revolutions_of(without), r_w = revolutions_of(with);
  c.pressure_without =
      compute_envelope(without.time_s, r_wo, without.pressure_bar, c.judder_order, eo);
  c.pressure_with = compute_envelope(with.time_s, r_w, with.pressure_bar, c.judder_order, eo);
  c.torque_without = compute_envelope(without.time_s, r_wo, without.torque_Nm, c.judder_order, eo);
  c.torque_with = compute_envelope(with.time_s, r_w, with.torque_Nm, c.judder_order, eo);

  nlohmann::json pressure_defs, torque_defs, global;
  for (ContributionDefinition d : all_definitions) {
    const ContributionCurves p =
        compute_contribution(c.pressure_with, c.pressure_without, contribution_options(o, d));
    const ContributionCurves m =
        compute_contribution(c.torque_with, c.torque_without, contribution_options(o, d));
    pressure_defs[to_string(d)] = summary(p);
    torque_defs[to_string(d)] = summary(m);
    if (d == o.contribution) {
      c.pressure = p;
      c.torque = m;
    }
    // The paper's way of quoting one number per run: global extremes about the window mean.
    global[to_string(d)]["pressure"] = values(contribution(
        c.with.pressure_max_bar, c.with.pressure_min_bar, c.with.pressure_mean_bar,
        c.without.pressure_max_bar, c.without.pressure_min_bar, c.without.pressure_mean_bar, d));
    global[to_string(d)]["torque"] = values(contribution(
        c.with.torque_max_Nm, c.with.torque_min_Nm, c.with.torque_mean_Nm, c.without.torque_max_Nm,
        c.without.torque_min_Nm, c.without.torque_mean_Nm, d));
  }
  const auto share = [](double w, double wo) { return number(100.0 * (w - wo) / w); };
  c.json = {{"without_tm", c.without.to_json()},
            {"with_tm", c.with.to_json()},
            {"judder_order", c.judder_order},
            {"contribution_definition", to_string(o.contribution)},
            {"contribution_pressure", pressure_defs},
            {"contribution_torque", torque_defs},
            {"contribution_from_global_extremes", global},
            {"max_bpv_increase_share_pct", share(c.with.max_bpv_bar, c.without.max_bpv_bar)},
            {"max_btv_increase_share_pct", share(c.with.max_btv_Nm, c.without.max_btv_Nm)}};
  return c;
}

Comparison write_comparison(const JudderSeries& without,
                            const JudderSeries& with,
                            const AnalysisOptions& o,
                            const std::filesystem::path& out) {
  Comparison c = compare_runs(without, with, o);
  AnalysisOptions quiet = o;
  quiet.write_png = false; // the compare figures below include both runs' panels
  analyse_run(without, quiet, out / "without");
  analyse_run(with, quiet, out / "with");
  write_envelopes(out / "envelopes_pressure.csv", c.pressure_without, c.pressure_with, "bar");
  write_envelopes(out / "envelopes_torque.csv", c.torque_without, c.torque_with, "Nm");
  write_contribution(out / "contribution_pressure.csv", c.pressure, "bar");
  write_contribution(out / "contribution_torque.csv", c.torque, "Nm");
  common::write_file_atomically(out / "comparison.json", [&](std::ostream& s) {
    s << c.json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
  if (o.write_png) {
    run_plot_script("run", out / "without");
    run_plot_script("run", out / "with");
    run_plot_script("compare", out);
  }
  return c;
}

void CompareStage::declare_parameters(common::ParameterHandler& prm) {
  AnalysisOptions::declare_parameters(prm);
}

void CompareStage::resolve_parameters(const Inputs& in, common::ParameterHandler& prm) {
  declare_parameters(prm);
  in.parameters.apply(prm);
}

std::string CompareStage::parameters_text(const Inputs& in) {
  common::ParameterHandler prm;
  resolve_parameters(in, prm);
  return common::parameters_as_text(prm);
}

CompareStage::Outputs CompareStage::run(const Inputs& in) {
  common::ParameterHandler prm;
  resolve_parameters(in, prm);
  Outputs o;
  o.options = AnalysisOptions::from_parameters(prm);
  const AnalysisOptions& options = o.options;
  // The output folder is replaced as a whole: it must not hold an input (it would be deleted).
  common::require_output_holds_no_input(in.output, "compare --output",
                                        {{"the parameter file", in.parameters.file},
                                         {"--without", in.without},
                                         {"--with", in.with}});
  // (Both files are checked as regular files below, before either is read.)
  const auto input = [&](const std::filesystem::path& file, const std::string& option) {
    try {
      return JudderSeries::read_csv(file);
    } catch (const common::InputError& e) {
      throw common::InputError(option + ": " + e.what());
    }
  };
  // Both files checked before either is read (a FIFO would block the reader).
  common::require_regular_file(in.without, "--without");
  common::require_regular_file(in.with, "--with");
  {
    std::error_code ec;
    common::require(!std::filesystem::equivalent(in.without, in.with, ec),
                    "--without '" + common::printable(in.without.string()) + "' and --with '" +
                        common::printable(in.with.string()) +
                        "' are the same file: the T-M contributions compare two runs of one "
                        "stop, without and with the coupling (every contribution would be 0)");
  }
  const JudderSeries without = input(in.without, "--without");
  const JudderSeries with = input(in.with, "--with");
  if (without.pressure_bar == with.pressure_bar && without.torque_Nm == with.torque_Nm &&
      without.time_s == with.time_s)
    std::cerr << "[compare] warning: --without '" << common::printable(in.without.string())
              << "' and --with '" << common::printable(in.with.string())
              << "' hold the same pressure and torque series: every T-M contribution is 0\n";
  require_comparable_runs(without, with, options, in.without.string(), in.with.string());
  common::OutputFolder out_folder(in.output, "compare");
  const std::filesystem::path out = out_folder.path();
  o.comparison = write_comparison(without, with, options, out);
  common::write_used_parameters(prm, out, "parameters");
  out_folder.commit();
  o.folder = out_folder.final_path();
  return o;
}

int compare_command(const std::vector<std::string>& args) {
  const std::string usage =
      "usage: brake-judder compare [analysis.prm|.json] --without A/timeseries.csv\n"
      "                            --with B/timeseries.csv [--output DIR]\n"
      "                            [--set \"Analysis/Entry=value\"]... [--print-parameters]\n"
      "                            [--quiet] [--help]\n\n"
      "Compares two judder runs of the same stop, without and with thermo-mechanical coupling\n"
      "(paper Section 5.2): both runs' analysis (per-revolution BPV/BTV, order maps, STFT), the\n"
      "envelopes of brake pressure and torque, and the T-M contributions C_u, C_l, C_a (Fig. 14).\n"
      "Writes into DIR (default ./compare): comparison.json, envelopes_*.csv,\n"
      "contribution_*.csv, without/ and with/ (each run's analysis) and the figures.\n\n"
      "examples:\n"
      "  brake-judder compare --without out/judder/timeseries.csv "
      "--with out/judder-tm/timeseries.csv\n"
      "  brake-judder compare --without a/timeseries.csv --with b/timeseries.csv "
      "--set \"Analysis/Contribution definition=literal\" --output out/cmp";
  const common::CommandLine cl(args, {"--without", "--with", "--output", "--set"},
                               {"--print-parameters", "--help", "--quiet"});
  if (const auto status =
          common::answer_help_or_print_parameters(cl, usage, CompareStage::declare_parameters))
    return *status;
  cl.require_at_most_positional(1, usage);
  CompareStage::Inputs in;
  in.parameters = common::parameter_source(cl);
  for (const char* option : {"--without", "--with"})
    common::require(cl.has(option),
                    std::string("missing ") + option + " <timeseries.csv>; " + usage);
  in.without = cl.value("--without");
  in.with = cl.value("--with");
  in.output = cl.value("--output", "compare");
  in.quiet = cl.flag("--quiet");
  const CompareStage::Outputs out = CompareStage::run(in);
  const Comparison& c = out.comparison;
  const AnalysisOptions& options = out.options;

  if (in.quiet)
    return 0;
  std::cout << common::cat(
      "[compare] window ", c.with.t_begin_s, "-", c.with.t_end_s, " s, judder order ",
      c.judder_order, "\n", "  pressure range without/with T-M: ", c.without.pressure_min_bar, "-",
      c.without.pressure_max_bar, " / ", c.with.pressure_min_bar, "-", c.with.pressure_max_bar,
      " bar;  max BPV ", c.without.max_bpv_bar, " / ", c.with.max_bpv_bar, " bar\n",
      "  torque range without/with T-M: ", c.without.torque_min_Nm, "-", c.without.torque_max_Nm,
      " / ", c.with.torque_min_Nm, "-", c.with.torque_max_Nm, " N m;  max BTV ",
      c.without.max_btv_Nm, " / ", c.with.max_btv_Nm, " N m\n", "  T-M contribution (",
      to_string(options.contribution), "): pressure C_a max ", c.pressure.max_average_pct(),
      " % (smoothed max ", c.pressure.max_smoothed_pct(), " %), torque C_a max ",
      c.torque.max_average_pct(), " % (smoothed max ", c.torque.max_smoothed_pct(), " %)\n",
      "  results in ", out.folder.string(), "\n");
  return 0;
}

} // namespace judder::analysis
