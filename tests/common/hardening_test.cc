// Hardening of the shared readers and writers (docs/hardening.md): strict JSON, CSV numbers,
// dtv0.csv coverage, the MSH pre-check, parameter files, atomic writes under a full disk, output
// folders replaced as a whole, interruption by SIGINT/SIGTERM, child processes.
#include "common/atomic_file.h"
#include "common/child_process.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/face_runout.h"
#include "common/interrupt.h"
#include "common/json_file.h"
#include "common/msh_precheck.h"
#include "common/output_folder.h"
#include "common/parameters.h"
#include "common/thermal_dtv_table.h"

#include "common/parameter_handler.h"
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_out.h>
#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

fs::path tmp_dir(const std::string& name) {
  const fs::path d = fs::path(BRAKE_TEST_TMP) / "hardening" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

template <typename F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const common::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

#define EXPECT_HAS(msg, fragment)                                                                  \
  EXPECT_NE(std::string(msg).find(fragment), std::string::npos)                                    \
      << "message '" << (msg) << "' lacks '" << (fragment) << "'"

// Everything written to std::cerr while f runs.
template <typename F>
std::string cerr_of(F&& f) {
  std::ostringstream capture;
  auto* old = std::cerr.rdbuf(capture.rdbuf());
  try {
    f();
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  return capture.str();
}

std::vector<std::string> names_in(const fs::path& d) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(d))
    n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

std::string ring(double radius, const std::vector<double>& angles) {
  std::string s = "angle_deg,radius_mm,inner_um,outer_um\n";
  for (double a : angles)
    s += common::cat(a, ",", radius, ",", std::cos(2 * a * M_PI / 180), ",0\n");
  return s;
}

std::vector<double> even(int n, double span = 360.0) {
  std::vector<double> a;
  for (int k = 0; k < n; ++k)
    a.push_back(span * k / n);
  return a;
}

// One hexahedron with its six faces on two boundary entities (MSH 4.1, as the mesher writes).
std::string one_hex_msh() {
  return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
         "$PhysicalNames\n3\n3 1 \"MaterialID: 1\"\n2 10 \"BoundaryID: 10\"\n2 16 \"BoundaryID: "
         "16\"\n$EndPhysicalNames\n"
         "$Entities\n0 0 2 1\n10 0 0 0 1 1 1 1 10 0\n16 0 0 0 1 1 1 1 16 0\n"
         "1 0 0 0 1 1 1 1 1 2 10 16\n$EndEntities\n"
         "$Nodes\n1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n"
         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n$EndNodes\n"
         "$Elements\n3 7 1 7\n3 1 5 1\n1 1 2 3 4 5 6 7 8\n2 10 3 2\n2 1 2 3 4\n3 5 6 7 8\n"
         "2 16 3 4\n4 1 2 6 5\n5 2 3 7 6\n6 3 4 8 7\n7 4 1 5 8\n$EndElements\n";
}

// Runs f in a forked child; returns the child's exit status (128 + signal if killed).
template <typename F>
int in_child(F&& f) {
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    int rc = 1;
    try {
      rc = f();
    } catch (...) {
      rc = 99;
    }
    _exit(rc);
  }
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

} // namespace

// ------------------------------------------------------------------------------ strict JSON
TEST(StrictJson, DuplicateKeyIsAnErrorNamingTheKeyPath) {
  const auto m = input_error_of([] {
    common::parse_json_strict(R"({"a": 1, "s": [{"r": 1}, {"r": 2, "r": 3}]})", "run.json");
  });
  EXPECT_HAS(m, "run.json");
  EXPECT_HAS(m, "key 's[1].r' appears twice");
}

TEST(StrictJson, NumberBeyondADoubleNamesFileLineColumnAndTheNumber) {
  const auto m =
      input_error_of([] { common::parse_json_strict("{\n  \"x\": 1e999\n}", "run.json"); });
  EXPECT_HAS(m, "run.json: line 2");
  EXPECT_HAS(m, "'1e999' does not fit a double");
}

TEST(StrictJson, SyntaxErrorNamesLineAndColumn) {
  const auto m = input_error_of([] { common::parse_json_strict("{\"a\": 1,\n  ]", "f.json"); });
  EXPECT_HAS(m, "f.json: not valid JSON: line 2, column 3");
}

TEST(StrictJson, NestingDeeperThanTheLimitIsRefusedBeforeAnyRecursion) {
  const std::string deep = std::string(5000, '[') + std::string(5000, ']');
  const auto m = input_error_of([&] { common::parse_json_strict(deep, "deep.json"); });
  EXPECT_HAS(m, "nested more than 64 deep");
  EXPECT_NO_THROW(common::parse_json_strict(std::string(60, '[') + std::string(60, ']'), "ok"));
}

TEST(StrictJson, ValidTextParsesToTheSameValueAsNlohmann) {
  const std::string t = R"({"a": [1, 2.5, {"b": null}], "c": "x", "d": true, "e": -3})";
  EXPECT_EQ(common::parse_json_strict(t, "t"), nlohmann::json::parse(t));
}

