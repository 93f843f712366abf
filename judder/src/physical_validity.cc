#include "judder/physical_validity.h"

#include "common/errors.h"

#include <algorithm>
#include <iostream>

namespace judder {

void require_physical_results(const JudderSeries& s, const JudderRunParameters& p) {
  if (s.size() == 0)
    return;
  std::string dtv = p.dtv0_source == "harmonics"
                        ? "Excitation/DTV0 harmonics = '" + p.dtv0_harmonics + "'"
                    : p.dtv0_source == "file" ? "Excitation/DTV0 file = '" + p.dtv0_file + "'"
                                              : std::string("no DTV0");
  if (!p.thermal_file.empty())
    dtv += " with Excitation/Thermal table = '" + p.thermal_file + "'";
  else if (p.thermal_table)
    dtv += " with a thermal table";
  const auto check = [&](const std::vector<double>& v, const char* what, const char* unit) {
    const auto it = std::min_element(v.begin(), v.end());
    if (*it >= 0.0)
      return;
    const std::size_t k = static_cast<std::size_t>(it - v.begin());
    throw common::InputError(common::cat(
        "judder: the ", what, " falls to ", *it, " ", unit, " at t = ", s.time_s[k],
        " s: the judder model is outside its validity there (a brake neither sucks nor pulls); "
        "the thickness variation (",
        dtv, ") is too large for the clamp load of Stop/Line pressure = ", p.stop.line_pressure_bar,
        " bar x Brake/Piston area = ", p.brake.piston_area_m2, " m^2 (",
        p.stop.line_pressure_bar * 1e5 * p.brake.piston_area_m2,
        " N): reduce the DTV amplitude or raise the line pressure or the piston area"));
  };
  check(s.pressure_bar, "brake pressure", "bar");
  check(s.torque_Nm, "brake torque", "N m");

  // The applied line pressure defines the stop: the brake pressure varies about it by the BPV
  // (a few bar at the paper's 45 bar). A mean far from it while the disc turns is a model that
  // no longer holds the stop asked for -- e.g. a disc-pad damping so large that the pads are
  // dragged with the faces' axial motion and the opened contacts rectify the dashpot force
  // (300 rpm stop: 45.0 bar mean at 1e7 N s/m, 13 500 bar at 1e8).
  double sum = 0, lo = 0, hi = 0, sum_m = 0, lo_m = 0, hi_m = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s.speed_rpm[k] > 1.0) {
      const double pb = s.pressure_bar[k];
      const double mb = s.torque_Nm[k];
      lo = n == 0 ? pb : std::min(lo, pb);
      hi = n == 0 ? pb : std::max(hi, pb);
      lo_m = n == 0 ? mb : std::min(lo_m, mb);
      hi_m = n == 0 ? mb : std::max(hi_m, mb);
      sum += pb;
      sum_m += mb;
      ++n;
    }
  const double p0 = p.stop.line_pressure_bar;
  if (n < 5 || !(p0 > 0))
    return;
  const double mean = sum / static_cast<double>(n);
  if (mean >= max_mean_pressure_ratio_low * p0 && mean <= max_mean_pressure_ratio_high * p0) {
    // The torque the pads can transmit: mu_max times the normal load the brake pressure puts on
    // each pad. A mean above it means pad forces the hydraulics do not supply (in-range contact
    // stiffnesses of 1e12 and 1e10 N/m: a mean of 1531 N m at 45 bar, 1.75 times the bound, peaks
    // of 3453 N m, the stop 2.8 s instead of 6.4 s; the paper's stop: 0.79 times).
    const double mean_m = sum_m / static_cast<double>(n);
    const double bound = p.max_clamped_torque_Nm() * mean / p0;
    const auto& m = p.model;
    const std::string stiffnesses = common::cat(
        "Caliper/Disc-pad stiffness = ", m.k_p, ", Pad-piston stiffness = ", m.k_ph,
        ", Pad-caliper stiffness = ", m.k_pc, ", Piston-caliper stiffness = ", m.k_hc,
        ", Pad-carrier stiffness = ", m.k_pci, ", Caliper-carrier stiffness = ", m.k_cc, " N/m");
    if (!(mean_m > max_mean_torque_ratio * bound)) {
      // Above the bound (beyond the judder's own few per cent) but within the margin: legal, but
      // more than friction at the clamp load gives (Pad-caliper 1e11 with Disc-pad 1e9 N/m: 1.16
      // times, the stop 4.3 s for 6.4).
      if (mean_m > warn_mean_torque_ratio * bound)
        std::cerr << common::cat(
            "[judder] warning: the brake torque averages ", mean_m, " N m while the disc turns, ",
            mean_m / bound,
            " times mu_max x 2 x the mean brake pressure x Brake/Piston area x R_e "
            "= ",
            bound,
            " N m: the pads' normal forces exceed the clamp load (the caliper "
            "self-energises); check the caliper's stiffnesses (",
            stiffnesses, ")\n");
      return;
    }
    throw common::InputError(common::cat(
        "judder: the brake torque averages ", mean_m, " N m while the disc turns (", lo_m, " to ",
        hi_m, " N m), ", mean_m / bound, " times the most the pads can transmit, mu_max = ",
        p.max_friction_coefficient(), " x 2 x the mean brake pressure ", mean,
        " bar x Brake/Piston area = ", p.brake.piston_area_m2,
        " m^2 x Brake/Effective radius = ", p.brake.effective_radius_mm, " mm = ", bound,
        " N m: the pads' normal forces exceed the clamp load (the caliper's contacts "
        "self-energise or chatter) and the model is outside its validity; check the caliper's "
        "stiffnesses (",
        stiffnesses, ") and the excitation (", dtv, ")"));
  }
  throw common::InputError(common::cat(
      "judder: the brake pressure averages ", mean, " bar while the disc turns (", lo, " to ", hi,
      " bar), ", mean / p0, " times Stop/Line pressure = ", p0,
      " bar: the model does not hold the applied line pressure and is outside its validity; "
      "check the caliper's contact parameters (Caliper/Disc-pad stiffness = ",
      p.model.k_p, " N/m, Caliper/Disc-pad damping = ", p.model.c_p,
      " N s/m) against the excitation (", dtv, ")"));
}

