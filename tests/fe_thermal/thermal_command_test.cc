// The `brake-judder thermal` command line: a short run writes every output; bad input is a
// clear error with a non-zero exit that names the culprit and leaves earlier outputs intact;
// `mpiexec -np 2` gives the serial DTV_T.
#include "../support/python_csv_check.h"
#include "thermal_test_support.h"

#include "common/csv_table.h"
#include "common/thermal_dtv_table.h"

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_out.h>
#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <vtkCell.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <unistd.h> // environ

namespace fs = std::filesystem;

namespace {

// One scratch folder per test: CTest runs the tests of this file concurrently (ctest -j).
fs::path test_tmp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::path(BRAKE_TEST_TMP) / "thermal_command" / (info ? info->name() : "shared");
}

fs::path write_disc_mesh(const std::string& name, bool without_mounting_face = false) {
  return fe_thermal_test::write_disc_mesh(test_tmp() / name, without_mounting_face);
}

using fe_thermal_test::Result;
Result run(const std::string& arguments, const std::string& prefix = "") {
  return fe_thermal_test::run_thermal(arguments, test_tmp() / "log.txt", prefix);
}

const std::string short_run = " --quiet --set \"Time stepping/End time=0.2\""
                              " --set \"Time stepping/Time step=0.02\""
                              " --set \"Time stepping/Output interval=0.02\""
                              " --set \"Stop/Stop duration=0.4\""
                              " --set \"Coupling/Pressure grid angles=36\""
                              " --set \"Output/Angles=36\""
                              " --set \"Output/ParaView interval=0.1\"";

} // namespace

TEST(ThermalCommand, ShortRunWritesEveryOutputWithUnitsAndAReadableDtvTable) {
  const fs::path mesh = write_disc_mesh("disc.msh");
  const fs::path out = test_tmp() / "run";
  const Result r = run("--mesh " + mesh.string() + " --output " + out.string() + short_run);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"dtvT.csv", "face_displacement.csv", "sensors.csv", "energy.csv",
                        "thermal.pvd", "solution-00000.pvtu", "solution-00010.0000.vtu",
                        "summary.json", "parameters.prm", "parameters.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const common::ThermalDtvTable table = common::ThermalDtvTable::read(out / "dtvT.csv");
  EXPECT_EQ(table.n_times(), 11u); // t = 0 and every 0.02 s to 0.2 s
  EXPECT_EQ(table.n_angles(), 37u);
  EXPECT_NEAR(table.radius_mm(), 95.7, 1e-9);
  EXPECT_GT(table.mean_um(0.2), table.mean_um(0.1)); // the disc thickens while braking
  // The header is the first line; the sensor positions are in the sidecar.
  std::ifstream sensors(out / "sensors.csv");
  std::string line;
  std::getline(sensors, line);
  EXPECT_EQ(line.rfind("time_s,angle_deg,temp_inner_C", 0), 0u) << line;
  EXPECT_NE(line.find("disp_outer_2_um"), std::string::npos) << line;
  const auto sensors_meta = common::read_csv(out / "sensors.csv").meta;
  EXPECT_EQ(sensors_meta["properties"]["sensor_positions"]["temp_inner_C"]["radius_mm"], 95.7);
  // Every table loads with pandas and numpy as it is.
  const auto csv =
      test_support::python_csv_check(out, "dtvT.csv face_displacement.csv sensors.csv energy.csv");
  if (csv.available) {
    EXPECT_EQ(csv.status, 0) << csv.log;
  }
}

TEST(ThermalCommand, MissingMeshIsAnErrorNamingTheFile) {
  const Result r = run("--mesh " + (test_tmp() / "no_such.msh").string() + " --output " +
                       (test_tmp() / "bad").string() + short_run);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("no_such.msh"), std::string::npos) << r.output;
}

TEST(ThermalCommand, UnreadableMeshIsAnErrorNamingTheFile) {
  fs::create_directories(test_tmp());
  std::ofstream(test_tmp() / "garbage.msh") << "this is not a mesh\n";
  const Result r = run("--mesh " + (test_tmp() / "garbage.msh").string() + " --output " +
                       (test_tmp() / "bad").string() + short_run);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("garbage.msh"), std::string::npos) << r.output;
}