// ------------------------------------------------------------------------------ CSV numbers
TEST(CsvNumbers, UnderflowIsATinyNumberOverflowAnErrorNamingTheLimit) {
  const auto t = common::parse_csv("a\n1e-400\n", "u.csv");
  EXPECT_EQ(t.rows[0][0], 0.0);
  const auto m = input_error_of([] { common::parse_csv("a\n1\n1e999\n", "o.csv"); });
  EXPECT_HAS(m, "o.csv:3, column 'a'");
  EXPECT_HAS(m, "1.8e308");
}

TEST(CsvNumbers, ANulByteInsideANumberIsAnErrorNotTheNumberBeforeIt) {
  const std::string text = std::string("a\n1.5") + '\0' + "7\n";
  const auto m = input_error_of([&] { common::parse_csv(text, "z.csv"); });
  EXPECT_HAS(m, "z.csv:2, column 'a'");
  EXPECT_HAS(m, "'1.5\\x007' is not a number");
}

TEST(CsvNumbers, AFolderOrDeviceIsNotReadAsACsv) {
  const auto d = tmp_dir("csv_folder");
  EXPECT_HAS(input_error_of([&] { common::read_csv(d); }), "not a regular file");
  EXPECT_HAS(input_error_of([] { common::read_csv("/dev/zero"); }), "not a regular file");
}

// ------------------------------------------------------------------------------ dtv0.csv
TEST(Dtv0Coverage, RingCutShortAtALineBoundaryIsAnError) {
  const auto d = tmp_dir("dtv0_cut");
  // A second radius that stops at 205 deg: what a file cut at a line boundary leaves.
  std::vector<double> partial;
  for (double a = 0; a <= 205; a += 15)
    partial.push_back(a);
  write_text(d / "dtv0.csv", ring(80, even(24)) + ring(115, partial).substr(37));
  const auto m = input_error_of([&] { common::FaceRunout::read_csv(d / "dtv0.csv"); });
  EXPECT_HAS(m, "radius 115 mm");
  EXPECT_HAS(m, "gap of 165 deg after 195 deg");
  EXPECT_HAS(m, "cut short");
}

TEST(Dtv0Coverage, EightAnglesOverSevenDegreesAreAnError) {
  const auto d = tmp_dir("dtv0_sector");
  write_text(d / "dtv0.csv", ring(95.7, {0, 1, 2, 3, 4, 5, 6, 7}));
  const auto m = input_error_of([&] { common::FaceRunout::read_csv(d / "dtv0.csv"); });
  EXPECT_HAS(m, "span 0 ... 7 deg");
  EXPECT_HAS(m, "at most 90 deg");
}

TEST(Dtv0Coverage, AnglesInRadiansAreAnErrorThatSaysSo) {
  const auto d = tmp_dir("dtv0_radians");
  std::vector<double> rad;
  for (double a : even(36))
    rad.push_back(a * M_PI / 180);
  write_text(d / "dtv0.csv", ring(95.7, rad));
  EXPECT_HAS(input_error_of([&] { common::FaceRunout::read_csv(d / "dtv0.csv"); }),
             "are the angles in radians?");
}

TEST(Dtv0Coverage, EightEvenAnglesAreAcceptedAndDifferentGridsWarn) {
  const auto d = tmp_dir("dtv0_grids");
  write_text(d / "dtv0.csv", ring(80, even(8)) + ring(115, even(12)).substr(37));
  std::string warnings;
  EXPECT_NO_THROW(warnings = cerr_of([&] { common::FaceRunout::read_csv(d / "dtv0.csv"); }));
  EXPECT_HAS(warnings, "radius 115 mm has 12 angles, radius 80 mm 8");
}

TEST(ThermalTable, NonFiniteRadiusIsNamedAsSuch) {
  const auto d = tmp_dir("dtvT_radius");
  write_text(d / "dtvT.csv", "# format = brake-judder-dtvT/1\n# radius_mm = inf\n"
                             "time_s,0,45,90,135,180,225,270,315,360\n0,0,0,0,0,0,0,0,0,0\n");
  EXPECT_HAS(input_error_of([&] { common::ThermalDtvTable::read(d / "dtvT.csv"); }),
             "radius_mm 'inf' is not a finite number");
}

// ------------------------------------------------------------------------------ MSH pre-check
TEST(MshPrecheck, TheMeshersFormatPassesAndIsCounted) {
  const auto s = common::check_msh_structure_text(one_hex_msh(), "one.msh");
  EXPECT_EQ(s.n_nodes, 8u);
  EXPECT_EQ(s.n_hexahedra, 1u);
  EXPECT_EQ(s.n_quadrilaterals, 6u);
  EXPECT_EQ(s.boundary_ids, (std::set<int>{10, 16}));
}

