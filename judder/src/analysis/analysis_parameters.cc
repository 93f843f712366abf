// The "Analysis" subsection of the parameter file: kept apart from run_analysis.cc so that only
// this translation unit pays for the ParameterHandler header.
#include "judder/analysis/run_analysis.h"

#include "common/parameter_handler.h"

#include <iomanip>
#include <sstream>

namespace judder::analysis {

void AnalysisOptions::declare_parameters(common::ParameterHandler& prm) {
  using common::Patterns::Bool;
  using common::Patterns::Double;
  using common::Patterns::Integer;
  using common::Patterns::Selection;
  const AnalysisOptions d;
  // 17 significant digits (what deal.II's Utilities::to_string wrote, "0.050000000000000003"):
  // every default is printed exactly as before, so the echoed parameters keep their bytes.
  const auto s = [](double x) {
    std::ostringstream os;
    os << std::setprecision(17) << x;
    return os.str();
  };
  prm.enter_subsection("Analysis");
  prm.declare_entry("Start time", s(d.t_begin_s), Double(0),
                    "[s] Start of the analysed window (figures, spectra, envelopes).");
  prm.declare_entry("End time", s(d.t_end_s), Double(0),
                    "[s] End of the analysed window; clipped to the data. The paper discusses "
                    "0-6 s of its 6.15 s stop (judder fades near standstill).");
  prm.declare_entry("Write PNG", d.write_png ? "true" : "false", Bool(),
                    "[-] Draw the figures with judder/scripts/plot_judder.py (python3 + "
                    "matplotlib); the CSVs are the results, a missing matplotlib is a warning.");
  prm.declare_entry("Max gap", s(d.max_gap_rev), Double(1e-6, 1),
                    "[rev] Largest gap between finite samples (dropouts) tolerated inside a "
                    "revolution or an order window; 0.05 rev misses a 2nd-order peak by <= 4.9 %.");
  prm.declare_entry("Stop speed", s(d.stop_speed_rpm), Double(0),
                    "[rpm] The disc counts as stopped at or below this speed (stop time).");
  prm.declare_entry("Order window", s(d.order_window_revolutions), Double(1, 1000),
                    "[rev] Length of the angle-domain windows of the order map; the order "
                    "resolution is its inverse.");
  prm.declare_entry("Order hop", s(d.order_hop_revolutions), Double(0.01, 1000),
                    "[rev] Step between order-map windows.");
  prm.declare_entry("Max order", s(d.max_order), Double(0.5, 1000),
                    "[-] Highest order (cycles per revolution) in the order map.");
  prm.declare_entry("Order min speed", s(d.order_min_speed_rpm), Double(0),
                    "[rpm] Order-map windows slower than this are skipped (stop tail).");
  prm.declare_entry("STFT frame", s(d.stft_frame_s), Double(1e-4),
                    "[s] Frame length of the STFT waterfall (frequency resolution 1/frame).");
  prm.declare_entry("STFT hop", s(d.stft_hop_s), Double(1e-4), "[s] Step between STFT frames.");
  prm.declare_entry("STFT max frequency", s(d.stft_max_frequency_Hz), Double(1e-3),
                    "[Hz] Highest frequency kept in the waterfall (capped at Nyquist).");
  prm.declare_entry("STFT zero padding", std::to_string(d.stft_zero_pad_factor), Integer(1, 64),
                    "[-] FFT length / frame length; 4 bounds the scalloping loss of the Hann "
                    "window at 1.0 %.");
  prm.declare_entry("Judder order", s(d.judder_order), Double(0, 1000),
                    "[-] Cycles per revolution of the judder (one envelope point per cycle); "
                    "0 = the dominant order of the BTV of the run with T-M.");
  prm.declare_entry("Contribution grid", s(d.contribution_grid_s), Double(1e-5),
                    "[s] Common time grid on which the envelopes of the two runs are compared.");
  prm.declare_entry("Contribution smoothing", s(d.contribution_smoothing_s), Double(0),
                    "[s] Width of the moving mean of the smoothed contribution curves "
                    "(0 = none).");
  prm.declare_entry("Contribution definition", to_string(d.contribution),
                    Selection("share of with|literal|relative to without"),
                    "[-] T-M contribution of Section 5.2: 'share of with' = (e_w - e_wo)/e_w of "
                    "the envelope excursions about each run's trend (reproduces the paper's "
                    "45 %); 'literal' = (E_w - E_wo)/E_wo of the absolute envelopes as printed; "
                    "'relative to without' = (e_w - e_wo)/e_wo. See docs/judder-analysis.md.");
  prm.leave_subsection();
}

AnalysisOptions AnalysisOptions::from_parameters(common::ParameterHandler& prm) {
  AnalysisOptions o;
  prm.enter_subsection("Analysis");
  o.t_begin_s = prm.get_double("Start time");
  o.t_end_s = prm.get_double("End time");
  o.write_png = prm.get_bool("Write PNG");
  o.max_gap_rev = prm.get_double("Max gap");
  o.stop_speed_rpm = prm.get_double("Stop speed");
  o.order_window_revolutions = prm.get_double("Order window");
  o.order_hop_revolutions = prm.get_double("Order hop");
  o.max_order = prm.get_double("Max order");
  o.order_min_speed_rpm = prm.get_double("Order min speed");
  o.stft_frame_s = prm.get_double("STFT frame");
  o.stft_hop_s = prm.get_double("STFT hop");
  o.stft_max_frequency_Hz = prm.get_double("STFT max frequency");
  o.stft_zero_pad_factor = prm.get_integer("STFT zero padding");
  o.judder_order = prm.get_double("Judder order");
  o.contribution_grid_s = prm.get_double("Contribution grid");
  o.contribution_smoothing_s = prm.get_double("Contribution smoothing");
  o.contribution = parse_contribution_definition(prm.get("Contribution definition"),
                                                 "Analysis/Contribution definition");
  prm.leave_subsection();
  o.check();
  return o;
}

} // namespace judder::analysis
