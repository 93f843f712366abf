#include "common/face_runout.h"

#include "common/csv_table.h"
#include "common/errors.h"
#include "common/text.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace common {

namespace {
constexpr double deg = M_PI / 180.0;
}

double wrap_degrees(double phi_deg) {
  double w = std::fmod(phi_deg, 360.0);
  if (w < 0)
    w += 360.0;
  if (w >= 360.0)
    w -= 360.0;
  return w;
}

double Harmonic::value(double phi_deg) const {
  return amplitude_um * std::cos((order * phi_deg - phase_deg) * deg);
}

std::vector<Harmonic> parse_harmonics(const std::string& text, const std::string& what) {
  std::vector<Harmonic> out;
  std::istringstream is(text);
  for (std::string item; std::getline(is, item, ';');) {
    item = trim(item);
    if (item.empty())
      continue;
    std::vector<std::string> parts;
    std::istringstream ps(item);
    for (std::string p; std::getline(ps, p, ':');)
      parts.push_back(trim(p));
    const std::string shown = what + ": harmonic " + shown_value(item);
    if (parts.size() != 3)
      throw InputError(shown + " is not of the form order:amplitude_um:phase_deg");
    // Each field on its own, so that the message says which one is wrong and how.
    const auto number = [&](const std::string& field, const char* name) {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      if (field.empty() || end != field.c_str() + field.size())
        throw InputError(shown + ": " + name + " '" + printable(field) +
                         "' is not a number (order:amplitude_um:phase_deg)");
      return v;
    };
    Harmonic h;
    const double order = number(parts[0], "order");
    if (!(order == std::floor(order)) || order < 1 || order > 200)
      throw InputError(shown + ": order " + parts[0] +
                       " must be a whole number in [1, 200] (the circumferential order n of "
                       "A cos(n phi - psi))");
    h.order = static_cast<int>(order);
    h.amplitude_um = number(parts[1], "amplitude");
    h.phase_deg = number(parts[2], "phase");
    if (!std::isfinite(h.amplitude_um) || std::abs(h.amplitude_um) > 5000.0)
      throw InputError(shown + ": amplitude outside [-5000, 5000] um");
    // An angle: any real in principle, but beyond 1e6 deg a double holds no fraction of a
    // degree the cosine could use (1e308 deg has no digits below 1e292).
    if (!std::isfinite(h.phase_deg) || std::abs(h.phase_deg) > 1e6)
      throw InputError(shown + ": phase " + printable(parts[2]) +
                       " deg outside [-1e6, 1e6] deg (an angle: give it in [0, 360))");
    // One order given twice was summed without a word (eighth probe: '2:20:0; 2:20:180' ran a
    // zero DTV0, BPV 0 bar, the 40 um the user wrote recorded).
    for (const Harmonic& g : out)
      if (g.order == h.order)
        throw InputError(cat(what, ": order ", h.order, " is given twice ('", printable(text),
                             "'); give each order once, with its amplitude and phase"));
    out.push_back(h);
  }
  return out;
}

double FaceRunout::Ring::value(const std::vector<double>& v, double phi_deg) const {
  const double p = wrap_degrees(phi_deg);
  const std::size_t n = angle_deg.size();
  // First angle strictly greater than p; the interval is [k-1, k] with periodic closure.
  const auto it = std::upper_bound(angle_deg.begin(), angle_deg.end(), p);
  const std::size_t k = static_cast<std::size_t>(it - angle_deg.begin());
  std::size_t i0, i1;
  double a0, a1;
  if (k == 0) { // p before the first angle: between the last (shifted by -360) and the first
    i0 = n - 1, i1 = 0, a0 = angle_deg[n - 1] - 360.0, a1 = angle_deg[0];
  } else if (k == n) { // after the last: between the last and the first (+360)
    i0 = n - 1, i1 = 0, a0 = angle_deg[n - 1], a1 = angle_deg[0] + 360.0;
  } else {
    i0 = k - 1, i1 = k, a0 = angle_deg[k - 1], a1 = angle_deg[k];
  }
  const double w = (p - a0) / (a1 - a0);
  return (1 - w) * v[i0] + w * v[i1];
}

