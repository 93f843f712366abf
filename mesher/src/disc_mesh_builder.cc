#include "mesher/disc_mesh_builder.h"

#include "common/errors.h"
#include "common/mesh_ids.h"
#include "mesher/runout_morph.h"

#include <cmath>
#include <iostream>
#include <limits>

namespace mesher {

namespace {

// Uniform subdivision of [a, b] into n intervals, appended to lines (without a, which is
// already the last entry).
void append_lines(std::vector<double>& lines, double b, int n) {
  const double a = lines.back();
  for (int i = 1; i <= n; ++i)
    lines.push_back(i == n ? b : a + (b - a) * i / n);
}

// Geometric subdivision of [a, b] into n intervals whose sizes grow by the factor
// ratio^(1/(n-1)) from a to b (ratio = last / first size >= 1), appended to lines; with
// fine_at_end the sizes shrink towards b instead. ratio 1: uniform.
void append_graded_lines(
    std::vector<double>& lines, double b, int n, double ratio, bool fine_at_end) {
  const double a = lines.back();
  if (n == 1 || ratio == 1.0) {
    append_lines(lines, b, n);
    return;
  }
  const double q = std::pow(ratio, 1.0 / (n - 1));
  std::vector<double> size(n);
  double total = 0;
  for (int i = 0; i < n; ++i)
    total += size[i] = std::pow(q, fine_at_end ? n - 1 - i : i);
  double x = 0;
  for (int i = 1; i <= n; ++i) {
    x += size[i - 1];
    lines.push_back(i == n ? b : a + (b - a) * x / total);
  }
}

// The ring's radial divisions of [a, b] (n in total) spread over the sub-intervals cut by the
// node circles inside (a, b), in proportion to their lengths, at least one each.
std::vector<int> split_divisions(const std::vector<double>& cuts, int n) {
  const std::size_t m = cuts.size() - 1;
  std::vector<int> k(m, 1);
  const double length = cuts.back() - cuts.front();
  // Each sub-interval's share of the n divisions, n L_i / L, rounded so that they add up: the
  // divisions beyond one each go one by one to the largest deficit.
  std::vector<double> share(m);
  for (std::size_t i = 0; i < m; ++i)
    share[i] = n * (cuts[i + 1] - cuts[i]) / length;
  for (int left = n - int(m); left > 0; --left) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < m; ++i)
      if (share[i] - k[i] > share[best] - k[best])
        best = i;
    ++k[best];
  }
  return k;
}

// Local axial zones, counted from the plate away from the hat (z' = -h/2) towards the flange.
enum class Zone { far_plate, vane_layer, near_plate, hat_wall, flange };
// Radial zones, from the bore outwards.
enum class Ring { mounting, flange, hat_wall, neck, friction_ring };

struct Grid {
  std::vector<double> r, z;      // node lines; z in the local frame (hat towards +z')
  std::vector<double> phi;       // node angles [rad], n_c of them (periodic)
  std::vector<bool> vane_sector; // per circumferential cell
  std::vector<Zone> z_zone;      // per axial cell
  std::vector<Ring> r_zone;      // per radial cell
  std::size_t n_r() const { return r.size() - 1; }
  std::size_t n_z() const { return z.size() - 1; }
  std::size_t n_c() const { return phi.size(); }
};

