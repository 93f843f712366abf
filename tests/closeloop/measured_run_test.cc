// The reader of the measured-run format brake-dyno-run/1: every validation rule of
// ../shared/spec/measured-run-format.md has a test here that asserts both the failure and that
// the message names the file, the line (CSV) and the column or key.
#include "closeloop/measured_run.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using closeloop::AngleSource;
using closeloop::MeasuredRun;

namespace {

const char* spec_run_json = R"({
  "format": "brake-dyno-run/1",
  "name": "stop-45bar-1200rpm",
  "description": "free text",
  "initial_speed_rpm": 1200.0,
  "line_pressure_bar": 45.0,
  "initial_disc_temperature_C": 50.0,
  "ambient_temperature_C": 25.0,
  "inertia_kgm2": 34.0,
  "sample_rate_Hz": 2000.0,
  "thermocouples": [
    {"channel": "temp_inner_C", "face": "inner", "radius_mm": 95.7, "angle_deg": 0.0},
    {"channel": "temp_outer_C", "face": "outer", "radius_mm": 95.7, "angle_deg": 0.0}
  ],
  "displacement_sensors": [
    {"channel": "disp_inner_2_um", "face": "inner", "radius_mm": 95.7,  "angle_deg": 90.0},
    {"channel": "disp_outer_2_um", "face": "outer", "radius_mm": 95.7,  "angle_deg": 90.0}
  ]
}
)";

// A decelerating disc: n(t) = 1200 - 200 t rpm, a(t) = 30 + 6 (1200 t - 100 t^2) deg.
double speed_at(double t) {
  return 1200.0 - 200.0 * t;
}
double angle_at(double t) {
  return 30.0 + 6.0 * (1200.0 * t - 100.0 * t * t);
}

std::string channels_csv(std::size_t n = 400, bool with_angle = true) {
  std::ostringstream os;
  os.precision(12);
  os << "# synthetic test run\n";
  os << "time_s,speed_rpm,pressure_bar,torque_Nm" << (with_angle ? ",angle_deg" : "")
     << ",caliper_accel_ms2,temp_inner_C,temp_outer_C,disp_inner_2_um,disp_outer_2_um\n";
  for (std::size_t k = 0; k < n; ++k) {
    // Jittered instants (+-0.1 ms about k / 2 kHz): accepted, the spec allows jitter.
    const double t = k * 5e-4 + (k % 3 == 1 ? 1e-4 : 0.0);
    os << t << "," << speed_at(t) << "," << 45 + std::sin(80 * M_PI * t) << ","
       << 600 + 50 * std::sin(80 * M_PI * t);
    if (with_angle)
      os << "," << std::fmod(angle_at(t), 360.0);
    os << ",0.01," << 50 + 10 * t << "," << 50 + 9 * t << "," << 1.5e1 << "," << 2.0e+1 << "\n";
  }
  return os.str();
}

std::string dtv0_csv(int n_angles = 12) {
  std::ostringstream os;
  os << "# angle_deg, radius_mm, inner_um, outer_um\nangle_deg,radius_mm,inner_um,outer_um\n";
  for (int i = 0; i < n_angles; ++i) {
    const double a = 360.0 * i / n_angles;
    os << a << ",95.7," << 20 * std::cos(2 * a * M_PI / 180) << ","
       << 20 * std::cos(2 * a * M_PI / 180) << "\n";
  }
  return os.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A valid run folder per test (unique name), optionally with one file replaced.
fs::path make_run(const std::string& json = spec_run_json,
                  const std::string& channels = channels_csv(),
                  const std::string& dtv0 = dtv0_csv()) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "measured_run" / info->name();
  fs::remove_all(dir);
  write(dir / "run.json", json);
  write(dir / "channels.csv", channels);
  write(dir / "dtv0.csv", dtv0);
  return dir;
}

