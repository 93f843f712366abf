#include "judder/judder_model.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>

namespace judder {

namespace {
constexpr double deg = M_PI / 180.0;
constexpr int N = JudderModel::n_states;
using Row = Eigen::Matrix<double, 1, N>;

// A scalar that is affine in the state to first order: its value and its gradient d/dx.
// The model is assembled from these, so that rhs and Jacobian come from the same expressions.
// G is the gradient type: a row of N doubles for the Jacobian, or NoGradient for the rhs alone,
// whose operations compile to nothing (the rhs is evaluated 3 times per step, the Jacobian
// once: carrying the 18-wide gradients through the rhs was ~2/3 of the model's cost).
struct NoGradient {
  static NoGradient Zero() { return {}; }
  NoGradient& operator+=(const NoGradient&) { return *this; }
};
inline NoGradient operator+(NoGradient, NoGradient) {
  return {};
}
inline NoGradient operator-(NoGradient, NoGradient) {
  return {};
}
inline NoGradient operator-(NoGradient) {
  return {};
}
inline NoGradient operator*(double, NoGradient) {
  return {};
}
inline void set_gradient(Row& g, int i, double value) {
  g(i) = value;
}
inline void set_gradient(NoGradient&, int, double) {}

template <class G>
struct Lin {
  double v = 0;
  G g = G::Zero();
};
template <class G>
Lin<G> operator+(const Lin<G>& a, const Lin<G>& b) {
  return {a.v + b.v, a.g + b.g};
}
template <class G>
Lin<G> operator-(const Lin<G>& a, const Lin<G>& b) {
  return {a.v - b.v, a.g - b.g};
}
template <class G>
Lin<G> operator-(const Lin<G>& a) {
  return {-a.v, -a.g};
}
template <class G>
Lin<G> operator*(double s, const Lin<G>& a) {
  return {s * a.v, s * a.g};
}
template <class G>
Lin<G> product(const Lin<G>& a, const Lin<G>& b) {
  return {a.v * b.v, a.v * b.g + b.v * a.g};
}
template <class G>
Lin<G> constant(double v) {
  return {v, G::Zero()};
}
template <class G>
Lin<G> state(const Eigen::Ref<const JudderModel::Vector>& x, int i) {
  Lin<G> l;
  l.v = x(i);
  set_gradient(l.g, i, 1.0);
  return l;
}

// Regularised Coulomb force mu |n| tanh(v / v_eps): opposes the sliding velocity v with the
// magnitude of the normal load n; its power -F v is never positive (erratum 2).
template <class G>
Lin<G> coulomb(double mu, const Lin<G>& n, const Lin<G>& v, double v_eps) {
  const double th = std::tanh(v.v / v_eps);
  const double sech2 = 1.0 - th * th;
  const double an = std::abs(n.v);
  const double sg = n.v > 0 ? 1.0 : (n.v < 0 ? -1.0 : 0.0);
  return {mu * an * th, mu * (sg * th * n.g + (an * sech2 / v_eps) * v.g)};
}
} // namespace

JudderModel::JudderModel(Parameters p,
                         std::shared_ptr<const MagicFormulaFriction> friction,
                         std::shared_ptr<const ThicknessExcitation> excitation)
    : p_(p)
    , friction_(std::move(friction))
    , excitation_(std::move(excitation)) {
  auto positive = [](double v, const char* name) {
    common::require(v > 0 && std::isfinite(v),
                    common::cat("judder model: ", name, " = ", v, " must be positive"));
  };
  auto non_negative = [](double v, const char* name) {
    common::require(v >= 0 && std::isfinite(v),
                    common::cat("judder model: ", name, " = ", v, " must be >= 0"));
  };
  positive(p_.m_pi, "inner pad mass"), positive(p_.m_po, "outer pad mass");
  positive(p_.J_pi, "inner pad inertia"), positive(p_.J_po, "outer pad inertia");
  positive(p_.m_h, "piston mass"), positive(p_.m_c, "caliper mass");
  positive(p_.k_p, "disc-pad stiffness"), positive(p_.k_ph, "pad-piston stiffness");
  positive(p_.k_pc, "pad-caliper stiffness"), positive(p_.k_hc, "piston-caliper stiffness");
  positive(p_.k_pci, "inner pad-carrier stiffness"),
      positive(p_.k_pco, "outer pad-carrier stiffness");
  non_negative(p_.k_cc, "caliper-carrier stiffness");
  for (double c : {p_.c_p, p_.c_ph, p_.c_pc, p_.c_hc, p_.c_pci, p_.c_pco, p_.c_cc})
    non_negative(c, "damping");
  positive(p_.L1, "L1"), positive(p_.L2i, "L2i"), positive(p_.L2o, "L2o");
  non_negative(p_.L3, "L3"), non_negative(p_.L4, "L4"), non_negative(p_.L5, "L5");
  positive(p_.R_e, "effective radius"), positive(p_.s, "piston area");
  positive(p_.P0, "line pressure"), positive(p_.inertia, "rotating inertia");
  positive(p_.v_eps, "Coulomb regularisation velocity");
  if (!p_.constant_mu) {
    common::require(friction_ != nullptr, "judder model: no friction law given");
    // The factors must stay valid over every pressure the friction law can be asked for.
    const double p0 = p_.P0 / 1e5;
    if (p_.friction_pressure == FrictionPressure::applied)
      p_lo_bar_ = p_hi_bar_ = p0;
    else
      p_lo_bar_ = 0.5 * p0, p_hi_bar_ = 1.5 * p0;
    for (int k = 0; k <= 20; ++k)
      (void)friction_->factors(p_lo_bar_ + (p_hi_bar_ - p_lo_bar_) * k / 20.0);
  }
  if (!excitation_)
    excitation_ = std::make_shared<ThicknessExcitation>();
  const auto& ts = p_.friction_scale_time_s;
  const auto& fs = p_.friction_scale;
  common::require(ts.size() == fs.size(),
                  common::cat("judder: friction_scale_time_s has ", ts.size(),
                              " entries but friction_scale has ", fs.size(),
                              " (the friction-scale history needs one factor per time)"));
  for (std::size_t i = 0; i < ts.size(); ++i) {
    common::require(std::isfinite(ts[i]), common::cat("judder: friction_scale_time_s[", i,
                                                      "] = ", ts[i], " must be finite"));
    common::require(i == 0 || ts[i] > ts[i - 1],
                    common::cat("judder: friction_scale_time_s[", i, "] = ", ts[i],
                                " s must be greater than friction_scale_time_s[", i - 1,
                                "] = ", i ? ts[i - 1] : 0.0, " s (strictly increasing times)"));
    common::require(std::isfinite(fs[i]) && fs[i] > 0,
                    common::cat("judder: friction_scale[", i, "] = ", fs[i],
                                " must be a positive factor (> 0)"));
  }
}

void JudderModel::friction_scale(double t, double& s, double& ds_dt) const {
  const auto& ts = p_.friction_scale_time_s;
  const auto& fs = p_.friction_scale;
  s = 1.0, ds_dt = 0.0;
  if (ts.empty())
    return;
  if (t < ts.front()) {
    s = fs.front();
    return;
  }
  if (t >= ts.back()) {
    s = fs.back();
    return;
  }
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) -
      1; // ts[i] <= t < ts[i + 1]
  ds_dt = (fs[i + 1] - fs[i]) / (ts[i + 1] - ts[i]);
  s = fs[i] + ds_dt * (t - ts[i]);
}

