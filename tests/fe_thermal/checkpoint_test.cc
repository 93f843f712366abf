// Checkpoint and resume of `brake-judder thermal` (issue 12): a run killed (SIGKILL, no chance
// to clean up) after a checkpoint resumes from it on the next invocation with the same inputs
// and gives the uninterrupted run's results; a checkpoint of other inputs is ignored; the
// checkpoint is removed when the stage completes.
#include "thermal_test_support.h"

#include "common/csv_table.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const fs::path tmp = fs::path(BRAKE_TEST_TMP) / "checkpoint";

// A T-M stop long enough to be caught mid-way: 2 s in 200 steps, checkpoints every 0.2 s.
std::string arguments(const fs::path& mesh, const fs::path& out, const std::string& extra = "") {
  return "--mesh " + mesh.string() + " --output " + out.string() +
         " --set \"Time stepping/End time=2\" --set \"Stop/Stop duration=2.5\""
         " --set \"Coupling/Pressure grid angles=36\" --set \"Output/Angles=36\""
         " --set \"Output/ParaView interval=0.25\" --set \"Output/Map times=0.5, 1.5\""
         " --set \"Checkpoint/Interval=0.2\"" +
         extra;
}

double checkpoint_time(const fs::path& folder) {
  std::ifstream in(folder / "checkpoint.json");
  if (!in.good())
    return -1;
  try {
    return nlohmann::json::parse(in).at("time_s").get<double>();
  } catch (const std::exception&) {
    return -1;
  }
}

// Starts the command, waits for a checkpoint at t >= t_kill, SIGKILLs it. Returns false if the
// run finished first.
bool run_and_kill(const std::string& args,
                  const fs::path& log,
                  const fs::path& checkpoint,
                  double t_kill) {
  const std::string cmd =
      "exec " + std::string(BRAKE_JUDDER_EXE) + " thermal " + args + " > " + log.string() + " 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  bool killed = false;
  for (int i = 0; i < 60000; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid)
      return false; // finished (or failed) before it could be interrupted
    if (checkpoint_time(checkpoint) >= t_kill - 1e-9) {
      kill(pid, SIGKILL);
      killed = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return killed && WIFSIGNALED(status);
}

std::vector<std::vector<double>> table(const fs::path& file) {
  return common::read_csv(file).rows;
}

double max_relative_difference(const fs::path& a, const fs::path& b) {
  const auto x = table(a), y = table(b);
  EXPECT_EQ(x.size(), y.size()) << a;
  double scale = 0, diff = 0;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    EXPECT_EQ(x[i].size(), y[i].size());
    for (std::size_t j = 0; j < std::min(x[i].size(), y[i].size()); ++j) {
      scale = std::max(scale, std::abs(x[i][j]));
      diff = std::max(diff, std::abs(x[i][j] - y[i][j]));
    }
  }
  return diff / std::max(scale, 1e-300);
}

} // namespace

// Both mechanics solvers: the direct one, and CG + AMG whose initial guess is built from the
// last solutions (that history is part of the checkpoint); and the direct one with the pads'
// thermal expansion, whose stored station energies are part of the checkpoint.
class CheckpointResume : public testing::TestWithParam<std::string> {};