// Runs the reader, expects an InputError and returns its message.
std::string read_error(const fs::path& dir) {
  try {
    (void)MeasuredRun::read(dir);
  } catch (const common::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "reading " << dir << " did not fail";
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

// channels.csv with data line `line` (1-based file line) replaced.
std::string with_line(const std::string& text, std::size_t line, const std::string& content) {
  std::istringstream is(text);
  std::ostringstream os;
  std::size_t k = 0;
  for (std::string l; std::getline(is, l);)
    os << (++k == line ? content : l) << "\n";
  return os.str();
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}
bool any_contains(const std::vector<std::string>& v, const std::string& part) {
  for (const auto& s : v)
    if (contains(s, part))
      return true;
  return false;
}

} // namespace

TEST(MeasuredRunReader, ReadsTheSpecExampleWithoutWarnings) {
  const MeasuredRun run = MeasuredRun::read(make_run());
  const auto& c = run.conditions();
  EXPECT_EQ(c.name, "stop-45bar-1200rpm");
  EXPECT_DOUBLE_EQ(c.initial_speed_rpm, 1200.0);
  EXPECT_DOUBLE_EQ(c.line_pressure_bar, 45.0);
  EXPECT_DOUBLE_EQ(c.initial_disc_temperature_C, 50.0);
  EXPECT_DOUBLE_EQ(c.inertia_kgm2, 34.0);
  ASSERT_EQ(c.thermocouples.size(), 2u);
  ASSERT_EQ(c.displacement_sensors.size(), 2u);
  EXPECT_EQ(c.displacement_sensors[1].face, "outer");
  EXPECT_DOUBLE_EQ(c.displacement_sensors[1].angle_deg, 90.0);
  // The channels are a 0.2 s excerpt of the stop (1200 -> 1160 rpm at 45 bar): the one warning
  // is that the stop is incomplete.
  ASSERT_EQ(run.warnings().size(), 1u) << run.warnings().front();
  EXPECT_TRUE(any_contains(run.warnings(), "the stop is incomplete"));
  EXPECT_TRUE(run.filled_defaults().empty()) << run.filled_defaults().front();
  EXPECT_EQ(run.channels().n_samples(), 400u);
  EXPECT_TRUE(run.dtv0().is_measured());
  EXPECT_NEAR(run.dtv0().dtv_um(0.0, 95.7), 40.0 - 0.0, 1e-9); // inner + outer minus mean 0
  EXPECT_EQ(run.dtv0_rows().size(), 12u);
}

TEST(MeasuredRunReader, MissingRequiredFileIsAnErrorNamingTheFile) {
  for (const char* f : {"run.json", "channels.csv", "dtv0.csv"}) {
    const fs::path dir = make_run();
    fs::remove(dir / f);
    const std::string msg = read_error(dir);
    EXPECT_TRUE(contains(msg, f) && contains(msg, "missing")) << msg;
  }
}

TEST(MeasuredRunReader, MissingRequiredKeyIsAnErrorNamingTheKey) {
  for (const std::string key :
       {"format", "initial_speed_rpm", "line_pressure_bar", "initial_disc_temperature_C"}) {
    std::string json = spec_run_json;
    json = std::regex_replace(json, std::regex("\"" + key + "\": [^,]*,"), "");
    const std::string msg = read_error(make_run(json));
    EXPECT_TRUE(contains(msg, "run.json") && contains(msg, "'" + key + "'") &&
                contains(msg, "missing"))
        << key << ": " << msg;
  }
}

TEST(MeasuredRunReader, WrongFormatIsAnErrorNamingKeyAndValue) {
  const std::string msg =
      read_error(make_run(replace(spec_run_json, "brake-dyno-run/1", "brake-dyno-run/2")));
  EXPECT_TRUE(contains(msg, "run.json") && contains(msg, "'format'") &&
              contains(msg, "brake-dyno-run/2"))
      << msg;
}

TEST(MeasuredRunReader, NonNumericKeyValueIsAnErrorNamingTheKey) {
  const std::string msg = read_error(make_run(
      replace(spec_run_json, "\"line_pressure_bar\": 45.0", "\"line_pressure_bar\": \"45 bar\"")));
  EXPECT_TRUE(contains(msg, "'line_pressure_bar'") && contains(msg, "number")) << msg;
}

TEST(MeasuredRunReader, NegativeLinePressureInRunJsonIsAnError) {
  const std::string msg = read_error(make_run(
      replace(spec_run_json, "\"line_pressure_bar\": 45.0", "\"line_pressure_bar\": -45")));
  EXPECT_TRUE(contains(msg, "'line_pressure_bar'") && contains(msg, "-45")) << msg;
}

TEST(MeasuredRunReader, InvalidJsonIsAnErrorNamingFileAndLine) {
  const std::string msg = read_error(
      make_run(replace(spec_run_json, "\"name\": \"stop-45bar-1200rpm\",", "\"name\" \"x\",")));
  EXPECT_TRUE(contains(msg, "run.json") && contains(msg, "line 3")) << msg;
}

TEST(MeasuredRunReader, BadSensorEntryIsAnErrorNamingItsKeyPath) {
  const std::string msg = read_error(make_run(
      replace(spec_run_json, "\"face\": \"outer\", \"radius_mm\": 95.7, \"angle_deg\": 0.0",
              "\"face\": \"top\", \"radius_mm\": 95.7, \"angle_deg\": 0.0")));
  EXPECT_TRUE(contains(msg, "thermocouples[1].face") && contains(msg, "top")) << msg;
}

TEST(MeasuredRunReader, UnknownKeysAreWarningsNotErrors) {
  std::string json = replace(spec_run_json, "\"name\":", "\"operator\": \"J. Doe\", \"name\":");
  json = replace(json, "\"radius_mm\": 95.7,  \"angle_deg\": 90.0}",
                 "\"radius_mm\": 95.7,  \"angle_deg\": 90.0, \"gain\": 1.0}");
  const MeasuredRun run = MeasuredRun::read(make_run(json));
  EXPECT_TRUE(any_contains(run.warnings(), "unknown key 'operator'"));
  EXPECT_TRUE(any_contains(run.warnings(), "unknown key 'displacement_sensors[0].gain'"));
}

TEST(MeasuredRunReader, OptionalKeysAreFilledFromThePaperRigAndListed) {
  const std::string json = R"({"format": "brake-dyno-run/1", "initial_speed_rpm": 1000,
    "line_pressure_bar": 30, "initial_disc_temperature_C": 40})";
  const MeasuredRun run = MeasuredRun::read(make_run(json));
  const auto& f = run.filled_defaults();
  EXPECT_TRUE(any_contains(f, "inertia_kgm2 = 34"));
  EXPECT_TRUE(any_contains(f, "ambient_temperature_C = 25"));
  EXPECT_TRUE(any_contains(f, "sample_rate_Hz"));
  // Rate estimated from time_s (median interval 0.5 ms), not assumed.
  EXPECT_NEAR(run.conditions().sample_rate_Hz, 2000.0, 1e-6);
  // Sensor channels present in channels.csv but not described: placed at the rig's positions.
  EXPECT_EQ(run.conditions().thermocouples.size(), 2u);
  EXPECT_EQ(run.conditions().displacement_sensors.size(), 2u);
  EXPECT_TRUE(any_contains(f, "disp_outer_2_um: not described in run.json"));
  EXPECT_EQ(run.conditions().name, "OptionalKeysAreFilledFromThePaperRigAndListed");
}

