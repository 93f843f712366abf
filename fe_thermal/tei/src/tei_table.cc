#include "tei/tei_table.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>

namespace tei {

void StopConditions::check() const {
  common::require(std::isfinite(effective_radius) && effective_radius > 0.0,
                  common::cat("TEI: effective radius = ", effective_radius, " m, expected > 0"));
  common::require(std::isfinite(initial_speed) && initial_speed > 0.0,
                  common::cat("TEI: initial speed = ", initial_speed, " rad/s, expected > 0"));
  common::require(std::isfinite(duration) && duration > 0.0,
                  common::cat("TEI: stop duration = ", duration, " s, expected > 0"));
}

namespace {

// 16-point Gauss-Legendre nodes and weights on [-1, 1] (the positive half; symmetric).
const double gl_x[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                        0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                        0.9445750230732326, 0.9894009349916499};
const double gl_w[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                        0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                        0.0622535239386479, 0.0271524594117541};

ModeResult analyse(
    const DiscPadTei& tei, DiscMode mode, double m, const StopConditions& stop, double max_speed) {
  ModeResult r;
  const double v0 = stop.initial_speed * stop.effective_radius;
  r.unstable_roots_at_start = tei.unstable_root_count(mode, m, v0);
  r.onset_found = tei.critical_speed(mode, m, r.onset, 1e-2, max_speed);
  if (!r.onset_found)
    return r;
  r.critical_rpm = r.onset.speed / stop.effective_radius * 30.0 / M_PI;
  // Speeds: V0 first, then the quadrature nodes from the fastest down (one continuation).
  std::vector<double> speeds = {v0};
  std::vector<double> weights = {0.0};
  for (int k = 0; k < 8; ++k)
    for (const double sign : {1.0, -1.0}) {
      speeds.push_back(0.5 * v0 * (1.0 + sign * gl_x[k]));
      weights.push_back(0.5 * v0 * gl_w[k]);
    }
  std::vector<std::size_t> order(speeds.size() - 1);
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i + 1;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return speeds[a] > speeds[b]; });
  std::vector<double> sorted = {v0};
  for (const auto i : order)
    sorted.push_back(speeds[i]);
  const std::vector<Complex> b = tei.growth_rates(mode, m, r.onset, sorted);
  r.initial_growth = b[0];
  double integral = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k)
    integral += weights[order[k]] * b[k + 1].real();
  r.log_amplification = stop.duration / v0 * integral;
  return r;
}

} // namespace

std::vector<OrderResult> tei_table(const DiscPadTei& tei,
                                   const StopConditions& stop,
                                   int first_order,
                                   int last_order,
                                   double max_speed) {
  stop.check();
  common::require(first_order >= 1 && last_order >= first_order,
                  common::cat("TEI: orders ", first_order, " ... ", last_order,
                              ", expected 1 <= first <= last"));
  std::vector<OrderResult> out;
  for (int n = first_order; n <= last_order; ++n) {
    OrderResult o;
    o.order = n;
    o.wavenumber = n / stop.effective_radius;
    o.symmetric = analyse(tei, DiscMode::symmetric, o.wavenumber, stop, max_speed);
    o.antisymmetric = analyse(tei, DiscMode::antisymmetric, o.wavenumber, stop, max_speed);
    out.push_back(o);
  }
  return out;
}

nlohmann::json to_json(const ModeResult& r) {
  nlohmann::json j;
  j["onset_found"] = r.onset_found;
  j["unstable_roots_at_start"] = r.unstable_roots_at_start;
  if (r.onset_found) {
    j["critical_speed_ms"] = r.onset.speed;
    j["critical_rpm"] = r.critical_rpm;
    j["onset_frequency_radps"] = r.onset.frequency;
    j["growth_rate_at_start_1ps"] = r.initial_growth.real();
    j["frequency_at_start_radps"] = r.initial_growth.imag();
    j["log_amplification"] = r.log_amplification;
  }
  return j;
}

} // namespace tei
