// The thermal stage's ParaView series as a ParaView user meets it (issue 14, item 3): on the
// mesher's ventilated disc, the volume series carries the cell field material_id and the faces
// series the cell field boundary_id, so a Threshold keeps exactly the mesh's cells of a part and
// faces of a boundary; the faces series carries the thickness change on the friction faces,
// equal to the dtvT.csv row; and pipeline/scripts/render_views.py renders it offscreen with
// VTK's own python.
#include "thermal_test_support.h"

#include "common/thermal_dtv_table.h"

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace {

fs::path test_tmp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::path(BRAKE_TEST_TMP) / "paraview_output" / (info ? info->name() : "shared");
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The coarse ventilated disc (5 parts, 7 boundaries) with a 2nd-order DTV0, and a 0.2 s stop on
// it: 10 steps, series at 0, 0.1 and 0.2 s. The DTV radius is a node ring of the mesh (R_e) and
// the 72 table angles are the mesh's node angles, so dtvT.csv samples the faces at their nodes.
struct Outputs {
  fs::path mesh, thermal;
};
Outputs mesh_and_thermal(const fs::path& dir) {
  Outputs r{dir / "mesh", dir / "thermal"};
  fs::create_directories(dir);
  const std::string exe = BRAKE_JUDDER_EXE;
  EXPECT_EQ(shell(exe + " mesh '" + BRAKE_SOURCE_DIR + "/meshes/paper-disc-coarse.prm' --quiet" +
                  " --set 'Face run-out/DTV harmonics=2:40:0' --output '" + r.mesh.string() +
                  "' > '" + (dir / "mesh.log").string() + "' 2>&1"),
            0)
      << slurp(dir / "mesh.log");
  const auto t = fe_thermal_test::run_thermal(
      "--mesh " + (r.mesh / "disc.msh").string() + " --output " + r.thermal.string() +
          " --quiet --set \"Time stepping/End time=0.2\" --set \"Time stepping/Time step=0.02\""
          " --set \"Time stepping/Output interval=0.02\" --set \"Stop/Stop duration=0.4\""
          " --set \"Coupling/Pressure grid angles=72\" --set \"Output/Angles=72\""
          " --set \"Output/Map times=\"",
      dir / "thermal.log");
  EXPECT_EQ(t.status, 0) << t.output;
  return r;
}

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const fs::path& file) {
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

// Cells per value of an integer cell field (what ParaView's Threshold on it keeps).
std::map<int, std::size_t> cells_per_value(vtkUnstructuredGrid* grid, const char* field) {
  std::map<int, std::size_t> n;
  vtkDataArray* a = grid->GetCellData()->GetArray(field);
  if (a == nullptr)
    return n;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    ++n[int(a->GetTuple1(c))];
  return n;
}

// (time, file) of every dataset of a .pvd record.
std::vector<std::pair<double, std::string>> pvd_series(const fs::path& pvd) {
  const std::string text = slurp(pvd);
  const std::regex ds(R"(timestep=\"([0-9.eE+-]+)\"[^>]*file=\"([^\"]+)\")");
  std::vector<std::pair<double, std::string>> steps;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ds); it != std::sregex_iterator();
       ++it)
    steps.emplace_back(std::stod((*it)[1]), (*it)[2]);
  return steps;
}

} // namespace

