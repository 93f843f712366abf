#include "closeloop/model_search.h"

#include "closeloop/rig_calibration.h"
#include "common/errors.h"
#include "judder/magic_formula_friction.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace closeloop {

using common::cat;

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string fmt(double x, int digits = 4) {
  if (!std::isfinite(x))
    return std::isnan(x) ? "-" : "inf";
  std::ostringstream os;
  os.precision(digits);
  os << x;
  return os.str();
}

std::string component_name(int type) {
  return type == 0 ? "trend" : cat("order ", type);
}
} // namespace

struct ModelSearch::Fit {
  LeastSquaresResult ls;
  FitStatistics stats;
  std::vector<FreeParameter> params; ///< the parameters fitted (held ones removed)
  std::vector<FreeParameter> held;   ///< unidentified, held at neutral
};

ModelSearch::ModelSearch(Campaign& campaign, Options options)
    : c_(campaign)
    , o_(options) {}

double ModelSearch::excess(const Eigen::VectorXd& z) {
  return z.size() ? std::sqrt(std::max(0.0, z.squaredNorm() / z.size() - 1.0)) : 0.0;
}

Eigen::VectorXd
ModelSearch::residual_at(const std::vector<FreeParameter>& p, const Eigen::VectorXd& x, Fold fold) {
  c_.set(p, x);
  try {
    return c_.weighted_residual(fold);
  } catch (const common::InputError&) {
    // A trial point where a corrected law leaves its valid range (e.g. y_s above D): reject the
    // step rather than the fit.
  } catch (const common::NumericalError&) {
  }
  return Eigen::VectorXd::Constant(static_cast<Eigen::Index>(c_.n_features(fold)), 1e6);
}

bool ModelSearch::evaluates_judder(const Effect& e) const {
  if (e.needs_judder_pass())
    return true;
  if (e.stage() != EffectStage::thermal_inputs)
    return false;
  // A thermal effect's temperature goes back into a judder pass while a temperature feedback
  // (friction fade) is active in the model.
  for (const auto& m : c_.effects())
    if (m.per_run.front()->stage() == EffectStage::temperature_feedback)
      for (const auto& inst : m.per_run)
        if (inst->is_active())
          return true;
  return false;
}

Eigen::VectorXd ModelSearch::steps_for(const std::vector<FreeParameter>& p) const {
  // Parameters that go through the adaptive judder integrator: a larger step (1e-2 of the box)
  // keeps the integrator's tolerance-level noise out of the derivative.
  Eigen::VectorXd s(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    s(i) = evaluates_judder(*c_.effects()[p[i].effect].per_run.front()) ? 1e-2 : 1e-3;
  return s;
}

ModelSearch::Fit ModelSearch::fit(const std::vector<FreeParameter>& p_in,
                                  Fold fold,
                                  int max_iterations,
                                  const Eigen::MatrixXd* Q,
                                  const std::vector<Eigen::VectorXd>& extra_starts) {
  Fit out;
  out.params = p_in;
  const std::vector<int> clusters = c_.clusters(fold);
  std::vector<Eigen::VectorXd> starts = {c_.get(p_in)};
  for (const auto& s : extra_starts)
    starts.push_back(s);
  bool expensive = false;
  for (const auto& p : p_in)
    expensive = expensive || evaluates_judder(*c_.effects()[p.effect].per_run.front());
  // Several starts: screen them by their residual (one evaluation each) and fit from the best
  // (an expensive fit) or the best three (a cheap one).
  if (starts.size() > 1) {
    std::vector<std::pair<double, std::size_t>> ranked;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      Eigen::VectorXd z = residual_at(p_in, starts[i], fold);
      if (Q)
        z = project_out(*Q, z);
      ranked.push_back({z.squaredNorm(), i});
    }
    std::sort(ranked.begin(), ranked.end());
    if (log_) {
      double first = 0;
      for (const auto& [rss, i] : ranked)
        if (i == 0)
          first = rss;
      log_(cat("  ", ranked.size(), " starts screened: weighted RSS ", fmt(ranked.front().first, 6),
               " at start ", ranked.front().second + 1, " (the present point's ", fmt(first, 6),
               ")"));
    }
    const std::size_t keep = std::min<std::size_t>(expensive ? 1 : 5, ranked.size());
    std::vector<Eigen::VectorXd> kept;
    for (std::size_t i = 0; i < keep; ++i)
      kept.push_back(starts[ranked[i].second]);
    starts = std::move(kept);
  }
  LeastSquaresOptions lo;
  lo.max_iterations = max_iterations;
  lo.max_tries = expensive ? 3 : 6;
  lo.min_gain = expensive ? 1e-4 : 1e-7;
  // Parameters the data cannot separate: with the columns of J normalised (the correlation
  // form of J^T J), an eigenvalue below 1/100 (a variance inflation above 100: some parameter is
  // 99.5 % correlated with a combination of the others) or a direction pinned down to worse
  // than a tenth of the search box means that combination is not identified; the parameter
  // that carries most of it is held (an effect's at its neutral value, a calibration's where it
  // is) and the rest refitted. E.g. a pressure transducer's gain and offset at a single line
  // pressure: only gain x P0 + offset is seen.
  for (int round = 0;; ++round) {
    const auto f = [&](const Eigen::VectorXd& x) { return residual_at(out.params, x, fold); };
    const Eigen::VectorXd steps = steps_for(out.params);
    bool have = false;
    for (const auto& x0 : starts) {
      LeastSquaresResult r = minimize_in_box(f, x0, steps, lo, nullptr, Q);
      if (!have || r.rss < out.ls.rss) {
        out.ls = std::move(r);
        have = true;
      }
    }
    c_.set(out.params, out.ls.x);
    out.stats = fit_statistics(out.ls.J, out.ls.z, clusters);
    std::size_t hold = out.params.size();
    if (out.params.size() > 1) {
      const Eigen::MatrixXd JtJ = out.ls.J.transpose() * out.ls.J;
      const Eigen::Index k = JtJ.rows();
      Eigen::VectorXd d(k);
      for (Eigen::Index j = 0; j < k; ++j)
        d(j) = JtJ(j, j) > 0 ? 1.0 / std::sqrt(JtJ(j, j)) : 0.0;
      const Eigen::MatrixXd R = d.asDiagonal() * JtJ * d.asDiagonal();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> er(R);
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(JtJ);
      const double n = static_cast<double>(out.ls.z.size());
      const double s2 = std::max(1.0, out.ls.rss / std::max(1.0, n - out.params.size()));
      const double lambda0 = std::max(es.eigenvalues()(0), 0.0);
      Eigen::Index j = -1;
      if (er.eigenvalues()(0) < 1e-2 || (d.array() == 0).any())
        er.eigenvectors().col(0).cwiseAbs().maxCoeff(&j);
      else if (lambda0 <= 0 || std::sqrt(s2 / lambda0) > 0.1)
        es.eigenvectors().col(0).cwiseAbs().maxCoeff(&j);
      if (j >= 0)
        hold = static_cast<std::size_t>(j);
    }
    if (hold == out.params.size() || round >= 4)
      break;
    // Hold it and refit the others from where they are.
    FreeParameter h = out.params[hold];
    if (!c_.effects()[h.effect].calibration) {
      const double neutral = c_.parameter(h).neutral;
      c_.set({h}, Eigen::VectorXd::Constant(1, h.to_box(neutral)));
    }
    out.held.push_back(h);
    out.params.erase(out.params.begin() + static_cast<std::ptrdiff_t>(hold));
    starts = {c_.get(out.params)};
    if (out.params.empty()) {
      out.ls = LeastSquaresResult{};
      out.ls.z = residual_at(out.params, Eigen::VectorXd(0), fold);
      if (Q)
        out.ls.z = project_out(*Q, out.ls.z);
      out.ls.rss = out.ls.z.squaredNorm();
      out.stats = fit_statistics(Eigen::MatrixXd(out.ls.z.size(), 0), out.ls.z, clusters);
      break;
    }
  }
  return out;
}

