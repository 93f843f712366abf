#include "pipeline/coupling_status.h"

#include "common/errors.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace pipeline {

double coupling_change(double previous, double current) {
  if (previous != 0)
    return (current - previous) / previous;
  return current == 0 ? 0.0 : std::numeric_limits<double>::infinity();
}

bool coupling_converged(const std::vector<double>& changes, double tolerance) {
  return !changes.empty() && std::abs(changes.back()) < tolerance;
}

namespace {
// A change in per cent, 4 significant digits (0.0088206 -> "0.8821 %").
std::string percent(double c) {
  if (!std::isfinite(c))
    return "inf";
  std::ostringstream os;
  os << std::setprecision(4) << 100 * c << " %";
  return os.str();
}
} // namespace

std::string
coupling_status(const std::vector<double>& changes, unsigned passes_requested, double tolerance) {
  if (passes_requested <= 1)
    return "one pass (one-way coupling)";
  const std::size_t m = changes.size();
  if (coupling_converged(changes, tolerance))
    return common::cat("converged after ", m + 1, " passes (change ", percent(changes.back()),
                       " < ", 100 * tolerance, " %)");
  std::ostringstream list;
  for (std::size_t i = 0; i < m; ++i)
    list << (i ? ", " : "") << percent(changes[i]);
  if (m >= 2 && changes[m - 1] > 0 && changes[m - 2] > 0 && changes[m - 1] >= changes[m - 2])
    return "growing: changes " + list.str() + " (the passes run away)";
  if (m >= 2 && changes[m - 1] * changes[m - 2] < 0)
    return "oscillating: changes " + list.str() +
           (std::abs(changes[m - 1]) < std::abs(changes[m - 2]) ? " (decaying)"
                                                                : " (not decaying)");
  return common::cat("not converged after ", m + 1, " passes: changes ", list.str());
}

} // namespace pipeline
