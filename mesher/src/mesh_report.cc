#include "mesher/mesh_report.h"

#include "common/atomic_file.h"
#include "common/mesh_ids.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <limits>

namespace mesher {

namespace {
std::string material_name(int id) {
  for (const auto& m : mesh_ids::materials)
    if (m.id == id)
      return std::string(m.name);
  return "unknown";
}
std::string boundary_name(int id) {
  for (const auto& b : mesh_ids::boundaries)
    if (b.id == id)
      return std::string(b.name);
  return "unknown";
}
} // namespace

MeshReport
MeshReport::make(const DiscGeometry& g, const common::FaceRunout& runout, const DiscMesh& mesh) {
  MeshReport r;
  r.n_nodes = mesh.n_nodes();
  r.n_cells = mesh.n_cells();
  r.n_boundary_faces = mesh.boundary.size();
  r.min_scaled_jacobian = std::numeric_limits<double>::infinity();
  r.max_scaled_jacobian = -std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < mesh.n_cells(); ++c) {
    const int m = mesh.material[c];
    const double q = mesh.scaled_jacobian(c);
    ++r.cells_per_material[m];
    r.volume_per_material[m] += mesh.cell_volume(c);
    auto it = r.min_quality_per_material.find(m);
    if (it == r.min_quality_per_material.end() || q < it->second)
      r.min_quality_per_material[m] = q;
    r.min_scaled_jacobian = std::min(r.min_scaled_jacobian, q);
    r.max_scaled_jacobian = std::max(r.max_scaled_jacobian, q);
  }
  for (const auto& q : mesh.boundary)
    ++r.faces_per_boundary[q.id];
  const auto analytic = g.analytic_volume_by_material();
  for (int m = 1; m <= 5; ++m)
    r.analytic_volume_per_material[m] = analytic[m];
  for (const auto& [m, v] : r.volume_per_material)
    r.volume += v;
  r.analytic_volume = g.analytic_volume();
  r.mass = g.density * r.volume;
  r.analytic_mass = g.density * r.analytic_volume;

  r.runout_source = runout.description();
  r.effective_radius_mm = g.effective_radius * 1e3;
  std::vector<double> phi, applied, input;
  for (std::size_t i = 0; i < mesh.inboard_face_nodes.size(); ++i) {
    const double a = mesh.face_angle_deg[i], rad = mesh.face_radius_mm[i];
    const double e_in = std::abs(mesh.inboard_runout_um(i) - runout.inner_um(a, rad));
    const double e_out = std::abs(mesh.outboard_runout_um(i) - runout.outer_um(a, rad));
    r.max_face_error_um = std::max({r.max_face_error_um, e_in, e_out});
    if (std::abs(rad - r.effective_radius_mm) < 1e-9) {
      // DTV = thickness change minus its circumferential mean; both use the input's mean so
      // that the difference is the thickness error itself.
      const double mean = runout.mean_thickness_um(rad);
      phi.push_back(a);
      applied.push_back(mesh.inboard_runout_um(i) + mesh.outboard_runout_um(i) - mean);
      input.push_back(runout.dtv_um(a, rad));
    }
  }
  r.n_angles_at_re = phi.size();
  if (!phi.empty()) {
    const auto [amin, amax] = std::minmax_element(applied.begin(), applied.end());
    const auto [imin, imax] = std::minmax_element(input.begin(), input.end());
    r.dtv_pp_applied_um = *amax - *amin;
    r.dtv_pp_input_um = *imax - *imin;
    for (std::size_t i = 0; i < phi.size(); ++i)
      r.max_dtv_error_um = std::max(r.max_dtv_error_um, std::abs(applied[i] - input[i]));
    // Fourier coefficients of the piecewise-linear interpolant of the node values (trapezoid
    // rule on the non-uniform node angles: exact to O(dphi^2) for smooth input).
    for (int n = 1; n <= 3; ++n) {
      std::complex<double> s = 0;
      for (std::size_t i = 0; i < phi.size(); ++i) {
        const std::size_t j = (i + 1) % phi.size();
        const double p0 = phi[i], p1 = j == 0 ? phi[0] + 360.0 : phi[j];
        const double dp = (p1 - p0) * M_PI / 180.0;
        auto f = [&](double p, double v) {
          return v * std::exp(std::complex<double>(0, -n * p * M_PI / 180.0));
        };
        s += 0.5 * (f(p0, applied[i]) + f(p1, applied[j])) * dp;
      }
      r.dtv_order_amplitude_um[n] = std::abs(s) / M_PI;
    }
  }
  return r;
}

