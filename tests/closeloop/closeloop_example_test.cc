// The shipped example run closeloop/examples/synthetic-stop-45bar-1200rpm/ replays the paper's
// story (issue 6): the data are the paper's 45 bar / 1200 rpm stop WITH thermo-mechanical
// coupling -- the DTV_T table this project's thermal FE predicts, synthetic-stop-45bar-1200rpm.
// fe_dtvT.csv beside the synth's .prm, written by closeloop/examples/make-example.sh -- and the
// close-loop's baseline is the model WITHOUT T-M. The loop must find effect (a) thermo_mechanical_dtv (ranked first, added),
// fit an amplitude that the FE's table implies, cut the model error to a third and reduce the
// max BPV error. Through the built executable, `--fast` (screening resolution).
//
// The expected amplitude is computed here from the committed FE table and the run, not stored:
// the lead regenerates the example after merging other changes, and the test follows.
#include "closeloop_test_support.h"

#include "closeloop/measured_run.h"
#include "common/thermal_dtv_table.h"
#include "judder/thickness_excitation.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path example_dir =
    fs::path(BRAKE_SOURCE_DIR) / "closeloop" / "examples" / "synthetic-stop-45bar-1200rpm";

using closeloop_test::slurp;

// 2nd-order Fourier coefficient a + i b of a periodic piecewise-linear ring (values at the
// angles, closing point excluded): v = |c| cos(2 phi - arg c).
std::complex<double> second_order(const std::vector<double>& angles_deg,
                                  const std::vector<double>& values) {
  std::vector<double> a, b;
  double mean = 0;
  judder::ThicknessExcitation::piecewise_linear_fourier(angles_deg, values, 2, a, b, mean);
  return {a[1], b[1]};
}

// What the FE's table implies for effect (a)'s amplitude A (DTV_T = A f(t) cos(2 phi - psi2),
// f the dissipated-energy fraction): g(t), the FE's 2nd order in phase with DTV0's, against
// f(t) = 1 - (n/n0)^2 from the run's own speed channel.
struct FeImplied {
  double a_end = 0;   // g at the end of the table (the definition of A)
  double band_lo = 0; // min g/f over f >= 0.25
  double band_hi = 0; // max g/f over f >= 0.25
  double quadrature_end = 0;
};

FeImplied fe_implied_amplitude(const closeloop::MeasuredRun& run, const fs::path& table_file) {
  const common::ThermalDtvTable table = common::ThermalDtvTable::read(table_file);
  // DTV0's 2nd-order phase at R_e (the effect's psi2).
  std::vector<double> angles, dtv0;
  for (int i = 0; i < 7200; ++i) {
    angles.push_back(0.05 * i);
    dtv0.push_back(run.dtv0().dtv_um(0.05 * i, 95.7));
  }
  const double psi2 = std::arg(second_order(angles, dtv0));
  // Speed: dropouts skipped, a 51-sample running median removes the noise.
  std::vector<double> t, n;
  const auto& ts = run.channels().time_s();
  const auto& speed = run.channels().values("speed_rpm");
  for (std::size_t k = 0; k < ts.size(); ++k)
    if (std::isfinite(speed[k]))
      t.push_back(ts[k]), n.push_back(speed[k]);
  auto speed_at = [&](double time) {
    const std::size_t k =
        std::min<std::size_t>(std::lower_bound(t.begin(), t.end(), time) - t.begin(), t.size() - 1);
    std::vector<double> w(n.begin() + std::max<std::ptrdiff_t>(0, k - 25),
                          n.begin() + std::min(n.size(), k + 26));
    std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
    return w[w.size() / 2];
  };
  const double n0 = run.conditions().initial_speed_rpm;
  std::vector<double> ring_angles(table.angles_deg().begin(), table.angles_deg().end() - 1);
  FeImplied out;
  out.band_lo = 1e300, out.band_hi = -1e300;
  for (std::size_t i = 0; i < table.n_times(); ++i) {
    const std::vector<double> ring(table.values_um()[i].begin(), table.values_um()[i].end() - 1);
    const std::complex<double> c = second_order(ring_angles, ring);
    const double g = std::abs(c) * std::cos(std::arg(c) - psi2);
    const double s = speed_at(table.times_s()[i]) / n0;
    const double f = std::clamp(1.0 - s * s, 0.0, 1.0);
    if (f >= 0.25) {
      out.band_lo = std::min(out.band_lo, g / f);
      out.band_hi = std::max(out.band_hi, g / f);
    }
    if (i + 1 == table.n_times()) {
      out.a_end = g;
      out.quadrature_end = std::abs(c) * std::sin(std::arg(c) - psi2);
    }
  }
  return out;
}

} // namespace

