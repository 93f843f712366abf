// The sixth hostile-input probe (the acceptance rerun on 203a1f1, by someone who had not written
// the code): each case it found, now a clear error naming the setting and the value, or a
// warning with its reason (docs/hardening.md, "The sixth probe").
#include "common/thermal_dtv_table.h"
#include "pipeline_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace pipeline_test;

namespace {

fs::path fresh(const std::string& name) {
  return fresh_folder("sixth_probe", name);
}

// A dtv0.csv of one 2nd-order ring per radius, 23 um amplitude on each face.
fs::path write_dtv0(const fs::path& file, std::initializer_list<double> radii_mm) {
  std::ofstream f(file);
  f << "angle_deg,radius_mm,inner_um,outer_um\n";
  for (const double r : radii_mm)
    for (int k = 0; k < 72; ++k) {
      const double v = 23.0 * std::cos(2 * k * 5 * M_PI / 180);
      f << k * 5 << ',' << r << ',' << v << ',' << v << '\n';
    }
  return file;
}

const std::string short_stop = " --quiet --set 'Stop/Initial speed=300' --set 'Output/Sample "
                               "rate=1000' --set 'Output/Write analysis=false'";

} // namespace

// `judder --output` a folder `mesh` wrote (or close-loop, or another command) deleted its
// results and wrote the judder's, exit 0: the manifest made any brake-judder folder
// replaceable. Only the command that wrote a folder replaces it now.
TEST(SixthProbe, AnOutputFolderAnotherCommandWroteIsNotReplaced) {
  const fs::path d = fresh("owner");
  Result r =
      run_command_line("mesh " + q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm") +
                           " --quiet --output " + q(d / "m"),
                       "sixth_probe/owner-mesh");
  ASSERT_EQ(r.status, 0) << r.log;
  ASSERT_TRUE(fs::exists(d / "m/disc.msh"));
  r = run_command_line("judder" + short_stop + " --output " + q(d / "m"), "sixth_probe/owner-j");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "output folder '" + (d / "m").string() + "' holds the results of mesh");
  EXPECT_HAS(r.log, "judder replaces its output folder as a whole and would delete them; only "
                    "mesh replaces its own results");
  EXPECT_TRUE(fs::exists(d / "m/disc.msh"));
  EXPECT_FALSE(fs::exists(d / "m/timeseries.csv"));
  // The command's own folder is still replaced by a rerun.
  r = run_command_line("judder" + short_stop + " --output " + q(d / "j"), "sixth_probe/owner-j1");
  ASSERT_EQ(r.status, 0) << r.log;
  r = run_command_line("judder" + short_stop + " --set 'Stop/Line pressure=40' --output " +
                           q(d / "j"),
                       "sixth_probe/owner-j2");
  EXPECT_EQ(r.status, 0) << r.log;
  r = run_command_line("mesh " + q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm") +
                           " --quiet --output " + q(d / "j"),
                       "sixth_probe/owner-mesh-j");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "holds the results of judder");
  EXPECT_TRUE(fs::exists(d / "j/timeseries.csv"));
}

// `judder --dtv FILE` with Excitation/DTV0 harmonics or source = none set as well: the file
// replaced them without a word (run refuses the same combination). An error now, for synth too;
// the same file named twice is one DTV0.
TEST(SixthProbe, ADtvOptionTheParametersContradictIsAnError) {
  const fs::path d = fresh("dtv_option");
  const fs::path dtv = write_dtv0(d / "dtv0.csv", {95.7});
  for (const auto& [set, named] : std::vector<std::pair<std::string, std::string>>{
           {"'Excitation/DTV0 harmonics=2:10:0'", "sets Excitation/DTV0 harmonics = '2:10:0'"},
           {"'Excitation/DTV0 source=none'", "sets Excitation/DTV0 source = none"},
           {"'Excitation/DTV0 file=" + (d / "other.csv").string() + "'",
            "sets Excitation/DTV0 file = '" + (d / "other.csv").string() + "'"}}) {
    const Result r = run_command_line("judder" + short_stop + " --dtv " + q(dtv) + " --set " + set +
                                          " --output " + q(d / "out"),
                                      "sixth_probe/dtv_option");
    EXPECT_EQ(r.status, 2) << r.log;
    EXPECT_HAS(r.log, "--dtv '" + dtv.string() + "' makes the DTV0 the file's");
    EXPECT_HAS(r.log, "--set " + named);
    EXPECT_HAS(r.log, "give the DTV0 once (drop --dtv, or that entry)");
    EXPECT_FALSE(fs::exists(d / "out"));
  }
  Result r =
      run_command_line("synth --quiet --set 'Stop/Initial speed=300' --dtv " + q(dtv) +
                           " --set 'Excitation/DTV0 harmonics=2:10:0' --output " + q(d / "run"),
                       "sixth_probe/dtv_option_synth");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "sets Excitation/DTV0 harmonics = '2:10:0'");
  EXPECT_FALSE(fs::exists(d / "run"));
  r = run_command_line("judder" + short_stop + " --dtv " + q(dtv) +
                           " --set 'Excitation/DTV0 file=" + dtv.string() + "' --output " +
                           q(d / "same"),
                       "sixth_probe/dtv_option_same");
  EXPECT_EQ(r.status, 0) << r.log;
  // The same file by a symbolic link is one DTV0 too (the comparison was lexical, the mesher's
  // resolved: common::same_file for both now).
  fs::create_symlink(dtv, d / "link.csv");
  r = run_command_line("judder" + short_stop + " --dtv " + q(d / "link.csv") +
                           " --set 'Excitation/DTV0 file=" + dtv.string() + "' --output " +
                           q(d / "linked"),
                       "sixth_probe/dtv_option_link");
  EXPECT_EQ(r.status, 0) << r.log;
}

