#include "common/stop_conditions.h"

#include "common/errors.h"
#include "common/stop_ranges.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace common {

namespace {

using common::Patterns::Double;

// The one range of each shared quantity [unit of the entry] (line pressure and initial speed from
// common/stop_ranges.h, which the FE's stop-history reader shares).
constexpr double p_min = stop_ranges::line_pressure_min_bar,
                 p_max = stop_ranges::line_pressure_max_bar;
constexpr double n_min = stop_ranges::initial_speed_min_rpm,
                 n_max = stop_ranges::initial_speed_max_rpm;
constexpr double T_min = -50, T_max = 800; // C: the material data's validity
constexpr double r_min = 1, r_max = 2000;  // mm
constexpr double s_min = 1e-6, s_max = 1;  // m^2

// Shortest text that reads back as the same double (the echoed parameters are exact).
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void in_range(double v, double lo, double hi, const std::string& entry, const std::string& unit) {
  require(std::isfinite(v) && v >= lo && v <= hi,
          cat(entry, " = ", v, " ", unit, ": expected a value in [", lo, ", ", hi, "] ", unit));
}

} // namespace

void StopConditions::declare(common::ParameterHandler& prm) {
  const StopConditions d;
  prm.enter_subsection("Stop");
  prm.declare_entry("Line pressure", exact(d.line_pressure_bar), Double(p_min, p_max),
                    "[bar] Applied brake line pressure P0, constant over the stop (paper: 45; "
                    "also 15, 25, 35). Shared by every stage (common/stop_conditions.h)");
  prm.declare_entry("Initial speed", exact(d.initial_speed_rpm), Double(n_min, n_max),
                    "[rpm] Disc speed omega0 at brake application (paper: 1200). Shared by every "
                    "stage");
  prm.declare_entry("Initial disc temperature", exact(d.initial_temperature_C),
                    Double(T_min, T_max),
                    "[C] Uniform disc temperature T0 at brake application (paper: 50): the FE's "
                    "initial and stress-free reference temperature; the judder model is "
                    "isothermal and records it. Shared by every stage");
  prm.leave_subsection();
}

StopConditions StopConditions::parse(common::ParameterHandler& prm) {
  StopConditions c;
  prm.enter_subsection("Stop");
  c.line_pressure_bar = prm.get_double("Line pressure");
  c.initial_speed_rpm = prm.get_double("Initial speed");
  c.initial_temperature_C = prm.get_double("Initial disc temperature");
  prm.leave_subsection();
  return c;
}

void StopConditions::check() const {
  in_range(line_pressure_bar, p_min, p_max, "Stop/Line pressure", "bar");
  in_range(initial_speed_rpm, n_min, n_max, "Stop/Initial speed", "rpm");
  in_range(initial_temperature_C, T_min, T_max, "Stop/Initial disc temperature", "C");
}

void StopConditions::write(common::ParameterHandler& prm) const {
  check();
  prm.enter_subsection("Stop");
  prm.set("Line pressure", exact(line_pressure_bar));
  prm.set("Initial speed", exact(initial_speed_rpm));
  prm.set("Initial disc temperature", exact(initial_temperature_C));
  prm.leave_subsection();
}

double StopConditions::initial_speed_rad_s() const {
  return initial_speed_rpm * M_PI / 30.0;
}

bool StopConditions::operator==(const StopConditions& o) const {
  return line_pressure_bar == o.line_pressure_bar && initial_speed_rpm == o.initial_speed_rpm &&
         initial_temperature_C == o.initial_temperature_C;
}

void BrakeGeometry::declare(common::ParameterHandler& prm) {
  const BrakeGeometry d;
  prm.enter_subsection("Brake");
  prm.declare_entry("Effective radius", exact(d.effective_radius_mm), Double(r_min, r_max),
                    "[mm] Effective friction radius R_e (paper: 95.7): brake torque 2 mu P s R_e; "
                    "the mesh has a node circle there (sensors, DTV_T). Shared by every stage "
                    "(common/stop_conditions.h)");
  prm.declare_entry("Piston area", exact(d.piston_area_m2), Double(s_min, s_max),
                    "[m^2] Caliper piston area s (paper: 1.96e-3): the clamp force on each pad is "
                    "P s. Shared by every stage");
  prm.declare_entry("Pad inner radius", exact(d.pad_inner_radius_mm), Double(r_min, r_max),
                    "[mm] Inner radius of the pads' friction faces. Assumption (the paper gives "
                    "only R_e): with the outer radius 120 mm the uniform-pressure friction radius "
                    "2/3 (ro^3 - ri^3)/(ro^2 - ri^2) is 95.6 mm, the paper's R_e = 95.7 mm");
  prm.declare_entry("Pad outer radius", exact(d.pad_outer_radius_mm), Double(r_min, r_max),
                    "[mm] Outer radius of the pads' friction faces (below the disc's 128 mm). "
                    "Assumption (see Pad inner radius)");
  prm.leave_subsection();
}

