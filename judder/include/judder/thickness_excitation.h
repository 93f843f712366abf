#pragma once
// The excitation of the 8-DOF model: the disc thickness variation seen by the contact points,
// h(t, phi) = DTV0(phi) + DTV_T(t, phi)   [paper Eqs. (13) and (16)],
// split evenly between the faces: x_i = -x_o = h / 2 (erratum 7: "1/(2 DTV0)" is DTV0 / 2).
//
// Both parts are held as truncated Fourier series in the disc-frame angle phi:
//   DTV0(phi)    = sum_{n=1..N0} a_n cos(n phi) + b_n sin(n phi)           (mean-free),
//   DTV_T(t,phi) = [c_0(t)] + sum_{n=1..NT} a_n(t) cos(n phi) + b_n(t) sin(n phi),
// with a_n(t), b_n(t), c_0(t) linear in t between the rows of the thermal table (held before
// the first and after the last row). A measured profile (dtv0.csv, or a row of the DTV_T table)
// is a periodic piecewise-linear function; its Fourier coefficients are computed exactly from
// its slope jumps (f'' = sum_k ds_k delta(phi - phi_k), hence c_n = -sum_k ds_k e^{-i n phi_k} /
// (2 pi n^2)). Truncating at order N makes the excitation smooth: the contact velocities
// x_dot = h_phi omega + h_t have no jumps, which a piecewise-linear profile would put at every
// measured angle (thousands per second), each one forcing the step-size control to restart.
#include "common/face_runout.h"
#include "common/thermal_dtv_table.h"

#include <string>
#include <vector>

namespace judder {

class ThicknessExcitation {
public:
  /// Thickness variation and its derivatives at one (t, phi); units um, rad, s.
  struct Sample {
    double h = 0;        ///< [um]
    double h_phi = 0;    ///< dh/dphi [um/rad]
    double h_phiphi = 0; ///< d2h/dphi2 [um/rad^2]
    double h_t = 0;      ///< dh/dt [um/s] (thermal part only)
    double h_phit = 0;   ///< d2h/dphi dt [um/(rad s)]
  };

  /// No excitation (flat, cold disc).
  ThicknessExcitation() = default;

  /// DTV0 from harmonics of DTV0 itself: sum A cos(n phi - psi) (common::parse_harmonics).
  void set_dtv0_harmonics(const std::vector<common::Harmonic>& harmonics);
  /// DTV0 from a face run-out (measured file) at radius r_mm: thickness minus its mean, the
  /// periodic linear interpolant sampled at 0.05 deg, then its first n_orders harmonics.
  void set_dtv0_runout(const common::FaceRunout& runout, double r_mm, int n_orders);
  /// The thermal table DTV_T(t, phi): its first n_orders harmonics per row, with or without the
  /// circumferential mean (uniform thermal growth of the thickness).
  void set_thermal_table(const common::ThermalDtvTable& table, int n_orders, bool include_mean);

  /// h and its derivatives at time t [s], disc-frame angle phi [rad].
  Sample sample(double t, double phi) const;

  bool has_thermal() const { return !thermal_times_.empty(); }
  /// The thermal table's first and last time [s] (0, 0 without one).
  double thermal_start_s() const { return has_thermal() ? thermal_times_.front() : 0.0; }
  double thermal_end_s() const { return has_thermal() ? thermal_times_.back() : 0.0; }
  /// Peak-to-peak of DTV0 over one revolution [um] (sampled at 0.1 deg).
  double dtv0_peak_to_peak_um() const;
  /// Amplitude sqrt(a_n^2 + b_n^2) of DTV0's order n [um] (0 if absent).
  double dtv0_order_amplitude_um(int n) const;
  const std::string& description() const { return description_; }

  /// Fourier coefficients (a_1..a_N, b_1..b_N) of a periodic piecewise-linear function given at
  /// strictly increasing angles [deg] spanning less than 360 (the closing interval is implied).
  static void piecewise_linear_fourier(const std::vector<double>& angles_deg,
                                       const std::vector<double>& values,
                                       int n_orders,
                                       std::vector<double>& a,
                                       std::vector<double>& b,
                                       double& mean);

  /// The Fourier coefficients of a face run-out's DTV at radius r_mm [um]: the periodic linear
  /// interpolant sampled at 0.05 deg (common::FaceRunout::dtv_um), its first n_orders harmonics.
  /// The one conversion of a measured run-out to a series (set_dtv0_runout and the close-loop
  /// use it).
  static void runout_fourier(const common::FaceRunout& runout,
                             double r_mm,
                             int n_orders,
                             std::vector<double>& a,
                             std::vector<double>& b,
                             double& mean);

private:
  static void add_series(const std::vector<double>& a,
                         const std::vector<double>& b,
                         double phi,
                         double& h,
                         double& h_phi,
                         double& h_phiphi);

  std::vector<double> a0_, b0_; // DTV0 harmonics 1..N0 [um]
  std::vector<double> thermal_times_;
  std::vector<std::vector<double>> ta_, tb_; // per row, harmonics 1..NT [um]
  std::vector<double> tmean_;                // per row, circumferential mean [um]
  bool include_mean_ = false;
  std::string description_ = "flat disc";
};

} // namespace judder
