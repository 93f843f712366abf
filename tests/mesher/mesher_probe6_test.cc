// Sixth probe of `brake-judder mesh`: a run-out no disc has, or one in another unit, meshed
// without a word (exit 0), and --dtv dropped the parameters' harmonics silently. The mesher now
// judges a DTV0 as judder and close-loop do (common/dtv0_checks.h, docs/mesher.md "Run-out
// checks"): beyond 1000 um peak-to-peak an error; a file below what a gauge resolves or with
// radii off the pads' ring a warning; --dtv with another run-out in the parameters an error.
#include "test_helpers.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const std::string src = BRAKE_SOURCE_DIR;
const std::string coarse = src + "/meshes/paper-disc-coarse.prm";

struct Run {
  int status;
  std::string err;
};

Run run_mesh(const std::string& args, const fs::path& dir) {
  const std::string cmd = std::string(BRAKE_JUDDER_EXE) + " mesh " + args + " > " +
                          (dir / "stdout.txt").string() + " 2> " + (dir / "stderr.txt").string();
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, mesher_test::read_text(dir / "stderr.txt")};
}

// A dtv0.csv with a 2nd-order run-out of `face_um` on each face (inner = outer, so the DTV0 is
// 4 face_um peak-to-peak) at each radius, every 10 degrees.
fs::path write_dtv0(const fs::path& file, const std::vector<double>& radii_mm, double face_um) {
  std::ostringstream os;
  os.precision(12);
  os << "angle_deg,radius_mm,inner_um,outer_um\n";
  for (const double r : radii_mm)
    for (int a = 0; a < 360; a += 10) {
      const double v = face_um * std::cos(2 * a * M_PI / 180);
      os << a << "," << r << "," << v << "," << v << "\n";
    }
  mesher_test::write_text(file, os.str());
  return file;
}

void expect_contains(const std::string& text, std::initializer_list<std::string> fragments) {
  for (const auto& f : fragments)
    EXPECT_NE(text.find(f), std::string::npos) << "stderr '" << text << "' lacks '" << f << "'";
}

// An error: exit 2, the message's fragments, no output folder at all.
void expect_error(const fs::path& dir,
                  const std::string& args,
                  std::initializer_list<std::string> fragments) {
  SCOPED_TRACE(args);
  const auto r = run_mesh(args + " --output " + (dir / "out").string(), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_contains(r.err, fragments);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A mesh written; returns its stderr.
std::string expect_meshed(const fs::path& dir, const std::string& args) {
  SCOPED_TRACE(args);
  fs::remove_all(dir / "out");
  const auto r = run_mesh(args + " --quiet --output " + (dir / "out").string(), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "disc.msh"));
  return r.err;
}

} // namespace

TEST(MesherProbe6, ADtv0FileBeyondAnyDiscIsAnErrorNamingTheFileAndTheBound) {
  const auto dir = mesher_test::tmp_dir("probe6_huge_file");
  // 5000 um on each face: 20 mm of DTV0 on a 22 mm disc.
  const auto huge = write_dtv0(dir / "huge.csv", {80, 95.7, 110}, 5000);
  expect_error(dir, coarse + " --dtv " + huge.string(),
               {"--dtv '", "huge.csv", "DTV0 is 20000 um peak-to-peak", "at most 1000 um",
                "reworked at ~15-20 um", "in um"});
  // The same through the parameter entry.
  expect_error(dir, coarse + " --set \"Face run-out/Measured run-out file=" + huge.string() + "\"",
               {"Face run-out/Measured run-out file", "huge.csv", "20000 um peak-to-peak"});
  // A real disc's DTV0 (90 um peak-to-peak) meshes without a word.
  const auto good = write_dtv0(dir / "good.csv", {80, 95.7, 110}, 22.5);
  const std::string err = expect_meshed(dir, coarse + " --dtv " + good.string());
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
}

