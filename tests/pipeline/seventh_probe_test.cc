// The seventh hostile-input probe (the acceptance rerun on 25bf123, by someone who had not
// written the code): each case it found in the judder, mesh and run commands, now a clear error
// naming the setting and the value, or a warning with its reason (docs/hardening.md, "The
// seventh probe"). Its close-loop and synth cases are in tests/closeloop/.
#include "common/thermal_dtv_table.h"
#include "pipeline_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;
using namespace pipeline_test;

namespace {

fs::path fresh(const std::string& name) {
  return fresh_folder("seventh_probe", name);
}

const std::string short_stop = " --quiet --set 'Stop/Initial speed=300' --set 'Output/Sample "
                               "rate=1000' --set 'Output/Write analysis=false'";

// A DTV_T table of three rows at times `times` (a 2nd order growing to 3 um), 10 deg apart.
fs::path write_table(const fs::path& file, const std::vector<double>& times) {
  std::vector<double> angles;
  for (int k = 0; k <= 36; ++k)
    angles.push_back(10.0 * k);
  std::vector<std::vector<double>> values;
  for (std::size_t i = 0; i < times.size(); ++i) {
    std::vector<double> row;
    for (const double a : angles)
      row.push_back(3.0 * i / (times.size() - 1) * std::cos(2 * a * M_PI / 180));
    values.push_back(row);
  }
  common::ThermalDtvTable(95.7, times, angles, values).write(file);
  return file;
}

} // namespace

// `judder --dtvT A` with Excitation/Thermal table = B ran A without a word (the sixth probe's
// --dtv check did not cover --dtvT); under `run` the thermal stage's table replaced a Judder/
// Overrides one the same way. An error naming both; the same file twice is one table.
TEST(SeventhProbe, ADtvTOptionBesideAnotherThermalTableEntryIsAnError) {
  const fs::path d = fresh("dtvT_option");
  const fs::path a = write_table(d / "a.csv", {0, 0.8, 1.6});
  const fs::path b = write_table(d / "b.csv", {0, 0.8, 1.6});
  Result r = run_command_line("judder" + short_stop + " --dtvT " + q(a) +
                                  " --set 'Excitation/Thermal table=" + b.string() + "' --output " +
                                  q(d / "both"),
                              "seventh_probe/dtvT_option");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "--dtvT '" + a.string() +
                        "' gives the thermal table (DTV_T), but --set sets Excitation/Thermal "
                        "table = '" +
                        b.string() +
                        "', which it would drop: give the table once (drop --dtvT, or that "
                        "entry)");
  EXPECT_FALSE(fs::exists(d / "both"));
  r = run_command_line("judder" + short_stop + " --dtvT " + q(a) +
                           " --set 'Excitation/Thermal table=" + a.string() + "' --output " +
                           q(d / "same"),
                       "seventh_probe/dtvT_option_same");
  EXPECT_EQ(r.status, 0) << r.log;
}

// A DTV_T table that starts late in the stop (1.0 - 2.5 s for the 1.53 s stop) held its first
// row over two thirds of it without a word; only a table ending early or spanning ten times the
// stop warned. A late start warns now; one from t = 0 (every thermal stage's) does not.
TEST(SeventhProbe, ADtvTTableStartingLateInTheStopWarns) {
  const fs::path d = fresh("dtvT_late");
  Result r = run_command_line("judder" + short_stop + " --dtvT " +
                                  q(write_table(d / "late.csv", {1.0, 1.75, 2.5})) + " --output " +
                                  q(d / "late"),
                              "seventh_probe/dtvT_late");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "late.csv' starts at t = 1 s, but the stop lasts 1.5");
  EXPECT_HAS(r.log, "s: its first row is held over the first 6");
  EXPECT_HAS(r.log, "% of the stop (the thermal stage's table starts at t = 0; a table of another "
                    "stop, or shifted in time?)");
  r = run_command_line("judder" + short_stop + " --dtvT " +
                           q(write_table(d / "from0.csv", {0.0, 0.8, 1.6})) + " --output " +
                           q(d / "from0"),
                       "seventh_probe/dtvT_from0");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("warning"), std::string::npos) << r.log;
}

// With the constant friction model the torque is mu times the normal load by construction; the
// judder's own rectification of the contact forces puts the mean a few per cent above the clamp
// load, and the "caliper self-energises" warning fired at 1.0055 times the bound (152 rpm),
// blaming the default stiffnesses. It warns from 1.05 times the bound now (physical_validity.h);
// a self-energising caliper (1.24 times: ThirdProbe.ABrakeTorqueBeyond...) still warns.
TEST(SeventhProbe, AConstantFrictionStopIsNotCalledSelfEnergising) {
  const fs::path d = fresh("constant_mu");
  const Result r = run_command_line(
      "judder --quiet --set 'Stop/Initial speed=152' --set 'Output/Sample rate=1000' --set "
      "'Friction/Disc-pad model=constant' --set 'Output/Write analysis=false' --output " +
          q(d / "out"),
      "seventh_probe/constant_mu");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("self-energises"), std::string::npos) << r.log;
}

