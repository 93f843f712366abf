// The command line, parameter files, file arguments and output folders of every subcommand,
// checked before any work (docs/hardening.md): a FIFO, a directory, a device or a link loop as a
// file argument, `--output X/.`, a --set given twice, --print-parameters with a bad --set, the
// usage text after too many arguments, a fractional harmonic order, bytes >= 0x80 in messages,
// an empty sweep value, a DTV0 given twice or zero, two processes into one output folder.
#include "common/errors.h"
#include "common/face_runout.h"
#include "common/output_folder.h"
#include "common/parameter_handler.h"
#include "common/parameters.h"
#include "pipeline/case_parameters.h"
#include "pipeline_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace pipeline_test;

namespace {

fs::path fresh(const std::string& name) {
  return fresh_folder("cli-checks", name);
}

// The special files a hostile user can give instead of a file: a FIFO, a directory, a device, a
// symbolic-link loop.
struct Special {
  fs::path fifo, dir, loop;
};

Special make_special(const fs::path& d) {
  Special s{d / "pipe.csv", d / "dir.csv", d / "loop.csv"};
  EXPECT_EQ(::mkfifo(s.fifo.c_str(), 0644), 0);
  fs::create_directories(s.dir);
  fs::create_symlink(d / "loop2.csv", s.loop);
  fs::create_symlink(s.loop, d / "loop2.csv");
  return s;
}

// `brake-judder <args>` with a time limit: a FIFO that blocks the reader must fail the test
// (timeout's status 124), not hang it.
Result run_timed(const std::string& args, const std::string& log) {
  const fs::path l = folder(log + ".log");
  fs::create_directories(l.parent_path());
  const std::string cmd = std::string("timeout 60 ") + BRAKE_JUDDER_EXE + std::string(" ") + args +
                          " > '" + l.string() + "' 2>&1 < /dev/null";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(l)};
}

TEST(CliInputChecks, EveryFileOptionRefusesAFifoADirectoryADeviceAndALinkLoopNamingTheOption) {
  const fs::path d = fresh("special");
  const Special s = make_special(d);
  const fs::path out = d / "out";
  // command, option (empty: the positional parameter file), extra arguments the command needs
  struct Case {
    std::string command, option, extra;
  };
  const std::vector<Case> cases = {
      {"judder", "", ""},
      {"judder", "--dtv", ""},
      {"judder", "--dtvT", ""},
      {"mesh", "", ""},
      {"mesh", "--dtv", ""},
      {"thermal", "", " --mesh " + q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc.prm")},
      {"thermal", "--mesh", ""},
      {"thermal", "--history", " --mesh " + q(fs::path(BRAKE_SOURCE_DIR) / "CMakeLists.txt")},
      {"compare", "--without", " --with " + q(fs::path(BRAKE_SOURCE_DIR) / "CMakeLists.txt")},
      {"compare", "--with", " --without " + q(fs::path(BRAKE_SOURCE_DIR) / "CMakeLists.txt")},
      {"synth", "--dtv", ""},
      {"synth", "--dtvT", ""},
      {"synth", "--sensors", ""},
      {"tei", "", ""},
      {"run", "", ""},
      {"sweep", "", ""},
  };
  const std::vector<std::pair<fs::path, std::string>> kinds = {{s.fifo, "a FIFO (named pipe)"},
                                                               {s.dir, "a directory"},
                                                               {"/dev/zero", "a character device"},
                                                               {s.loop, "a symbolic-link loop"}};
  for (const auto& c : cases) {
    for (const auto& [path, kind] : kinds) {
      // A parameter file must end in .prm: the special files get that name too.
      fs::path p = path;
      if (c.option.empty() && path != "/dev/zero") {
        p = path;
        p.replace_extension(".prm");
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(p, ec))) {
          if (path == s.fifo)
            (void)::mkfifo(p.c_str(), 0644);
          else if (path == s.dir)
            fs::create_directories(p);
          else {
            fs::create_symlink(d / "loop2.prm", p);
            fs::create_symlink(p, d / "loop2.prm");
          }
        }
      }
      if (c.option.empty() && path == "/dev/zero")
        continue; // no .prm name for a device
      const std::string what =
          c.option.empty()
              ? (c.command == "run" || c.command == "sweep" ? "case file" : "parameter file")
              : c.option;
      const std::string arg = c.option.empty() ? q(p) : c.option + " " + q(p);
      const Result r = run_timed(c.command + " " + arg + c.extra + " --output " + q(out),
                                 "cli-checks/special-" + c.command + c.option);
      const std::string label = c.command + " " + what + " = " + kind;
      EXPECT_EQ(r.status, 2) << label << ": " << r.log;
      EXPECT_HAS(r.log, what + " '" + p.string() + "'") << label;
      EXPECT_HAS(r.log, kind) << label;
      EXPECT_EQ(r.log.find("internal error"), std::string::npos) << label << ": " << r.log;
      EXPECT_FALSE(fs::exists(out)) << label;
    }
  }
}

