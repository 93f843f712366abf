// Measured runs and synth settings a hostile-input probe found accepted silently or refused with
// the wrong cause (docs/hardening.md): a declared start temperature the thermocouples contradict
// (or either in K or F), a sensor off the friction ring, a sensor named by a required channel, a
// dtv0.csv that is zero, in mm or with its radii in metres, close-loop's reader warnings that
// never reached its results, and synth settings that make a run the reader must refuse.
#include "closeloop/measured_run.h"
#include "closeloop/run_requirements.h"
#include "closeloop_test_support.h"
#include "common/errors.h"
#include "common/stop_conditions.h"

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

const std::string run_json = closeloop_test::small_stop_json("probe3");

fs::path make_run(const std::string& name,
                  const std::string& json = run_json,
                  const std::string& ch = small_stop_channels(),
                  const std::string& dtv0 = closeloop_test::uniform_dtv0()) {
  const fs::path d = closeloop_test::write_run_folder(
      fs::path(BRAKE_TEST_TMP) / "probe3_input_checks" / name, json, ch);
  std::ofstream(d / "dtv0.csv") << dtv0;
  return d;
}

// dtv0.csv rows at `radii` (in the file's unit), inner = a + b sin(2 phi), outer = a - b sin(phi)
// [um], scaled by `scale`.
std::string dtv0(const std::vector<double>& radii, double scale, bool zero = false) {
  std::ostringstream os;
  os.precision(12);
  os << "angle_deg,radius_mm,inner_um,outer_um\n";
  for (const double r : radii)
    for (int a = 0; a < 360; a += 10) {
      const double phi = a * M_PI / 180.0;
      const double inner = zero ? 0.0 : scale * (20.0 + 5.0 * std::sin(2 * phi));
      const double outer = zero ? 0.0 : scale * (-20.0 + 3.0 * std::sin(phi));
      os << a << "," << r << "," << inner << "," << outer << "\n";
    }
  return os.str();
}

} // namespace

// ------------------------------------------------------------ the declared start temperature
// The thermocouples read the soaked disc at the application: a declaration 350 K away, one in
// kelvin or Fahrenheit, or a thermocouple channel in either, is an error naming both values and
// files (before: no word, then "not explained" with an excess of thousands).
TEST(Probe3MeasuredRun, AStartTemperatureTheThermocouplesContradictIsAnErrorWithAUnitHint) {
  // Consistent: 50 C declared, 50 C read (the surface warming by 20 K/s): no word.
  const MeasuredRun ok = MeasuredRun::read(make_run("temp_ok"));
  EXPECT_TRUE(ok.warnings().empty()) << closeloop_test::all(ok.warnings());

  std::string e =
      read_error(make_run("temp_contra", replace(run_json, "\"initial_disc_temperature_C\": 50.0",
                                                 "\"initial_disc_temperature_C\": 400.0")));
  EXPECT_HAS(e, "run.json: initial_disc_temperature_C = 400 C, but ");
  EXPECT_HAS(e, "channels.csv shows column 'temp_inner_C' at 50.08 C at the start (median of its "
                "first 0.01 s)");
  EXPECT_HAS(e, "349.92 K apart");
  EXPECT_HAS(e, "(both in C)");

  e = read_error(make_run("temp_kelvin", replace(run_json, "\"initial_disc_temperature_C\": 50.0",
                                                 "\"initial_disc_temperature_C\": 323.15")));
  EXPECT_HAS(e, "initial_disc_temperature_C = 323.15 C");
  EXPECT_HAS(e, "initial_disc_temperature_C in kelvin? (323.15 K = 50 C)");

  e = read_error(
      make_run("temp_F_declared", replace(run_json, "\"initial_disc_temperature_C\": 50.0",
                                          "\"initial_disc_temperature_C\": 122.0")));
  EXPECT_HAS(e, "initial_disc_temperature_C in degrees Fahrenheit? (122 F = 50 C)");

  e = read_error(make_run("temp_ch_kelvin", run_json, small_stop_channels(323.15)));
  EXPECT_HAS(e, "column 'temp_inner_C' in kelvin?");

  // A channel in F, 72 K from the declaration: below the 100 K of an error by distance, an
  // error by the unit it fits.
  e = read_error(make_run("temp_ch_F", run_json, small_stop_channels(122.0)));
  EXPECT_HAS(e, "column 'temp_inner_C' at 122.08 C");
  EXPECT_HAS(e, "column 'temp_inner_C' in degrees Fahrenheit?");

  // Moderately apart (45 K, no unit fits): a warning; the model starts from the declaration.
  const MeasuredRun warm =
      MeasuredRun::read(make_run("temp_warm", run_json, small_stop_channels(95.0)));
  ASSERT_EQ(warm.warnings().size(), 1u) << closeloop_test::all(warm.warnings());
  EXPECT_HAS(warm.warnings().front(), "initial_disc_temperature_C = 50 C, but ");
  EXPECT_HAS(warm.warnings().front(), "the thermal model starts from the declared value");
  EXPECT_DOUBLE_EQ(warm.conditions().initial_disc_temperature_C, 50.0);
  // 25 K apart (the surface's heating in the first 0.01 s, a soak's spread): no word.
  const MeasuredRun near =
      MeasuredRun::read(make_run("temp_near", run_json, small_stop_channels(75.0)));
  EXPECT_TRUE(near.warnings().empty()) << closeloop_test::all(near.warnings());
}

