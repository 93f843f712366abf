// The fifth hostile-input probe's findings on close-loop and the measured-run reader
// (docs/hardening.md): stop entries of the baseline parameter file and a --set of the rotating
// inertia that run.json replaced without a word, a declared inertia the brake torque
// contradicts five times, a pressure channel rising half way through the stop blamed on the
// speed's unit, and a run's name with Markdown characters or a right-to-left override that
// reached report.md (and stderr) raw.
#include "closeloop/measured_run.h"
#include "closeloop_test_support.h"
#include "common/errors.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using closeloop::MeasuredRun;
using closeloop_test::read_error;
using closeloop_test::replace;
using closeloop_test::run_exe;
using closeloop_test::small_stop_channels;

namespace {

// The stop of probe3_input_checks_test.cc with its inertia declared: 600 rpm -> 0 in 2 s at
// 40 bar and 500 N m. The reader's start speed is the median of the first 0.1 s, 585.6 rpm; to
// its standstill (5 % of it: 28.8 rpm at t = 1.904 s) the torque's impulse is 952 N m s, the
// angular speed lost (585.6 - 28.8) 2 pi / 60 = 58.31 rad/s: the inertia the stop implies is
// 16.327 kg m^2.
const std::string run_json = closeloop_test::small_stop_json("probe5", "16.3");

fs::path tmp(const std::string& name) {
  return fs::path(BRAKE_TEST_TMP) / "probe5_closeloop" / name;
}

fs::path make_run(const std::string& name,
                  const std::string& json = run_json,
                  const std::string& ch = small_stop_channels()) {
  return closeloop_test::write_run_folder(tmp(name), json, ch);
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = tmp(name);
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

} // namespace

// ------------------------------------------------ close-loop: settings run.json would replace
// The baseline file's Stop/Line pressure (Initial speed, Initial disc temperature) was replaced
// by run.json's and recorded in parameters.prm as given; so was --set "Stop/Rotating inertia"
// against a declared inertia_kgm2. Each is refused before any fit, naming the file or --set,
// the entry and the run.json key (the runs) that govern.
TEST(Probe5Commands, StopEntriesTheRunsGovernAreRefusedFromTheBaselineFileAndSet) {
  const fs::path run = make_run("cl_run");
  const fs::path out = tmp("cl_out");
  fs::remove_all(out);
  const auto loop = [&](const std::string& args, const std::string& log) {
    return run_exe("close-loop " + run.string() + " --fast --quiet --output " + out.string() +
                       " --set 'Close loop/Plots=false' " + args,
                   "probe5-" + log);
  };
  const fs::path p30 =
      write_file("cl_base_p30.prm", "subsection Stop\n  set Line pressure = 30\nend\n");
  auto r = loop(p30.string(), "base-p30");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "parameter file '" + p30.string() +
                           "' sets Stop/Line pressure = 30: close-loop takes Stop/Line pressure "
                           "from each measured run's run.json (line_pressure_bar), so the "
                           "file's value would not be used");
  EXPECT_HAS(r.output, "its default, 45, is accepted");

