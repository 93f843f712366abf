// Tests of the shared file formats: CSV reader, dtv0.csv (FaceRunout), DTV_T table, mesh ids.
#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/face_runout.h"
#include "common/mesh_ids.h"
#include "common/thermal_dtv_table.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace {

fs::path tmp_dir(const std::string& name) {
  const fs::path d = fs::path(BRAKE_TEST_TMP) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// Expects an InputError whose message contains every fragment.
template <typename F>
void expect_input_error(F&& f, std::initializer_list<std::string> fragments) {
  try {
    f();
    FAIL() << "no InputError thrown";
  } catch (const common::InputError& e) {
    const std::string msg = e.what();
    for (const auto& frag : fragments)
      EXPECT_NE(msg.find(frag), std::string::npos)
          << "message '" << msg << "' lacks '" << frag << "'";
  }
}

std::string ring_csv(double radius, int n, double amp_inner, double amp_outer, int order = 2) {
  std::string s =
      "# angle_deg, radius_mm, inner_um, outer_um\nangle_deg,radius_mm,inner_um,outer_um\n";
  for (int k = 0; k < n; ++k) {
    const double a = 360.0 * k / n;
    s += common::cat(a, ",", radius, ",", amp_inner * std::cos(order * a * M_PI / 180), ",",
                     amp_outer * std::cos(order * a * M_PI / 180), "\n");
  }
  return s;
}

} // namespace

TEST(Csv, ReadsCommentsHeaderMissingValues) {
  const auto t = common::parse_csv("# c1\na,b\n1,2\n\n3,nan\n4,\n", "x.csv", {true, 1});
  ASSERT_EQ(t.n_rows(), 3u);
  EXPECT_EQ(t.comments.front(), "c1");
  EXPECT_DOUBLE_EQ(t.rows[0][1], 2.0);
  EXPECT_TRUE(std::isnan(t.rows[1][1]));
  EXPECT_TRUE(std::isnan(t.rows[2][1]));
  EXPECT_EQ(t.line_of_row[1], 5u);
}

TEST(Csv, AUtf8ByteOrderMarkBeforeTheHeaderIsNotPartOfTheFirstName) {
  // Spreadsheet exports write one; before, "required column 'angle_deg' is missing (columns:
  // angle_deg, ...)" showed the invisible character (found by a hostile-input probe).
  const auto t = common::parse_csv("\xEF\xBB\xBF"
                                   "angle_deg,b\n1,2\n",
                                   "x.csv", {true, 1});
  EXPECT_EQ(t.header.front(), "angle_deg");
  EXPECT_DOUBLE_EQ(t.column_values("angle_deg").front(), 1.0);
  // Only at the very start: a BOM inside a name stays an error-worthy byte.
  const auto u = common::parse_csv("a,\xEF\xBB\xBF"
                                   "b\n1,2\n",
                                   "x.csv", {true, 1});
  EXPECT_EQ(u.header.back(), "\xEF\xBB\xBF"
                             "b");
}

TEST(Csv, NonNumericValueNamesFileLineAndColumn) {
  expect_input_error([] { common::parse_csv("a,b\n1,2\n3,x\n", "f.csv"); },
                     {"f.csv:3", "column 'b'", "'x'"});
}

TEST(Csv, DuplicateColumnAndFieldCountAreErrors) {
  expect_input_error([] { common::parse_csv("a,a\n1,2\n", "f.csv"); }, {"duplicate column 'a'"});
  expect_input_error([] { common::parse_csv("a,b\n1\n", "f.csv"); }, {"f.csv:2", "1 fields"});
}

TEST(Csv, MissingValueIsAnErrorUnlessAllowed) {
  expect_input_error([] { common::parse_csv("a,b\n1,nan\n", "f.csv"); }, {"f.csv:2", "missing"});
}