// --------------------------------------------------------------------- a sensor's channel name
// thermocouples[0].channel = "speed_rpm" used to fail as "channel 'speed_rpm' added twice".
TEST(Probe3MeasuredRun, ASensorWhoseChannelIsNotItsKindIsAnErrorNamingTheKey) {
  std::string e =
      read_error(make_run("tc_is_speed", replace(run_json, "\"channel\": \"temp_inner_C\"",
                                                 "\"channel\": \"speed_rpm\"")));
  EXPECT_HAS(e, "run.json: key 'thermocouples[0].channel': \"speed_rpm\" is a required channel "
                "of the format, not a sensor's");
  EXPECT_HAS(e, "temp_<name>_C");
  EXPECT_EQ(e.find("added twice"), std::string::npos) << e;

  std::string json = replace(run_json, "\"thermocouples\"", "\"displacement_sensors\"");
  e = read_error(make_run("disp_is_temp", json));
  EXPECT_HAS(e, "key 'displacement_sensors[0].channel': \"temp_inner_C\" is the channel of the "
                "other kind of sensor");
  EXPECT_HAS(e, "disp_<name>_um");

  e = read_error(make_run("tc_is_other", replace(run_json, "\"channel\": \"temp_inner_C\"",
                                                 "\"channel\": \"inner_temperature\"")));
  EXPECT_HAS(e, "key 'thermocouples[0].channel': \"inner_temperature\" is not a temperature "
                "channel");
}

