// A third hostile-input probe (e5d11e7, by someone who had not written the code): the cases it
// found in the judder, compare, run, sweep and command-line code, each now a clear error (named
// setting, value, what was expected; exit 2, no output folder) or a warning with its reason
// (docs/hardening.md, "The third probe").
#include "common/errors.h"
#include "common/parameter_handler.h"
#include "common/parameters.h"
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
  return fresh_folder("third_probe", name);
}

// `judder` on the short 300 rpm stop with `extra`; expects exit 2, the message, no output.
void expect_judder_error(const std::string& name,
                         const std::string& extra,
                         const std::string& fragment) {
  const fs::path d = fresh(name);
  const Result r = run_command_line("judder --quiet --set 'Stop/Initial speed=300' " + extra +
                                        " --output " + q(d / "out"),
                                    "third_probe/" + name);
  EXPECT_EQ(r.status, 2) << name << ": " << r.log;
  EXPECT_HAS(r.log, fragment);
  EXPECT_EQ(r.log.find("internal error"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(d / "out")) << name;
}

void write_dtv0(const fs::path& file, double radius_mm, double scale) {
  std::ofstream f(file);
  f << "angle_deg,radius_mm,inner_um,outer_um\n";
  for (int k = 0; k < 72; ++k) {
    const double v = scale * 23.0 * std::cos(2 * k * 5 * M_PI / 180);
    f << k * 5 << ',' << radius_mm << ',' << v << ',' << v << '\n';
  }
}

} // namespace

// Analysis/STFT frame = 1e308: "internal error: cannot create std::vector larger than
// max_size()" after the integration; 1e9: 44 s, then "out of memory". Now refused before the
// integration against the analysed window; a frame longer than the data's (window clipped to
// a 1.5 s stop) is an error naming the frame, not an empty waterfall.
TEST(ThirdProbe, AnStftFrameLongerThanTheAnalysedWindowIsRefusedNamingIt) {
  expect_judder_error("stft_1e308", "--set 'Analysis/STFT frame=1e308'",
                      "Analysis/STFT frame = 1e+308 s is longer than the analysed window");
  expect_judder_error("stft_1e9", "--set 'Analysis/STFT frame=1e9'", "expected at most 6 s");
  expect_judder_error("stft_hop", "--set 'Analysis/STFT hop=1e300'", "Analysis/STFT hop = ");
  expect_judder_error("stft_data", "--set 'Analysis/STFT frame=5' --set 'Analysis/End time=100'",
                      "STFT frame of 5 s is longer than the analysed window [0, 1.53");
}

// Excitation/DTV0 file with DTV0 source = harmonics: the file was ignored without a word (even
// one that does not exist).
TEST(ThirdProbe, ADtv0FileTheSourceDoesNotSelectIsAnError) {
  expect_judder_error("dtv0_ignored", "--set 'Excitation/DTV0 file=/nonexistent.csv'",
                      "Excitation/DTV0 file = '/nonexistent.csv' is set, but Excitation/DTV0 "
                      "source = harmonics would ignore it");
}

// Caliper/Disc-pad damping = 1e8 N s/m (in its declared range): exit 0 with 13 500 bar at a
// 45 bar line pressure, the disc stopped in 5.7 ms. The mean brake pressure while the disc turns
// must stay within [0.5, 2] x the line pressure (45.0 bar at 1e7 N s/m, the default 1e3 too).
TEST(ThirdProbe, AMeanBrakePressureFarFromTheLinePressureIsOutsideTheModelsValidity) {
  expect_judder_error("damping_1e8",
                      "--set 'Caliper/Disc-pad damping=1e8' --set 'Output/Write analysis=false'",
                      "times Stop/Line pressure = 45 bar: the model does not hold the applied "
                      "line pressure");
  expect_judder_error("damping_1e8_named",
                      "--set 'Caliper/Disc-pad damping=1e8' --set 'Output/Write analysis=false'",
                      "Caliper/Disc-pad damping = 100000000 N s/m");
  const fs::path d = fresh("damping_1e7");
  const Result ok = run_command_line(
      "judder --quiet --set 'Stop/Initial speed=300' --set 'Caliper/Disc-pad damping=1e7' "
      "--set 'Output/Write analysis=false' --output " +
          q(d / "out"),
      "third_probe/damping_1e7");
  EXPECT_EQ(ok.status, 0) << ok.log;
}