// Entries only a DTV0 file reads, set beside the default harmonics (DTV0 radius = 2000 mm, DTV0
// file harmonics = 1), were recorded and ignored without a word; a DTV0 file the source does not
// select was already refused. And harmonics in metres (2:4.6e-5:0: 0.0001 um peak-to-peak) ran
// without the unit warning a file in mm gets; the mesher warns the same.
TEST(SeventhProbe, Dtv0EntriesTheSourceIgnoresAreRefusedAndHarmonicsInMetresWarn) {
  const fs::path d = fresh("dtv0_entries");
  for (const auto& [set, named] : std::vector<std::pair<std::string, std::string>>{
           {"Excitation/DTV0 radius=2000", "Excitation/DTV0 radius = 2000 mm is set, but "
                                           "Excitation/DTV0 source = harmonics would ignore it"},
           {"Excitation/DTV0 file harmonics=1",
            "Excitation/DTV0 file harmonics = 1 is set, but Excitation/DTV0 source = harmonics "
            "would ignore it: it counts the orders kept of a DTV0 file; leave it at 30"}}) {
    const Result r =
        run_command_line("judder" + short_stop + " --set '" + set + "' --output " + q(d / "out"),
                         "seventh_probe/dtv0_entries");
    EXPECT_EQ(r.status, 2) << r.log;
    EXPECT_HAS(r.log, named);
    EXPECT_FALSE(fs::exists(d / "out"));
  }
  Result r = run_command_line("judder" + short_stop +
                                  " --set 'Excitation/DTV0 harmonics=2:4.6e-5:0' --output " +
                                  q(d / "metres"),
                              "seventh_probe/dtv0_metres");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[judder] warning: Excitation/DTV0 harmonics = '2:4.6e-5:0': DTV0 is 9.");
  EXPECT_HAS(r.log, "e-05 um peak-to-peak, below what a run-out gauge resolves (0.1 um): are the "
                    "amplitudes in m or mm?");
  r = run_command_line("mesh " + q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm") +
                           " --quiet --set 'Face run-out/DTV harmonics=2:4.6e-5:0' --output " +
                           q(d / "mesh"),
                       "seventh_probe/dtv0_metres_mesh");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[mesh] warning: Face run-out/DTV harmonics = '2:4.6e-5:0': DTV0 is 9.");
}

// A run-out order the mesh's node angles cannot carry: order 200 on the coarse disc (72 node
// angles, the widest division 7 deg) meshed orders 16 and 20 of 16 and 6.5 um, exit 0. Fewer
// than 2 nodes per period in the widest division is an error; fewer than 6 a warning (the linear
// interpolant more than 9 % short); the default 2nd order neither.
TEST(SeventhProbe, ARunoutOrderTheMeshCannotCarryIsNamed) {
  const fs::path d = fresh("runout_order");
  const std::string coarse = q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm");
  Result r = run_command_line("mesh " + coarse +
                                  " --quiet --set 'Face run-out/DTV harmonics=2:46:0; 200:20:0' "
                                  "--output " +
                                  q(d / "aliased"),
                              "seventh_probe/runout_order_aliased");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Face run-out/DTV harmonics = '2:46:0; 200:20:0': order 200 has fewer than 2 "
                    "nodes per period, the mesh's widest angular division is 7 deg");
  EXPECT_HAS(r.log, "expected orders up to 25, or a finer circumferential division");
  EXPECT_FALSE(fs::exists(d / "aliased"));
  r = run_command_line(
      "mesh " + coarse + " --quiet --set 'Face run-out/Inboard face harmonics=12:10:0' --output " +
          q(d / "coarse"),
      "seventh_probe/runout_order_coarse");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[mesh] warning: Face run-out/Inboard face harmonics = '12:10:0': order 12 "
                    "has 4.28");
  EXPECT_HAS(r.log, "nodes per period in the widest division");
  r = run_command_line("mesh " + coarse +
                           " --quiet --set 'Face run-out/DTV harmonics=2:46:0' --output " +
                           q(d / "default"),
                       "seventh_probe/runout_order_default");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("warning"), std::string::npos) << r.log;
}

// Geometry/Contact spacing in radians (0.21) beside Geometry/L1 = 20 mm at R_e = 95.7 mm (11.97
// deg) ran without a word: the two describe one distance. Beyond a factor 2 apart a warning,
// with the radian hint when the spacing read as radians agrees; the defaults (12 deg) none.
TEST(SeventhProbe, AContactSpacingTheL1ContradictsWarns) {
  const fs::path d = fresh("contact_spacing");
  Result r = run_command_line("judder" + short_stop + " --set 'Geometry/Contact spacing=0.21' " +
                                  "--output " + q(d / "rad"),
                              "seventh_probe/contact_spacing");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[judder] warning: Geometry/Contact spacing = 0.21 deg, but Geometry/L1 = "
                    "0.02 m at Brake/Effective radius = 95.7 mm puts the disc contacts 11.97");
  EXPECT_HAS(r.log, "the two describe one distance; is the spacing in radians? (it is in deg)");
  r = run_command_line("judder" + short_stop + " --output " + q(d / "default"),
                       "seventh_probe/contact_spacing_default");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("warning"), std::string::npos) << r.log;
}