// ------------------------------------------------------------------- radii and the friction ring
// The model computes a sensor's reading on the friction ring [Brake/Pad inner radius, Brake/Pad
// outer radius] = [66, 120] mm: a thermocouple at 10 m used to be accepted ("effect added").
TEST(Probe3MeasuredRun, ASensorOffTheFrictionRingIsAnErrorAndOneBesideItAWarning) {
  const common::BrakeGeometry brake; // the paper's: pads 66-120 mm
  const auto radius = [&](const std::string& r) {
    return replace(run_json, "\"radius_mm\": 95.7", "\"radius_mm\": " + r);
  };
  const auto check = [&](const fs::path& d) {
    return closeloop::check_radii_against_friction_ring(MeasuredRun::read(d), d, brake);
  };
  EXPECT_TRUE(check(make_run("ring_ok")).empty());

  const auto error = [&](const fs::path& d) {
    try {
      (void)check(d);
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << d << " passed";
    return std::string();
  };
  std::string e = error(make_run("ring_10m", radius("10000")));
  EXPECT_HAS(e, "run.json: key 'thermocouples[0].radius_mm' = 10000 mm (thermocouple "
                "'temp_inner_C') is 9880 mm outside the friction ring [66, 120] mm (Brake/Pad "
                "inner radius, Brake/Pad outer radius), more than the 20 mm");
  e = error(make_run("ring_metres", radius("0.0957")));
  EXPECT_HAS(e, "inside the friction ring");
  EXPECT_HAS(e, "radius_mm in metres? (0.0957 m = 95.7 mm)");
  // 5 mm beyond the pads (the disc's rim): a warning naming the key.
  const auto w = check(make_run("ring_rim", radius("125")));
  ASSERT_EQ(w.size(), 1u) << closeloop_test::all(w);
  EXPECT_HAS(w.front(), "key 'thermocouples[0].radius_mm' = 125 mm");
  EXPECT_HAS(w.front(), "5 mm outside the friction ring");
  // The ring is the model's: the same sensor inside a larger brake's pads passes.
  common::BrakeGeometry larger = brake;
  larger.pad_outer_radius_mm = 130;
  const fs::path rim = make_run("ring_rim2", radius("125"));
  EXPECT_TRUE(
      closeloop::check_radii_against_friction_ring(MeasuredRun::read(rim), rim, larger).empty());
}

// ---------------------------------------------------------------------------------- dtv0.csv
// A zero DTV0, one in mm in the *_um columns, rings in metres: warnings naming the file (the
// run can still be fitted).
TEST(Probe3MeasuredRun, AZeroOrMillimetreDtv0AndRingsInMetresGetWarnings) {
  const common::BrakeGeometry brake;
  const MeasuredRun ok = MeasuredRun::read(
      make_run("dtv_ok", run_json, small_stop_channels(), dtv0({80, 95.7, 115}, 1.0)));
  EXPECT_TRUE(ok.warnings().empty()) << closeloop_test::all(ok.warnings());

  const MeasuredRun zero = MeasuredRun::read(
      make_run("dtv_zero", run_json, small_stop_channels(), dtv0({80, 95.7, 115}, 1.0, true)));
  ASSERT_EQ(zero.warnings().size(), 1u) << closeloop_test::all(zero.warnings());
  EXPECT_HAS(zero.warnings().front(), "dtv0.csv: zero DTV0");
  EXPECT_HAS(zero.warnings().front(), "of its 3 radii (every value 0)");
  EXPECT_HAS(zero.warnings().front(), "nothing excites the judder");

  // A pure axial run-out (inner = -outer: the disc wobbles, its thickness is constant).
  std::string wobble = "angle_deg,radius_mm,inner_um,outer_um\n";
  for (int a = 0; a < 360; a += 30)
    wobble += std::to_string(a) + ",95.7," + std::to_string(30 * std::cos(a * M_PI / 180)) + "," +
              std::to_string(-30 * std::cos(a * M_PI / 180)) + "\n";
  const MeasuredRun axial =
      MeasuredRun::read(make_run("dtv_axial", run_json, small_stop_channels(), wobble));
  ASSERT_EQ(axial.warnings().size(), 1u) << closeloop_test::all(axial.warnings());
  EXPECT_HAS(axial.warnings().front(), "zero DTV0");
  EXPECT_HAS(axial.warnings().front(), "(largest run-out 30 um, inner = -outer)");

  const MeasuredRun mm = MeasuredRun::read(
      make_run("dtv_mm", run_json, small_stop_channels(), dtv0({80, 95.7, 115}, 1e-3)));
  ASSERT_EQ(mm.warnings().size(), 1u) << closeloop_test::all(mm.warnings());
  EXPECT_HAS(mm.warnings().front(), "dtv0.csv: the largest run-out is 0.0249");
  EXPECT_HAS(mm.warnings().front(), "millimetres? (x 1000: 24.9");

  const fs::path m =
      make_run("dtv_metres", run_json, small_stop_channels(), dtv0({0.08, 0.0957, 0.115}, 1.0));
  const MeasuredRun metres = MeasuredRun::read(m);
  EXPECT_TRUE(metres.warnings().empty()) << closeloop_test::all(metres.warnings());
  const auto w = closeloop::check_radii_against_friction_ring(metres, m, brake);
  ASSERT_EQ(w.size(), 3u) << closeloop_test::all(w);
  EXPECT_HAS(w[0], "dtv0.csv: the ring at radius_mm = 0.08 is 65.92 mm inside the friction ring");
  EXPECT_HAS(w[0], "radius_mm in metres? (0.08 m = 80 mm)");
}

// ------------------------------------------------------------------------ close-loop's results
// The reader's warnings reach report.md and summary.json, and stderr with --quiet (before:
// suppressed by --quiet, never in the results: notes = []).
TEST(Probe3Commands, CloseLoopRecordsTheReadersWarningsAndPrintsThemWithQuiet) {
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "probe3_input_checks" / "quiet";
  fs::remove_all(dir);
  const fs::path run = dir / "run";
  auto r = closeloop_test::synth_small_run(run, "probe3-quiet-synth");
  ASSERT_EQ(r.status, 0) << r.output;
  // An unknown key: a reader warning.
  closeloop_test::edit_run_json(run, [](nlohmann::json& j) { j["operator"] = "night shift"; });
  const fs::path out = dir / "loop";
  r = closeloop_test::close_loop_fast(run, out, "probe3-quiet-loop");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_HAS(r.output,
             "[close-loop] warning: " + (run / "run.json").string() + ": unknown key 'operator'");
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  ASSERT_TRUE(s.contains("input_warnings")) << s.dump();
  ASSERT_EQ(s["input_warnings"].size(), 1u) << s["input_warnings"].dump();
  EXPECT_HAS(s["input_warnings"][0].get<std::string>(), "unknown key 'operator' ignored");
  EXPECT_EQ(s["runs"][0]["input_warnings"].size(), 1u);
  const std::string md = closeloop_test::slurp(out / "report.md");
  EXPECT_HAS(md, "## Input warnings");
  EXPECT_HAS(md, "unknown key 'operator' ignored");
}

// ------------------------------------------------------------------------------ synth settings
// Settings that make a run the reader must refuse are named (before: an error about the staging
// folder's channels.csv, run.json or units).
TEST(Probe3Commands, SynthNamesTheSettingThatMakesAnUnreadableRun) {
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "probe3_input_checks" / "synth";
  fs::create_directories(dir);
  const fs::path out = dir / "run";
  const std::string stop = " --quiet --set 'Stop/Initial speed=300' --set 'Measured run/Model "
                           "output rate=4000' --output " +
                           out.string();
  fs::remove_all(out);
  auto r = run_exe("synth --set 'Measured run/Digits=4'" + stop, "probe3-synth-digits");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Measured run/Digits = 4 significant digits cannot hold time_s");
  EXPECT_HAS(r.output, "needs at least 5 digits");
  EXPECT_EQ(r.output.find(".tmp"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));

  r = run_exe("synth --set 'Measured run/Sample rate=1'" + stop, "probe3-synth-rate");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Measured run/Sample rate = 1 Hz is below the 50 Hz");
  EXPECT_FALSE(fs::exists(out));

  r = run_exe("synth --set 'Measured run/Noise/Speed=1000'" + stop, "probe3-synth-noise");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Measured run/Noise/Speed = 1000 rpm swamps the speed");
  EXPECT_FALSE(fs::exists(out));

  // Dropouts/Rate = 1000 /s of 5 ms each (the default length) at 2 kHz: 1 - exp(-1000 x 5.02 ms)
  // = 99.3 % of every channel NaN, which the reader only warned about (a gap-ridden record).
  r = run_exe("synth --set 'Measured run/Dropouts/Rate=1000'" + stop, "probe3-synth-dropouts");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Measured run/Dropouts/Rate = 1000 1/s with Mean length = 0.005 s at "
                       "Sample rate 2000 Hz loses about 99.3 % of every channel");
  EXPECT_FALSE(fs::exists(out));

  r = run_exe("synth --set 'Measured run/Run-out radii=80, 5000'" + stop, "probe3-synth-radii");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Measured run/Run-out radii: radius 5000 mm is more than 20 mm "
                       "outside the friction ring [66, 120] mm");
  EXPECT_FALSE(fs::exists(out));

  // A run that passes these checks but not the reader: the reader's error, blamed on the synth
  // settings and naming the run folder, not the staging one (a pressure transducer gain of 2
  // against the declared line pressure).
  r = run_exe("synth --set 'Effects/Transducer gain offset/Pressure gain=2'" + stop,
              "probe3-synth-readback");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "the run synth would write to " + out.string() +
                           " fails the measured-run reader because of the synth settings");
  EXPECT_HAS(r.output, (out / "run.json").string() + ": line_pressure_bar = 45 bar, but " +
                           (out / "channels.csv").string() + " shows pressure_bar");
  EXPECT_EQ(r.output.find(".tmp"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));

  // A reader warning on the run written names the run folder, not the staging one (dropouts at
  // 50 /s of 5 ms: about 22 % of each channel lost, beyond what the reader takes for dropouts).
  r = run_exe("synth --set 'Measured run/Dropouts/Rate=50'" + stop, "probe3-synth-dropouts50");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_HAS(r.output, "[synth] reader: warning: " + (out / "channels.csv").string());
  EXPECT_EQ(r.output.find(".tmp"), std::string::npos) << r.output;
}