BrakeGeometry BrakeGeometry::parse(common::ParameterHandler& prm) {
  BrakeGeometry g;
  prm.enter_subsection("Brake");
  g.effective_radius_mm = prm.get_double("Effective radius");
  g.piston_area_m2 = prm.get_double("Piston area");
  g.pad_inner_radius_mm = prm.get_double("Pad inner radius");
  g.pad_outer_radius_mm = prm.get_double("Pad outer radius");
  prm.leave_subsection();
  g.check();
  return g;
}

void BrakeGeometry::check() const {
  in_range(effective_radius_mm, r_min, r_max, "Brake/Effective radius", "mm");
  in_range(piston_area_m2, s_min, s_max, "Brake/Piston area", "m^2");
  in_range(pad_inner_radius_mm, r_min, r_max, "Brake/Pad inner radius", "mm");
  in_range(pad_outer_radius_mm, r_min, r_max, "Brake/Pad outer radius", "mm");
  require(pad_inner_radius_mm < pad_outer_radius_mm,
          cat("Brake/Pad inner radius = ", pad_inner_radius_mm,
              " mm: expected below Brake/Pad outer radius = ", pad_outer_radius_mm,
              " mm (the pads' friction surface runs from the inner to the outer radius)"));
  require(pad_inner_radius_mm < effective_radius_mm && effective_radius_mm < pad_outer_radius_mm,
          cat("Brake/Effective radius = ", effective_radius_mm,
              " mm: expected between Brake/Pad inner radius = ", pad_inner_radius_mm,
              " mm and Brake/Pad outer radius = ", pad_outer_radius_mm, " mm"));
}

void BrakeGeometry::write(common::ParameterHandler& prm) const {
  check();
  prm.enter_subsection("Brake");
  prm.set("Effective radius", exact(effective_radius_mm));
  prm.set("Piston area", exact(piston_area_m2));
  prm.set("Pad inner radius", exact(pad_inner_radius_mm));
  prm.set("Pad outer radius", exact(pad_outer_radius_mm));
  prm.leave_subsection();
}

double BrakeGeometry::effective_radius_m() const {
  return std::strtod((exact(effective_radius_mm) + "e-3").c_str(), nullptr);
}

bool BrakeGeometry::operator==(const BrakeGeometry& o) const {
  return effective_radius_mm == o.effective_radius_mm && piston_area_m2 == o.piston_area_m2 &&
         pad_inner_radius_mm == o.pad_inner_radius_mm &&
         pad_outer_radius_mm == o.pad_outer_radius_mm;
}

void require_shared_quantities_unchanged(common::ParameterHandler& prm,
                                         const StopConditions* stop,
                                         const BrakeGeometry* brake,
                                         const std::string& source) {
  const auto differs = [&](const std::string& entry, double given, double stage) {
    require(given == stage,
            cat(source, " sets ", entry, " = ", stage, " but the case sets ", entry, " = ", given,
                ": the stop conditions and the brake geometry are set once, in the case file's ",
                entry.substr(0, entry.find('/')), " section, for every stage"));
  };
  if (stop) {
    const StopConditions s = StopConditions::parse(prm);
    differs("Stop/Line pressure", stop->line_pressure_bar, s.line_pressure_bar);
    differs("Stop/Initial speed", stop->initial_speed_rpm, s.initial_speed_rpm);
    differs("Stop/Initial disc temperature", stop->initial_temperature_C, s.initial_temperature_C);
  }
  if (brake) {
    const BrakeGeometry b = BrakeGeometry::parse(prm);
    differs("Brake/Effective radius", brake->effective_radius_mm, b.effective_radius_mm);
    differs("Brake/Piston area", brake->piston_area_m2, b.piston_area_m2);
    differs("Brake/Pad inner radius", brake->pad_inner_radius_mm, b.pad_inner_radius_mm);
    differs("Brake/Pad outer radius", brake->pad_outer_radius_mm, b.pad_outer_radius_mm);
  }
}

} // namespace common
