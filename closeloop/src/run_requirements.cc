#include "closeloop/run_requirements.h"

#include "common/errors.h"

#include <cmath>

namespace closeloop {

void require_usable_for_close_loop(const MeasuredRun& run,
                                   const std::filesystem::path& folder,
                                   int max_order) {
  using common::cat;
  const std::string file = (folder / "channels.csv").string();
  const auto& t = run.channels().time_s();
  const auto& a = run.disc_angle_deg();
  const auto& n = run.channels().values("speed_rpm");
  // Angle advanced while the disc turned at >= 20 rpm (ResidualFeatures' revolution threshold).
  double turning_deg = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double rpm = 0.5 * (n[k] + n[k - 1]);
    if (std::isfinite(rpm) && rpm >= 20.0)
      turning_deg += a[k] - a[k - 1];
  }
  const double revolutions = turning_deg / 360.0;
  common::require(revolutions >= min_revolutions_for_close_loop,
                  cat(file, ": ", t.size(), " samples over ", t.back() - t.front(), " s hold ",
                      revolutions,
                      " disc revolutions at >= 20 rpm; close-loop compares the "
                      "residual per revolution and needs at least ",
                      min_revolutions_for_close_loop, " (the record is too short)"));
  const double rev_per_s = run.conditions().initial_speed_rpm / 60.0;
  const double samples_per_rev = run.conditions().sample_rate_Hz / rev_per_s;
  const int needed = 2 * (2 * max_order + 1);
  common::require(samples_per_rev >= needed,
                  cat(file, ": ", samples_per_rev, " samples per revolution at the initial speed ",
                      run.conditions().initial_speed_rpm, " rpm (sample rate ",
                      run.conditions().sample_rate_Hz, " Hz); the decomposition up to order ",
                      max_order, " needs at least ", needed,
                      " (twice the coefficients fitted per revolution)"));
}

} // namespace closeloop