namespace {
// Upper quantile of chi^2 with k degrees of freedom at the two-sided tail of `sigmas` standard
// deviations of a normal variable (Wilson-Hilferty; exact for k = 1: sigmas^2).
double chi2_quantile(int k, double sigmas) {
  if (k <= 1)
    return sigmas * sigmas;
  // z of the one-sided upper tail with the same probability as |N| > sigmas.
  const double p = std::erfc(sigmas / std::sqrt(2.0)); // two-sided tail
  // Inverse of the upper tail of N(0,1) at p (bisection on erfc).
  double lo = 0, hi = 20;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
  }
  const double z = 0.5 * (lo + hi);
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3);
}
} // namespace

bool ModelSearch::wald_significant(const Fit& f, const std::vector<FreeParameter>& all) const {
  std::vector<Eigen::Index> idx;
  for (std::size_t i = 0; i < f.params.size(); ++i)
    if (c_.parameter(f.params[i]).magnitude && !f.stats.unidentified[i])
      idx.push_back(static_cast<Eigen::Index>(i));
  (void)all;
  if (idx.empty())
    return false;
  const Eigen::Index m = static_cast<Eigen::Index>(idx.size());
  Eigen::MatrixXd C(m, m);
  Eigen::VectorXd d(m);
  for (Eigen::Index a = 0; a < m; ++a) {
    const FreeParameter& p = f.params[static_cast<std::size_t>(idx[a])];
    const EffectParameter ep = c_.parameter(p);
    d(a) = p.to_box(ep.value) - p.to_box(ep.neutral); // box units, like the covariance
    for (Eigen::Index b = 0; b < m; ++b)
      C(a, b) = f.stats.covariance(idx[a], idx[b]);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
  double w = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double e = es.eigenvalues()(i);
    const double proj = es.eigenvectors().col(i).dot(d);
    if (e > 0)
      w += proj * proj / e;
    else if (std::abs(proj) > 0)
      return false; // a direction without information carries the departure: not tested
  }
  return w > chi2_quantile(static_cast<int>(m), o_.significance);
}

std::vector<ParameterEstimate> ModelSearch::estimates(const std::vector<FreeParameter>& p,
                                                      const Fit& f) const {
  std::vector<ParameterEstimate> out;
  for (const auto& q : p) {
    const EffectParameter ep = c_.parameter(q);
    ParameterEstimate e;
    e.effect = c_.effects()[q.effect].name;
    e.parameter = ep.name;
    e.unit = ep.unit;
    e.run = q.run >= 0 ? c_.run(static_cast<std::size_t>(q.run)).name : "";
    e.value = ep.value;
    e.neutral = ep.neutral;
    e.lower = ep.lower;
    e.upper = ep.upper;
    e.plausible_lower = ep.plausible_lo();
    e.plausible_upper = ep.plausible_hi();
    e.prior_source = ep.prior_source;
    e.magnitude = ep.magnitude;
    const double span = q.slope(q.to_box(ep.value));
    bool found = false;
    for (std::size_t i = 0; i < f.params.size(); ++i)
      if (f.params[i].label == q.label) {
        found = true;
        e.sigma = f.stats.sigma(i) * span;
        e.sigma_classical = f.stats.sigma_classical(i) * span;
        e.sigma_robust = f.stats.sigma_robust(i) * span;
        e.unidentified = f.stats.unidentified[i];
      }
    if (!found) {
      e.sigma = e.sigma_classical = e.sigma_robust = std::numeric_limits<double>::infinity();
      e.unidentified = true;
      for (const auto& h : f.held)
        if (h.label == q.label)
          e.note = c_.effects()[q.effect].calibration
                       ? "not identified on these runs: held where the pre-fit put it"
                       : "not separable from the effect's other parameters on these runs: held "
                         "at its neutral value";
    }
    out.push_back(e);
  }
  return out;
}