Grid make_grid(const DiscGeometry& g) {
  Grid grid;
  const auto f = [&](int n) { return g.divisions(n); };
  const double hat_inner = g.hat_outer_radius - g.hat_wall_thickness;
  grid.r = {g.bore_radius};
  auto radial = [&](double b, int n, Ring zone) {
    append_lines(grid.r, b, f(n));
    grid.r_zone.insert(grid.r_zone.end(), f(n), zone);
  };
  radial(g.mounting_radius, g.n_rad_mounting, Ring::mounting);
  radial(hat_inner, g.n_rad_flange, Ring::flange);
  radial(g.hat_outer_radius, g.n_rad_hat_wall, Ring::hat_wall);
  radial(g.ring_inner_radius, g.n_rad_neck, Ring::neck);
  // The friction ring from its inner radius to R_e and on to the rim, cut at the extra node
  // circles (e.g. the pad band's edges, where the heat flux starts and stops).
  auto ring_zone = [&](double a, double b, int n) {
    std::vector<double> cuts = {a};
    for (const double c : g.ring_node_radii)
      if (c > a && c < b)
        cuts.push_back(c);
    cuts.push_back(b);
    const std::vector<int> k = split_divisions(cuts, f(n));
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      append_lines(grid.r, cuts[i + 1], k[i]);
      grid.r_zone.insert(grid.r_zone.end(), k[i], Ring::friction_ring);
    }
  };
  ring_zone(g.ring_inner_radius, g.effective_radius, g.n_rad_ring_inside);
  ring_zone(g.effective_radius, g.outer_radius, g.n_rad_ring_outside);

  const double h = g.thickness;
  const double t_near = g.hat_side_plate_thickness();
  const double t_far = g.thickness - g.vane_height() - t_near;
  grid.z = {-0.5 * h};
  auto axial = [&](double b, int n, Zone zone) {
    append_lines(grid.z, b, f(n));
    grid.z_zone.insert(grid.z_zone.end(), f(n), zone);
  };
  // The plates are graded towards their friction faces (z' = -h/2 and +h/2), where the
  // frictional heat enters and the temperature gradient is steepest.
  append_graded_lines(grid.z, -0.5 * h + t_far, f(g.n_ax_plate), g.plate_grading, false);
  grid.z_zone.insert(grid.z_zone.end(), f(g.n_ax_plate), Zone::far_plate);
  axial(0.5 * h - t_near, g.n_ax_vane, Zone::vane_layer);
  append_graded_lines(grid.z, 0.5 * h, f(g.n_ax_plate), g.plate_grading, true);
  grid.z_zone.insert(grid.z_zone.end(), f(g.n_ax_plate), Zone::near_plate);
  axial(0.5 * h + g.hat_height - g.flange_thickness, g.n_ax_hat_wall, Zone::hat_wall);
  axial(0.5 * h + g.hat_height, g.n_ax_flange, Zone::flange);

  // Each pitch starts with its vane: phi in [k p, k p + w], then the channel up to (k+1) p.
  const double p = g.pitch_angle(), w = g.vane_angle;
  const int nv = f(g.n_circ_vane), nch = f(g.n_circ_channel);
  for (int k = 0; k < g.n_vanes; ++k) {
    for (int i = 0; i < nv; ++i) {
      grid.phi.push_back(k * p + w * i / nv);
      grid.vane_sector.push_back(true);
    }
    for (int i = 0; i < nch; ++i) {
      grid.phi.push_back(k * p + w + (p - w) * i / nch);
      grid.vane_sector.push_back(false);
    }
  }
  return grid;
}

// Material of section cell (ir, kz) in circumferential cell jc; 0 = void.
std::uint8_t material_of(
    const Grid& grid, const DiscGeometry& g, std::size_t ir, std::size_t jc, std::size_t kz) {
  const bool outboard_hat = g.hat_side == HatSide::outboard;
  const std::uint8_t far_plate = outboard_hat ? mesh_ids::inboard_plate : mesh_ids::outboard_plate;
  const std::uint8_t near_plate = outboard_hat ? mesh_ids::outboard_plate : mesh_ids::inboard_plate;
  const Zone z = grid.z_zone[kz];
  switch (grid.r_zone[ir]) {
  case Ring::friction_ring:
    if (z == Zone::far_plate)
      return far_plate;
    if (z == Zone::near_plate)
      return near_plate;
    if (z == Zone::vane_layer)
      return grid.vane_sector[jc] ? mesh_ids::vanes : 0;
    return 0;
  case Ring::neck:
    return z == Zone::near_plate ? mesh_ids::neck : 0;
  case Ring::hat_wall:
    if (z == Zone::near_plate)
      return mesh_ids::neck;
    return (z == Zone::hat_wall || z == Zone::flange) ? mesh_ids::hat : 0;
  case Ring::mounting:
  case Ring::flange:
    return z == Zone::flange ? mesh_ids::hat : 0;
  }
  return 0;
}

// Directions of a cell face in the local frame (r, phi, z').
enum Dir { minus_r, plus_r, minus_phi, plus_phi, minus_z, plus_z };

std::uint8_t
boundary_id_of(const Grid& grid, const DiscGeometry& g, std::uint8_t mat, std::size_t ir, Dir d) {
  const bool outboard_hat = g.hat_side == HatSide::outboard;
  const std::uint8_t far_face =
      outboard_hat ? mesh_ids::inboard_friction_face : mesh_ids::outboard_friction_face;
  const std::uint8_t near_face =
      outboard_hat ? mesh_ids::outboard_friction_face : mesh_ids::inboard_friction_face;
  const std::uint8_t far_plate = outboard_hat ? mesh_ids::inboard_plate : mesh_ids::outboard_plate;
  if (mat == mesh_ids::neck)
    return mesh_ids::hat_neck_surfaces;
  if (mat == mesh_ids::hat)
    return (d == minus_z && grid.r_zone[ir] == Ring::mounting) ? mesh_ids::mounting_face
                                                               : mesh_ids::hat_neck_surfaces;
  // Friction ring: plates and vanes.
  if (d == plus_r)
    return mesh_ids::outer_rim;
  if (d == minus_r)
    return mesh_ids::plate_inner_edges;
  if (mat == mesh_ids::vanes)
    return mesh_ids::vent_channel_walls; // the vane's sides
  if (mat == far_plate)
    return d == minus_z ? far_face : mesh_ids::vent_channel_walls;
  return d == plus_z ? near_face : mesh_ids::vent_channel_walls;
}