// Output/Sample rate = 1 Hz, Stop/Maximum duration = 1e-3 s: analysis-window errors naming
// neither setting, after the integration. Now up front.
TEST(ThirdProbe, ASampleRateOrDurationTheAnalysisCannotUseIsNamedUpFront) {
  expect_judder_error("rate_1", "--set 'Output/Sample rate=1'",
                      "Output/Sample rate = 1 Hz cannot resolve Analysis/Max order = 10 at "
                      "Stop/Initial speed = 300 rpm (50 Hz)");
  expect_judder_error("duration", "--set 'Stop/Maximum duration=1e-3'",
                      "Stop/Maximum duration = 0.001 s ends the run before the disc's first "
                      "revolution (0.2 s");
}

// Friction/Table D = "1e308, 1, 1" (3 values for 4 pressures) or "5, ...": blamed on the
// rotating inertia (its check read the table first). The table is checked first.
TEST(ThirdProbe, AFrictionTableOutOfRangeOrOfTheWrongLengthIsNamed) {
  expect_judder_error("table_count", "--set 'Friction/Table D=1e308, 1, 1'",
                      "Friction/Table D: 3 values given, expected 4");
  expect_judder_error("table_range", "--set 'Friction/Table D=5, 0.5, 0.5, 0.5'",
                      "Friction/Table y_s, D, E, alpha at 15 bar: D = 5 outside (0, 2)");
  expect_judder_error("phase", "--set 'Excitation/DTV0 harmonics=2:46:1e308'",
                      "phase 1e308 deg outside [-1e6, 1e6] deg");
}

// --output twice: the last won; --output a dangling link: the whole run, then "cannot rename
// ... Not a directory"; compare of one file with itself: 0 % everywhere; sweep "45,45": the
// error, and an empty sweep folder left.
TEST(ThirdProbe, OutputOptionsAndSameFileComparisonsAreRefusedBeforeAnyWork) {
  const fs::path d = fresh("options");
  Result r = run_command_line("judder --quiet --output " + q(d / "a") + " --output " + q(d / "b"),
                              "third_probe/output_twice");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "option '--output' is given twice");
  EXPECT_FALSE(fs::exists(d / "a"));
  EXPECT_FALSE(fs::exists(d / "b"));

  fs::create_directory_symlink(d / "nowhere", d / "dangling");
  r = run_command_line("judder --quiet --set 'Stop/Initial speed=300' --output " +
                           q(d / "dangling"),
                       "third_probe/dangling");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "--output '" + (d / "dangling").string() + "' is a symbolic link (to '" +
                        (d / "nowhere").string() + "', which does not exist)");

  ASSERT_EQ(run_command_line("judder --quiet --set 'Stop/Initial speed=300' --output " + q(d / "j"),
                             "third_probe/j")
                .status,
            0);
  r = run_command_line("compare --quiet --without " + q(d / "j" / "timeseries.csv") + " --with " +
                           q(d / "j" / "timeseries.csv") + " --output " + q(d / "c"),
                       "third_probe/compare_same");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "are the same file");
  EXPECT_FALSE(fs::exists(d / "c"));
  // The same series under two names: legal, but said.
  fs::copy_file(d / "j" / "timeseries.csv", d / "copy.csv");
  r = run_command_line("compare --quiet --without " + q(d / "j" / "timeseries.csv") + " --with " +
                           q(d / "copy.csv") + " --set 'Analysis/Judder order=2' --output " +
                           q(d / "c2"),
                       "third_probe/compare_copy");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "hold the same pressure and torque series: every T-M contribution is 0");

  r = run_command_line("sweep --parameter 'Stop/Line pressure' --values 45,45 --output " +
                           q(d / "sweep"),
                       "third_probe/sweep_twice");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "appears twice");
  EXPECT_FALSE(fs::exists(d / "sweep")) << "a refused sweep left its folder";
}