std::vector<Eigen::VectorXd> ModelSearch::prefit_friction(std::size_t effect,
                                                          bool with_model_scale) {
  // Direct estimate of the friction curve from the measured torque (no judder run): at every
  // sample M(t) = mu(omega(t)) 2 P0 s R_e + sum_n [a_n(t) cos(n a(t)) + b_n(t) sin(n a(t))],
  // the orders' envelopes a_n, b_n (n = 1..3) linear splines in time with a knot every two
  // revolutions (at least 3), fitted with the curve and projected out (variable projection):
  // the torque's orders (the BTV) do not bias the curve however few revolutions the stop has.
  // The dynamic normal forces average out of the order-free part.
  struct Run {
    std::vector<double> omega, torque;
    std::vector<double> scale; // what the model multiplies the curve's mu by (fade), or 1
    Eigen::MatrixXd Q;         // orthonormal basis of the order columns
    double sigma = 2;
  };
  std::vector<Run> data(c_.n_runs());
  std::size_t n_total = 0;
  for (std::size_t r = 0; r < c_.n_runs(); ++r) {
    const MeasuredRun& run = *c_.run(r).run;
    const common::DiscKinematics* kin = c_.run(r).model->kinematics();
    const auto& t = run.channels().time_s();
    const auto& a = run.disc_angle_deg();
    const auto& m = run.channels().values("torque_Nm");
    const auto& noise = c_.run(r).features->noise_std();
    data[r].sigma = noise.count("torque_Nm") ? noise.at("torque_Nm") : 2.0;
    const double t_stop = kin ? kin->stop_time_s() : t.back();
    std::vector<std::size_t> rows;
    // At most ~4000 samples per run (every k-th).
    std::size_t n_valid = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      n_valid += std::isfinite(m[k]) && t[k] < t_stop - 0.05;
    const std::size_t stride = std::max<std::size_t>(1, n_valid / 4000);
    for (std::size_t k = 0, j = 0; k < t.size(); ++k)
      if (std::isfinite(m[k]) && t[k] < t_stop - 0.05) {
        const double w = kin ? kin->omega_radps(t[k]) : 0.0;
        if (w * 30.0 / M_PI >= 20.0 && (j++ % stride) == 0)
          rows.push_back(k);
      }
    if (rows.size() < 20)
      continue;
    const double revs = (a[rows.back()] - a[rows.front()]) / 360.0;
    const int n_knots = std::max(3, static_cast<int>(std::ceil(revs / 2.0)) + 1);
    const double t0 = t[rows.front()], t1 = t[rows.back()];
    Eigen::MatrixXd B(rows.size(), 6 * n_knots);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double u = (t[rows[i]] - t0) / std::max(t1 - t0, 1e-12) * (n_knots - 1);
      const int j = std::min(static_cast<int>(std::floor(u)), n_knots - 2);
      const double w1 = u - j, w0 = 1 - w1;
      const double phi = a[rows[i]] * M_PI / 180.0;
      B.row(static_cast<Eigen::Index>(i)).setZero();
      for (int n = 1; n <= 3; ++n) {
        const double cs = std::cos(n * phi), sn = std::sin(n * phi);
        B(static_cast<Eigen::Index>(i), 6 * j + 2 * (n - 1)) = w0 * cs;
        B(static_cast<Eigen::Index>(i), 6 * j + 2 * (n - 1) + 1) = w0 * sn;
        B(static_cast<Eigen::Index>(i), 6 * (j + 1) + 2 * (n - 1)) = w1 * cs;
        B(static_cast<Eigen::Index>(i), 6 * (j + 1) + 2 * (n - 1) + 1) = w1 * sn;
      }
      data[r].omega.push_back(kin->omega_radps(t[rows[i]]));
      data[r].torque.push_back(m[rows[i]]);
    }
    data[r].Q = orthonormal_basis(B);
    n_total += rows.size();
    data[r].scale.assign(rows.size(), 1.0);
    if (with_model_scale) {
      // The current model's mu over the stop against its curve's: the factor the other
      // effects (a fade's temperature history) put on the curve, held while the curve is
      // refitted.
      ForwardModel::Details det;
      (void)c_.run(r).model->simulate_run(c_.effects_of_run(r), &det);
      judder::JudderRunParameters q = c_.run(r).model->judder_parameters();
      static_cast<const JudderInputEffect&>(*c_.effects()[effect].per_run[r])
          .modify_model_inputs(q);
      const judder::MagicFormulaFriction law(q.friction_options());
      const auto& ser = det.model->series;
      std::vector<double> factor(ser.size(), 1.0);
      for (std::size_t i = 0; i < ser.size(); ++i) {
        const double curve = law.evaluate(law.velocity_variable(ser.speed_rpm[i] * M_PI / 30.0),
                                          q.stop.line_pressure_bar)
                                 .mu;
        factor[i] = curve > 1e-6 ? ser.mu[i] / curve : 1.0;
      }
      for (std::size_t i = 0; i < rows.size(); ++i)
        data[r].scale[i] = interpolate_linear(ser.time_s, factor, t[rows[i]]);
    }
  }
  if (n_total < 20)
    return {};
  const std::vector<FreeParameter> p = c_.free_parameters({effect});
  const auto f = [&](const Eigen::VectorXd& x) {
    c_.set(p, x);
    Eigen::VectorXd z(n_total);
    try {
      std::size_t off = 0;
      for (std::size_t r = 0; r < c_.n_runs(); ++r) {
        if (data[r].omega.empty())
          continue;
        judder::JudderRunParameters q = c_.run(r).model->judder_parameters();
        static_cast<const JudderInputEffect&>(*c_.effects()[effect].per_run[r])
            .modify_model_inputs(q);
        const judder::MagicFormulaFriction law(q.friction_options());
        const double force =
            2.0 * q.stop.line_pressure_Pa() * q.brake.piston_area_m2 * q.brake.effective_radius_m();
        Eigen::VectorXd zr(data[r].omega.size());
        for (std::size_t i = 0; i < data[r].omega.size(); ++i) {
          const double mu =
              law.evaluate(law.velocity_variable(data[r].omega[i]), q.stop.line_pressure_bar).mu;
          zr(static_cast<Eigen::Index>(i)) =
              (data[r].torque[i] - data[r].scale[i] * mu * force) / data[r].sigma;
        }
        z.segment(static_cast<Eigen::Index>(off), zr.size()) = project_out(data[r].Q, zr);
        off += data[r].omega.size();
      }
    } catch (const common::InputError&) {
      z.setConstant(1e6);
    }
    return z;
  };
  // Several starts along the velocity scale (the reading of x is unknown: m/s at R_e and rad/s
  // differ by a factor 10), each with the level that matches the mean torque; the best wins.
  LeastSquaresOptions lo;
  lo.max_iterations = 40;
  LeastSquaresResult best;
  bool have = false;
  std::vector<std::pair<double, Eigen::VectorXd>> optima;
  const Eigen::VectorXd x_neutral = c_.get(p);
  std::vector<double> kappas = {-1.2, -0.8, -0.4, 0.0, 0.4, 0.8, 1.2};
  if (with_model_scale)
    kappas.push_back(std::numeric_limits<double>::quiet_NaN()); // also from where it is
  for (const double kappa : kappas) {
    Eigen::VectorXd x0 = x_neutral;
    if (std::isfinite(kappa))
      x0(2) = p[2].to_box(kappa);
    LeastSquaresResult r = minimize_in_box(f, x0, Eigen::VectorXd::Constant(p.size(), 1e-4), lo);
    optima.emplace_back(r.rss, r.x);
    if (!have || r.rss < best.rss) {
      best = std::move(r);
      have = true;
    }
  }
  c_.set(p, best.x);
  // The alternatives: where the curve was, and the other optima that fit the torque nearly as
  // well; each distinct (a box distance above 1e-3 from every one kept).
  std::vector<Eigen::VectorXd> alternatives;
  const auto distinct = [&](const Eigen::VectorXd& x) {
    if ((x - best.x).cwiseAbs().maxCoeff() <= 1e-3)
      return false;
    for (const auto& y : alternatives)
      if ((x - y).cwiseAbs().maxCoeff() <= 1e-3)
        return false;
    return true;
  };
  if (distinct(x_neutral))
    alternatives.push_back(x_neutral);
  std::sort(optima.begin(), optima.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [rss, x] : optima)
    if (rss <= 1.1 * best.rss && distinct(x))
      alternatives.push_back(x);
  if (log_)
    log_(cat("friction curve pre-fit on ", n_total,
             " torque samples (orders projected out): "
             "weighted RMS ",
             fmt(std::sqrt(best.rss / n_total), 3), "; ", alternatives.size(),
             " other curve(s) to try with the judder model"));
  return alternatives;
}

