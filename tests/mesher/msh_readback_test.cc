// The MSH 4.1 file reads back into deal.II, through both of its readers, with the mesher's
// material and boundary ids, and opens in Gmsh with its physical groups.
#include "common/face_runout.h"
#include "common/mesh_ids.h"
#include "mesher/disc_mesh_builder.h"
#include "mesher/mesh_writers.h"
#include "test_helpers.h"

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <gmsh.h>

#include <fstream>
#include <map>
#include <sstream>

using common::FaceRunout;

namespace {

struct Counts {
  std::size_t n_cells = 0;
  std::map<int, std::size_t> per_material, per_boundary;
  double volume = 0;
};

Counts count(const dealii::Triangulation<3>& tria) {
  Counts c;
  c.n_cells = tria.n_active_cells();
  for (const auto& cell : tria.active_cell_iterators()) {
    ++c.per_material[cell->material_id()];
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        ++c.per_boundary[cell->face(f)->boundary_id()];
  }
  c.volume = dealii::GridTools::volume(tria);
  return c;
}

Counts count(const mesher::DiscMesh& m) {
  Counts c;
  c.n_cells = m.n_cells();
  for (std::size_t k = 0; k < m.n_cells(); ++k) {
    ++c.per_material[m.material[k]];
    c.volume += m.cell_volume(k);
  }
  for (const auto& q : m.boundary)
    ++c.per_boundary[q.id];
  return c;
}

void expect_same(const Counts& a, const Counts& b) {
  EXPECT_EQ(a.n_cells, b.n_cells);
  EXPECT_EQ(a.per_material, b.per_material);
  EXPECT_EQ(a.per_boundary, b.per_boundary);
  EXPECT_NEAR(a.volume / b.volume, 1.0, 1e-10);
}

} // namespace

TEST(MshReadback, DealIIsOwnReaderGetsEveryMaterialAndBoundaryId) {
  for (auto side : {mesher::HatSide::outboard, mesher::HatSide::inboard}) {
    mesher::DiscGeometry g = mesher_test::coarse_geometry();
    g.hat_side = side;
    const auto m = mesher::build_disc_mesh(
        g, FaceRunout::read_csv(std::string(BRAKE_SOURCE_DIR) + "/meshes/dtv0-example.csv"));
    const auto dir = mesher_test::tmp_dir("readback_stream");
    mesher::write_msh(m, dir / "disc.msh");
    ASSERT_EQ(mesher_test::read_text(dir / "disc.msh").rfind("$MeshFormat\n4.1 0", 0), 0u);

    dealii::Triangulation<3> tria;
    dealii::GridIn<3> in;
    in.attach_triangulation(tria);
    std::ifstream file(dir / "disc.msh");
    in.read_msh(file);
    const Counts got = count(tria), want = count(m);
    expect_same(got, want);
    EXPECT_EQ(got.per_boundary.count(0), 0u) << "a boundary face without id";
    EXPECT_EQ(got.per_material.size(), 5u);
    EXPECT_EQ(got.per_boundary.size(), 7u);
  }
}

#ifdef DEAL_II_GMSH_WITH_API
// Named groups whose names are not deal.II's "MaterialID: 3" syntax: the Gmsh-API reader falls
// back to the physical tag, the same ids as the stream reader.
TEST(MshReadback, DealIIsGmshApiReaderAgreesThroughThePhysicalTags) {
  const auto m = mesher::build_disc_mesh(
      mesher_test::coarse_geometry(),
      FaceRunout::from_dtv_harmonics(common::parse_harmonics("2:45:0", "dtv")));
  const auto dir = mesher_test::tmp_dir("readback_api");
  mesher::write_msh(m, dir / "disc.msh");
  dealii::Triangulation<3> tria;
  dealii::GridIn<3> in;
  in.attach_triangulation(tria);
  in.read_msh((dir / "disc.msh").string()); // opens and closes its own Gmsh session
  expect_same(count(tria), count(m));
  // ... after which the mesher can still write (it opens its own session each time).
  EXPECT_NO_THROW(mesher::write_msh(m, dir / "again.msh"));
}
#endif

TEST(MshReadback, GmshSeesNamedPhysicalGroupsForEveryPartAndSurface) {
  const auto m = mesher::build_disc_mesh(mesher_test::coarse_geometry(), FaceRunout());
  const auto dir = mesher_test::tmp_dir("readback_gmsh");
  mesher::write_msh(m, dir / "disc.msh");
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open((dir / "disc.msh").string());
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  std::map<std::pair<int, int>, std::string> names;
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    names[{dim, tag}] = name;
  }
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 3);
  std::vector<std::size_t> tags, nodes;
  gmsh::model::mesh::getElementsByType(5, tags, nodes);
  gmsh::finalize();
  EXPECT_EQ(types, std::vector<int>{5}); // only 8-node hexahedra in 3D
  EXPECT_EQ(tags.size(), m.n_cells());
  EXPECT_EQ(names.size(), mesh_ids::materials.size() + mesh_ids::boundaries.size());
  for (const auto& mat : mesh_ids::materials)
    EXPECT_EQ(names[std::make_pair(3, int(mat.id))], mat.name);
  for (const auto& b : mesh_ids::boundaries)
    EXPECT_EQ(names[std::make_pair(2, int(b.id))], b.name);
}

// The names are in the file itself ($PhysicalNames: dimension, tag, "name"), for any reader.
TEST(MshReadback, PhysicalNamesSectionNamesEveryPartAndSurfaceWithItsTag) {
  const auto m = mesher::build_disc_mesh(mesher_test::coarse_geometry(), FaceRunout());
  const auto dir = mesher_test::tmp_dir("readback_names");
  mesher::write_msh(m, dir / "disc.msh");
  const std::string text = mesher_test::read_text(dir / "disc.msh");
  const auto begin = text.find("$PhysicalNames\n"), end = text.find("$EndPhysicalNames");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  std::istringstream section(text.substr(begin + 15, end - begin - 15));
  std::size_t n = 0;
  section >> n;
  EXPECT_EQ(n, mesh_ids::materials.size() + mesh_ids::boundaries.size());
  std::map<std::pair<int, int>, std::string> names;
  int dim = 0, tag = 0;
  std::string name;
  while (section >> dim >> tag >> name)
    names[{dim, tag}] = name;
  EXPECT_EQ(names.size(), n);
  for (const auto& mat : mesh_ids::materials)
    EXPECT_EQ(names[std::make_pair(3, int(mat.id))], '"' + std::string(mat.name) + '"');
  for (const auto& b : mesh_ids::boundaries)
    EXPECT_EQ(names[std::make_pair(2, int(b.id))], '"' + std::string(b.name) + '"');
}