TEST(MeasuredRunReader, MissingRequiredColumnIsAnErrorNamingFileAndColumn) {
  for (const std::string col : {"time_s", "speed_rpm", "pressure_bar", "torque_Nm"}) {
    // Drop the column from header and rows.
    std::istringstream is(channels_csv(20));
    std::ostringstream os;
    std::size_t j_drop = std::string::npos;
    for (std::string l; std::getline(is, l);) {
      if (l[0] == '#') {
        os << l << "\n";
        continue;
      }
      std::vector<std::string> f;
      std::istringstream ls(l);
      for (std::string x; std::getline(ls, x, ',');)
        f.push_back(x);
      if (j_drop == std::string::npos)
        for (std::size_t j = 0; j < f.size(); ++j)
          if (f[j] == col)
            j_drop = j;
      for (std::size_t j = 0, w = 0; j < f.size(); ++j)
        if (j != j_drop)
          os << (w++ ? "," : "") << f[j];
      os << "\n";
    }
    const std::string msg = read_error(make_run(spec_run_json, os.str()));
    EXPECT_TRUE(contains(msg, "channels.csv") && contains(msg, "'" + col + "'") &&
                contains(msg, "missing"))
        << col << ": " << msg;
  }
}

TEST(MeasuredRunReader, NonNumericValueIsAnErrorNamingLineAndColumn) {
  const std::string msg = read_error(make_run(
      spec_run_json, with_line(channels_csv(20), 5, "0.0015,1199,45,abc,1,0,50,50,15,20")));
  EXPECT_TRUE(contains(msg, "channels.csv:5") && contains(msg, "'torque_Nm'") &&
              contains(msg, "abc"))
      << msg;
}