double JudderModel::contact_offset(int j) const {
  // P1 (leading edge, j = 0) is upstream: it sees the disc angle a + spacing (spec "Angles").
  return (1 - j) * p_.contact_spacing_deg * deg;
}

void JudderModel::rhs(double t, const Eigen::Ref<const Vector>& x, Eigen::Ref<Vector> dxdt) const {
  Vector f;
  evaluate<false>(t, x, &f, nullptr, nullptr);
  dxdt = f;
}

void JudderModel::jacobian(double t,
                           const Eigen::Ref<const Vector>& x,
                           Eigen::Ref<Matrix> J) const {
  Matrix m;
  evaluate<true>(t, x, nullptr, &m, nullptr);
  J = m;
}

void JudderModel::time_derivative(double t,
                                  const Eigen::Ref<const Vector>& x,
                                  Eigen::Ref<Vector> dfdt) const {
  if (!excitation_->has_thermal() && p_.friction_scale_time_s.empty() && !p_.kinematics) {
    dfdt.setZero();
    return;
  }
  const double d = 1e-6;
  Vector fp, fm;
  evaluate<false>(t + d, x, &fp, nullptr, nullptr);
  evaluate<false>(t - d, x, &fm, nullptr, nullptr);
  dfdt = (fp - fm) / (2 * d);
}

