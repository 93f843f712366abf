// `brake-judder mesh` end to end: the shipped designs mesh, outputs are complete and
// self-describing, bad input fails with a message naming the culprit and writes nothing.
#include "test_helpers.h"

#include <nlohmann/json.hpp>

#include <cstdlib>

namespace fs = std::filesystem;

namespace {

const std::string src = BRAKE_SOURCE_DIR;

struct Run {
  int status;
  std::string out, err;
};

Run run_mesh(const std::string& args, const fs::path& dir) {
  const std::string cmd = std::string(BRAKE_JUDDER_EXE) + " mesh " + args + " > " +
                          (dir / "stdout.txt").string() + " 2> " + (dir / "stderr.txt").string();
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, mesher_test::read_text(dir / "stdout.txt"),
          mesher_test::read_text(dir / "stderr.txt")};
}

// Runs a command that must fail; checks the exit status, the message and that no output was
// written.
void expect_failure(const std::string& name,
                    const std::string& args,
                    std::initializer_list<std::string> fragments) {
  SCOPED_TRACE(name);
  const auto dir = mesher_test::tmp_dir("cmd_fail_" + name);
  const auto r = run_mesh(args + " --output " + (dir / "out").string(), dir);
  EXPECT_NE(r.status, 0);
  for (const auto& f : fragments)
    EXPECT_NE(r.err.find(f), std::string::npos) << "stderr '" << r.err << "' lacks '" << f << "'";
  EXPECT_FALSE(fs::exists(dir / "out" / "disc.msh"));
  EXPECT_FALSE(fs::exists(dir / "out" / "parameters.prm"));
}

} // namespace

TEST(MeshCommand, CoarsePaperDiscWithMeasuredRunoutWritesEveryOutput) {
  const auto dir = mesher_test::tmp_dir("cmd_coarse");
  const auto r = run_mesh(src + "/meshes/paper-disc-coarse.prm --dtv " + src +
                              "/meshes/dtv0-example.csv --output " + (dir / "out").string(),
                          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"disc.msh", "disc.vtu", "disc_boundary.vtu", "face_runout.csv",
                        "mesh_report.md", "mesh_report.json", "parameters.prm", "parameters.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const auto j = nlohmann::json::parse(mesher_test::read_text(dir / "out" / "mesh_report.json"));
  EXPECT_LT(j["max_face_error_um"].get<double>(), 0.01);
  EXPECT_LT(j["max_dtv_error_um"].get<double>(), 0.01);
  EXPECT_GT(j["min_scaled_jacobian"].get<double>(), 0.9);
  EXPECT_NEAR(j["volume_m3"].get<double>() / j["analytic_volume_m3"].get<double>(), 1.0, 0.005);
  EXPECT_LT(j["n_cells"].get<int>(), 3000); // coarse enough for fast FE tests
  // The used parameters record the run-out file, so that the run can be repeated from them.
  EXPECT_NE(mesher_test::read_text(dir / "out" / "parameters.prm").find("dtv0-example.csv"),
            std::string::npos);
}

TEST(MeshCommand, PrintParametersDocumentsEveryEntryWithItsUnit) {
  const auto dir = mesher_test::tmp_dir("cmd_print");
  const auto r = run_mesh("--print-parameters", dir);
  ASSERT_EQ(r.status, 0);
  for (const char* s : {"Disc geometry", "Mesh resolution", "Face run-out", "[mm] Outer radius",
                        "set Number of vanes", "set Refinement factor", "[um] DTV0"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(MeshCommand, HarmonicRunoutFromTheParameterFileIsApplied) {
  const auto dir = mesher_test::tmp_dir("cmd_harmonics");
  const auto r = run_mesh(src +
                              "/meshes/paper-disc-coarse.prm --set \"Face run-out/DTV "
                              "harmonics=2:45:0\" --output " +
                              (dir / "out").string(),
                          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(mesher_test::read_text(dir / "out" / "mesh_report.json"));
  EXPECT_NEAR(j["dtv_order_amplitude_um"]["2"].get<double>(), 45.0, 0.2);
  EXPECT_LT(j["max_dtv_error_um"].get<double>(), 0.01);
}

TEST(MeshCommand, InconsistentDimensionsFailNamingTheParameter) {
  const std::string coarse = src + "/meshes/paper-disc-coarse.prm";
  expect_failure("plates", coarse + " --set \"Disc geometry/Inboard plate thickness=16\"",
                 {"Inboard plate thickness", "Disc thickness"});
  expect_failure("hub", coarse + " --set \"Disc geometry/Hat outer radius=140\"",
                 {"Hat outer radius", "140"});
  expect_failure("negative", coarse + " --set \"Disc geometry/Disc thickness=-3\"",
                 {"Disc thickness", "-3"});
}

TEST(MeshCommand, BadRunoutFilesFailNamingTheFileAndLine) {
  const auto dir = mesher_test::tmp_dir("cmd_bad_files");
  const std::string header = "angle_deg,radius_mm,inner_um,outer_um\n";
  std::string few = header, text = header, nan = header;
  for (int a = 0; a < 360; a += 60)
    few += std::to_string(a) + ",95.7,1,1\n"; // 6 angles
  for (int a = 0; a < 360; a += 30) {
    text += std::to_string(a) + ",95.7," + (a == 90 ? "abc" : "1") + ",1\n";
    nan += std::to_string(a) + ",95.7,1," + (a == 120 ? "NaN" : "1") + "\n";
  }
  mesher_test::write_text(dir / "few.csv", few);
  mesher_test::write_text(dir / "text.csv", text);
  mesher_test::write_text(dir / "nan.csv", nan);
  const std::string coarse = src + "/meshes/paper-disc-coarse.prm";
  expect_failure("few", coarse + " --dtv " + (dir / "few.csv").string(),
                 {"few.csv", "6 angles", "at least 8"});
  expect_failure("text", coarse + " --dtv " + (dir / "text.csv").string(),
                 {"text.csv:5", "inner_um"});
  expect_failure("nan", coarse + " --dtv " + (dir / "nan.csv").string(), {"nan.csv:6", "outer_um"});
  expect_failure("missing", coarse + " --dtv " + (dir / "nope.csv").string(), {"nope.csv"});
}

TEST(MeshCommand, TyposAndConflictingRunoutSourcesAreErrors) {
  const auto dir = mesher_test::tmp_dir("cmd_typo");
  mesher_test::write_text(dir / "typo.prm",
                          "subsection Disc geometry\n  set Outer radiu = 128\nend\n");
  expect_failure("typo", (dir / "typo.prm").string(), {"typo.prm", "Outer radiu"});
  const std::string coarse = src + "/meshes/paper-disc-coarse.prm";
  expect_failure("two_sources",
                 coarse + " --set \"Face run-out/DTV harmonics=2:45:0\" --set \"Face "
                          "run-out/Inboard face harmonics=1:10:0\"",
                 {"Face run-out", "only one"});
  expect_failure("bad_harmonic", coarse + " --set \"Face run-out/DTV harmonics=2:x:0\"",
                 {"DTV harmonics", "2:x:0"});
}