TEST(MeasuredRunReader, NonIncreasingTimeIsAnErrorNamingTheLine) {
  // Line 5 is the 3rd data row (t = 1 ms); giving it t = 0.5 ms repeats the previous time.
  const std::string msg = read_error(make_run(
      spec_run_json, with_line(channels_csv(20), 5, "0.0005,1199,45,600,1,0,50,50,15,20")));
  EXPECT_TRUE(contains(msg, "channels.csv:5") && contains(msg, "'time_s'") &&
              contains(msg, "strictly increasing"))
      << msg;
  const std::string back = read_error(make_run(
      spec_run_json, with_line(channels_csv(20), 6, "0.0001,1199,45,600,1,0,50,50,15,20")));
  EXPECT_TRUE(contains(back, "channels.csv:6") && contains(back, "'time_s'")) << back;
}

TEST(MeasuredRunReader, MissingTimeIsAnError) {
  const std::string msg = read_error(
      make_run(spec_run_json, with_line(channels_csv(20), 7, ",1199,45,600,1,0,50,50,15,20")));
  EXPECT_TRUE(contains(msg, "channels.csv:7") && contains(msg, "'time_s'")) << msg;
}

TEST(MeasuredRunReader, NegativeSpeedOrPressureIsAnErrorNamingLineAndColumn) {
  const std::string s = read_error(make_run(
      spec_run_json, with_line(channels_csv(20), 8, "0.0027,-0.2,45,600,1,0,50,50,15,20")));
  EXPECT_TRUE(contains(s, "channels.csv:8") && contains(s, "'speed_rpm'") && contains(s, "-0.2"))
      << s;
  const std::string p = read_error(make_run(
      spec_run_json, with_line(channels_csv(20), 8, "0.0027,1190,-1e-3,600,1,0,50,50,15,20")));
  EXPECT_TRUE(contains(p, "channels.csv:8") && contains(p, "'pressure_bar'")) << p;
}

TEST(MeasuredRunReader, ChannelAngleOutsideZeroTo360IsAnError) {
  for (const char* bad : {"360", "-0.5", "725"}) {
    const std::string msg = read_error(make_run(
        spec_run_json, with_line(channels_csv(20), 8,
                                 std::string("0.0027,1190,45,600,") + bad + ",0,50,50,15,20")));
    EXPECT_TRUE(contains(msg, "channels.csv:8") && contains(msg, "'angle_deg'") &&
                contains(msg, "[0, 360)"))
        << bad << ": " << msg;
  }
}

TEST(MeasuredRunReader, DuplicateColumnIsAnErrorNamingIt) {
  const std::string msg = read_error(
      make_run(spec_run_json, replace(channels_csv(20), "temp_outer_C", "temp_inner_C")));
  EXPECT_TRUE(contains(msg, "channels.csv:2") && contains(msg, "duplicate column 'temp_inner_C'"))
      << msg;
  const std::string d =
      read_error(make_run(spec_run_json, channels_csv(20),
                          replace(dtv0_csv(), "inner_um,outer_um", "inner_um,inner_um")));
  EXPECT_TRUE(contains(d, "dtv0.csv:2") && contains(d, "duplicate column 'inner_um'")) << d;
}

TEST(MeasuredRunReader, Dtv0AngleOutsideZeroTo360IsAnErrorNamingLine) {
  const std::string msg = read_error(
      make_run(spec_run_json, channels_csv(20), replace(dtv0_csv(), "\n0,95.7", "\n360,95.7")));
  EXPECT_TRUE(contains(msg, "dtv0.csv:3") && contains(msg, "'angle_deg'") && contains(msg, "360"))
      << msg;
}

TEST(MeasuredRunReader, Dtv0WithFewerThanEightAnglesIsAnError) {
  const std::string msg = read_error(make_run(spec_run_json, channels_csv(20), dtv0_csv(7)));
  EXPECT_TRUE(contains(msg, "dtv0.csv") && contains(msg, "7 angles") && contains(msg, "at least 8"))
      << msg;
}