std::vector<std::pair<int, int>> JudderModel::kinematic_pairs() const {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n_dofs; ++i)
    pairs.push_back({i, n_dofs + i});
  if (!p_.kinematics)
    pairs.push_back({angle_index, speed_index});
  return pairs;
}

JudderModel::Outputs JudderModel::outputs(double t, const Eigen::Ref<const Vector>& x) const {
  Outputs o;
  evaluate<false>(t, x, nullptr, nullptr, &o);
  return o;
}

template <bool with_jacobian>
void JudderModel::evaluate(
    double t, const Eigen::Ref<const Vector>& x, Vector* dxdt, Matrix* J, Outputs* out) const {
  using Lin = judder::Lin<std::conditional_t<with_jacobian, Row, NoGradient>>;
  using G = decltype(Lin::g);
  const Parameters& p = p_;
  // With prescribed kinematics the speed is an input, not a state: no derivative with respect to
  // the speed state anywhere below.
  const bool prescribed = p.kinematics != nullptr;
  const double a = x(angle_index);
  const double omega = prescribed ? p.kinematics->omega_radps(t) : x(speed_index);
  auto Q = [&](int i) { return state<G>(x, i); };
  auto V = [&](int i) { return state<G>(x, n_dofs + i); };

  // ---- contact inputs (Eqs. 13, 16): x_ij = +h_j/2, x_oj = -h_j/2, h in m
  Lin xin[3], vin[3];
  double h_um[3];
  for (int j = 0; j < 3; ++j) {
    const auto S = excitation_->sample(t, a + contact_offset(j));
    h_um[j] = S.h;
    xin[j].v = 0.5e-6 * S.h;
    set_gradient(xin[j].g, angle_index, 0.5e-6 * S.h_phi);
    vin[j].v = 0.5e-6 * (S.h_phi * omega + S.h_t);
    set_gradient(vin[j].g, angle_index, 0.5e-6 * (S.h_phiphi * omega + S.h_phit));
    if (!prescribed)
      set_gradient(vin[j].g, speed_index, 0.5e-6 * S.h_phi);
  }

  // ---- pad kinematics u_z = x_n + X theta at X = -L1, 0, +L1 (P1..P3), -L2, +L2 (P4, P5)
  const double X[3] = {-p.L1, 0.0, p.L1};
  Lin f_i[3], f_o[3];
  Lin N_i, N_o;
  for (int j = 0; j < 3; ++j) {
    const Lin xpi = Q(x_ni) + X[j] * Q(theta_i), vpi = V(x_ni) + X[j] * V(theta_i);
    const Lin xpo = Q(x_no) + X[j] * Q(theta_o), vpo = V(x_no) + X[j] * V(theta_o);
    // force of contact j on the pad along +z (Eqs. 1-2); compression of the inner contact is
    // x_i - x_pi > 0, of the outer contact x_po - x_o > 0
    f_i[j] = p.k_p * (xin[j] - xpi) + p.c_p * (vin[j] - vpi);
    f_o[j] = p.k_p * (-xin[j] - xpo) + p.c_p * (-vin[j] - vpo);
    if (p.unilateral_contact) {
      // Lift-off: the total compression of a contact, its static share P0 s / 3 of the clamp
      // load (the static state of Eqs. 1-4 is the frictionless preload, erratum 6) plus the
      // dynamic increase (f_i, -f_o), cannot become tensile. An open contact carries exactly
      // -P0 s / 3 of dynamic force, independent of the state (zero gradient).
      const double preload = p.P0 * p.s / 3.0;
      if (f_i[j].v < -preload)
        f_i[j] = constant<G>(-preload);
      if (-f_o[j].v < -preload)
        f_o[j] = constant<G>(preload);
    }
    N_i = N_i + f_i[j];
    N_o = N_o - f_o[j];
  }
  // piston contacts (P4 at -L2i, P5 at +L2i): g = compression-free spring force, pad gets -g
  const Lin g_i4 = p.k_ph * (Q(x_ni) - p.L2i * Q(theta_i) - Q(x_h)) +
                   p.c_ph * (V(x_ni) - p.L2i * V(theta_i) - V(x_h));
  const Lin g_i5 = p.k_ph * (Q(x_ni) + p.L2i * Q(theta_i) - Q(x_h)) +
                   p.c_ph * (V(x_ni) + p.L2i * V(theta_i) - V(x_h));
  const Lin g_o4 = p.k_pc * (Q(x_no) - p.L2o * Q(theta_o) - Q(x_c)) +
                   p.c_pc * (V(x_no) - p.L2o * V(theta_o) - V(x_c));
  const Lin g_o5 = p.k_pc * (Q(x_no) + p.L2o * Q(theta_o) - Q(x_c)) +
                   p.c_pc * (V(x_no) + p.L2o * V(theta_o) - V(x_c));
  const Lin g_h = p.k_hc * (Q(x_h) - Q(x_c)) + p.c_hc * (V(x_h) - V(x_c));
  // guide pins: 2 x_c (k_cc1 + k_cc2) of Eq. (4), k_cc1 = k_cc2 = k_cc
  const Lin g_cc = (4 * p.k_cc) * Q(x_c) + (4 * p.c_cc) * V(x_c);

  // ---- brake pressure (Eq. 12, erratum 5) and friction coefficient (Eq. 15)
  const Lin P_b = constant<G>(p.P0) + (1.0 / p.s) * g_h;
  Lin mu;
  if (p.constant_mu) {
    mu.v = p.mu_constant;
  } else {
    const double dxdw = friction_->velocity_variable_derivative();
    const bool inst = p.friction_pressure == FrictionPressure::instantaneous;
    const double pb = inst ? P_b.v / 1e5 : p.P0 / 1e5;
    const double pc = std::clamp(pb, p_lo_bar_, p_hi_bar_);
    const auto ev = friction_->evaluate(dxdw * omega, pc);
    mu.v = ev.mu;
    if (!prescribed)
      set_gradient(mu.g, speed_index, ev.dmu_dx * dxdw);
    if (inst && pb == pc)
      mu.g += (ev.dmu_dp / 1e5) * P_b.g;
  }
  if (!p.friction_scale_time_s.empty()) {
    // mu_pd(t) = s(t) mu_pd: an imposed history (e.g. fade with temperature), explicit in t.
    double sc, dsc;
    friction_scale(t, sc, dsc);
    mu = sc * mu;
  }

  // ---- friction forces (dynamic parts, erratum 6)
  const Lin F_ri = product(mu, N_i); // disc on inner pad, +X (Eq. 5)
  const Lin F_ro = product(mu, N_o); // disc on outer pad, +X (Eq. 6 with erratum-4 sign)
  const Lin L_ci = p.k_pci * Q(x_ti) + p.c_pci * V(x_ti); // carrier reactions
  const Lin L_co = p.k_pco * Q(x_to) + p.c_pco * V(x_to);
  const Lin N_h = g_i4 + g_i5, N_c = g_o4 + g_o5;
  Lin F_pci, F_pco, F_rh, F_rc;
  if (p.auxiliary == AuxiliaryFriction::coulomb) {
    // sliding velocities: lug at X = -L5 (normal), back plates at z = +L3 (inner, u_X =
    // x_t - L3 theta) and z = -L3 (outer, u_X = x_t + L3 theta)
    F_pci = coulomb(p.mu_pci, L_ci, V(x_ni) - p.L5 * V(theta_i), p.v_eps);
    F_pco = coulomb(p.mu_pco, L_co, V(x_no) - p.L5 * V(theta_o), p.v_eps);
    F_rh = coulomb(p.mu_ph, N_h, V(x_ti) - p.L3 * V(theta_i), p.v_eps);
    F_rc = coulomb(p.mu_pc, N_c, V(x_to) + p.L3 * V(theta_o), p.v_eps);
  } else {
    F_pci = p.mu_pci * L_ci; // Eq. (9)
    F_pco = p.mu_pco * L_co; // Eq. (10)
    F_rh = p.mu_ph * N_h;    // Eq. (7)
    F_rc = -p.mu_pc * N_c;   // Eq. (8): mu_pc [k_pc (x_c - x_po) + ...]
  }

  // ---- equations of motion (Eqs. 1-4 with the virtual-work moments)
  Lin R[n_dofs];
  R[x_ni] = f_i[0] + f_i[1] + f_i[2] - g_i4 - g_i5 - F_pci;
  R[x_ti] = F_ri - F_rh - L_ci;
  R[theta_i] =
      p.L4 * F_ri + p.L3 * F_rh + p.L5 * F_pci + p.L1 * (f_i[2] - f_i[0]) + p.L2i * (g_i4 - g_i5);
  R[x_no] = f_o[0] + f_o[1] + f_o[2] - g_o4 - g_o5 - F_pco;
  R[x_to] = F_ro - F_rc - L_co;
  R[theta_o] =
      -p.L4 * F_ro - p.L3 * F_rc + p.L5 * F_pco + p.L1 * (f_o[2] - f_o[0]) + p.L2o * (g_o4 - g_o5);
  R[x_h] = g_i4 + g_i5 - g_h;
  R[x_c] = g_h + g_o4 + g_o5 - g_cc;
  const double mass[n_dofs] = {p.m_pi, p.m_pi, p.J_pi, p.m_po, p.m_po, p.J_po, p.m_h, p.m_c};

  // ---- brake torque (Eq. 11, erratum 4) and disc speed (Eq. 14: I omega' = -M_b)
  const double load = 2 * p.P0 * p.s;
  const Lin M_b = p.R_e * (product(mu, constant<G>(load) + N_i + N_o));

  if (dxdt) {
    for (int i = 0; i < n_dofs; ++i) {
      (*dxdt)(i) = x(n_dofs + i);
      (*dxdt)(n_dofs + i) = R[i].v / mass[i];
    }
    (*dxdt)(angle_index) = omega;
    (*dxdt)(speed_index) = prescribed ? p.kinematics->omega_dot_radps2(t) : -M_b.v / p.inertia;
  }
  if constexpr (with_jacobian) {
    J->setZero();
    for (int i = 0; i < n_dofs; ++i) {
      (*J)(i, n_dofs + i) = 1.0;
      J->row(n_dofs + i) = R[i].g / mass[i];
    }
    if (!prescribed) {
      (*J)(angle_index, speed_index) = 1.0;
      J->row(speed_index) = -M_b.g / p.inertia;
    }
  }
  if (out) {
    out->pressure_Pa = P_b.v;
    out->torque_Nm = M_b.v;
    out->btv_Nm = M_b.v - mu.v * load * p.R_e;
    out->mu = mu.v;
    out->caliper_accel = R[x_c].v / p.m_c;
    out->N_i = N_i.v;
    out->N_o = N_o.v;
    for (int j = 0; j < 3; ++j) {
      out->contact_inner[j] = f_i[j].v;
      out->contact_outer[j] = -f_o[j].v;
      out->h_um[j] = h_um[j];
    }
    out->F_pci = F_pci.v, out->F_pco = F_pco.v, out->F_rh = F_rh.v, out->F_rc = F_rc.v;
  }
}