TEST_P(CheckpointResume, AKilledRunResumesFromItsLastCheckpointAndGivesTheUninterruptedResult) {
  // Every file of this instance is named by its solver: CTest runs both instances at once.
  const std::string param = GetParam();
  const bool pad_expansion = param == "direct-pad-expansion";
  const std::string solver = param; // names this instance's files
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp / ("disc_" + solver + ".msh"));
  const std::string extra =
      " --set \"Mechanics/Solver=" + std::string(pad_expansion ? "direct" : param) + "\"" +
      (pad_expansion ? " --set \"Pad contact/Pad thermal expansion=true\"" : "");
  const fs::path whole = tmp / ("whole_" + solver), resumed = tmp / ("resumed_" + solver);
  const fs::path checkpoint = tmp / ("resumed_" + solver + ".checkpoint");
  fs::remove_all(whole);
  fs::remove_all(resumed);
  fs::remove_all(checkpoint);
  ASSERT_EQ(fe_thermal_test::run_thermal(arguments(mesh, whole, extra),
                                         tmp / ("whole_" + solver + ".log"))
                .status,
            0);
  EXPECT_FALSE(fs::exists(tmp / ("whole_" + solver + ".checkpoint")))
      << "removed once the stage completed";

  ASSERT_TRUE(run_and_kill(arguments(mesh, resumed, extra), tmp / ("killed_" + solver + ".log"),
                           checkpoint, 0.6))
      << "the run finished before it could be interrupted: lengthen it";
  EXPECT_FALSE(fs::exists(resumed / "summary.json"));
  const double t_checkpoint = checkpoint_time(checkpoint);
  ASSERT_GT(t_checkpoint, 0.5);
  // A caller that empties the output folder before the rerun (the pipeline does) loses nothing.
  fs::remove_all(resumed);

  const auto r = fe_thermal_test::run_thermal(arguments(mesh, resumed, extra),
                                              tmp / ("resumed_" + solver + ".log"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("resuming from the checkpoint at t = "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(checkpoint));
  std::ifstream js(resumed / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_NEAR(j.at("resumed_from_time_s").get<double>(), t_checkpoint, 1e-12);
  if (pad_expansion) { // the pads' growth continues from the stored energies
    std::ifstream jw(whole / "summary.json");
    const nlohmann::json w = nlohmann::json::parse(jw);
    ASSERT_TRUE(j.contains("pad_thermal_expansion"));
    EXPECT_EQ(j.at("pad_thermal_expansion"), w.at("pad_thermal_expansion"));
    EXPECT_GT(j["pad_thermal_expansion"]["pads"]["inner"]["growth_mean_um"].get<double>(), 0.0);
  }

  // The resumed tables equal the uninterrupted ones digit for digit (bound 0): the state is
  // restored bit for bit (temperatures, displacement, the CG initial-guess history, counters)
  // and every preconditioner is a function of the step's inputs only, not of where the run
  // started, so the solvers take the same iterations.
  for (const char* f :
       {"dtvT.csv", "sensors.csv", "energy.csv", "face_displacement.csv", "face_maps.csv"})
    EXPECT_EQ(max_relative_difference(whole / f, resumed / f), 0.0) << f;
  // Both ParaView series are whole: every file the .pvd lists exists.
  for (const char* series : {"thermal.pvd", "thermal_faces.pvd"}) {
    std::ifstream pvd(resumed / series);
    std::string line;
    int n_files = 0;
    while (std::getline(pvd, line)) {
      const auto k = line.find("file=\"");
      if (k == std::string::npos)
        continue;
      const std::string name = line.substr(k + 6, line.find('"', k + 6) - k - 6);
      EXPECT_TRUE(fs::exists(resumed / name)) << name;
      ++n_files;
    }
    EXPECT_EQ(n_files, 9) << series; // t = 0, 0.25, ..., 2
  }
}

INSTANTIATE_TEST_SUITE_P(MechanicsSolvers,
                         CheckpointResume,
                         testing::Values("direct", "cg-amg", "direct-pad-expansion"),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param == "direct"   ? std::string("Direct")
                                  : info.param == "cg-amg" ? std::string("CgAmg")
                                                           : std::string("DirectWithPadExpansion");
                         });

TEST(Checkpoint, ACheckpointOfOtherInputsIsIgnored) {
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp / "disc_other.msh");
  const fs::path out = tmp / "other";
  fs::remove_all(out);
  fs::remove_all(tmp / "other.checkpoint");
  ASSERT_TRUE(
      run_and_kill(arguments(mesh, out), tmp / "other_killed.log", tmp / "other.checkpoint", 0.4));
  const auto r = fe_thermal_test::run_thermal(
      arguments(mesh, out, " --set \"Convection/Coefficient multiplier=1.5\""), tmp / "other.log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("resuming from the checkpoint"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not resuming"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("inputs differ"), std::string::npos) << r.output;
}

// U2 of the hostile-input probe: on a full disk the first checkpoint failed with "checkpoint:
// cannot write '.../th.checkpoint/state.tmp-29288.bin'": no reason, an internal temporary named,
// and the empty checkpoint folder left behind. The file-size limit (ulimit -f: every write beyond
// 20 kB fails with EFBIG, as a full disk fails with ENOSPC; SIGXFSZ ignored) stops the state.bin
// of the first checkpoint (50-100 kB here) and nothing before it.
TEST(Checkpoint, ACheckpointThatCannotBeWrittenNamesTheFileAndTheReasonAndLeavesNoFolder) {
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp / "disc_full.msh");
  const fs::path out = tmp / "full";
  fs::remove_all(out);
  fs::remove_all(tmp / "full.checkpoint");
  const auto r = fe_thermal_test::run_thermal(
      "--mesh " + mesh.string() + " --output " + out.string() +
          " --quiet --set \"Time stepping/End time=0.04\" --set \"Time stepping/Time step=0.02\""
          " --set \"Time stepping/Output interval=0.02\" --set \"Stop/Stop duration=0.4\""
          " --set \"Coupling/Pressure grid angles=36\" --set \"Output/Angles=36\""
          " --set \"Output/ParaView interval=0\" --set \"Checkpoint/Interval=0.02\"",
      tmp / "full.log", "ulimit -f 40; trap '' XFSZ; PMIX_MCA_gds=hash ");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("writing the checkpoint '" +
                          (tmp / "full.checkpoint" / "state.bin").string() + "' failed (" +
                          std::strerror(EFBIG) + ")"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find(".tmp-"), std::string::npos) << r.output; // not the temporary
  EXPECT_FALSE(fs::exists(tmp / "full.checkpoint")) << "an empty checkpoint folder was left";
  EXPECT_FALSE(fs::exists(out));
}