TEST(MshPrecheck, DealIisOwnMshOutputPassesAndItsTruncationDoesNot) {
  dealii::Triangulation<3> tria;
  dealii::GridGenerator::hyper_cube(tria, 0, 1, /*colorize=*/true);
  tria.refine_global(1);
  std::ostringstream os;
  dealii::GridOut out;
  out.set_flags(dealii::GridOutFlags::Msh(true));
  out.write_msh(tria, os);
  const std::string t = os.str();
  ASSERT_EQ(t.rfind("$NOD", 0), 0u); // MSH 1.0
  const auto s = common::check_msh_structure_text(t, "deal.msh");
  EXPECT_EQ(s.n_hexahedra, 8u);
  EXPECT_EQ(s.n_quadrilaterals, 20u); // GridOut writes the faces with a non-zero id only
  EXPECT_EQ(s.boundary_ids, (std::set<int>{1, 2, 3, 4, 5}));
  const std::string cut = t.substr(0, t.find("$ENDNOD") - 30);
  EXPECT_HAS(input_error_of([&] { common::check_msh_structure_text(cut, "deal.msh"); }),
             "cut short");
}

TEST(MshPrecheck, FileCutAtHalfItsBytesIsAnIncompleteFile) {
  const std::string t = one_hex_msh();
  const auto m =
      input_error_of([&] { common::check_msh_structure_text(t.substr(0, t.size() / 2), "c.msh"); });
  EXPECT_HAS(m, "c.msh:");
  EXPECT_HAS(m, "cut short");
}

TEST(MshPrecheck, FileCutInsideNodesAtALineBoundaryNamesTheSection) {
  const std::string t = one_hex_msh();
  const auto cut = t.substr(0, t.find("1 1 0\n0 1 0") + 6); // three of eight coordinates
  const auto m = input_error_of([&] { common::check_msh_structure_text(cut, "c.msh"); });
  EXPECT_HAS(m, "in $Nodes");
  EXPECT_HAS(m, "cut short");
}

// Found by the msh fuzz harness: strtoll stopped at the NUL and the count passed as 7, while
// deal.II's operator>> failed on the NUL and went on with garbage (SIGSEGV in read_msh).
TEST(MshPrecheck, ANulByteInsideACountIsAnErrorNotACrash) {
  std::string t = one_hex_msh();
  const auto at = t.find("$Elements\n") + 10;
  const auto eol = t.find('\n', at);
  t.insert(eol, std::string(3, '\0') + " 1");
  const auto m = input_error_of([&] { common::check_msh_structure_text(t, "n.msh"); });
  EXPECT_HAS(m, "n.msh:");
  EXPECT_HAS(m, "\\x00\\x00\\x00' is not an integer");
}

TEST(MshPrecheck, AHexadecimalCoordinateIsAnErrorAsDealIiCannotReadIt) {
  std::string t = one_hex_msh();
  t.replace(t.find("1 0 0\n1 1 0"), 5, "0x1p0 0 0");
  EXPECT_HAS(input_error_of([&] { common::check_msh_structure_text(t, "h.msh"); }),
             "'0x1p0' is not a finite number (in $Nodes)");
}

// Sixth probe: a node line with 2 coordinates instead of 3 shifted every later number by one
// (deal.II reads across lines), and the pre-check refused the file at a later line ("node block
// 9 of 12 brings the node count to 2307, more than the 2304 declared"), naming neither the short
// line nor the missing coordinate. Each node's line is now checked: the file, the line, what it
// holds and the 3 coordinates expected.
namespace {
// The line (1-based) of text that holds position `at`.
std::size_t line_at(const std::string& text, std::size_t at) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n'));
}
} // namespace

TEST(MshPrecheck, ANodeLineShortOfACoordinateIsNamedByItsLine) {
  // The one-hex mesh with its nodes in two blocks, as a mesher writes one block per entity.
  std::string t = one_hex_msh();
  const std::string one_block = "1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n"
                                "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
  ASSERT_NE(t.find(one_block), std::string::npos);
  t.replace(t.find(one_block), one_block.size(),
            "2 8 1 8\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
            "3 1 0 4\n5\n6\n7\n8\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n");
  EXPECT_EQ(common::check_msh_structure_text(t, "two.msh").n_nodes, 8u);
  // Node 3 of the first block loses its z.
  std::string s = t;
  const std::size_t at = s.find("1 1 0\n0 1 0\n");
  s.replace(at, 6, "1 1\n");
  const auto m = input_error_of([&] { common::check_msh_structure_text(s, "short.msh"); });
  EXPECT_HAS(m, "short.msh:" + std::to_string(line_at(s, at)) + ": ");
  EXPECT_HAS(m, "node 3 (node block 1 of 2) holds 2 values ('1 1'); expected 3 coordinates "
                "(x y z) (in $Nodes)");
  // One value too many, and a tag line with two tags.
  s = t;
  s.replace(s.find("1 1 1\n"), 6, "1 1 1 1\n");
  EXPECT_HAS(input_error_of([&] { common::check_msh_structure_text(s, "long.msh"); }),
             "holds 4 values ('1 1 1 1'); expected 3 coordinates (x y z)");
  s = t;
  s.replace(s.find("5\n6\n"), 4, "5 6\n");
  EXPECT_HAS(input_error_of([&] { common::check_msh_structure_text(s, "tags.msh"); }),
             "node 1 of 4 (node block 2 of 2) holds 2 values ('5 6'); expected 1 node tag");
  // The file cut inside a coordinate line is an incomplete file.
  const std::string cut = t.substr(0, t.find("1 1 1\n") + 3);
  EXPECT_HAS(input_error_of([&] { common::check_msh_structure_text(cut, "cut.msh"); }),
             "cut short");
  // Line ends other than '\n' alone, and blank lines, are still whitespace.
  std::string crlf;
  for (const char c : t)
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(common::check_msh_structure_text(crlf, "crlf.msh").n_nodes, 8u);
  s = t;
  s.replace(s.find("0 0 1\n"), 6, "\n0 0 1\n\n");
  EXPECT_EQ(common::check_msh_structure_text(s, "blank.msh").n_nodes, 8u);
}

