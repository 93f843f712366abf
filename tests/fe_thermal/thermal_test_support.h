#pragma once
// Shared by the command-line tests of the FE stage: a small annular test disc written as a Gmsh
// file, and running `brake-judder thermal` as a child process.
#include "fe_thermal/annular_disc.h"

#include <deal.II/grid/grid_out.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace fe_thermal_test {

/// A 60-128 mm annular disc, 4 x 36 x 2 cells, 30 um 2nd-order DTV0, material and boundary ids
/// as physical tags (GridOut's MSH writer). without_mounting_face: id 16 relabelled 13; transform
/// (if set) moves every vertex before the file is written.
inline std::filesystem::path
write_disc_mesh(const std::filesystem::path& file,
                bool without_mounting_face = false,
                const std::function<dealii::Point<3>(const dealii::Point<3>&)>& transform = {}) {
  std::filesystem::create_directories(file.parent_path());
  dealii::Triangulation<3> tria;
  fe_thermal::AnnularDiscGeometry g;
  g.inner_radius_m = 0.060;
  g.n_radial = 4;
  g.n_circumferential = 36;
  g.n_axial = 2;
  g.inner_runout = [](double, double phi) { return 15e-6 * std::cos(2 * phi); };
  g.outer_runout = [](double, double phi) { return 15e-6 * std::cos(2 * phi); };
  fe_thermal::make_annular_disc(tria, g);
  if (without_mounting_face)
    for (const auto& cell : tria.active_cell_iterators())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == 16)
          cell->face(f)->set_boundary_id(13);
  if (transform)
    dealii::GridTools::transform(transform, tria);
  std::ofstream out(file);
  dealii::GridOut grid_out;
  grid_out.set_flags(dealii::GridOutFlags::Msh(true));
  grid_out.write_msh(tria, out);
  return file;
}

/// The coupled-stop test disc (disc_stop_test.cc, pad_expansion_stop_test.cc): 60-128 mm,
/// 22 mm thick, 6 x 72 x 4 cells, a 2nd-order DTV0 of dtv0_pp_um peak-to-peak (each face
/// carries half of it; none for 0).
inline fe_thermal::AnnularDiscGeometry coarse_stop_disc(double dtv0_pp_um) {
  fe_thermal::AnnularDiscGeometry g;
  g.inner_radius_m = 0.060;
  g.outer_radius_m = 0.128;
  g.thickness_m = 0.022;
  g.n_radial = 6;
  g.n_circumferential = 72;
  g.n_axial = 4;
  if (dtv0_pp_um > 0) {
    const double a = 0.25 * dtv0_pp_um * 1e-6;
    g.inner_runout = [a](double, double phi) { return a * std::cos(2 * phi); };
    g.outer_runout = [a](double, double phi) { return a * std::cos(2 * phi); };
  }
  return g;
}

struct Result {
  int status;
  std::string output;
};

/// Runs `[prefix] brake-judder thermal <arguments>`, output captured in log.
inline Result run_thermal(const std::string& arguments,
                          const std::filesystem::path& log,
                          const std::string& prefix = "") {
  std::filesystem::create_directories(log.parent_path());
  const std::string cmd = prefix + std::string(BRAKE_JUDDER_EXE) + " thermal " + arguments + " > " +
                          log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

} // namespace fe_thermal_test