TEST(Csv, WrittenTableStartsWithItsHeaderAndItsMetadataGoToTheSidecar) {
  const auto d = tmp_dir("sidecar");
  common::CsvMetadata meta({"what the rows are"}, {{"line_pressure_bar", 45.0}}, "x-format/1");
  common::write_csv(d / "t.csv", {"time_s", "p_bar"}, {{0, 1.5}, {0.5, std::nan("")}}, meta);
  std::ifstream in(d / "t.csv");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "time_s,p_bar");
  EXPECT_EQ(common::csv_sidecar_path(d / "t.csv"), d / "t.meta.json");
  const auto t = common::read_csv(d / "t.csv", {true, 1});
  EXPECT_TRUE(t.comments.empty());
  ASSERT_TRUE(t.meta.is_object());
  EXPECT_EQ(t.meta["format"], common::csv_meta_format);
  EXPECT_EQ(t.meta["table"], "t.csv");
  EXPECT_EQ(t.meta["table_format"], "x-format/1");
  EXPECT_EQ(t.meta["columns"], nlohmann::json({"time_s", "p_bar"}));
  EXPECT_EQ(t.meta["n_rows"], 2);
  EXPECT_EQ(t.meta["description"][0], "what the rows are");
  EXPECT_EQ(t.meta["properties"]["line_pressure_bar"], 45.0);
  EXPECT_TRUE(std::isnan(t.rows[1][1]));
  // A table without a sidecar reads with meta null; a sidecar that is not ours is an error.
  write_text(d / "plain.csv", "a,b\n1,2\n");
  EXPECT_TRUE(common::read_csv(d / "plain.csv").meta.is_null());
  write_text(d / "plain.meta.json", "{\"format\": \"other/1\"}");
  expect_input_error([&] { common::read_csv(d / "plain.csv"); },
                     {"plain.meta.json", "brake-judder-csv-meta/1", "other/1"});
  write_text(d / "plain.meta.json", "{\"format\": ");
  expect_input_error([&] { common::read_csv(d / "plain.csv"); }, {"plain.meta.json"});
}

TEST(Csv, NumbersAreWrittenAsPrintfsPercentGWithTheRequestedDigitsAndReadBackToThatPrecision) {
  // The writer formats with std::to_chars; the truth here is printf("%.*g") (the format the
  // tables have always had), over magnitudes, signs, subnormals, infinities and round-offs.
  std::vector<double> values = {0.0, -0.0, 1.0, -1.5, 0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 4.9e-324,
                                1.7976931348623157e308, 123456789012.0, 9.9999999995, 0.5,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(), 45.0, 1200.0, 6.5e-5};
  std::srand(11);
  for (int i = 0; i < 2000; ++i) {
    const double m = static_cast<double>(std::rand()) / RAND_MAX - 0.5;
    values.push_back(m * std::pow(10.0, std::rand() % 40 - 20));
  }
  const auto d = tmp_dir("number_format");
  for (const int digits : {1, 4, 9, 10, 12, 17}) {
    std::vector<std::vector<double>> rows;
    for (const double v : values)
      rows.push_back({v, -v});
    common::write_csv_table_only(d / "n.csv", {"a", "b"}, rows, digits);
    std::ifstream in(d / "n.csv");
    std::string line;
    std::getline(in, line);
    ASSERT_EQ(line, "a,b");
    for (const double v : values) {
      char a[64], b[64];
      std::snprintf(a, sizeof a, "%.*g", digits, v);
      std::snprintf(b, sizeof b, "%.*g", digits, -v);
      ASSERT_TRUE(std::getline(in, line));
      ASSERT_EQ(line, std::string(a) + "," + b) << "digits " << digits;
    }
    EXPECT_FALSE(std::getline(in, line)); // nothing after the last row
  }
  common::write_csv_table_only(d / "nan.csv", {"a"}, {{std::nan("")}}, 10);
  std::ifstream in(d / "nan.csv");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "a\nnan\n");
}