// Outward-oriented corner lists of the six faces of a Gmsh/VTK hex whose local axes are
// (r, phi, z) in the global frame, indexed by global direction.
constexpr std::array<std::array<int, 4>, 6> face_corners = {{
    {0, 4, 7, 3}, // -r
    {1, 2, 6, 5}, // +r
    {0, 1, 5, 4}, // -phi
    {3, 7, 6, 2}, // +phi
    {0, 3, 2, 1}, // -z
    {4, 5, 6, 7}, // +z
}};

} // namespace

DiscMesh build_disc_mesh(const DiscGeometry& g, const common::FaceRunout& runout) {
  g.validate();
  const Grid grid = make_grid(g);
  const bool mirror = g.hat_side == HatSide::inboard; // z = -z'
  const std::size_t n_r = grid.n_r(), n_z = grid.n_z(), n_c = grid.n_c();

  DiscMesh mesh;
  mesh.thickness = g.thickness;
  mesh.runout_description = runout.description();
  for (double p : grid.phi)
    mesh.angles_deg.push_back(p * 180.0 / M_PI);
  for (double r : grid.r)
    mesh.radii_mm.push_back(r * 1e3);
  for (double z : grid.z)
    mesh.heights_mm.push_back((mirror ? -z : z) * 1e3);
  if (mirror)
    std::sort(mesh.heights_mm.begin(), mesh.heights_mm.end());

  // Section cell materials (depend on jc only through the vane sectors).
  auto cell_material = [&](std::size_t ir, std::size_t jc, std::size_t kz) -> std::uint8_t {
    return material_of(grid, g, ir, jc, kz);
  };

  // Nodes used by at least one solid cell, numbered in (kz, ir, jc) order.
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> node_of((n_r + 1) * n_c * (n_z + 1), none);
  auto key = [&](std::size_t ir, std::size_t jc, std::size_t kz) {
    return (kz * (n_r + 1) + ir) * n_c + (jc % n_c);
  };
  for (std::size_t kz = 0; kz < n_z; ++kz)
    for (std::size_t ir = 0; ir < n_r; ++ir)
      for (std::size_t jc = 0; jc < n_c; ++jc)
        if (cell_material(ir, jc, kz) != 0)
          for (int c = 0; c < 8; ++c)
            node_of[key(ir + (c & 1), jc + ((c >> 1) & 1), kz + ((c >> 2) & 1))] = 0;
  const RunoutMorph morph(g, runout);
  for (std::size_t kz = 0; kz <= n_z; ++kz)
    for (std::size_t ir = 0; ir <= n_r; ++ir)
      for (std::size_t jc = 0; jc < n_c; ++jc) {
        auto& n = node_of[key(ir, jc, kz)];
        if (n == none)
          continue;
        n = static_cast<std::uint32_t>(mesh.nodes.size());
        const double r = grid.r[ir], phi = grid.phi[jc];
        const double z0 = mirror ? -grid.z[kz] : grid.z[kz];
        const double u = morph.axial_shift(phi * 180.0 / M_PI, r, z0);
        mesh.nodes.push_back({r * std::cos(phi), r * std::sin(phi), z0 + u});
        mesh.axial_shift.push_back(u);
      }

  // Cells. Local corner (a, b, c) of section cell (ir, jc, kz); in the mirrored frame the local
  // z' axis points to -z, so the global "bottom" layer is the local top: c -> 1 - c keeps every
  // cell right-handed in (r, phi, z).
  constexpr std::array<std::array<int, 3>, 8> corner = {
      {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  std::vector<std::uint32_t> cell_of(n_r * n_c * n_z, none);
  auto cell_key = [&](std::size_t ir, std::size_t jc, std::size_t kz) {
    return (kz * n_r + ir) * n_c + jc;
  };
  for (std::size_t kz = 0; kz < n_z; ++kz)
    for (std::size_t ir = 0; ir < n_r; ++ir)
      for (std::size_t jc = 0; jc < n_c; ++jc) {
        const std::uint8_t mat = cell_material(ir, jc, kz);
        if (mat == 0)
          continue;
        std::array<std::uint32_t, 8> hex;
        for (int n = 0; n < 8; ++n) {
          const int c = mirror ? 1 - corner[n][2] : corner[n][2];
          hex[n] = node_of[key(ir + corner[n][0], jc + corner[n][1], kz + c)];
        }
        cell_of[cell_key(ir, jc, kz)] = static_cast<std::uint32_t>(mesh.cells.size());
        mesh.cells.push_back(hex);
        mesh.material.push_back(mat);
      }

  // Boundary faces: a solid cell's face whose neighbour is void or outside the grid.
  for (std::size_t kz = 0; kz < n_z; ++kz)
    for (std::size_t ir = 0; ir < n_r; ++ir)
      for (std::size_t jc = 0; jc < n_c; ++jc) {
        const std::uint32_t cell = cell_of[cell_key(ir, jc, kz)];
        if (cell == none)
          continue;
        const std::uint8_t mat = mesh.material[cell];
        auto solid = [&](long i, long j, long k) {
          if (i < 0 || k < 0 || i >= long(n_r) || k >= long(n_z))
            return false;
          return cell_of[cell_key(i, (j + n_c) % n_c, k)] != none;
        };
        const long i = long(ir), j = long(jc), k = long(kz);
        const std::array<bool, 6> has_neighbour = {solid(i - 1, j, k), solid(i + 1, j, k),
                                                   solid(i, j - 1, k), solid(i, j + 1, k),
                                                   solid(i, j, k - 1), solid(i, j, k + 1)};
        for (int d = 0; d < 6; ++d) {
          if (has_neighbour[d])
            continue;
          const std::uint8_t id = boundary_id_of(grid, g, mat, ir, static_cast<Dir>(d));
          // Local +-z' is global -+z in the mirrored frame.
          int global_d = d;
          if (mirror && d >= minus_z)
            global_d = d == minus_z ? plus_z : minus_z;
          BoundaryQuad q;
          for (int v = 0; v < 4; ++v)
            q.nodes[v] = mesh.cells[cell][face_corners[global_d][v]];
          q.cell = cell;
          q.id = id;
          mesh.boundary.push_back(q);
        }
      }

  // Friction-face node pairs, from the local bottom (z' = -h/2) and the top of the near plate.
  const std::size_t k_far = 0;
  std::size_t k_near = 0;
  while (std::abs(grid.z[k_near] - 0.5 * g.thickness) > 1e-15)
    ++k_near;
  for (std::size_t ir = 0; ir <= n_r; ++ir) {
    if (grid.r[ir] < g.ring_inner_radius)
      continue;
    for (std::size_t jc = 0; jc < n_c; ++jc) {
      const std::uint32_t a = node_of[key(ir, jc, k_far)], b = node_of[key(ir, jc, k_near)];
      mesh.inboard_face_nodes.push_back(mirror ? b : a);
      mesh.outboard_face_nodes.push_back(mirror ? a : b);
      mesh.face_angle_deg.push_back(grid.phi[jc] * 180.0 / M_PI);
      mesh.face_radius_mm.push_back(grid.r[ir] * 1e3);
    }
  }

  // Postcondition: no inverted cell. The flat mesh is valid by construction, so a failure here
  // means the run-out is too large or too short-waved for the element size.
  double worst = std::numeric_limits<double>::infinity();
  std::size_t worst_cell = 0;
  for (std::size_t c = 0; c < mesh.n_cells(); ++c) {
    const double q = mesh.scaled_jacobian(c);
    if (q < worst)
      worst = q, worst_cell = c;
  }
  if (!(worst > 0.0)) {
    const auto& x = mesh.nodes[mesh.cells[worst_cell][0]];
    throw common::InputError(
        common::cat("face run-out from ", runout.description(), " inverts the mesh: cell ",
                    worst_cell, " near r = ", std::hypot(x[0], x[1]) * 1e3,
                    " mm, phi = ", common::wrap_degrees(std::atan2(x[1], x[0]) * 180.0 / M_PI),
                    " deg has scaled Jacobian ", worst,
                    " (expected > 0): the run-out is too large or too short-waved for this mesh; "
                    "reduce it or refine the mesh"));
  }
  if (worst < 0.2)
    std::cerr << "warning: mesher: minimum scaled Jacobian " << worst << " (cell " << worst_cell
              << ") is low; results on this mesh may be inaccurate\n";
  return mesh;
}

} // namespace mesher