// +-5 mm of run-out in phase on both faces (10 mm of lateral run-out, no DTV) was meshed without a
// word (scaled Jacobian 0.62), the sixth probe's bound applying to DTV0 only. Each face's run-out
// has the same bound now.
TEST(SeventhProbe, AFaceRunoutNoDiscHasIsRefused) {
  const fs::path d = fresh("lateral");
  const Result r = run_command_line(
      "mesh " + q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm") +
          " --quiet --set 'Face run-out/Inboard face harmonics=1:5000:0' --set 'Face "
          "run-out/Outboard face harmonics=1:-5000:0' --output " +
          q(d / "m"),
      "seventh_probe/lateral");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Face run-out/Inboard face harmonics = '1:5000:0', Outboard face harmonics = "
                    "'1:-5000:0': the inboard face runs out by 10000 um peak-to-peak, beyond any "
                    "brake disc's run-out (at most 1000 um)");
  EXPECT_FALSE(fs::exists(d / "m"));
}

// Messages that name the real cause. An --output whose parent cannot be created was reported as
// the lock file's "No such file or directory"; `run --output` a folder judder wrote said it held
// "files that brake-judder did not write"; a 100 000-character entry name, option or list was
// echoed whole.
TEST(SeventhProbe, MessagesNameTheParentTheOwnerAndCutLongNames) {
  const fs::path d = fresh("messages");
  std::ofstream(d / "file") << "x\n";
  Result r = run_command_line("judder" + short_stop + " --output " + q(d / "file/sub/out"),
                              "seventh_probe/parent");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "': cannot create its parent '" + (d / "file/sub").string() + "'");
  EXPECT_EQ(r.log.find("lock file"), std::string::npos) << r.log;

  ASSERT_EQ(
      run_command_line("judder" + short_stop + " --output " + q(d / "j"), "seventh_probe/owner_j")
          .status,
      0);
  for (const std::string command : {"run --quiet", "sweep --values 45"}) {
    r = run_command_line(command + " --output " + q(d / "j"), "seventh_probe/owner");
    EXPECT_EQ(r.status, 2) << r.log;
    EXPECT_HAS(r.log, "holds the results of judder (its .brake-judder-output record; '");
    EXPECT_EQ(r.log.find("did not write"), std::string::npos) << r.log;
  }

  const std::string long_name(100000, 'A');
  for (const std::string& args :
       {"judder --set 'Stop/" + long_name + "=3' --output " + q(d / "x"), "judder --" + long_name,
        "sweep --values " + std::string(100000, '9') + "x --output " + q(d / "s")}) {
    r = run_command_line(args, "seventh_probe/long_name");
    EXPECT_EQ(r.status, 2) << r.log.substr(0, 2000);
    EXPECT_LT(r.log.size(), 2000u) << r.log.substr(0, 2000);
    EXPECT_HAS(r.log, "characters)");
  }
}

// A dtv0.csv whose name holds a newline: the coverage message printed it raw (the other readers'
// messages escape it as \x0a).
TEST(SeventhProbe, ADtv0FileNameWithANewlineIsEscapedInTheCoverageMessage) {
  const fs::path d = fresh("newline_name");
  const fs::path file = d / "rad\nx.csv";
  {
    std::ofstream f(file);
    f << "angle_deg,radius_mm,inner_um,outer_um\n";
    for (int k = 0; k < 8; ++k)
      f << k << ",95.7,10,10\n";
  }
  const Result r =
      run_command_line("judder" + short_stop + " --dtv " + q(file) + " --output " + q(d / "out"),
                       "seventh_probe/newline_name");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "rad\\x0ax.csv: radius 95.7 mm");
  EXPECT_EQ(r.log.find("rad\nx.csv"), std::string::npos) << r.log;
}