TEST(Csv, ColumnNamesNumpyWouldRenameAreRefusedByTheWriterAndMadePortable) {
  EXPECT_TRUE(common::is_portable_column_name("disp_inner_1_um"));
  for (const char* bad : {"", "pressure_bar:measured", "phi_6.5deg", "0", "a b", "a-b", "return"})
    EXPECT_FALSE(common::is_portable_column_name(bad)) << bad;
  EXPECT_EQ(common::portable_column_name("measured_temp-inner C"), "measured_temp_inner_C");
  EXPECT_EQ(common::portable_column_name("1st"), "c_1st");
  const auto d = tmp_dir("sidecar_names");
  EXPECT_THROW(common::write_csv(d / "t.csv", {"time_s", "a:b"}, {{0, 1}}, common::CsvMetadata()),
               std::logic_error);
}

TEST(AtomicFile, FailedWriteLeavesTheOldFileIntact) {
  const auto d = tmp_dir("atomic");
  const auto p = d / "out.csv";
  write_text(p, "old\n");
  EXPECT_THROW(common::write_file_atomically(p,
                                             [](std::ostream& o) {
                                               o << "half";
                                               throw std::runtime_error("interrupted");
                                             }),
               std::runtime_error);
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(FaceRunout, HarmonicDtvSplitsEvenlyAndHasThePeakToPeakAsked) {
  const auto f = common::FaceRunout::from_dtv_harmonics({{2, 45.0, 0.0}});
  EXPECT_NEAR(f.inner_um(0, 95.7), 22.5, 1e-12);
  EXPECT_NEAR(f.outer_um(0, 95.7), 22.5, 1e-12);
  EXPECT_NEAR(f.dtv_um(0, 95.7) - f.dtv_um(90, 95.7), 90.0, 1e-9);
  EXPECT_NEAR(f.dtv_um(45, 95.7), 0.0, 1e-9);
}

TEST(FaceRunout, ReadsMeasuredRingsAndInterpolatesPeriodicallyAndInRadius) {
  const auto d = tmp_dir("runout");
  std::string a = ring_csv(80.0, 36, 10.0, 10.0);
  std::string b = ring_csv(110.0, 36, 30.0, 30.0);
  b = b.substr(b.find('\n', b.find('\n') + 1) + 1); // drop comment + header of the second ring
  write_text(d / "dtv0.csv", a + b);
  const auto f = common::FaceRunout::read_csv(d / "dtv0.csv");
  ASSERT_EQ(f.radii_mm().size(), 2u);
  EXPECT_NEAR(f.inner_um(0, 80), 10.0, 1e-9);
  EXPECT_NEAR(f.inner_um(360, 80), 10.0, 1e-9);
  EXPECT_NEAR(f.inner_um(0, 95), 20.0, 1e-9);  // halfway in radius
  EXPECT_NEAR(f.inner_um(0, 150), 30.0, 1e-9); // held outside
  EXPECT_NEAR(f.mean_thickness_um(80), 0.0, 1e-9);
  // Between tabulated angles the interpolant is linear: 5 deg lies between 0 and 10 deg.
  const double expect = 0.5 * (10.0 + 10.0 * std::cos(20 * M_PI / 180));
  EXPECT_NEAR(f.inner_um(5, 80), expect, 1e-9);
  EXPECT_NEAR(f.inner_um(-355, 80), expect, 1e-9);
}

// The spectrum of a measured ring, against the closed form of a linear interpolant of M uniform
// samples of A cos(n phi): its order n has A sinc^2(pi n / M) (the triangle kernel's transform),
// its image M - n has A sinc^2(pi (M - n) / M); a non-uniform grid (a kink's own formula) is
// checked against a brute-force quadrature of the interpolant.
TEST(FaceRunout, StrongestOrderAboveAGivenOneIsTheInterpolantsExactFourierAmplitude) {
  const auto d = tmp_dir("runout_spectrum");
  const auto sinc2 = [](double x) { return std::pow(std::sin(x) / x, 2); };
  {
    std::string text = "angle_deg,radius_mm,inner_um,outer_um\n";
    for (int k = 0; k < 360; ++k) {
      const double phi = k * M_PI / 180;
      text += std::to_string(k) + ",95.7," + std::to_string(11.25 * std::cos(2 * phi)) + "," +
              std::to_string(11.25 * std::cos(2 * phi) + 5.0 * std::cos(40 * phi)) + "\n";
    }
    write_text(d / "o40.csv", text);
    const auto f = common::FaceRunout::read_csv(d / "o40.csv");
    const auto c = f.strongest_order_above(25);
    EXPECT_EQ(c.order, 40);
    EXPECT_FALSE(c.inboard);
    EXPECT_NEAR(c.radius_mm, 95.7, 1e-12);
    // 6 printed digits of the values: about 1e-6 um of rounding.
    EXPECT_NEAR(c.amplitude_um, 5.0 * sinc2(M_PI * 40 / 360), 1e-5);
    // Above 40: its image at 320 is the strongest.
    const auto image = f.strongest_order_above(40);
    EXPECT_EQ(image.order, 320);
    EXPECT_NEAR(image.amplitude_um, 5.0 * sinc2(M_PI * 320 / 360), 1e-5);
    // Nothing above 2 * 360 is looked at by default; an explicit bound is kept.
    EXPECT_EQ(f.strongest_order_above(720).order, 0);
    // Orders 26-39: none in a uniform grid's interpolant (its lines are 2, 40 and their images
    // 360 k +- 2, 360 k +- 40), only the values' printed rounding.
    EXPECT_LT(f.strongest_order_above(25, 39).amplitude_um, 1e-5);
  }
  {
    // A non-uniform grid: 13 angles, one gap of 60 deg; order 3 of 4 um.
    const std::vector<double> angles = {0, 20, 45, 60, 90, 100, 130, 170, 200, 230, 250, 280, 300};
    std::string text = "angle_deg,radius_mm,inner_um,outer_um\n";
    for (const double a : angles)
      text +=
          std::to_string(a) + ",80," + std::to_string(4.0 * std::cos(3 * a * M_PI / 180)) + ",0\n";
    write_text(d / "uneven.csv", text);
    const auto f = common::FaceRunout::read_csv(d / "uneven.csv");
    for (const int n : {3, 7, 11}) {
      double re = 0, im = 0;
      const int steps = 360000;
      for (int k = 0; k < steps; ++k) {
        const double a = (k + 0.5) * 360.0 / steps;
        re += f.inner_um(a, 80) * std::cos(n * a * M_PI / 180);
        im -= f.inner_um(a, 80) * std::sin(n * a * M_PI / 180);
      }
      const double brute = 2 * std::hypot(re, im) / steps;
      const auto c = f.strongest_order_above(n - 1, n);
      EXPECT_EQ(c.order, n);
      EXPECT_TRUE(c.inboard);
      EXPECT_NEAR(c.amplitude_um, brute, 1e-6 * 4.0) << "order " << n;
    }
  }
  EXPECT_EQ(common::FaceRunout::from_dtv_harmonics({{40, 5.0, 0.0}}).strongest_order_above(2).order,
            0)
      << "harmonics are checked by their declared orders, not here";
}

TEST(FaceRunout, BadFilesAreRejectedWithFileLineAndColumn) {
  const auto d = tmp_dir("runout_bad");
  write_text(d / "few.csv", ring_csv(95.7, 7, 1, 1));
  expect_input_error([&] { common::FaceRunout::read_csv(d / "few.csv"); },
                     {"7 angles", "at least 8"});
  std::string rows = ring_csv(95.7, 8, 1, 1);
  rows = rows.substr(rows.find('\n', rows.find('\n') + 1) + 1); // data rows only
  write_text(d / "angle.csv", "angle_deg,radius_mm,inner_um,outer_um\n360,95.7,1,1\n" + rows);
  expect_input_error([&] { common::FaceRunout::read_csv(d / "angle.csv"); },
                     {"angle.csv:2", "angle_deg", "outside [0, 360)"});
  write_text(d / "nan.csv", "angle_deg,radius_mm,inner_um,outer_um\n0,95.7,NaN,1\n");
  expect_input_error([&] { common::FaceRunout::read_csv(d / "nan.csv"); },
                     {"nan.csv:2", "inner_um"});
  write_text(d / "nocol.csv", "angle_deg,radius_mm,inner_um\n0,95.7,1\n");
  expect_input_error([&] { common::FaceRunout::read_csv(d / "nocol.csv"); }, {"outer_um"});
  expect_input_error([&] { common::FaceRunout::read_csv(d / "absent.csv"); }, {"absent.csv"});
}

TEST(ThermalDtvTable, RoundTripsAndInterpolatesBilinearlyAndPeriodically) {
  std::vector<double> angles;
  for (int j = 0; j <= 36; ++j)
    angles.push_back(10.0 * j);
  std::vector<double> times = {0.0, 1.0, 2.0};
  std::vector<std::vector<double>> v;
  for (double t : times) {
    std::vector<double> row;
    for (double a : angles)
      row.push_back(t * (1.0 + std::cos(2 * a * M_PI / 180)));
    v.push_back(row);
  }
  const common::ThermalDtvTable table(95.7, times, angles, v);
  const auto d = tmp_dir("dtvT");
  table.write(d / "dtvT.csv");
  const auto back = common::ThermalDtvTable::read(d / "dtvT.csv");
  EXPECT_EQ(back.n_times(), 3u);
  EXPECT_EQ(back.n_angles(), 37u);
  EXPECT_NEAR(back.value_um(1.5, 0.0), 3.0, 1e-8);
  EXPECT_NEAR(back.value_um(1.5, 720.0), 3.0, 1e-8);
  EXPECT_NEAR(back.value_um(5.0, 90.0), 0.0, 1e-8); // held after the last time
  EXPECT_NEAR(back.mean_um(2.0), 2.0, 2e-2);        // trapezoid mean of 1 + cos(2 phi)
  // The header is the first line, the angles are named phi_<deg>p<decimals>deg, the radius and
  // the exact angles are in the sidecar.
  std::ifstream in(d / "dtvT.csv");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.rfind("time_s,phi_000p000deg,phi_010p000deg,", 0), 0u) << first;
  EXPECT_NE(first.find(",phi_360p000deg"), std::string::npos);
  const auto meta = common::read_csv(d / "dtvT.csv").meta;
  EXPECT_EQ(meta["table_format"], "brake-judder-dtvT/1");
  EXPECT_EQ(meta["properties"]["radius_mm"], 95.7);
  EXPECT_EQ(meta["properties"]["angles_deg"].size(), 37u);
  EXPECT_EQ(common::ThermalDtvTable::angle_column_name(6.5), "phi_006p500deg");
}

