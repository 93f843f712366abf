// `brake-judder run`: the whole chain on a coarse mesh and a short stop (smoke test), stage reuse,
// rerun of exactly the affected stages, bad input naming the stage, and the ParaView output read
// back with the VTK library.
#include "pipeline_test_support.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

using namespace pipeline_test;

namespace {
Result run(const std::string& name, const std::string& extra) {
  return run_subcommand("run", name, extra);
}
} // namespace

TEST(PipelineRun, WholeChainOnCoarseMeshAndShortStopWritesEveryStageWithPlausibleFigures) {
  fs::remove_all(folder("smoke"));
  const Result r = run("smoke", short_case_args());
  ASSERT_EQ(r.status, 0) << r.log;
  const fs::path d = folder("smoke");
  for (const char* f :
       {"original.prm", "parameters.prm", "parameters.json", "summary.json", "mesh/disc.msh",
        "mesh/stage.json", "judder/without_tm/timeseries.csv", "judder/without_tm/stage.json",
        "thermal/dtvT.csv", "thermal/sensors.csv", "thermal/energy.csv", "thermal/thermal.pvd",
        "thermal/stage.json", "judder/with_tm/timeseries.csv", "judder/with_tm/stage.json",
        "compare/comparison.json", "compare/stage.json", "report/report.md"})
    EXPECT_TRUE(fs::exists(d / f)) << f;

  const nlohmann::json s = json_of(d / "summary.json");
  const auto& wo = s["figures"]["without_tm"];
  const auto& w = s["figures"]["with_tm"];
  // 45 bar applied: the pressure oscillates about it, BPV a few bar (DTV0 ~ 90 um).
  EXPECT_LT(wo["pressure_min_bar"].get<double>(), 45.0);
  EXPECT_GT(wo["pressure_max_bar"].get<double>(), 45.0);
  EXPECT_GT(wo["max_bpv_bar"].get<double>(), 1.0);
  EXPECT_LT(wo["max_bpv_bar"].get<double>(), 20.0);
  EXPECT_GT(w["max_bpv_bar"].get<double>(), 1.0);
  EXPECT_LT(w["max_bpv_bar"].get<double>(), 40.0);
  // Friction torque never reverses during the stop; its mean is about 2 mu P0 s R_e ~ 675 N m.
  EXPECT_GT(wo["torque_min_Nm"].get<double>(), 0.0);
  EXPECT_GT(wo["torque_mean_Nm"].get<double>(), 400.0);
  EXPECT_LT(wo["torque_mean_Nm"].get<double>(), 900.0);
  EXPECT_LT(wo["torque_max_Nm"].get<double>(), 2000.0);
  // A 300 rpm stop heats the disc by a few kelvin to tens of kelvin, never cools it.
  const double peak_T = s["figures"]["thermal"]["peak_surface_temperature_C"].get<double>();
  EXPECT_GT(peak_T, 50.0);
  EXPECT_LT(peak_T, 300.0);
  // The heat into the disc cannot exceed the kinetic energy of the stop (1/16 of 269 kJ).
  const double heat = s["figures"]["thermal"]["energy_J"]["heat_in"].get<double>();
  EXPECT_GT(heat, 0.5 * 269e3 / 16);
  EXPECT_LT(heat, 1.05 * 269e3 / 16);
  for (const char* stage :
       {"mesh", "judder (without T-M)", "thermal", "judder (with T-M)", "compare"}) {
    ASSERT_TRUE(s["stages"].contains(stage)) << stage;
    EXPECT_FALSE(s["stages"][stage]["reused"].get<bool>()) << stage;
    EXPECT_GE(s["stages"][stage]["elapsed_s"].get<double>(), 0.0) << stage;
  }
  // The report carries the paper table with each row marked and the with-T-M trace.
  const std::string md = slurp(d / "report" / "report.md");
  EXPECT_NE(md.find("| with T-M | max BPV (per-rev p-p) [bar] | 12.3 |"), std::string::npos);
  EXPECT_NE(md.find("predicted"), std::string::npos);
  EXPECT_NE(md.find("where the prediction misses"), std::string::npos);
  ASSERT_TRUE(s["paper_comparison"].is_array());
  for (const auto& row : s["paper_comparison"]) {
    const std::string st = row["status"];
    EXPECT_TRUE(st.rfind("calibrated", 0) == 0 || st.rfind("predicted", 0) == 0) << st;
  }
  EXPECT_FALSE(s["paper_case"].get<bool>()); // 300 rpm is not the paper's case

  // What could produce the paper's growth: the TEI margin of this run's conditions (300 rpm:
  // V0 = 3.0 m/s at R_e) with the factor the FE misses by.
  EXPECT_NE(md.find("## What could produce the paper's with-T-M growth"), std::string::npos);
  ASSERT_TRUE(s.contains("growth_outlook")) << s.dump().substr(0, 300);
  const nlohmann::json& go = s["growth_outlook"];
  EXPECT_NEAR(go["tei"]["initial_sliding_speed_ms"].get<double>(), 300 * M_PI / 30 * 0.0957,
              1e-9);
  EXPECT_EQ(go["tei"]["orders"].size(), 20u);
  EXPECT_NEAR(go["missing_factor"].get<double>(),
              s["trace_with_tm"]["dtv_T_needed_for_paper_bpv_um"].get<double>() /
                  s["trace_with_tm"]["fe_final_dtv_T_second_order_peak_to_peak_um"].get<double>(),
              1e-12);
  EXPECT_DOUBLE_EQ(go["tei"]["stop_time_s"].get<double>(),
                   json_of(d / "judder" / "without_tm" / "summary.json")["run"]["stop_time_s"]
                       .get<double>());

  // Like with like: the paper's 269 kJ is set beside our dissipated energy, not the disc's share.
  EXPECT_NE(md.find("| thermal | energy dissipated by friction over the stop [kJ] | 269 |"),
            std::string::npos);
  EXPECT_EQ(md.find("| thermal | heat into the disc over the stop [kJ] | 269 |"),
            std::string::npos);

  // Every image and link of the report points at a file that exists.
  const std::regex link(R"(\]\(([^)]+)\))");
  std::size_t n_links = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator();
       ++it, ++n_links)
    EXPECT_TRUE(fs::exists(d / "report" / (*it)[1].str())) << (*it)[1].str();

  // The thermal figures (Figs. 7/8/10-like) and the judder ones need python3-matplotlib.
  if (!python_has_matplotlib())
    GTEST_SKIP() << "no /usr/bin/python3 with matplotlib: report figures not checked";
  for (const char* png : {"fig07_temperature.png", "fig08_thickness_radii.png", "fig10_dtvT.png",
                          "fig12_time.png", "fig13_waterfall_without_tm.png",
                          "fig13_waterfall_with_tm.png", "fig14_contribution.png"}) {
    EXPECT_TRUE(fs::exists(d / "report" / png)) << png;
    EXPECT_NE(md.find(std::string("](") + png + ")"), std::string::npos) << png;
    if (fs::exists(d / "report" / png)) { // a PNG, not an empty file
      EXPECT_EQ(slurp(d / "report" / png).substr(1, 3), "PNG") << png;
    }
  }
  EXPECT_GE(n_links, 7u);
}