// The eighth probe's first findings on 58d89cc. One order given twice in DTV0 harmonics was
// summed without a word ('2:20:0; 2:20:180': a zero DTV0, BPV 0 bar); a run whose Judder/
// Overrides set a thermal table was refused naming "the DTV_T table ''"; a --set with a
// 100 000-character subsection name echoed it whole.
TEST(SeventhProbe, EighthProbeOrderTwiceRunThermalTableAndLongSubsection) {
  const fs::path d = fresh("eighth");
  Result r = run_command_line("judder" + short_stop +
                                  " --set 'Excitation/DTV0 harmonics=2:20:0; 2:20:180' --output " +
                                  q(d / "twice"),
                              "seventh_probe/eighth_twice");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Excitation/DTV0 harmonics: order 2 is given twice ('2:20:0; 2:20:180'); "
                    "give each order once");
  r = run_command_line("mesh " + q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm") +
                           " --quiet --set 'Face run-out/DTV harmonics=2:20:0; 2:26:0' --output " +
                           q(d / "mesh"),
                       "seventh_probe/eighth_twice_mesh");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "order 2 is given twice");

  const fs::path table = write_table(d / "t.csv", {0, 0.8, 1.6});
  std::ofstream(d / "case.prm")
      << "subsection Chain\n  set Coupling = none\n  set Figures = false\n"
      << "end\nsubsection Stop\n  set Initial speed = 300\nend\n"
      << "subsection Mesh\n  set Parameter file = " << BRAKE_SOURCE_DIR
      << "/meshes/paper-disc-coarse.prm\nend\n"
      << "subsection Judder\n  set Overrides = Excitation/Thermal table=" << table.string()
      << "\nend\n";
  r = run_command_line("run " + q(d / "case.prm") + " --quiet --output " + q(d / "run"),
                       "seventh_probe/eighth_run_table");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log,
             "the judder stage without T-M (run gives the judder stages their tables: none "
             "without T-M, the thermal stage's with T-M) takes no thermal table (DTV_T), but "
             "the judder's Judder/Overrides sets Excitation/Thermal table = '");
  EXPECT_EQ(r.log.find("table ''"), std::string::npos) << r.log;

  r = run_command_line("judder" + short_stop + " --set '" + std::string(100000, 'A') +
                           "/x=3' --output " + q(d / "long"),
                       "seventh_probe/eighth_long_sub");
  EXPECT_EQ(r.status, 2) << r.log.substr(0, 2000);
  EXPECT_LT(r.log.size(), 2000u) << r.log.substr(0, 2000);
}

// Eighth probe: Geometry/Contact spacing = 0 (its declared minimum, the three contacts at one
// angle) passed the spacing check that 5.9 deg failed; DTV0 harmonics of 0 um ran a judder with
// nothing to excite it, without the warning a zero DTV0 file gets.
TEST(SeventhProbe, EighthProbeZeroContactSpacingAndZeroHarmonicsWarn) {
  const fs::path d = fresh("eighth_zero");
  Result r = run_command_line("judder" + short_stop + " --set 'Geometry/Contact spacing=0' " +
                                  "--output " + q(d / "spacing"),
                              "seventh_probe/eighth_spacing0");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[judder] warning: Geometry/Contact spacing = 0 deg, but Geometry/L1");
  r = run_command_line("judder" + short_stop + " --set 'Excitation/DTV0 harmonics=2:0:0' " +
                           "--output " + q(d / "zero"),
                       "seventh_probe/eighth_zero_dtv0");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[judder] warning: Excitation/DTV0 harmonics = '2:0:0' give a zero DTV0: "
                    "nothing excites the judder");
}

// A measured dtv0.csv holding an order above the mesh's reach (order 40 of a 1-deg gauge file on
// the coarse disc, whose 7 deg division carries orders up to 25) was meshed aliased onto a
// spurious order 4 of 6.5 um without a word, where the same order as harmonics is an error
// (eighth probe, F2). A warning naming the order, its amplitude (5 um per face written, its 1-deg
// linear interpolant 5 sinc^2(pi 40 / 360) = 4.80 um), the face, the ring and the reach; the same
// file without order 40, or with gauge noise of 0.2 um rms, warns of nothing.
TEST(SeventhProbe, EighthProbeAMeasuredRunoutBeyondTheMeshsReachWarns) {
  const fs::path d = fresh("eighth_measured_orders");
  const std::string coarse = q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm");
  // 11.25 cos 2 phi on each face (22.5 um of DTV0), plus `amplitude_um` of `order`, plus noise.
  const auto write = [&](const std::string& name, int order, double amplitude_um, double noise_um) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, noise_um);
    std::ofstream os(d / name);
    os << "angle_deg,radius_mm,inner_um,outer_um\n";
    for (const double r : {80.0, 95.7, 115.0})
      for (int k = 0; k < 360; ++k) {
        const double phi = k * M_PI / 180;
        const double face = 11.25 * std::cos(2 * phi) + amplitude_um * std::cos(order * phi);
        os << k << "," << r << "," << face + noise(rng) << "," << face + noise(rng) << "\n";
      }
    return d / name;
  };
  const fs::path o40 = write("o40.csv", 40, 5.0, 0.0);
  Result r =
      run_command_line("mesh " + coarse + " --quiet --dtv " + q(o40) + " --output " + q(d / "o40"),
                       "seventh_probe/eighth_measured_o40");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[mesh] warning: --dtv '" + o40.string() +
                        "': the measured run-out has order 40 of 4.80");
  EXPECT_HAS(r.log, "face at radius 80 mm), which has fewer than 2 nodes per period: the mesh's "
                    "widest angular division is 7 deg");
  EXPECT_HAS(r.log, "enough for orders up to 25: the faces carry it aliased onto a lower order");
  // Order 12 is within the reach but has 360 / (12 x 7) = 4.29 nodes per period: 9 % short.
  const fs::path o12 = write("o12.csv", 12, 5.0, 0.0);
  r = run_command_line("mesh " + coarse + " --quiet --dtv " + q(o12) + " --output " + q(d / "o12"),
                       "seventh_probe/eighth_measured_o12");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "': the measured run-out has order 12 of 4.9");
  EXPECT_HAS(r.log, "mm), which has 4.28");
  EXPECT_HAS(r.log, "nodes per period in the widest division");
  EXPECT_EQ(r.log.find("aliased"), std::string::npos) << r.log;
  for (const auto& [name, noise] :
       {std::pair<const char*, double>{"o2.csv", 0.0}, {"noisy.csv", 0.2}}) {
    const fs::path f = write(name, 2, 0.0, noise);
    r = run_command_line("mesh " + coarse + " --quiet --dtv " + q(f) + " --output " +
                             q(d / fs::path(name).stem()),
                         std::string("seventh_probe/eighth_measured_") + name);
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_EQ(r.log.find("warning"), std::string::npos) << name << ": " << r.log;
  }
}

