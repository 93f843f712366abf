// Verification of the envelopes, the T-M contributions of Section 5.2, the run figures and the
// `brake-judder compare` command, on synthetic runs whose answers are known in closed form.
#include "common/errors.h"
#include "judder/analysis/compare_command.h"
#include "judder/analysis/envelope.h"
#include "judder/analysis/run_analysis.h"
#include "judder/analysis/tm_contribution.h"
#include "judder/judder_series.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

using namespace judder::analysis;
namespace fs = std::filesystem;

namespace {
// A synthetic stop of the paper's case: 1200 rpm to rest in 6.15 s (linear), sampled at 2 kHz,
// P_b = 45 + A_p(t) sin(2 * 2 pi r), M_b = 500 + 50 t + A_m(t) sin(2 * 2 pi r + 0.4), caliper
// acceleration a fixed 25 Hz tone (not order-locked; order 1.25 at 1200 rpm, 10 at 150 rpm, so
// it crosses the whole order map), P0 = 45 bar (in bpv_bar; the series does not carry P0).
judder::JudderSeries make_run(const std::function<double(double)>& a_p,
                              const std::function<double(double)>& a_m,
                              double t_end = 6.3) {
  const double v0 = 1200, decel = 1200 / 6.15, fs_Hz = 2000;
  judder::JudderSeries s;
  for (std::size_t i = 0; i <= static_cast<std::size_t>(t_end * fs_Hz); ++i) {
    const double t = i / fs_Hz;
    const double tt = std::min(t, v0 / decel);
    const double r = (v0 * tt - 0.5 * decel * tt * tt) / 60;
    const double ph = 4 * M_PI * r;
    s.time_s.push_back(t);
    s.speed_rpm.push_back(std::max(0.0, v0 - decel * t));
    s.revolutions.push_back(r);
    s.angle_deg.push_back(std::fmod(360 * r, 360.0));
    s.pressure_bar.push_back(45 + a_p(t) * std::sin(ph));
    s.bpv_bar.push_back(s.pressure_bar.back() - 45);
    s.torque_Nm.push_back(500 + 50 * t + a_m(t) * std::sin(ph + 0.4));
    s.btv_Nm.push_back(a_m(t) * std::sin(ph + 0.4));
    s.caliper_accel_ms2.push_back(0.3 * std::sin(2 * M_PI * 25 * t));
    s.mu.push_back(0.4);
  }
  return s;
}

AnalysisOptions quick_options() {
  AnalysisOptions o;
  o.write_png = false;
  return o;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "(no InputError thrown)";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(BRAKE_TEST_TMP) / ("analysis_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs the executable, returns its exit status; stderr in *err.
int run_exe(const std::string& args, std::string* err, const fs::path& dir) {
  const fs::path e = dir / "stderr.txt";
  const int rc = std::system((std::string(BRAKE_JUDDER_EXE) + " " + args + " > " +
                              (dir / "stdout.txt").string() + " 2> " + e.string())
                                 .c_str());
  *err = slurp(e);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
} // namespace

// ---------------------------------------------------------------- the paper's numbers

TEST(AnalysisContribution, ThePaperPressureExtremesGiveSixPercentLiterallyAndFortyFiveAsShare) {
  // Paper Section 5.2: 42.1-48.9 bar without T-M, 39.6-51.9 bar with; trend 45 bar (P0).
  const auto lit = contribution(51.9, 39.6, 45, 48.9, 42.1, 45, ContributionDefinition::literal);
  EXPECT_NEAR(lit.upper_pct, 100 * 3.0 / 48.9, 1e-9); // 6.13 %
  EXPECT_NEAR(lit.lower_pct, 100 * 2.5 / 42.1, 1e-9); // 5.94 %
  EXPECT_NEAR(lit.average_pct, 6.04, 0.01);
  const auto share =
      contribution(51.9, 39.6, 45, 48.9, 42.1, 45, ContributionDefinition::share_of_with);
  EXPECT_NEAR(share.upper_pct, 100 * (6.9 - 3.9) / 6.9, 1e-9); // 43.48 %
  EXPECT_NEAR(share.lower_pct, 100 * (5.4 - 2.9) / 5.4, 1e-9); // 46.30 %
  EXPECT_NEAR(share.average_pct, 44.89, 0.01);                 // the paper: "reach 45 %"
  const auto rel =
      contribution(51.9, 39.6, 45, 48.9, 42.1, 45, ContributionDefinition::relative_to_without);
  EXPECT_NEAR(rel.upper_pct, 100 * 3.0 / 3.9, 1e-9);
  EXPECT_NEAR(rel.lower_pct, 100 * 2.5 / 2.9, 1e-9);
  EXPECT_NEAR(rel.average_pct, 81.57, 0.01);
}

TEST(AnalysisContribution, ThePaperMaxBtvAsSymmetricExcursionsGiveFortySevenPercentAsShare) {
  // 114.2 and 215.8 N m peak-to-peak about a common trend: excursions of half of each.
  const auto c = contribution(215.8 / 2, -215.8 / 2, 0, 114.2 / 2, -114.2 / 2, 0,
                              ContributionDefinition::share_of_with);
  EXPECT_NEAR(c.average_pct, 100 * (215.8 - 114.2) / 215.8, 1e-9); // 47.08 %
  EXPECT_NEAR(c.upper_pct, c.lower_pct, 1e-12);
}

TEST(AnalysisContribution, ANonPositiveDenominatorGivesNoValueInsteadOfAnArbitraryOne) {
  const auto c = contribution(45, 45, 45, 46, 44, 45, ContributionDefinition::share_of_with);
  EXPECT_TRUE(std::isnan(c.upper_pct));
  EXPECT_TRUE(std::isnan(c.average_pct));
}

// ---------------------------------------------------------------- envelopes

TEST(AnalysisEnvelope, UpperAndLowerEnvelopesFollowAGrowingAmplitudeOneCycleAtATime) {
  const auto run = make_run([](double t) { return 2 + 0.5 * t; }, [](double) { return 50.0; });
  const Envelope e =
      compute_envelope(run.time_s, run.revolutions, run.pressure_bar, 2.0, {0.0, 6.0, 0.05});
  // Cycles of half a revolution completed by 6 s: 2 * r(6 s) = 2 * 61.46.
  EXPECT_EQ(e.n_cycles(), 122u);
  for (std::size_t k = 0; k < e.n_cycles(); ++k) {
    const double t_u = e.upper_time_s[k], t_l = e.lower_time_s[k];
    // The sampled peak misses the true one by <= A (1 - cos(pi / samples per cycle)); at the
    // slowest cycle in 0-6 s (29 rpm) there are 2000 samples per cycle, at the fastest 50: the
    // bound at 50 is 0.2 % of A. The growth of A shifts the peak of A(t) sin by O(A'/omega^2 A).
    EXPECT_NEAR(e.upper[k], 45 + 2 + 0.5 * t_u, 0.003 * (2 + 0.5 * t_u) + 1e-3) << k;
    EXPECT_NEAR(e.lower[k], 45 - 2 - 0.5 * t_l, 0.003 * (2 + 0.5 * t_l) + 1e-3) << k;
    // The cycle's angle-average of 45 + A sin over a whole cycle: 45 up to A's growth.
    EXPECT_NEAR(e.trend[k], 45.0, 0.02) << k;
  }
  EXPECT_TRUE(std::isnan(e.upper_at(-1.0)));
  EXPECT_NEAR(e.upper_at(3.0), 45 + 2 + 1.5, 0.02);
}

TEST(AnalysisEnvelope, AnInvalidOrderIsRejectedNamingIt) {
  const auto run = make_run([](double) { return 2.0; }, [](double) { return 50.0; }, 1.0);
  EXPECT_NE(message_of([&] {
              compute_envelope(run.time_s, run.revolutions, run.pressure_bar, 0.0);
            }).find("order"),
            std::string::npos);
}

TEST(AnalysisContribution, ContributionCurvesMatchTheClosedFormForEveryDefinition) {
  // Without T-M: constant amplitude 3.25 bar; with T-M: 3.25 + 1.5 t (both about 45 bar).
  const auto a_wo = [](double) { return 3.25; };
  const auto a_w = [](double t) { return 3.25 + 1.5 * t; };
  const auto wo = make_run(a_wo, [](double) { return 57.0; });
  const auto w = make_run(a_w, [](double) { return 57.0; });
  const Envelope e_wo = compute_envelope(wo.time_s, wo.revolutions, wo.pressure_bar, 2.0, {0, 6});
  const Envelope e_w = compute_envelope(w.time_s, w.revolutions, w.pressure_bar, 2.0, {0, 6});
  for (auto d : {ContributionDefinition::share_of_with, ContributionDefinition::literal,
                 ContributionDefinition::relative_to_without}) {
    ContributionOptions o;
    o.definition = d;
    const ContributionCurves c = compute_contribution(e_w, e_wo, o);
    ASSERT_GT(c.size(), 500u);
    for (std::size_t i = 0; i < c.size(); i += 10) {
      const double t = c.time_s[i];
      const double x_w = a_w(t), x_wo = a_wo(t);
      const double exact = d == ContributionDefinition::share_of_with
                               ? 100 * (x_w - x_wo) / x_w
                               : 100 * (x_w - x_wo) / x_wo; // relative to without
      if (d == ContributionDefinition::literal) {
        // C_u = (E_uw - E_uwo)/E_uwo = (x_w - x_wo)/(45 + x_wo); C_l = (x_w - x_wo)/(45 - x_wo).
        const double cu = 100 * (x_w - x_wo) / (45 + x_wo);
        const double cl = 100 * (x_w - x_wo) / (45 - x_wo);
        // Envelope errors: <= 0.3 % of A per point (see the envelope test) plus the linear
        // interpolation of a linear A between peaks (exact): 0.3 % of 12 bar over 45 bar.
        EXPECT_NEAR(c.upper_pct[i], cu, 0.1) << t;
        EXPECT_NEAR(c.lower_pct[i], cl, 0.1) << t;
      } else {
        // Excursion errors of 0.3 % of A plus the trend error (<= 0.02 bar) over A >= 3.25 bar.
        const double tol = 100 * (0.003 * 2 + 0.02 / 3.25) * (1 + std::abs(exact) / 100) + 0.5;
        EXPECT_NEAR(c.average_pct[i], exact, tol) << to_string(d) << " at " << t;
      }
    }
  }
}

TEST(AnalysisContribution, IdenticalRunsContributeNothing) {
  const auto run = make_run([](double t) { return 3 + t; }, [](double) { return 57.0; });
  const Envelope e = compute_envelope(run.time_s, run.revolutions, run.pressure_bar, 2.0, {0, 6});
  const ContributionCurves c = compute_contribution(e, e, {});
  for (std::size_t i = 0; i < c.size(); ++i)
    EXPECT_NEAR(c.average_pct[i], 0.0, 1e-9);
  EXPECT_NEAR(c.max_smoothed_pct(), 0.0, 1e-9);
}

// ---------------------------------------------------------------- run figures

TEST(AnalysisRunFigures, FiguresOfASyntheticJudderRunAreTheKnownOnes) {
  const auto run = make_run([](double) { return 3.25; }, [](double) { return 57.1; });
  const RunFigures f = compute_figures(run, quick_options());
  EXPECT_DOUBLE_EQ(f.t_end_s, 6.0);
  // Per-revolution p2p of a 2nd-order sine: 2 A, minus at most 2 A (1 - cos(pi/50)) of sampling.
  EXPECT_NEAR(f.max_bpv_bar, 6.5, 0.013);
  EXPECT_LE(f.max_bpv_bar, 6.5 + 1e-9);
  EXPECT_NEAR(f.bpv_range_bar, 6.5, 0.013);
  EXPECT_NEAR(f.pressure_min_bar, 45 - 3.25, 0.0065);
  // BTV from the btv_Nm column: the torque trend 500 + 50 t does not enter it.
  EXPECT_NEAR(f.max_btv_Nm, 114.2, 0.23);
  EXPECT_NEAR(f.btv_range_Nm, 114.2, 0.23);
  EXPECT_GT(f.torque_max_Nm - f.torque_min_Nm, 300.0);
  EXPECT_EQ(f.bpv_dominant_order, 2.0);
  EXPECT_EQ(f.btv_dominant_order, 2.0);
  EXPECT_NEAR(f.bpv_dominant_order_max_amplitude_bar, 3.25, 0.01);
  // BTV at the start: the 2nd order at the first frame's speed (40 Hz at 1200 rpm).
  EXPECT_NEAR(f.btv_dominant_frequency_at_start_Hz, 2 * f.speed_at_start_frame_rpm / 60, 0.1);
  EXPECT_NEAR(f.btv_dominant_frequency_at_start_Hz, 40.0, 1.0);
  // The caliper's 25 Hz tone does not follow the order.
  EXPECT_NEAR(f.caliper_accel_dominant_frequency_Hz, 25.0, 0.1);
  // (Its order power fraction depends on the speed range covered, see the docs; the order-map
  // test checks that metric on a clean case.)
  EXPECT_GT(f.btv_order_power_fraction, 0.95);
  EXPECT_TRUE(f.stopped);
  EXPECT_NEAR(f.stop_time_s, 6.15 * (1 - 1.0 / 1200), 1e-3);
  EXPECT_EQ(f.n_incomplete_revolutions, 0u);
  const nlohmann::json j = f.to_json();
  EXPECT_DOUBLE_EQ(j.at("max_bpv_bar").get<double>(), f.max_bpv_bar);
  EXPECT_TRUE(j.contains("caliper_accel_rms_ms2"));
}

TEST(AnalysisRunFigures, DropoutsAndAMissingCaliperChannelAreHandledWithoutNaN) {
  auto run = make_run([](double) { return 3.25; }, [](double) { return 57.1; });
  for (std::size_t i = 0; i < run.size(); ++i) {
    if (i % 500 == 0)
      run.pressure_bar[i] = run.torque_Nm[i] = std::nan(""); // single-sample dropouts
    if (run.time_s[i] > 2.0 && run.time_s[i] < 2.1)
      run.pressure_bar[i] = std::nan(""); // a 0.1 s hole: ~1.7 revolutions
  }
  run.caliper_accel_ms2.assign(run.size(), std::nan(""));
  run.revolutions.assign(run.size(), std::nan("")); // no encoder: integrated from the speed
  const RunFigures f = compute_figures(run, quick_options());
  EXPECT_NEAR(f.max_bpv_bar, 6.5, 0.013);
  EXPECT_GE(f.n_incomplete_revolutions, 2u);
  EXPECT_TRUE(std::isnan(f.caliper_accel_rms_ms2));
  EXPECT_TRUE(f.to_json().at("caliper_accel_rms_ms2").is_null());
  EXPECT_EQ(f.bpv_dominant_order, 2.0);
}

TEST(AnalysisRunFigures, AWindowWithoutACompleteRevolutionIsRejectedNamingTheWindow) {
  const auto run = make_run([](double) { return 3.25; }, [](double) { return 57.1; }, 1.0);
  AnalysisOptions o = quick_options();
  o.t_begin_s = 0.5;
  o.t_end_s = 0.52;
  EXPECT_NE(message_of([&] { compute_figures(run, o); }).find("window"), std::string::npos);
  o.t_begin_s = 2.0;
  o.t_end_s = 3.0;
  EXPECT_NE(message_of([&] { compute_figures(run, o); }).find("does not overlap"),
            std::string::npos);
}

TEST(AnalysisRunFigures, AnalyseRunWritesTheResultFilesWithoutNaN) {
  const auto run = make_run([](double) { return 3.25; }, [](double) { return 57.1; });
  const fs::path d = scratch("run");
  analyse_run(run, quick_options(), d);
  for (const char* f : {"signals.csv", "revolutions.csv", "order_map_bpv.csv", "order_map_btv.csv",
                        "order_map_caliper_accel.csv", "waterfall_bpv.csv", "waterfall_btv.csv",
                        "waterfall_caliper_accel.csv", "figures.json"}) {
    ASSERT_TRUE(fs::exists(d / f)) << f;
    if (std::string(f) != "signals.csv" && std::string(f) != "figures.json") {
      EXPECT_EQ(slurp(d / f).find(",nan"), std::string::npos) << f;
      EXPECT_EQ(slurp(d / f).find("nan,"), std::string::npos) << f;
    }
  }
  const auto j = nlohmann::json::parse(slurp(d / "figures.json"));
  EXPECT_NEAR(j.at("max_bpv_bar").get<double>(), 6.5, 0.013);
}

// ---------------------------------------------------------------- brake-judder compare

TEST(AnalysisCompareCommand, ComparesTwoRunsAndWritesEnvelopesContributionsAndJson) {
  const fs::path d = scratch("compare");
  make_run([](double) { return 3.25; }, [](double) { return 57.1; }).write_csv(d / "without.csv");
  make_run([](double t) { return 3.25 + 0.48 * t; }, [](double t) { return 57.1 + 8.5 * t; })
      .write_csv(d / "with.csv");
  std::string err;
  const int rc = run_exe("compare --without " + (d / "without.csv").string() + " --with " +
                             (d / "with.csv").string() + " --output " + (d / "out").string() +
                             " --set 'Analysis/Write PNG=false'",
                         &err, d);
  ASSERT_EQ(rc, 0) << err;
  for (const char* f :
       {"envelopes_pressure.csv", "envelopes_torque.csv", "contribution_pressure.csv",
        "contribution_torque.csv", "comparison.json", "parameters.prm", "parameters.json",
        "with/figures.json", "without/revolutions.csv"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
  const auto j = nlohmann::json::parse(slurp(d / "out" / "comparison.json"));
  EXPECT_EQ(j.at("judder_order").get<double>(), 2.0);
  EXPECT_EQ(j.at("contribution_definition").get<std::string>(), "share of with");
  // With-T-M amplitude A(t) = 3.25 + 0.48 t: share (A - 3.25)/A grows with time, so its maximum
  // is at the last grid point of the contribution (the last complete judder cycle before 6 s).
  const auto c_csv = slurp(d / "out" / "contribution_pressure.csv");
  const auto last_line = c_csv.substr(c_csv.rfind('\n', c_csv.size() - 2) + 1);
  const double t_last = std::stod(last_line.substr(0, last_line.find(',')));
  const double a_last = 3.25 + 0.48 * t_last;
  const double c_max =
      j.at("contribution_pressure").at("share of with").at("max_c_average_pct").get<double>();
  // Envelope errors <= 0.3 % of A (sampling) on both runs: ~0.6 points of percentage.
  EXPECT_NEAR(c_max, 100 * (a_last - 3.25) / a_last, 1.0);
  // Max BPV: the p2p of the revolution where A is largest lies between 2 A(t_begin) and
  // 2 A(t_end) of that revolution: 2 A(t_mid) +- 0.48 * duration (plus the sampling loss).
  const double t_bpv = j.at("with_tm").at("max_bpv_time_s").get<double>();
  const double duration = 60 / j.at("with_tm").at("max_bpv_speed_rpm").get<double>();
  EXPECT_NEAR(j.at("with_tm").at("max_bpv_bar").get<double>(), 2 * (3.25 + 0.48 * t_bpv),
              0.48 * duration + 0.013);
  EXPECT_TRUE(j.at("contribution_pressure").contains("literal"));
}

TEST(AnalysisCompareCommand, AMissingInputFileIsAnErrorNamingTheOptionAndTheFile) {
  const fs::path d = scratch("compare_missing");
  make_run([](double) { return 3.25; }, [](double) { return 57.1; }, 1.0)
      .write_csv(d / "without.csv");
  std::string err;
  const int rc = run_exe("compare --without " + (d / "without.csv").string() + " --with " +
                             (d / "nowhere.csv").string() + " --output " + (d / "out").string(),
                         &err, d);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("--with"), std::string::npos) << err;
  EXPECT_NE(err.find("nowhere.csv"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "out" / "comparison.json"));
}

TEST(AnalysisCompareCommand, AMissingColumnIsAnErrorNamingTheColumnAndTheFile) {
  const fs::path d = scratch("compare_column");
  const auto run = make_run([](double) { return 3.25; }, [](double) { return 57.1; }, 1.0);
  run.write_csv(d / "good.csv");
  // Drop the torque_Nm column (the 7th) from a copy.
  std::ifstream in(d / "good.csv");
  std::ofstream out(d / "bad.csv");
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '#') {
      out << line << "\n";
      continue;
    }
    std::stringstream ss(line);
    std::string field, joined;
    for (int k = 0; std::getline(ss, field, ','); ++k)
      if (k != 6)
        joined += (joined.empty() ? "" : ",") + field;
    out << joined << "\n";
  }
  out.close();
  std::string err;
  const int rc = run_exe("compare --without " + (d / "bad.csv").string() + " --with " +
                             (d / "good.csv").string() + " --output " + (d / "out").string(),
                         &err, d);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("torque_Nm"), std::string::npos) << err;
  EXPECT_NE(err.find("bad.csv"), std::string::npos) << err;
}

TEST(AnalysisCompareCommand, AnUnknownContributionDefinitionIsRejectedNamingTheEntry) {
  const fs::path d = scratch("compare_definition");
  std::string err;
  const int rc = run_exe("compare --without a.csv --with b.csv --set "
                         "'Analysis/Contribution definition=ratio'",
                         &err, d);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("Contribution definition"), std::string::npos) << err;
}
