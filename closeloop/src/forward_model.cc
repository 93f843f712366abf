#include "closeloop/forward_model.h"

#include "closeloop/thermal_surrogate.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

namespace closeloop {

using common::cat;

struct ForwardModel::Simulation {
  std::shared_ptr<const judder::JudderRun> model;
  judder::JudderModel::Parameters model_parameters;         // after the judder-input effects
  std::shared_ptr<const common::DiscKinematics> kinematics; // ditto (an angle offset moves it)
  double initial_angle_deg = 0;
  // The true signals before the true-signal effects (built on first use: every evaluation of a
  // post-simulation effect starts from them).
  mutable std::shared_ptr<const ChannelTable> base;
  mutable std::vector<SensorPosition> base_displacement_sensors;
  std::string excitation;
  bool with_thermal_dtv = false;
  bool second_pass = false;
  bool temperatures = false;
  std::vector<double> thermal_time_s, face_temperature_C; // surrogate instants, R_e face [C]
  std::map<std::string, std::vector<double>> sensor_C;    // at thermal_time_s
  std::vector<std::string> notes;
};

ForwardModel::Options ForwardModel::Options::fast(double run_sample_rate_Hz) {
  Options o;
  o.model_output_rate_Hz = std::max(2000.0, run_sample_rate_Hz);
  o.relative_tolerance = 1e-5;
  return o;
}

ForwardModel::ForwardModel(judder::JudderRunParameters judder, Options options)
    : judder_(std::move(judder))
    , options_(std::move(options)) {
  common::require(
      options_.model_output_rate_Hz > 0,
      cat("forward model: output rate ", options_.model_output_rate_Hz, " Hz must be > 0"));
  judder_.sample_rate_Hz = options_.model_output_rate_Hz;
  if (options_.relative_tolerance > 0)
    judder_.relative_tolerance = options_.relative_tolerance;
  judder_.write_analysis = false;
  judder_.quiet = true;
}

ForwardModel
ForwardModel::for_run(const MeasuredRun& run, judder::JudderRunParameters p, Options options) {
  const RunConditions& c = run.conditions();
  p.stop.initial_speed_rpm = c.initial_speed_rpm;
  p.stop.line_pressure_bar = c.line_pressure_bar;
  p.stop.initial_temperature_C = c.initial_disc_temperature_C;
  p.stop.check(); // the run's conditions in the declared ranges of Stop/...
  p.given_inertia_kgm2 = !c.inertia_declared && options.undeclared_inertia_kgm2 > 0
                             ? options.undeclared_inertia_kgm2
                             : c.inertia_kgm2;
  // a(0): the run's angle at its first sample, taken back to t = 0 with the first valid speed
  // (1 rpm = 6 deg/s).
  const auto& t = run.channels().time_s();
  const auto& speed = run.channels().values("speed_rpm");
  double w0 = c.initial_speed_rpm;
  for (const double s : speed)
    if (std::isfinite(s)) {
      w0 = s;
      break;
    }
  p.initial_angle_deg =
      run.disc_angle_deg().empty() ? 0.0 : run.disc_angle_deg().front() - 6.0 * w0 * t.front();
  if (options.measured_kinematics) {
    // The measured angle and speed drive the model (no phase drift against the data whatever
    // the friction level); the stop's initial speed and angle are the kinematics' at t = 0.
    common::DiscKinematics::Options ko = options.kinematics;
    ko.standstill_speed_rpm = p.standstill_speed_rpm;
    auto k = std::make_shared<const common::DiscKinematics>(
        common::DiscKinematics::fit(t, run.disc_angle_deg(), speed, ko));
    p.stop.initial_speed_rpm = k->initial_speed_rpm();
    p.initial_angle_deg = k->angle_deg(0.0);
    p.kinematics = std::move(k);
  }
  // DTV0 from dtv0.csv at the radius nearest R_e (the model's contact radius).
  const double r_e = p.brake.effective_radius_mm;
  const auto radii = run.dtv0().radii_mm();
  double r = r_e;
  for (const double ri : radii)
    if (std::abs(ri - r_e) < std::abs(r - r_e) || r == r_e)
      r = ri;
  // As harmonics of DTV0 (ThicknessExcitation::runout_fourier, the conversion set_dtv0_runout
  // uses; written with 17 digits, i.e. exactly): effects that need DTV0's phase
  // (thermo_mechanical_dtv) read it from the judder parameters, and the model sees the same
  // excitation as from the file.
  options.dtv0_runout.reset();
  options.dtv0_radius_mm = radii.empty() ? r_e : r;
  {
    std::vector<double> fa, fb;
    double mean = 0;
    judder::ThicknessExcitation::runout_fourier(run.dtv0(), options.dtv0_radius_mm,
                                                std::max(1, p.dtv0_file_harmonics), fa, fb, mean);
    std::string h;
    char buf[96];
    for (std::size_t n = 0; n < fa.size(); ++n) {
      const double amp = std::hypot(fa[n], fb[n]);
      if (amp < 1e-9)
        continue;
      std::snprintf(buf, sizeof buf, "%s%zu:%.17g:%.17g", h.empty() ? "" : "; ", n + 1, amp,
                    std::atan2(fb[n], fa[n]) * 180.0 / M_PI);
      h += buf;
    }
    p.dtv0_source = h.empty() ? "none" : "harmonics";
    p.dtv0_harmonics = h;
    p.dtv0_file.clear();
    p.dtv0_radius_mm = options.dtv0_radius_mm;
  }
  options.cold_runout = run.dtv0();
  options.thermocouples = c.thermocouples;
  options.displacement_sensors = c.displacement_sensors;
  options.ambient_temperature_C = c.ambient_temperature_C;
  // Keep only sensors that are columns (the reader warns about the others).
  auto present = [&](std::vector<SensorPosition>& v) {
    v.erase(std::remove_if(v.begin(), v.end(),
                           [&](const SensorPosition& s) { return !run.channels().has(s.channel); }),
            v.end());
  };
  present(options.thermocouples);
  present(options.displacement_sensors);
  // Record after standstill as long as the run does.
  double t_stop = t.back();
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::isfinite(speed[k]) && speed[k] <= p.standstill_speed_rpm) {
      t_stop = t[k];
      break;
    }
  options.tail_s = std::max(0.0, t.back() - t_stop) + 0.05;
  ForwardModel fm(std::move(p), std::move(options));
  fm.run_time_s_ = t;
  return fm;
}