// A DTV0 file that cannot be what was meant, given to judder: all zeros, values in mm in the
// *_um columns (0.09 um peak-to-peak), one ring at 5000 mm. Accepted without a word before;
// legal still (the run goes on), with a warning each. The shipped example file gets none.
TEST(ThirdProbe, ADtv0FileOfZeroOrImplausibleValuesOrRadiiWarns) {
  const fs::path d = fresh("dtv0_files");
  write_dtv0(d / "zero.csv", 95.7, 0.0);
  write_dtv0(d / "mm.csv", 95.7, 1e-3);
  write_dtv0(d / "far.csv", 5000, 1.0);
  const auto run = [&](const fs::path& file) {
    const std::string name = file.stem().string();
    const Result r = run_command_line(
        "judder --quiet --set 'Stop/Initial speed=300' --set 'Output/Write analysis=false' --dtv " +
            q(file) + " --output " + q(d / ("out-" + name)),
        "third_probe/dtv0_" + name);
    EXPECT_EQ(r.status, 0) << r.log;
    return r.log;
  };
  EXPECT_HAS(run(d / "zero.csv"), "a zero DTV0, nothing excites the judder");
  EXPECT_HAS(run(d / "mm.csv"), "um peak-to-peak at r = 95.7 mm, below what a run-out gauge "
                                "resolves (0.1 um): are the inner_um, outer_um values in mm?");
  EXPECT_HAS(run(d / "far.csv"), "its radii (5000-5000 mm) lie outside the pads'");
  EXPECT_EQ(run(fs::path(BRAKE_SOURCE_DIR) / "meshes" / "dtv0-example.csv").find("warning"),
            std::string::npos);
}

