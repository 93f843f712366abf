#pragma once
// The 8-DOF judder model of the paper's Section 2 (Eqs. 1-14) as an ODE operator.
//
// State (18): q = [x_ni, x_ti, theta_i, x_no, x_to, theta_o, x_h, x_c] (m, m, rad, ...; the
// dynamic deflections about the static, pre-loaded equilibrium, erratum 6), v = dq/dt, the
// disc angle a at the pad centre line [rad, unwrapped] and the disc speed omega [rad/s].
//
// Axes: z is normal to the disc, one common axis for all bodies, positive from the finger side
// to the piston side; the inner face is at x_i = +h/2, the outer face at x_o = -h/2 (Eq. 13).
// X is tangential, positive in the direction the disc surface moves (leading edge P1 at
// X = -L1, trailing P3 at X = +L1). Both pads use the same rigid-body kinematics
// u_z = x_n + X theta, u_X = x_t - z theta (erratum 1: the outer pad's printed kinematics are
// mirrored so that its moment equation, copied from the inner one, follows from virtual work).
// All moment arms and signs below come from the virtual work of the forces on these
// displacements; docs/judder.md writes the equations out.
#include "judder/magic_formula_friction.h"
#include "judder/rosenbrock_integrator.h"
#include "judder/thickness_excitation.h"

#include "common/disc_kinematics.h"

#include <Eigen/Dense>

#include <memory>
#include <vector>

namespace judder {

class JudderModel : public OdeOperator<18> {
public:
  static constexpr int n_dofs = 8;
  static constexpr int n_states = 18;
  using Vector = Eigen::Matrix<double, 18, 1>;
  using Matrix = Eigen::Matrix<double, 18, 18>;
  using Matrix8 = Eigen::Matrix<double, 8, 8>;
  enum Dof { x_ni = 0, x_ti, theta_i, x_no, x_to, theta_o, x_h, x_c };
  static constexpr int angle_index = 16; ///< disc angle a [rad]
  static constexpr int speed_index = 17; ///< disc speed omega [rad/s]

  enum class AuxiliaryFriction {
    coulomb, ///< regularised Coulomb, opposing the sliding velocity (erratum 2; dissipative)
    linear,  ///< Eqs. (7)-(10) as printed: linear in the normal load (non-conservative)
  };
  enum class FrictionPressure { applied, instantaneous };

  /// Physical parameters (SI). Defaults: the paper's Section 2 values.
  struct Parameters {
    // masses and inertias
    double m_pi = 0.48, m_po = 0.48; ///< pad masses [kg]
    double J_pi = 9e-7, J_po = 9e-7; ///< pad rotational inertias [kg m^2]
    double m_h = 0.77;               ///< piston [kg]
    double m_c = 2.65;               ///< caliper [kg]
    // stiffness [N/m] and damping [N s/m] per contact point
    double k_p = 7.4e7, c_p = 1e3;     ///< disc-pad, each of P1..P3
    double k_ph = 4e8, c_ph = 10;      ///< inner pad-piston, each of P4, P5
    double k_pc = 3.48e7, c_pc = 20;   ///< outer pad-caliper finger, each of P4, P5
    double k_hc = 3.48e7, c_hc = 6e3;  ///< piston-caliper (hydraulic)
    double k_pci = 1.93e7, c_pci = 12; ///< inner pad-carrier (tangential)
    double k_pco = 1.93e7, c_pco = 12; ///< outer pad-carrier (tangential)
    double k_cc = 7.5e8, c_cc = 10;    ///< caliper-carrier, each of the two guides
    /// Pad lift-off: a disc-pad contact cannot pull. Its total force, the static share P0 s / 3
    /// plus the dynamic force k_p (...) + c_p (...), is held at >= 0 (the contact opens); false:
    /// the paper's linear contact, which pulls the pad back when the DTV exceeds the preload.
    bool unilateral_contact = true;
    // geometry [m]
    double L1 = 0.02, L2i = 0.0162, L2o = 0.0325, L3 = 0.0075, L4 = 0.0125, L5 = 0.064;
    double contact_spacing_deg = 12.0; ///< angle between P1, P2, P3 at R_e
    double R_e = 0.0957;               ///< effective radius [m]
    double s = 1.96e-3;                ///< piston area [m^2]
    // friction
    double mu_ph = 0.43, mu_pc = 0.43, mu_pci = 0.43, mu_pco = 0.43;
    AuxiliaryFriction auxiliary = AuxiliaryFriction::coulomb;
    double v_eps = 1e-4; ///< Coulomb regularisation velocity [m/s]: F = mu N tanh(v / v_eps)
    bool constant_mu = false;
    double mu_constant = 0.4;
    FrictionPressure friction_pressure = FrictionPressure::applied;
    /// Time history s(t) multiplying mu_pd [s], [-] (JudderRunParameters::friction_scale*):
    /// linear between the points, constant outside; empty = 1. Validated by the constructor.
    std::vector<double> friction_scale_time_s, friction_scale;
    // load and disc
    double P0 = 45e5;      ///< applied line pressure [Pa]
    double inertia = 34.1; ///< rotating inertia [kg m^2] (m_v R_t^2 or given)
    /// Prescribed disc kinematics (the close-loop's measured angle and speed). If set, the disc
    /// speed in the friction law and the contact velocities is kinematics->omega_radps(t)
    /// instead of the state's, the angle state integrates that speed (so it follows the measured
    /// angle without drift) and the speed state its derivative (I omega' = -M_b is not solved:
    /// the speed balance becomes a check of the data, not part of the model). Null: the paper's
    /// free speed decay, Eq. (14).
    std::shared_ptr<const common::DiscKinematics> kinematics;
  };