std::string ForwardModel::cache_key(const Effects& effects,
                                    std::initializer_list<EffectStage> stages) const {
  std::string key = "a0=";
  key.append(reinterpret_cast<const char*>(&judder_.initial_angle_deg),
             sizeof judder_.initial_angle_deg);
  for (const auto& e : effects) {
    // Inactive effects (every parameter neutral: the identity by definition) change nothing.
    if (!e->is_active() || std::find(stages.begin(), stages.end(), e->stage()) == stages.end())
      continue;
    // The values' bytes (exact and cheap: this runs on every evaluation of a fit).
    key += "|" + e->name() + ":";
    for (const auto& q : e->parameters())
      key.append(reinterpret_cast<const char*>(&q.value), sizeof q.value);
  }
  return key;
}

std::shared_ptr<const ForwardModel::Simulation>
ForwardModel::simulation(const Effects& effects) const {
  using S = EffectStage;
  const std::string key =
      cache_key(effects, {S::judder_inputs, S::thermal_inputs, S::temperature_feedback});
  {
    const auto it = cache_.find(key);
    if (it != cache_.end()) {
      cache_order_.erase(std::find(cache_order_.begin(), cache_order_.end(), key));
      cache_order_.push_back(key);
      return it->second;
    }
  }
  judder::JudderRunParameters p = judder_;
  for (const auto& e : effects)
    if (e->stage() == S::judder_inputs)
      static_cast<const JudderInputEffect&>(*e).modify_model_inputs(p);
  auto s = std::make_shared<Simulation>();
  s->model_parameters = p.model_parameters();
  s->kinematics = p.kinematics;
  s->initial_angle_deg = p.initial_angle_deg;
  auto run_once = [&](const judder::JudderRunParameters& q) {
    judder::JudderRunParameters qq = q;
    std::shared_ptr<judder::ThicknessExcitation> exc;
    if (options_.dtv0_runout) {
      qq.dtv0_source = "none";
      exc = judder::make_excitation(qq);
      exc->set_dtv0_runout(*options_.dtv0_runout, options_.dtv0_radius_mm, qq.dtv0_file_harmonics);
    } else {
      exc = judder::make_excitation(qq);
    }
    s->excitation = exc->description();
    s->with_thermal_dtv = exc->has_thermal();
    const judder::JudderSimulation sim(qq, exc);
    auto run = std::make_shared<judder::JudderRun>(sim.run());
    for (const double x : run->series.pressure_bar)
      if (!std::isfinite(x))
        throw common::NumericalError("forward model: the judder model produced a non-finite "
                                     "pressure");
    return run;
  };
  // The first judder pass: from its own cache when only thermal effects changed.
  std::size_t n_runs = 0;
  {
    const std::string judder_key = cache_key(effects, {S::judder_inputs});
    const auto it = judder_cache_.find(judder_key);
    if (it != judder_cache_.end()) {
      s->model = it->second.model;
      s->excitation = it->second.excitation;
      s->with_thermal_dtv = it->second.with_thermal_dtv;
    } else {
      s->model = run_once(p);
      n_runs = 1;
      if (judder_cache_.size() >= std::max<std::size_t>(1, options_.cache_size))
        judder_cache_.clear(); // simple bound: the loop revisits few judder inputs at a time
      judder_cache_[judder_key] = {s->model, s->excitation, s->with_thermal_dtv};
    }
  }

  bool needs_temperature = false;
  for (const auto& e : effects)
    needs_temperature =
        needs_temperature || (e->stage() == S::temperature_feedback && e->is_active());
  const bool want_temperatures = !options_.thermocouples.empty() && options_.simulate_temperatures;
  if (needs_temperature || want_temperatures) {
    // The disc-thermal surrogate on the friction power M_b omega of the judder pass.
    RunConditions c;
    c.initial_speed_rpm = p.stop.initial_speed_rpm;
    c.line_pressure_bar = p.stop.line_pressure_bar;
    c.initial_disc_temperature_C = p.stop.initial_temperature_C;
    c.ambient_temperature_C = options_.ambient_temperature_C;
    c.inertia_kgm2 = p.inertia();
    c.thermocouples = options_.thermocouples;
    ThermalSurrogateParameters tp = ThermalSurrogateParameters::from_run(c);
    for (const auto& e : effects)
      if (e->stage() == S::thermal_inputs)
        static_cast<const ThermalInputEffect&>(*e).modify_thermal_inputs(tp);
    const ThermalSurrogate surrogate(tp);
    // The stop, then the tail after standstill (no friction power; the disc cools by
    // conduction into the plate, natural convection and radiation: where the thermal effects
    // separate best), at 10 ms.
    auto thermal = [&](const judder::JudderSeries& js) {
      std::vector<double> t = js.time_s, w = js.speed_rpm, m = js.torque_Nm;
      const std::size_t n_tail = static_cast<std::size_t>(std::ceil(options_.tail_s / 0.01));
      const double t_stop = t.back();
      for (std::size_t j = 1; j <= n_tail; ++j) {
        t.push_back(t_stop + 0.01 * j);
        w.push_back(0.0);
        m.push_back(0.0);
      }
      return surrogate.run(t, w, m, options_.thermocouples);
    };
    ThermalSurrogate::Result th = thermal(s->model->series);
    if (needs_temperature) {
      // Second pass: the temperature fed back into the judder inputs (friction fade), and the
      // thermal run again on that pass's friction power.
      judder::JudderRunParameters p2 = p;
      for (const auto& e : effects)
        if (e->stage() == S::temperature_feedback)
          static_cast<const TemperatureFeedbackEffect&>(*e).modify_model_inputs_with_temperature(
              p2, th.time_s, th.face_temperature_C);
      s->model = run_once(p2);
      ++n_runs;
      s->second_pass = true;
      th = thermal(s->model->series);
    }
    s->temperatures = true;
    s->thermal_time_s = th.time_s;
    s->face_temperature_C = th.face_temperature_C;
    for (const auto& [name, v] : th.sensor_C)
      if (std::find_if(options_.thermocouples.begin(), options_.thermocouples.end(),
                       [&n = name](const SensorPosition& q) { return q.channel == n; }) !=
          options_.thermocouples.end())
        s->sensor_C[name] = v;
    for (const auto& n : th.notes)
      s->notes.push_back("thermal surrogate: " + n);
  }

  n_judder_runs_ += n_runs;
  cache_[key] = s;
  cache_order_.push_back(key);
  while (cache_order_.size() > std::max<std::size_t>(1, options_.cache_size)) {
    cache_.erase(cache_order_.front());
    cache_order_.erase(cache_order_.begin());
  }
  return s;
}