// Both scripts are valid Python 3 (render_views.py's rendering is tested in
// tests/fe_thermal/paraview_output_test.cc). Compiled to the scratch folder, not into the source
// tree's __pycache__.
TEST(PipelineScripts, RenderViewsAndPlotReportByteCompileWithPython3) {
  if (!fs::exists("/usr/bin/python3"))
    GTEST_SKIP() << "no /usr/bin/python3";
  fs::create_directories(folder("pyc"));
  for (const char* script : {"render_views.py", "plot_report.py"}) {
    const std::string src = std::string(BRAKE_SOURCE_DIR) + "/pipeline/scripts/" + script;
    const std::string cmd = "/usr/bin/python3 -c \"import py_compile, sys; "
                            "py_compile.compile(sys.argv[1], cfile=sys.argv[2], doraise=True)\" '" +
                            src + "' '" + (folder("pyc") / script).string() + "c' 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << src;
  }
}

// scripts/mechanism_map.py collects the sweeps of scripts/mechanism-map.sh: on two hand-made
// sweep folders (the layout of `brake-judder sweep`: sweep.csv with its header first, sweep.json
// naming the case folders, each case's summary.json) it writes one row per case with the value
// relative to the default, the failed case marked, and the paper's line from the default case.
TEST(PipelineScripts, MechanismMapCollectsEverySweepsCasesRelativeToTheDefault) {
  if (!fs::exists("/usr/bin/python3"))
    GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path d = folder("mechanism-map");
  fs::remove_all(d);
  const auto write = [](const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  };
  const std::string header = "value,status,max_bpv_without_bar,max_bpv_with_bar,"
                             "max_btv_without_Nm,max_btv_with_Nm,c_pressure_max_pct,"
                             "c_torque_max_pct,peak_temperature_C,dtv_T2_pp_um,"
                             "energy_residual_rel,wall_time_s\n";
  write(d / "speed" / "sweep.csv", header + "1200,0,6.5,6.7,150,153,3,3,207,3.0,1e-9,30\n"
                                             "3000,0,6.5,7.2,150,160,9,9,889,9.5,4e-10,30\n");
  write(d / "speed" / "sweep.json",
        "{\"cases\": [{\"value\": 1200, \"folder\": \"" + (d / "speed" / "a").string() +
            "\", \"status\": 0}, {\"value\": 3000, \"folder\": \"" +
            (d / "speed" / "b").string() + "\", \"status\": 0}]}");
  write(d / "speed" / "a" / "summary.json",
        "{\"trace_with_tm\": {\"dtv_T_needed_for_paper_bpv_um\": 81.7}}");
  write(d / "speed" / "b" / "summary.json",
        "{\"trace_with_tm\": {\"dtv_T_needed_for_paper_bpv_um\": 81.1}}");
  write(d / "k" / "sweep.csv", header + "35,2,nan,nan,nan,nan,nan,nan,nan,nan,nan,nan\n");
  write(d / "k" / "sweep.json", "{\"cases\": [{\"value\": 35, \"folder\": \"" +
                                    (d / "k" / "c").string() + "\", \"status\": 2}]}");
  const std::string cmd = "/usr/bin/python3 '" + std::string(BRAKE_SOURCE_DIR) +
                          "/scripts/mechanism_map.py' '" + d.string() +
                          "' 'Stop/Initial speed|1200, 3000|speed' "
                          "'Thermal: Materials/Disc/Thermal conductivity|35|k' > '" +
                          (d / "log").string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(d / "log");
  const std::string csv = slurp(d / "mechanism_map.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "parameter,value,relative_value,status,dtv_T2_pp_um,max_bpv_with_bar,"
            "max_bpv_without_bar,peak_temperature_C,energy_residual_rel,needed_for_paper_um");
  EXPECT_NE(csv.find("Stop/Initial speed,3000.0,2.5,0,9.5,7.2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("Thermal: Materials/Disc/Thermal conductivity,35.0,0.673"), std::string::npos)
      << csv;
  const std::string md = slurp(d / "mechanism_map.md");
  EXPECT_NE(md.find("| Thermal: Materials/Disc/Thermal conductivity | 35 | 0.67 | failed |"),
            std::string::npos)
      << md;
  if (python_has_matplotlib()) {
    EXPECT_EQ(slurp(d / "mechanism_map.png").substr(1, 3), "PNG");
  }
}

TEST(PipelineRun, RerunWithUnchangedInputsReusesEveryFinishedStage) {
  fs::remove_all(folder("reuse"));
  ASSERT_EQ(run("reuse", short_case_args()).status, 0);
  const Result r = run("reuse", short_case_args());
  ASSERT_EQ(r.status, 0) << r.log;
  for (const char* stage :
       {"mesh", "judder (without T-M)", "thermal", "judder (with T-M)", "compare"})
    EXPECT_NE(r.log.find(std::string("reusing finished stage ") + stage + " (inputs unchanged)"),
              std::string::npos)
        << stage << "\n"
        << r.log;
  const nlohmann::json s = json_of(folder("reuse") / "summary.json");
  EXPECT_TRUE(s["stages"]["thermal"]["reused"].get<bool>());
  EXPECT_GT(s["stages"]["thermal"]["elapsed_when_run_s"].get<double>(), 0.0);

  // A thermal parameter changes thermal, judder with T-M and compare, and nothing upstream.
  const Result c = run(
      "reuse",
      short_case_args({{"Thermal/Overrides", "Time stepping/Time step=0.05 | Time stepping/Output "
                                             "interval=0.05 | Output/ParaView interval=0.5 | "
                                             "Convection/Coefficient multiplier=2"}}));
  ASSERT_EQ(c.status, 0) << c.log;
  const nlohmann::json s2 = json_of(folder("reuse") / "summary.json");
  EXPECT_TRUE(s2["stages"]["mesh"]["reused"].get<bool>());
  EXPECT_TRUE(s2["stages"]["judder (without T-M)"]["reused"].get<bool>());
  EXPECT_FALSE(s2["stages"]["thermal"]["reused"].get<bool>());
  EXPECT_FALSE(s2["stages"]["judder (with T-M)"]["reused"].get<bool>());
  EXPECT_FALSE(s2["stages"]["compare"]["reused"].get<bool>());
}

TEST(PipelineRun, AnalysisParameterChangeRerunsOnlyTheComparison) {
  fs::remove_all(folder("analysis-change"));
  ASSERT_EQ(run("analysis-change", short_case_args()).status, 0);
  const Result r =
      run("analysis-change",
          short_case_args({{"Analysis/Overrides",
                            "Analysis/Judder order=2 | Analysis/Contribution smoothing=0.3"}}));
  ASSERT_EQ(r.status, 0) << r.log;
  const nlohmann::json s = json_of(folder("analysis-change") / "summary.json");
  for (const char* stage : {"mesh", "judder (without T-M)", "thermal", "judder (with T-M)"})
    EXPECT_TRUE(s["stages"][stage]["reused"].get<bool>()) << stage;
  EXPECT_FALSE(s["stages"]["compare"]["reused"].get<bool>());
  // The fingerprint is of the parameters a stage runs with, not of how they were written: the
  // same values in another order, plus an entry set to its default (as the declaration writes it),
  // reuse every stage.
  const Result same =
      run("analysis-change",
          short_case_args({{"Analysis/Overrides", "Analysis/Contribution smoothing=0.3 | "
                                                  "Analysis/Judder order=2 | "
                                                  "Analysis/Contribution grid=0.01"}}));
  ASSERT_EQ(same.status, 0) << same.log;
  const nlohmann::json s3 = json_of(folder("analysis-change") / "summary.json");
  for (const char* stage :
       {"mesh", "judder (without T-M)", "thermal", "judder (with T-M)", "compare"})
    EXPECT_TRUE(s3["stages"][stage]["reused"].get<bool>()) << stage;
}

TEST(PipelineRun, FailingStageIsNamedAndLeavesEarlierStagesIntactAndReusable) {
  fs::remove_all(folder("fail"));
  // A thermal stage that fails when it starts, after the mesh and the judder (an unknown entry
  // fails before any stage now: SeventhProbe.ARunRefusesABadStageOverrideBeforeAnyStageRuns): a
  // Stop duration the judder's stop contradicts.
  const std::string bad = short_case_args({{"Thermal/Overrides", "Stop/Stop duration=30"}});
  const Result r = run("fail", bad);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.log.find("stage 'thermal' failed"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("Stop/Stop duration = 30 s"), std::string::npos) << r.log;
  EXPECT_TRUE(fs::exists(folder("fail") / "mesh" / "stage.json"));
  EXPECT_TRUE(fs::exists(folder("fail") / "judder" / "without_tm" / "stage.json"));
  EXPECT_FALSE(fs::exists(folder("fail") / "thermal" / "stage.json"));
  EXPECT_FALSE(fs::exists(folder("fail") / "summary.json"));

  const Result ok = run("fail", short_case_args());
  ASSERT_EQ(ok.status, 0) << ok.log;
  EXPECT_NE(ok.log.find("reusing finished stage mesh"), std::string::npos);
  EXPECT_NE(ok.log.find("reusing finished stage judder (without T-M)"), std::string::npos);
}

TEST(PipelineRun, UnknownCaseParameterIsRejectedNamingTheEntry) {
  const Result r = run("bad-entry", " --set 'Stop/Initial sped=300'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("Stop/Initial sped"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(folder("bad-entry") / "mesh"));
}

TEST(PipelineRun, MissingDtv0FileIsRejectedNamingTheFile) {
  const Result r = run("bad-dtv", " --set 'Inputs/DTV0 file=/nonexistent/dtv0.csv'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("/nonexistent/dtv0.csv"), std::string::npos) << r.log;
}

TEST(PipelineRun, MalformedStageOverrideIsRejectedNamingTheList) {
  const Result r = run("bad-override", " --set 'Judder/Overrides=Stop/Initial speed 300'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.log.find("Judder/Overrides"), std::string::npos) << r.log;
}

TEST(PipelineRun, BadMeshParameterFailsInTheMeshStageNamingTheEntry) {
  const Result r = run("bad-mesh", " --set 'Mesh/Overrides=Disc geometry/Outer radius=-5'");
  EXPECT_NE(r.status, 0);
  // Refused when the mesh stage's parameters are resolved, before any stage runs.
  EXPECT_NE(r.log.find("stage 'mesh' (its parameters, checked before any stage runs)"),
            std::string::npos)
      << r.log;
  EXPECT_FALSE(fs::exists(folder("bad-mesh") / "mesh"));
  EXPECT_NE(r.log.find("Outer radius"), std::string::npos) << r.log;
}

TEST(PipelineRun, PrintParametersDocumentsEveryCaseEntryWithUnits) {
  const fs::path log = folder("print.log");
  fs::create_directories(folder(""));
  ASSERT_EQ(std::system(
                (std::string(BRAKE_JUDDER_EXE) + " run --print-parameters > '" + log.string() + "'")
                    .c_str()),
            0);
  const std::string t = slurp(log);
  for (const char* e : {"Line pressure", "Initial speed", "DTV0 harmonics", "Coupling", "Overrides",
                        "[bar]", "[rpm]", "CALIBRATED"})
    EXPECT_NE(t.find(e), std::string::npos) << e;
}

// The ParaView series: the .pvd lists files with physical times; each .vtu opens with the VTK
// library and carries the fields under their physical names.
TEST(PipelineRun, ThermalSeriesOpensWithVtkWithNamedFieldsInPhysicalUnits) {
  fs::remove_all(folder("vtk"));
  ASSERT_EQ(run("vtk", short_case_args()).status, 0);
  const fs::path th = folder("vtk") / "thermal";
  const std::string pvd = slurp(th / "thermal.pvd");
  const std::regex ds(R"(timestep=\"([0-9.eE+-]+)\"[^>]*file=\"([^\"]+)\")");
  std::vector<std::pair<double, std::string>> steps;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), ds); it != std::sregex_iterator();
       ++it)
    steps.emplace_back(std::stod((*it)[1]), (*it)[2]);
  ASSERT_GE(steps.size(), 2u) << pvd;
  EXPECT_DOUBLE_EQ(steps.front().first, 0.0);
  for (std::size_t i = 1; i < steps.size(); ++i)
    EXPECT_GT(steps[i].first, steps[i - 1].first);

  std::string file = steps.back().second;
  fs::path vtu = th / file;
  if (vtu.extension() == ".pvtu") { // first piece of the parallel record
    const std::string p = slurp(vtu);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(p, m, std::regex(R"(Source=\"([^\"]+)\")")));
    vtu = vtu.parent_path() / m[1].str();
  }
  ASSERT_TRUE(fs::exists(vtu)) << vtu;
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(vtu.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_NE(grid, nullptr);
  EXPECT_GT(grid->GetNumberOfCells(), 100);
  vtkDataArray* T = grid->GetPointData()->GetArray("temperature_C");
  ASSERT_NE(T, nullptr);
  double range[2];
  T->GetRange(range);
  EXPECT_GE(range[0], 49.0); // initial 50 C, heated only
  EXPECT_LT(range[1], 300.0);
  EXPECT_GT(range[1], 50.0);
  vtkDataArray* u = grid->GetPointData()->GetArray("displacement_m");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->GetNumberOfComponents(), 3);
  u->GetRange(range, -1); // magnitude: thermal growth of a disc is microns, not millimetres
  EXPECT_LT(range[1], 1e-3);
  EXPECT_GT(range[1], 0.0);
}