// Parameter-file messages: a byte that is not UTF-8 was printed raw; an entry opened as a
// subsection got "did you mean" the same name.
TEST(ThirdProbe, ParameterMessagesEscapeBadBytesAndTellEntriesFromSubsections) {
  const fs::path d = fresh("prm");
  const auto error_of = [&](const std::string& name, const std::string& text) {
    std::ofstream(d / name) << text;
    common::ParameterHandler prm;
    prm.enter_subsection("Stop");
    prm.declare_entry("Initial speed", "1200", common::Patterns::Double(0, 3000), "[rpm]");
    prm.enter_subsection("History");
    prm.declare_entry("File", "", common::Patterns::Anything(), "");
    prm.leave_subsection();
    prm.leave_subsection();
    try {
      common::parse_parameter_file(prm, d / name);
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string latin1 = error_of("latin1.prm", "subsection Stop\n  set Initial sp\xe9"
                                                    "ed = 300\nend\n");
  EXPECT_HAS(latin1, "no parameter 'Stop/Initial sp\\xe9ed' is declared");
  EXPECT_EQ(latin1.find('\xe9'), std::string::npos) << latin1;
  EXPECT_HAS(error_of("entry.prm", "subsection Stop\n  subsection Initial speed\n  end\nend\n"),
             "no subsection 'Stop/Initial speed' is declared ('Stop/Initial speed' is an entry: "
             "'set Initial speed = value' inside subsection 'Stop')");
  EXPECT_HAS(error_of("sub.prm", "subsection Stop\n  set History = x\nend\n"),
             "no parameter 'Stop/History' is declared ('Stop/History' is a subsection");
}

// docs/pipeline.md's coarse smoke example set "Analysis/Judder order=2" on `run`: "no parameter
// 'Analysis/Judder order' is declared", no hint. The example now uses Analysis/Overrides, and the
// error says how a case sets a stage's own entry.
TEST(ThirdProbe, AStagesOwnEntryGivenToRunSaysHowACaseSetsIt) {
  const fs::path d = fresh("run_stage_entry");
  const Result r = run_command_line("run --set 'Analysis/Judder order=2' --output " + q(d / "out"),
                                    "third_probe/run_entry");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "in a case the Analysis stage's own entries go through Analysis/Overrides "
                    "(\"Analysis/Overrides=Analysis/Judder order=value\"");
  EXPECT_FALSE(fs::exists(d / "out"));
  std::ifstream doc(fs::path(BRAKE_SOURCE_DIR) / "docs" / "pipeline.md");
  const std::string text((std::istreambuf_iterator<char>(doc)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("--set \"Analysis/Judder order=2\""), std::string::npos)
      << "docs/pipeline.md still sets a stage entry directly on run";
}

// ------------------------------------------------ the third probe's "Left" (fixed after 8221b58)
// The judder printed "stopped at t = 1.5321 s" while its analysis figures said stopped = false:
// the standstill fell between two output samples and the last recorded one was 1.0016 rpm, above
// Analysis/Stop speed = 1 rpm. The record now ends with the standstill state itself, and the
// analysis counts a speed at (not only below) its Stop speed as stopped.
TEST(ThirdProbe, TheRecordEndsAtTheStandstillTheRunReports) {
  const fs::path d = fresh("standstill");
  const Result r =
      run_command_line("judder --quiet --set 'Stop/Initial speed=300' --output " + q(d / "out"),
                       "third_probe/standstill");
  ASSERT_EQ(r.status, 0) << r.log;
  const auto j = json_of(d / "out" / "summary.json");
  ASSERT_TRUE(j["run"]["stopped"].get<bool>()) << j.dump();
  const double t_stop = j["run"]["stop_time_s"].get<double>();
  EXPECT_TRUE(j["figures"]["stopped"].get<bool>()) << j["figures"].dump();
  EXPECT_DOUBLE_EQ(j["figures"]["stop_time_s"].get<double>(), t_stop);

  std::ifstream in(d / "out" / "timeseries.csv");
  std::string line, last, before;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') {
      before = last;
      last = line;
    }
  const auto field = [](const std::string& row, int k) {
    std::size_t p = 0;
    for (int i = 0; i < k; ++i)
      p = row.find(',', p) + 1;
    return std::stod(row.substr(p));
  };
  // The last row: the stop time, at or below the Stop/Standstill speed (1 rpm); the row before:
  // on the 2 kHz output grid, still above it.
  EXPECT_NEAR(field(last, 0), t_stop, 1e-8); // (timeseries.csv: 10 significant digits)
  EXPECT_LE(field(last, 1), 1.0);
  EXPECT_GT(field(before, 1), 1.0);
  EXPECT_NEAR(field(before, 0) * 2000, std::round(field(before, 0) * 2000), 1e-6);
  EXPECT_LT(t_stop - field(before, 0), 1.0 / 2000);
}

// A DTV_T table of +5000 um (5 mm of thermal thickness growth) ran without a word (its mean is
// not used by default, so the results were plausible): a warning now names the table and the
// value; a table of thermal size (tens of um) gives none.
TEST(ThirdProbe, ADtvTTableBeyondAnyThermalGrowthWarns) {
  const fs::path d = fresh("dtvT_big");
  const auto table = [&](const std::string& name, double offset_um) {
    std::vector<double> angles;
    for (int k = 0; k <= 36; ++k)
      angles.push_back(10.0 * k);
    std::vector<std::vector<double>> values;
    for (const double t : {0.0, 0.5, 1.0}) {
      std::vector<double> row;
      for (const double a : angles)
        row.push_back(t * (offset_um + 3.0 * std::cos(2 * a * M_PI / 180)));
      values.push_back(row);
    }
    const fs::path f = d / (name + ".csv");
    common::ThermalDtvTable(95.7, {0.0, 0.5, 1.0}, angles, values).write(f);
    return f;
  };
  const std::string stop = "judder --quiet --set 'Stop/Initial speed=300' "
                           "--set 'Output/Write analysis=false' --dtvT ";
  Result r = run_command_line(stop + q(table("big", 5000)) + " --output " + q(d / "big"),
                              "third_probe/dtvT_big");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "big.csv: DTV_T reaches 5003 um, beyond any thermal thickness change");
  r = run_command_line(stop + q(table("thermal", 30)) + " --output " + q(d / "thermal"),
                       "third_probe/dtvT_thermal");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("DTV_T reaches"), std::string::npos) << r.log;
}