TEST(ThermalDtvTable, ExactAnglesOfTheSidecarAreReadBackNotTheRoundedNames) {
  std::vector<double> angles;
  for (int j = 0; j <= 108; ++j)
    angles.push_back(360.0 * j / 108); // 3.333... deg: the name carries 003p333
  std::vector<std::vector<double>> v = {std::vector<double>(angles.size(), 1.0)};
  const auto d = tmp_dir("dtvT_exact");
  common::ThermalDtvTable(95.7, {0.0}, angles, v).write(d / "dtvT.csv");
  const auto back = common::ThermalDtvTable::read(d / "dtvT.csv");
  ASSERT_EQ(back.n_angles(), angles.size());
  for (std::size_t j = 0; j < angles.size(); ++j)
    EXPECT_EQ(back.angles_deg()[j], angles[j]) << j;
}

TEST(ThermalDtvTable, OlderLayoutWithCommentLinesAndBareAnglesIsStillRead) {
  const auto d = tmp_dir("dtvT_old");
  write_text(d / "dtvT.csv", "# format = brake-judder-dtvT/1\n# radius_mm = 90\n"
                             "time_s,0,45,90,135,180,225,270,315,360\n0,1,1,1,1,1,1,1,1,1\n"
                             "1,2,2,2,2,2,2,2,2,2\n");
  const auto t = common::ThermalDtvTable::read(d / "dtvT.csv");
  EXPECT_EQ(t.radius_mm(), 90.0);
  EXPECT_EQ(t.angles_deg()[1], 45.0);
  EXPECT_NEAR(t.value_um(0.5, 10.0), 1.5, 1e-12);
}