  // Two entries, in a .json baseline: both named.
  const fs::path v = write_file("cl_base_v.json", R"({"Stop": {"Initial speed": 900,
    "Initial disc temperature": 300}})");
  r = loop(v.string(), "base-v");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "sets Stop/Initial speed = 900: close-loop takes Stop/Initial speed from "
                       "each measured run's run.json (initial_speed_rpm); and Stop/Initial disc "
                       "temperature = 300: close-loop takes Stop/Initial disc temperature from "
                       "each measured run's run.json (initial_disc_temperature_C), so the "
                       "file's values would not be used");
  EXPECT_HAS(r.output, "(their defaults, 1200 and 50, are accepted)");
  // The probe's cl_base_v.prm: Initial speed = 1200 is the default (accepted, as close-loop's
  // own parameters.prm records it), the temperature is not.
  const fs::path temp = write_file("cl_base_T.prm", "subsection Stop\n  set Initial speed = 1200\n"
                                                    "  set Initial disc temperature = 300\nend\n");
  r = loop(temp.string(), "base-T");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "sets Stop/Initial disc temperature = 300: close-loop takes Stop/Initial "
                       "disc temperature from each measured run's run.json "
                       "(initial_disc_temperature_C), so the file's value");
  EXPECT_EQ(r.output.find("Stop/Initial speed"), std::string::npos) << r.output;

  // The rotating inertia against a declared inertia_kgm2, by --set and by the file.
  r = loop("--set 'Stop/Rotating inertia=100'", "set-inertia");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "--set 'Stop/Rotating inertia=100' sets Stop/Rotating inertia = 100 "
                       "kg m^2, but every run's run.json declares inertia_kgm2, which close-loop "
                       "uses instead ('probe5' (" +
                           run.string() + "): 16.3 kg m^2)");
  const fs::path inertia =
      write_file("cl_base_I.prm", "subsection Stop\n  set Rotating inertia = 100\nend\n");
  r = loop(inertia.string(), "base-inertia");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "parameter file '" + inertia.string() + "' sets Stop/Rotating inertia");

  // A campaign where one run declares it: the declaring run is named, and the others for which
  // the entry would be used.
  const fs::path undeclared =
      make_run("cl_run_undeclared", replace(replace(run_json, "  \"inertia_kgm2\": 16.3,\n", ""),
                                            "\"probe5\"", "\"other\""));
  r = run_exe("close-loop " + run.string() + " " + undeclared.string() +
                  " --fast --quiet --output " + out.string() + " --set 'Stop/Rotating inertia=16'",
              "probe5-set-inertia-campaign");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "but the run.json of 'probe5' (" + run.string() +
                           "): 16.3 kg m^2 declares inertia_kgm2, which close-loop uses for it "
                           "instead: the entry would be used only for the runs that do not "
                           "declare it ('other' (" +
                           undeclared.string() + "))");
  EXPECT_FALSE(fs::exists(out));
}

// -------------------------------------------------------- the declared inertia against torque
// inertia_kgm2 five times the rig's (the torque's impulse 0.2 times the angular momentum lost)
// passed the factor-10 check without a word and ran to "not explained: speed_balance_Nm trend".
// Beyond 25 % (drag, windage and the transducer's tolerance: MeasuredRun::inertia_warning_ratio)
// a warning names the declaration and the inertia the impulse implies.
TEST(Probe5MeasuredRun, ADeclaredInertiaTheBrakeTorqueContradictsGetsAWarning) {
  // 16.3 declared, 16.327 implied: no word.
  const MeasuredRun ok = MeasuredRun::read(make_run("inertia_ok"));
  EXPECT_TRUE(ok.warnings().empty()) << closeloop_test::all(ok.warnings());
  const auto declaring = [](const std::string& value) {
    return MeasuredRun::read(
        make_run("inertia_" + value,
                 replace(run_json, "\"inertia_kgm2\": 16.3", "\"inertia_kgm2\": " + value)));
  };
  // 20 % off either way: inside the rig's losses and the transducer's tolerance.
  for (const char* near : {"19.6", "13.6"}) {
    const MeasuredRun r = declaring(near);
    EXPECT_TRUE(r.warnings().empty()) << near << ": " << closeloop_test::all(r.warnings());
  }
  // Five times (the probe's run), and 30 % off either way.
  for (const char* far : {"81.6", "21.2", "12.6"}) {
    const MeasuredRun r = declaring(far);
    ASSERT_EQ(r.warnings().size(), 1u) << far << ": " << closeloop_test::all(r.warnings());
    EXPECT_HAS(r.warnings()[0], std::string("run.json: inertia_kgm2 = ") + far + " kg m^2, but ");
    EXPECT_HAS(r.warnings()[0], "channels.csv shows a brake torque whose impulse from 585.6 to "
                                "28.8 rpm (952 N m s in 1.904 s) implies a rotating inertia of "
                                "16.32710192 kg m^2");
    EXPECT_HAS(r.warnings()[0], "the model uses the declared value");
  }
  // Beyond a factor 10 it stays an error.
  EXPECT_HAS(read_error(make_run("inertia_x20", replace(run_json, "\"inertia_kgm2\": 16.3",
                                                        "\"inertia_kgm2\": 330"))),
             "within a factor 10");
  // An undeclared inertia is calibrated (the paper rig's 34 kg m^2 is its start): no warning.
  const MeasuredRun u = MeasuredRun::read(
      make_run("inertia_undeclared", replace(run_json, "  \"inertia_kgm2\": 16.3,\n", "")));
  EXPECT_TRUE(u.warnings().empty()) << closeloop_test::all(u.warnings());
}