TEST(MshPrecheck, ANodeLineShortOfACoordinateInDealIisMshOutputIsNamedByItsLine) {
  dealii::Triangulation<3> tria;
  dealii::GridGenerator::hyper_cube(tria, 0, 1, /*colorize=*/true);
  std::ostringstream os;
  dealii::GridOut out;
  out.set_flags(dealii::GridOutFlags::Msh(true));
  out.write_msh(tria, os);
  std::string t = os.str();
  // The third node's line ("3 x y z", after "$NOD" and the count) without its z.
  std::size_t at = t.find('\n', t.find('\n') + 1) + 1;
  for (int k = 0; k < 2; ++k)
    at = t.find('\n', at) + 1;
  const std::size_t eol = t.find('\n', at);
  const std::string node = t.substr(at, eol - at);
  ASSERT_EQ(node.rfind("3 ", 0), 0u) << node;
  t.erase(t.begin() + static_cast<std::ptrdiff_t>(t.rfind(' ', eol)),
          t.begin() + static_cast<std::ptrdiff_t>(eol));
  std::istringstream tokens(node);
  std::string tag, x, y;
  tokens >> tag >> x >> y;
  const auto m = input_error_of([&] { common::check_msh_structure_text(t, "deal.msh"); });
  EXPECT_HAS(m, "deal.msh:" + std::to_string(line_at(t, at)) +
                    ": the line of node 3 of 8 holds 3 "
                    "values ('" +
                    tag + " " + x + " " + y +
                    "'); expected a node tag and 3 coordinates (tag x y z) (in $NOD)");
}