double FaceRunout::Ring::mean(const std::vector<double>& v) const {
  // Exact mean of the periodic piecewise-linear interpolant (trapezoids, closing interval).
  const std::size_t n = angle_deg.size();
  double s = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double da = (j == 0 ? angle_deg[0] + 360.0 : angle_deg[j]) - angle_deg[i];
    s += 0.5 * (v[i] + v[j]) * da;
  }
  return s / 360.0;
}

template <typename F>
double FaceRunout::across_radius(double r_mm, F&& f) const {
  if (measured_.size() == 1 || r_mm <= measured_.front().radius_mm)
    return f(measured_.front());
  if (r_mm >= measured_.back().radius_mm)
    return f(measured_.back());
  std::size_t k = 1;
  while (measured_[k].radius_mm < r_mm)
    ++k;
  const auto& a = measured_[k - 1];
  const auto& b = measured_[k];
  const double w = (r_mm - a.radius_mm) / (b.radius_mm - a.radius_mm);
  return (1 - w) * f(a) + w * f(b);
}

FaceRunout FaceRunout::read_csv(const std::filesystem::path& file) {
  const CsvTable t = common::read_csv(file, CsvReadOptions{false, 1});
  const std::size_t ca = t.column("angle_deg"), cr = t.column("radius_mm"),
                    ci = t.column("inner_um"), co = t.column("outer_um");
  for (const auto& h : t.header)
    if (h != "angle_deg" && h != "radius_mm" && h != "inner_um" && h != "outer_um")
      std::cerr << "warning: " << t.file << ": column '" << h << "' is not used\n";

  FaceRunout out;
  for (std::size_t i = 0; i < t.n_rows(); ++i) {
    const auto& row = t.rows[i];
    const std::size_t line = t.line_of_row[i];
    const double a = row[ca], r = row[cr];
    if (!(a >= 0.0 && a < 360.0))
      throw InputError(location(t.file, line, "angle_deg") + ": angle " + cat(a) +
                       " outside [0, 360)");
    if (!(r > 0.0 && r < 10000.0))
      throw InputError(location(t.file, line, "radius_mm") + ": radius " + cat(r) +
                       " mm is not in (0, 10000)");
    for (std::size_t c : {ci, co})
      if (std::abs(row[c]) > 5000.0)
        throw InputError(location(t.file, line, t.header[c]) + ": run-out " + cat(row[c]) +
                         " um is implausible (|value| > 5000 um)");
    auto ring = std::find_if(out.measured_.begin(), out.measured_.end(),
                             [&](const Ring& g) { return std::abs(g.radius_mm - r) < 1e-6; });
    if (ring == out.measured_.end()) {
      out.measured_.push_back(Ring{r, {}, {}, {}});
      ring = out.measured_.end() - 1;
    }
    for (double existing : ring->angle_deg)
      if (std::abs(existing - a) < 1e-9)
        throw InputError(location(t.file, line, "angle_deg") + ": angle " + cat(a) +
                         " appears twice at radius " + cat(r) + " mm");
    ring->angle_deg.push_back(a);
    ring->inner_um.push_back(row[ci]);
    ring->outer_um.push_back(row[co]);
  }
  for (auto& ring : out.measured_) {
    if (ring.angle_deg.size() < 8)
      throw InputError(printable(t.file) + ": radius " + cat(ring.radius_mm) + " mm has " +
                       std::to_string(ring.angle_deg.size()) + " angles, at least 8 are required");
    std::vector<std::size_t> idx(ring.angle_deg.size());
    for (std::size_t i = 0; i < idx.size(); ++i)
      idx[i] = i;
    std::sort(idx.begin(), idx.end(),
              [&](auto x, auto y) { return ring.angle_deg[x] < ring.angle_deg[y]; });
    Ring sorted{ring.radius_mm, {}, {}, {}};
    for (auto i : idx) {
      sorted.angle_deg.push_back(ring.angle_deg[i]);
      sorted.inner_um.push_back(ring.inner_um[i]);
      sorted.outer_um.push_back(ring.outer_um[i]);
    }
    ring = std::move(sorted);
    // The profile must go round the disc: linear interpolation across a gap wider than a
    // quarter turn cannot represent the 2nd order that drives judder (its half period is 90 deg),
    // and a gap that wide is what a file cut short, a sector-only measurement or angles written
    // in radians look like (the spec is silent on coverage: docs/formats.md, "dtv0.csv").
    const auto& a = ring.angle_deg;
    double widest = a.front() + 360.0 - a.back();
    double widest_from = a.back();
    for (std::size_t i = 1; i < a.size(); ++i)
      if (a[i] - a[i - 1] > widest)
        widest = a[i] - a[i - 1], widest_from = a[i - 1];
    if (widest > max_angle_gap_deg) {
      const bool radians = a.back() <= 2.0 * M_PI + 1e-9;
      throw InputError(printable(t.file) + ": radius " + cat(ring.radius_mm) + " mm: the " +
                       std::to_string(a.size()) + " angles span " + cat(a.front()) + " ... " +
                       cat(a.back()) + " deg, leaving a gap of " + cat(widest) + " deg after " +
                       cat(widest_from) + " deg; at most " + cat(max_angle_gap_deg) +
                       " deg between neighbouring angles is accepted (the profile must cover "
                       "the whole circle" +
                       (radians ? "; are the angles in radians? angle_deg is in degrees"
                                : "; is the file cut short?") +
                       ")");
    }
  }
  // Rings measured on different angle grids are legal, but a cut file looks like that too.
  for (std::size_t k = 1; k < out.measured_.size(); ++k)
    if (out.measured_[k].angle_deg != out.measured_.front().angle_deg)
      std::cerr << "warning: " << t.file << ": radius " << out.measured_[k].radius_mm << " mm has "
                << out.measured_[k].angle_deg.size() << " angles, radius "
                << out.measured_.front().radius_mm << " mm "
                << out.measured_.front().angle_deg.size()
                << " (or at other angles): check that the file is complete\n";
  std::sort(out.measured_.begin(), out.measured_.end(),
            [](const Ring& a, const Ring& b) { return a.radius_mm < b.radius_mm; });
  out.description_ = file.string() + " (" + std::to_string(out.measured_.size()) + " radii, " +
                     std::to_string(out.measured_.front().angle_deg.size()) + " angles)";
  return out;
}