// Excitation/DTV0 radius = 2000 mm (in its declared range, on a 128 mm disc) held the file's
// outermost ring without a word. Off the pads' ring: an error; on the ring but beyond the
// measured radii: a warning naming the ring used.
TEST(SixthProbe, ADtv0RadiusOffThePadsIsAnErrorAndOneBeyondTheMeasuredRingsWarns) {
  const fs::path d = fresh("dtv_radius");
  const fs::path dtv = write_dtv0(d / "dtv0.csv", {80, 95.7, 115});
  Result r = run_command_line("judder" + short_stop + " --dtv " + q(dtv) +
                                  " --set 'Excitation/DTV0 radius=2000' --output " + q(d / "far"),
                              "sixth_probe/dtv_radius_far");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Excitation/DTV0 radius = 2000 mm lies outside the pads' friction ring "
                    "(Brake/Pad inner radius, Pad outer radius: 66-120 mm)");
  EXPECT_FALSE(fs::exists(d / "far"));
  r = run_command_line("judder" + short_stop + " --dtv " + q(dtv) +
                           " --set 'Excitation/DTV0 radius=70' --output " + q(d / "edge"),
                       "sixth_probe/dtv_radius_edge");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[judder] warning: Excitation/DTV0 radius = 70 mm lies outside the measured "
                    "radii of Excitation/DTV0 file = '" +
                        dtv.string() + "' (80-115 mm): the DTV0 of the nearest ring (80 mm)");
  r = run_command_line("judder" + short_stop + " --dtv " + q(dtv) +
                           " --set 'Excitation/DTV0 radius=100' --output " + q(d / "in"),
                       "sixth_probe/dtv_radius_in");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("Excitation/DTV0 radius"), std::string::npos) << r.log;
}

// A 100 000-character value was echoed whole in the error (100 kB on stderr), from a parameter
// file and from --set; the CSV reader cut its fields already. Now every reader quotes at most
// the first bytes and says how long the value is.
TEST(SixthProbe, AHugeParameterValueIsQuotedCutInTheError) {
  const fs::path d = fresh("long_value");
  const std::string value(100000, '7');
  {
    std::ofstream f(d / "long.prm");
    f << "subsection Stop\n  set Line pressure = x" << value << "\nend\n";
  }
  Result r = run_command_line("judder " + q(d / "long.prm") + " --output " + q(d / "out"),
                              "sixth_probe/long_prm");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "(100001 characters)");
  EXPECT_LT(r.log.size(), 2000u) << r.log.substr(0, 400);
  r = run_command_line("judder --set 'Stop/Line pressure=x" + value + "' --output " + q(d / "out"),
                       "sixth_probe/long_set");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "characters)");
  EXPECT_LT(r.log.size(), 2000u) << r.log.substr(0, 400);
  EXPECT_FALSE(fs::exists(d / "out"));
}

// `close-loop run/run.json` (the run's file, not its folder) took the file for the baseline
// parameter file and said "at least one run folder is required". It names the folder now.
TEST(SixthProbe, CloseLoopGivenARunsFileNamesItsFolder) {
  const fs::path d = fresh("run_file");
  Result r =
      run_command_line("synth --quiet --set 'Stop/Initial speed=300' --output " + q(d / "run"),
                       "sixth_probe/run_file_synth");
  ASSERT_EQ(r.status, 0) << r.log;
  for (const char* file : {"run.json", "channels.csv"}) {
    r = run_command_line("close-loop " + q(d / "run" / file) + " --fast --output " + q(d / "loop"),
                         "sixth_probe/run_file_loop");
    EXPECT_EQ(r.status, 2) << r.log;
    EXPECT_HAS(r.log, "close-loop: '" + (d / "run" / file).string() +
                          "' is a file of the measured run in '" + (d / "run").string() +
                          "' (run.json, channels.csv): give the run's folder");
    EXPECT_FALSE(fs::exists(d / "loop"));
  }
}