std::vector<Eigen::VectorXd>
ModelSearch::starts_with_curves(const std::vector<FreeParameter>& P,
                                std::size_t friction_effect,
                                const std::vector<Eigen::VectorXd>& curves) {
  const std::vector<FreeParameter> fp = c_.free_parameters({friction_effect});
  const Eigen::VectorXd x = c_.get(P);
  std::vector<Eigen::VectorXd> out;
  for (const auto& curve : curves) {
    Eigen::VectorXd y = x;
    for (std::size_t i = 0; i < P.size(); ++i)
      for (std::size_t j = 0; j < fp.size(); ++j)
        if (P[i].label == fp[j].label)
          y(static_cast<Eigen::Index>(i)) = curve(static_cast<Eigen::Index>(j));
    out.push_back(std::move(y));
  }
  return out;
}

CandidateAssessment ModelSearch::assess(const std::shared_ptr<Effect>& candidate,
                                        const std::vector<std::size_t>& /*profiled*/,
                                        const Eigen::MatrixXd& J_P,
                                        const std::vector<FreeParameter>& profiled_params) {
  CandidateAssessment a;
  a.effect = candidate->name();
  const std::size_t before_runs = c_.n_judder_runs();
  // The profiled directions: the sensitivities of the calibration and the added effects, except
  // those of parameters that sit at a bound of their box (they cannot move further, so they
  // cannot take a candidate's signature).
  Eigen::MatrixXd Q;
  {
    const Eigen::VectorXd x = c_.get(profiled_params);
    std::vector<Eigen::Index> cols;
    for (std::size_t j = 0; j < profiled_params.size() && static_cast<Eigen::Index>(j) < J_P.cols();
         ++j)
      if (x(static_cast<Eigen::Index>(j)) > 1e-3 && x(static_cast<Eigen::Index>(j)) < 1 - 1e-3)
        cols.push_back(static_cast<Eigen::Index>(j));
    Eigen::MatrixXd J(J_P.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t c = 0; c < cols.size(); ++c)
      J.col(static_cast<Eigen::Index>(c)) = J_P.col(cols[c]);
    Q = orthonormal_basis(J);
  }
  const std::size_t idx = c_.add(candidate, false);
  c_.set_neutral(idx);
  const std::vector<FreeParameter> fp = c_.free_parameters({idx});
  const Eigen::VectorXd z_cur = project_out(Q, c_.weighted_residual(Fold::fit));
  a.n_features = static_cast<std::size_t>(z_cur.size());
  a.rss_before = z_cur.squaredNorm();
  // Cheap: no judder run per evaluation. A thermal candidate is not cheap while a temperature
  // feedback (fade) is in the model: its temperature then goes back into a judder pass.
  const bool cheap = !evaluates_judder(*candidate);
  std::vector<Eigen::VectorXd> grid;
  const std::size_t k = fp.size();
  if ((cheap || candidate->multimodal_residual()) && o_.grid_points > 0 && k <= 3) {
    const int g = o_.grid_points;
    std::size_t total = 1;
    for (std::size_t j = 0; j < k; ++j)
      total *= static_cast<std::size_t>(g);
    for (std::size_t i = 0; i < total; ++i) {
      Eigen::VectorXd x(k);
      std::size_t rem = i;
      for (std::size_t j = 0; j < k; ++j) {
        x(static_cast<Eigen::Index>(j)) = static_cast<double>(rem % g + 1) / (g + 1);
        rem /= g;
      }
      grid.push_back(x);
    }
  }
  const Fit f =
      fit(fp, Fold::fit, cheap ? o_.max_iterations_cheap : o_.max_iterations_expensive, &Q, grid);
  a.parameters = estimates(fp, f);
  a.rss_after = f.ls.rss;
  a.explained_fraction = a.rss_before > 0 ? 1.0 - a.rss_after / a.rss_before : 0.0;
  a.delta_bic = bic(a.rss_before, a.n_features, 0) -
                bic(a.rss_after, a.n_features, static_cast<int>(f.params.size()));
  // Its own signature: the part of its sensitivity that the profiled parameters cannot mimic.
  if (f.params.empty() || f.ls.J_raw.size() == 0) {
    a.own_signature = 0;
  } else {
    double raw = 0, own = 0;
    for (std::size_t j = 0; j < f.params.size(); ++j)
      if (c_.parameter(f.params[j]).magnitude) {
        raw += f.ls.J_raw.col(static_cast<Eigen::Index>(j)).squaredNorm();
        own += f.ls.J.col(static_cast<Eigen::Index>(j)).squaredNorm();
      }
    a.own_signature = raw > 0 ? std::sqrt(own / raw) : 0.0;
    // The profiled parameter its signature resembles most: least squares of its largest
    // magnitude column on the profiled sensitivities, the largest contribution.
    if (J_P.cols() > 0 && raw > 0) {
      Eigen::Index best_col = 0;
      double best_norm = -1;
      for (std::size_t j = 0; j < f.params.size(); ++j)
        if (c_.parameter(f.params[j]).magnitude &&
            f.ls.J_raw.col(static_cast<Eigen::Index>(j)).norm() > best_norm)
          best_norm = f.ls.J_raw.col(static_cast<Eigen::Index>(j)).norm(),
          best_col = static_cast<Eigen::Index>(j);
      const Eigen::VectorXd beta =
          J_P.colPivHouseholderQr().solve(Eigen::VectorXd(f.ls.J_raw.col(best_col)));
      Eigen::Index pmax = 0;
      double cmax = -1;
      for (Eigen::Index q = 0; q < J_P.cols(); ++q) {
        const double contribution = std::abs(beta(q)) * J_P.col(q).norm();
        if (contribution > cmax)
          cmax = contribution, pmax = q;
      }
      if (static_cast<std::size_t>(pmax) < profiled_params.size())
        a.confounded_with = profiled_params[static_cast<std::size_t>(pmax)].label;
    }
  }
  a.identifiable = a.own_signature >= o_.min_own_signature;
  // Significance: the Wald statistic of the magnitudes against neutral with the (robust)
  // covariance, W = d^T C^-1 d, beyond the chi^2 quantile of the same tail probability as
  // `significance` sigmas of one parameter (correlated magnitudes, e.g. a gain and an offset,
  // are tested together, not each on its inflated marginal sigma).
  a.significant = wald_significant(f, fp);
  for (const auto& e : a.parameters) {
    if (e.unidentified)
      continue;
    const double span = e.upper - e.lower;
    const bool at_lower = e.value <= e.lower + 1e-3 * span && e.lower != e.neutral;
    const bool at_upper = e.value >= e.upper - 1e-3 * span && e.upper != e.neutral;
    const double tol = 1e-9 * span;
    if (e.value < e.plausible_lower - tol || e.value > e.plausible_upper + tol) {
      a.plausible = false;
      a.implausible_reason =
          cat(e.parameter, " = ", fmt(e.value), " ", e.unit, " outside its physical range [",
              fmt(e.plausible_lower), ", ", fmt(e.plausible_upper), "] (", e.prior_source, ")");
    } else if (at_lower || at_upper) {
      a.plausible = false;
      a.implausible_reason =
          cat(e.parameter, " = ", fmt(e.value), " ", e.unit,
              " ends at the bound of its search range [", fmt(e.lower), ", ", fmt(e.upper), "]");
    }
  }
  // Where its reduction lies.
  {
    const auto kinds = c_.feature_kinds(Fold::fit);
    std::map<std::pair<std::string, int>, double> red;
    double total = 0;
    for (Eigen::Index i = 0; i < z_cur.size() && i < f.ls.z.size(); ++i) {
      const double d = z_cur(i) * z_cur(i) - f.ls.z(i) * f.ls.z(i);
      red[{kinds[static_cast<std::size_t>(i)].channel, kinds[static_cast<std::size_t>(i)].type}] +=
          d;
      a.reduction_by_channel[kinds[static_cast<std::size_t>(i)].channel] += d;
      total += d;
    }
    if (total > 0) {
      for (auto& [ch, v] : a.reduction_by_channel)
        v /= total;
      const auto best = std::max_element(red.begin(), red.end(),
                                         [](auto& x, auto& y) { return x.second < y.second; });
      a.dominant_component = cat(best->first.first, ", ", component_name(best->first.second));
    } else {
      a.reduction_by_channel.clear();
    }
  }
  // An instrument effect must have an instrument's signature: a gain scales the trend and the
  // orders of its channel alike. Fitted separately on the trend features and on the order
  // features, the gains must agree.
  if (candidate->stage() == EffectStage::measurement && a.significant) {
    a.signature_tested = true;
    const auto kinds = c_.feature_kinds(Fold::fit);
    auto masked_fit = [&](bool trend) {
      std::vector<Eigen::Index> rows;
      for (std::size_t i = 0; i < kinds.size(); ++i)
        if ((kinds[i].type == 0) == trend)
          rows.push_back(static_cast<Eigen::Index>(i));
      const auto fm = [&](const Eigen::VectorXd& x) {
        const Eigen::VectorXd z = project_out(Q, residual_at(fp, x, Fold::fit));
        Eigen::VectorXd out(rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i)
          out(static_cast<Eigen::Index>(i)) = z(rows[i]);
        return out;
      };
      Eigen::VectorXd x0(fp.size());
      for (std::size_t j = 0; j < fp.size(); ++j) {
        const double n = c_.parameter(fp[j]).neutral;
        x0(static_cast<Eigen::Index>(j)) = fp[j].to_box(n);
      }
      LeastSquaresOptions lo;
      lo.max_iterations = o_.max_iterations_cheap;
      const LeastSquaresResult r = minimize_in_box(fm, x0, steps_for(fp), lo);
      return std::make_pair(r, fit_statistics(r.J, r.z, {}));
    };
    const auto [rt, st] = masked_fit(true);
    const auto [ro, so] = masked_fit(false);
    for (std::size_t j = 0; j < fp.size(); ++j) {
      const EffectParameter ep = c_.parameter(fp[j]);
      if (ep.name.find("gain") == std::string::npos)
        continue;
      const double gt = fp[j].from_box(rt.x(static_cast<Eigen::Index>(j)));
      const double go = fp[j].from_box(ro.x(static_cast<Eigen::Index>(j)));
      const double s_t =
          st.sigma(static_cast<Eigen::Index>(j)) * fp[j].slope(rt.x(static_cast<Eigen::Index>(j)));
      const double s_o =
          so.sigma(static_cast<Eigen::Index>(j)) * fp[j].slope(ro.x(static_cast<Eigen::Index>(j)));
      // Seen in one kind of feature only (the other's gain not pinned down to 2 %: e.g. the
      // torque orders, which the calibrated friction level and stiffness also scale): nothing
      // to compare.
      if (!std::isfinite(s_t) || !std::isfinite(s_o) || st.unidentified[j] || so.unidentified[j] ||
          s_t > 0.02 || s_o > 0.02)
        continue;
      const bool t_moves = std::abs(gt - ep.neutral) > o_.significance * s_t;
      const bool o_moves = std::abs(go - ep.neutral) > o_.significance * s_o;
      if ((t_moves || o_moves) &&
          std::abs(gt - go) > o_.significance * std::hypot(s_t, s_o) + 0.005) {
        a.signature_ok = false;
        a.signature_note = cat(ep.name, " from the trend ", fmt(gt, 5), " +- ", fmt(s_t, 2),
                               ", from the orders ", fmt(go, 5), " +- ", fmt(s_o, 2),
                               ": not one gain (a model-form difference, not a transducer error)");
      }
    }
    c_.set_neutral(idx);
  }
  a.n_evaluations = f.ls.n_evaluations;
  c_.remove(idx);
  (void)before_runs;
  return a;
}