// An empty .prm printed its "sets no parameter" warning twice (the file is read twice).
TEST(ThirdProbe, AnEmptyParameterFileWarnsOnce) {
  const fs::path d = fresh("empty_prm");
  std::ofstream(d / "empty.prm") << "# nothing set\n";
  const Result r = run_command_line(
      "judder " + q(d / "empty.prm") +
          " --quiet --set 'Stop/Initial speed=300' --set 'Output/Write analysis=false' --output " +
          q(d / "out"),
      "third_probe/empty_prm");
  EXPECT_EQ(r.status, 0) << r.log;
  const std::string w = "sets no parameter";
  const auto first = r.log.find(w);
  ASSERT_NE(first, std::string::npos) << r.log;
  EXPECT_EQ(r.log.find(w, first + 1), std::string::npos) << r.log;
}

// mesh at Refinement factor 16 ran 69 s without a line (4.7 million cells, 825 MB written): the
// mesher now says what it builds and writes, by phase, with the elapsed time (and nothing with
// --quiet).
TEST(ThirdProbe, TheMesherReportsItsPhases) {
  const fs::path d = fresh("mesh_phases");
  Result r = run_command_line("mesh --output " + q(d / "loud"), "third_probe/mesh_loud");
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[mesh] building the hex mesh, up to ");
  EXPECT_HAS(r.log, " hexahedra, ");
  EXPECT_HAS(r.log, "nodes built; writing disc.msh, disc.vtu, disc_boundary.vtu (elapsed ");
  EXPECT_HAS(r.log, "[mesh] written (elapsed ");
  r = run_command_line("mesh --quiet --output " + q(d / "quiet"), "third_probe/mesh_quiet");
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("[mesh]"), std::string::npos) << r.log;
}

// ------------------------------------------------------------------ found by the fourth probe
// Geometry/L3 = 0.5 m (its declared maximum) made the start-up integrate at 5e-11 s steps: after
// 600 s it had not begun the stop. The integration now has a work limit (2e5 steps, and 2e5 per
// simulated second beyond them; the paper's stop takes 2600 per second) and past it an error
// that names the state limiting the step and the settings behind it.
TEST(ThirdProbe, AModelTooStiffToIntegrateIsAnErrorNamingWhatLimitsTheStep) {
  const fs::path d = fresh("stiff_L3");
  Result r = run_command_line("judder --quiet --set 'Stop/Initial speed=300' --set "
                              "'Geometry/L3=0.5' --set 'Output/Write analysis=false' --output " +
                                  q(d / "out"),
                              "third_probe/stiff_L3");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "judder: the start-up run (Stop/Start-up revolutions at the initial speed) "
                    "took ");
  EXPECT_HAS(r.log, "The step size is set by omega_i");
  EXPECT_FALSE(fs::exists(d / "out"));
  // The back-plate friction's regularisation at its declared minimum: the same.
  expect_judder_error("stiff_coulomb",
                      "--set 'Friction/Coulomb regularisation velocity=1e-8' "
                      "--set 'Output/Write analysis=false'",
                      "Friction/Coulomb regularisation velocity; check those settings");
}