// ------------------------------------------------------- a pressure channel that rises late
// pressure_bar zero for the first half of the record while the disc decelerates under its
// torque: the reader took the rise for the brake application, left the first half out as a
// pre-trigger part and blamed the start speed's unit ("74.5 rpm ... rad/s?").
TEST(Probe5MeasuredRun, APressureChannelRisingHalfWayThroughTheStopIsBlamedNotTheSpeed) {
  const std::string e = read_error(make_run("p_late", run_json, small_stop_channels(50.0, 1.0)));
  EXPECT_HAS(e, "channels.csv, column 'pressure_bar': it first reaches 50 % of its 99th "
                "percentile (40 bar) at time_s = 1 s (line 502)");
  EXPECT_HAS(e, "before that the disc already slows from 585.6 to 300 rpm under a brake torque "
                "(mean 500 N m, 50.02501251 % of the record's torque impulse)");
  EXPECT_HAS(e, "check pressure_bar");
  EXPECT_EQ(e.find("rad/s"), std::string::npos) << e;
  // A genuine pre-trigger part (the disc turning freely at its speed, 0.5 s before the
  // application) is still left out with a warning.
  std::ostringstream pre;
  pre.precision(12);
  pre << "time_s,speed_rpm,pressure_bar,torque_Nm,temp_inner_C\n";
  for (int k = 0; k * 0.002 <= 2.9 + 1e-12; ++k) {
    const double t = k * 0.002 - 0.5, n = std::max(0.0, 600.0 - 300.0 * std::max(t, 0.0));
    pre << t << "," << n << "," << (t >= 0 && n > 0 ? 40.0 : 0.2) << ","
        << (t >= 0 && n > 0 ? 500.0 : 2.0) << "," << 50.0 + 20.0 * std::clamp(t, 0.0, 2.0) << "\n";
  }
  const MeasuredRun r = MeasuredRun::read(make_run("pretrigger", run_json, pre.str()));
  ASSERT_EQ(r.warnings().size(), 1u) << closeloop_test::all(r.warnings());
  EXPECT_HAS(r.warnings()[0], "(a pre-trigger part) are left out");
}

// --------------------------------------------------------------------- the name in report.md
// A right-to-left override U+202E in run.json's name is escaped like a control character, with
// the reader's warning (before: raw, no warning).
TEST(Probe5MeasuredRun, ABidirectionalControlInTheNameIsEscapedWithAWarning) {
  const MeasuredRun r = MeasuredRun::read(
      make_run("name_bidi", replace(run_json, "\"probe5\"", "\"abc\\u202edcba\"")));
  EXPECT_EQ(r.conditions().name, "abc\\xe2\\x80\\xaedcba");
  ASSERT_EQ(r.warnings().size(), 1u) << closeloop_test::all(r.warnings());
  EXPECT_HAS(r.warnings()[0], "key 'name': control characters or bytes that are not UTF-8, shown "
                              "escaped (raw, a terminal escape or a bidirectional control");
}