TEST(CliInputChecks, FilesOfACaseAndOfARunFolderAreRefusedUpFrontUnlessRegular) {
  const fs::path d = fresh("case-files");
  const Special s = make_special(d);
  for (const auto& [entry, path] :
       std::vector<std::pair<std::string, fs::path>>{{"Inputs/DTV0 file", s.fifo},
                                                     {"Judder/Parameter file", s.dir},
                                                     {"Mesh/Parameter file", s.loop}}) {
    const Result r =
        run_timed("run --set " + q(entry + "=" + path.string()) + " --output " + q(d / "out"),
                  "cli-checks/case-" + entry.substr(0, entry.find('/')));
    EXPECT_EQ(r.status, 2) << entry << ": " << r.log;
    EXPECT_HAS(r.log, entry + " '" + path.string() + "'");
    EXPECT_FALSE(fs::exists(d / "out")) << entry;
  }
  // A measured run whose run.json is a FIFO: refused, not read (which would block).
  const fs::path runf = d / "run";
  fs::create_directories(runf);
  ASSERT_EQ(::mkfifo((runf / "run.json").c_str(), 0644), 0);
  std::ofstream(runf / "channels.csv") << "time_s\n0\n";
  std::ofstream(runf / "dtv0.csv") << "radius_mm,angle_deg,dtv_um\n";
  const Result r = run_timed("close-loop " + q(runf) + " --fast --output " + q(d / "loop"),
                             "cli-checks/close-loop-fifo");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "measured run file '" + (runf / "run.json").string() + "'");
  EXPECT_HAS(r.log, "a FIFO (named pipe)");
}

// The stages' own file parameters (set by --set or a parameter file, not by an option) are
// named by the parameter, before anything is read: a FIFO would block a reader.
TEST(CliInputChecks, FileParametersOfTheStagesAreNamedWhenNotRegular) {
  const fs::path d = fresh("stage-files");
  const Special s = make_special(d);
  struct Case {
    std::string command, entry, extra;
    fs::path path;
    std::string kind;
  };
  for (const Case& c :
       std::vector<Case>{{"judder", "Excitation/DTV0 file", " --set 'Excitation/DTV0 source=file'",
                          s.fifo, "a FIFO (named pipe)"},
                         {"judder", "Excitation/Thermal table", "", s.dir, "a directory"},
                         {"thermal", "Stop/History file", "", s.fifo, "a FIFO (named pipe)"}}) {
    const fs::path out = d / ("out-" + c.command);
    const Result r = run_timed(c.command + " --set " + q(c.entry + "=" + c.path.string()) +
                                   c.extra + " --output " + q(out),
                               "cli-checks/stage-" + c.command);
    EXPECT_EQ(r.status, 2) << c.entry << ": " << r.log;
    EXPECT_HAS(r.log, c.entry + " '" + c.path.string() + "' is " + c.kind);
    EXPECT_FALSE(fs::exists(out)) << c.entry;
  }
}