// Harmonics that make no DTV0 ('2:0:0', or two orders that cancel across the faces) meshed flat
// faces without a word while judder warns that nothing excites it (eighth probe, F4): the mesh
// warns too, and says whether the faces are flat or run out together.
TEST(SeventhProbe, EighthProbeARunoutOfZeroDtv0WarnsInTheMesh) {
  const fs::path d = fresh("eighth_mesh_zero");
  const std::string coarse = q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm");
  Result r = run_command_line("mesh " + coarse +
                                  " --quiet --set 'Face run-out/DTV harmonics=2:0:0' --output " +
                                  q(d / "zero"),
                              "seventh_probe/eighth_mesh_zero");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[mesh] warning: Face run-out/DTV harmonics = '2:0:0' gives a zero DTV0 (the "
                    "thickness is the same at every angle, and both faces are flat");
  EXPECT_HAS(r.log, "nothing excites the judder from this disc");
  // A lateral run-out alone: inboard +10 um, outboard -10 um of order 1 (the disc wobbles).
  r = run_command_line("mesh " + coarse +
                           " --quiet --set 'Face run-out/Inboard face harmonics=1:10:0' --set "
                           "'Face run-out/Outboard face harmonics=1:10:180' --output " +
                           q(d / "lateral"),
                       "seventh_probe/eighth_mesh_lateral");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "gives a zero DTV0 (the thickness is the same at every angle; the faces run "
                    "out together by 20 um peak-to-peak: lateral run-out only)");
  r = run_command_line("mesh " + coarse +
                           " --quiet --set 'Face run-out/DTV harmonics=2:0.5:0' --output " +
                           q(d / "small"),
                       "seventh_probe/eighth_mesh_small");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("warning"), std::string::npos) << r.log;
}

// An unknown entry (or a bad value) in a later stage's Overrides failed only when that stage
// started: a Thermal/Overrides typo after the mesh and the judder had run (a minute on the
// default disc). Every stage's parameters are now resolved before the first stage runs, and
// nothing of the chain is computed.
TEST(SeventhProbe, ARunRefusesABadStageOverrideBeforeAnyStageRuns) {
  const fs::path d = fresh("run_precheck");
  const auto case_with = [&](const std::string& name, const std::string& subsection,
                             const std::string& overrides) {
    std::ofstream(d / (name + ".prm"))
        << "subsection Chain\n  set Figures = false\nend\n"
        << "subsection Stop\n  set Initial speed = 300\nend\n"
        << "subsection Mesh\n  set Parameter file = " << BRAKE_SOURCE_DIR
        << "/meshes/paper-disc-coarse.prm\nend\n"
        << "subsection " << subsection << "\n  set Overrides = " << overrides << "\nend\n";
    return d / (name + ".prm");
  };
  for (const auto& [name, subsection, overrides, expected] :
       std::vector<std::tuple<std::string, std::string, std::string, std::string>>{
           {"thermal", "Thermal", "Time stepping/Tme step=0.05",
            "stage 'thermal' (its parameters, checked before any stage runs): "},
           {"judder", "Judder", "Output/Sample rte=1000",
            "stage 'judder (without T-M)' (its parameters, checked before any stage runs): "},
           {"compare", "Analysis", "Analysis/Judder ordr=2",
            "stage 'compare' (its parameters, checked before any stage runs): "}}) {
    const Result r = run_command_line("run " + q(case_with(name, subsection, overrides)) +
                                          " --quiet --output " + q(d / name),
                                      "seventh_probe/run_precheck_" + name);
    EXPECT_EQ(r.status, 2) << r.log;
    EXPECT_HAS(r.log, expected);
    EXPECT_HAS(r.log, overrides.substr(overrides.find('/') + 1,
                                       overrides.find('=') - overrides.find('/') - 1));
    EXPECT_FALSE(fs::exists(d / name / "mesh")) << name << ": the mesh stage ran";
    EXPECT_FALSE(fs::exists(d / name / "judder")) << name << ": a judder stage ran";
  }
}

