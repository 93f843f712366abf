#include "closeloop/run_requirements.h"

#include "judder/physical_validity.h"

#include "closeloop/rig_calibration.h"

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

namespace {
// A unit the value fits: the value times the unit's factor lies in the ring (margin included).
std::string radius_unit_hint(double v, double lo, double hi) {
  using common::cat;
  if (v * 1000.0 >= lo && v * 1000.0 <= hi)
    return cat("; radius_mm in metres? (", v, " m = ", v * 1000.0, " mm)");
  if (v * 25.4 >= lo && v * 25.4 <= hi)
    return cat("; radius_mm in inches? (", v, " in = ", v * 25.4, " mm)");
  return "";
}
} // namespace

std::vector<std::string> check_radii_against_friction_ring(const MeasuredRun& run,
                                                           const std::filesystem::path& folder,
                                                           const common::BrakeGeometry& brake) {
  using common::cat;
  std::vector<std::string> warnings;
  const double ri = brake.pad_inner_radius_mm, ro = brake.pad_outer_radius_mm;
  const double lo = ri - friction_ring_margin_mm, hi = ro + friction_ring_margin_mm;
  const std::string ring = cat("the friction ring [", ri, ", ", ro,
                               "] mm (Brake/Pad inner radius, Brake/Pad outer radius)");
  const std::string json_file = (folder / "run.json").string();
  for (const auto* list : {&run.conditions().thermocouples, &run.conditions().displacement_sensors})
    for (const auto& s : *list) {
      const double r = s.radius_mm;
      if (r >= ri && r <= ro)
        continue;
      const std::string what =
          list == &run.conditions().thermocouples ? "thermocouple" : "displacement sensor";
      const std::string key = run.sensor_key(s.channel);
      const std::string where =
          key.empty()
              ? cat(folder.string(), ": ", what, " '", s.channel,
                    "' (not described in run.json, placed at the paper rig's radius ", r, " mm)")
              : cat(json_file, ": key '", key, ".radius_mm' = ", r, " mm (", what, " '", s.channel,
                    "')");
      const double off = r < ri ? ri - r : r - ro;
      if (r < lo || r > hi)
        throw common::InputError(
            cat(where, " is ", off, " mm ", r < ri ? "inside" : "outside", " ", ring,
                ", more than the ", friction_ring_margin_mm,
                " mm a sensor beside the pad track may be: the model computes a sensor's "
                "reading on the friction face (a rig with other pads: set Brake/Pad inner "
                "radius and Brake/Pad outer radius)",
                radius_unit_hint(r, lo, hi)));
      warnings.push_back(
          cat(where, " is ", off, " mm ", r < ri ? "inside" : "outside", " ", ring, ": ",
              what == "thermocouple" ? "the thermal model gives it the ring edge's temperature"
                                     : "its reading is modelled from the face run-out held at the "
                                       "nearest dtv0.csv ring"));
    }
  const std::string dtv0_file = (folder / "dtv0.csv").string();
  for (const double r : run.dtv0().radii_mm())
    if (r < lo || r > hi)
      warnings.push_back(cat(
          dtv0_file, ": the ring at radius_mm = ", r, " is ", r < ri ? ri - r : r - ro, " mm ",
          r < ri ? "inside" : "outside", " ", ring,
          ": the judder model takes DTV0 from the ring nearest R_e = ", brake.effective_radius_mm,
          " mm and a sensor's cold run-out from the ring nearest it", radius_unit_hint(r, lo, hi)));
  return warnings;
}

std::vector<std::string> check_undeclared_inertia(const MeasuredRun& run,
                                                  const std::filesystem::path& folder,
                                                  double start_kgm2,
                                                  const std::string& start_source) {
  using common::cat;
  const auto& implied = run.implied_inertia();
  if (run.conditions().inertia_declared || !implied || !(start_kgm2 > 0))
    return {};
  const EffectParameter box = InertiaCalibration(start_kgm2).parameters().at(0);
  const double r = implied->inertia_kgm2 / start_kgm2;
  if (r >= box.lower && r <= box.upper)
    return {};
  return {cat(common::printable((folder / "run.json").string()),
              ": inertia_kgm2 is not declared, and the brake torque of the record implies a "
              "rotating inertia of ",
              implied->inertia_kgm2, " kg m^2 (its impulse from ", implied->from_rpm, " to ",
              implied->to_rpm, " rpm in ", implied->duration_s, " s over the angular speed lost), ",
              r, " times the ", start_kgm2, " kg m^2 the inertia calibration starts from (",
              start_source, "): outside the calibration's range [", box.lower, ", ", box.upper,
              "] times its start, so the fit cannot reach it and puts the difference on the other "
              "rig parameters; declare inertia_kgm2 in run.json (or set Stop/Rotating inertia)")};
}