TEST(ThermalDtvTable, TableWithoutSidecarOrCommentsOrWithABadSidecarIsAnErrorNamingIt) {
  const auto d = tmp_dir("dtvT_side_bad");
  const std::string head = "time_s,phi_000p000deg,phi_045p000deg,phi_090p000deg,phi_135p000deg,"
                           "phi_180p000deg,phi_225p000deg,phi_270p000deg,phi_315p000deg,"
                           "phi_360p000deg\n0,1,1,1,1,1,1,1,1,1\n";
  write_text(d / "dtvT.csv", head);
  expect_input_error([&] { common::ThermalDtvTable::read(d / "dtvT.csv"); },
                     {"dtvT.meta.json", "missing", "# format"});
  const std::string ok = "{\"format\": \"brake-judder-csv-meta/1\", \"table_format\": "
                         "\"brake-judder-dtvT/1\", \"properties\": {";
  write_text(d / "dtvT.meta.json", ok + "}}");
  expect_input_error([&] { common::ThermalDtvTable::read(d / "dtvT.csv"); },
                     {"dtvT.meta.json", "radius_mm", "missing"});
  write_text(d / "dtvT.meta.json", ok + "\"radius_mm\": 95.7, \"angles_deg\": [0, 45.1, 90, "
                                        "135, 180, 225, 270, 315, 360]}}");
  expect_input_error([&] { common::ThermalDtvTable::read(d / "dtvT.csv"); },
                     {"phi_045p000deg", "disagrees", "angles_deg[1]"});
  write_text(d / "dtvT.meta.json", ok + "\"radius_mm\": 95.7}}");
  EXPECT_EQ(common::ThermalDtvTable::read(d / "dtvT.csv").angles_deg()[2], 90.0); // from names
  write_text(d / "dtvT.csv", "time_s,phi_000p000deg,phi_45deg\n0,1,1\n");
  expect_input_error([&] { common::ThermalDtvTable::read(d / "dtvT.csv"); },
                     {"phi_45deg", "not a disc angle"});
}