ChannelTable ForwardModel::true_signals(const Effects& effects, Details* details) const {
  const auto sim = simulation(effects);
  if (!sim->base)
    sim->base =
        std::make_shared<const ChannelTable>(base_signals(*sim, sim->base_displacement_sensors));
  ChannelTable truth = *sim->base;
  TrueSignalContext context;
  context.displacement_sensors = &sim->base_displacement_sensors;
  context.model = &sim->model_parameters;
  for (const auto& e : effects)
    if (e->stage() == EffectStage::true_signals)
      static_cast<const TrueSignalEffect&>(*e).modify_true_signals(truth, context);
  if (details) {
    details->model = sim->model;
    details->excitation = sim->excitation;
    details->with_thermal_dtv = sim->with_thermal_dtv;
    details->second_pass = sim->second_pass;
    details->temperatures_simulated = sim->temperatures;
    details->thermal_time_s = sim->thermal_time_s;
    details->face_temperature_C = sim->face_temperature_C;
    details->notes = sim->notes;
  }
  return truth;
}

ChannelTable ForwardModel::base_signals(const Simulation& simulation,
                                        std::vector<SensorPosition>& displacement_sensors) const {
  const Simulation* sim = &simulation;
  const judder::JudderSeries& s = sim->model->series;
  const std::size_t n = s.size();
  common::require(n >= 2, "forward model: the judder run produced fewer than 2 samples");
  std::vector<double> t = s.time_s, speed = s.speed_rpm, p = s.pressure_bar, m = s.torque_Nm,
                      acc = s.caliper_accel_ms2, a(n);
  for (std::size_t k = 0; k < n; ++k)
    a[k] = sim->kinematics ? sim->kinematics->angle_deg(t[k])
                           : sim->initial_angle_deg + 360.0 * s.revolutions[k];
  // The data tail after standstill: the disc stands (speed 0, angle fixed), the line pressure
  // stays applied (the last pressure held), the dynamometer no longer drives the disc, so the
  // brake reacts no torque; the caliper is at rest.
  if (options_.tail_s > 0) {
    const double dt = 1.0 / options_.model_output_rate_Hz;
    const double t_stop = t.back();
    const std::size_t n_tail = static_cast<std::size_t>(std::floor(options_.tail_s / dt + 1e-9));
    for (std::size_t j = 1; j <= n_tail; ++j) {
      t.push_back(t_stop + j * dt);
      speed.push_back(0.0);
      p.push_back(p.back());
      m.push_back(0.0);
      acc.push_back(0.0);
      a.push_back(a.back());
    }
  }
  // The speed balance: the torque the measured deceleration implies, -I domega/dt, compared in
  // the close-loop with the measured torque (the balance is a check of the data and of the
  // inertia, not part of the model once the kinematics are prescribed). 0 after standstill.
  std::vector<double> balance;
  if (const common::DiscKinematics* kin = sim->kinematics.get()) {
    balance.resize(t.size());
    const double inertia = judder_.inertia();
    for (std::size_t k = 0; k < t.size(); ++k)
      balance[k] = -inertia * kin->omega_dot_radps2(t[k]);
  }
  ChannelTable truth(t);
  truth.add("speed_rpm", speed);
  if (!balance.empty())
    truth.add("speed_balance_Nm", std::move(balance));
  truth.add("pressure_bar", p);
  truth.add("torque_Nm", m);
  truth.add("caliper_accel_ms2", acc);
  truth.add("angle_unwrapped_deg", a);
  // Displacement sensors: the cold face run-out at the disc-frame angle the sensor sees,
  // a(t) - theta (spec: a sensor at rig angle theta).
  for (const auto& pos : options_.displacement_sensors) {
    std::vector<double> x(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double phi = a[k] - pos.angle_deg;
      x[k] = pos.face == "inner" ? options_.cold_runout.inner_um(phi, pos.radius_mm)
                                 : options_.cold_runout.outer_um(phi, pos.radius_mm);
    }
    truth.add(pos.channel, std::move(x));
  }
  for (const auto& [name, v] : sim->sensor_C) {
    std::vector<double> x(t.size());
    for (std::size_t k = 0; k < t.size(); ++k)
      x[k] = interpolate_linear(sim->thermal_time_s, v, t[k]);
    truth.add(name, std::move(x));
  }
  displacement_sensors = options_.displacement_sensors;
  for (const auto& g : options_.given_channels) {
    common::require(!truth.has(g.position.channel),
                    cat("forward model: given channel '", g.position.channel,
                        "' is also simulated (a thermocouple or displacement sensor)"));
    common::require(g.time_s.size() == g.values.size() && !g.time_s.empty(),
                    cat("forward model: given channel '", g.position.channel, "' has ",
                        g.time_s.size(), " instants and ", g.values.size(), " values"));
    const bool disp = g.position.channel.rfind("disp_", 0) == 0;
    std::vector<double> x(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
      x[k] = interpolate_linear(g.time_s, g.values, t[k]);
      if (disp && g.add_cold_runout) {
        const double phi = a[k] - g.position.angle_deg;
        x[k] += g.position.face == "inner"
                    ? options_.cold_runout.inner_um(phi, g.position.radius_mm)
                    : options_.cold_runout.outer_um(phi, g.position.radius_mm);
      }
    }
    truth.add(g.position.channel, std::move(x));
    if (disp)
      displacement_sensors.push_back(g.position);
  }
  return truth;
}