// close-loop --set 'Excitation/DTV0 harmonics=2:5000:0' (or DTV0 source = file with a FIFO, a
// file in radians) ran to a verdict: each run's dtv0.csv is its DTV0, the entries were recorded
// in parameters.prm and never read. Refused like the Stop entries run.json governs.
TEST(SixthProbe, CloseLoopRefusesTheDtv0EntriesEachRunsFileGoverns) {
  const fs::path d = fresh("cl_dtv0");
  Result r =
      run_command_line("synth --quiet --set 'Stop/Initial speed=300' --output " + q(d / "run"),
                       "sixth_probe/cl_dtv0_synth");
  ASSERT_EQ(r.status, 0) << r.log;
  r = run_command_line("close-loop " + q(d / "run") +
                           " --fast --set 'Excitation/DTV0 harmonics=2:5000:0' --output " +
                           q(d / "loop"),
                       "sixth_probe/cl_dtv0_set");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "--set 'Excitation/DTV0 harmonics=2:5000:0' sets Excitation/DTV0 harmonics = "
                    "'2:5000:0', but close-loop takes each run's DTV0 from its dtv0.csv");
  EXPECT_FALSE(fs::exists(d / "loop"));
  {
    std::ofstream f(d / "base.prm");
    f << "subsection Excitation\n  set DTV0 source = file\nend\n";
  }
  r = run_command_line("close-loop " + q(d / "run") + " " + q(d / "base.prm") +
                           " --fast --output " + q(d / "loop"),
                       "sixth_probe/cl_dtv0_file");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "parameter file '" + (d / "base.prm").string() +
                        "' sets Excitation/DTV0 source = 'file', but close-loop takes");
  EXPECT_FALSE(fs::exists(d / "loop"));
}

// Friction/Constant coefficient = 0 (in range): no brake torque for 30 s, "stopped: false",
// exit 0, nothing but a progress line --quiet hid. mu = 2 at 300 rpm stops the disc within 0.79
// revolutions: the up-front bound compared the stop time with one revolution's, and the
// analysis failed after the run naming no setting. By hand, mu = 2: torque 2 x 2 x 45e5 Pa x
// 1.96e-3 m^2 x 0.0957 m = 3376 N m, t = 34.1 kg m^2 x 31.42 rad/s / 3376 N m = 0.317 s, and the
// disc turns 31.42 x 0.317 / 2 / (2 pi) = 0.79 revolutions. A stop cut by Stop/Maximum duration
// warns, --quiet or not.
TEST(SixthProbe, AFrictionThatCannotStopTheDiscWithinTheRunIsNamed) {
  const fs::path d = fresh("friction");
  const std::string constant = " --set 'Friction/Disc-pad model=constant' --set "
                               "'Friction/Constant coefficient=";
  Result r = run_command_line("judder" + short_stop + constant + "0' --output " + q(d / "zero"),
                              "sixth_probe/friction_zero");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Friction/Constant coefficient = 0 with Friction/Disc-pad model = constant: no "
                    "friction, no brake torque");
  EXPECT_FALSE(fs::exists(d / "zero"));
  r = run_command_line("judder --quiet --set 'Stop/Initial speed=300'" + constant + "2' --output " +
                           q(d / "two"),
                       "sixth_probe/friction_two");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "before its first revolution (at most 0.79");
  EXPECT_HAS(r.log, "Stop/Rotating inertia");
  EXPECT_FALSE(fs::exists(d / "two"));
  r = run_command_line("judder" + short_stop + " --set 'Stop/Maximum duration=0.5' --output " +
                           q(d / "cut"),
                       "sixth_probe/friction_cut");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[judder] warning: the stop did not end within Stop/Maximum duration = 0.5 s");
  r = run_command_line("judder" + short_stop + " --output " + q(d / "full"),
                       "sixth_probe/friction_full");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("warning"), std::string::npos) << r.log;
}

