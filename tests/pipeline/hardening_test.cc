// Hardening of the commands (docs/hardening.md): hostile inputs give a clear error or a warning,
// a full disk or an interruption leaves no partial file, SIGINT/SIGTERM end with 130/143 and take
// the children with them, output folders are replaced as a whole.
#include "pipeline_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace pipeline_test;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = folder("hardening") / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// brake-judder with the given arguments through /bin/sh (for ulimit and environment settings).
Result sh(const std::string& prefix, const std::string& args, const fs::path& log) {
  const std::string cmd =
      prefix + " " + BRAKE_JUDDER_EXE + " " + args + " > '" + log.string() + "' 2>&1";
  const int rc = std::system(("/bin/sh -c \"" + cmd + "\"").c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(log)};
}

// Every path below d whose name marks a temporary ("*.tmp-<pid>*").
std::vector<std::string> temporaries_in(const fs::path& d) {
  std::vector<std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(d))
    if (e.path().filename().string().find(".tmp-") != std::string::npos)
      t.push_back(e.path().string());
  return t;
}

// A running brake-judder, started without a shell; its output in log.
struct Launched {
  pid_t pid;
  fs::path log;
};

Launched launch(const std::vector<std::string>& args,
                const fs::path& log,
                const std::vector<std::string>& env = {}) {
  std::vector<std::string> all = {BRAKE_JUDDER_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::cout.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    for (const auto& e : env)
      putenv(const_cast<char*>(e.c_str()));
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv;
    for (auto& a : all)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return {pid, log};
}

int wait_status(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

// Polls until pred() or the timeout; true if pred() held.
template <typename P>
bool eventually(P&& pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred())
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return pred();
}

bool process_gone(pid_t pid) {
  const std::string status = slurp("/proc/" + std::to_string(pid) + "/status");
  return status.empty() || status.find("State:\tZ") != std::string::npos;
}

// A stand-in for python3 that behaves like a slow figure script: it records its pid, writes half
// a PNG under the final name's temporary... or, worse, in place, and then takes its time.
fs::path slow_python(const fs::path& d) {
  const fs::path p = d / "slow-python.sh";
  write_text(p, "#!/bin/sh\n"
                "# args: script mode dir\n"
                "echo $$ > '" +
                    (d / "plotter.pid").string() +
                    "'\n"
                    "printf 'half a png' > \"$3/fig12_time.png\"\n"
                    "exec sleep 60\n");
  fs::permissions(p, fs::perms::owner_all);
  return p;
}

// The judder stage on a short stop (about 2 s of simulated time at 300 rpm, 1 kHz output).
std::vector<std::string> short_judder(const fs::path& out) {
  return {"judder",   "--quiet",
          "--set",    "Stop/Initial speed=300",
          "--set",    "Output/Sample rate=1000",
          "--output", out.string()};
}

} // namespace

// ------------------------------------------------------------------------------ full disk
TEST(Hardening, MeshOnAFullDiskFailsAtTheFirstFileAndLeavesNoPartialFile) {
  const fs::path d = fresh("full_disk");
  // ulimit -f: every write beyond 200 kB fails (EFBIG) as on a full disk (ENOSPC); disc.msh of
  // the coarse disc is 243 kB. (PMIx's shared-memory store would need larger files than the
  // limit allows: its hash store instead.)
  const Result r = sh("ulimit -f 200; trap '' XFSZ; PMIX_MCA_gds=hash",
                      std::string("mesh ") + BRAKE_SOURCE_DIR + "/meshes/paper-disc-coarse.prm" +
                          " --output '" + (d / "mesh").string() + "'",
                      d / "mesh.log");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("disc.msh' failed: the file Gmsh wrote is incomplete"), std::string::npos)
      << r.log;
  EXPECT_FALSE(fs::exists(d / "mesh")) << "a partial output folder was left";
  EXPECT_TRUE(temporaries_in(d).empty());
}