TEST(MeasuredRunReader, Dtv0MissingColumnOrNonNumericIsAnError) {
  const std::string c = read_error(make_run(
      spec_run_json, channels_csv(20), replace(dtv0_csv(), "inner_um,outer_um", "inner_um,outer")));
  EXPECT_TRUE(contains(c, "dtv0.csv") && contains(c, "'outer_um'")) << c;
  const std::string v = read_error(
      make_run(spec_run_json, channels_csv(20), replace(dtv0_csv(), "\n0,95.7,20", "\n0,95.7,x")));
  EXPECT_TRUE(contains(v, "dtv0.csv:3") && contains(v, "'inner_um'")) << v;
}

TEST(MeasuredRunReader, ChannelNamedInRunJsonButMissingIsAWarningAndIgnored) {
  const std::string json = replace(
      spec_run_json, "]\n}", ",\n {\"channel\": \"disp_inner_3_um\", \"face\": \"inner\"}]\n}");
  const MeasuredRun run = MeasuredRun::read(make_run(json));
  EXPECT_TRUE(any_contains(run.warnings(), "'disp_inner_3_um', which is missing"));
  EXPECT_EQ(run.conditions().displacement_sensors.size(), 2u);
}

TEST(MeasuredRunReader, DropoutsAreKeptAsNaN) {
  std::string ch = channels_csv(20);
  ch = with_line(ch, 6, "0.002,1199.6,,600,nan,NaN,50,50,15,20");
  const MeasuredRun run = MeasuredRun::read(make_run(spec_run_json, ch));
  EXPECT_TRUE(std::isnan(run.channels().values("pressure_bar")[3]));
  EXPECT_TRUE(std::isnan(run.channels().values("angle_deg")[3]));
  EXPECT_TRUE(std::isnan(run.channels().values("caliper_accel_ms2")[3]));
  EXPECT_DOUBLE_EQ(run.channels().values("torque_Nm")[3], 600.0);
  // The angle over the dropout still follows the disc (shared out along the speed integral).
  EXPECT_NEAR(run.disc_angle_deg()[3], angle_at(0.002), 1e-3);
  EXPECT_TRUE(any_contains(run.missing_information(), "pressure_bar: 5 % of the samples missing"));
}

TEST(MeasuredRunReader, EncoderAngleIsUnwrappedEvenWhenSampledBelowHalfATurn) {
  // 400 samples at 2 kHz: 3.6 deg per sample; and the same disc sampled every 31 ms
  // (> half a turn at 1200 rpm): the speed integral decides the number of whole turns.
  for (const double dt : {5e-4, 31e-3}) {
    std::ostringstream os;
    os.precision(12);
    os << "time_s,speed_rpm,pressure_bar,torque_Nm,angle_deg\n";
    for (int k = 0; k < 150; ++k) {
      const double t = k * dt;
      os << t << "," << speed_at(t) << ",45,600," << std::fmod(angle_at(t), 360.0) << "\n";
    }
    const MeasuredRun run = MeasuredRun::read(make_run(spec_run_json, os.str()));
    EXPECT_EQ(run.angle_source(), AngleSource::encoder);
    double worst = 0;
    for (int k = 0; k < 150; ++k)
      worst = std::max(worst, std::abs(run.disc_angle_deg()[k] - angle_at(k * dt)));
    EXPECT_LT(worst, 1e-6) << "dt = " << dt;
  }
}

TEST(MeasuredRunReader, AngleFromInitialAngleIntegratesTheSpeed) {
  const std::string json = replace(spec_run_json, "\"sample_rate_Hz\": 2000.0,",
                                   "\"sample_rate_Hz\": 2000.0, \"disc_angle_at_t0_deg\": 30,");
  const MeasuredRun run = MeasuredRun::read(make_run(json, channels_csv(400, false)));
  EXPECT_EQ(run.angle_source(), AngleSource::initial_angle);
  // Trapezoids integrate the linear speed exactly.
  const auto& t = run.channels().time_s();
  for (std::size_t k = 0; k < t.size(); k += 37)
    EXPECT_NEAR(run.disc_angle_deg()[k], angle_at(t[k]), 1e-6);
  EXPECT_TRUE(any_contains(run.missing_information(), "from disc_angle_at_t0_deg"));
  // A sensor at rig angle 90 deg sees a(t) - 90.
  EXPECT_NEAR(run.disc_angle_seen_by(90.0)[10], run.disc_angle_deg()[10] - 90.0, 1e-12);
}