TEST(CliInputChecks, OutputWithATrailingDotIsTheFolderItselfAndDotDotIsRefused) {
  EXPECT_EQ(common::output_folder_argument("jt/.", "--output"), fs::path("jt"));
  EXPECT_EQ(common::output_folder_argument("jt/./", "--output"), fs::path("jt"));
  EXPECT_EQ(common::output_folder_argument("jt/", "--output"), fs::path("jt"));
  EXPECT_EQ(common::output_folder_argument("/a/b/.", "--output"), fs::path("/a/b"));
  EXPECT_EQ(common::output_folder_argument(".", "--output"), fs::path("."));
  EXPECT_EQ(common::output_folder_argument("/", "--output"), fs::path("/"));
  EXPECT_EQ(common::output_folder_argument("a/./b", "--output"), fs::path("a/./b"));
  EXPECT_EQ(common::output_folder_argument("../..", "--output"), fs::path("../.."));
  for (const std::string bad : {"jt/..", "jt/../", "a/b/../.", "../x/.."}) {
    try {
      (void)common::output_folder_argument(bad, "--output");
      ADD_FAILURE() << bad << " accepted";
    } catch (const common::InputError& e) {
      EXPECT_HAS(std::string(e.what()), "--output '" + bad + "' ends in '..'");
    }
  }
  // End to end: `tei --output X/.` writes X (it failed only after the whole computation).
  const fs::path d = fresh("trailing-dot");
  const Result r = run_timed("tei --quiet --set 'TEI/Last order=3' --set 'Output/Figures=false' "
                             "--output " +
                                 q(d.string() + "/jt/."),
                             "cli-checks/trailing-dot");
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_TRUE(fs::is_regular_file(d / "jt" / "tei.csv"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(d))
    names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"jt"}) << "no staging folder or lock file left";
  const Result up =
      run_timed("tei --quiet --output " + q(d.string() + "/jt/.."), "cli-checks/dot-dot");
  EXPECT_EQ(up.status, 2) << up.log;
  EXPECT_HAS(up.log, "ends in '..'");
}

TEST(CliInputChecks, OneEntrySetTwiceIsAnErrorNamingTheEntryAndBothValues) {
  for (const std::string c : {"judder", "tei", "run", "synth"}) {
    const std::string entry = c == "tei" ? "Stop/Initial speed" : "Stop/Line pressure";
    const Result r = run_timed(c + " --set '" + entry + "=30' --set ' " + entry +
                                   " =40' --output " + q(folder("cli-checks/twice-" + c)),
                               "cli-checks/twice-" + c);
    EXPECT_EQ(r.status, 2) << c << ": " << r.log;
    EXPECT_HAS(r.log, "entry '" + entry + "' is already set by --set '" + entry + "=30'");
    EXPECT_HAS(r.log, entry + " =40");
  }
  // The same for a stage's override list in a case file (one entry twice).
  const Result r = run_timed(
      "run --set 'Judder/Overrides=Output/Sample rate=1000 | Output/Sample rate=2000' --output " +
          q(folder("cli-checks/twice-list")),
      "cli-checks/twice-list");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "entry 'Output/Sample rate' is already set");
  // sweep: a --set of the swept entry would be set twice in every case.
  const Result s = run_timed("sweep --parameter 'Stop/Line pressure' --values 30,40 --set "
                             "'Stop/Line pressure=50' --output " +
                                 q(folder("cli-checks/twice-sweep")),
                             "cli-checks/twice-sweep");
  EXPECT_EQ(s.status, 2) << s.log;
  EXPECT_HAS(s.log, "sweep --parameter 'Stop/Line pressure' is also given by --set");
  EXPECT_FALSE(fs::exists(folder("cli-checks/twice-sweep")));
}

TEST(CliInputChecks, PrintParametersWithAnInvalidSetIsAnErrorOnEverySubcommand) {
  for (const std::string c :
       {"mesh", "thermal", "judder", "compare", "run", "sweep", "synth", "close-loop", "tei"}) {
    const Result r =
        run_timed(c + " --print-parameters --set 'No such/Entry=1'", "cli-checks/print-" + c);
    EXPECT_EQ(r.status, 2) << c << ": " << r.log;
    EXPECT_HAS(r.log, "--set 'No such/Entry=1'") << c;
    // A valid --set still prints the documented defaults.
    const Result ok = run_timed(c + " --print-parameters", "cli-checks/print-ok-" + c);
    EXPECT_EQ(ok.status, 0) << c << ": " << ok.log;
  }
}