// Messages that named the wrong setting or none: the disc stopping within a revolution blamed
// the (paper's) inertia for a piston area of 1 m^2, 500 bar or a 2 rpm stop; a pulling contact
// at a piston area of 1e-6 m^2 named only the line pressure; Analysis/Max gap = 1e-6 rev spoke of
// dropouts where there were none; mesh accepted pads beyond the disc.
TEST(ThirdProbe, MessagesNameEverySettingBehindTheirCause) {
  expect_judder_error("area1", "--set 'Brake/Piston area=1'", "against a brake torque of up to ");
  expect_judder_error("area1_named", "--set 'Brake/Piston area=1'",
                      "x Brake/Piston area = 1 m^2 x Brake/Effective radius = 95.7 mm)");
  expect_judder_error("area_min",
                      "--set 'Brake/Piston area=1e-6' --set 'Output/Write analysis=false'",
                      "x Brake/Piston area = 1e-06 m^2 (4.5 N): reduce the DTV amplitude or "
                      "raise the line pressure or the piston area");
  expect_judder_error("max_gap", "--set 'Analysis/Max gap=1e-6'",
                      "Analysis/Max gap = 1e-06 rev counts any longer interval between samples as "
                      "a dropout: raise Analysis/Max gap above ");
  const fs::path d = fresh("mesh_pads");
  const Result r =
      run_command_line("mesh --quiet --set 'Brake/Pad outer radius=200' --output " + q(d / "out"),
                       "third_probe/mesh_pads");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Brake/Pad inner radius = 66 mm, Pad outer radius = 200 mm: the pads must run "
                    "on the friction ring [");
  EXPECT_FALSE(fs::exists(d / "out"));
}

// ------------------------------------------------------------------- found by the fifth probe
// A UTF-16 file's error message ended at the first NUL byte of its column name ("utf16.csv:2,
// column '\xff\xfea" and nothing more): the names are escaped where the message is built.
TEST(ThirdProbe, AUtf16FileGetsAWholeMessage) {
  const fs::path d = fresh("utf16");
  {
    const std::string text = "angle_deg,radius_mm,inner_um,outer_um\n0,95.7,1,1\n";
    std::ofstream f(d / "utf16.csv", std::ios::binary);
    f << '\xff' << '\xfe';
    for (const char c : text)
      f << c << '\0';
  }
  const Result r = run_command_line("judder --quiet --set 'Stop/Initial speed=300' --dtv " +
                                        q(d / "utf16.csv") + " --output " + q(d / "out"),
                                    "third_probe/utf16");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "utf16.csv:");
  EXPECT_HAS(r.log, "\\x00");
  // The message goes on after the escaped column name: what is wrong and what was expected.
  const auto col = r.log.find("column '");
  ASSERT_NE(col, std::string::npos) << r.log;
  const auto close = r.log.find("'", col + 8);
  ASSERT_NE(close, std::string::npos) << r.log;
  EXPECT_GT(r.log.size(), close + 10) << r.log;
}

// A path (or a parameter file's free text) holding a byte that is not UTF-8 made every command
// fail with "internal error: [json.exception.type_error.316] invalid UTF-8 byte" when it wrote
// its summary.json, after the whole computation; parameters.json held the raw byte (not JSON).
// Both now write the byte as U+FFFD and stay valid JSON.
TEST(ThirdProbe, APathThatIsNotUtf8IsRecordedInValidJson) {
  const fs::path d = fresh("not_utf8");
  const fs::path sub = d / "bad\xff";
  fs::create_directories(sub);
  write_dtv0(sub / "dtv0.csv", 95.7, 1.0);
  const Result r = run_command_line("judder --quiet --set 'Stop/Initial speed=300' --set "
                                    "'Output/Write analysis=false' --dtv " +
                                        q(sub / "dtv0.csv") + " --output " + q(d / "out"),
                                    "third_probe/not_utf8");
  ASSERT_EQ(r.status, 0) << r.log;
  int recorded = 0;
  for (const char* file : {"summary.json", "parameters.json", "timeseries.meta.json"}) {
    std::ifstream in(d / "out" / file);
    ASSERT_TRUE(in.good()) << file;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NO_THROW((void)nlohmann::json::parse(text)) << file;
    // U+FFFD escaped (the parameter writer) or as its UTF-8 bytes (nlohmann's writer).
    recorded += text.find("bad\\ufffd") != std::string::npos ||
                text.find("bad\xef\xbf\xbd") != std::string::npos;
  }
  EXPECT_GE(recorded, 1);
}