TEST(ThermalParaView, ThresholdOnMaterialAndBoundaryIdSelectsEachPartsCellsAndEachBoundarysFaces) {
  fs::remove_all(test_tmp());
  const Outputs run = mesh_and_thermal(test_tmp());
  ASSERT_FALSE(::testing::Test::HasFailure());

  // The mesh as the FE stage reads it.
  dealii::Triangulation<3> tria;
  dealii::GridIn<3> grid_in;
  grid_in.attach_triangulation(tria);
  std::ifstream msh(run.mesh / "disc.msh");
  grid_in.read_msh(msh);
  std::map<int, std::size_t> per_material, per_boundary;
  std::size_t n_boundary_faces = 0;
  for (const auto& cell : tria.active_cell_iterators()) {
    ++per_material[cell->material_id()];
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary()) {
        ++per_boundary[cell->face(f)->boundary_id()];
        ++n_boundary_faces;
      }
  }
  ASSERT_EQ(per_material.size(), 5u);
  ASSERT_EQ(per_boundary.size(), 7u);

  // Both series list the same times; the last output is at the end time.
  const auto volume = pvd_series(run.thermal / "thermal.pvd");
  const auto faces = pvd_series(run.thermal / "thermal_faces.pvd");
  ASSERT_EQ(volume.size(), 3u); // 0, 0.1, 0.2 s at the default 0.1 s interval
  ASSERT_EQ(faces.size(), volume.size());
  for (std::size_t i = 0; i < volume.size(); ++i) {
    EXPECT_DOUBLE_EQ(faces[i].first, volume[i].first);
    EXPECT_TRUE(fs::exists(run.thermal / faces[i].second)) << faces[i].second;
  }
  EXPECT_NEAR(volume.back().first, 0.2, 1e-12);

  const auto cells = read_vtu(run.thermal / "solution-00010.0000.vtu");
  ASSERT_EQ(std::size_t(cells->GetNumberOfCells()), tria.n_active_cells());
  EXPECT_EQ(std::size_t(cells->GetNumberOfPoints()), tria.n_used_vertices()); // shared points
  EXPECT_EQ(cells_per_value(cells, "material_id"), per_material);
  for (const char* field : {"temperature_C", "displacement_m"})
    EXPECT_NE(cells->GetPointData()->GetArray(field), nullptr) << field;
  EXPECT_NE(cells->GetCellData()->GetArray("von_mises_Pa"), nullptr);

  const auto boundary = read_vtu(run.thermal / "faces-00010.0000.vtu");
  ASSERT_EQ(std::size_t(boundary->GetNumberOfCells()), n_boundary_faces);
  EXPECT_EQ(cells_per_value(boundary, "boundary_id"), per_boundary);
  for (const char* field : {"temperature_C", "displacement_m", "thickness_change_um",
                            "contact_pressure_Pa", "heat_flux_W_m2"})
    EXPECT_NE(boundary->GetPointData()->GetArray(field), nullptr) << field;
}

TEST(ThermalParaView, ThicknessChangeOnTheFrictionFacesEqualsTheDtvTRowAtItsNodes) {
  fs::remove_all(test_tmp());
  const Outputs run = mesh_and_thermal(test_tmp());
  ASSERT_FALSE(::testing::Test::HasFailure());
  const common::ThermalDtvTable table = common::ThermalDtvTable::read(run.thermal / "dtvT.csv");
  const std::vector<double>& angles = table.angles_deg();
  const std::vector<double> last = table.values_um().back();
  const double r_table = table.radius_mm() * 1e-3;

  const auto faces = read_vtu(run.thermal / "faces-00010.0000.vtu");
  vtkDataArray* id = faces->GetCellData()->GetArray("boundary_id");
  vtkDataArray* h = faces->GetPointData()->GetArray("thickness_change_um");
  ASSERT_NE(id, nullptr);
  ASSERT_NE(h, nullptr);
  double range[2];
  h->GetRange(range);
  // The points of the friction faces (shared with the neighbouring faces at their edges).
  std::set<vtkIdType> friction_points;
  auto ids = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < faces->GetNumberOfCells(); ++c)
    if (const int b = int(id->GetTuple1(c)); b == 10 || b == 11) {
      faces->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        friction_points.insert(ids->GetId(k));
    }
  std::size_t n_compared = 0, n_other = 0;
  double largest_difference = 0, largest_off_face = 0;
  for (vtkIdType p = 0; p < faces->GetNumberOfPoints(); ++p) {
    if (!friction_points.count(p)) {
      largest_off_face = std::max(largest_off_face, std::abs(h->GetTuple1(p)));
      ++n_other;
      continue;
    }
    double x[3];
    faces->GetPoint(p, x);
    if (std::abs(std::hypot(x[0], x[1]) - r_table) > 1e-6) // float32 points: ~1e-8 m
      continue;
    double phi = std::atan2(x[1], x[0]) * 180 / M_PI;
    phi += phi < 0 ? 360 : 0;
    for (std::size_t j = 0; j < angles.size(); ++j)
      if (std::abs(angles[j] - phi) < 1e-4) {
        largest_difference = std::max(largest_difference, std::abs(h->GetTuple1(p) - last[j]));
        ++n_compared;
      }
  }
  // The R_e ring's nodes at table angles on both faces: the coarse disc has a node at each of
  // the 36 vanes' edges (3 deg vane, 7 deg channel), so those at 10k deg are table angles
  // (5 deg spacing) and those at 10k + 3 deg are not.
  EXPECT_EQ(n_compared, 2u * 36u);
  EXPECT_GT(n_other, 0u);
  // dtvT.csv: the same displacement field, sampled at the same points by other code (the ring
  // samplers of the output rows); the VTU stores float32 (relative 6e-8).
  EXPECT_LT(largest_difference, 1e-6 * std::max(std::abs(range[0]), std::abs(range[1])) + 1e-9);
  EXPECT_GT(range[1], 0.0); // the disc thickens while braking
  EXPECT_EQ(largest_off_face, 0.0) << "thickness change off the friction faces";
}