// run.json's name 'a|b`c*d_<script>' gave report.md's run table row a cell more than its header
// (9 against 8) and opened a code span; the name with U+202E reached report.md raw.
TEST(Probe5Commands, ANameWithMarkdownOrBidiCharactersKeepsReportMdsTables) {
  const fs::path dir = tmp("name_md");
  fs::remove_all(dir);
  const fs::path run = dir / "run";
  auto r = closeloop_test::synth_small_run(run, "probe5-name-synth");
  ASSERT_EQ(r.status, 0) << r.output;
  closeloop_test::edit_run_json(run,
                                [](nlohmann::json& j) { j["name"] = "a|b`c*d_<script>\u202e!"; });
  const fs::path out = dir / "loop";
  r = closeloop_test::close_loop_fast(run, out, "probe5-name-loop");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("\u202e"), std::string::npos) << r.output;
  EXPECT_HAS(r.output, "a|b`c*d_<script>\\xe2\\x80\\xae!");
  const std::string md = closeloop_test::slurp(out / "report.md");
  EXPECT_EQ(md.find("\u202e"), std::string::npos);
  EXPECT_EQ(md.find("<script>"), std::string::npos);
  // Each table row has as many cells as its header: '|' not preceded by a backslash.
  std::istringstream lines(md);
  std::string line;
  std::size_t header_cells = 0, rows = 0;
  const auto cells = [](const std::string& l) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < l.size(); ++i)
      if (l[i] == '|' && (i == 0 || l[i - 1] != '\\'))
        ++n;
    return n;
  };
  std::string previous;
  while (std::getline(lines, line)) {
    if (line.rfind("|---", 0) == 0)
      header_cells = cells(previous);
    else if (line.rfind("| ", 0) == 0 && header_cells > 0) {
      EXPECT_EQ(cells(line), header_cells) << line;
      ++rows;
    } else if (line.rfind("|", 0) != 0)
      header_cells = 0;
    previous = line;
  }
  EXPECT_GT(rows, 5u);
  EXPECT_HAS(md, "| a\\|b\\`c\\*d\\_\\<script\\>\\\\xe2\\\\x80\\\\xae! | 300 |");
  EXPECT_HAS(md, "### a\\|b\\`c\\*d\\_\\<script\\>");
}

// An undeclared inertia the brake torque puts beyond the inertia calibration's box: the synth's
// 300 rpm run (the paper rig's 34.1 kg m^2) with inertia_kgm2 removed from run.json and the
// calibration started at Stop/Rotating inertia = 100 kg m^2: 0.34 times, which [0.5, 2] cannot
// reach. Before: no word (the fit put the difference on the friction curve). The warning reaches
// stderr with --quiet and summary.json's input_warnings.
TEST(Probe5Commands, AnUndeclaredInertiaTheCalibrationCannotReachIsNamed) {
  const fs::path dir = tmp("inertia_reach");
  fs::remove_all(dir);
  const fs::path run = dir / "run";
  auto r = closeloop_test::synth_small_run(run, "probe5-reach-synth");
  ASSERT_EQ(r.status, 0) << r.output;
  closeloop_test::edit_run_json(run, [](nlohmann::json& j) { j.erase("inertia_kgm2"); });
  const fs::path out = dir / "loop";
  r = closeloop_test::close_loop_fast(run, out, "probe5-reach-loop",
                                      "--set 'Stop/Rotating inertia=100'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_HAS(r.output, "[close-loop] warning: " + (run / "run.json").string() +
                           ": inertia_kgm2 is not declared, and the brake torque of the record "
                           "implies a rotating inertia of 3");
  EXPECT_HAS(r.output, "kg m^2 the inertia calibration starts from (Stop/Rotating inertia, "
                       "--set 'Stop/Rotating inertia=100')");
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  ASSERT_TRUE(s.contains("input_warnings")) << s.dump();
  EXPECT_HAS(s["input_warnings"].dump(), "outside the calibration's range [0.5, 2]");
}