// A DTV_T table whose time axis does not span the stop ran without a word: one ending at 1.5 ms
// (its last row held over the whole stop), one in ms (0-1500 "s" for a 1.5 s stop: only its
// first microseconds used). Both warn, naming the table, its span and the stop's duration; a
// table spanning the stop does not.
TEST(SixthProbe, ADtvTTableWhoseTimesDoNotSpanTheStopWarns) {
  const fs::path d = fresh("dtvT_time");
  const auto table = [&](const std::string& name, double t_last) {
    std::vector<double> angles;
    for (int k = 0; k <= 36; ++k)
      angles.push_back(10.0 * k);
    std::vector<std::vector<double>> values;
    for (const double f : {0.0, 0.5, 1.0}) {
      std::vector<double> row;
      for (const double a : angles)
        row.push_back(f * 3.0 * std::cos(2 * a * M_PI / 180));
      values.push_back(row);
    }
    const fs::path file = d / (name + ".csv");
    common::ThermalDtvTable(95.7, {0.0, 0.5 * t_last, t_last}, angles, values).write(file);
    return file;
  };
  // The 300 rpm stop lasts about 1.53 s.
  Result r = run_command_line("judder" + short_stop + " --dtvT " + q(table("short", 1.5e-3)) +
                                  " --output " + q(d / "short"),
                              "sixth_probe/dtvT_short");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "short.csv' ends at t = 0.0015 s, but the stop lasts 1.5");
  EXPECT_HAS(r.log, "its last row is held over the remaining 100 % of the stop");
  r = run_command_line("judder" + short_stop + " --dtvT " + q(table("ms", 1500)) + " --output " +
                           q(d / "ms"),
                       "sixth_probe/dtvT_ms");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "ms.csv' spans t = 0 - 1500 s, but the stop lasts 1.5");
  EXPECT_HAS(r.log, "(its time_s in ms, or a table of another, longer stop?)");
  r = run_command_line("judder" + short_stop + " --dtvT " + q(table("spans", 1.6)) + " --output " +
                           q(d / "spans"),
                       "sixth_probe/dtvT_spans");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("warning"), std::string::npos) << r.log;
}

// synth --sensors given a sensors table without its sidecar (positions neither there nor in
// comments) declared the paper rig's sensor radii in run.json without a word; the thermal stage
// had placed them elsewhere. A warning now names the columns, the positions declared and the
// sidecar; a table with its positions in comments does not warn of them.
TEST(SixthProbe, SynthSensorsWithoutTheirPositionsWarnThatTheDefaultsAreDeclared) {
  const fs::path d = fresh("sensors_pos");
  const auto table = [&](const std::string& name, const std::string& comment) {
    const fs::path file = d / (name + ".csv");
    std::ofstream f(file);
    f << comment << "time_s,temp_inner_C\n";
    for (int k = 0; k <= 400; ++k)
      f << 0.01 * k << ',' << 50.0 + 10.0 * std::min(0.01 * k, 1.5) << '\n';
    return file;
  };
  Result r = run_command_line("synth --quiet --set 'Stop/Initial speed=300' --sensors " +
                                  q(table("bare", "")) + " --output " + q(d / "run"),
                              "sixth_probe/sensors_bare");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "bare.csv': neither its sidecar " + (d / "bare.meta.json").string());
  EXPECT_HAS(r.log, "give the position of temp_inner_C at 95.7 mm: run.json declares the paper "
                    "rig's positions for them");
  r = run_command_line("synth --quiet --set 'Stop/Initial speed=300' --sensors " +
                           q(table("placed", "# thermocouples: radius 75 mm, rig angle 0 deg\n")) +
                           " --output " + q(d / "run2"),
                       "sixth_probe/sensors_placed");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("neither its sidecar"), std::string::npos) << r.log;
}