// ------------------------------------------------------------------ found by the fourth probe
// Channels that show no brake application (pressure 0 throughout) or no brake torque while the
// disc stops ran to a verdict without a word; a 0.5 s hole in time_s likewise; a hexadecimal
// number was read as decimal; CR-only line ends read as one header line ("duplicate column").
TEST(Probe4MeasuredRun, ChannelsThatShowNoBrakingOrLostRowsAreNamed) {
  const std::string ch = small_stop_channels();
  std::string zero_p, zero_m;
  {
    std::istringstream in(ch);
    std::string line;
    std::getline(in, line);
    zero_p = zero_m = line + "\n";
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::istringstream ls(line);
      for (std::string x; std::getline(ls, x, ',');)
        f.push_back(x);
      zero_p += f[0] + "," + f[1] + ",0," + f[3] + "," + f[4] + "\n";
      zero_m += f[0] + "," + f[1] + "," + f[2] + ",0," + f[4] + "\n";
    }
  }
  std::string e = read_error(make_run("p4_pressure_zero", run_json, zero_p));
  EXPECT_HAS(e, "channels.csv: column 'pressure_bar' reads at most 0 bar (its 99th percentile)");
  EXPECT_HAS(e, "declares line_pressure_bar = 40 bar: the record shows no brake application");
  e = read_error(make_run("p4_torque_zero", run_json, zero_m));
  EXPECT_HAS(e, "column 'torque_Nm': the disc slows from 585.6 rpm"); // (its first 0.1 s)
  EXPECT_HAS(e, "the record shows no brake torque");

  // Rows 301-549 (t = 0.6 ... 1.098 s) deleted: a 0.5 s hole at the record's 2 ms interval.
  std::string holed;
  {
    std::istringstream in(ch);
    std::string line;
    for (int k = 0; std::getline(in, line); ++k)
      if (k < 301 || k > 549)
        holed += line + "\n";
  }
  const MeasuredRun h = MeasuredRun::read(make_run("p4_time_gap", run_json, holed));
  ASSERT_EQ(h.warnings().size(), 1u) << closeloop_test::all(h.warnings());
  EXPECT_HAS(h.warnings().front(), "channels.csv, column 'time_s': a gap of 0.5 s between line ");
  EXPECT_HAS(h.warnings().front(), "about 249 samples missing");

  e = read_error(make_run("p4_hex", run_json, replace(ch, "\n0.06,582,", "\n0.06,0x246,")));
  EXPECT_HAS(e, "column 'speed_rpm': '0x246' is not a number");

  std::string cr = ch;
  std::replace(cr.begin(), cr.end(), '\n', '\r');
  e = read_error(make_run("p4_cr_only", run_json, cr));
  EXPECT_HAS(e, "channels.csv:1: carriage returns (CR) without line feeds inside the line");

  std::string long_field = replace(ch, "\n0.06,582,", "\n0.06," + std::string(100000, '7') + "x,");
  e = read_error(make_run("p4_long_field", run_json, long_field));
  EXPECT_HAS(e, "...' (100001 characters) is not a number");
  EXPECT_LT(e.size(), 1000u);
}