TEST(MesherProbe6, DtvHarmonicsBeyondAnyDiscAreAnErrorNamingTheEntry) {
  const auto dir = mesher_test::tmp_dir("probe6_huge_harmonics");
  expect_error(dir, coarse + " --set \"Face run-out/DTV harmonics=2:5000:0\"",
               {"Face run-out/DTV harmonics = '2:5000:0'", "DTV0 is 10000 um peak-to-peak",
                "at most 1000 um", "half the peak-to-peak"});
  // Each face's harmonics add: 300 + 300 um on each face of the 2nd order is 1200 um of DTV0.
  expect_error(dir,
               coarse + " --set \"Face run-out/Inboard face harmonics=2:300:0\" --set \"Face "
                        "run-out/Outboard face harmonics=2:300:0\"",
               {"Face run-out/Inboard face harmonics = '2:300:0'", "Outboard face harmonics",
                "DTV0 is 1200 um peak-to-peak", "at most 1000 um"});
  const std::string err =
      expect_meshed(dir, coarse + " --set \"Face run-out/DTV harmonics=2:400:0\"");
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
}

TEST(MesherProbe6, ADtv0FileInMillimetresWarnsBelowTheGaugeResolution) {
  const auto dir = mesher_test::tmp_dir("probe6_mm");
  // 90 um peak-to-peak written in mm: 0.09 "um".
  const auto mm = write_dtv0(dir / "in_mm.csv", {95.7}, 0.0225);
  const std::string err = expect_meshed(dir, coarse + " --dtv " + mm.string());
  expect_contains(err, {"[mesh] warning", "in_mm.csv", "DTV0 is 0.09 um peak-to-peak",
                        "below what a run-out gauge resolves (0.1 um)", "in mm?"});
  const auto good = write_dtv0(dir / "good.csv", {95.7}, 22.5);
  const std::string good_err = expect_meshed(dir, coarse + " --dtv " + good.string());
  EXPECT_EQ(good_err.find("gauge"), std::string::npos) << good_err;
}

TEST(MesherProbe6, ADtv0FileWithRadiiOffThePadsWarnsOfAnotherUnit) {
  const auto dir = mesher_test::tmp_dir("probe6_metres");
  const auto metres = write_dtv0(dir / "in_metres.csv", {0.08, 0.095, 0.115}, 22.5);
  const std::string err = expect_meshed(dir, coarse + " --dtv " + metres.string());
  expect_contains(err, {"[mesh] warning", "in_metres.csv", "its radii (0.08-0.115 mm)",
                        "Brake/Pad inner radius, Pad outer radius: 66-120 mm", "another unit?",
                        "in metres"});
  const auto good = write_dtv0(dir / "good.csv", {70, 95.7, 115}, 22.5);
  const std::string good_err = expect_meshed(dir, coarse + " --dtv " + good.string());
  EXPECT_EQ(good_err.find("another unit"), std::string::npos) << good_err;
}

TEST(MesherProbe6, DtvWithAnotherRunoutInTheParametersIsAnErrorNamingBoth) {
  const auto dir = mesher_test::tmp_dir("probe6_two_runouts");
  const auto good = write_dtv0(dir / "good.csv", {95.7}, 22.5);
  const auto other = write_dtv0(dir / "other.csv", {95.7}, 10);
  expect_error(dir,
               coarse + " --dtv " + good.string() + " --set \"Face run-out/DTV harmonics=2:46:0\"",
               {"--dtv '", "good.csv", "Face run-out/DTV harmonics = '2:46:0'",
                "paper-disc-coarse.prm", "give the run-out once"});
  expect_error(
      dir,
      coarse + " --dtv " + good.string() + " --set \"Face run-out/Inboard face harmonics=1:10:0\"",
      {"good.csv", "Face run-out/Inboard face harmonics = '1:10:0'", "give the run-out once"});
  expect_error(
      dir,
      coarse + " --dtv " + good.string() +
          " --set \"Face run-out/Measured run-out file=" + other.string() + "\"",
      {"good.csv", "Face run-out/Measured run-out file", "other.csv", "give the run-out once"});
  // The same file named twice is one run-out.
  expect_meshed(dir, coarse + " --dtv " + good.string() +
                         " --set \"Face run-out/Measured run-out file=" + good.string() + "\"");
}