ChannelTable ForwardModel::simulate(const Effects& effects,
                                    const std::vector<double>& time_s,
                                    Details* details) const {
  const ChannelTable truth = true_signals(effects, details);
  ChannelTable out(time_s);
  const auto& tt = truth.time_s();
  for (const auto& name : truth.names()) {
    const auto& v = truth.values(name);
    std::vector<double> x(time_s.size());
    // One forward sweep: both time columns increase.
    std::size_t j = 0;
    for (std::size_t k = 0; k < time_s.size(); ++k) {
      const double tq = time_s[k];
      if (tq <= tt.front()) {
        x[k] = v.front();
        continue;
      }
      if (tq >= tt.back()) {
        x[k] = v.back();
        continue;
      }
      while (j + 1 < tt.size() && tt[j + 1] < tq)
        ++j;
      const double w = (tq - tt[j]) / (tt[j + 1] - tt[j]);
      x[k] = (1 - w) * v[j] + w * v[j + 1];
    }
    out.add(name, std::move(x));
  }
  for (const auto& e : effects)
    if (e->stage() == EffectStage::measurement)
      static_cast<const MeasurementEffect&>(*e).modify_measurement(out);
  return out;
}

ChannelTable ForwardModel::simulate_run(const Effects& effects, Details* details) const {
  common::require(!run_time_s_.empty(),
                  "forward model: simulate_run() needs a model built by ForwardModel::for_run");
  return simulate(effects, run_time_s_, details);
}