// Left by the sixth probe: under `run` the mesh and judder stages take the case's DTV0 (Inputs/
// DTV0 ...) and replaced their own parameter files' run-out and Excitation entries without a
// word: a Mesh/Overrides of Face run-out/DTV harmonics = 2:10:0 or a Judder/Overrides of
// Excitation/DTV0 harmonics = 2:10:0 ran the case's 2:46:0 (max BPV 6.5 bar), exit 0. Each stage
// now refuses an entry that contradicts the DTV0 it is given, naming both; the same DTV0 given
// twice is no conflict.
TEST(SixthProbe, ARunWhoseStageParametersSetAnotherDtv0IsAnError) {
  const fs::path d = fresh("run_stage_dtv0");
  const fs::path dtv = write_dtv0(d / "dtv0.csv", {95.7});
  const auto write_case = [&](const std::string& name, const std::string& inputs,
                              const std::string& mesh, const std::string& judder) {
    std::ofstream(d / name) << "subsection Chain\n  set Coupling = none\n  set Figures = false\n"
                            << "end\nsubsection Stop\n  set Initial speed = 300\nend\n"
                            << "subsection Inputs\n"
                            << inputs << "end\n"
                            << "subsection Mesh\n  set Parameter file = " << BRAKE_SOURCE_DIR
                            << "/meshes/paper-disc-coarse.prm\n  set Overrides = " << mesh
                            << "\nend\nsubsection Judder\n  set Overrides = " << judder
                            << "\nend\n";
    return d / name;
  };
  Result r = run_command_line(
      "run " + q(write_case("judder.prm", "", "", "Excitation/DTV0 harmonics=2:10:0")) +
          " --quiet --output " + q(d / "judder"),
      "sixth_probe/run_stage_dtv0_judder");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Inputs/DTV0 harmonics = '2:46:0' makes the DTV0 '2:46:0' (Excitation/DTV0 "
                    "source = harmonics), but the judder's Judder/Overrides sets");
  EXPECT_HAS(r.log, "sets Excitation/DTV0 harmonics = '2:10:0', which it would drop: give the "
                    "DTV0 once (drop that entry)");
  EXPECT_FALSE(fs::exists(d / "judder/report"));

  r = run_command_line("run " +
                           q(write_case("mesh.prm", "", "Face run-out/DTV harmonics=2:10:0", "")) +
                           " --quiet --output " + q(d / "mesh"),
                       "sixth_probe/run_stage_dtv0_mesh");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Inputs/DTV0 harmonics = '2:46:0' makes the faces' run-out '2:46:0' (DTV "
                    "harmonics), but Mesh/Parameter file '" +
                        std::string(BRAKE_SOURCE_DIR) +
                        "/meshes/paper-disc-coarse.prm' or Mesh/Overrides sets");
  EXPECT_HAS(r.log, "sets Face run-out/DTV harmonics = '2:10:0', which it would drop");
  EXPECT_FALSE(fs::exists(d / "mesh/mesh/disc.msh"));

  // A measured DTV0 for the case, and the judder told DTV0 source = none.
  r = run_command_line("run " +
                           q(write_case("file.prm", "  set DTV0 file = " + dtv.string() + "\n", "",
                                        "Excitation/DTV0 source=none")) +
                           " --quiet --output " + q(d / "file"),
                       "sixth_probe/run_stage_dtv0_file");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Inputs/DTV0 file = '" + dtv.string() + "' makes the DTV0 the file's");
  EXPECT_HAS(r.log, "sets Excitation/DTV0 source = none");

  // The case's own DTV0 named again in a stage's entries is one DTV0: the run goes on.
  r = run_command_line("run " +
                           q(write_case("same.prm", "", "Face run-out/DTV harmonics=2:46:0",
                                        "Excitation/DTV0 harmonics=2:46:0")) +
                           " --quiet --output " + q(d / "same"),
                       "sixth_probe/run_stage_dtv0_same");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_TRUE(fs::exists(d / "same/report/report.md"));
}

// Left by the sixth probe: under `run` the thermal stage's Stop/Stop duration was set to the
// judder's stop time over the user's own Thermal/Overrides (Stop/Stop duration = 10: the 1.5 s
// stop's results, exit 0). The user's entry now stays, and the thermal stage compares it with
// the history it is given, as it compares Initial speed and Line pressure.
TEST(SixthProbe, ARunWhoseThermalStopDurationContradictsTheJudderStopIsAnError) {
  const fs::path d = fresh("run_stop_duration");
  std::ofstream(d / "case.prm") << "subsection Chain\n  set Figures = false\nend\n"
                                << "subsection Stop\n  set Initial speed = 300\nend\n"
                                << "subsection Mesh\n  set Parameter file = " << BRAKE_SOURCE_DIR
                                << "/meshes/paper-disc-coarse.prm\nend\n"
                                << "subsection Thermal\n  set Overrides = Stop/Stop duration=10\n"
                                << "end\n";
  const Result r =
      run_command_line("run " + q(d / "case.prm") + " --quiet --output " + q(d / "out"),
                       "sixth_probe/run_stop_duration");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Stop/Stop duration = 10 s (default 6.15), but the stop history '");
  // The history named as what it is (eighth probe: the bare judder/without_tm/timeseries.csv
  // read as the project's own intermediate file at fault).
  EXPECT_HAS(r.log, "timeseries.csv' (the stop of this run's judder stage without T-M, which run "
                    "gives the thermal stage: the case's Stop entries set it) stops at 1.4");
  EXPECT_HAS(r.log, "the history governs the stop, the setting is not used");
  EXPECT_FALSE(fs::exists(d / "out/report/report.md"));
}