// run.json's name: 100 000 characters ran the whole fit, then the figure script failed on a
// raster overflow; a terminal escape (ESC[31m) and a NUL reached stderr and report.md raw.
TEST(Probe4MeasuredRun, ARunNameTooLongIsRefusedAndControlCharactersAreEscaped) {
  std::string e = read_error(make_run(
      "p4_name_long", replace(run_json, "\"probe3\"", "\"" + std::string(100000, 'a') + "\"")));
  EXPECT_HAS(e, "run.json: key 'name': 100000 characters; expected a run's label of at most 200");
  // Characters, not bytes: 200 x U+00DC (400 bytes) is a legal name, 201 is not.
  std::string u200;
  for (int k = 0; k < 200; ++k)
    u200 += "\xc3\x9c";
  EXPECT_NO_THROW(MeasuredRun::read(
      make_run("p5_name_200", replace(run_json, "\"probe3\"", "\"" + u200 + "\""))));
  e = read_error(
      make_run("p5_name_201", replace(run_json, "\"probe3\"", "\"" + u200 + "\xc3\x9c\"")));
  EXPECT_HAS(e, "key 'name': 201 characters");
  const MeasuredRun r = MeasuredRun::read(
      make_run("p4_name_ctrl", replace(run_json, "\"probe3\"", "\"a\\u0000b\\u001b[31mred\"")));
  EXPECT_EQ(r.conditions().name, "a\\x00b\\x1b[31mred");
  ASSERT_EQ(r.warnings().size(), 1u) << closeloop_test::all(r.warnings());
  EXPECT_HAS(r.warnings().front(), "key 'name': control characters or bytes that are not UTF-8");
}

