// What a command may delete (docs/hardening.md, "Output folders are replaced as a whole"): never
// its own input, never a measured run, never a user's files in the thermal checkpoint folder;
// `run` and `sweep` write only into their own (or empty) folders; Case/Name is one folder name.
// Each case runs the executable and checks the files afterwards.
#include "common/errors.h"
#include "pipeline/case_run.h"
#include "pipeline_test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <sys/wait.h>

namespace fs = std::filesystem;
using namespace pipeline_test;

namespace {

fs::path fresh(const std::string& name) {
  return fresh_folder("safety", name);
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// The coarse disc (mesh stage) into `out`.
Result coarse_mesh(const fs::path& out, const std::string& log) {
  return run_command_line("mesh " + q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm") +
                              " --quiet --set 'Output/Write VTU=false' --output " + q(out),
                          log);
}

// A short judder stop into `out`.
Result short_judder(const fs::path& out, const std::string& extra, const std::string& log) {
  return run_command_line("judder --quiet --set 'Stop/Initial speed=300' --set 'Output/Sample "
                          "rate=1000' --set 'Output/Write analysis=false' --output " +
                              q(out) + extra,
                          log);
}

// A short thermal stage (0.2 s) on `mesh` into `out`.
Result short_thermal(const fs::path& mesh,
                     const fs::path& out,
                     const std::string& extra,
                     const std::string& log) {
  return run_command_line("thermal --quiet --mesh " + q(mesh) +
                              " --set 'Time stepping/Time step=0.05' --set 'Time stepping/End "
                              "time=0.2' --set 'Time stepping/Output interval=0.05' --output " +
                              q(out) + extra,
                          log);
}

#define EXPECT_LOG_HAS(r, fragment)                                                                \
  EXPECT_NE((r).log.find(fragment), std::string::npos) << "missing \"" << (fragment) << "\" in\n"  \
                                                       << (r).log

} // namespace

// ---------------------------------------------------------------- 1. the command's own input
TEST(Hardening, AnOutputFolderHoldingTheCommandsOwnInputIsRefusedAndTheInputKept) {
  const fs::path d = fresh("own_input");
  ASSERT_EQ(coarse_mesh(d / "m00", "safety/own_input/mesh").status, 0);
  const std::string mesh = slurp(d / "m00" / "disc.msh");
  ASSERT_FALSE(mesh.empty());

  // thermal --mesh m00/disc.msh --output m00: deleted disc.msh with exit 0.
  Result r = short_thermal(d / "m00" / "disc.msh", d / "m00", "", "safety/own_input/thermal");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_LOG_HAS(r, "thermal --output '" + (d / "m00").string() + "' contains the mesh (--mesh");
  EXPECT_LOG_HAS(r, (d / "m00" / "disc.msh").string());
  EXPECT_EQ(slurp(d / "m00" / "disc.msh"), mesh);

  // The same through a symbolic link to the folder.
  fs::create_directory_symlink(d / "m00", d / "link");
  r = short_thermal(d / "m00" / "disc.msh", d / "link", "", "safety/own_input/thermal_link");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_LOG_HAS(r, "contains the mesh");
  EXPECT_EQ(slurp(d / "m00" / "disc.msh"), mesh);

  // compare --without j06/timeseries.csv --output j06.
  ASSERT_EQ(short_judder(d / "j02", "", "safety/own_input/j02").status, 0);
  ASSERT_EQ(short_judder(d / "j06", "", "safety/own_input/j06").status, 0);
  const std::string series = slurp(d / "j06" / "timeseries.csv");
  r = run_command_line("compare --quiet --without " + q(d / "j06" / "timeseries.csv") + " --with " +
                           q(d / "j02" / "timeseries.csv") + " --output " + q(d / "j06"),
                       "safety/own_input/compare");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_LOG_HAS(r, "compare --output '" + (d / "j06").string() + "' contains --without");
  EXPECT_EQ(slurp(d / "j06" / "timeseries.csv"), series);

  // judder --dtvT th/dtvT.csv --output th: deleted the thermal results.
  ASSERT_EQ(short_thermal(d / "m00" / "disc.msh", d / "th", "", "safety/own_input/th").status, 0)
      << slurp(folder("safety/own_input/th.log"));
  const std::string dtvT = slurp(d / "th" / "dtvT.csv");
  r = short_judder(d / "th", " --dtvT " + q(d / "th" / "dtvT.csv"), "safety/own_input/judder");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_LOG_HAS(r, "contains the thermal table (--dtvT");
  EXPECT_EQ(slurp(d / "th" / "dtvT.csv"), dtvT);

  // A parameter file inside the output folder (any command).
  write_text(d / "j02" / "my.prm", "subsection Stop\n  set Initial speed = 300\nend\n");
  r = run_command_line("judder " + q(d / "j02" / "my.prm") + " --output " + q(d / "j02"),
                       "safety/own_input/prm");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_LOG_HAS(r, "contains the parameter file");
  EXPECT_TRUE(fs::exists(d / "j02" / "my.prm"));
  EXPECT_TRUE(fs::exists(d / "j02" / "timeseries.csv"));
}

// ---------------------------------------------------------------- 2. measured runs
TEST(Hardening, AMeasuredRunIsNeverReplacedByAnotherCommandEvenWithItsManifest) {
  const fs::path d = fresh("measured_run");
  Result r =
      run_command_line("synth --quiet --set 'Stop/Initial speed=300' --output " + q(d / "r5"),
                       "safety/measured_run/synth");
  ASSERT_EQ(r.status, 0) << r.log;
  const std::string channels = slurp(d / "r5" / "channels.csv");
  r = short_judder(d / "r5", "", "safety/measured_run/judder");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_LOG_HAS(r, "'" + (d / "r5").string() + "' holds a measured run");
  for (const char* f : {"run.json", "channels.csv", "dtv0.csv"})
    EXPECT_TRUE(fs::exists(d / "r5" / f)) << f;
  EXPECT_EQ(slurp(d / "r5" / "channels.csv"), channels);
  // synth may rewrite the run it wrote.
  r = run_command_line("synth --quiet --set 'Stop/Initial speed=300' --output " + q(d / "r5"),
                       "safety/measured_run/synth_again");
  EXPECT_EQ(r.status, 0) << r.log;
  // The shipped example run carries the manifest too.
  fs::copy(fs::path(BRAKE_SOURCE_DIR) / "closeloop/examples/synthetic-stop-45bar-1200rpm",
           d / "example", fs::copy_options::recursive);
  ASSERT_TRUE(fs::exists(d / "example" / ".brake-judder-output"));
  r = short_judder(d / "example", "", "safety/measured_run/example");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_LOG_HAS(r, "holds a measured run");
  EXPECT_TRUE(fs::exists(d / "example" / "run.json"));
  EXPECT_TRUE(fs::exists(d / "example" / "channels.csv"));
}

// ---------------------------------------------------------------- 3. the checkpoint folder
TEST(Hardening, TheThermalCheckpointFolderNeverDeletesAUsersFiles) {
  const fs::path d = fresh("checkpoint_folder");
  ASSERT_EQ(coarse_mesh(d / "m01", "safety/checkpoint_folder/mesh").status, 0);
  fs::create_directories(d / "usr");
  write_text(d / "usr" / "notes.txt", "x");
  fs::copy_file(d / "m01" / "disc.msh", d / "usr" / "disc.msh");
  const std::string interval = " --set 'Checkpoint/Interval=0.1'";
  Result r = short_thermal(d / "usr" / "disc.msh", d / "th",
                           " --set 'Checkpoint/Folder=" + (d / "usr").string() + "'" + interval,
                           "safety/checkpoint_folder/usr");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_LOG_HAS(r, "Checkpoint/Folder '" + (d / "usr").string() + "' holds files");
  EXPECT_LOG_HAS(r, "notes.txt");
  EXPECT_EQ(slurp(d / "usr" / "notes.txt"), "x");
  EXPECT_TRUE(fs::exists(d / "usr" / "disc.msh"));
  EXPECT_FALSE(fs::exists(d / "th"));

  // A regular file, or a path below one: a clear error naming the parameter.
  write_text(d / "afile", "x");
  for (const fs::path& cp : {d / "afile", d / "afile" / "sub"}) {
    r = short_thermal(d / "m01" / "disc.msh", d / "th",
                      " --set 'Checkpoint/Folder=" + cp.string() + "'" + interval,
                      "safety/checkpoint_folder/file");
    EXPECT_EQ(r.status, 2) << r.log;
    EXPECT_LOG_HAS(r, "Checkpoint/Folder '" + cp.string() + "'");
    EXPECT_EQ(r.log.find("internal error"), std::string::npos) << r.log;
  }
  EXPECT_EQ(slurp(d / "afile"), "x");

  // A folder of its own: the checkpoints are written there and removed when the stage
  // completes, the folder with them.
  r = short_thermal(d / "m01" / "disc.msh", d / "th",
                    " --set 'Checkpoint/Folder=" + (d / "cp").string() + "'" + interval,
                    "safety/checkpoint_folder/own");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_TRUE(fs::exists(d / "th" / "dtvT.csv"));
  EXPECT_FALSE(fs::exists(d / "cp"));
}

// ---------------------------------------------------------------- 5. Case/Name
TEST(Hardening, CaseNameMustBeOnePlainFolderName) {
  // Without --output the run goes to results/<Case/Name> below the working directory d: '..'
  // was d itself, '.' results/ itself, a newline a folder that failed three stages later.
  const fs::path d = fresh("case_name");
  for (const std::string& name : {std::string(".."), std::string("."), std::string("a/b"),
                                  std::string("a\nb"), std::string("a\\b")}) {
    const fs::path log = folder("safety/case_name.log");
    const int rc = std::system(("cd " + q(d) + " && " + BRAKE_JUDDER_EXE +
                                " run --set 'Case/Name=" + name + "' > " + q(log) + " 2>&1")
                                   .c_str());
    const Result r{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(log)};
    EXPECT_EQ(r.status, 2) << name << ": " << r.log;
    EXPECT_LOG_HAS(r, "Case/Name: '");
    EXPECT_LOG_HAS(r, "is not a usable case name");
  }
  EXPECT_TRUE(fs::is_empty(d)) << "a folder was created in the working directory";
}

// ---------------------------------------------------------------- 4. run and sweep folders
TEST(Hardening, RunAndSweepRefuseAFolderThatIsNotTheirOwn) {
  const fs::path d = fresh("run_folder");
  fs::create_directories(d / "usr");
  write_text(d / "usr" / "notes.txt", "x");
  Result r =
      run_command_line("synth --quiet --set 'Stop/Initial speed=300' --output " + q(d / "measured"),
                       "safety/run_folder/synth");
  ASSERT_EQ(r.status, 0) << r.log;
  for (const char* command : {"run", "sweep"})
    for (const fs::path& out : {d / "usr", d / "measured"}) {
      r = run_command_line(std::string(command) + " --quiet --output " + q(out),
                           "safety/run_folder/" + std::string(command));
      EXPECT_EQ(r.status, 2) << r.log;
      EXPECT_LOG_HAS(r, std::string(command) + " --output '");
      EXPECT_LOG_HAS(r, out.string());
      EXPECT_LOG_HAS(r, out == d / "usr" ? "notes.txt" : "channels.csv");
      EXPECT_EQ(r.log.find("starting case"), std::string::npos) << r.log;
    }
  EXPECT_EQ(fs::directory_iterator(d / "usr")->path().filename(), "notes.txt");
  EXPECT_FALSE(fs::exists(d / "usr" / "mesh"));
  EXPECT_FALSE(fs::exists(d / "measured" / "inputs"));
  EXPECT_FALSE(fs::exists(d / "measured" / "original.prm"));
  // The case file inside the run folder.
  write_text(d / "usr" / "case.prm", "subsection Stop\n  set Initial speed = 300\nend\n");
  r = run_command_line("run " + q(d / "usr" / "case.prm") + " --output " + q(d / "usr"),
                       "safety/run_folder/case");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_LOG_HAS(r, "contains the case file");
}

// The folders `run` and `sweep` accept: their own layout (what a finished, a failed and an
// interrupted run leave), never anything else (unit test of the check the commands call).
TEST(Hardening, RunAndSweepAcceptTheirOwnEarlierFolders) {
  const fs::path d = fresh("own_folders");
  const auto touch = [](const fs::path& p) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x";
  };
  const auto error_of = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const fs::path run = d / "sweep" / "default_stop-initial-speed_300";
  for (const char* f :
       {"original.prm", "parameters.prm", "parameters.json", "summary.json", "run.log",
        "report-figures.log", "summary.tmp-123.json", "inputs/mesh.prm", "mesh/disc.msh",
        "judder/without_tm/timeseries.csv", "thermal/dtvT.csv", "thermal.checkpoint/state.bin",
        "thermal_pass2/dtvT.csv", "thermal_pass2.checkpoint/state.bin", "compare/comparison.json",
        "report/report.md", "thermal.tmp-77/x"})
    touch(run / f);
  for (const char* f : {"sweep.csv", "sweep.meta.json", "sweep.json", "sweep.png"})
    touch(d / "sweep" / f);
  EXPECT_EQ(error_of([&] { pipeline::require_run_folder(run, "run --output"); }), "");
  EXPECT_EQ(error_of([&] { pipeline::require_run_folder(d / "new", "run --output"); }), "");
  EXPECT_EQ(error_of([&] { pipeline::require_sweep_folder(d / "sweep", "sweep --output"); }), "");
  // One foreign entry in the case folder: neither is accepted any more.
  touch(run / "notes.txt");
  EXPECT_NE(error_of([&] { pipeline::require_run_folder(run, "run --output"); }).find("notes.txt"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              pipeline::require_sweep_folder(d / "sweep", "sweep --output");
            }).find("default_stop-initial-speed_300/"),
            std::string::npos);
  touch(d / "thermal_passx" / "a");
  EXPECT_NE(
      error_of([&] { pipeline::require_run_folder(d, "run --output"); }).find("thermal_passx"),
      std::string::npos);
}
