#pragma once
// A truth model that differs from the close-loop's baseline the way a real rig does, for testing
// the loop on data its own model did not make: the friction law's velocity reading and its
// coefficients, the auxiliary friction, the stiffnesses, the masses and the rotating inertia,
// each drawn from a seed. `brake-judder synth` applies it to the judder parameters before the
// simulation (subsection "Discrepant truth"); what it changed goes to truth.json in the record
// folder only, never into the run folder the loop reads.
#include "judder/judder_parameters.h"

#include "common/parameter_handler.h"

#include <nlohmann/json.hpp>

#include <string>

namespace closeloop {

class DiscrepantTruth {
public:
  struct Options {
    unsigned long seed = 0;                  ///< 0: off (the truth is the baseline)
    std::string velocity_reading = "random"; ///< random, or a Friction/Velocity variable value
    double friction_spread = 0.15;           ///< [-] y_s, D, tan(alpha) x U(1 -+ s); E -+ 2 s
    std::string auxiliary = "random";        ///< random, on (unchanged), off, scaled
    double stiffness_spread = 0.2;           ///< [-] every stiffness and damping x U(1 -+ s)
    double mass_spread = 0.2;                ///< [-] pad, piston and caliper masses x U(1 -+ s)
    double inertia_spread = 0.05;            ///< [-] rotating inertia x U(1 -+ s)
    bool declare_inertia = true;             ///< run.json gives the (true) inertia

    static void declare_parameters(common::ParameterHandler& prm);
    static Options from_parameters(common::ParameterHandler& prm);
  };

  explicit DiscrepantTruth(Options options)
      : options_(std::move(options)) {}

  bool active() const { return options_.seed != 0; }
  /// Whether run.json declares the inertia: Declare inertia, at Seed 0 too (a run of the
  /// baseline rig whose inertia the close-loop must calibrate; seventh probe: it was dropped).
  bool declare_inertia() const { return options_.declare_inertia; }
  /// Draws the perturbations (the same seed, the same truth) and applies them to p; returns the
  /// record of what was changed (truth.json's "discrepant_truth"). Identity when not active.
  nlohmann::json apply(judder::JudderRunParameters& p) const;

private:
  Options options_;
};

} // namespace closeloop