  /// Pre: friction must outlive the model unless constant_mu. InputError if a parameter is
  /// non-physical (non-positive mass, stiffness, ...), naming it.
  JudderModel(Parameters p,
              std::shared_ptr<const MagicFormulaFriction> friction,
              std::shared_ptr<const ThicknessExcitation> excitation);

  void rhs(double t, const Eigen::Ref<const Vector>& x, Eigen::Ref<Vector> dxdt) const override;
  void jacobian(double t, const Eigen::Ref<const Vector>& x, Eigen::Ref<Matrix> J) const override;
  /// df/dt: only the thermal table and the friction-scale history depend explicitly on t
  /// (central difference of rhs).
  void time_derivative(double t,
                       const Eigen::Ref<const Vector>& x,
                       Eigen::Ref<Vector> dfdt) const override;
  /// The 8 positions and their velocities (x_i' = v_i), and the disc angle and speed unless
  /// the speed is prescribed (then it is an input, not a state).
  std::vector<std::pair<int, int>> kinematic_pairs() const override;

  /// Everything an output sample needs, at (t, x).
  struct Outputs {
    double pressure_Pa;   ///< P_b = P0 + [k_hc (x_h - x_c) + c_hc (v_h - v_c)] / s (Eq. 12, e5)
    double torque_Nm;     ///< M_b = mu [2 P0 s + N_i + N_o] R_e (Eq. 11, erratum 4)
    double btv_Nm;        ///< M_b - 2 mu P0 s R_e
    double mu;            ///< mu_pd
    double caliper_accel; ///< d2 x_c / dt2 [m/s^2]
    double N_i, N_o;      ///< dynamic normal-force increase, inner / outer pad [N]
    double contact_inner[3], contact_outer[3]; ///< dynamic compression force of P1..P3 [N]
    double h_um[3];                            ///< thickness variation seen by P1, P2, P3 [um]
    double F_pci, F_pco, F_rh, F_rc;           ///< auxiliary friction forces [N]
  };
  Outputs outputs(double t, const Eigen::Ref<const Vector>& x) const;

  /// The friction-scale factor s(t) and its slope ds/dt at time t [s] (1 and 0 without a
  /// history). At a breakpoint the slope is that of the following piece.
  void friction_scale(double t, double& s, double& ds_dt) const;

  /// The linear frictionless structure M q'' + C q' + K q = (inputs): diagonal mass, damping,
  /// stiffness (8x8), for the stability and symmetry checks.
  Matrix8 mass_matrix() const;
  Matrix8 stiffness_matrix() const;
  Matrix8 damping_matrix() const;

  /// Angles [rad] of P1, P2, P3 relative to the pad centre line: a + spacing, a, a - spacing.
  double contact_offset(int j) const;
  const Parameters& parameters() const { return p_; }
  const ThicknessExcitation& excitation() const { return *excitation_; }

private:
  template <bool with_jacobian>
  void evaluate(
      double t, const Eigen::Ref<const Vector>& x, Vector* dxdt, Matrix* J, Outputs* out) const;

  Parameters p_;
  std::shared_ptr<const MagicFormulaFriction> friction_;
  std::shared_ptr<const ThicknessExcitation> excitation_;
  double p_lo_bar_ = 0, p_hi_bar_ = 0; // validated pressure range of the friction factors
};

} // namespace judder
