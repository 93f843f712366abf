#pragma once
// The cold axial run-out (LRO) of both friction faces, and the thickness variation it makes.
//
// Conventions (../shared/spec/measured-run-format.md, "dtv0.csv"): angles in the disc frame,
// degrees; inner = piston-side face, outer = finger-side face; each value is the axial position
// of that face in micrometres, positive away from the disc mid-plane. Hence
//   thickness change  h(phi, r) = inner + outer,
//   DTV0(phi, r)      = h - mean_phi(h),
//   mid-plane run-out = (inner - outer) / 2.
// Sources: a measured dtv0.csv (one or several radii; periodic linear interpolation in angle,
// linear in radius, held outside the measured radii) or a harmonic spec.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace common {

/// One harmonic of a periodic function of the disc angle: A cos(n phi - psi).
struct Harmonic {
  int order = 2;             ///< n >= 1 (per revolution)
  double amplitude_um = 0.0; ///< A: half the peak-to-peak of this harmonic [um]
  double phase_deg = 0.0;    ///< psi [deg]: the harmonic peaks at phi = psi / n

  double value(double phi_deg) const;
};

/// Parses "order:amplitude_um:phase_deg; order:amplitude_um:phase_deg; ..." (e.g. "2:22.5:0").
/// InputError naming `what` if malformed.
std::vector<Harmonic> parse_harmonics(const std::string& text, const std::string& what);

/// Where a stage takes the initial run-out DTV0 from (typed, so that `run` gives the mesher and
/// the judder model one DTV0): nothing, a harmonic spec (Eq. 13 syntax of parse_harmonics), or a
/// measured dtv0.csv.
struct Dtv0Input {
  enum class Source { none, harmonics, file };
  Source source = Source::none;
  std::string harmonics;      ///< "order:amplitude_um:phase_deg; ..." (Source::harmonics)
  std::filesystem::path file; ///< dtv0.csv (Source::file)
  /// How messages name the file (Source::file), e.g. the case setting it was copied from; empty:
  /// the stage's own entry and `file`.
  std::string origin;

  static Dtv0Input none() { return {}; }
  static Dtv0Input from_harmonics(std::string h) {
    return {Source::harmonics, std::move(h), {}, {}};
  }
  static Dtv0Input from_file(std::filesystem::path f) {
    return {Source::file, {}, std::move(f), {}};
  }
};

class FaceRunout {
public:
  /// Widest accepted gap between neighbouring measured angles at one radius [deg]: half the
  /// period of the judder-driving 2nd order.
  static constexpr double max_angle_gap_deg = 90.0;

  /// Both faces exactly flat.
  FaceRunout() = default;

  /// Reads a dtv0.csv (columns angle_deg, radius_mm, inner_um, outer_um; other columns are
  /// ignored with a warning on stderr). Validation: every rule of the spec (numeric values, no
  /// NaN, angles in [0, 360), at least 8 distinct angles per radius, no duplicate angle at one
  /// radius, radius > 0) and coverage: no gap wider than max_angle_gap_deg between neighbouring
  /// angles of a radius (periodically). Throws InputError naming file, line and column (or the
  /// radius and the gap). Radii measured at different angles are accepted with a warning.
  static FaceRunout read_csv(const std::filesystem::path& file);

  /// Each face its own harmonics.
  static FaceRunout from_harmonics(std::vector<Harmonic> inner, std::vector<Harmonic> outer);

  /// A thickness variation given as harmonics of DTV0 itself, split evenly between the faces
  /// (paper Eq. 13: x_i = -x_o = DTV0/2 in the common axis, i.e. inner = outer = DTV0/2 in the
  /// away-from-mid-plane convention). A harmonic of amplitude A gives DTV0 peak-to-peak 2A.
  static FaceRunout from_dtv_harmonics(const std::vector<Harmonic>& dtv);

  /// Axial position of each face [um] at disc angle phi [deg, any real] and radius r [mm].
  double inner_um(double phi_deg, double r_mm) const;
  double outer_um(double phi_deg, double r_mm) const;
  /// inner + outer [um].
  double thickness_um(double phi_deg, double r_mm) const;
  /// Thickness minus its circumferential mean at radius r [um].
  double dtv_um(double phi_deg, double r_mm) const;
  /// Lowest and highest dtv_um at radius r over the turn, sampled every 0.05 deg (as judder's
  /// excitation samples it) [um]: {0, 0} for a thickness the same at every angle.
  std::pair<double, double> dtv_range_um(double r_mm) const;
  /// Circumferential mean of the thickness change at r [um] (exact for the interpolant).
  double mean_thickness_um(double r_mm) const;

  bool is_flat() const { return measured_.empty() && inner_h_.empty() && outer_h_.empty(); }
  bool is_measured() const { return !measured_.empty(); }
  /// Radii of a measured profile [mm], ascending (empty for harmonic or flat).
  std::vector<double> radii_mm() const;
  /// The strongest circumferential order above `above` in a measured profile's faces.
  struct OrderContent {
    int order = 0;             ///< 0: none (harmonic or flat faces, or no order above)
    double amplitude_um = 0.0; ///< half its peak-to-peak [um]
    double radius_mm = 0.0;    ///< the ring it is strongest on
    bool inboard = true;       ///< on the inboard (inner_um) face, else the outboard
  };
  /// Over every ring and both faces, the order n in (above, highest] with the largest amplitude
  /// 2 |c_n| of the face's periodic linear interpolant (what a mesh samples at its node
  /// angles); c_n is exact: (1 / (2 pi n^2)) sum_k (s_{k-1} - s_k) e^{-i n phi_k} over the
  /// kinks phi_k, s_k the slope after phi_k. highest <= 0: twice the ring's number of angles.
  OrderContent strongest_order_above(int above, int highest = 0) const;
  /// Where it came from, for reports ("file.csv (3 radii, 36 angles)" / "harmonics ...").
  const std::string& description() const { return description_; }

private:
  struct Ring {
    double radius_mm;
    std::vector<double> angle_deg; // ascending in [0, 360)
    std::vector<double> inner_um, outer_um;
    double value(const std::vector<double>& v, double phi_deg) const;
    double mean(const std::vector<double>& v) const;
  };
  // Linear interpolation between the two rings bracketing r (held outside).
  template <typename F>
  double across_radius(double r_mm, F&& f) const;

  std::vector<Ring> measured_;
  std::vector<Harmonic> inner_h_, outer_h_;
  std::string description_ = "flat faces";
};

/// Wraps an angle into [0, 360).
double wrap_degrees(double phi_deg);

} // namespace common