TEST(ThermalDtvTable, WrongDimensionsOrNonIncreasingTimesAreRejected) {
  std::vector<double> angles;
  for (int j = 0; j <= 12; ++j)
    angles.push_back(30.0 * j);
  std::vector<double> row(angles.size(), 0.0);
  expect_input_error(
      [&] {
        common::ThermalDtvTable(95.7, {0.0, 1.0, 1.0}, angles, {row, row, row});
      },
      {"not strictly increasing", "row 3"});
  expect_input_error(
      [&] { common::ThermalDtvTable(95.7, {0.0}, angles, {std::vector<double>(5, 0.0)}); },
      {"row 1 has 5 values"});
  auto open = angles;
  open.back() = 350.0;
  expect_input_error([&] { common::ThermalDtvTable(95.7, {0.0}, open, {row}); },
                     {"close the circle"});
  const auto d = tmp_dir("dtvT_bad");
  write_text(d / "t.csv", "# format = brake-judder-dtvT/1\ntime_s,0,180,360\n0,0,0,0\n");
  expect_input_error([&] { common::ThermalDtvTable::read(d / "t.csv"); }, {"radius_mm"});
}

TEST(MeshIds, AreUniqueAcrossMaterialsAndBoundaries) {
  std::set<int> ids;
  for (const auto& m : mesh_ids::materials)
    EXPECT_TRUE(ids.insert(m.id).second) << m.name;
  for (const auto& b : mesh_ids::boundaries)
    EXPECT_TRUE(ids.insert(b.id).second) << b.name;
  EXPECT_EQ(ids.count(0), 0u); // 0 is deal.II's default id: never a meaningful one
}