FaceRunout FaceRunout::from_harmonics(std::vector<Harmonic> inner, std::vector<Harmonic> outer) {
  FaceRunout out;
  out.inner_h_ = std::move(inner);
  out.outer_h_ = std::move(outer);
  std::ostringstream d;
  d << "harmonics (inner:";
  for (const auto& h : out.inner_h_)
    d << " " << h.order << ":" << h.amplitude_um << ":" << h.phase_deg;
  d << "; outer:";
  for (const auto& h : out.outer_h_)
    d << " " << h.order << ":" << h.amplitude_um << ":" << h.phase_deg;
  d << ")";
  out.description_ = d.str();
  return out;
}

FaceRunout FaceRunout::from_dtv_harmonics(const std::vector<Harmonic>& dtv) {
  std::vector<Harmonic> half = dtv;
  for (auto& h : half)
    h.amplitude_um *= 0.5;
  auto out = from_harmonics(half, half);
  std::ostringstream d;
  d << "DTV0 harmonics";
  for (const auto& h : dtv)
    d << " " << h.order << ":" << h.amplitude_um << ":" << h.phase_deg;
  d << " (split evenly between the faces)";
  out.description_ = d.str();
  return out;
}

double FaceRunout::inner_um(double phi_deg, double r_mm) const {
  if (!measured_.empty())
    return across_radius(r_mm, [&](const Ring& g) { return g.value(g.inner_um, phi_deg); });
  double s = 0;
  for (const auto& h : inner_h_)
    s += h.value(phi_deg);
  return s;
}

