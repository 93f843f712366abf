#include "mesher/disc_geometry.h"

#include "common/errors.h"
#include "common/parameters.h"
#include "common/stop_conditions.h"

#include <algorithm>
#include <cmath>

namespace mesher {

namespace {
constexpr double mm = 1e-3;
constexpr double deg = M_PI / 180.0;
using common::Patterns::Double;
using common::Patterns::Integer;

std::string fmt_mm(double v_m) {
  return common::cat(v_m / mm, " mm");
}
} // namespace

void DiscGeometry::declare_parameters(common::ParameterHandler& prm) {
  // R_e and the pads' radii are shared with the other stages: one declaration in common/.
  common::BrakeGeometry::declare(prm);
  const DiscGeometry d;
  auto num = [](double v) { return common::cat(v); };
  prm.enter_subsection("Disc geometry");
  prm.declare_entry("Outer radius", num(d.outer_radius / mm), Double(1, 2000),
                    "[mm] Outer radius of the friction ring (rim). Assumption: 256 mm disc "
                    "(the paper gives only R_e = 95.7 mm and a friction region up to 128 mm).");
  prm.declare_entry("Friction ring inner radius", num(d.ring_inner_radius / mm), Double(0.1, 2000),
                    "[mm] Inner radius of both friction plates and of the vanes; the friction "
                    "faces span from here to the outer radius. Assumption (pads ~66-122 mm).");
  prm.declare_entry("Disc thickness", num(d.thickness / mm), Double(0.1, 500),
                    "[mm] Nominal distance between the two friction faces. Assumption: 22 mm.");
  prm.declare_entry("Inboard plate thickness", num(d.inboard_plate_thickness / mm),
                    Double(0.01, 500),
                    "[mm] Axial thickness of the inboard (piston-side) friction plate. The vane "
                    "height is disc thickness minus both plate thicknesses. Assumption.");
  prm.declare_entry("Outboard plate thickness", num(d.outboard_plate_thickness / mm),
                    Double(0.01, 500),
                    "[mm] Axial thickness of the outboard (finger-side) friction plate. "
                    "Assumption.");
  prm.declare_entry("Number of vanes", std::to_string(d.n_vanes), Integer(3, 720),
                    "[-] Number of straight radial vanes (paper: 36 vent circles).");
  prm.declare_entry("Vane angular width", num(d.vane_angle / deg), Double(0.01, 180),
                    "[deg] Angular width of one vane, constant along the radius (paper: 3 deg "
                    "of each 10 deg pitch; the channel takes the rest, 3.5 + 3.5 deg).");
  prm.declare_entry("Hat side", "outboard", common::Patterns::Selection("outboard|inboard"),
                    "[-] Which plate the neck joins and towards which side the hat protrudes: "
                    "outboard = +z, the caliper-finger side (usual passenger-car disc).");
  prm.declare_entry("Hat outer radius", num(d.hat_outer_radius / mm), Double(0.1, 2000),
                    "[mm] Outer radius of the hat wall. The neck spans radially from the hat "
                    "wall's inner radius to the friction ring inner radius. Assumption.");
  prm.declare_entry("Hat wall thickness", num(d.hat_wall_thickness / mm), Double(0.01, 500),
                    "[mm] Radial thickness of the cylindrical hat wall. Assumption.");
  prm.declare_entry("Hat height", num(d.hat_height / mm), Double(0.01, 1000),
                    "[mm] Axial distance from the hat-side friction face to the outer face of "
                    "the hat flange (the disc's total height is thickness + hat height). "
                    "Assumption.");
  prm.declare_entry("Hat flange thickness", num(d.flange_thickness / mm), Double(0.01, 500),
                    "[mm] Axial thickness of the hat's mounting flange (the 'hat thickness'). "
                    "Assumption.");
  prm.declare_entry("Centre bore radius", num(d.bore_radius / mm), Double(0.1, 2000),
                    "[mm] Radius of the centre bore of the hat flange. Assumption (65 mm bore).");
  prm.declare_entry("Mounting face outer radius", num(d.mounting_radius / mm), Double(0.1, 2000),
                    "[mm] The hub-contact annulus of the flange (bore to this radius, on the "
                    "flange face towards the ring) is the mounting face, fixed in the "
                    "mechanics. Assumption.");
  prm.declare_entry("Density", num(d.density), Double(1, 1e5),
                    "[kg/m^3] Density used for the mass in the mesh report only (paper Table 2: "
                    "7200 for the disc).");
  prm.leave_subsection();

  prm.enter_subsection("Mesh resolution");
  prm.declare_entry("Circumferential divisions per vane", std::to_string(d.n_circ_vane),
                    Integer(1, 64), "[-] Element divisions across one vane (paper: 1, 3 deg).");
  prm.declare_entry("Circumferential divisions per channel", std::to_string(d.n_circ_channel),
                    Integer(1, 64),
                    "[-] Element divisions across one vent channel (paper: 2, 3.5 + 3.5 deg).");
  prm.declare_entry("Radial divisions ring inside R_e", std::to_string(d.n_rad_ring_inside),
                    Integer(1, 256), "[-] Radial divisions from the ring inner radius to R_e.");
  prm.declare_entry("Radial divisions ring outside R_e", std::to_string(d.n_rad_ring_outside),
                    Integer(1, 256), "[-] Radial divisions from R_e to the outer radius.");
  prm.declare_entry("Radial divisions neck", std::to_string(d.n_rad_neck), Integer(1, 256),
                    "[-] Radial divisions between the hat wall and the ring inner radius.");
  prm.declare_entry("Radial divisions hat wall", std::to_string(d.n_rad_hat_wall), Integer(1, 256),
                    "[-] Radial divisions through the hat wall.");
  prm.declare_entry("Radial divisions flange", std::to_string(d.n_rad_flange), Integer(1, 256),
                    "[-] Radial divisions of the flange between the mounting face and the wall.");
  prm.declare_entry("Radial divisions mounting face", std::to_string(d.n_rad_mounting),
                    Integer(1, 256), "[-] Radial divisions across the mounting face.");
  prm.declare_entry("Axial divisions per plate", std::to_string(d.n_ax_plate), Integer(1, 256),
                    "[-] Axial divisions through each friction plate (and the neck).");
  prm.declare_entry("Axial divisions vanes", std::to_string(d.n_ax_vane), Integer(1, 256),
                    "[-] Axial divisions over the vane height.");
  prm.declare_entry("Axial divisions hat wall", std::to_string(d.n_ax_hat_wall), Integer(1, 256),
                    "[-] Axial divisions along the hat wall.");
  prm.declare_entry("Axial divisions flange", std::to_string(d.n_ax_flange), Integer(1, 256),
                    "[-] Axial divisions through the hat flange.");
  prm.declare_entry("Plate grading", num(d.plate_grading), Double(1, 100),
                    "[-] Axial grading of each friction plate (and the neck): thickness of its "
                    "cell next to the vanes over that of its cell at the friction face (1 = "
                    "uniform); the frictional heat enters at the face");
  prm.declare_entry("Node circles at the pad edges", "true", common::Patterns::Bool(),
                    "[-] Put node circles on the friction ring at the pads' inner and outer radii "
                    "(Brake/Pad inner radius, Pad outer radius), where the heat input starts and "
                    "stops; false: the paper's plain radial divisions");
  prm.declare_entry("Ring node radii", "", common::Patterns::Anything(),
                    "[mm] Extra node circles on the friction ring (comma-separated, may be "
                    "empty) besides R_e and the pad edges; the radial divisions inside and "
                    "outside R_e are spread over the pieces they cut");
  prm.declare_entry("Refinement factor", num(d.refinement), Double(0.25, 16),
                    "[-] Multiplies every division count above (1 = the paper's 16 radii, 8 "
                    "heights and 108 circumferential divisions); use 1, 2, 4 for a "
                    "convergence study.");
  prm.leave_subsection();
}

DiscGeometry DiscGeometry::from_parameters(common::ParameterHandler& prm) {
  DiscGeometry d;
  const common::BrakeGeometry brake = common::BrakeGeometry::parse(prm);
  d.effective_radius = brake.effective_radius_m();
  prm.enter_subsection("Disc geometry");
  d.outer_radius = prm.get_double("Outer radius") * mm;
  d.ring_inner_radius = prm.get_double("Friction ring inner radius") * mm;
  d.thickness = prm.get_double("Disc thickness") * mm;
  d.inboard_plate_thickness = prm.get_double("Inboard plate thickness") * mm;
  d.outboard_plate_thickness = prm.get_double("Outboard plate thickness") * mm;
  d.n_vanes = prm.get_integer("Number of vanes");
  d.vane_angle = prm.get_double("Vane angular width") * deg;
  d.hat_side = prm.get("Hat side") == "inboard" ? HatSide::inboard : HatSide::outboard;
  d.hat_outer_radius = prm.get_double("Hat outer radius") * mm;
  d.hat_wall_thickness = prm.get_double("Hat wall thickness") * mm;
  d.hat_height = prm.get_double("Hat height") * mm;
  d.flange_thickness = prm.get_double("Hat flange thickness") * mm;
  d.bore_radius = prm.get_double("Centre bore radius") * mm;
  d.mounting_radius = prm.get_double("Mounting face outer radius") * mm;
  d.density = prm.get_double("Density");
  prm.leave_subsection();

  prm.enter_subsection("Mesh resolution");
  d.n_circ_vane = prm.get_integer("Circumferential divisions per vane");
  d.n_circ_channel = prm.get_integer("Circumferential divisions per channel");
  d.n_rad_ring_inside = prm.get_integer("Radial divisions ring inside R_e");
  d.n_rad_ring_outside = prm.get_integer("Radial divisions ring outside R_e");
  d.n_rad_neck = prm.get_integer("Radial divisions neck");
  d.n_rad_hat_wall = prm.get_integer("Radial divisions hat wall");
  d.n_rad_flange = prm.get_integer("Radial divisions flange");
  d.n_rad_mounting = prm.get_integer("Radial divisions mounting face");
  d.n_ax_plate = prm.get_integer("Axial divisions per plate");
  d.n_ax_vane = prm.get_integer("Axial divisions vanes");
  d.n_ax_hat_wall = prm.get_integer("Axial divisions hat wall");
  d.n_ax_flange = prm.get_integer("Axial divisions flange");
  d.refinement = prm.get_double("Refinement factor");
  d.plate_grading = prm.get_double("Plate grading");
  d.ring_node_radii.clear();
  for (const double r :
       common::parse_double_list(prm.get("Ring node radii"), "Mesh resolution/Ring node radii"))
    d.ring_node_radii.push_back(r * mm);
  const bool pad_edges = prm.get_bool("Node circles at the pad edges");
  prm.leave_subsection();
  // The pad band's edges are node circles where they cut the ring (an extra circle given at the
  // same radius is the same circle).
  for (const double r_mm : {brake.pad_inner_radius_mm, brake.pad_outer_radius_mm}) {
    if (!pad_edges)
      break;
    const double r = r_mm * mm;
    const bool known = std::any_of(d.ring_node_radii.begin(), d.ring_node_radii.end(),
                                   [&](double x) { return std::abs(x - r) < 1e-9; });
    if (!known && r > d.ring_inner_radius && r < d.outer_radius &&
        std::abs(r - d.effective_radius) > 1e-9)
      d.ring_node_radii.push_back(r);
  }
  std::sort(d.ring_node_radii.begin(), d.ring_node_radii.end());
  d.validate();
  // The pads run on the friction ring: a pad beyond it (Pad outer radius 200 mm on a 128 mm
  // disc) was meshed without a word and refused only by the thermal stage.
  common::require(brake.pad_inner_radius_mm * mm >= d.ring_inner_radius - 1e-12 &&
                      brake.pad_outer_radius_mm * mm <= d.outer_radius + 1e-12,
                  common::cat("Brake/Pad inner radius = ", brake.pad_inner_radius_mm,
                              " mm, Pad outer radius = ", brake.pad_outer_radius_mm,
                              " mm: the pads must run on the friction ring [",
                              d.ring_inner_radius / mm, ", ", d.outer_radius / mm,
                              "] mm (Disc geometry/Friction ring inner radius, Outer radius)"));
  // ... and on the meshed face, whose polygonal rim lies inside the outer radius (pads to 128 mm
  // on the 128 mm disc were meshed, then refused by the thermal stage's pad grid).
  common::require(brake.pad_outer_radius_mm * mm <= d.rim_inscribed_radius() * (1 + 1e-12),
                  common::cat("Brake/Pad outer radius = ", brake.pad_outer_radius_mm,
                              " mm reaches beyond the meshed friction face: its rim is a polygon "
                              "of ",
                              d.n_circumferential(), " straight edges that comes within ",
                              d.rim_inscribed_radius() / mm, " mm of the axis (Outer radius ",
                              d.outer_radius / mm,
                              " mm); expected at most that, or more circumferential divisions "
                              "(Mesh resolution/Circumferential divisions per vane, per channel, "
                              "Refinement factor)"));
  return d;
}

void DiscGeometry::validate() const {
  using common::cat;
  using common::require;
  const std::string g = "Disc geometry/";
  auto positive = [&](double v, const char* name) {
    require(std::isfinite(v) && v > 0, cat(g, name, " = ", v / mm,
                                           " mm: expected a positive, "
                                           "finite length"));
  };
  positive(outer_radius, "Outer radius");
  positive(ring_inner_radius, "Friction ring inner radius");
  positive(effective_radius, "Effective radius");
  positive(thickness, "Disc thickness");
  positive(inboard_plate_thickness, "Inboard plate thickness");
  positive(outboard_plate_thickness, "Outboard plate thickness");
  positive(hat_outer_radius, "Hat outer radius");
  positive(hat_wall_thickness, "Hat wall thickness");
  positive(hat_height, "Hat height");
  positive(flange_thickness, "Hat flange thickness");
  positive(bore_radius, "Centre bore radius");
  positive(mounting_radius, "Mounting face outer radius");
  require(std::isfinite(density) && density > 0,
          cat(g, "Density = ", density, ": expected a positive density [kg/m^3]"));

  require(vane_height() > 0, cat(g, "Inboard plate thickness + Outboard plate thickness = ",
                                 fmt_mm(inboard_plate_thickness + outboard_plate_thickness),
                                 " is not less than Disc thickness = ", fmt_mm(thickness),
                                 ": the plates leave no room for the vanes"));
  require(ring_inner_radius < outer_radius,
          cat(g, "Friction ring inner radius = ", fmt_mm(ring_inner_radius),
              " must be less than Outer radius = ", fmt_mm(outer_radius)));
  require(effective_radius > ring_inner_radius && effective_radius < outer_radius,
          cat("Brake/Effective radius = ", fmt_mm(effective_radius),
              " must lie strictly inside the friction ring (", fmt_mm(ring_inner_radius), ", ",
              fmt_mm(outer_radius), ")"));
  require(hat_outer_radius < ring_inner_radius,
          cat(g, "Hat outer radius = ", fmt_mm(hat_outer_radius),
              " must be less than Friction ring inner radius = ", fmt_mm(ring_inner_radius),
              " (hub larger than the ring; the neck needs a positive radial length)"));
  require(hat_outer_radius < outer_radius,
          cat(g, "Hat outer radius = ", fmt_mm(hat_outer_radius),
              " must be less than Outer radius = ", fmt_mm(outer_radius)));
  const double hat_inner = hat_outer_radius - hat_wall_thickness;
  require(hat_inner > mounting_radius,
          cat(g, "Hat outer radius - Hat wall thickness = ", fmt_mm(hat_inner),
              " must be greater than Mounting face outer radius = ", fmt_mm(mounting_radius)));
  require(mounting_radius > bore_radius,
          cat(g, "Mounting face outer radius = ", fmt_mm(mounting_radius),
              " must be greater than Centre bore radius = ", fmt_mm(bore_radius)));
  require(hat_height > flange_thickness, cat(g, "Hat height = ", fmt_mm(hat_height),
                                             " must be greater than Hat flange "
                                             "thickness = ",
                                             fmt_mm(flange_thickness)));
  require(n_vanes >= 3, cat(g, "Number of vanes = ", n_vanes, ": expected at least 3"));
  require(std::isfinite(vane_angle) && vane_angle > 0 && vane_angle < pitch_angle(),
          cat(g, "Vane angular width = ", vane_angle / deg,
              " deg must be positive and less than the vane pitch 360/", n_vanes, " = ",
              pitch_angle() / deg, " deg"));

  const std::string m = "Mesh resolution/";
  for (auto [v, name] : {std::pair{n_circ_vane, "Circumferential divisions per vane"},
                         {n_circ_channel, "Circumferential divisions per channel"},
                         {n_rad_ring_inside, "Radial divisions ring inside R_e"},
                         {n_rad_ring_outside, "Radial divisions ring outside R_e"},
                         {n_rad_neck, "Radial divisions neck"},
                         {n_rad_hat_wall, "Radial divisions hat wall"},
                         {n_rad_flange, "Radial divisions flange"},
                         {n_rad_mounting, "Radial divisions mounting face"},
                         {n_ax_plate, "Axial divisions per plate"},
                         {n_ax_vane, "Axial divisions vanes"},
                         {n_ax_hat_wall, "Axial divisions hat wall"},
                         {n_ax_flange, "Axial divisions flange"}})
    require(v >= 1, cat(m, name, " = ", v, ": expected at least 1"));
  require(std::isfinite(refinement) && refinement > 0,
          cat(m, "Refinement factor = ", refinement, ": expected a positive factor"));
  require(std::isfinite(plate_grading) && plate_grading >= 1,
          cat(m, "Plate grading = ", plate_grading, ": expected a ratio >= 1"));
  for (std::size_t i = 0; i < ring_node_radii.size(); ++i) {
    const double r = ring_node_radii[i];
    require(std::isfinite(r) && r > ring_inner_radius && r < outer_radius &&
                std::abs(r - effective_radius) > 1e-9 &&
                (i == 0 || r > ring_node_radii[i - 1] + 1e-9),
            cat(m, "Ring node radii: ", fmt_mm(r), " must lie strictly inside the friction ring (",
                fmt_mm(ring_inner_radius), ", ", fmt_mm(outer_radius),
                "), differ from R_e and appear once"));
  }
  // A guard against a typo that would exhaust memory: 8 nodes of 3 doubles per cell plus ids.
  const double n_cells_bound = max_cells();
  require(n_cells_bound < 2e7, cat(m, "the resolution asks for up to ", n_cells_bound,
                                   " cells (more than 2e7): lower the refinement or divisions"));
}

double DiscGeometry::max_cells() const {
  const double n_r =
      refinement * double(n_rad_ring_inside + n_rad_ring_outside + n_rad_neck +
                          ring_node_radii.size() + n_rad_hat_wall + n_rad_flange + n_rad_mounting);
  const double n_z = refinement * double(2 * n_ax_plate + n_ax_vane + n_ax_hat_wall + n_ax_flange);
  return n_r * n_z * n_circumferential();
}

std::vector<double> DiscGeometry::analytic_volume_by_material() const {
  std::vector<double> v(6, 0.0);
  const double ring_area =
      M_PI * (outer_radius * outer_radius - ring_inner_radius * ring_inner_radius);
  const double hat_inner = hat_outer_radius - hat_wall_thickness;
  v[3] = ring_area * inboard_plate_thickness;
  v[4] = ring_area * outboard_plate_thickness;
  v[5] = ring_area * (n_vanes * vane_angle / (2 * M_PI)) * vane_height();
  v[2] = M_PI * (ring_inner_radius * ring_inner_radius - hat_inner * hat_inner) *
         hat_side_plate_thickness();
  v[1] =
      M_PI * (hat_outer_radius * hat_outer_radius - hat_inner * hat_inner) *
          (hat_height - flange_thickness) +
      M_PI * (hat_outer_radius * hat_outer_radius - bore_radius * bore_radius) * flange_thickness;
  return v;
}

double DiscGeometry::analytic_volume() const {
  double s = 0;
  for (double x : analytic_volume_by_material())
    s += x;
  return s;
}

} // namespace mesher
