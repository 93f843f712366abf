#include "judder/thickness_excitation.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>

namespace judder {

namespace {
constexpr double deg = M_PI / 180.0;
}

void ThicknessExcitation::piecewise_linear_fourier(const std::vector<double>& ang,
                                                   const std::vector<double>& v,
                                                   int n_orders,
                                                   std::vector<double>& a,
                                                   std::vector<double>& b,
                                                   double& mean) {
  const std::size_t n = ang.size();
  a.assign(n_orders, 0.0);
  b.assign(n_orders, 0.0);
  // Slopes of the n intervals [k, k+1] (the last one closes the period) in um/rad.
  std::vector<double> slope(n);
  mean = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = (k + 1) % n;
    const double da = ((k1 == 0 ? ang[0] + 360.0 : ang[k1]) - ang[k]) * deg;
    slope[k] = (v[k1] - v[k]) / da;
    mean += 0.5 * (v[k] + v[k1]) * da;
  }
  mean /= 2 * M_PI;
  // f'' = sum_k ds_k delta(phi - phi_k), ds_k = slope after node k - slope before it.
  // a_n = (1/pi) int f cos = -(1/(pi n^2)) sum ds_k cos(n phi_k); same with sin for b_n.
  for (std::size_t k = 0; k < n; ++k) {
    const double ds = slope[k] - slope[(k + n - 1) % n];
    const double phik = ang[k] * deg;
    for (int m = 1; m <= n_orders; ++m) {
      a[m - 1] -= ds * std::cos(m * phik) / (M_PI * m * m);
      b[m - 1] -= ds * std::sin(m * phik) / (M_PI * m * m);
    }
  }
}

void ThicknessExcitation::set_dtv0_harmonics(const std::vector<common::Harmonic>& hs) {
  int n_max = 0;
  for (const auto& h : hs)
    n_max = std::max(n_max, h.order);
  a0_.assign(n_max, 0.0);
  b0_.assign(n_max, 0.0);
  std::string d = "DTV0 harmonics:";
  for (const auto& h : hs) {
    // A cos(n phi - psi) = A cos(psi) cos(n phi) + A sin(psi) sin(n phi)
    a0_[h.order - 1] += h.amplitude_um * std::cos(h.phase_deg * deg);
    b0_[h.order - 1] += h.amplitude_um * std::sin(h.phase_deg * deg);
    d += common::cat(" order ", h.order, " amplitude ", h.amplitude_um, " um (", 2 * h.amplitude_um,
                     " um p-p) phase ", h.phase_deg, " deg;");
  }
  if (hs.empty())
    d = "DTV0: none (flat disc)";
  description_ = d;
}

void ThicknessExcitation::runout_fourier(const common::FaceRunout& runout,
                                         double r_mm,
                                         int n_orders,
                                         std::vector<double>& a,
                                         std::vector<double>& b,
                                         double& mean) {
  // The run-out interpolated at r (linear across radius) is piecewise linear in phi with nodes
  // at the union of the bracketing rings' angles; a 0.05 deg sampling of it is piecewise linear
  // to within O(h^2) = 1e-6 of the profile's curvature scale, and keeps this independent of
  // FaceRunout's internals.
  const int m = 7200;
  std::vector<double> ang(m), val(m);
  for (int k = 0; k < m; ++k) {
    ang[k] = k * 360.0 / m;
    val[k] = runout.dtv_um(ang[k], r_mm);
  }
  piecewise_linear_fourier(ang, val, n_orders, a, b, mean);
}

void ThicknessExcitation::set_dtv0_runout(const common::FaceRunout& runout,
                                          double r_mm,
                                          int n_orders) {
  common::require(n_orders >= 1 && n_orders <= 500,
                  common::cat("Excitation/File harmonics: ", n_orders, " outside [1, 500]"));
  double mean;
  runout_fourier(runout, r_mm, n_orders, a0_, b0_, mean);
  description_ = common::cat("DTV0 from ", runout.description(), " at r = ", r_mm, " mm (",
                             n_orders, " harmonics kept, ", dtv0_peak_to_peak_um(), " um p-p)");
}

