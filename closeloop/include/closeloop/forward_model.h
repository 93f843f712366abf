#pragma once
// The forward model of the close-loop and of the synth: one stop simulated with a list of effects
// switched on, giving the channels a dynamometer would record.
//
//   ForwardModel fm = ForwardModel::for_run(run, baseline_judder_params, options);
//   ChannelTable sim = fm.simulate_run(effects);   // at run.channels().time_s()
//
// The data's path (each step one effect stage, effect.h; docs/closeloop.md):
//   1. judder inputs <- the baseline parameters, the run's conditions and DTV0, and (for_run) the
//      run's measured kinematics: the disc angle and speed follow the measured ones, so the
//      model cannot drift in phase against the data; JudderInputEffect::modify_model_inputs;
//   2. judder::JudderSimulation::run() (the judder stage's own public API);
//   3. if thermocouples are to be simulated or a temperature-feedback effect is active: the disc
//      thermal surrogate on the friction power M_b omega of step 2 (ThermalInputEffect first);
//      TemperatureFeedbackEffect and a second judder pass;
//   4. true signals at the model's output rate: speed, pressure, torque, caliper acceleration,
//      the unwrapped angle (angle_unwrapped_deg), with measured kinematics the speed balance
//      speed_balance_Nm = -I domega/dt (the torque the measured deceleration implies, compared
//      with the measured torque), the data tail after standstill (speed 0, last pressure held,
//      torque 0), displacement sensors from the cold run-out at a(t) - theta, temperatures at the
//      thermocouples; TrueSignalEffect::modify_true_signals;
//   5. (simulate) linear interpolation at the requested instants, then
//      MeasurementEffect::modify_measurement.
// No noise, no dropouts: those belong to the measurement chain of the synth. Not thread-safe
// (the cache is shared by the const evaluations); one ForwardModel per thread.
//
// Cost: a judder stop takes a fraction of a second to seconds. The judder pass is cached keyed on
// the parameter values of the active judder-input effects; the thermal result on those plus the
// thermal-input and temperature-feedback effects; true-signal and measurement effects always
// reuse the cached simulation. So the sensitivities of everything after the judder pass cost no
// judder run.
#include "closeloop/channel_table.h"
#include "closeloop/effect.h"
#include "closeloop/measured_run.h"
#include "common/disc_kinematics.h"
#include "common/face_runout.h"
#include "judder/judder_parameters.h"
#include "judder/judder_simulation.h"

#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace closeloop {

class ForwardModel {
public:
  using Effects = std::vector<std::shared_ptr<Effect>>;

  struct Options {
    double model_output_rate_Hz = 10000; ///< [Hz] judder output rate (true signals)
    double relative_tolerance = 0;       ///< [-] judder integrator tolerance; 0: keep the params'
    double tail_s = 0.5;                 ///< [s] true signals after standstill
    double ambient_temperature_C = 25;   ///< [C]
    /// If set, the model's DTV0 is this run-out's thickness variation at dtv0_radius_mm (its
    /// first judder.dtv0_file_harmonics orders), replacing the judder parameters' DTV0 source.
    std::optional<common::FaceRunout> dtv0_runout;
    double dtv0_radius_mm = 95.7; ///< [mm]
    /// Cold face run-out seen by the displacement sensors (flat if not set).
    common::FaceRunout cold_runout;
    std::vector<SensorPosition> thermocouples;        ///< temp_* channels to simulate
    std::vector<SensorPosition> displacement_sensors; ///< disp_* channels to simulate
    bool simulate_temperatures = true; ///< thermocouples through the thermal surrogate
    /// A sensor channel given as a time series instead of simulated (the FE stage's virtual
    /// sensors, `brake-judder synth --sensors`): interpolated linearly at the model's instants
    /// (held outside its time range); a disp_* channel with add_cold_runout also gets the cold
    /// run-out under the sensor, at a(t) - theta. Added before the effects' true-signal hooks
    /// (a hub run-out moves given displacement sensors too).
    struct GivenChannel {
      SensorPosition position;
      std::vector<double> time_s, values;
      bool add_cold_runout = false;
    };
    std::vector<GivenChannel> given_channels;
    std::size_t cache_size = 6; ///< judder runs kept (least recently used dropped)
    /// for_run: drive the judder with the run's measured kinematics (the disc angle and speed
    /// of the run, a least-squares spline of its unwrapped angle) instead of the free speed
    /// decay I omega' = -M_b (the synth's stop, and the close-loop before this option).
    bool measured_kinematics = true;
    common::DiscKinematics::Options kinematics;
    /// for_run: [kg m^2] the rotating inertia of a run whose run.json does not declare
    /// inertia_kgm2 (the user's Stop/Rotating inertia; the start of close-loop's inertia
    /// calibration); 0: the reader's paper-rig default. A declared inertia_kgm2 is always used.
    double undeclared_inertia_kgm2 = 0;