std::vector<std::string> thermal_table_span_warnings(double t0_s,
                                                     double t1_s,
                                                     double stop_time_s,
                                                     const std::string& table,
                                                     const std::string& stop) {
  using common::cat;
  if (!(stop_time_s > 0))
    return {};
  std::vector<std::string> w;
  if (t1_s < 0.9 * stop_time_s)
    w.push_back(cat(table, " ends at t = ", t1_s, " s, but ", stop,
                    ": its last row is held over the remaining ",
                    std::round(100.0 * (1.0 - t1_s / stop_time_s)),
                    " % of the stop (a table of another stop, or its time_s in another unit?)"));
  else if (t1_s > 10.0 * stop_time_s)
    w.push_back(cat(table, " spans t = ", t0_s, " - ", t1_s, " s, but ", stop,
                    ": the stop sees only its first ", 100.0 * stop_time_s / t1_s,
                    " % (its time_s in ms, or a table of another, longer stop?)"));
  // A table that starts late (seventh probe: 1.0 - 2.5 s for a 1.53 s stop): its first row is
  // held from t = 0 (the thermal stage's table starts there, the disc at its initial
  // temperature and no thermal DTV yet). The same 10 % of the stop as at its end.
  if (t0_s > 0.1 * stop_time_s)
    w.push_back(
        cat(table, " starts at t = ", t0_s, " s, but ", stop, ": its first row is held over ",
            t0_s < stop_time_s
                ? cat("the first ", std::round(100.0 * t0_s / stop_time_s), " % of the stop")
                : std::string("the whole stop"),
            " (the thermal stage's table starts at t = 0; a table of another stop, or "
            "shifted in time?)"));
  return w;
}

} // namespace judder