// ---------------------------------------------------------------------------- the ninth probe
// A rerun into a finished run's folder with other settings rewrote parameters.prm, parameters.json
// and original.prm at its start; when it failed or was interrupted, they described settings the
// earlier summary.json and report/ had not come from. Those go first when the settings differ;
// a rerun with the same settings keeps them (and resumes).
TEST(SeventhProbe, NinthProbeARerunWithOtherSettingsLeavesNoReportOfTheOldOnes) {
  const fs::path d = fresh("ninth_rerun");
  std::ofstream(d / "case.prm") << "subsection Chain\n  set Figures = false\nend\n"
                                << "subsection Stop\n  set Initial speed = 300\nend\n"
                                << "subsection Mesh\n  set Parameter file = " << BRAKE_SOURCE_DIR
                                << "/meshes/paper-disc-coarse.prm\nend\n"
                                << "subsection Analysis\n  set Overrides = Analysis/Judder "
                                   "order=2\nend\n";
  const std::string run = "run " + q(d / "case.prm") + " --quiet --output " + q(d / "out");
  Result r = run_command_line(run, "seventh_probe/ninth_rerun_first");
  ASSERT_EQ(r.status, 0) << r.log;
  ASSERT_TRUE(fs::exists(d / "out/summary.json"));
  ASSERT_TRUE(fs::exists(d / "out/report"));
  // The same settings: kept, nothing said.
  r = run_command_line(run, "seventh_probe/ninth_rerun_same");
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("the settings differ"), std::string::npos) << r.log;
  // Other settings refused for their parameters (a typo in an override): refused before the
  // folder is touched, the earlier run left as it was (tenth probe: its report was removed).
  const std::string record = slurp(d / "out/parameters.prm");
  r = run_command_line(run + " --set 'Judder/Overrides=Output/Sample rte=1000'",
                       "seventh_probe/ninth_rerun_refused");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "(its parameters, checked before any stage runs)");
  EXPECT_EQ(r.log.find("the settings differ"), std::string::npos) << r.log;
  EXPECT_TRUE(fs::exists(d / "out/summary.json"));
  EXPECT_TRUE(fs::exists(d / "out/report"));
  EXPECT_EQ(slurp(d / "out/parameters.prm"), record);
  // Other settings that fail in a stage (a Stop duration the judder's stop contradicts, seen
  // when the thermal stage starts): the old report is not left beside the new record.
  r = run_command_line(run + " --set 'Thermal/Overrides=Stop/Stop duration=30'",
                       "seventh_probe/ninth_rerun_fails");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "the settings differ from those of the earlier run in " + (d / "out").string() +
                        ": its summary.json and report/ are removed");
  EXPECT_HAS(r.log, "stage 'thermal' failed");
  EXPECT_FALSE(fs::exists(d / "out/summary.json"));
  EXPECT_FALSE(fs::exists(d / "out/report"));
  EXPECT_TRUE(fs::exists(d / "out/mesh/disc.msh")) << "a finished stage was removed";
  EXPECT_NE(slurp(d / "out/parameters.prm").find("Stop duration=30"), std::string::npos);
  // Back to the first settings: the run completes again, its stages reused.
  r = run_command_line(run, "seventh_probe/ninth_rerun_back");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_TRUE(fs::exists(d / "out/summary.json"));
}

// sweep --jobs '1e3', '2x' and '1.9' were read by std::stoi's prefix (1, 2, 1) without a word.
TEST(SeventhProbe, NinthProbeSweepJobsIsAWholeNumber) {
  const fs::path d = fresh("ninth_jobs");
  for (const std::string jobs : {"1e3", "2x", "1.9", " ", "-1", "65"}) {
    const Result r =
        run_command_line("sweep --values 30 --jobs '" + jobs + "' --quiet --output " + q(d / "out"),
                         "seventh_probe/ninth_jobs");
    EXPECT_EQ(r.status, 2) << jobs << ": " << r.log;
    EXPECT_HAS(r.log, "is not a whole number of processes in [1, 64]");
    EXPECT_FALSE(fs::exists(d / "out")) << jobs;
  }
}

// --output a symbolic-link loop (loop1 -> loop2 -> loop1) was "a symbolic link (to 'loop2',
// which does not exist)", of an existing loop2.
TEST(SeventhProbe, NinthProbeAnOutputLinkLoopIsNamedALoop) {
  const fs::path d = fresh("ninth_loop");
  fs::create_symlink("loop2", d / "loop1");
  fs::create_symlink("loop1", d / "loop2");
  const Result r = run_command_line("judder" + short_stop + " --output " + q(d / "loop1"),
                                    "seventh_probe/ninth_loop");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "is a symbolic link (to 'loop2', a symbolic-link loop)");
}

