#include "closeloop/effect_fit.h"

#include "common/errors.h"

#include <cmath>
#include <limits>

namespace closeloop {

EffectFitter::EffectFitter(const ForwardModel& model,
                           const ResidualFeatures& features,
                           Options options)
    : model_(model)
    , features_(features)
    , options_(options) {}

Eigen::VectorXd EffectFitter::weighted_residual(const ForwardModel::Effects& effects) const {
  return features_.weighted_residual(model_.simulate_run(effects));
}

double EffectFitter::bic(double rss, std::size_t n, int k) {
  const double nn = static_cast<double>(n);
  return nn * std::log(std::max(rss, 1e-300) / nn) + k * std::log(nn);
}

EffectFit EffectFitter::fit(const ForwardModel::Effects& current,
                            const std::shared_ptr<Effect>& candidate) const {
  EffectFit r;
  r.effect = candidate->name();
  const std::vector<EffectParameter> prior = candidate->parameters();
  const int k = static_cast<int>(prior.size());
  ForwardModel::Effects effects = current;
  effects.push_back(candidate);

  std::vector<double> lo(k), span(k), neutral(k);
  for (int j = 0; j < k; ++j) {
    lo[j] = prior[j].lower;
    span[j] = prior[j].upper - prior[j].lower;
    neutral[j] = prior[j].neutral;
  }
  auto to_theta = [&](const Eigen::VectorXd& x) {
    std::vector<double> th(k);
    for (int j = 0; j < k; ++j)
      th[j] = lo[j] + std::clamp(x(j), 0.0, 1.0) * span[j];
    return th;
  };
  auto eval = [&](const Eigen::VectorXd& x) {
    candidate->set_parameters(to_theta(x));
    ++r.n_evaluations;
    return weighted_residual(effects);
  };

  // The current model's residual: the candidate at its neutral value.
  Eigen::VectorXd x_neutral(k);
  for (int j = 0; j < k; ++j)
    x_neutral(j) = span[j] > 0 ? (neutral[j] - lo[j]) / span[j] : 0.0;
  const Eigen::VectorXd z0 = eval(x_neutral);
  const std::size_t n = z0.size();
  r.n_features = n;
  r.n_parameters = k;
  r.rss_before = z0.squaredNorm();

  // Cheap: no judder run per evaluation (post-simulation effects; thermal effects rerun only the
  // surrogate, on a cached judder pass).
  const bool cheap = !candidate->changes_judder_inputs();
  auto jacobian = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& z) {
    Eigen::MatrixXd J(n, k);
    for (int j = 0; j < k; ++j) {
      Eigen::VectorXd xp = x;
      // Effects that change the model's inputs go through the adaptive integrator, whose
      // result is only smooth in the parameters to about its tolerance: a larger step (1e-2 of
      // the range) keeps that noise out of the derivative.
      const double step = candidate->changes_judder_inputs() ? 1e-2 : 1e-3;
      const double h = (x(j) + step <= 1.0) ? step : -step;
      xp(j) += h;
      J.col(j) = (eval(xp) - z) / h;
    }
    return J;
  };

  std::vector<Eigen::VectorXd> starts = {x_neutral};
  // Multi-start: cheap effects, and expensive ones whose residual is multimodal in the
  // parameter (Effect::multimodal_residual: friction fade, whose slower deceleration drifts the
  // model's angle against the data's, so the order features wrap in phase).
  if ((cheap || candidate->multimodal_residual()) && options_.grid_points > 0 && k <= 3) {
    // (k >= 4: the transducer's gains and offsets, linear; a grid would only cost time.)
    // Interior grid (1/(g+1), ..., g/(g+1) of each range), all combinations.
    const int g = options_.grid_points;
    std::size_t total = 1;
    for (int j = 0; j < k; ++j)
      total *= g;
    for (std::size_t idx = 0; idx < total; ++idx) {
      Eigen::VectorXd x(k);
      std::size_t rem = idx;
      for (int j = 0; j < k; ++j) {
        x(j) = static_cast<double>(rem % g + 1) / (g + 1);
        rem /= g;
      }
      starts.push_back(x);
    }
  }
  if (!cheap && starts.size() > 1) {
    // Expensive and multimodal: screen the starts by their residual (one evaluation each) and
    // run the local fit from the best only; a full fit from every start would cost ~4x.
    std::size_t best = 0;
    double best_start_rss = z0.squaredNorm();
    for (std::size_t i = 1; i < starts.size(); ++i) {
      const double rss = eval(starts[i]).squaredNorm();
      if (rss < best_start_rss)
        best = i, best_start_rss = rss;
    }
    starts = {starts[best]};
  }
  const int max_it = cheap ? options_.max_iterations : options_.max_iterations_expensive;

