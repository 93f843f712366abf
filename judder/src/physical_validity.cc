#include "judder/physical_validity.h"

#include "common/errors.h"

#include <algorithm>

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
  double sum = 0, lo = 0, hi = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s.speed_rpm[k] > 1.0) {
      const double pb = s.pressure_bar[k];
      lo = n == 0 ? pb : std::min(lo, pb);
      hi = n == 0 ? pb : std::max(hi, pb);
      sum += pb;
      ++n;
    }
  const double p0 = p.stop.line_pressure_bar;
  if (n < 5 || !(p0 > 0))
    return;
  const double mean = sum / static_cast<double>(n);
  if (mean >= max_mean_pressure_ratio_low * p0 && mean <= max_mean_pressure_ratio_high * p0)
    return;
  throw common::InputError(common::cat(
      "judder: the brake pressure averages ", mean, " bar while the disc turns (", lo, " to ", hi,
      " bar), ", mean / p0, " times Stop/Line pressure = ", p0,
      " bar: the model does not hold the applied line pressure and is outside its validity; "
      "check the caliper's contact parameters (Caliper/Disc-pad stiffness = ",
      p.model.k_p, " N/m, Caliper/Disc-pad damping = ", p.model.c_p,
      " N s/m) against the excitation (", dtv, ")"));
}

} // namespace judder