TEST(CloseLoopExample, ShippedRunWithFeThermoMechanicalCouplingIsExplainedByEffectA) {
  const fs::path tmp = fs::path(BRAKE_TEST_TMP) / "closeloop-example";
  fs::remove_all(tmp);
  const fs::path out = tmp / "loop";
  // The judder-side candidates a, g, h, i, j (the paper's story: is the with-T-M difference a
  // thermal DTV growth, a run-out, a mount, the pads or the instrument?). The thermal candidates
  // b-f are tested on hot stops in closeloop_thermal_loop_test.cc; on this 6 s stop at 1200 rpm
  // the whole library costs ~13 min with the calibration (docs/closeloop.md, "Cost"), beyond the
  // suite's budget.
  const closeloop_test::ExeResult r =
      closeloop_test::run_exe("close-loop " + example_dir.string() + " --output " + out.string() +
                                  " --fast --quiet --effects a,g,h,i,j"
                                  " --set \"Close loop/Plots=false\"",
                              "closeloop-example/loop");
  ASSERT_EQ(r.status, 0) << r.output;
  nlohmann::json j;
  {
    std::ifstream in(out / "summary.json");
    ASSERT_TRUE(in) << "no summary.json";
    in >> j;
  }

  // (a) ranked first at the first step and added first.
  ASSERT_GE(j["added"].size(), 1u) << j["verdict"];
  EXPECT_EQ(j["steps"][0]["ranking"][0]["effect"], "thermo_mechanical_dtv") << j["verdict"];
  EXPECT_EQ(j["added"][0]["effect"], "thermo_mechanical_dtv") << j["verdict"];
  // The story's "before" is the baseline without T-M (the default model): its residual is a
  // 2nd-order envelope on pressure or torque that grows over the stop. The calibrated baseline's
  // residual is still mostly the 2nd order (the calibration takes part of the growth's trend
  // into the friction curve, so its evolution need not read "grows").
  const std::string sig = j["signature_default"];
  EXPECT_NE(sig.find("order 2"), std::string::npos) << sig;
  EXPECT_NE(sig.find("grows"), std::string::npos) << sig;
  const std::string sig_cal = j["signature_before"];
  EXPECT_NE(sig_cal.find("order 2"), std::string::npos) << sig_cal;

  // The fitted amplitude against what the FE's DTV_T implies. Tolerance, derived: the judder's
  // response to a thickness variation is linear and quasi-static at 40 Hz (pad modes > 1 kHz),
  // so a least-squares fit of A f(t) to the response of the FE's in-phase history g(t) is a
  // weighted mean of g/f and lies in [min g/f, max g/f] (over f >= 0.25, where the residual has
  // its weight); widened by 3 sigma of the fit (the noise).
  const closeloop::MeasuredRun run = closeloop::MeasuredRun::read(example_dir);
  const FeImplied fe =
      fe_implied_amplitude(run, fs::path(example_dir.string() + ".fe_dtvT.csv"));
  // A per-run parameter: "dtvT_2nd_order_amplitude[<run name>]".
  const double a = closeloop_test::fitted(j["added"][0], "dtvT_2nd_order_amplitude");
  const double sigma_fit = closeloop_test::fitted_sigma(j["added"][0], "dtvT_2nd_order_amplitude");
  const double sigma = std::isfinite(sigma_fit) ? sigma_fit : 0.0; // no widening without one
  EXPECT_GT(fe.a_end, 0.0);
  EXPECT_GE(a, fe.band_lo - 3 * sigma)
      << "fit " << a << " +- " << sigma << " um; FE: A_end " << fe.a_end << ", g/f in ["
      << fe.band_lo << ", " << fe.band_hi << "]";
  EXPECT_LE(a, fe.band_hi + 3 * sigma)
      << "fit " << a << " +- " << sigma << " um; FE: A_end " << fe.a_end << ", g/f in ["
      << fe.band_lo << ", " << fe.band_hi << "]";

  // Error after <= a third of the error before (feature excess, in noise units; before = the
  // baseline without T-M, the default model), and the max BPV / BTV errors smaller.
  const double before = j["excess_default"], after = j["excess_after"];
  // The FE's T-M is small (~3 um peak-to-peak of DTV_T against 92 um of DTV0) but must stand
  // out of the noise: excess 1 is a model error as large as the noise, twice the loop's own
  // "at the noise level" threshold (Close loop/Noise excess = 0.5). Measured: ~2.0.
  EXPECT_GT(before, 1.0) << "the FE's T-M must be visible above the noise";
  EXPECT_LE(after, before / 3.0) << "excess before " << before << ", after " << after;
  const auto& run0 = j["runs"][0];
  const double bpv0 = run0["errors_default"]["all"]["max_bpv_error_bar"];
  const double bpv1 = run0["errors_after"]["all"]["max_bpv_error_bar"];
  EXPECT_LT(bpv1, bpv0);
  const double btv0 = run0["errors_default"]["all"]["max_btv_error_Nm"];
  const double btv1 = run0["errors_after"]["all"]["max_btv_error_Nm"];
  EXPECT_LT(btv1, btv0);
}