void ThicknessExcitation::set_thermal_table(const common::ThermalDtvTable& table,
                                            int n_orders,
                                            bool include_mean) {
  common::require(n_orders >= 1 && n_orders <= 500,
                  common::cat("Excitation/Thermal harmonics: ", n_orders, " outside [1, 500]"));
  include_mean_ = include_mean;
  thermal_times_ = table.times_s();
  const std::size_t nt = table.n_times();
  ta_.resize(nt);
  tb_.resize(nt);
  tmean_.resize(nt);
  // The closing column (first + 360) repeats the first: drop it for the periodic series.
  std::vector<double> ang(table.angles_deg().begin(), table.angles_deg().end() - 1);
  for (std::size_t i = 0; i < nt; ++i) {
    std::vector<double> v(table.values_um()[i].begin(), table.values_um()[i].end() - 1);
    piecewise_linear_fourier(ang, v, n_orders, ta_[i], tb_[i], tmean_[i]);
  }
  description_ += common::cat(
      "; DTV_T table ", nt, " times x ", table.n_angles(), " angles at r = ", table.radius_mm(),
      " mm (", n_orders, " harmonics kept, mean ", include_mean ? "included" : "excluded", ")");
}

void ThicknessExcitation::add_series(const std::vector<double>& a,
                                     const std::vector<double>& b,
                                     double phi,
                                     double& h,
                                     double& h_phi,
                                     double& h_phiphi) {
  // cos(n phi), sin(n phi) by the angle-addition recurrence (exact to rounding for n <= 500).
  const double c1 = std::cos(phi), s1 = std::sin(phi);
  double c = 1.0, s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double cn = c * c1 - s * s1;
    s = s * c1 + c * s1;
    c = cn;
    const double n = static_cast<double>(k + 1);
    const double term = a[k] * c + b[k] * s;
    h += term;
    h_phi += n * (-a[k] * s + b[k] * c);
    h_phiphi -= n * n * term;
  }
}

ThicknessExcitation::Sample ThicknessExcitation::sample(double t, double phi) const {
  Sample out;
  add_series(a0_, b0_, phi, out.h, out.h_phi, out.h_phiphi);
  if (thermal_times_.empty())
    return out;
  const auto& T = thermal_times_;
  const std::size_t nt = T.size();
  auto row = [&](std::size_t i, double& h, double& hp, double& hpp) {
    h = include_mean_ ? tmean_[i] : 0.0, hp = 0.0, hpp = 0.0;
    add_series(ta_[i], tb_[i], phi, h, hp, hpp);
  };
  if (nt == 1 || t <= T.front() || t >= T.back()) {
    double h, hp, hpp;
    row(t <= T.front() ? 0 : nt - 1, h, hp, hpp);
    out.h += h, out.h_phi += hp, out.h_phiphi += hpp;
    return out;
  }
  const std::size_t i1 =
      static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin());
  const std::size_t i0 = i1 - 1;
  const double dt = T[i1] - T[i0];
  const double w = (t - T[i0]) / dt;
  double h0, hp0, hpp0, h1, hp1, hpp1;
  row(i0, h0, hp0, hpp0);
  row(i1, h1, hp1, hpp1);
  out.h += (1 - w) * h0 + w * h1;
  out.h_phi += (1 - w) * hp0 + w * hp1;
  out.h_phiphi += (1 - w) * hpp0 + w * hpp1;
  out.h_t = (h1 - h0) / dt;
  out.h_phit = (hp1 - hp0) / dt;
  return out;
}

double ThicknessExcitation::dtv0_peak_to_peak_um() const {
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k < 3600; ++k) {
    double h = 0, hp = 0, hpp = 0;
    add_series(a0_, b0_, k * 0.1 * deg, h, hp, hpp);
    lo = std::min(lo, h), hi = std::max(hi, h);
  }
  return hi - lo;
}

double ThicknessExcitation::dtv0_order_amplitude_um(int n) const {
  if (n < 1 || n > static_cast<int>(a0_.size()))
    return 0.0;
  return std::hypot(a0_[n - 1], b0_[n - 1]);
}

} // namespace judder