void MeshReport::write_markdown(const std::filesystem::path& file) const {
  common::write_file_atomically(file, [&](std::ostream& out) {
    out << std::setprecision(6);
    out << "# Mesh report\n\n";
    out << "- nodes: " << n_nodes << ", hexahedra: " << n_cells
        << ", boundary faces: " << n_boundary_faces << " (all cells 8-node hexahedra)\n";
    out << "- scaled Jacobian (min over the 8 corners of each cell): min " << min_scaled_jacobian
        << ", max " << max_scaled_jacobian << "\n\n";
    out << "## Parts\n\n| id | part | cells | volume [cm^3] | analytic [cm^3] | rel. error | "
           "min scaled Jacobian |\n|---|---|---|---|---|---|---|\n";
    for (const auto& [m, n] : cells_per_material) {
      const double v = volume_per_material.at(m), va = analytic_volume_per_material.at(m);
      out << "| " << m << " | " << material_name(m) << " | " << n << " | " << v * 1e6 << " | "
          << va * 1e6 << " | " << (v - va) / va << " | " << min_quality_per_material.at(m)
          << " |\n";
    }
    out << "| | **total** | " << n_cells << " | " << volume * 1e6 << " | " << analytic_volume * 1e6
        << " | " << (volume - analytic_volume) / analytic_volume << " | " << min_scaled_jacobian
        << " |\n\n";
    out << "Mass: " << mass << " kg (analytic " << analytic_mass
        << " kg). The analytic volume is that of the parametric solid with flat faces; the mesh "
           "differs by the chord error of its straight-edged cells and by the run-out.\n\n";
    out << "## Boundaries\n\n| id | surface | faces |\n|---|---|---|\n";
    for (const auto& [b, n] : faces_per_boundary)
      out << "| " << b << " | " << boundary_name(b) << " | " << n << " |\n";
    out << "\n## Face run-out and DTV\n\n";
    out << "- source: " << runout_source << "\n";
    out << "- max |applied - input| face run-out over all friction-face nodes: "
        << max_face_error_um << " um\n";
    out << "- at R_e = " << effective_radius_mm << " mm (" << n_angles_at_re
        << " node angles): DTV peak-to-peak applied " << dtv_pp_applied_um << " um, input "
        << dtv_pp_input_um << " um; max |applied - input| " << max_dtv_error_um << " um\n";
    out << "- DTV harmonics at R_e (amplitude, um): 1st " << dtv_order_amplitude_um[1] << ", 2nd "
        << dtv_order_amplitude_um[2] << ", 3rd " << dtv_order_amplitude_um[3] << "\n";
  });
}

void MeshReport::write_json(const std::filesystem::path& file) const {
  nlohmann::json j;
  j["n_nodes"] = n_nodes;
  j["n_cells"] = n_cells;
  j["n_boundary_faces"] = n_boundary_faces;
  for (const auto& [m, n] : cells_per_material) {
    auto& p = j["parts"][material_name(m)];
    p["material_id"] = m;
    p["cells"] = n;
    p["volume_m3"] = volume_per_material.at(m);
    p["analytic_volume_m3"] = analytic_volume_per_material.at(m);
    p["min_scaled_jacobian"] = min_quality_per_material.at(m);
  }
  for (const auto& [b, n] : faces_per_boundary) {
    j["boundaries"][boundary_name(b)]["boundary_id"] = b;
    j["boundaries"][boundary_name(b)]["faces"] = n;
  }
  j["volume_m3"] = volume;
  j["analytic_volume_m3"] = analytic_volume;
  j["mass_kg"] = mass;
  j["analytic_mass_kg"] = analytic_mass;
  j["min_scaled_jacobian"] = min_scaled_jacobian;
  j["max_scaled_jacobian"] = max_scaled_jacobian;
  j["runout_source"] = runout_source;
  j["max_face_error_um"] = max_face_error_um;
  j["effective_radius_mm"] = effective_radius_mm;
  j["n_angles_at_effective_radius"] = n_angles_at_re;
  j["dtv_pp_input_um"] = dtv_pp_input_um;
  j["dtv_pp_applied_um"] = dtv_pp_applied_um;
  j["max_dtv_error_um"] = max_dtv_error_um;
  j["dtv_order_amplitude_um"] = {{"1", dtv_order_amplitude_um[1]},
                                 {"2", dtv_order_amplitude_um[2]},
                                 {"3", dtv_order_amplitude_um[3]}};
  common::write_file_atomically(file, [&](std::ostream& out) {
    out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
}

} // namespace mesher