// ------------------------------------------------------------------ found by the fifth probe
// Contact stiffnesses in their declared ranges (Pad-caliper 1e12, Disc-pad 1e10 N/m) ran to exit 0
// with brake torques up to 3453 N m at 45 bar, four times what the friction law can transmit at
// that clamp load (851 N m), and a stop of 2.8 s instead of 6.4 s. The mean torque while the
// disc turns is now bounded by 1.5 x mu_max x 2 x P_b x s x R_e (physical_validity.h; 2.04 times
// it on this 300 rpm stop); the default stop (0.81 times) runs without a word.
TEST(ThirdProbe, ABrakeTorqueBeyondWhatThePadsCanTransmitIsOutsideTheModelsValidity) {
  expect_judder_error("stiff_torque",
                      "--set 'Caliper/Pad-caliper stiffness=1e12' --set 'Caliper/Disc-pad "
                      "stiffness=1e10' --set 'Output/Write analysis=false'",
                      "times the most the pads can transmit, mu_max = ");
  expect_judder_error("stiff_torque_named",
                      "--set 'Caliper/Pad-caliper stiffness=1e12' --set 'Caliper/Disc-pad "
                      "stiffness=1e10' --set 'Output/Write analysis=false'",
                      "Pad-caliper stiffness = 1e+12");
  const fs::path d = fresh("torque_default");
  const Result ok = run_command_line("judder --quiet --set 'Stop/Initial speed=300' --set "
                                     "'Output/Write analysis=false' --output " +
                                         q(d / "out"),
                                     "third_probe/torque_default");
  EXPECT_EQ(ok.status, 0) << ok.log;
  EXPECT_EQ(ok.log.find("warning"), std::string::npos) << ok.log;
  // Pad-caliper 1e11 with Disc-pad 1e9 N/m: 1.24 times the bound, within the margin: a warning.
  const fs::path w = fresh("torque_warned");
  const Result warned = run_command_line(
      "judder --quiet --set 'Stop/Initial speed=300' --set 'Caliper/Pad-caliper stiffness=1e11' "
      "--set 'Caliper/Disc-pad stiffness=1e9' --set 'Output/Write analysis=false' --output " +
          q(w / "out"),
      "third_probe/torque_warned");
  EXPECT_EQ(warned.status, 0) << warned.log;
  EXPECT_HAS(warned.log, "the pads' normal forces exceed the clamp load (the caliper "
                         "self-energises)");
}

// Stop/Standstill speed = 0 (its declared minimum) simulated the whole Maximum duration, 30 s,
// down to 3e-186 rpm ("stop NOT ended"); Standstill speed 5 rpm above Analysis/Stop speed 1 rpm
// made the run say stopped and the figures not. Both are refused up front, naming the entries;
// a constant mu (which reaches 0 rpm) keeps Standstill speed = 0.
TEST(ThirdProbe, AStandstillTheStopNeverReachesOrTheAnalysisNeverSeesIsNamed) {
  expect_judder_error("standstill_0", "--set 'Stop/Standstill speed=0'",
                      "Stop/Standstill speed = 0 rpm is never reached: the magic formula's mu "
                      "-> 0 at zero slip");
  expect_judder_error("standstill_5", "--set 'Stop/Standstill speed=5'",
                      "Stop/Standstill speed = 5 rpm is above Analysis/Stop speed = 1 rpm");
  for (const auto& [name, extra] : std::vector<std::pair<std::string, std::string>>{
           {"standstill_5_no_analysis",
            "--set 'Stop/Standstill speed=5' --set 'Output/Write analysis=false'"},
           {"standstill_5_analysis_5",
            "--set 'Stop/Standstill speed=5' --set 'Analysis/Stop speed=5'"},
           {"standstill_0_constant",
            "--set 'Stop/Standstill speed=0' --set 'Friction/Disc-pad model=constant' "
            "--set 'Output/Write analysis=false'"}}) {
    const fs::path d = fresh(name);
    const Result r = run_command_line("judder --quiet --set 'Stop/Initial speed=300' " + extra +
                                          " --output " + q(d / "out"),
                                      "third_probe/" + name);
    EXPECT_EQ(r.status, 0) << name << ": " << r.log;
  }
}