TEST(MshPrecheck, InconsistentCountsUnknownNodesAndBadIdsAreErrors) {
  const std::string t = one_hex_msh();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = t;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_HAS(input_error_of(
                 [&] { common::check_msh_structure_text(with("1 8 1 8", "1 9 1 8"), "a.msh"); }),
             "the node blocks hold 8 nodes, the $Nodes header declares 9");
  EXPECT_HAS(input_error_of([&] {
               common::check_msh_structure_text(with("7 4 1 5 8", "7 4 1 5 99"), "a.msh");
             }),
             "refers to node 99, which is not in $Nodes");
  EXPECT_HAS(input_error_of([&] {
               common::check_msh_structure_text(with("3 1 5 1\n", "7 1 5 1\n"), "a.msh");
             }),
             "entity dimension = 7 outside [0, 3]");
  EXPECT_HAS(input_error_of([&] {
               common::check_msh_structure_text(with("10 0 0 0 1 1 1 1 10", "10 0 0 0 1 1 1 1 300"),
                                                "a.msh");
             }),
             "physical tag = 300 outside [0, 254]");
  EXPECT_HAS(input_error_of([&] {
               common::check_msh_structure_text(with("1 1 2 3 4 5 6 7 8", "1 1 2 3 4 5 6 7 7"),
                                                "a.msh");
             }),
             "lists node 7 twice");
  EXPECT_HAS(input_error_of([&] {
               common::check_msh_structure_text(t.substr(0, t.find("$EndPhysicalNames")), "a.msh");
             }),
             "without '$EndPhysicalNames'");
  EXPECT_HAS(input_error_of([&] {
               common::check_msh_structure_text("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "a.msh");
             }),
             "MSH version '3.0', expected 4.1");
}

// ------------------------------------------------------------------------------ parameter files
namespace {
void declare_two(common::ParameterHandler& prm) {
  prm.enter_subsection("Stop");
  prm.declare_entry("Line pressure", "45", common::Patterns::Double(0, 500), "[bar] p");
  prm.declare_entry("Speed", "1200", common::Patterns::Double(0, 30000), "[rpm] n");
  prm.leave_subsection();
}
} // namespace

TEST(ParameterFiles, AnEmptyPrmWarnsThatTheDefaultsAreUsed) {
  common::ParameterHandler prm;
  declare_two(prm);
  const auto w =
      cerr_of([&] { common::parse_parameter_text(prm, "# only a comment\n\n", "e.prm"); });
  EXPECT_HAS(w, "warning: parameter file 'e.prm' sets no parameter");
  const auto w2 = cerr_of([&] {
    common::parse_parameter_text(prm, "subsection Stop\n  set Speed = 600\nend\n", "s.prm");
  });
  EXPECT_EQ(w2, "");
  const auto w3 = cerr_of([&] { common::parse_parameter_text(prm, "{\"Stop\": {}}", "e.json"); });
  EXPECT_HAS(w3, "sets no parameter");
}

TEST(ParameterFiles, AUtf8ByteOrderMarkAtTheStartIsSkipped) {
  common::ParameterHandler prm;
  declare_two(prm);
  common::parse_parameter_text(prm,
                               "\xEF\xBB\xBF"
                               "subsection Stop\n  set Speed = 600\nend\n",
                               "bom.prm");
  prm.enter_subsection("Stop");
  EXPECT_DOUBLE_EQ(prm.get_double("Speed"), 600.0);
  prm.leave_subsection();
  common::parse_parameter_text(prm,
                               "\xEF\xBB\xBF"
                               "{\"Stop\": {\"Speed\": 700}}",
                               "bom.json");
  prm.enter_subsection("Stop");
  EXPECT_DOUBLE_EQ(prm.get_double("Speed"), 700.0);
  prm.leave_subsection();
}

TEST(ParameterFiles, JsonDuplicateOverflowNestingAndTopLevelAreErrors) {
  common::ParameterHandler prm;
  declare_two(prm);
  EXPECT_HAS(input_error_of([&] {
               common::parse_parameter_text(prm, R"({"Stop": {"Speed": "600", "Speed": "700"}})",
                                            "d.json");
             }),
             "key 'Stop.Speed' appears twice");
  EXPECT_HAS(input_error_of([&] {
               common::parse_parameter_text(prm, R"({"Stop": {"Speed": 1e999}})", "o.json");
             }),
             "'1e999' does not fit a double");
  EXPECT_HAS(input_error_of([&] {
               common::parse_parameter_text(prm, std::string(5000, '[') + std::string(5000, ']'),
                                            "n.json");
             }),
             "nested more than 32 deep");
  EXPECT_HAS(input_error_of([&] { common::parse_parameter_text(prm, "[1, 2]", "a.json"); }),
             "expected a JSON object");
}

TEST(ParameterFiles, IncludeIsRefusedWithTheLine) {
  common::ParameterHandler prm;
  declare_two(prm);
  EXPECT_HAS(input_error_of(
                 [&] { common::parse_parameter_text(prm, "# x\ninclude other.prm\n", "i.prm"); }),
             "i.prm:2: 'include' is not supported");
}

// ------------------------------------------------------------------------------ atomic writes
TEST(AtomicWrite, AFullDiskIsAnErrorAndLeavesNeitherAPartialFileNorATemporary) {
  const auto d = tmp_dir("full_disk");
  write_text(d / "table.csv", "old\n");
  // RLIMIT_FSIZE makes every write beyond 4 kB fail with EFBIG, as a full disk fails with
  // ENOSPC (SIGXFSZ ignored: the write returns the error instead of killing the process).
  const int rc = in_child([&] {
    signal(SIGXFSZ, SIG_IGN);
    rlimit lim{4096, 4096};
    setrlimit(RLIMIT_FSIZE, &lim);
    try {
      common::write_file_atomically(d / "table.csv",
                                    [](std::ostream& os) { os << std::string(100000, 'x'); });
    } catch (const common::InputError& e) {
      return std::string(e.what()).find("table.csv") != std::string::npos ? 0 : 2;
    }
    return 3;
  });
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(slurp(d / "table.csv"), "old\n");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"table.csv"});
}

TEST(AtomicWrite, StaleTemporaryOfADeadProcessIsRemovedOnTheNextWrite) {
  const auto d = tmp_dir("stale");
  const pid_t dead = [] {
    const pid_t p = fork();
    if (p == 0)
      _exit(0);
    waitpid(p, nullptr, 0);
    return p;
  }();
  const std::string stale = "summary.tmp-" + std::to_string(dead) + ".json";
  write_text(d / stale, "half");
  write_text(d / "notes.tmp-x.json", "not ours");
  common::write_file_atomically(d / "summary.json", [](std::ostream& os) { os << "{}"; });
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"notes.tmp-x.json", "summary.json"}));
}