// ------------------------------------------------------------------------------ judder validity
TEST(Hardening, HugeDtv0IsAnErrorNamingTheSettingNeverANegativePressure) {
  const fs::path d = fresh("huge_dtv");
  const Result r = run_subcommand("judder", "hardening/huge_dtv/out",
                                  " --quiet --set 'Excitation/DTV0 harmonics=2:5000:0'");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("Excitation/DTV0 harmonics = '2:5000:0'"), std::string::npos) << r.log;
  // Refused before the stop is simulated, by the bound the mesher and the measured-run reader
  // apply (the ninth probe: 2:600:0 and 2:900:0 ran to exit 0, the pads lifting off every turn);
  // the model's own validity check (judder/physical_validity.cc) is tested in pad_lift_off_test.
  EXPECT_NE(r.log.find("DTV0 is 10000 um peak-to-peak, beyond any brake disc's thickness "
                       "variation (at most 1000 um"),
            std::string::npos)
      << r.log;
  EXPECT_FALSE(fs::exists(d / "out"));
  const Result r600 = run_subcommand("judder", "hardening/huge_dtv/out600",
                                     " --quiet --set 'Excitation/DTV0 harmonics=2:600:0'");
  EXPECT_EQ(r600.status, 2) << r600.log;
  EXPECT_NE(r600.log.find("Excitation/DTV0 harmonics = '2:600:0': DTV0 is 1200 um peak-to-peak"),
            std::string::npos)
      << r600.log;
  // A measured file of 1200 um peak-to-peak (600 um on each face, 2nd order, 36 angles).
  {
    std::ofstream f(d / "dtv1200.csv");
    f << "angle_deg,radius_mm,inner_um,outer_um\n";
    for (int k = 0; k < 36; ++k)
      f << 10 * k << ",95.7," << 300 * std::cos(2 * 10 * k * M_PI / 180) << ","
        << 300 * std::cos(2 * 10 * k * M_PI / 180) << "\n";
  }
  const Result rf = run_subcommand("judder", "hardening/huge_dtv/outfile",
                                   " --quiet --dtv '" + (d / "dtv1200.csv").string() + "'");
  EXPECT_EQ(rf.status, 2) << rf.log;
  EXPECT_NE(rf.log.find("dtv1200.csv': DTV0 is 1200 um peak-to-peak (inner_um + outer_um over the "
                        "angles of its ring)"),
            std::string::npos)
      << rf.log;
  EXPECT_FALSE(fs::exists(d / "out600"));
  EXPECT_FALSE(fs::exists(d / "outfile"));
}

TEST(Hardening, RunWithAHugeDtv0BlamesTheCaseSettingNotAnIntermediateFile) {
  fs::remove_all(folder("hardening/huge_dtv_run"));
  // The paper's 1200 rpm (at the short case's 300 rpm the pads follow quasi-statically).
  const Result r = run_subcommand("run", "hardening/huge_dtv_run",
                                  short_case_args({{"Stop/Initial speed", "1200"}}) +
                                      " --set 'Inputs/DTV0 harmonics=2:5000:0'");
  EXPECT_EQ(r.status, 2) << r.log;
  // Refused with the case's setting before any stage (sixth probe: the mesh meshed 10 mm of
  // DTV0; then the mesh stage refused it; tenth probe: after an earlier run's report was gone).
  EXPECT_EQ(r.log.find("stage '"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("Inputs/DTV0 harmonics = '2:5000:0': DTV0 is 10000 um peak-to-peak, "
                       "beyond any brake disc's"),
            std::string::npos)
      << r.log;
  EXPECT_FALSE(fs::exists(folder("hardening/huge_dtv_run") / "mesh"));
  EXPECT_EQ(r.log.find("timeseries.csv"), std::string::npos) << r.log;
}

// ------------------------------------------------------------------------------ stale files
TEST(Hardening, ARerunReplacesTheOutputFolderSoNoStaleFileSurvives) {
  const fs::path d = fresh("stale");
  const fs::path out = d / "judder";
  auto args = short_judder(out);
  ASSERT_EQ(wait_status(launch(args, d / "first.log").pid), 0) << slurp(d / "first.log");
  ASSERT_TRUE(fs::exists(out / "analysis" / "signals.csv"));
  args.insert(args.end(), {"--set", "Output/Write analysis=false"});
  ASSERT_EQ(wait_status(launch(args, d / "second.log").pid), 0) << slurp(d / "second.log");
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "analysis")) << "analysis/ of the first run survived";
  EXPECT_TRUE(temporaries_in(d).empty());
}