TEST(CliInputChecks, TooManyArgumentsPrintsTheUsageOnceOnEverySubcommand) {
  const fs::path d = fresh("usage");
  for (const std::string c :
       {"mesh", "thermal", "judder", "compare", "run", "sweep", "synth", "close-loop", "tei"}) {
    // close-loop takes any number of run folders: two parameter files are its "too many".
    std::ofstream(d / "a.prm") << "";
    std::ofstream(d / "b.prm") << "";
    const Result r = run_timed(c + " " + q(d / "a.prm") + " " + q(d / "b.prm") + " " + q(d),
                               "cli-checks/usage-" + c);
    EXPECT_EQ(r.status, 2) << c << ": " << r.log;
    EXPECT_HAS(r.log, "usage: brake-judder " + c) << c;
    EXPECT_EQ(r.log.find("usage: usage:"), std::string::npos) << c << ": " << r.log;
  }
}

TEST(CliInputChecks, AFractionalHarmonicOrderIsCalledNotWholeNamingTheParameter) {
  const auto message = [](const std::string& text) {
    try {
      (void)common::parse_harmonics(text, "Excitation/DTV0 harmonics");
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_HAS(message("2.5:46:0"), "Excitation/DTV0 harmonics: harmonic '2.5:46:0': order 2.5 "
                                  "must be a whole number in [1, 200]");
  EXPECT_HAS(message("0:46:0"), "order 0 must be a whole number in [1, 200]");
  EXPECT_HAS(message("201:46:0"), "order 201 must be a whole number in [1, 200]");
  EXPECT_HAS(message("nan:46:0"), "order nan must be a whole number");
  EXPECT_HAS(message("two:46:0"), "order 'two' is not a number");
  EXPECT_HAS(message("2:4x6:0"), "amplitude '4x6' is not a number");
  EXPECT_HAS(message("2:46:x"), "phase 'x' is not a number");
  EXPECT_EQ(common::parse_harmonics("2:46:0; 3.0:1:2", "x").at(1).order, 3);
  const Result r =
      run_timed("judder --set 'Excitation/DTV0 harmonics=2.5:46:0'", "cli-checks/harmonic");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "order 2.5 must be a whole number");
  EXPECT_EQ(r.log.find("non-numeric"), std::string::npos) << r.log;
}

TEST(CliInputChecks, MessagesKeepUtf8TextAndEscapeInvalidBytes) {
  const Result r = run_timed("judder --set 'Stop/Line pressure=30°C'", "cli-checks/utf8");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "'Stop/Line pressure=30°C'");
  const Result bad = run_timed("judder --set $'Stop/Line pressure=30\\xb0C'", "cli-checks/latin1");
  EXPECT_EQ(bad.status, 2) << bad.log;
  EXPECT_HAS(bad.log, "30\\xb0C");
  EXPECT_EQ(bad.log.find("30\xb0"
                         "C"),
            std::string::npos);
  const fs::path d = fresh("utf8");
  const Result missing = run_timed("judder " + q(d / "Prüfstand.prm"), "cli-checks/umlaut");
  EXPECT_EQ(missing.status, 2) << missing.log;
  EXPECT_HAS(missing.log, "parameter file '" + (d / "Prüfstand.prm").string() + "' does not exist");
}

TEST(CliInputChecks, AnEmptySweepValueIsAnErrorNamingItsPosition) {
  for (const auto& [values, expected] :
       std::vector<std::pair<std::string, std::string>>{{"45,,35", "element 2 of 3 is empty"},
                                                        {",45", "element 1 of 2 is empty"},
                                                        {"45, 35,", "element 3 of 3 is empty"}}) {
    const fs::path out = folder("cli-checks/sweep-empty");
    fs::remove_all(out);
    const Result r =
        run_timed("sweep --values '" + values + "' --output " + q(out), "cli-checks/sweep-empty");
    EXPECT_EQ(r.status, 2) << values << ": " << r.log;
    EXPECT_HAS(r.log, "sweep --values: " + expected) << values;
    EXPECT_FALSE(fs::exists(out)) << values;
  }
  EXPECT_TRUE(common::parse_double_list("", "x").empty());
  EXPECT_TRUE(common::parse_double_list("  ", "x").empty());
  EXPECT_EQ(common::parse_double_list("1, 2,3", "x").size(), 3u);
}

// The case parameters as `run` parses them, with overrides.
pipeline::CaseParameters parse_case(const std::vector<std::string>& sets) {
  common::ParameterHandler prm;
  pipeline::CaseParameters::declare(prm);
  common::apply_overrides(prm, sets);
  return pipeline::CaseParameters::parse(prm, BRAKE_SOURCE_DIR);
}