double max_standstill_speed_rpm(double initial_speed_rpm) {
  return std::max(1.0, standstill_speed_fraction * initial_speed_rpm);
}

double measured_stop_time_s(const MeasuredRun& run, double standstill_rpm) {
  const auto& t = run.channels().time_s();
  const auto& n = run.channels().values("speed_rpm");
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::isfinite(n[k]) && n[k] <= standstill_rpm)
      return t[k];
  return t.empty() ? 0.0 : t.back();
}

namespace {
std::string run_named(const MeasuredRun& run, const std::filesystem::path& folder) {
  return common::cat("the measured run '", common::printable(run.conditions().name), "' (",
                     common::printable(folder.string()), ")");
}
} // namespace

void require_standstill_speed_fits_run(const MeasuredRun& run,
                                       const std::filesystem::path& folder,
                                       double standstill_speed_rpm) {
  using common::cat;
  const double n0 = run.conditions().initial_speed_rpm;
  const double limit = max_standstill_speed_rpm(n0);
  if (standstill_speed_rpm <= limit)
    return;
  const double t_cut = measured_stop_time_s(run, standstill_speed_rpm);
  const double t_stop = measured_stop_time_s(run, 1.0); // the default standstill speed
  throw common::InputError(
      cat("Stop/Standstill speed = ", standstill_speed_rpm, " rpm ends the model's stop of ",
          run_named(run, folder), " while its disc still turns: the run starts at ", n0,
          " rpm (initial_speed_rpm) and its speed falls to ", standstill_speed_rpm,
          " rpm at t = ", t_cut, " s, but to standstill only at t = ", t_stop,
          " s; close-loop compares the whole measured stop, so a verdict on the rest would come "
          "from a truncated simulation. Expected at most ",
          limit, " rpm (", 100.0 * standstill_speed_fraction,
          " % of the run's initial speed, at least the default 1 rpm)"));
}

void require_duration_covers_stop(const MeasuredRun& run,
                                  const std::filesystem::path& folder,
                                  double max_duration_s,
                                  double standstill_speed_rpm,
                                  double kinematics_stop_time_s) {
  using common::cat;
  const bool kinematics = std::isfinite(kinematics_stop_time_s);
  const double t_stop =
      kinematics ? kinematics_stop_time_s : measured_stop_time_s(run, standstill_speed_rpm);
  const double needed = kinematics ? t_stop : free_running_duration_factor * t_stop;
  if (max_duration_s >= needed)
    return;
  throw common::InputError(cat(
      "Stop/Maximum duration = ", max_duration_s, " s ends the model's stop of ",
      run_named(run, folder), " before its standstill at t = ", t_stop, " s (",
      kinematics ? "the measured kinematics' stop" : "the speed channel at Stop/Standstill speed",
      "): close-loop compares the whole measured stop, so a verdict on the rest would come from "
      "a truncated simulation. Expected at least ",
      needed, " s",
      kinematics ? std::string(" (the measured stop)")
                 : cat(" (", free_running_duration_factor,
                       " times the measured stop: the free-running model's stop follows the "
                       "friction and inertia the search varies)"),
      "; the default is 30 s"));
}

std::vector<std::string> check_thermal_table_span(const std::vector<double>& table_times_s,
                                                  const std::string& table,
                                                  const std::string& run_name,
                                                  double stop_time_s) {
  if (table_times_s.empty())
    return {};
  return judder::thermal_table_span_warnings(
      table_times_s.front(), table_times_s.back(), stop_time_s, table,
      common::cat("the stop of '", common::printable(run_name), "' lasts ", stop_time_s, " s"));
}

} // namespace closeloop