// run --set 'Inputs/DTV0 scale=1e-300' ran mesh, judder and the FE (both stages warning of a
// zero DTV0) to fail in the comparison naming no setting; scale 0 was refused up front. What the
// stages call zero (below 1e-9 um peak-to-peak) is refused up front too.
TEST(SeventhProbe, NinthProbeADtv0ScaledToNothingIsRefusedBeforeAnyStage) {
  const fs::path d = fresh("ninth_scale");
  std::ofstream(d / "case.prm") << "subsection Chain\n  set Figures = false\nend\n"
                                << "subsection Stop\n  set Initial speed = 300\nend\n"
                                << "subsection Mesh\n  set Parameter file = " << BRAKE_SOURCE_DIR
                                << "/meshes/paper-disc-coarse.prm\nend\n";
  Result r =
      run_command_line("run " + q(d / "case.prm") +
                           " --quiet --set 'Inputs/DTV0 scale=1e-300' --output " + q(d / "out"),
                       "seventh_probe/ninth_scale");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "x Inputs/DTV0 scale = 1e-300 give a DTV0 of ");
  EXPECT_HAS(r.log, "um peak-to-peak, below the 1e-9 um the stages take for zero");
  EXPECT_FALSE(fs::exists(d / "out/mesh"));
  r = run_command_line("run " + q(d / "case.prm") +
                           " --quiet --set 'Inputs/DTV0 harmonics=2:1e-12:0' --output " +
                           q(d / "out2"),
                       "seventh_probe/ninth_tiny");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "Inputs/DTV0 harmonics = '2:1e-12:0' x Inputs/DTV0 scale = 1 give a DTV0 of "
                    "2e-12 um peak-to-peak");
}

// ---------------------------------------------------------------------------- the tenth probe
// A run whose disc expansion is plausible but low (1 x 1e-6/K, a carbon disc's) ran every stage
// and then failed in the report's TEI margin ("numerical failure", exit 1, no report). The TEI
// margin is the report's reading of the run: the report is written, saying why it is missing.
TEST(SeventhProbe, TenthProbeATeiMarginThatCannotBeComputedLeavesTheReport) {
  const fs::path d = fresh("tenth_tei");
  std::ofstream(d / "case.prm")
      << "subsection Chain\n  set Figures = false\nend\n"
      << "subsection Stop\n  set Initial speed = 300\nend\n"
      << "subsection Mesh\n  set Parameter file = " << BRAKE_SOURCE_DIR
      << "/meshes/paper-disc-coarse.prm\nend\n"
      << "subsection Thermal\n  set Overrides = Time stepping/Time "
         "step=0.05 | Time stepping/Output interval=0.05 | "
         "Output/ParaView interval=0.5 | Materials/Disc/Thermal "
         "expansion=1\nend\n"
      << "subsection Analysis\n  set Overrides = Analysis/Judder order=2\nend\n";
  const Result r = run_command_line(
      "run " + q(d / "case.prm") + " --quiet --output " + q(d / "out"), "seventh_probe/tenth_tei");
  if (r.log.find("TEI margin could not be computed") == std::string::npos && r.status == 0)
    GTEST_SKIP() << "the TEI margin was computed for this disc: nothing to check";
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[run] warning: report: the TEI margin could not be computed: TEI: the onset");
  EXPECT_TRUE(fs::exists(d / "out/summary.json"));
  EXPECT_HAS(slurp(d / "out/report/report.md"), "The TEI margin could not be computed");
}

// run and sweep --output a link loop or a dangling link: "internal error: filesystem error" of
// create_directories, exit 1; synth --record's link was named "--output".
TEST(SeventhProbe, TenthProbeRunSweepAndSynthRecordRefuseALinkNamingTheirOption) {
  const fs::path d = fresh("tenth_links");
  fs::create_symlink("loopb", d / "loopa");
  fs::create_symlink("loopa", d / "loopb");
  fs::create_symlink("/nonexistent/x", d / "dangling");
  for (const auto& [cmd, link, expected] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"run --quiet --set 'Stop/Initial speed=300' --output ", "loopa",
            "run --output '" + (d / "loopa").string() +
                "' is a symbolic link (to 'loopb', a symbolic-link loop)"},
           {"run --quiet --set 'Stop/Initial speed=300' --output ", "dangling",
            "run --output '" + (d / "dangling").string() +
                "' is a symbolic link (to '/nonexistent/x', which does not exist)"},
           {"sweep --values 30 --quiet --output ", "loopa",
            "sweep --output '" + (d / "loopa").string() + "' is a symbolic link"},
           {"synth --quiet --set 'Stop/Initial speed=300' --output " + q(d / "run") + " --record ",
            "loopa", "--record '" + (d / "loopa").string() + "' is a symbolic link"}}) {
    const Result r = run_command_line(cmd + q(d / link), "seventh_probe/tenth_links");
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.log;
    EXPECT_HAS(r.log, expected);
    EXPECT_EQ(r.log.find("internal error"), std::string::npos) << r.log;
  }
}

