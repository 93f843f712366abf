#include "closeloop/run_requirements.h"

#include "common/disc_kinematics.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace closeloop {

void require_usable_for_close_loop(const MeasuredRun& run,
                                   const std::filesystem::path& folder,
                                   int max_order) {
  using common::cat;
  const std::string file = (folder / "channels.csv").string();
  const auto& t = run.channels().time_s();
  const auto& a = run.disc_angle_deg();
  // Dropouts bridged linearly (common::fill_gaps, as for the disc angle).
  const std::vector<double> n = common::fill_gaps(t, run.channels().values("speed_rpm"));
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
  // The lower of the declared rate and that of time_s (its median interval): a run.json that
  // declares more samples than the record holds does not pass for a finely sampled run.
  double rate = run.conditions().sample_rate_Hz;
  if (const double dt = common::median_spacing(t); dt > 0)
    rate = std::min(rate, 1.0 / dt);
  const double rev_per_s = run.conditions().initial_speed_rpm / 60.0;
  const double samples_per_rev = rate / rev_per_s;
  const int needed = 2 * (2 * max_order + 1);
  common::require(samples_per_rev >= needed,
                  cat(file, ": ", samples_per_rev, " samples per revolution at the initial speed ",
                      run.conditions().initial_speed_rpm, " rpm (sample rate ", rate,
                      " Hz, the lower of sample_rate_Hz and the rate of time_s); the "
                      "decomposition up to order ",
                      max_order, " needs at least ", needed,
                      " (twice the coefficients fitted per revolution)"));
}

} // namespace closeloop