TEST(Hardening, AnOutputFolderHoldingForeignFilesIsNotReplaced) {
  const fs::path d = fresh("foreign");
  write_text(d / "my_notes.txt", "mine");
  const Result r = run_subcommand("judder", "hardening/foreign", " --quiet");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("my_notes.txt"), std::string::npos) << r.log;
  EXPECT_EQ(slurp(d / "my_notes.txt"), "mine");
}

// ------------------------------------------------------------------------------ interruption
TEST(Hardening, SigtermDuringTheComputationEndsWith143AndKeepsThePreviousResults) {
  const fs::path d = fresh("sigterm");
  const fs::path out = d / "judder";
  ASSERT_EQ(wait_status(launch(short_judder(out), d / "first.log").pid), 0);
  const std::string before = slurp(out / "timeseries.csv");
  // A long stop, terminated while it integrates.
  auto args = short_judder(out);
  args[3] = "Stop/Initial speed=3000";
  args[5] = "Output/Sample rate=2000"; // above twice order 10 at 3000 rpm (the analysis's check)
  const Launched l = launch(args, d / "second.log");
  ASSERT_TRUE(
      eventually([&] { return fs::exists(d / ("judder.tmp-" + std::to_string(l.pid))); }, 30));
  kill(l.pid, SIGTERM);
  EXPECT_EQ(wait_status(l.pid), 143) << slurp(l.log);
  EXPECT_NE(slurp(l.log).find("interrupted by SIGTERM"), std::string::npos);
  EXPECT_EQ(slurp(out / "timeseries.csv"), before);
  EXPECT_TRUE(temporaries_in(d).empty());
}

// `brake-judder judder 2>&1 | head -1` (the progress goes to stderr): the reader goes away while
// the stage computes. Before, SIGPIPE killed the process where it stood (exit 141) and left its
// staging folder judder.tmp-<pid>; now the interruption's cleanup runs as for SIGTERM.
TEST(Hardening, AReaderOfTheOutputThatGoesAwayEndsWith141AndLeavesNoStagingFolder) {
  const fs::path d = fresh("sigpipe");
  const fs::path out = d / "judder";
  ASSERT_EQ(wait_status(launch(short_judder(out), d / "first.log").pid), 0);
  const std::string before = slurp(out / "timeseries.csv");
  auto args = short_judder(out);
  args.erase(args.begin() + 1); // not --quiet: the progress goes to the pipe
  args[2] = "Stop/Initial speed=3000";
  args[4] = "Output/Sample rate=2000"; // above twice order 10 at 3000 rpm (the analysis's check)
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  std::cout.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    ::close(fds[0]);
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    std::vector<std::string> all = {BRAKE_JUDDER_EXE};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    signal(SIGPIPE, SIG_DFL);
    execv(argv[0], argv.data());
    _exit(127);
  }
  ::close(fds[1]);
  // Read the first line (the run has started), wait for its staging folder, then go away.
  char first[16];
  ASSERT_GT(::read(fds[0], first, sizeof first), 0);
  ASSERT_TRUE(
      eventually([&] { return fs::exists(d / ("judder.tmp-" + std::to_string(pid))); }, 30));
  ::close(fds[0]);
  EXPECT_EQ(wait_status(pid), 141);
  EXPECT_EQ(slurp(out / "timeseries.csv"), before);
  EXPECT_TRUE(temporaries_in(d).empty());
}

// A result file beyond the file size limit (`ulimit -f`, a quota): before, SIGXFSZ killed the
// process (exit 153) with a truncated CSV inside its staging folder, which stayed; now the write
// fails as on a full disk: an error naming the file, nothing staged left, the earlier results kept.
TEST(Hardening, AFileBeyondTheSizeLimitIsAnErrorNamingTheFileAndLeavesNoStagingFolder) {
  const fs::path d = fresh("sigxfsz");
  const fs::path out = d / "judder";
  ASSERT_EQ(wait_status(launch(short_judder(out), d / "first.log").pid), 0);
  const std::string before = slurp(out / "timeseries.csv");
  ASSERT_GT(before.size(), 200000u);
  std::string args;
  for (const auto& a : short_judder(out))
    args += " '" + a + "'";
  // 256 blocks of 512 bytes (POSIX sh): 128 kB, below the time series' size.
  const Result r = sh("ulimit -f 256;", args, d / "second.log");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("timeseries.csv"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("File too large"), std::string::npos) << r.log;
  EXPECT_EQ(slurp(out / "timeseries.csv"), before);
  EXPECT_TRUE(temporaries_in(d).empty());
}