// A mesher Density in g/cm^3 (7.2) gave the mesh report a mass 1000 times off without a word;
// 'set Stop/Initial speed = 300' in a .prm was "no parameter 'Stop/Initial speed' is declared".
TEST(SeventhProbe, TenthProbeMeshDensityWarnsAndAPathInAPrmFileIsExplained) {
  const fs::path d = fresh("tenth_density");
  const std::string coarse = q(fs::path(BRAKE_SOURCE_DIR) / "meshes/paper-disc-coarse.prm");
  Result r = run_command_line("mesh " + coarse + " --quiet --set 'Disc geometry/Density=7.2' " +
                                  "--output " + q(d / "mesh"),
                              "seventh_probe/tenth_density");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[mesh] warning: Disc geometry/Density (the mesh report's mass only) = 7.2 "
                    "kg/m^3");
  EXPECT_HAS(r.log, "is it in g/cm^3? (7.2 g/cm^3 = 7200 kg/m^3)");
  std::ofstream(d / "slash.prm") << "set Stop/Initial speed = 300\n";
  r = run_command_line("judder " + q(d / "slash.prm") + " --quiet --output " + q(d / "j"),
                       "seventh_probe/tenth_slash");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "'Section/Entry' is the --set syntax: write 'subsection Stop', 'set Initial "
                    "speed = 300', 'end'");
}

// Excitation/DTV0 file harmonics = 1 on an order-2 file kept none of it: a zero excitation (BPV
// 1e-13 bar) to exit 0 without a word.
TEST(SeventhProbe, TenthProbeDtv0FileHarmonicsThatDropTheFilesDtvWarn) {
  const fs::path d = fresh("tenth_file_harmonics");
  {
    std::ofstream os(d / "o2.csv");
    os << "angle_deg,radius_mm,inner_um,outer_um\n";
    for (int k = 0; k < 36; ++k)
      os << 10 * k << ",95.7," << 10 * std::cos(2 * 10 * k * M_PI / 180) << ","
         << 10 * std::cos(2 * 10 * k * M_PI / 180) << "\n";
  }
  Result r =
      run_command_line("judder" + short_stop + " --dtv " + q(d / "o2.csv") +
                           " --set 'Excitation/DTV0 file harmonics=1' --output " + q(d / "one"),
                       "seventh_probe/tenth_file_harmonics");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[judder] warning: Excitation/DTV0 file harmonics = 1 keeps ");
  EXPECT_HAS(r.log, "um of the DTV0 file's 40 um peak-to-peak at r = 95.7 mm");
  r = run_command_line("judder" + short_stop + " --dtv " + q(d / "o2.csv") + " --output " +
                           q(d / "default"),
                       "seventh_probe/tenth_file_harmonics_default");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("file harmonics"), std::string::npos) << r.log;
}

// An edited input file (the case's DTV0 file), the settings' text unchanged, is another run: the
// earlier report goes before the rerun (an interrupted one left the new inputs/ and mesh/ beside
// the old report). A typo in Mesh/Overrides is refused before the folder is touched.
TEST(SeventhProbe, TenthProbeARerunWithAnEditedInputFileOrABadMeshOverride) {
  const fs::path d = fresh("tenth_inputs");
  const auto write_dtv = [&](double a) {
    std::ofstream os(d / "dtv0.csv");
    os << "angle_deg,radius_mm,inner_um,outer_um\n";
    for (int k = 0; k < 36; ++k)
      os << 10 * k << ",95.7," << a * std::cos(2 * 10 * k * M_PI / 180) << ","
         << a * std::cos(2 * 10 * k * M_PI / 180) << "\n";
  };
  write_dtv(10);
  std::ofstream(d / "case.prm") << "subsection Chain\n  set Figures = false\n"
                                << "  set Coupling = none\nend\n"
                                << "subsection Inputs\n  set DTV0 file = "
                                << (d / "dtv0.csv").string() << "\nend\n"
                                << "subsection Stop\n  set Initial speed = 300\nend\n"
                                << "subsection Mesh\n  set Parameter file = " << BRAKE_SOURCE_DIR
                                << "/meshes/paper-disc-coarse.prm\nend\n";
  const std::string run = "run " + q(d / "case.prm") + " --quiet --output " + q(d / "out");
  Result r = run_command_line(run, "seventh_probe/tenth_inputs_first");
  ASSERT_EQ(r.status, 0) << r.log;
  r = run_command_line(run, "seventh_probe/tenth_inputs_same");
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(r.log.find("differ from those of the earlier run"), std::string::npos) << r.log;
  r = run_command_line(run + " --set 'Mesh/Overrides=Mesh resolution/Bogus=1'",
                       "seventh_probe/tenth_inputs_mesh_typo");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_HAS(r.log, "stage 'mesh' (its parameters, checked before any stage runs)");
  EXPECT_TRUE(fs::exists(d / "out/summary.json"));
  EXPECT_TRUE(fs::exists(d / "out/report"));
  write_dtv(12);
  r = run_command_line(run, "seventh_probe/tenth_inputs_edited");
  EXPECT_EQ(r.status, 0) << r.log;
  EXPECT_HAS(r.log, "[run] the settings or input files differ from those of the earlier run in " +
                        (d / "out").string());
}
