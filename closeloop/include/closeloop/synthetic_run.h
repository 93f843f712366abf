#pragma once
// A synthetic measured run: the judder model's stop, put through a measurement chain, as a
// `brake-dyno-run/1` folder (`brake-judder synth`; docs/closeloop.md, "Synthetic runs").
//
//   SyntheticRun synth(judder_params, options, chain_options, effects);
//   synth.set_virtual_sensors(common::read_csv("thermal/sensors.csv"));   // optional
//   const SyntheticRun::Result r = synth.generate();   // r.run.write(folder)
//
// The data's path is the close-loop's forward model (ForwardModel::true_signals): effects modify
// the model inputs -> JudderSimulation::run() -> (thermal surrogate on the friction power, for
// the thermocouples and for effects that feed the temperature back, with a second judder pass)
// -> true signals at the model's output rate (+ the data tail after standstill, displacements
// from the cold run-out, or temperatures and displacements from the thermal stage's virtual
// sensors) -> effects on the true signals; then the MeasurementChain (sampling with jitter,
// instrument effects, noise, dropouts, omissions).
#include "closeloop/effect.h"
#include "closeloop/measured_run.h"
#include "closeloop/measurement_chain.h"
#include "common/csv_table.h"
#include "judder/judder_parameters.h"
#include "judder/judder_simulation.h"

#include "common/parameter_handler.h"

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace closeloop {

class SyntheticRun {
public:
  enum class AngleChannel { encoder, initial_angle, none };

  struct Options {
    std::string name = "synthetic-stop";
    std::string description;
    double ambient_temperature_C = 25;
    double model_output_rate_Hz = 10000; ///< [Hz] rate of the true signals (judder output)
    double tail_s = 0.5;                 ///< [s] recording after standstill
    AngleChannel angle = AngleChannel::encoder;
    int runout_angles = 360;                               ///< angles per radius in dtv0.csv
    std::vector<double> runout_radii_mm = {80, 95.7, 115}; ///< radii of dtv0.csv (harmonics)
    std::vector<common::Harmonic> midplane_runout;         ///< LRO of the mid-plane [um]
    bool cold_displacement_channels = false; ///< disp_* from the cold run-out alone (no sensors)
    bool surrogate_thermocouples = true;     ///< temp_* from the thermal surrogate (no sensors)
    bool add_cold_runout_to_sensors = true;  ///< virtual-sensor disp_* + cold run-out
    bool declare_omitted_channels = true;    ///< run.json still lists omitted sensors
    unsigned long seed = 1;
    int digits = 8;
    /// run.json declares the inertia (not a .prm entry: the discrepant truth's "Declare
    /// inertia" sets it).
    bool declare_inertia = true;

    static void declare_parameters(common::ParameterHandler& prm);
    static Options from_parameters(common::ParameterHandler& prm);
  };

  struct Result {
    MeasuredRun run;         ///< what goes into the run folder
    ChannelTable truth;      ///< true signals at the run's sampling instants
    judder::JudderRun model; ///< the model's own output
    nlohmann::json record;   ///< ground truth: effects, artefacts, stop time, ...
    std::vector<std::string> warnings; ///< e.g. virtual sensors held over the tail
  };

  SyntheticRun(judder::JudderRunParameters judder_params,
               Options options,
               MeasurementChain::Options chain,
               std::vector<std::shared_ptr<Effect>> effects);

  /// The thermal stage's virtual sensors (fe_thermal sensors.csv: time_s, temp_*_C,
  /// disp_*_um in the rig frame). Columns other than those are ignored. Sensor positions come
  /// from the sidecar sensors.meta.json that fe_thermal writes (properties.sensor_positions =
  /// {channel: {radius_mm, rig_angle_deg}}), or from the comment lines of a
  /// file of the older layout ("thermocouples: radius R mm, rig angle A deg", "displacement
  /// sensors: rig angle A deg", "disp_*_k_um: radius R mm"), else from the paper rig's layout; a
  /// sensor column with none of these is an InputError naming it.
  ///
  /// A table whose sidecar declares another table_format than virtual_sensors_format (a
  /// DTV_T table's brake-judder-dtvT/1), or without any temp_*_C or disp_*_um column, is an
  /// InputError naming the file and what was expected.
  void set_virtual_sensors(common::CsvTable sensors);
  /// The table_format of the thermal stage's sensors.csv sidecar.
  static constexpr const char* virtual_sensors_format = "brake-judder-virtual-sensors/1";
  /// Position of a sensor channel: from the virtual-sensor file's sidecar (or comments), else the
  /// rig's.
  std::optional<SensorPosition> sensor_position(const std::string& channel) const;

  /// InputError if the stop did not end within Stop/Maximum duration (a measured run is a stop
  /// to standstill); InputError naming the --sensors file if its table starts after the record
  /// (t_first) or ends before the standstill (t_stop) by more than one of its own intervals; it
  /// ending before the record's end (t_last, the tail after standstill) is a warning (returned).
  Result generate() const;

  /// The cold face run-out the run's dtv0.csv holds (DTV0 of the judder parameters plus the
  /// mid-plane run-out), as rows (angle_deg, radius_mm, inner_um, outer_um).
  std::vector<std::array<double, 4>> dtv0_rows() const;

private:
  std::vector<std::string>
  check_sensor_coverage(double t_first, double t_last, double t_stop) const;

  judder::JudderRunParameters judder_;
  Options options_;
  MeasurementChain chain_;
  std::vector<std::shared_ptr<Effect>> effects_;
  std::optional<common::CsvTable> sensors_;
  std::map<std::string, SensorPosition>
      sensor_positions_; // from the sensor file's sidecar or comments
};

} // namespace closeloop