// `run` of the short coarse case into `out`: short_case_args() as separate arguments (it is
// written for a shell), with the given Thermal/Overrides.
std::vector<std::string> short_run_args(const fs::path& out, const std::string& thermal) {
  std::vector<std::string> args = {"run", "--output", out.string()};
  for (const std::string& set :
       {"Mesh/Parameter file=" + std::string(BRAKE_SOURCE_DIR) + "/meshes/paper-disc-coarse.prm",
        std::string("Stop/Initial speed=300"),
        std::string("Judder/Overrides=Output/Sample rate=1000"),
        std::string("Analysis/Overrides=Analysis/Judder order=2"),
        "Thermal/Overrides=" + thermal})
    args.insert(args.end(), {"--set", set});
  return args;
}

TEST(Hardening, CtrlCDuringRunEndsWith130AndTheRerunResumesTheFinishedStages) {
  const fs::path d = fresh("sigint_run");
  const fs::path out = d / "case";
  const std::vector<std::string> args = short_run_args(
      out, "Time stepping/Time step=0.05 | Time stepping/Output interval=0.05 | "
           "Output/ParaView interval=0.5");
  const Launched l = launch(args, d / "first.log");
  ASSERT_TRUE(
      eventually([&] { return slurp(l.log).find("---- stage thermal") != std::string::npos; }, 120))
      << slurp(l.log);
  kill(l.pid, SIGINT);
  EXPECT_EQ(wait_status(l.pid), 130) << slurp(l.log);
  EXPECT_TRUE(temporaries_in(d).empty());
  EXPECT_TRUE(fs::exists(out / "mesh" / "stage.json"));
  EXPECT_TRUE(fs::exists(out / "judder" / "without_tm" / "stage.json"));
  EXPECT_FALSE(fs::exists(out / "thermal"));
  const Launched again = launch(args, d / "second.log");
  ASSERT_EQ(wait_status(again.pid), 0) << slurp(again.log);
  const std::string log = slurp(again.log);
  EXPECT_NE(log.find("reusing finished stage mesh"), std::string::npos) << log;
  EXPECT_NE(log.find("reusing finished stage judder (without T-M)"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(out / "report" / "report.md"));
}

// SIGTERM (a batch system's kill) in the middle of the thermal stage, after its first checkpoint:
// the command ends with 143 and its message, no staging folder is left (MPI_Init, done lazily by
// that stage, had replaced the SIGTERM handler: the process died at once, without a word, and
// left thermal.tmp-<pid>; SIGINT was not affected), the
// checkpoint stays, and the next `run` resumes the stage from it and ends with the tables of an
// uninterrupted run, digit for digit (docs/fe_thermal.md "Checkpoint and resume").
TEST(Hardening, SigtermInTheThermalStageKeepsItsCheckpointAndTheRerunResumesToTheSameResult) {
  const fs::path d = fresh("sigterm_thermal");
  const auto args_for = [](const fs::path& out) {
    return short_run_args(out, "Time stepping/Time step=0.01 | Time stepping/Output "
                               "interval=0.05 | Output/ParaView interval=0.5 | "
                               "Checkpoint/Interval=0.25");
  };
  const Launched ref = launch(args_for(d / "reference"), d / "reference.log");
  ASSERT_EQ(wait_status(ref.pid), 0) << slurp(ref.log);

  const fs::path out = d / "case";
  const Launched l = launch(args_for(out), d / "first.log");
  ASSERT_TRUE(eventually(
      [&] { return fs::exists(out / "thermal.checkpoint" / "checkpoint.json"); }, 300))
      << slurp(l.log);
  kill(l.pid, SIGTERM);
  EXPECT_EQ(wait_status(l.pid), 143) << slurp(l.log);
  EXPECT_NE(slurp(l.log).find("interrupted by SIGTERM"), std::string::npos) << slurp(l.log);
  EXPECT_TRUE(temporaries_in(d).empty()) << temporaries_in(d).front();
  EXPECT_FALSE(fs::exists(out / "thermal")) << "the interrupted stage's results";
  ASSERT_TRUE(fs::exists(out / "thermal.checkpoint" / "checkpoint.json"));

  const Launched again = launch(args_for(out), d / "second.log");
  ASSERT_EQ(wait_status(again.pid), 0) << slurp(again.log);
  const std::string log = slurp(again.log);
  EXPECT_NE(log.find("reusing finished stage judder (without T-M)"), std::string::npos) << log;
  EXPECT_NE(log.find("thermal: resuming from the checkpoint at t = "), std::string::npos) << log;
  for (const char* table : {"dtvT.csv", "sensors.csv", "energy.csv", "face_displacement.csv"})
    EXPECT_EQ(slurp(out / "thermal" / table), slurp(d / "reference" / "thermal" / table))
        << table << " of the resumed run differs from the uninterrupted one";
  EXPECT_EQ(slurp(out / "judder" / "with_tm" / "timeseries.csv"),
            slurp(d / "reference" / "judder" / "with_tm" / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "thermal.checkpoint")) << "removed once the stage completed";
}

TEST(Hardening, CtrlCWhileTheFiguresAreDrawnEndsWith130AndLeavesNoPartialPngOrPlotter) {
  const fs::path d = fresh("sigint_plot");
  const fs::path out = d / "judder";
  const fs::path py = slow_python(d);
  const Launched l =
      launch(short_judder(out), d / "run.log", {"BRAKE_JUDDER_PYTHON=" + py.string()});
  ASSERT_TRUE(eventually([&] { return fs::exists(d / "plotter.pid"); }, 60)) << slurp(l.log);
  const pid_t plotter = std::stoi(slurp(d / "plotter.pid"));
  kill(l.pid, SIGINT);
  EXPECT_EQ(wait_status(l.pid), 130) << slurp(l.log);
  EXPECT_TRUE(eventually([&] { return process_gone(plotter); }, 10)) << "the plotter still runs";
  EXPECT_FALSE(fs::exists(out)) << "a partial output folder was left";
  fs::remove(d / "plotter.pid");
  EXPECT_TRUE(temporaries_in(d).empty());
}

TEST(Hardening, KillingBrakeJudderAlsoEndsItsPlotter) {
  const fs::path d = fresh("sigkill_plot");
  const fs::path py = slow_python(d);
  const Launched l =
      launch(short_judder(d / "judder"), d / "run.log", {"BRAKE_JUDDER_PYTHON=" + py.string()});
  ASSERT_TRUE(eventually([&] { return fs::exists(d / "plotter.pid"); }, 60)) << slurp(l.log);
  const pid_t plotter = std::stoi(slurp(d / "plotter.pid"));
  kill(l.pid, SIGKILL);
  wait_status(l.pid);
  EXPECT_TRUE(eventually([&] { return process_gone(plotter); }, 10))
      << "the orphaned plotter goes on";
  EXPECT_FALSE(fs::exists(d / "judder"));
}

TEST(Hardening, AFailingPlotScriptIsAnErrorNotASuccess) {
  const fs::path d = fresh("plot_fails");
  const fs::path py = d / "failing-python.sh";
  write_text(py, "#!/bin/sh\necho 'Traceback: something broke' >&2\nexit 1\n");
  fs::permissions(py, fs::perms::owner_all);
  const Launched l =
      launch(short_judder(d / "judder"), d / "run.log", {"BRAKE_JUDDER_PYTHON=" + py.string()});
  EXPECT_EQ(wait_status(l.pid), 1) << slurp(l.log);
  EXPECT_NE(slurp(l.log).find("failed with status 1"), std::string::npos) << slurp(l.log);
  EXPECT_FALSE(fs::exists(d / "judder"));
}

// ------------------------------------------------------------------------------ sweep, .prm
TEST(Hardening, SweepWithADuplicateValueIsRejectedBeforeAnyCaseStarts) {
  const fs::path d = fresh("sweep_dup");
  const Result r = run_subcommand("sweep", "hardening/sweep_dup/out", " --values '45, 45'");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("45 appears twice"), std::string::npos) << r.log;
  EXPECT_EQ(r.log.find("starting case"), std::string::npos) << r.log;
  const Result r2 = run_subcommand("sweep", "hardening/sweep_dup/out2", " --values '45, 45.0'");
  EXPECT_EQ(r2.status, 2) << r2.log;
}

