#pragma once
// The declared ranges of the shared stop quantities (Stop/Line pressure, Stop/Initial speed;
// common/stop_conditions.h declares the entries with them), for readers that check a stop's
// history against the same bounds (fe_thermal's StopHistory).
namespace common::stop_ranges {

inline constexpr double line_pressure_min_bar = 0.1; ///< Stop/Line pressure [bar]
inline constexpr double line_pressure_max_bar = 500;
inline constexpr double initial_speed_min_rpm = 1; ///< Stop/Initial speed [rpm]
inline constexpr double initial_speed_max_rpm = 30000;

} // namespace common::stop_ranges