namespace {
// The frictionless linear structure: the Jacobian of a copy without any friction, at rest.
JudderModel::Matrix frictionless_jacobian(const JudderModel::Parameters& p0) {
  JudderModel::Parameters p = p0;
  p.constant_mu = true;
  p.mu_constant = 0;
  p.mu_ph = p.mu_pc = p.mu_pci = p.mu_pco = 0;
  p.auxiliary = JudderModel::AuxiliaryFriction::linear;
  const JudderModel m(p, nullptr, nullptr);
  JudderModel::Vector x = JudderModel::Vector::Zero();
  x(JudderModel::speed_index) = 100.0;
  JudderModel::Matrix J;
  m.jacobian(0.0, x, J);
  return J;
}
} // namespace

JudderModel::Matrix8 JudderModel::mass_matrix() const {
  Matrix8 M = Matrix8::Zero();
  const double mass[n_dofs] = {p_.m_pi, p_.m_pi, p_.J_pi, p_.m_po,
                               p_.m_po, p_.J_po, p_.m_h,  p_.m_c};
  for (int i = 0; i < n_dofs; ++i)
    M(i, i) = mass[i];
  return M;
}

JudderModel::Matrix8 JudderModel::stiffness_matrix() const {
  const Matrix J = frictionless_jacobian(p_);
  return -mass_matrix() * J.block<8, 8>(n_dofs, 0);
}

JudderModel::Matrix8 JudderModel::damping_matrix() const {
  const Matrix J = frictionless_jacobian(p_);
  return -mass_matrix() * J.block<8, 8>(n_dofs, n_dofs);
}

template void JudderModel::evaluate<true>(
    double, const Eigen::Ref<const Vector>&, Vector*, Matrix*, Outputs*) const;
template void JudderModel::evaluate<false>(
    double, const Eigen::Ref<const Vector>&, Vector*, Matrix*, Outputs*) const;

} // namespace judder