TEST(MeasuredRunReader, WithoutAnyAngleThePhaseIsFlaggedAsEstimated) {
  const MeasuredRun run = MeasuredRun::read(make_run(spec_run_json, channels_csv(50, false)));
  EXPECT_EQ(run.angle_source(), AngleSource::unknown);
  EXPECT_TRUE(any_contains(run.warnings(), "must be estimated"));
  EXPECT_TRUE(any_contains(run.missing_information(), "phase unknown"));
  EXPECT_TRUE(contains(closeloop::to_string(run.angle_source()), "estimated"));
}

TEST(MeasuredRunReader, RunWithoutTemperaturesOrDisplacementsReadsAndSaysWhatIsMissing) {
  std::ostringstream os;
  os << "time_s,speed_rpm,pressure_bar,torque_Nm\n";
  for (int k = 0; k < 20; ++k)
    os << k * 5e-4 << "," << speed_at(k * 5e-4) << ",45,600\n";
  const std::string json = R"({"format": "brake-dyno-run/1", "initial_speed_rpm": 1200,
    "line_pressure_bar": 45, "initial_disc_temperature_C": 50, "disc_angle_at_t0_deg": 0})";
  const MeasuredRun run = MeasuredRun::read(make_run(json, os.str()));
  EXPECT_FALSE(run.has_temperatures());
  EXPECT_FALSE(run.has_displacements());
  const auto m = run.missing_information();
  EXPECT_TRUE(any_contains(m, "no thermocouple channels"));
  EXPECT_TRUE(any_contains(m, "no displacement sensor channels"));
  EXPECT_TRUE(any_contains(m, "no caliper_accel_ms2"));
}

TEST(MeasuredRunReader, UnknownColumnsAreKeptWithAWarning) {
  const MeasuredRun run = MeasuredRun::read(
      make_run(spec_run_json, replace(channels_csv(20), "caliper_accel_ms2", "hub_temp_K")));
  EXPECT_TRUE(run.channels().has("hub_temp_K"));
  EXPECT_TRUE(any_contains(run.warnings(), "'hub_temp_K' is not a channel of the format"));
}

TEST(MeasuredRunWriter, WriteThenReadGivesTheSameRun) {
  const MeasuredRun a = MeasuredRun::read(make_run());
  const fs::path out = fs::path(BRAKE_TEST_TMP) / "measured_run" / "written";
  fs::remove_all(out);
  a.write(out, 12);
  const MeasuredRun b = MeasuredRun::read(out);
  ASSERT_EQ(b.warnings().size(), 1u); // the excerpt's "stop is incomplete", nothing else
  EXPECT_TRUE(any_contains(b.warnings(), "the stop is incomplete"));
  EXPECT_EQ(b.conditions().name, a.conditions().name);
  EXPECT_EQ(b.conditions().displacement_sensors.size(), 2u);
  ASSERT_EQ(b.channels().names(), a.channels().names());
  for (const auto& n : a.channels().names())
    for (std::size_t k = 0; k < a.channels().n_samples(); ++k)
      EXPECT_NEAR(b.channels().values(n)[k], a.channels().values(n)[k],
                  1e-10 * (1 + std::abs(a.channels().values(n)[k])));
  EXPECT_EQ(b.dtv0_rows(), a.dtv0_rows());
  // No temporary file left behind (atomic output).
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(MeasuredRunReader, ShippedSyntheticExampleRunReadsCleanly) {
  const MeasuredRun run = MeasuredRun::read(fs::path(BRAKE_SOURCE_DIR) / "closeloop" / "examples" /
                                            "synthetic-stop-45bar-1200rpm");
  EXPECT_TRUE(run.warnings().empty()) << run.warnings().front();
  EXPECT_EQ(run.angle_source(), AngleSource::encoder);
  EXPECT_DOUBLE_EQ(run.conditions().sample_rate_Hz, 1000.0);
  EXPECT_TRUE(run.has_displacements());
  // The paper rig's two thermocouples, from the synth's thermal surrogate (since 6b4097b).
  EXPECT_TRUE(run.has_temperatures());
  // 6.40 s stop + 0.5 s tail at 1 kHz.
  EXPECT_NEAR(run.channels().time_s().back(), 6.905, 2e-3);
  // The disc turned 1200 rpm -> 0 in 6.4 s: roughly 60 revolutions.
  EXPECT_GT(run.disc_angle_deg().back() / 360.0, 50.0);
  EXPECT_LT(run.disc_angle_deg().back() / 360.0, 80.0);
}