TEST(ThermalCommand, MeshWithoutTheMountingFaceIdIsAnErrorNamingTheId) {
  const fs::path mesh = write_disc_mesh("no_mount.msh", true);
  const Result r =
      run("--mesh " + mesh.string() + " --output " + (test_tmp() / "bad").string() + short_run);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("16"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mounting_face"), std::string::npos) << r.output;
}

TEST(ThermalCommand, NonPositiveTimeStepIsAnErrorNamingTheParameter) {
  const fs::path mesh = write_disc_mesh("disc.msh");
  const Result r = run("--mesh " + mesh.string() + " --output " + (test_tmp() / "bad").string() +
                       short_run + " --set \"Time stepping/Time step=0\"");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("Time step"), std::string::npos) << r.output;
}

TEST(ThermalCommand, NonPhysicalConductivityIsAnErrorNamingTheParameter) {
  const fs::path mesh = write_disc_mesh("disc.msh");
  const Result r = run("--mesh " + mesh.string() + " --output " + (test_tmp() / "bad").string() +
                       short_run + " --set \"Materials/Disc/Thermal conductivity=-52\"");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("Thermal conductivity"), std::string::npos) << r.output;
}

TEST(ThermalCommand, HistoryNotCoveringTheStopIsAnErrorAndEarlierOutputsStayIntact) {
  const fs::path mesh = write_disc_mesh("disc.msh");
  const fs::path out = test_tmp() / "intact";
  ASSERT_EQ(run("--mesh " + mesh.string() + " --output " + out.string() + short_run).status, 0);
  std::ifstream before_in(out / "dtvT.csv");
  std::stringstream before;
  before << before_in.rdbuf();

  std::ofstream(test_tmp() / "short_history.csv") << "time_s,speed_rpm,pressure_bar,mu\n"
                                                     "0,1200,45,0.4\n0.1,1180,45,0.4\n";
  const Result r = run("--mesh " + mesh.string() + " --output " + out.string() + short_run +
                       " --history " + (test_tmp() / "short_history.csv").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("short_history.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0.2"), std::string::npos) << r.output; // the time it needed
  std::ifstream after_in(out / "dtvT.csv");
  std::stringstream after;
  after << after_in.rdbuf();
  EXPECT_EQ(before.str(), after.str());
}

