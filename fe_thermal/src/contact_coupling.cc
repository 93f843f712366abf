#include "fe_thermal/contact_coupling.h"

#include "common/errors.h"
#include "common/mesh_ids.h"
#include "fe_thermal/thermoelastic_solver.h"

#include <algorithm>
#include <optional>

namespace fe_thermal {

using namespace dealii;
// Parameters are the project's own handler (common/parameter_handler.h), not deal.II's.
using common::ParameterHandler;
namespace Patterns = common::Patterns;

void ContactCoupling::declare_parameters(ParameterHandler& prm) {
  prm.enter_subsection("Coupling");
  prm.declare_entry("Mode", "thermo-mechanical", Patterns::Selection("none|thermo-mechanical"),
                    "[-] none: uniform revolution-averaged pad pressure (no T-M feedback); "
                    "thermo-mechanical: the pads are solved against the current deformed faces");
  prm.declare_entry("Update interval", "5", Patterns::Integer(1, 100000),
                    "[steps] Contact pressure recomputed every k thermal steps (T-M mode; "
                    "between updates pbar is scaled with the clamp force). Default 5 (50 ms at "
                    "dt = 10 ms): on the default disc k = 5 and k = 10 give the same 2nd-order "
                    "DTV_T at 6 s within 0.1 % and Tmax within 0.3 C (docs/fe_thermal.md)");
  prm.declare_entry("Pressure grid radii", "16", Patterns::Integer(2, 1000),
                    "[-] Radii of the disc-frame polar grid of the swept pad pressure, from the "
                    "pad's inner to its outer radius");
  prm.declare_entry("Pressure grid angles", "108", Patterns::Integer(8, 10000),
                    "[-] Angles of that grid (and pad positions per revolution by default)");
  prm.declare_entry(
      "Pad position weighting", "uniform", Patterns::Selection("uniform|history"),
      "[-] Weights of the pad positions in the revolution average (thermo-mechanical mode). "
      "uniform: each position by its share of the revolution; the history enters through each "
      "step's mean clamp force and friction power only. history: each position by the clamp "
      "force and friction energy (M_b omega dt from the history's torque_Nm, else mu P_b omega dt) "
      "the stop history had while the pad centre was "
      "at that disc angle, over the whole revolutions from each update (>= 1): the judder's "
      "phase-locked pressure and torque variation then shapes the heat input per disc angle "
      "(docs/fe_thermal-physics.md, 'Pad position weighting'). Default uniform: the one-way "
      "chain and the constant-deceleration stop (which has nothing to weight) are unchanged; "
      "`brake-judder run` uses history for its coupling passes >= 2 (Coupling/Passes)");
  prm.leave_subsection();
}

ContactCoupling::Settings ContactCoupling::from_parameters(ParameterHandler& prm) {
  Settings s;
  prm.enter_subsection("Coupling");
  s.thermo_mechanical = prm.get("Mode") == "thermo-mechanical";
  s.update_interval = prm.get_integer("Update interval");
  s.n_grid_radii = prm.get_integer("Pressure grid radii");
  s.n_grid_angles = prm.get_integer("Pressure grid angles");
  s.history_weighting = prm.get("Pad position weighting") == "history";
  prm.leave_subsection();
  common::require(!s.history_weighting || s.thermo_mechanical,
                  "Coupling/Pad position weighting = history needs Coupling/Mode = "
                  "thermo-mechanical (the uniform band of mode none has no pad positions)");
  return s;
}

ContactCoupling::ContactCoupling(const Settings& settings,
                                 const Triangulation<3>& tria,
                                 MPI_Comm comm,
                                 const SweptPadLoad& sweep_inner,
                                 const SweptPadLoad& sweep_outer,
                                 const StopHistory& history,
                                 double time_step_s)
    : settings_(settings)
    , sweeps_{&sweep_inner, &sweep_outer}
    , history_(history)
    , time_step_s_(time_step_s) {
  const PadContactModel::Geometry& pad = sweep_inner.pad().geometry();
  grid_ = PolarGrid::uniform(pad.inner_radius_m, pad.outer_radius_m, settings_.n_grid_radii,
                             settings_.n_grid_angles);
  std::vector<PolarPoint> points;
  for (const double r : grid_.radii_m)
    for (const double a : grid_.angles_rad)
      points.push_back({r, a});
  const types::boundary_id face_id[2] = {mesh_ids::inboard_friction_face,
                                         mesh_ids::outboard_friction_face};
  const char* face_name[2] = {"inner", "outer"};
  for (unsigned s = 0; s < 2; ++s)
    grid_sampler_.push_back(std::make_unique<FaceSampler>(
        tria, face_id[s], points, comm,
        common::cat("pressure grid of the ", face_name[s],
                    " pad (Brake/Pad inner radius to Pad outer radius)")));
}

ContactCoupling::~ContactCoupling() = default;

void ContactCoupling::update(double t, double F, const ThermoelasticSolver& mechanics) {
  const double away[2] = {-1.0, 1.0}; // axial direction away from the mid-plane per face
  for (unsigned s = 0; s < 2; ++s) {
    if (!settings_.thermo_mechanical) {
      pressure_[s] = SweptPadLoad::uniform(sweeps_[s]->pad(), F, settings_.n_grid_angles);
      heat_pressure_[s] = pressure_[s];
      continue;
    }
    const FaceSampler& sampler = *grid_sampler_[s];
    const std::vector<double> uz =
        sampler.evaluate(mechanics.dof_handler(), mechanics.displacement(), 2);
    Eigen::MatrixXd values(grid_.n_radii(), grid_.n_angles());
    for (std::size_t i = 0; i < grid_.n_radii(); ++i)
      for (std::size_t j = 0; j < grid_.n_angles(); ++j) {
        const std::size_t k = i * grid_.n_angles() + j;
        values(i, j) = away[s] * (sampler.mesh_z(k) + uz[k]);
      }
    std::optional<PadPositionWeights> weights;
    if (settings_.history_weighting) {
      // Both pads sit on the same centre line: one set of weights for both faces.
      const SweptPadLoad::Positions p = sweeps_[s]->positions(grid_);
      const auto [w0, w1] =
          PadPositionWeights::window(history_, t, settings_.update_interval * time_step_s_);
      weights = PadPositionWeights::from_history(history_, w0, w1, p.centre_angles_rad,
                                                 p.gap_minus_rad, p.weights);
      max_heat_deviation_ = std::max(max_heat_deviation_, weights->max_heat_deviation(p.weights));
    }
    const SweptPadLoad::Result r = sweeps_[s]->compute(
        PolarField(grid_, values), F, weights ? &*weights : nullptr, growth_[s].get());
    station_heat_pressure_[s] = r.station_heat_pressure;
    pressure_[s] = r.mean_pressure;
    heat_pressure_[s] = r.heat_pressure;
    min_contact_fraction_ = std::min(min_contact_fraction_, r.min_contact_fraction);
  }
  force_at_update_ = F;
}

void ContactCoupling::enable_pad_growth(const SolidProperties& lining) {
  common::require(settings_.thermo_mechanical,
                  "Pad contact/Pad thermal expansion = true needs Coupling/Mode = "
                  "thermo-mechanical (mode none imposes a uniform band and solves no pad contact "
                  "the growth could enter)");
  for (unsigned s = 0; s < 2; ++s)
    growth_[s] = std::make_unique<PadThermalGrowth>(sweeps_[s]->pad(), lining);
}

void ContactCoupling::add_pad_heat(double pad_factor, double dt) {
  if (!pad_growth_enabled() || !(pad_factor > 0.0))
    return;
  for (unsigned s = 0; s < 2; ++s) {
    const PadContactModel& pad = sweeps_[s]->pad();
    const std::vector<double>& p = station_heat_pressure_[s];
    if (p.size() != pad.n_stations())
      continue; // no update yet
    std::vector<double> q(p.size());
    for (std::size_t j = 0; j < p.size(); ++j)
      q[j] = pad_factor * p[j] * pad.station_radius(j);
    growth_[s]->add_heat(q, dt);
  }
}

void ContactCoupling::prepare_step(unsigned n,
                                   double t,
                                   double F,
                                   const ThermoelasticSolver& mechanics) {
  if (F <= 0)
    return;
  if (!settings_.thermo_mechanical || n % settings_.update_interval == 0)
    update(t, F, mechanics);
}

double ContactCoupling::load_scale(double F) const {
  if (!settings_.thermo_mechanical)
    return F > 0 ? 1.0 : 0.0;
  return (force_at_update_ > 0 && F > 0) ? F / force_at_update_ : 0.0;
}

bool ContactCoupling::needs_mechanics_after(unsigned n) const {
  return settings_.thermo_mechanical && (n + 1) % settings_.update_interval == 0;
}

ContactCoupling::State ContactCoupling::state() const {
  State s;
  s.pressure[0] = pressure_[0];
  s.pressure[1] = pressure_[1];
  s.heat_pressure[0] = heat_pressure_[0];
  s.heat_pressure[1] = heat_pressure_[1];
  s.force_at_update = force_at_update_;
  s.min_contact_fraction = min_contact_fraction_;
  s.max_heat_deviation = max_heat_deviation_;
  for (unsigned p = 0; p < 2; ++p) {
    if (growth_[p])
      s.pad_energy[p] = growth_[p]->energy_per_area();
    s.station_heat_pressure[p] = station_heat_pressure_[p];
  }
  return s;
}

void ContactCoupling::set_state(const State& s) {
  pressure_[0] = s.pressure[0];
  pressure_[1] = s.pressure[1];
  heat_pressure_[0] = s.heat_pressure[0];
  heat_pressure_[1] = s.heat_pressure[1];
  force_at_update_ = s.force_at_update;
  min_contact_fraction_ = s.min_contact_fraction;
  max_heat_deviation_ = s.max_heat_deviation;
  for (unsigned p = 0; p < 2; ++p) {
    station_heat_pressure_[p] = s.station_heat_pressure[p];
    if (growth_[p])
      growth_[p]->set_energy_per_area(s.pad_energy[p]);
  }
}

} // namespace fe_thermal