  Eigen::VectorXd best_x = x_neutral;
  double best_rss = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd best_J;
  for (const auto& x_start : starts) {
    Eigen::VectorXd x = x_start;
    Eigen::VectorXd z = (x == x_neutral) ? z0 : eval(x);
    double rss = z.squaredNorm();
    Eigen::MatrixXd J = jacobian(x, z);
    double lambda = 1e-3;
    for (int it = 0; it < max_it; ++it) {
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      const Eigen::VectorXd g = J.transpose() * z;
      bool accepted = false;
      // Each try of an expensive effect is a judder stop: fewer retries of the damping.
      const int max_tries = cheap ? 6 : 3;
      for (int tries = 0; tries < max_tries && !accepted; ++tries) {
        Eigen::MatrixXd A = JtJ;
        for (int j = 0; j < k; ++j)
          A(j, j) += lambda * std::max(JtJ(j, j), 1e-12) + 1e-14;
        const Eigen::VectorXd dx = A.ldlt().solve(-g);
        Eigen::VectorXd x_new = (x + dx).cwiseMax(0.0).cwiseMin(1.0);
        if ((x_new - x).norm() < 1e-10)
          break;
        const Eigen::VectorXd z_new = eval(x_new);
        const double rss_new = z_new.squaredNorm();
        if (rss_new < rss) {
          const double gain = (rss - rss_new) / std::max(rss, 1e-300);
          x = x_new, z = z_new, rss = rss_new;
          lambda = std::max(lambda / 3.0, 1e-9);
          accepted = true;
          J = jacobian(x, z);
          if (gain < (cheap ? 1e-7 : 1e-4))
            it = max_it; // converged
        } else {
          lambda *= 4.0;
        }
      }
      if (!accepted)
        break;
    }
    if (rss < best_rss) {
      best_rss = rss;
      best_x = x;
      best_J = J;
    }
  }
  if (best_J.size() == 0)
    best_J = jacobian(best_x, eval(best_x));

  // Statistics at the optimum.
  candidate->set_parameters(to_theta(best_x));
  const Eigen::VectorXd z_best = weighted_residual(effects);
  r.rss_after = z_best.squaredNorm();
  r.parameters = candidate->parameters();
  const double s2 = r.rss_after / std::max<double>(1.0, static_cast<double>(n) - k);
  const Eigen::MatrixXd JtJ = best_J.transpose() * best_J;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(JtJ);
  const double emax = es.eigenvalues().cwiseAbs().maxCoeff();
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(k, k);
  std::vector<bool> unidentified(k, false);
  for (int i = 0; i < k; ++i) {
    const double e = es.eigenvalues()(i);
    if (e > 1e-10 * std::max(emax, 1e-300) && e > 0)
      cov += es.eigenvectors().col(i) * es.eigenvectors().col(i).transpose() / e;
    else
      for (int j = 0; j < k; ++j)
        if (std::abs(es.eigenvectors()(j, i)) > 1e-3)
          unidentified[j] = true;
  }
  r.sigma.resize(k);
  for (int j = 0; j < k; ++j) {
    r.sigma[j] = unidentified[j] ? std::numeric_limits<double>::infinity()
                                 : std::sqrt(std::max(0.0, cov(j, j) * s2)) * span[j];
    if (r.parameters[j].magnitude && std::abs(r.parameters[j].value - r.parameters[j].neutral) >
                                         options_.significance_sigmas * r.sigma[j])
      r.significant = true;
  }
  r.explained_fraction = r.rss_before > 0 ? 1.0 - r.rss_after / r.rss_before : 0.0;
  r.bic_before = bic(r.rss_before, n, 0);
  r.bic_after = bic(r.rss_after, n, k);
  r.delta_bic = r.bic_before - r.bic_after;
  // Where the reduction came from.
  const auto& labels = features_.labels();
  const auto& names = features_.channels();
  double total = 0;
  std::map<std::string, double> red;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = z0(i) * z0(i) - z_best(i) * z_best(i);
    red[names[labels[i].channel]] += d;
    total += d;
  }
  if (total > 0)
    for (auto& [c, v] : red)
      r.reduction_by_channel[c] = v / total;
  return r;
}

} // namespace closeloop