// ------------------------------------------------------------------------------ output folders
TEST(OutputFolderTest, CommitReplacesTheOldResultsAsAWhole) {
  const auto d = tmp_dir("replace");
  {
    common::OutputFolder f(d / "out", "test");
    write_text(f.path() / "a.csv", "1");
    fs::create_directories(f.path() / "analysis");
    write_text(f.path() / "analysis" / "old_only.csv", "stale");
    f.commit();
  }
  {
    common::OutputFolder f(d / "out", "test");
    EXPECT_TRUE(fs::is_empty(f.path()));
    write_text(f.path() / "a.csv", "2");
    f.commit();
  }
  EXPECT_EQ(slurp(d / "out" / "a.csv"), "2");
  EXPECT_FALSE(fs::exists(d / "out" / "analysis")); // the stale file did not survive
  EXPECT_EQ(names_in(d), std::vector<std::string>{"out"});
}

TEST(OutputFolderTest, TheStagingFolderOfAKilledRunIsRemovedByTheNextOne) {
  const auto d = tmp_dir("stale_staging");
  const pid_t dead = [] {
    const pid_t p = fork();
    if (p == 0)
      _exit(0);
    waitpid(p, nullptr, 0);
    return p;
  }();
  // A folder whose name has an extension ("run.synth"): its staging folder is named after the
  // whole name.
  const std::string stale = "run.synth.tmp-" + std::to_string(dead);
  fs::create_directories(d / stale / "sub");
  write_text(d / stale / "sub" / "half.csv", "1,");
  {
    common::OutputFolder f(d / "run.synth", "test");
    f.commit();
  }
  EXPECT_EQ(names_in(d), std::vector<std::string>{"run.synth"});
}

TEST(OutputFolderTest, AnErrorBeforeCommitLeavesTheOldResultsAndNoStagingFolder) {
  const auto d = tmp_dir("failed");
  {
    common::OutputFolder f(d / "out", "test");
    write_text(f.path() / "a.csv", "1");
    f.commit();
  }
  try {
    common::OutputFolder f(d / "out", "test");
    write_text(f.path() / "a.csv", "half");
    throw common::NumericalError("solver failed");
  } catch (const common::NumericalError&) {
  }
  EXPECT_EQ(slurp(d / "out" / "a.csv"), "1");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"out"});
}

TEST(OutputFolderTest, AFolderWithFilesBrakeJudderDidNotWriteIsNotReplaced) {
  const auto d = tmp_dir("foreign");
  fs::create_directories(d / "mine");
  write_text(d / "mine" / "measurement.csv", "precious");
  const auto m = input_error_of([&] { common::OutputFolder f(d / "mine", "test"); });
  EXPECT_HAS(m, "holds files that brake-judder did not write ('measurement.csv'");
  EXPECT_EQ(slurp(d / "mine" / "measurement.csv"), "precious");
  // ... and neither is one of ours into which a file was put afterwards, unless adopted.
  {
    common::OutputFolder f(d / "ours", "test");
    f.commit();
  }
  write_text(d / "ours" / "stage.json", "{}");
  EXPECT_HAS(input_error_of([&] { common::OutputFolder f(d / "ours", "test"); }), "stage.json");
  common::OutputFolder::adopt(d / "ours", {"stage.json"});
  EXPECT_NO_THROW(common::OutputFolder f(d / "ours", "test"));
}

TEST(OutputFolderTest, TheWorkingDirectoryIsNeverReplaced) {
  EXPECT_HAS(input_error_of([] { common::OutputFolder f(".", "test"); }), "working directory");
  EXPECT_HAS(input_error_of([] { common::OutputFolder f("..", "test"); }), "working directory");
  EXPECT_HAS(input_error_of([] { common::OutputFolder f(fs::current_path(), "test"); }),
             "working directory");
}

TEST(OutputFolderTest, OutputInsideOrAroundTheInputIsRefused) {
  const auto d = tmp_dir("outside");
  fs::create_directories(d / "run");
  EXPECT_HAS(input_error_of([&] {
               common::require_output_outside(d / "run", d / "run", "close-loop --output",
                                              "the run");
             }),
             "is the run");
  EXPECT_HAS(input_error_of([&] {
               common::require_output_outside(d / "run", d / "run" / "loop", "--output", "the run");
             }),
             "is inside the run");
  EXPECT_HAS(input_error_of([&] {
               common::require_output_outside(d / "run", d / "x" / ".." / "run/", "--output",
                                              "the run");
             }),
             "is the run");
  EXPECT_HAS(
      input_error_of([&] { common::require_output_outside(d / "run", d, "--output", "the run"); }),
      "contains the run");
  EXPECT_NO_THROW(common::require_output_outside(d / "run", d / "run-loop", "--output", "run"));
}