#ifdef BRAKE_MPIEXEC
TEST(ThermalCommand, TwoMpiRanksGiveTheSerialDtvTWithinOneInAMillion) {
  // An MPI singleton (this process when mpi_environment_test.cc initialised MPI) cannot launch
  // a child mpiexec job; CTest runs this test a second time, as fe_thermal_mpi_vs_serial, with
  // BRAKE_TEST_NO_MPI set (tests/fe_thermal/CMakeLists.txt).
  int mpi_initialized = 0;
  MPI_Initialized(&mpi_initialized);
  if (mpi_initialized)
    GTEST_SKIP() << "runs as the CTest test fe_thermal_mpi_vs_serial (needs a process without MPI)";
  // CTest sets these (tests/CMakeLists.txt); set them too when the test runs stand-alone as root.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  const fs::path mesh = write_disc_mesh("disc.msh");
  const std::string coupled = short_run + " --set \"Coupling/Mode=thermo-mechanical\"" +
                              " --set \"Mechanics/Tolerance=1e-12\"";
  ASSERT_EQ(
      run("--mesh " + mesh.string() + " --output " + (test_tmp() / "serial").string() + coupled)
          .status,
      0);
  const Result r =
      run("--mesh " + mesh.string() + " --output " + (test_tmp() / "mpi2").string() + coupled,
          std::string(BRAKE_MPIEXEC) + " -np 2 --oversubscribe ");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto a = common::ThermalDtvTable::read(test_tmp() / "serial" / "dtvT.csv");
  const auto b = common::ThermalDtvTable::read(test_tmp() / "mpi2" / "dtvT.csv");
  ASSERT_EQ(a.n_times(), b.n_times());
  double scale = 0;
  for (const auto& row : a.values_um())
    for (const double v : row)
      scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 0.0);
  for (std::size_t i = 0; i < a.n_times(); ++i)
    for (std::size_t j = 0; j < a.n_angles(); ++j)
      EXPECT_NEAR(a.values_um()[i][j], b.values_um()[i][j], 1e-6 * scale) << i << ", " << j;
  // The ParaView series in parallel: per output one .vtu piece per rank (no rank writes another's
  // piece), one .pvtu naming both pieces, and one thermal.pvd naming every .pvtu; read through
  // the .pvtu the pieces are the whole mesh (the serial file's cells, each once) with the serial
  // temperatures (float32).
  for (const char* stem : {"solution", "faces"}) {
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(test_tmp() / "mpi2"))
      if (e.path().filename().string().rfind(std::string(stem) + "-", 0) == 0)
        files.insert(e.path().filename().string());
    std::set<std::string> expected;
    for (const char* step : {"00000", "00005", "00010"})
      for (const char* suffix : {".0000.vtu", ".0001.vtu", ".pvtu"})
        expected.insert(std::string(stem) + "-" + step + suffix);
    EXPECT_EQ(files, expected) << stem;
  }
  const auto pvd = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const std::regex ds(R"(file=\"([^\"]+)\")");
    std::vector<std::string> files;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), ds); it != std::sregex_iterator();
         ++it)
      files.push_back((*it)[1]);
    return files;
  };
  EXPECT_EQ(pvd(test_tmp() / "mpi2" / "thermal.pvd"),
            (std::vector<std::string>{"solution-00000.pvtu", "solution-00005.pvtu",
                                      "solution-00010.pvtu"}));
  EXPECT_EQ(pvd(test_tmp() / "mpi2" / "thermal_faces.pvd"),
            (std::vector<std::string>{"faces-00000.pvtu", "faces-00005.pvtu", "faces-00010.pvtu"}));
  for (const char* stem : {"solution-00010", "faces-00010"}) {
    auto parallel = vtkSmartPointer<vtkXMLPUnstructuredGridReader>::New();
    parallel->SetFileName((test_tmp() / "mpi2" / (std::string(stem) + ".pvtu")).c_str());
    parallel->Update();
    auto serial = vtkSmartPointer<vtkXMLPUnstructuredGridReader>::New();
    serial->SetFileName((test_tmp() / "serial" / (std::string(stem) + ".pvtu")).c_str());
    serial->Update();
    vtkUnstructuredGrid* p = parallel->GetOutput();
    vtkUnstructuredGrid* q = serial->GetOutput();
    ASSERT_GT(q->GetNumberOfCells(), 0) << stem;
    EXPECT_EQ(parallel->GetNumberOfPieces(), 2) << stem;
    EXPECT_EQ(p->GetNumberOfCells(), q->GetNumberOfCells()) << stem;
    // Each serial cell once in the pieces: compare the sorted cell centres.
    const auto centres = [](vtkUnstructuredGrid* g) {
      std::vector<std::array<long, 3>> c;
      for (vtkIdType i = 0; i < g->GetNumberOfCells(); ++i) {
        double b[6];
        g->GetCell(i)->GetBounds(b);
        c.push_back({{std::lround((b[0] + b[1]) * 5e5), std::lround((b[2] + b[3]) * 5e5),
                      std::lround((b[4] + b[5]) * 5e5)}}); // 1 um
      }
      std::sort(c.begin(), c.end());
      return c;
    };
    EXPECT_EQ(centres(p), centres(q)) << stem;
    double rp[2], rq[2];
    p->GetPointData()->GetArray("temperature_C")->GetRange(rp);
    q->GetPointData()->GetArray("temperature_C")->GetRange(rq);
    EXPECT_NEAR(rp[0], rq[0], 1e-4 * rq[1]) << stem;
    EXPECT_NEAR(rp[1], rq[1], 1e-4 * rq[1]) << stem;
    EXPECT_GT(rq[1], rq[0] + 1.0) << stem; // the stop heated the faces
  }
}
#endif