namespace {
// Least-squares complex amplitude of order n of y against angle phi [deg] (finite samples,
// speed above a floor): y ~ c0 + Re(C e^{-i n phi}) over the whole record.
std::complex<double> order_phasor(const std::vector<double>& phi_deg,
                                  const std::vector<double>& y,
                                  const std::vector<double>& speed,
                                  int n) {
  std::complex<double> acc = 0;
  double mean = 0;
  std::size_t m = 0;
  for (std::size_t k = 0; k < y.size(); ++k)
    if (std::isfinite(y[k]) && std::isfinite(speed[k]) && speed[k] > 30)
      mean += y[k], ++m;
  if (m == 0)
    return 0;
  mean /= m;
  for (std::size_t k = 0; k < y.size(); ++k)
    if (std::isfinite(y[k]) && std::isfinite(speed[k]) && speed[k] > 30)
      acc += (y[k] - mean) * std::polar(1.0, n * phi_deg[k] * M_PI / 180.0);
  return acc / static_cast<double>(m);
}
} // namespace

double ForwardModel::estimate_phase(const MeasuredRun& run, const Effects& effects) {
  // With the model's a(0) = a0, the simulated order-n component of the pressure, written in the
  // run's (unknown-origin) angle, is rotated by n (a0 - a0_true) relative to the measured one.
  // The judder is linear in the DTV to first order, so one simulation at the current a0 gives
  // the shift: delta = arg(C_meas / C_sim) / n.
  const ChannelTable sim = simulate_run(effects);
  const auto& phi = run.disc_angle_deg();
  const auto& speed = run.channels().values("speed_rpm");
  const std::complex<double> m2 =
      order_phasor(phi, run.channels().values("pressure_bar"), speed, 2);
  const std::complex<double> s2 = order_phasor(phi, sim.values("pressure_bar"), speed, 2);
  common::require(std::abs(m2) > 0 && std::abs(s2) > 0,
                  "forward model: phase estimation needs a 2nd-order pressure component in both "
                  "the run and the model");
  double delta = std::arg(m2 / s2) / 2.0 * 180.0 / M_PI; // mod 180 deg
  // The 1st order (if DTV0 has one) lifts the 180 deg ambiguity.
  const std::complex<double> m1 =
      order_phasor(phi, run.channels().values("pressure_bar"), speed, 1);
  const std::complex<double> s1 = order_phasor(phi, sim.values("pressure_bar"), speed, 1);
  if (std::abs(s1) > 0.1 * std::abs(s2) && std::abs(m1) > 0) {
    const double d1 = std::arg(m1 / s1) * 180.0 / M_PI;
    auto dist = [](double x) { return std::abs(std::remainder(x, 360.0)); };
    if (dist(delta + 180 - d1) < dist(delta - d1))
      delta += 180;
  }
  // The model's angle must run behind the run's by delta for the signals to line up:
  // sim(a0 + delta) reproduces measured.
  if (judder_.kinematics) {
    // The kinematics carry the angle: move them (unwrapped), and the initial angle with them.
    judder_.kinematics =
        std::make_shared<const common::DiscKinematics>(judder_.kinematics->shifted(-delta));
    judder_.initial_angle_deg = judder_.kinematics->angle_deg(0.0);
  } else {
    judder_.initial_angle_deg = common::wrap_degrees(judder_.initial_angle_deg - delta);
  }
  cache_.clear();
  cache_order_.clear();
  judder_cache_.clear();
  return judder_.initial_angle_deg;
}

} // namespace closeloop
