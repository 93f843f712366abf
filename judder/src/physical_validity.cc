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
        dtv,
        ") is too large for the clamp load of Stop/Line "
        "pressure = ",
        p.stop.line_pressure_bar,
        " bar: reduce the DTV amplitude or raise the line "
        "pressure"));
  };
  check(s.pressure_bar, "brake pressure", "bar");
  check(s.torque_Nm, "brake torque", "N m");
}

} // namespace judder