TEST(OutputFolderTest, AnOutputFolderHoldingAnInputIsRefusedNamingTheOptionAndBothPaths) {
  const auto d = tmp_dir("holds_input");
  fs::create_directories(d / "m00");
  write_text(d / "m00" / "disc.msh", "mesh");
  const auto m = input_error_of([&] {
    common::require_output_holds_no_input(d / "m00", "thermal --output",
                                          {{"the parameter file", ""},
                                           {"the mesh (--mesh / Mesh/File)", d / "m00/disc.msh"}});
  });
  EXPECT_HAS(m, "thermal --output '" + (d / "m00").string() + "' contains the mesh (--mesh");
  EXPECT_HAS(m, (d / "m00/disc.msh").string());
  // Through a symbolic link to the folder, and with ".." in the path.
  fs::create_directory_symlink(d / "m00", d / "link");
  EXPECT_HAS(input_error_of([&] {
               common::require_output_holds_no_input(d / "link", "judder --output",
                                                     {{"--dtvT", d / "x/../m00/disc.msh"}});
             }),
             "contains --dtvT");
  // An output folder inside an input folder, or the input itself.
  EXPECT_HAS(input_error_of([&] {
               common::require_output_holds_no_input(d / "m00/sub", "o", {{"the run", d / "m00"}});
             }),
             "is inside the run");
  EXPECT_HAS(input_error_of([&] {
               common::require_output_holds_no_input(d / "m00/disc.msh", "o",
                                                     {{"--mesh", d / "m00/disc.msh"}});
             }),
             "is --mesh");
  // Beside it: fine; empty inputs are skipped.
  EXPECT_NO_THROW(common::require_output_holds_no_input(
      d / "thermal", "thermal --output", {{"--mesh", d / "m00/disc.msh"}, {"--history", ""}}));
  EXPECT_EQ(slurp(d / "m00" / "disc.msh"), "mesh");
}

TEST(OutputFolderTest, AMeasuredRunIsReplacedOnlyBySynthOverARunSynthWrote) {
  const auto d = tmp_dir("measured_run");
  const auto make_run = [&](const fs::path& run, const std::string& command) {
    common::OutputFolder f(run, command);
    write_text(f.path() / "run.json", "{}");
    write_text(f.path() / "channels.csv", "time_s\n0\n");
    write_text(f.path() / "dtv0.csv", "angle_deg\n0\n");
    f.commit();
  };
  make_run(d / "r5", "synth"); // the manifest lists every file, the command is synth
  for (const char* command : {"judder", "compare", "close-loop", "thermal", "mesh", "tei"}) {
    const auto m = input_error_of([&] { common::OutputFolder f(d / "r5", command); });
    EXPECT_HAS(m, "holds a measured run");
    EXPECT_HAS(m, (d / "r5").string());
  }
  EXPECT_EQ(slurp(d / "r5" / "run.json"), "{}");
  EXPECT_NO_THROW(make_run(d / "r5", "synth")); // synth rewrites its own run
  // A run with a manifest of another command (copied around, edited): not even synth.
  make_run(d / "r6", "synth");
  {
    std::ofstream m(d / "r6" / common::OutputFolder::manifest_name, std::ios::trunc);
    m << "brake-judder-output/1 judder\nchannels.csv\ndtv0.csv\nrun.json\n";
  }
  EXPECT_HAS(input_error_of([&] { common::OutputFolder f(d / "r6", "synth"); }),
             "holds a measured run");
  // Other results of synth's folder name: replaced as before.
  {
    common::OutputFolder f(d / "j", "judder");
    write_text(f.path() / "timeseries.csv", "t\n");
    f.commit();
  }
  EXPECT_NO_THROW(common::OutputFolder f(d / "j", "judder"));
}

// ------------------------------------------------------------------------------ interruption
namespace {
// A child that registers temporaries and a grandchild, reports ready through a pipe, then waits
// to be signalled.
int interrupted_child(const fs::path& d, int ready_fd, const fs::path& grandchild_pid_file) {
  common::install_interrupt_handlers();
  // A worker thread (as TBB's): its id is reported so that the test can signal it directly.
  std::thread worker([&] {
    write_text(d / "worker.tid", std::to_string(static_cast<long>(syscall(SYS_gettid))));
    for (;;)
      pause();
  });
  worker.detach();
  while (!fs::exists(d / "worker.tid"))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  common::OutputFolder out(d / "out", "test");
  write_text(out.path() / "half.csv", "1,2");
  common::AtomicPath file(d / "table.csv");
  write_text(file.temporary(), "half");
  common::ChildProcess sleeper({"/bin/sleep", "60"});
  write_text(grandchild_pid_file, std::to_string(sleeper.pid()));
  const char c = 'r';
  (void)!write(ready_fd, &c, 1);
  for (;;)
    pause();
}

void expect_interrupt_cleans_up(int sig, int expected_status, bool to_worker_thread = false) {
  const auto d = tmp_dir(common::cat("signal_", sig, to_worker_thread ? "_thread" : ""));
  {
    common::OutputFolder out(d / "out", "test");
    write_text(out.path() / "previous.csv", "kept");
    out.commit();
  }
  int p[2];
  ASSERT_EQ(pipe(p), 0);
  const fs::path gpid = d / "grandchild.pid";
  std::cout.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    close(p[0]);
    _exit(interrupted_child(d, p[1], gpid));
  }
  close(p[1]);
  char c = 0;
  ASSERT_EQ(read(p[0], &c, 1), 1);
  close(p[0]);
  const pid_t grandchild = std::stoi(slurp(gpid));
  const long tid = std::stol(slurp(d / "worker.tid"));
  fs::remove(gpid);
  fs::remove(d / "worker.tid");
  if (to_worker_thread)
    syscall(SYS_tgkill, pid, tid, sig);
  else
    kill(pid, sig);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), expected_status);
  EXPECT_EQ(slurp(d / "out" / "previous.csv"), "kept");
  EXPECT_EQ(names_in(d), std::vector<std::string>{"out"}); // no staging folder, no temporary
  EXPECT_NE(kill(grandchild, 0), 0) << "the child's child is still running";
}
} // namespace