double FaceRunout::outer_um(double phi_deg, double r_mm) const {
  if (!measured_.empty())
    return across_radius(r_mm, [&](const Ring& g) { return g.value(g.outer_um, phi_deg); });
  double s = 0;
  for (const auto& h : outer_h_)
    s += h.value(phi_deg);
  return s;
}

double FaceRunout::thickness_um(double phi_deg, double r_mm) const {
  return inner_um(phi_deg, r_mm) + outer_um(phi_deg, r_mm);
}

double FaceRunout::mean_thickness_um(double r_mm) const {
  if (measured_.empty())
    return 0.0; // harmonics of order >= 1 have zero mean
  return across_radius(r_mm,
                       [&](const Ring& g) { return g.mean(g.inner_um) + g.mean(g.outer_um); });
}

std::pair<double, double> FaceRunout::dtv_range_um(double r_mm) const {
  double lo = 0, hi = 0;
  for (int k = 0; k < 7200; ++k) {
    const double v = dtv_um(0.05 * k, r_mm);
    lo = k == 0 ? v : std::min(lo, v);
    hi = k == 0 ? v : std::max(hi, v);
  }
  return {lo, hi};
}

double FaceRunout::dtv_um(double phi_deg, double r_mm) const {
  return thickness_um(phi_deg, r_mm) - mean_thickness_um(r_mm);
}

FaceRunout::OrderContent FaceRunout::strongest_order_above(int above, int highest) const {
  OrderContent best;
  for (const Ring& g : measured_) {
    const std::size_t m = g.angle_deg.size();
    const int top = highest > 0 ? highest : static_cast<int>(2 * m);
    if (m < 2 || top <= above)
      continue;
    std::vector<double> phi(m);
    for (std::size_t k = 0; k < m; ++k)
      phi[k] = g.angle_deg[k] * deg;
    for (const bool inboard : {true, false}) {
      const std::vector<double>& v = inboard ? g.inner_um : g.outer_um;
      // Slope jump at each kink: s_{k-1} - s_k, periodically (the last interval closes the turn).
      std::vector<double> jump(m);
      const auto slope = [&](std::size_t k) { // on [phi_k, phi_{k+1}]
        const std::size_t j = (k + 1) % m;
        const double dphi = (j == 0 ? phi[0] + 2 * M_PI : phi[j]) - phi[k];
        return (v[j] - v[k]) / dphi;
      };
      for (std::size_t k = 0; k < m; ++k)
        jump[k] = slope((k + m - 1) % m) - slope(k);
      // e^{-i n phi_k}, advanced one order at a time.
      std::vector<double> re(m), im(m), c1(m), s1(m);
      for (std::size_t k = 0; k < m; ++k) {
        re[k] = std::cos((above + 1) * phi[k]), im[k] = -std::sin((above + 1) * phi[k]);
        c1[k] = std::cos(phi[k]), s1[k] = -std::sin(phi[k]);
      }
      for (int n = above + 1; n <= top; ++n) {
        double sr = 0, si = 0;
        for (std::size_t k = 0; k < m; ++k) {
          sr += jump[k] * re[k], si += jump[k] * im[k];
          const double r2 = re[k] * c1[k] - im[k] * s1[k];
          im[k] = re[k] * s1[k] + im[k] * c1[k], re[k] = r2;
        }
        const double a = 2.0 * std::hypot(sr, si) / (2 * M_PI * double(n) * n);
        if (a > best.amplitude_um)
          best = {n, a, g.radius_mm, inboard};
      }
    }
  }
  return best;
}

std::vector<double> FaceRunout::radii_mm() const {
  std::vector<double> r;
  for (const auto& g : measured_)
    r.push_back(g.radius_mm);
  return r;
}

} // namespace common