std::vector<FoldErrors> ModelSearch::errors() const {
  std::vector<FoldErrors> out;
  for (std::size_t r = 0; r < c_.n_runs(); ++r) {
    const ChannelTable sim = c_.simulate(r);
    const ResidualFeatures& f = *c_.run(r).features;
    out.push_back({compute_errors(f, sim, Fold::all), compute_errors(f, sim, Fold::fit),
                   compute_errors(f, sim, Fold::held_out)});
  }
  return out;
}

SearchResult ModelSearch::run(const std::vector<std::shared_ptr<Effect>>& candidates,
                              const std::function<void(const std::string&)>& log) {
  log_ = log;
  auto say = [&](const std::string& s) {
    if (log_)
      log_(s);
  };
  SearchResult out;

  // ---- 0. the default baseline -------------------------------------------------------------
  {
    const Eigen::VectorXd z = c_.weighted_residual(Fold::all);
    out.excess_default = excess(z);
    out.signature_default = residual_signature(c_, z);
    out.errors_default = errors();
  }
  say(cat("default baseline: feature excess ", fmt(out.excess_default), " (",
          c_.n_features(Fold::all), " features, ", c_.n_runs(), " run(s))"));

  // ---- 1. calibration ------------------------------------------------------------------------
  auto t_phase = Clock::now();
  std::size_t runs0 = c_.n_judder_runs();
  std::vector<std::size_t> cal;
  long cal_friction = -1;
  std::vector<Eigen::VectorXd> curves; // the pre-fit's other friction curves
  if (o_.calibrate_friction) {
    cal.push_back(c_.add(std::make_shared<FrictionCurveCalibration>(), true));
    cal_friction = static_cast<long>(cal.back());
    curves = prefit_friction(cal.back(), false);
    // A campaign at several line pressures: the rig's level at each further pressure.
    const double p_ref = c_.run(0).run->conditions().line_pressure_bar;
    std::vector<double> others;
    for (std::size_t r = 1; r < c_.n_runs(); ++r) {
      const double p = c_.run(r).run->conditions().line_pressure_bar;
      bool known = std::abs(p - p_ref) <= 0.5;
      for (const double q : others)
        known = known || std::abs(p - q) <= 0.5;
      if (!known)
        others.push_back(p);
    }
    if (!others.empty())
      cal.push_back(
          c_.add(std::make_shared<FrictionPressureLevelCalibration>(p_ref, others), true));
  }
  if (o_.calibrate_stiffness)
    cal.push_back(c_.add(std::make_shared<CaliperStiffnessCalibration>(), true));
  if (o_.calibrate_angle)
    cal.push_back(c_.add(std::make_shared<AngleOffsetCalibration>(), true));
  if (o_.calibrate_inertia) {
    std::vector<bool> undeclared(c_.n_runs());
    bool any = false;
    for (std::size_t r = 0; r < c_.n_runs(); ++r)
      any = any || (undeclared[r] = !c_.run(r).inertia_declared);
    if (any)
      cal.push_back(c_.add(std::make_shared<InertiaCalibration>(c_.run(0).model->inertia_kgm2()),
                           true, undeclared));
  }
  std::vector<FreeParameter> P = c_.free_parameters(cal);
  Fit current;
  if (!P.empty()) {
    say(cat("calibrating ", P.size(), " rig parameters on the fit windows"));
    // From the pre-fit's curve or, if the judder model's residual is lower there, from one of
    // the other curves it could not tell apart, or from the default curve (so the calibration
    // never ends above the residual it started from).
    const std::vector<Eigen::VectorXd> starts =
        cal_friction >= 0 ? starts_with_curves(P, static_cast<std::size_t>(cal_friction), curves)
                          : std::vector<Eigen::VectorXd>{};
    current = fit(P, Fold::fit, 8, nullptr, starts);
    c_.estimate_noise();
    // The weights changed: the residual and the sensitivities at the calibrated point again.
    current = fit(current.params, Fold::fit, 2);
    P = current.params;
  } else {
    c_.estimate_noise();
  }
  {
    const Eigen::VectorXd z = c_.weighted_residual(Fold::all);
    out.excess_calibrated = excess(z);
    out.signature_calibrated = residual_signature(c_, z);
    out.excess_calibrated_held_out = excess(c_.weighted_residual(Fold::held_out));
    out.errors_calibrated = errors();
  }
  say(cat("calibrated baseline: feature excess ", fmt(out.excess_calibrated), " (held-out ",
          fmt(out.excess_calibrated_held_out), ")"));
  out.judder_runs_calibration = c_.n_judder_runs() - runs0;
  out.wall_calibration_s = seconds_since(t_phase);

  // ---- 2.-4. search ---------------------------------------------------------------------------
  std::vector<std::shared_ptr<Effect>> remaining = candidates;
  std::vector<std::size_t> added_idx;
  Eigen::MatrixXd J_P = current.ls.J_raw.size() ? current.ls.J_raw : current.ls.J;
  while (!remaining.empty() && static_cast<int>(added_idx.size()) < o_.max_effects) {
    // A residual at the noise level has nothing left to explain: after an addition the search
    // stops there; on the calibrated baseline the candidates are still screened (the report
    // shows their evidence) but none is added. (A discrepant rig's last few tenths of a noise
    // unit are model-form structure that any flexible candidate can fit: a 0.3 um T-M growth
    // passed every other gate after radiation had taken the residual to 0.33.)
    const double excess_now = excess(c_.weighted_residual(Fold::fit));
    const bool at_noise = excess_now <= o_.noise_excess;
    if (at_noise && !added_idx.empty()) {
      say(cat("the residual is at the noise level (feature excess ", fmt(excess_now, 3),
              " on the fit windows): search ends"));
      break;
    }
    t_phase = Clock::now();
    runs0 = c_.n_judder_runs();
    SearchStep step;
    std::vector<std::size_t> profiled = cal;
    profiled.insert(profiled.end(), added_idx.begin(), added_idx.end());
    for (const auto& cand : remaining) {
      say(cat("screening ", cand->name(), " (", added_idx.size(), " effect(s) in the model)"));
      CandidateAssessment a = assess(cand, profiled, J_P, P);
      say(cat("  ", a.effect, ": delta BIC ", fmt(a.delta_bic), ", own signature ",
              fmt(a.own_signature, 2),
              a.confounded_with.empty() ? "" : " (vs " + a.confounded_with + ")", ", ",
              a.n_evaluations, " evaluations"));
      step.candidates.push_back(std::move(a));
    }
    std::sort(step.candidates.begin(), step.candidates.end(),
              [](const auto& x, const auto& y) { return x.delta_bic > y.delta_bic; });
    out.judder_runs_screening += c_.n_judder_runs() - runs0;
    out.wall_screening_s += seconds_since(t_phase);

    t_phase = Clock::now();
    runs0 = c_.n_judder_runs();
    bool accepted = false;
    for (auto& a : step.candidates) {
      if (accepted) {
        if (a.outcome.empty())
          a.outcome = "not tested (another candidate was added in this step)";
        continue;
      }
      if (a.delta_bic <= o_.min_delta_bic) {
        a.outcome = cat("below the evidence threshold (delta BIC ", fmt(a.delta_bic),
                        " <= ", fmt(o_.min_delta_bic), ")");
        continue;
      }
      if (at_noise) {
        a.outcome = cat("not added: the calibrated residual is at the noise level (feature "
                        "excess ",
                        fmt(excess_now, 3), " <= ", fmt(o_.noise_excess), ")");
        continue;
      }
      if (!a.identifiable) {
        a.outcome =
            a.confounded_with.empty()
                ? std::string("not identifiable from these runs: its parameters change no "
                              "feature of these runs (no sensitivity)")
                : cat("not identifiable from these runs: ", fmt(100 * (1 - a.own_signature), 3),
                      " % of its signature is that of ", a.confounded_with);
        continue;
      }
      if (!a.significant) {
        a.outcome = "not significant (no magnitude more than " + fmt(o_.significance) +
                    " sigma from neutral)";
        continue;
      }
      if (!a.plausible) {
        a.outcome = "implausible: " + a.implausible_reason + "; structural mismatch in " +
                    a.dominant_component;
        continue;
      }
      if (!a.signature_ok) {
        a.outcome = "instrument signature not met: " + a.signature_note;
        continue;
      }
      // Held-out validation: the joint refit on the fit windows must predict the held-out
      // windows better than the current model.
      say(cat("validating ", a.effect, " on the held-out windows"));
      const Eigen::VectorXd zh0 = c_.weighted_residual(Fold::held_out);
      const Eigen::VectorXd x_prev = c_.get(P);
      const std::vector<FreeParameter> cal_params = c_.free_parameters(cal);
      const Eigen::VectorXd x_prev_cal = c_.get(cal_params);
      const auto proto = std::find_if(remaining.begin(), remaining.end(),
                                      [&](const auto& e) { return e->name() == a.effect; });
      const std::size_t idx = c_.add(*proto, false);
      c_.set_neutral(idx);
      {
        const auto fp = c_.free_parameters({idx});
        Eigen::VectorXd x(fp.size());
        for (std::size_t j = 0; j < fp.size(); ++j) {
          double v = c_.parameter(fp[j]).neutral;
          for (const auto& e : a.parameters)
            if (c_.effects()[idx].name + "." + e.parameter +
                    (e.run.empty() ? "" : "[" + e.run + "]") ==
                fp[j].label)
              v = e.value;
          x(static_cast<Eigen::Index>(j)) = fp[j].to_box(v);
        }
        c_.set(fp, x);
      }
      // A candidate that scales mu (fade) changes what the friction curve must be: the curve is
      // fitted again directly on the torque with the candidate's factor in, before the joint
      // refit (which would otherwise start from a curve that absorbed the candidate).
      if (cal_friction >= 0 &&
          c_.effects()[idx].per_run.front()->stage() == EffectStage::temperature_feedback)
        prefit_friction(static_cast<std::size_t>(cal_friction), true);
      std::vector<std::size_t> joint_idx = profiled;
      joint_idx.push_back(idx);
      const Fit joint = fit(c_.free_parameters(joint_idx), Fold::fit, o_.max_iterations_joint);
      const Eigen::VectorXd zh1 = c_.weighted_residual(Fold::held_out);
      {
        std::string vals;
        for (const auto& e : estimates(joint.params, joint))
          vals += " " + e.parameter + "=" + fmt(e.value);
        say(cat("  joint refit on the fit windows: RSS ", fmt(a.rss_before, 6), " -> ",
                fmt(joint.ls.rss, 6), ";", vals));
      }
      a.held_out_tested = true;
      a.held_out_rss_before = zh0.squaredNorm();
      a.held_out_rss_after = zh1.squaredNorm();
      const double s2 =
          std::max(1.0, a.held_out_rss_before / std::max<Eigen::Index>(1, zh0.size()));
      const double k = static_cast<double>(a.parameters.size());
      a.held_out_ok = a.held_out_rss_before - a.held_out_rss_after > o_.held_out_margin * k * s2;
      if (!a.held_out_ok) {
        a.outcome = cat("held-out error did not fall enough (weighted RSS ",
                        fmt(a.held_out_rss_before, 6), " -> ", fmt(a.held_out_rss_after, 6),
                        "; needed a fall of ", fmt(o_.held_out_margin * k * s2, 3), ")");
        c_.remove(idx);
        c_.set(cal_params, x_prev_cal);
        c_.set(P, x_prev);
        continue;
      }
      a.outcome = "added";
      accepted = true;
      step.added = a.effect;
      added_idx.push_back(idx);
      remaining.erase(proto);
      P = joint.params;
      J_P = joint.ls.J;
      // Nothing stays at its neutral value: effects whose magnitudes are no longer significant
      // in the joint refit leave the model (then the rest is refitted and checked again).
      Fit latest = joint;
      for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t q = 0; q < added_idx.size(); ++q) {
          Fit sub = latest;
          std::vector<std::size_t> keep;
          for (std::size_t i = 0; i < latest.params.size(); ++i)
            if (latest.params[i].effect == added_idx[q])
              keep.push_back(i);
          sub.params.clear();
          sub.stats.unidentified.clear();
          sub.stats.covariance.resize(static_cast<Eigen::Index>(keep.size()),
                                      static_cast<Eigen::Index>(keep.size()));
          for (std::size_t a2 = 0; a2 < keep.size(); ++a2) {
            sub.params.push_back(latest.params[keep[a2]]);
            sub.stats.unidentified.push_back(latest.stats.unidentified[keep[a2]]);
            for (std::size_t b2 = 0; b2 < keep.size(); ++b2)
              sub.stats.covariance(static_cast<Eigen::Index>(a2), static_cast<Eigen::Index>(b2)) =
                  latest.stats.covariance(static_cast<Eigen::Index>(keep[a2]),
                                          static_cast<Eigen::Index>(keep[b2]));
          }
          if (wald_significant(sub, sub.params))
            continue;
          const std::string name = c_.effects()[added_idx[q]].name;
          say(cat(name, " returned to neutral in the joint refit: removed"));
          out.removed.push_back(name);
          const std::size_t gone = added_idx[q];
          c_.remove(gone);
          added_idx.erase(added_idx.begin() + static_cast<std::ptrdiff_t>(q));
          for (auto& i : added_idx)
            if (i > gone)
              --i;
          for (auto& i : cal)
            if (i > gone)
              --i;
          std::vector<std::size_t> all = cal;
          all.insert(all.end(), added_idx.begin(), added_idx.end());
          latest = fit(c_.free_parameters(all), Fold::fit, o_.max_iterations_joint);
          changed = true;
          break;
        }
      }
      P = latest.params;
      J_P = latest.ls.J;
    }
    out.judder_runs_validation += c_.n_judder_runs() - runs0;
    out.wall_validation_s += seconds_since(t_phase);
    out.steps.push_back(std::move(step));
    if (!accepted)
      break;
  }

  // ---- 5. final fit on every window ------------------------------------------------------------
  t_phase = Clock::now();
  runs0 = c_.n_judder_runs();
  std::vector<std::size_t> all = cal;
  all.insert(all.end(), added_idx.begin(), added_idx.end());
  const std::vector<FreeParameter> all_params = c_.free_parameters(all);
  say(cat("final fit of ", all_params.size(), " parameters on every window"));
  // From the fit windows' optimum, which differs from every window's by the noise of half the
  // data: one Gauss-Newton step takes it there (and gives the covariance on every window).
  const Eigen::VectorXd x_fit_windows = c_.get(all_params);
  const Fit final_fit = fit(all_params, Fold::all, 1);
  std::vector<ParameterEstimate> final_estimates = estimates(all_params, final_fit);
  {
    const Eigen::VectorXd x_all = c_.get(all_params);
    for (std::size_t i = 0; i < all_params.size(); ++i) {
      auto& e = final_estimates[i];
      e.sigma_split = std::abs(all_params[i].from_box(x_fit_windows(static_cast<Eigen::Index>(i))) -
                               all_params[i].from_box(x_all(static_cast<Eigen::Index>(i))));
      if (std::isfinite(e.sigma))
        e.sigma = std::hypot(std::max(e.sigma_robust, e.sigma_classical), e.sigma_split);
    }
  }
  for (const auto& e : final_estimates) {
    const bool is_cal = std::any_of(
        cal.begin(), cal.end(), [&](std::size_t i) { return c_.effects()[i].name == e.effect; });
    (is_cal ? out.calibration : out.added_parameters).push_back(e);
  }
  for (const auto i : added_idx)
    out.added.push_back(c_.effects()[i].name);
  {
    const Eigen::VectorXd z = c_.weighted_residual(Fold::all);
    out.excess_final = excess(z);
    out.signature_final = residual_signature(c_, z);
    out.excess_final_held_out = excess(c_.weighted_residual(Fold::held_out));
    out.errors_final = errors();
  }
  out.judder_runs_final = c_.n_judder_runs() - runs0;
  out.wall_final_s = seconds_since(t_phase);

  // Identifiability notes: candidates whose signature the calibration holds.
  for (const auto& s : out.steps)
    for (const auto& a : s.candidates)
      if (!a.identifiable) {
        // No profiled parameter named: the effect's parameters change nothing in these runs
        // (e.g. a pressure dependence in runs at one pressure), not a resemblance to another.
        const std::string line =
            a.confounded_with.empty()
                ? cat(a.effect, ": not identifiable from these runs (its parameters change no "
                                "feature of them); runs at other conditions would show it")
                : cat(a.effect, ": not identifiable from these runs (",
                      fmt(100 * (1 - a.own_signature), 3), " % of its signature is that of ",
                      a.confounded_with, "); runs at other conditions would separate them");
        if (std::find(out.not_identifiable.begin(), out.not_identifiable.end(), line) ==
            out.not_identifiable.end())
          out.not_identifiable.push_back(line);
      }
  // Max BPV / BTV must move toward the measured values.
  if (!out.added.empty())
    for (std::size_t r = 0; r < c_.n_runs(); ++r) {
      const RunErrors& b = out.errors_calibrated[r].all;
      const RunErrors& a = out.errors_final[r].all;
      auto check = [&](const char* what, double meas, double before, double after,
                       const char* unit) {
        if (!std::isfinite(meas) || !std::isfinite(before) || !std::isfinite(after))
          return;
        if (std::abs(after - meas) > std::abs(before - meas) + 0.005 * std::abs(meas))
          out.notes.push_back(cat(c_.run(r).name, ": max ", what, " moved away from the measured ",
                                  fmt(meas), " ", unit, " (", fmt(before), " -> ", fmt(after),
                                  "): the measured per-revolution peak-to-peak includes the "
                                  "noise's, the model's does not"));
      };
      check("BPV", b.max_bpv_measured_bar, b.max_bpv_simulated_bar, a.max_bpv_simulated_bar, "bar");
      check("BTV", b.max_btv_measured_Nm, b.max_btv_simulated_Nm, a.max_btv_simulated_Nm, "N m");
    }

  // ---- verdict -----------------------------------------------------------------------------
  const bool noise_after = out.excess_final <= o_.noise_excess;
  if (out.added.empty()) {
    if (out.excess_final <= o_.noise_excess) {
      out.verdict_kind = "calibrated baseline";
      out.verdict = "calibrated baseline explains the run: the residual is at the noise level "
                    "(feature excess " +
                    fmt(out.excess_final, 3) + ")";
    } else {
      out.verdict_kind = "not explained";
      out.verdict = "residual not explained by any candidate: " + out.signature_final.text;
      std::vector<std::string> rejected;
      if (!out.steps.empty())
        for (const auto& a : out.steps.front().candidates)
          if (a.delta_bic > o_.min_delta_bic && a.outcome.rfind("implausible", 0) == 0)
            rejected.push_back(a.effect + " (" + a.outcome + ")");
      if (!rejected.empty()) {
        out.verdict += "; rejected: ";
        for (std::size_t i = 0; i < rejected.size(); ++i)
          out.verdict += (i ? "; " : "") + rejected[i];
      }
    }
  } else {
    std::string names;
    for (const auto& e : out.added)
      names += (names.empty() ? "" : ", ") + e;
    out.verdict_kind = "effect added";
    out.verdict = "effect(s) added to the calibrated baseline: " + names +
                  (noise_after ? "; the remaining residual is at the noise level"
                               : "; the remaining residual is not explained by any candidate: " +
                                     out.signature_final.text);
  }
  // "Not identifiable" is the verdict when a candidate that the calibration confounds had the
  // evidence to explain the residual (delta BIC above the threshold after profiling); candidates
  // that are confounded *and* explain nothing stay in the report's list only.
  bool confounded = false;
  for (const auto& st : out.steps)
    for (const auto& a : st.candidates)
      confounded = confounded || (!a.identifiable && a.delta_bic > o_.min_delta_bic);
  if (confounded && out.verdict_kind == "not explained") {
    out.verdict_kind = "not identifiable";
    out.verdict += "; not identifiable from these runs: ";
    for (std::size_t i = 0; i < out.not_identifiable.size(); ++i)
      out.verdict += (i ? "; " : "") + out.not_identifiable[i];
  }
  return out;
}

} // namespace closeloop