TEST(Hardening, AnEmptyParameterFileWarnsThatTheDefaultsAreUsed) {
  const fs::path d = fresh("empty_prm");
  write_text(d / "empty.prm", "# nothing set here\n");
  const Result r =
      run_subcommand("judder", "hardening/empty_prm/out",
                     " " + (d / "empty.prm").string() + " --quiet --set 'Stop/Initial speed=300'");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_NE(r.log.find("empty.prm' sets no parameter"), std::string::npos) << r.log;
}

// ------------------------------------------------------------------------------ thermal input
TEST(Hardening, ThermalOnAMeshCutInsideItsNodesIsAClearErrorNotACrash) {
  const fs::path d = fresh("msh_cut");
  ASSERT_EQ(run_subcommand("mesh", "hardening/msh_cut/mesh",
                           std::string(" ") + BRAKE_SOURCE_DIR + "/meshes/paper-disc-coarse.prm")
                .status,
            0);
  const std::string msh = slurp(d / "mesh" / "disc.msh");
  const std::size_t nodes = msh.find("$Nodes"), end = msh.find("$EndNodes");
  ASSERT_NE(end, std::string::npos);
  const std::string half = msh.substr(0, msh.size() / 2);
  const std::string at_line = msh.substr(0, msh.rfind('\n', (nodes + end) / 2) + 1);
  for (const auto& [name, text] :
       std::vector<std::pair<std::string, std::string>>{{"half", half}, {"line", at_line}}) {
    write_text(d / (name + ".msh"), text);
    const Result r = run_subcommand("thermal", "hardening/msh_cut/out-" + name,
                                    " --quiet --mesh " + (d / (name + ".msh")).string());
    EXPECT_EQ(r.status, 2) << name << ": " << r.log;
    EXPECT_NE(r.log.find(name + ".msh:"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("cut short"), std::string::npos) << r.log;
  }
}

TEST(Hardening, AThermalRefinementThatCannotFitIsRefusedUpFront) {
  const fs::path d = fresh("too_fine");
  ASSERT_EQ(run_subcommand("mesh", "hardening/too_fine/mesh",
                           std::string(" ") + BRAKE_SOURCE_DIR + "/meshes/paper-disc-coarse.prm")
                .status,
            0);
  // Three refinements of degree 2: an estimated 480 GB (fe_thermal/problem_size.h). Without the
  // up-front estimate the stage would refine and assemble for minutes and end in bad_alloc.
  const Result r = run_subcommand("thermal", "hardening/too_fine/out",
                                  " --quiet --mesh " + (d / "mesh" / "disc.msh").string() +
                                      " --set 'Mesh/Global refinements=3'"
                                      " --set 'Mesh/Finite element degree=2'");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("Mesh/Global refinements = 3"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("GB"), std::string::npos) << r.log;
}

// A time step many orders below the stop's time scales: before, `thermal` accepted 1e-9 s and
// set out on 6e9 steps (and the step count did not fit its integer); now it is refused before
// anything is assembled.
TEST(Hardening, AThermalTimeStepThatMakesBillionsOfStepsIsRefusedUpFront) {
  const fs::path d = fresh("tiny_step");
  ASSERT_EQ(run_subcommand("mesh", "hardening/tiny_step/mesh",
                           std::string(" ") + BRAKE_SOURCE_DIR + "/meshes/paper-disc-coarse.prm")
                .status,
            0);
  const Result r = run_subcommand("thermal", "hardening/tiny_step/out",
                                  " --quiet --mesh " + (d / "mesh" / "disc.msh").string() +
                                      " --set 'Time stepping/Time step=1e-9'"
                                      " --set 'Time stepping/Output interval=1e-6'");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("Time stepping/Time step = 1e-09 s makes"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("at most 1000000 steps"), std::string::npos) << r.log;
}

// The disc-pad stiffness beyond the stiffest real pad: before, 1e12 N/m (then its declared
// maximum) sat silent for tens of minutes in the start-up run; now the range ends at 1e10
// (docs/judder.md, Integrator) and the entry is refused by name.
TEST(Hardening, ADiscPadStiffnessBeyondTheStiffestPadIsRefusedByName) {
  const Result r = run_subcommand(
      "judder", "hardening/stiff_pad",
      " --quiet --set 'Stop/Initial speed=300' --set 'Caliper/Disc-pad stiffness=1e12'");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("Disc-pad stiffness"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("1e12"), std::string::npos) << r.log;
}

// A line pressure beyond the friction table: legal (the factors are extended linearly), but the
// curve is then a guess. Before, 300 bar ran with a peak mu of 0.13 (0.459 at the table's 45
// bar) without a word; now a warning names both and the table's pressures.
TEST(Hardening, ALinePressureBeyondTheFrictionTableWarnsWithThePeakMuItComesTo) {
  const std::string common_args = " --quiet --set 'Stop/Initial speed=300' --set "
                                  "'Output/Sample rate=1000' --set 'Analysis/Judder order=2'";
  const Result beyond = run_subcommand("judder", "hardening/p_beyond",
                                       common_args + " --set 'Stop/Line pressure=60'");
  EXPECT_EQ(beyond.status, 0) << beyond.log;
  EXPECT_NE(beyond.log.find("warning: Stop/Line pressure = 60 bar lies outside Friction/Table "
                            "pressures (15-45 bar)"),
            std::string::npos)
      << beyond.log;
  EXPECT_NE(beyond.log.find("at 45 bar"), std::string::npos) << beyond.log;
  const Result inside = run_subcommand("judder", "hardening/p_inside",
                                       common_args + " --set 'Stop/Line pressure=30'");
  EXPECT_EQ(inside.status, 0) << inside.log;
  EXPECT_EQ(inside.log.find("warning"), std::string::npos) << inside.log;
}

// A rotating inertia that stops the disc before its first revolution: before, 1e-12 kg m^2 ended
// in "Rosenbrock integrator: step size 1e-14 s ... below the minimum", naming no parameter.
TEST(Hardening, ARotatingInertiaThatStopsTheDiscWithinARevolutionIsRefusedByName) {
  const Result r = run_subcommand("judder", "hardening/no_inertia",
                                  " --quiet --set 'Stop/Rotating inertia=1e-12'");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("before its first revolution"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("Stop/Rotating inertia"), std::string::npos) << r.log;
  EXPECT_EQ(r.log.find("Rosenbrock"), std::string::npos) << r.log;
}

// A mesh written in millimetres (the disc's coordinates times 1000): before, `thermal` failed
// when it looked up the first pad grid point ("not on the mesh face"), with no word about units;
// now the friction faces' radii are checked against the pads' before anything is assembled.
TEST(Hardening, AMeshInMillimetresIsAnErrorThatSaysSo) {
  const fs::path d = fresh("mesh_mm");
  ASSERT_EQ(run_subcommand("mesh", "hardening/mesh_mm/mesh",
                           std::string(" ") + BRAKE_SOURCE_DIR + "/meshes/paper-disc-coarse.prm")
                .status,
            0);
  // The MSH 4.1 $Nodes section: per entity block a header "dim tag parametric n", n tags, then
  // n lines "x y z"; scale the coordinates.
  std::istringstream in(slurp(d / "mesh" / "disc.msh"));
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    out << line << "\n";
    if (line != "$Nodes")
      continue;
    std::getline(in, line);
    out << line << "\n";
    std::size_t blocks = 0;
    std::istringstream(line) >> blocks;
    for (std::size_t b = 0; b < blocks; ++b) {
      std::getline(in, line);
      out << line << "\n";
      int dim = 0, tag = 0, parametric = 0;
      std::size_t n = 0;
      std::istringstream(line) >> dim >> tag >> parametric >> n;
      for (std::size_t k = 0; k < n; ++k) {
        std::getline(in, line);
        out << line << "\n";
      }
      for (std::size_t k = 0; k < n; ++k) {
        std::getline(in, line);
        double x = 0, y = 0, z = 0;
        std::istringstream(line) >> x >> y >> z;
        out << std::setprecision(17) << 1e3 * x << " " << 1e3 * y << " " << 1e3 * z << "\n";
      }
    }
  }
  write_text(d / "disc_mm.msh", out.str());
  const Result r = run_subcommand("thermal", "hardening/mesh_mm/out",
                                  " --quiet --mesh " + (d / "disc_mm.msh").string());
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("a mesh in millimetres?"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("Brake/Pad inner radius"), std::string::npos) << r.log;
}