// pipeline/scripts/render_views.py with /usr/bin/python3 (Debian's python3-vtk9, a dependency
// of libvtk9-dev), no DISPLAY (it starts Xvfb itself): two PNGs of the requested size that show
// something (many colours, no colour covering nearly the whole image).
TEST(ThermalParaView, RenderViewsDrawsTemperatureAndThicknessChangeOffscreenWithoutAnXServer) {
  if (shell("/usr/bin/python3 -c 'import vtkmodules.vtkRenderingOpenGL2' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 cannot import vtkmodules (python3-vtk9; "
                    "scripts/install-deps.sh installs it): rendering not checked";
  if (shell("/usr/bin/python3 -c 'import matplotlib.image' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no matplotlib to read the PNGs back";
  fs::remove_all(test_tmp());
  const Outputs run = mesh_and_thermal(test_tmp());
  ASSERT_FALSE(::testing::Test::HasFailure());
  const fs::path png = test_tmp() / "png";
  const fs::path log = test_tmp() / "render.log";
  const int status =
      shell("env -u DISPLAY /usr/bin/python3 '" + std::string(BRAKE_SOURCE_DIR) +
            "/pipeline/scripts/render_views.py' '" + run.thermal.string() +
            "' 0.2 --size 480x360 --output '" + png.string() + "' > '" + log.string() + "' 2>&1");
  ASSERT_EQ(status, 0) << slurp(log);
  const std::string text = slurp(log);
  EXPECT_NE(text.find("t = 0.2 s: temperature"), std::string::npos) << text;
  EXPECT_NE(text.find("t = 0.2 s: thickness change"), std::string::npos) << text;
  for (const char* name : {"paraview_temperature_0.2s.png", "paraview_thickness_0.2s.png"}) {
    const fs::path file = png / name;
    ASSERT_TRUE(fs::exists(file)) << name << "\n" << text;
    // width height n_colours largest_share_of_one_colour
    const fs::path stats = test_tmp() / (std::string(name) + ".txt");
    ASSERT_EQ(shell("/usr/bin/python3 -c \"import sys, numpy as np, matplotlib.image as im; "
                    "a = (im.imread(sys.argv[1])[:, :, :3] * 255).astype(int); "
                    "c = a[:, :, 0] * 65536 + a[:, :, 1] * 256 + a[:, :, 2]; "
                    "_, n = np.unique(c, return_counts=True); "
                    "print(a.shape[1], a.shape[0], len(n), n.max() / c.size)\" '" +
                    file.string() + "' > '" + stats.string() + "' 2>&1"),
              0)
        << slurp(stats);
    std::istringstream in(slurp(stats));
    int width = 0, height = 0, n_colours = 0;
    double dominant = 1;
    in >> width >> height >> n_colours >> dominant;
    EXPECT_EQ(width, 480) << name;
    EXPECT_EQ(height, 360) << name;
    EXPECT_GT(n_colours, 50) << name; // a colour map, text, shading: not a blank image
    EXPECT_LT(dominant, 0.9) << name; // the background covers less than 90 %
  }
}

// Output/ParaView fields and interval (issue 12, item 6: output that scales): the selected fields
// are the only arrays of the series (material_id always), no faces series without
// boundary_faces, the outputs at the multiples of the interval plus the end, none at interval 0.
TEST(ThermalParaView, FieldsAndIntervalSelectWhatIsWrittenAndZeroWritesNoSeries) {
  fs::remove_all(test_tmp());
  const fs::path mesh = fe_thermal_test::write_disc_mesh(test_tmp() / "disc.msh");
  const std::string run = " --quiet --set \"Time stepping/End time=0.26\""
                          " --set \"Time stepping/Time step=0.02\""
                          " --set \"Time stepping/Output interval=0.02\""
                          " --set \"Stop/Stop duration=0.4\""
                          " --set \"Coupling/Pressure grid angles=36\" --set \"Output/Angles=36\""
                          " --set \"Output/Map times=\"";
  const auto series_files = [](const fs::path& dir) {
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".vtu" || ext == ".pvtu" || ext == ".pvd")
        files.insert(e.path().filename().string());
    }
    return files;
  };
  const auto arrays = [](vtkFieldData* data) {
    std::set<std::string> names;
    for (int i = 0; i < data->GetNumberOfArrays(); ++i)
      names.insert(data->GetArrayName(i));
    return names;
  };

  // Temperature and von Mises only, every 0.1 s: outputs at 0, 0.1, 0.2 and the end 0.26 s.
  const fs::path some = test_tmp() / "some";
  auto r =
      fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --output " + some.string() + run +
                                       " --set \"Output/ParaView fields=temperature, von_mises\""
                                       " --set \"Output/ParaView interval=0.1\"",
                                   test_tmp() / "some.log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(series_files(some),
            (std::set<std::string>{"thermal.pvd", "solution-00000.0000.vtu", "solution-00000.pvtu",
                                   "solution-00005.0000.vtu", "solution-00005.pvtu",
                                   "solution-00010.0000.vtu", "solution-00010.pvtu",
                                   "solution-00013.0000.vtu", "solution-00013.pvtu"}));
  const auto times = pvd_series(some / "thermal.pvd");
  ASSERT_EQ(times.size(), 4u);
  EXPECT_NEAR(times[1].first, 0.1, 1e-12);
  EXPECT_NEAR(times[3].first, 0.26, 1e-12);
  const auto grid = read_vtu(some / "solution-00013.0000.vtu");
  EXPECT_EQ(arrays(grid->GetPointData()), (std::set<std::string>{"temperature_C"}));
  EXPECT_EQ(arrays(grid->GetCellData()), (std::set<std::string>{"material_id", "von_mises_Pa"}));

  // Every field (the default list): all arrays, and the faces series.
  const fs::path all = test_tmp() / "all";
  r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --output " + all.string() + run +
                                       " --set \"Output/ParaView interval=0.2\"",
                                   test_tmp() / "all.log");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto full = read_vtu(all / "solution-00013.0000.vtu");
  EXPECT_EQ(arrays(full->GetPointData()),
            (std::set<std::string>{"temperature_C", "displacement_m", "contact_pressure_Pa",
                                   "heat_flux_W_m2"}));
  EXPECT_EQ(arrays(full->GetCellData()),
            (std::set<std::string>{"material_id", "von_mises_Pa", "mpi_rank"}));
  EXPECT_EQ(pvd_series(all / "thermal_faces.pvd").size(), 3u); // 0, 0.2, 0.26 s
  EXPECT_TRUE(fs::exists(all / "faces-00013.0000.vtu"));

  // Interval 0: no series at all, the tables as usual.
  const fs::path none = test_tmp() / "none";
  r = fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --output " + none.string() + run +
                                       " --set \"Output/ParaView interval=0\"",
                                   test_tmp() / "none.log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(series_files(none).empty());
  EXPECT_TRUE(fs::exists(none / "dtvT.csv"));
}