    /// The close-loop's screening resolution: model output at 2 kHz (at least the run's sample
    /// rate), integrator tolerance 1e-5 (the judder stage's default, at 10 kHz).
    static Options fast(double run_sample_rate_Hz);
  };

  /// What one forward evaluation produced besides the channels (for reports and tests).
  struct Details {
    std::shared_ptr<const judder::JudderRun> model; ///< the (last) judder pass
    std::string excitation;                         ///< its excitation's description
    bool with_thermal_dtv = false;                  ///< its excitation has a DTV_T table
    bool second_pass = false;                       ///< temperature fed back into the judder
    bool temperatures_simulated = false;
    std::vector<double> thermal_time_s;     ///< surrogate instants [s] (if run)
    std::vector<double> face_temperature_C; ///< face temperature at R_e [C] (if run)
    std::vector<std::string> notes;         ///< e.g. "temperatures not simulated: ..."
  };

  /// Pre: judder is a complete parameter set (JudderRunParameters::parse or a copy of one).
  ForwardModel(judder::JudderRunParameters judder, Options options);

  /// The model of a measured run: the baseline's model parameters with the run's conditions
  /// (initial speed, line pressure, inertia, initial disc temperature, ambient), its DTV0 at the
  /// dtv0.csv radius nearest the model's R_e, its sensors, and its phase: a(0) from
  /// run.disc_angle_deg() (extrapolated to t = 0 with the first speed). For a run with
  /// AngleSource::unknown the phase is a(0) = 0 until estimate_phase() is called.
  static ForwardModel
  for_run(const MeasuredRun& run, judder::JudderRunParameters baseline, Options options);

  /// Steps 1-4: the true signals at the model's output rate, tail included.
  ChannelTable true_signals(const Effects& effects, Details* details = nullptr) const;
  /// Steps 1-5 at the instants time_s (strictly increasing) [s].
  ChannelTable simulate(const Effects& effects,
                        const std::vector<double>& time_s,
                        Details* details = nullptr) const;
  /// simulate() at the run's time column (for_run only; InputError otherwise).
  ChannelTable simulate_run(const Effects& effects, Details* details = nullptr) const;

  /// For runs without angle information: a(0) [deg] that brings the simulated 2nd-order
  /// (and 1st-order, to lift the 180 deg ambiguity when DTV0 has one) component of the pressure
  /// in phase with the measured one; sets it as the model's initial angle and returns it.
  double estimate_phase(const MeasuredRun& run, const Effects& effects = {});

  const judder::JudderRunParameters& judder_parameters() const { return judder_; }
  const Options& options() const { return options_; }
  /// Judder stops integrated so far (cache misses).
  std::size_t n_judder_runs() const { return n_judder_runs_; }
  /// The measured kinematics driving the model (for_run with measured_kinematics), or null.
  const common::DiscKinematics* kinematics() const { return judder_.kinematics.get(); }
  /// The rotating inertia of the speed balance [kg m^2] (run.json's, or the baseline's).
  double inertia_kgm2() const { return judder_.inertia(); }

private:
  struct Simulation; // judder pass(es) and thermal result of one set of pre-simulation inputs
  std::shared_ptr<const Simulation> simulation(const Effects& effects) const;
  /// Step 4 without the true-signal effects (cached in the Simulation).
  ChannelTable base_signals(const Simulation& sim,
                            std::vector<SensorPosition>& displacement_sensors) const;
  /// The parameter values of the active effects of the given stages (the cache keys).
  std::string cache_key(const Effects& effects, std::initializer_list<EffectStage> stages) const;

  judder::JudderRunParameters judder_;
  Options options_;
  std::vector<double> run_time_s_; // for_run: the run's time column

  mutable std::map<std::string, std::shared_ptr<const Simulation>> cache_;
  mutable std::vector<std::string> cache_order_;
  struct JudderPass { // the first judder pass of a Simulation, reused by thermal-only changes
    std::shared_ptr<const judder::JudderRun> model;
    std::string excitation;
    bool with_thermal_dtv = false;
  };
  mutable std::map<std::string, JudderPass> judder_cache_;
  mutable std::size_t n_judder_runs_ = 0;
};

} // namespace closeloop