TEST(Interruption, SigintEndsWithStatus130RemovesTemporariesAndKillsTheChildren) {
  expect_interrupt_cleans_up(SIGINT, 130);
}

TEST(Interruption, SigtermEndsWithStatus143RemovesTemporariesAndKillsTheChildren) {
  expect_interrupt_cleans_up(SIGTERM, 143);
}

// The other signals whose default action ends the process: SIGQUIT (Ctrl-backslash) and
// SIGUSR1 left the staging folder and the lock file (a probe found it); now handled alike.
TEST(Interruption, SigquitSigusrAndSigalrmEndTheSameWay) {
  expect_interrupt_cleans_up(SIGQUIT, 128 + SIGQUIT);
  expect_interrupt_cleans_up(SIGUSR1, 128 + SIGUSR1);
  expect_interrupt_cleans_up(SIGUSR2, 128 + SIGUSR2);
  expect_interrupt_cleans_up(SIGALRM, 128 + SIGALRM);
}

TEST(Interruption, ASignalCaughtByAWorkerThreadIsHandledTheSameWay) {
  expect_interrupt_cleans_up(SIGINT, 130, /*to_worker_thread=*/true);
}

// ------------------------------------------------------------------------------ children
TEST(Children, StatusLogAndSignalsAreReported) {
  const auto d = tmp_dir("children");
  common::ChildOptions o;
  o.log = d / "log.txt";
  {
    common::ChildProcess c({"/bin/sh", "-c", "echo out; echo err >&2; exit 7"}, o);
    EXPECT_EQ(c.wait(), 7);
  }
  EXPECT_EQ(slurp(d / "log.txt"), "out\nerr\n");
  common::ChildProcess s({"sleep", "30"});
  s.terminate();
  EXPECT_EQ(s.wait(), 128 + SIGTERM);
}

TEST(Children, APlotScriptWithoutMatplotlibIsAWarningAnyOtherFailureAnError) {
  const auto d = tmp_dir("plot_script");
  write_text(d / "no_mpl.py", "import sys\nsys.exit(3)\n");
  write_text(d / "broken.py", "raise RuntimeError('bad data')\n");
  write_text(d / "fine.py", "print('ok')\n");
  EXPECT_TRUE(common::run_plot_script(d / "fine.py", {}, d / "fine.log"));
  EXPECT_FALSE(common::run_plot_script(d / "no_mpl.py", {}, d / "no_mpl.log"));
  try {
    common::run_plot_script(d / "broken.py", {}, d / "broken.log");
    FAIL() << "no NumericalError";
  } catch (const common::NumericalError& e) {
    EXPECT_HAS(std::string(e.what()), "broken.py failed with status 1");
    EXPECT_HAS(std::string(e.what()), "broken.log");
    // The log may be in a staging folder the failed command removes: its end is in the message.
    EXPECT_HAS(std::string(e.what()), "RuntimeError: bad data");
  }
}

TEST(Children, AChildDiesWithItsParentEvenWhenTheParentIsKilled) {
  const auto d = tmp_dir("pdeathsig");
  int p[2];
  ASSERT_EQ(pipe(p), 0);
  const pid_t parent = fork();
  if (parent == 0) {
    close(p[0]);
    common::ChildProcess sleeper({"/bin/sleep", "60"});
    const std::string s = std::to_string(sleeper.pid()) + "\n";
    (void)!write(p[1], s.data(), s.size());
    for (;;)
      pause();
  }
  close(p[1]);
  char buf[32] = {};
  ASSERT_GT(read(p[0], buf, sizeof buf - 1), 0);
  close(p[0]);
  const pid_t child = std::atoi(buf);
  kill(parent, SIGKILL);
  waitpid(parent, nullptr, 0);
  bool gone = false;
  for (int i = 0; i < 250 && !gone; ++i) {
    // The orphan is re-parented (to init or a subreaper) and reaped there; until then it is a
    // zombie, whose /proc status says so.
    const std::string status = slurp("/proc/" + std::to_string(child) + "/status");
    gone = status.empty() || status.find("State:\tZ") != std::string::npos;
    if (!gone)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(gone) << "the orphaned child still runs after its parent was killed";
}
