#pragma once
// What a measured run must hold before close-loop can say anything about it.
//
// The residual is compared per complete disc revolution (trend + orders 1..max_order, i.e.
// 2 max_order + 1 coefficients per revolution and channel, docs/closeloop.md). A run with fewer
// revolutions or samples than that cannot separate an order from the noise, and "no significant
// missing effect" on it would be a verdict without evidence. Required, else an InputError naming
// the run's channels.csv and what is missing:
//   - at least min_revolutions complete revolutions recorded at >= 20 rpm (from the unwrapped
//     disc angle a(t));
//   - at least 2 (2 max_order + 1) samples per revolution at the run's initial speed (twice the
//     coefficients fitted per revolution), at the lower of run.json's sample_rate_Hz and the
//     rate of time_s (its median interval).
#include "closeloop/measured_run.h"

#include <filesystem>

namespace closeloop {

inline constexpr double min_revolutions_for_close_loop = 2.0;

/// Throws common::InputError if `run` (read from `folder`) is too short or too coarsely sampled
/// for a residual decomposition up to `max_order`.
void require_usable_for_close_loop(const MeasuredRun& run,
                                   const std::filesystem::path& folder,
                                   int max_order);

} // namespace closeloop