std::string case_error(const std::vector<std::string>& sets) {
  try {
    (void)parse_case(sets);
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CliInputChecks, ADtv0FileTogetherWithDtv0HarmonicsIsAnErrorNamingBoth) {
  const std::string file = "Inputs/DTV0 file=meshes/dtv0-example.csv";
  // The file with the declared default harmonics (what a saved parameters.prm holds): fine.
  EXPECT_NO_THROW((void)parse_case({file}));
  EXPECT_NO_THROW((void)parse_case({file, "Inputs/DTV0 harmonics="}));
  const std::string m = case_error({file, "Inputs/DTV0 harmonics=2:10:0"});
  EXPECT_HAS(m, "Inputs/DTV0 file ('meshes/dtv0-example.csv') and Inputs/DTV0 harmonics "
                "('2:10:0') are both given");
  // End to end: refused before any stage, no run folder.
  const fs::path out = folder("cli-checks/dtv0-twice");
  fs::remove_all(out);
  const Result r = run_timed(
      "run --set " +
          q(std::string("Inputs/DTV0 file=") + BRAKE_SOURCE_DIR + "/meshes/dtv0-example.csv") +
          " --set 'Inputs/DTV0 harmonics=2:10:0' --output " + q(out),
      "cli-checks/dtv0-twice");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "are both given");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliInputChecks, AZeroDtv0IsRefusedUpFrontNamingInputsDtv0Scale) {
  EXPECT_HAS(case_error({"Inputs/DTV0 scale=0"}), "Inputs/DTV0 scale = 0 multiplies every DTV0");
  EXPECT_HAS(case_error({"Inputs/DTV0 harmonics=2:0:0; 3:0:10"}),
             "every amplitude of Inputs/DTV0 harmonics = '2:0:0; 3:0:10' is zero");
  EXPECT_HAS(case_error({"Inputs/DTV0 harmonics="}), "no DTV0 is given");
  EXPECT_NO_THROW((void)parse_case({"Inputs/DTV0 scale=0", "Chain/Coupling=none"}));
  EXPECT_NO_THROW((void)parse_case({"Inputs/DTV0 scale=0.01"}));
  const fs::path out = folder("cli-checks/dtv0-zero");
  fs::remove_all(out);
  const Result r =
      run_timed("run --set 'Inputs/DTV0 scale=0' --output " + q(out), "cli-checks/dtv0-zero");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Inputs/DTV0 scale = 0");
  EXPECT_FALSE(fs::exists(out));
}

// A dtv0.csv whose thickness inner_um + outer_um is the same at every angle of each radius
// gives the judder no excitation (it samples the thickness variation only): all zeros, or a pure
// axial run-out (inner = -outer, 30 um first order). One reading 1 um thicker makes a DTV0.
TEST(CliInputChecks, ADtv0FileOfConstantThicknessIsAZeroDtv0NamingTheFile) {
  const fs::path d = folder("cli-checks/dtv0-file-zero");
  fs::create_directories(d);
  const auto write = [&](const std::string& name, double bump_um) {
    std::ofstream f(d / name);
    f << "angle_deg,radius_mm,inner_um,outer_um\n";
    for (const double r : {85.0, 105.0})
      for (int k = 0; k < 72; ++k) {
        const double lro = name == "zeros.csv" ? 0.0 : 30 * std::cos(k * 5 * M_PI / 180);
        f << k * 5 << ',' << r << ',' << lro + (k == 7 && r == 105.0 ? bump_um : 0.0) << ',' << -lro
          << '\n';
      }
    return (d / name).string();
  };
  for (const std::string name : {"zeros.csv", "runout.csv"}) {
    const std::string m = case_error({"Inputs/DTV0 file=" + write(name, 0)});
    EXPECT_HAS(m, "Inputs/DTV0 file = '" + (d / name).string() + "' has the same thickness");
    EXPECT_HAS(m, "each of its 2 radii");
    EXPECT_HAS(m, "the DTV0 is zero everywhere");
    // Without the comparison it is a warning, as for harmonics.
    EXPECT_NO_THROW(
        (void)parse_case({"Inputs/DTV0 file=" + (d / name).string(), "Chain/Coupling=none"}));
  }
  EXPECT_NO_THROW((void)parse_case({"Inputs/DTV0 file=" + write("bump.csv", 1.0)}));
}