// Pad inner radius 100 mm, outer 90 mm: "Brake/Effective radius = 95 mm: expected between Brake/
// Pad inner radius = 100 mm and Brake/Pad outer radius = 90 mm" (95 is between them) from mesh and
// judder. The reversed pad radii are named first.
TEST(ThirdProbe, ReversedPadRadiiAreNamedNotTheEffectiveRadius) {
  const std::string pads = "--set 'Brake/Pad inner radius=100' --set 'Brake/Pad outer radius=90' "
                           "--set 'Brake/Effective radius=95'";
  expect_judder_error("pads_reversed", pads,
                      "Brake/Pad inner radius = 100 mm: expected below Brake/Pad outer radius = "
                      "90 mm");
  const fs::path d = fresh("pads_reversed_mesh");
  const Result r =
      run_command_line("mesh " + q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm") +
                           " " + pads + " --output " + q(d / "out"),
                       "third_probe/pads_reversed_mesh");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Brake/Pad inner radius = 100 mm: expected below Brake/Pad outer radius");
  EXPECT_FALSE(fs::exists(d / "out"));
}

// Pads to the disc's very edge (Pad outer radius 128 mm on the 128 mm disc, or 127.9 mm) were
// meshed without a word, then refused by the thermal stage's pad grid: the mesh's rim is a
// polygon inside the circle. The mesher now refuses a pad beyond the polygon, naming its radius
// and the divisions, and meshes one inside it.
TEST(ThirdProbe, PadsBeyondTheMeshedRimArePlacedOrRefusedByTheMesher) {
  const fs::path prm = fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm";
  for (const char* r_o : {"128", "127.9"}) {
    const fs::path d = fresh(std::string("pad_edge_") + r_o);
    const Result r = run_command_line("mesh " + q(prm) + " --set 'Brake/Pad outer radius=" + r_o +
                                          "' --output " + q(d / "out"),
                                      "third_probe/pad_edge_" + std::string(r_o));
    EXPECT_EQ(r.status, 2) << r.log;
    EXPECT_HAS(r.log, std::string("Brake/Pad outer radius = ") + r_o +
                          " mm reaches beyond the meshed friction face: its rim is a polygon");
    EXPECT_FALSE(fs::exists(d / "out"));
  }
}

// A run's DTV0 file in mm (values 1000 times too small): the judder warned about
// "Excitation/DTV0 file = '<output>/inputs/dtv0.csv'", the run's own copy, not the case's
// Inputs/DTV0 file the user gave.
TEST(ThirdProbe, ARunsDtv0WarningsNameTheCasesFile) {
  const fs::path d = fresh("run_dtv_mm");
  write_dtv0(d / "in_mm.csv", 95.7, 1e-3);
  const Result r =
      run_command_line("run --quiet" +
                           short_case_args({{"Inputs/DTV0 file", (d / "in_mm.csv").string()},
                                            {"Chain/Coupling", "none"}}) +
                           " --output " + q(d / "out"),
                       "third_probe/run_dtv_mm");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "warning: Inputs/DTV0 file = '" + (d / "in_mm.csv").string() + "': DTV0 is ");
  EXPECT_EQ(r.log.find("inputs/dtv0.csv'"), std::string::npos) << r.log;
}