// A measured DTV0 of 10 mm peak-to-peak fitted to a verdict with simulated pressures from -0.3
// to 200 bar at 45 bar.
TEST(Probe4MeasuredRun, ADtv0BeyondAnyDiscIsAnError) {
  // inner = outer = 600 sin(2 phi) um: run-outs the reader takes (at most 5000 um), a thickness
  // variation of 1200 sin(2 phi) um.
  std::string big = "angle_deg,radius_mm,inner_um,outer_um\n";
  for (const double r : {80.0, 95.7, 115.0})
    for (int a = 0; a < 360; a += 10) {
      const double v = 600 * std::sin(2 * a * M_PI / 180);
      big += std::to_string(a) + "," + std::to_string(r) + "," + std::to_string(v) + "," +
             std::to_string(v) + "\n";
    }
  const std::string e = read_error(make_run("p4_dtv_huge", run_json, small_stop_channels(), big));
  EXPECT_HAS(e, "dtv0.csv: DTV0 is 2363.5"); // (4 x 600 sin 80 deg: the 10 deg samples)
  EXPECT_HAS(e, "beyond any brake disc's thickness variation (at most 1000 um");
}

// close-loop --set "Stop/Line pressure=30" was not used (the run's run.json sets the stop) but
// recorded in the results' parameters; synth --sensors with temperatures in kelvin was blamed on
// the synth settings; an error message echoed a Latin-1 header byte and a terminal escape raw.
TEST(Probe4Commands, SettingsThatWouldNotApplyAndForeignBytesAreNamed) {
  const fs::path run = make_run("p4_cmd_run");
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "probe3_input_checks" / "p4_cmd";
  fs::remove_all(dir);
  auto r = run_exe("close-loop " + run.string() + " --fast --quiet --output " +
                       (dir / "loop").string() + " --set 'Stop/Line pressure=30'",
                   "p4-cl-set");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "--set 'Stop/Line pressure=30': close-loop takes Stop/Line pressure from "
                       "each measured run's run.json (line_pressure_bar)");
  EXPECT_FALSE(fs::exists(dir / "loop"));

  fs::create_directories(dir);
  {
    std::ofstream f(dir / "kelvin.csv");
    f << "time_s,temp_inner_C,temp_outer_C\n";
    for (int k = 0; k <= 20; ++k)
      f << 0.1 * k << ',' << 323.15 + k << ',' << 323.15 + k << '\n';
  }
  r = run_exe("synth --quiet --set 'Stop/Initial speed=300' --sensors " +
                  (dir / "kelvin.csv").string() + " --output " + (dir / "synth").string(),
              "p4-synth-kelvin");
  // (323 deg C is a temperature a disc reaches: only the declared start tells kelvin, which the
  // reader of the run compares; its message now names the --sensors table as a cause.)
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "or the --sensors table " + (dir / "kelvin.csv").string());
  EXPECT_HAS(r.output, "in kelvin?");
  EXPECT_FALSE(fs::exists(dir / "synth"));
  {
    std::ofstream f(dir / "hot.csv");
    f << "time_s,temp_inner_C,disp_inner_1_um\n";
    for (int k = 0; k <= 20; ++k)
      f << 0.1 * k << ',' << (k == 7 ? 5000.0 : 50.0 + k) << ",3\n";
  }
  r = run_exe("synth --quiet --set 'Stop/Initial speed=300' --sensors " +
                  (dir / "hot.csv").string() + " --output " + (dir / "synth").string(),
              "p4-synth-hot");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "hot.csv:9, column 'temp_inner_C': 5000 deg C, outside [-100, 1500] deg C");
  EXPECT_FALSE(fs::exists(dir / "synth"));

  const fs::path latin = make_run("p4_latin1", run_json,
                                  replace(small_stop_channels(), "torque_Nm,", "torque_N\xb7m,"));
  r = run_exe("close-loop " + latin.string() + " --fast --quiet --output " +
                  (dir / "loop-latin").string(),
              "p4-cl-latin1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "torque_N\\xb7m");
  EXPECT_EQ(r.output.find('\xb7'), std::string::npos) << r.output;
}