// Runs f in a forked child; its exit status (0: f returned true).
template <typename F>
int in_child(F f) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    bool ok = false;
    try {
      ok = f();
    } catch (...) {
      ok = false;
    }
    std::_Exit(ok ? 0 : 1);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CliInputChecks, ASecondProcessIntoTheSameOutputFolderIsRefusedNamingTheFirst) {
  const fs::path d = fresh("lock");
  const fs::path out = d / "jt";
  const std::string me = "pid " + std::to_string(::getpid());
  {
    common::OutputFolder first(out, "judder");
    EXPECT_TRUE(fs::exists(common::FolderLock::lock_file_of(out)));
    // Another process into the same folder: refused at once, naming the folder and this pid.
    EXPECT_EQ(in_child([&] {
                try {
                  common::OutputFolder second(out, "judder");
                } catch (const common::InputError& e) {
                  const std::string m = e.what();
                  return m.find("output folder '" + out.string() + "' is in use") !=
                             std::string::npos &&
                         m.find(me + ", judder") != std::string::npos;
                }
                return false;
              }),
              0);
    // A sibling folder is not blocked.
    EXPECT_EQ(in_child([&] {
                common::OutputFolder sibling(d / "jt2", "judder");
                std::ofstream(sibling.path() / "x.txt") << "x";
                sibling.commit();
                return true;
              }),
              0);
    // The executable, a second process of its own: refused before any work.
    const Result r = run_timed("tei --quiet --output " + q(out), "cli-checks/lock-exe");
    EXPECT_EQ(r.status, 2) << r.log;
    EXPECT_HAS(r.log, "is in use");
    EXPECT_HAS(r.log, me);
    std::ofstream(first.path() / "x.txt") << "x";
    first.commit();
  }
  // Released with the object: no lock file left, the folder is free again.
  EXPECT_FALSE(fs::exists(common::FolderLock::lock_file_of(out)));
  EXPECT_TRUE(fs::is_regular_file(out / "x.txt"));
  // A lock does not survive its process: a child that takes it and dies without cleaning up
  // (as under SIGKILL) leaves the file, which the next owner takes over and removes.
  EXPECT_EQ(in_child([&] {
              new common::FolderLock(out, "output folder", "judder"); // never released
              return true;
            }),
            0);
  EXPECT_TRUE(fs::exists(common::FolderLock::lock_file_of(out)));
  {
    common::OutputFolder again(out, "judder");
    std::ofstream(again.path() / "y.txt") << "y";
    again.commit();
  }
  EXPECT_FALSE(fs::exists(common::FolderLock::lock_file_of(out)));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(d))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"jt", "jt2"}));
}

TEST(CliInputChecks, ASecondRunIntoTheSameRunFolderIsRefusedAtItsStart) {
  const fs::path d = fresh("lock-run");
  const fs::path out = d / "case";
  common::FolderLock held(out, "run --output", "run");
  const Result r = run_timed("run --output " + q(out), "cli-checks/lock-run");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "run --output '" + out.string() + "' is in use");
  EXPECT_HAS(r.log, "pid " + std::to_string(::getpid()));
  EXPECT_FALSE(fs::exists(out / "mesh"));
}

} // namespace

// `judder case.prm --print-parameters`: before, the file was ignored and the defaults printed
// (a file that did not exist: exit 0); now the parameters as the file and --set resolve them,
// each still documented, and a missing file is an error.
TEST(CliInputChecks, PrintParametersWithAParameterFilePrintsWhatTheFileResolvesTo) {
  const fs::path d = fresh("print-file");
  std::ofstream(d / "p30.prm") << "subsection Stop\n  set Line pressure = 30\nend\n";
  const Result r =
      run_timed("judder " + q(d / "p30.prm") + " --print-parameters --set 'Stop/Initial speed=600'",
                "cli-checks/print-file");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "set Line pressure            = 30   # default: 45");
  EXPECT_HAS(r.log, "set Initial speed            = 600");
  EXPECT_HAS(r.log, "[bar] Applied brake line pressure P0");
  const Result missing = run_timed("judder " + q(d / "missing.prm") + " --print-parameters",
                                   "cli-checks/print-missing");
  EXPECT_EQ(missing.status, 2) << missing.log;
  EXPECT_HAS(missing.log, "missing.prm' does not exist");
}
