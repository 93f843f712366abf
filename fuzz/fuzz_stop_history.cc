// fe_thermal::StopHistory::read_csv: the stop history (speed, pressure, friction, angle) that
// drives the thermal stage (`--history`, the judder's timeseries.csv). The first byte chooses
// the end time the thermal run asks for.
#include "fe_thermal/stop_history.h"
#include "fuzz_support.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  const double t_end = 0.05 * (data[0] % 64);
  const auto file = fuzz::write_file("history.csv", fuzz::text(data + 1, size - 1));
  fuzz::refuse_only_with_input_error([&] {
    const auto h = fe_thermal::StopHistory::read_csv(file, t_end);
    for (double t = 0.0; t <= t_end; t += std::max(t_end / 7.0, 0.01)) {
      fuzz::require(std::isfinite(h.omega(t)) && std::isfinite(h.pressure_bar(t)) &&
                        std::isfinite(h.mu(t)) && std::isfinite(h.angle_deg(t)),
                    "non-finite history value from an accepted file");
      fuzz::require(std::isfinite(h.mean_friction_power_factor(0.0, t)) &&
                        std::isfinite(h.mean_pressure_bar(0.0, t)),
                    "non-finite history mean from an accepted file");
    }
  });
  return 0;
}
