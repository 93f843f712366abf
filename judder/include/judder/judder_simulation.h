#pragma once
// One stop: the 8-DOF model integrated from brake application to standstill.
//
//   JudderSimulation sim(params, excitation);
//   const JudderRun run = sim.run();   // run.series -> timeseries.csv
//
// Time loop: RODAS3 steps under local error control; steps end exactly on the output grid
// (k / sample rate), so samples are states, not interpolants. The stop is an event: a step
// that takes the speed below the standstill speed is repeated with a secant-corrected size until
// it ends on the standstill speed (to 1e-9 of omega_0), which is the stop time.
#include "judder/judder_model.h"
#include "judder/judder_parameters.h"
#include "judder/judder_series.h"
#include "judder/thickness_excitation.h"

#include <array>
#include <memory>
#include <string>

namespace judder {

/// The names of the 18 state components in JudderModel's order (x_ni ... speed): the keys of
/// summary.json's steps_error_dominated_by and of the integration work limit's message.
extern const std::array<const char*, 18> state_names;

struct JudderRun {
  JudderSeries series;
  double stop_time_s = 0; ///< time at which the speed reached the standstill speed [s]
  bool stopped = false;   ///< false: Maximum duration was reached first
  double final_speed_rpm = 0;
  std::size_t n_steps = 0, n_rejected = 0, n_rhs = 0;
  std::size_t n_startup_steps = 0; ///< steps of the start-up run before t = 0 (initial_state)
  double wall_time_s = 0;
  double kinetic_energy_J = 0; ///< 1/2 I omega0^2
  /// How often each state component had the largest weighted error (step-size diagnostics).
  std::array<std::size_t, 18> error_dominated_by{};
};

class JudderSimulation {
public:
  /// Builds the friction law and the model (InputError for inconsistent parameters).
  JudderSimulation(const JudderRunParameters& params,
                   std::shared_ptr<const ThicknessExcitation> excitation);

  JudderRun run() const;

  const JudderModel& model() const { return *model_; }
  /// Initial state at t = 0: the steady response to the DTV at the frozen speed omega_0 and
  /// angle a(0), from Stop/Start-up revolutions of the model at frozen speed started on
  /// quasi_static_state() (0 revolutions: quasi_static_state(a(0)) itself). Post: speed =
  /// omega_0, angle = a(0) exactly. n_startup_steps (if given) receives the steps it took.
  JudderModel::Vector initial_state(std::size_t* n_startup_steps = nullptr) const;
  /// The frictionless quasi-static response at disc angle a [rad] and speed omega_0: positions
  /// from the static equilibrium with the DTV under the pads, velocities its time derivative.
  JudderModel::Vector quasi_static_state(double angle_rad) const;
  /// The integrator options derived from the parameters (per-component tolerances).
  IntegratorOptions integrator_options() const;

private:
  JudderRunParameters params_;
  std::shared_ptr<const MagicFormulaFriction> friction_;
  std::shared_ptr<const ThicknessExcitation> excitation_;
  std::unique_ptr<JudderModel> model_;
};

/// Builds the excitation from the Excitation parameters (reads the files they name).
std::shared_ptr<ThicknessExcitation> make_excitation(const JudderRunParameters& params);

} // namespace judder
