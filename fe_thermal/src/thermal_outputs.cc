#include "fe_thermal/thermal_outputs.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/mesh_ids.h"
#include "common/parameters.h"
#include "common/stop_conditions.h"
#include "common/thermal_dtv_table.h"
#include "fe_thermal/frictional_heat_flux.h"
#include "fe_thermal/stop_history.h"
#include "fe_thermal/thermal_problem.h"
#include "fe_thermal/thermal_solver.h"
#include "fe_thermal/thermoelastic_solver.h"
#include "fe_thermal/vtu_piece.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>
#include <iostream>
#include <map>

namespace fe_thermal {

namespace {
const char* const default_map_times = "1, 2, 4, 6";
} // namespace

using namespace dealii;
// Parameters are the project's own handler (common/parameter_handler.h), not deal.II's.
using common::ParameterHandler;
namespace Patterns = common::Patterns;
namespace fs = std::filesystem;

namespace {
const types::boundary_id face_id[2] = {mesh_ids::inboard_friction_face,
                                       mesh_ids::outboard_friction_face};
const double away[2] = {-1.0, 1.0}; // axial direction away from the mid-plane per face
const char* face_name[2] = {"inner", "outer"};
// The rig-frame sensors sample a fine ring and interpolate at the angle they see.
constexpr unsigned n_sensor_ring = 720;

// Amplitude of harmonic n of samples on a uniform periodic grid: A_n = (2/N) |sum v e^{-i n phi}|.
double harmonic_amplitude(const std::vector<double>& v, unsigned n) {
  std::complex<double> s = 0;
  for (std::size_t j = 0; j < v.size(); ++j)
    s += v[j] * std::polar(1.0, -double(n) * 2 * M_PI * j / v.size());
  return 2.0 * std::abs(s) / v.size();
}
// Periodic linear interpolation on a uniform ring of samples at phi_j = 2 pi j / N.
double ring_value(const std::vector<double>& v, double phi_rad) {
  const double x = phi_rad / (2 * M_PI) * v.size();
  const double f = std::floor(x);
  const double w = x - f;
  const long n = static_cast<long>(v.size());
  const long i = ((static_cast<long>(f) % n) + n) % n;
  return (1 - w) * v[i] + w * v[(i + 1) % n];
}
std::vector<PolarPoint> ring(double r_m, std::size_t n) {
  std::vector<PolarPoint> p(n);
  for (std::size_t j = 0; j < n; ++j)
    p[j] = {r_m, 2 * M_PI * j / n};
  return p;
}
// Face position away from the mid-plane at the sampler's points [m]: mesh z plus u_z.
std::vector<double>
away_position(const FaceSampler& sampler, unsigned s, const ThermoelasticSolver& mechanics) {
  const std::vector<double> uz =
      sampler.evaluate(mechanics.dof_handler(), mechanics.displacement(), 2);
  std::vector<double> p(uz.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i] = away[s] * (sampler.mesh_z(i) + uz[i]);
  return p;
}
} // namespace

void ThermalOutputs::declare_parameters(ParameterHandler& prm) {
  using Patterns::Double;
  using Patterns::Integer;
  prm.enter_subsection("Output");
  prm.declare_entry("DTV radius", "0", Double(0, 1000),
                    "[mm] Radius of the DTV_T table; 0: R_e (Brake/Effective radius, where the "
                    "judder model's contacts are; paper: 95.7 mm)");
  prm.declare_entry("Angles", "108", Integer(8, 10000),
                    "[-] Uniform disc-frame angles of DTV_T and face displacement (paper: 108 + "
                    "the closing point)");
  prm.declare_entry("Extra radii", "80, 115", Patterns::Anything(),
                    "[mm] Further radii of face_displacement.csv (comma-separated, may be empty)");
  prm.declare_entry("Map times", default_map_times, Patterns::Anything(),
                    "[s] Times of the disc-frame face maps in face_maps.csv (temperature and "
                    "axial displacement of both faces, thickness change; the paper's Figs. 7, 8 "
                    "are at 4 s); each at the nearest output row, skipped if after the End "
                    "time; comma-separated, may be empty");
  prm.declare_entry("Map radii", "66, 72, 78, 84, 90, 93, 95.7, 102, 108, 114, 120, 126",
                    Patterns::Anything(),
                    "[mm] Radii of the face maps (on the friction faces; the maps use the "
                    "Output/Angles disc-frame angles)");
  prm.declare_entry("ParaView interval", "0.1", Double(0, 600),
                    "[s] Interval of the .vtu/.pvtu/.pvd series (0: none; t = 0 and the end "
                    "are always written otherwise; the size of the default run's series: "
                    "docs/fe_thermal.md)");
  prm.declare_entry("ParaView fields",
                    "temperature, displacement, von_mises, heat_flux, contact_pressure, "
                    "mpi_rank, boundary_faces",
                    Patterns::MultipleSelection("temperature|displacement|von_mises|heat_flux|"
                                                "contact_pressure|mpi_rank|boundary_faces"),
                    "[-] Fields of the ParaView series (comma-separated): temperature_C, "
                    "displacement_m, von_mises_Pa (cell), heat_flux_W_m2 and contact_pressure_Pa "
                    "(friction faces), mpi_rank (cell); the cell field material_id (1 hat, 2 "
                    "neck, 3/4 inboard/outboard plate, 5 vanes) is always written. "
                    "boundary_faces: the second series thermal_faces.pvd, the boundary faces "
                    "with the cell field boundary_id (10/11: inboard/outboard friction face, "
                    "common/mesh_ids.h), thickness_change_um and the selected nodal fields. "
                    "Fewer fields, smaller files");
  prm.leave_subsection();

  prm.enter_subsection("Sensors");
  prm.declare_entry("Thermocouple radius", "0", Double(0, 1000),
                    "[mm] Radius of temp_inner_C and temp_outer_C; 0: R_e (Brake/Effective "
                    "radius; the paper's thermocouples are at R_e)");
  prm.declare_entry("Thermocouple rig angle", "0", Double(-360, 360),
                    "[deg] Rig angle from the pad centre line, positive with the surface motion");
  prm.declare_entry("Displacement sensor radii", "80, 95.7, 115", Patterns::Anything(),
                    "[mm] Radii of disp_inner_k_um / disp_outer_k_um, k = 1, 2, ...");
  prm.declare_entry("Displacement sensor rig angle", "90", Double(-360, 360),
                    "[deg] Rig angle of the displacement sensors");
  prm.leave_subsection();
}

ThermalOutputs::Settings ThermalOutputs::from_parameters(ParameterHandler& prm, double t_end) {
  Settings s;
  prm.enter_subsection("Time stepping");
  s.row_interval_s = prm.get_double("Output interval");
  prm.leave_subsection();
  const double r_e_mm = common::BrakeGeometry::parse(prm).effective_radius_mm;
  prm.enter_subsection("Output");
  s.dtv_radius_mm = prm.get_double("DTV radius");
  if (s.dtv_radius_mm == 0)
    s.dtv_radius_mm = r_e_mm;
  s.n_angles = prm.get_integer("Angles");
  s.extra_radii_mm = common::parse_double_list(prm.get("Extra radii"), "Output/Extra radii");
  s.paraview_interval_s = prm.get_double("ParaView interval");
  s.paraview_fields.clear();
  for (const std::string& f : Utilities::split_string_list(prm.get("ParaView fields"), ','))
    s.paraview_fields.insert(f);
  std::vector<double> beyond_end;
  for (const double tm : common::parse_double_list(prm.get("Map times"), "Output/Map times")) {
    common::require(tm >= 0, common::cat("Output/Map times: ", tm, " s; expected times >= 0"));
    if (tm <= t_end * (1 + 1e-12)) // a map after the end of a shortened run is not written
      s.map_times_s.push_back(tm);
    else
      beyond_end.push_back(tm);
  }
  // The default times (the paper's 1, 2, 4, 6 s) are dropped quietly from a shortened run; times
  // the user gave are said.
  if (!beyond_end.empty() && prm.get("Map times") != default_map_times &&
      Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0) {
    std::string list;
    for (const double tm : beyond_end)
      list += (list.empty() ? "" : ", ") + common::cat(tm);
    std::cerr << common::cat("[thermal] warning: Output/Map times ", list,
                             " s lie after the run's end (", t_end,
                             " s, Time stepping/End time): no face map is written for them\n");
  }
  s.map_radii_mm = common::parse_double_list(prm.get("Map radii"), "Output/Map radii");
  prm.leave_subsection();
  prm.enter_subsection("Sensors");
  s.thermocouple_radius_mm = prm.get_double("Thermocouple radius");
  if (s.thermocouple_radius_mm == 0)
    s.thermocouple_radius_mm = r_e_mm;
  s.thermocouple_angle_deg = prm.get_double("Thermocouple rig angle");
  s.displacement_radii_mm = common::parse_double_list(prm.get("Displacement sensor radii"),
                                                      "Sensors/Displacement sensor radii");
  s.displacement_angle_deg = prm.get_double("Displacement sensor rig angle");
  prm.leave_subsection();
  common::require(s.map_times_s.empty() || !s.map_radii_mm.empty(),
                  "Output/Map radii is empty but Output/Map times asks for face maps");
  return s;
}

ThermalOutputs::ThermalOutputs(const Settings& settings,
                               const Triangulation<3>& tria,
                               MPI_Comm comm,
                               const StopHistory& history,
                               const fs::path& folder)
    : settings_(settings)
    , tria_(tria)
    , comm_(comm)
    , history_(history)
    , folder_(folder)
    , root_(Utilities::MPI::this_mpi_process(comm) == 0)
    , ring_sampler_(2)
    , disp_sampler_(2)
    , disp_zero_(2)
    , map_done_(settings.map_times_s.size(), false) {
  const Settings& c = settings_;
  radii_mm_ = {c.dtv_radius_mm};
  radii_mm_.insert(radii_mm_.end(), c.extra_radii_mm.begin(), c.extra_radii_mm.end());
  for (unsigned s = 0; s < 2; ++s) {
    for (const double r : radii_mm_)
      ring_sampler_[s].push_back(std::make_unique<FaceSampler>(
          tria, face_id[s], ring(r * 1e-3, c.n_angles), comm,
          common::cat("Output radius ", r, " mm on the ", face_name[s], " face")));
    tc_sampler_.push_back(std::make_unique<FaceSampler>(
        tria, face_id[s], ring(c.thermocouple_radius_mm * 1e-3, n_sensor_ring), comm,
        common::cat("Sensors/Thermocouple radius on the ", face_name[s], " face")));
    for (const double r : c.displacement_radii_mm)
      disp_sampler_[s].push_back(
          std::make_unique<FaceSampler>(tria, face_id[s], ring(r * 1e-3, n_sensor_ring), comm,
                                        common::cat("Sensors/Displacement sensor radius ", r,
                                                    " mm on the ", face_name[s], " face")));
  }
  if (!c.map_times_s.empty()) {
    std::vector<PolarPoint> map_points;
    for (const double r : c.map_radii_mm) {
      const std::vector<PolarPoint> rp = ring(r * 1e-3, c.n_angles);
      map_points.insert(map_points.end(), rp.begin(), rp.end());
    }
    for (unsigned s = 0; s < 2; ++s)
      map_sampler_.push_back(std::make_unique<FaceSampler>(
          tria, face_id[s], map_points, comm,
          common::cat("Output/Map radii on the ", face_name[s], " face")));
  }
  // The displacement sensors' zero: the cold face position's ring mean (LRO stays in).
  for (unsigned s = 0; s < 2; ++s)
    for (const auto& sampler : disp_sampler_[s]) {
      double mean = 0;
      for (const double z : sampler->mesh_z())
        mean += away[s] * z / sampler->n_points();
      disp_zero_[s].push_back(mean);
    }
}

ThermalOutputs::~ThermalOutputs() = default;

std::vector<double> ThermalOutputs::dtv_angles_deg() const {
  std::vector<double> a(settings_.n_angles);
  for (unsigned j = 0; j < settings_.n_angles; ++j)
    a[j] = 360.0 * j / settings_.n_angles;
  return a;
}

void ThermalOutputs::record_row(double t,
                                const ThermalSolver& thermal,
                                const ThermoelasticSolver& mechanics,
                                double friction_work,
                                double max_flux) {
  const unsigned n_angles = settings_.n_angles;
  // DTV_T and face displacement rings.
  std::vector<double> dtv(n_angles, 0.0);
  for (std::size_t k = 0; k < radii_mm_.size(); ++k) {
    std::vector<double> u[2];
    for (unsigned s = 0; s < 2; ++s) {
      const std::vector<double> uz =
          ring_sampler_[s][k]->evaluate(mechanics.dof_handler(), mechanics.displacement(), 2);
      u[s].resize(n_angles);
      for (unsigned j = 0; j < n_angles; ++j)
        u[s][j] = away[s] * uz[j] * 1e6;
      std::vector<double> row = {t, radii_mm_[k], away[s]};
      row.insert(row.end(), u[s].begin(), u[s].end());
      row.push_back(u[s][0]);
      face_rows_.push_back(row);
    }
    if (k == 0)
      for (unsigned j = 0; j < n_angles; ++j)
        dtv[j] = u[0][j] + u[1][j];
  }
  last_dtv2_ = 2 * harmonic_amplitude(dtv, 2);
  last_mean_ = 0;
  for (const double v : dtv)
    last_mean_ += v / n_angles;
  dtv_rows_.push_back(dtv);
  row_times_.push_back(t);

  // Virtual sensors in the rig frame: a sensor at rig angle theta sees a(t) - theta.
  const double a_deg = history_.angle_deg(t);
  std::vector<double> srow = {t, a_deg - 360.0 * std::floor(a_deg / 360.0)};
  for (unsigned s = 0; s < 2; ++s) {
    const std::vector<double> T =
        tc_sampler_[s]->evaluate(thermal.dof_handler(), thermal.temperature());
    srow.push_back(ring_value(T, (a_deg - settings_.thermocouple_angle_deg) * M_PI / 180));
  }
  for (unsigned s = 0; s < 2; ++s)
    for (std::size_t k = 0; k < disp_sampler_[s].size(); ++k) {
      const std::vector<double> p = away_position(*disp_sampler_[s][k], s, mechanics);
      srow.push_back((ring_value(p, (a_deg - settings_.displacement_angle_deg) * M_PI / 180) -
                      disp_zero_[s][k]) *
                     1e6);
    }
  sensor_rows_.push_back(srow);

  const EnergyBalance& e = thermal.energy();
  energy_rows_.push_back({t, e.heat_in, e.stored, e.convected, e.radiated, e.residual(),
                          thermal.heat_input_rate(), friction_work, max_flux,
                          thermal.min_temperature(), thermal.max_temperature()});

  // Face maps at the output row nearest each requested time.
  for (std::size_t m = 0; m < settings_.map_times_s.size(); ++m) {
    if (map_done_[m] ||
        std::abs(t - settings_.map_times_s[m]) > 0.5 * settings_.row_interval_s * (1 + 1e-9))
      continue;
    map_done_[m] = true;
    map_written_s_.push_back(t);
    std::vector<double> T[2], u[2];
    for (unsigned s = 0; s < 2; ++s) {
      T[s] = map_sampler_[s]->evaluate(thermal.dof_handler(), thermal.temperature());
      u[s] = map_sampler_[s]->evaluate(mechanics.dof_handler(), mechanics.displacement(), 2);
    }
    for (std::size_t k = 0; k < settings_.map_radii_mm.size(); ++k)
      for (unsigned j = 0; j < n_angles; ++j) {
        const std::size_t i = k * n_angles + j;
        const double ui = away[0] * u[0][i] * 1e6, uo = away[1] * u[1][i] * 1e6;
        map_rows_.push_back({t, settings_.map_radii_mm[k], 360.0 * j / n_angles, T[0][i], T[1][i],
                             ui, uo, ui + uo});
      }
  }
}

namespace {
// The .pvd record of a series, written atomically.
void write_pvd(const fs::path& file, const std::vector<std::pair<double, std::string>>& series) {
  common::write_file_atomically(
      file, [&](std::ostream& os) { DataOutBase::write_pvd_record(os, series); });
}

// The faces series has the volume series' times and output numbers: "solution-00010.pvtu" ->
// "faces-00010.pvtu".
std::string faces_record(const std::string& solution_record) {
  return "faces-" + solution_record.substr(std::string("solution-").size());
}
} // namespace

void ThermalOutputs::prepare_paraview(const ThermalSolver& thermal) {
  if (paraview_ready_)
    return;
  paraview_ready_ = true;
  const DoFHandler<3>& dof = thermal.dof_handler();
  const IndexSet& owned = dof.locally_owned_dofs();
  std::map<types::global_dof_index, Point<3>> support;
  DoFTools::map_dofs_to_support_points(MappingQ1<3>(), dof, support);
  std::vector<types::global_dof_index> dofs(dof.get_fe().n_dofs_per_face());
  std::set<types::global_dof_index> seen;
  for (const auto& cell : dof.active_cell_iterators()) {
    if (!cell->is_locally_owned())
      continue;
    for (const auto f : cell->face_indices()) {
      if (!cell->face(f)->at_boundary())
        continue;
      const auto b = cell->face(f)->boundary_id();
      if (b != face_id[0] && b != face_id[1])
        continue;
      const unsigned s = b == face_id[0] ? 0 : 1;
      cell->face(f)->get_dof_indices(dofs);
      for (const auto i : dofs)
        if (owned.is_element(i) && seen.insert(i).second) {
          const Point<3>& x = support.at(i);
          face_dofs_.push_back({i, s, std::hypot(x[0], x[1]), std::atan2(x[1], x[0])});
        }
    }
  }
  volume_piece_ = std::make_unique<VtuPiece>(tria_, VtuPiece::Cells::volume);
  if (settings_.paraview_fields.count("boundary_faces"))
    faces_piece_ = std::make_unique<VtuPiece>(tria_, VtuPiece::Cells::boundary_faces);

  // The thickness change at a friction-face node (r, phi) is u_z away from the mid-plane on
  // its own face plus the same on the opposite face at (r, phi), as in dtvT.csv. The samplers
  // take every rank's points (in rank order) and return the values on every rank.
  if (!settings_.paraview_fields.count("boundary_faces"))
    return;
  const unsigned rank = Utilities::MPI::this_mpi_process(comm_);
  try {
    for (unsigned s = 0; s < 2; ++s) {
      std::vector<double> mine; // r, phi of this rank's nodes on face s
      for (std::size_t k = 0; k < face_dofs_.size(); ++k)
        if (face_dofs_[k].side == s) {
          mine.push_back(face_dofs_[k].r_m);
          mine.push_back(face_dofs_[k].phi_rad);
          thickness_index_[s].push_back(k);
        }
      const std::vector<std::vector<double>> all = Utilities::MPI::all_gather(comm_, mine);
      std::vector<PolarPoint> points;
      for (unsigned r = 0; r < all.size(); ++r) {
        if (r == rank)
          thickness_offset_[s] = points.size();
        for (std::size_t j = 0; j + 1 < all[r].size(); j += 2)
          points.push_back({all[r][j], all[r][j + 1]});
      }
      for (unsigned f = 0; f < 2; ++f)
        thickness_sampler_[s][f] = std::make_unique<FaceSampler>(
            tria_, face_id[f], points, comm_,
            common::cat("thickness_change_um of the ParaView faces series: the ", face_name[f],
                        " face under the ", face_name[s], " face's nodes"));
    }
  } catch (const common::InputError& e) {
    // A mesh whose friction faces do not cover each other: no thickness field (the samplers
    // fail on every rank alike: the point search ends in a reduction).
    for (auto& pair : thickness_sampler_)
      for (auto& sampler : pair)
        sampler.reset();
    if (root_)
      std::cerr << "[thermal] warning: no thickness_change_um in the ParaView faces series: "
                << e.what() << "\n";
  }
}

void ThermalOutputs::write_paraview(unsigned step,
                                    double t,
                                    const ThermalSolver& thermal,
                                    const ThermoelasticSolver& mechanics,
                                    const FrictionalHeatFlux& flux) {
  prepare_paraview(thermal);
  const auto wanted = [&](const char* f) { return settings_.paraview_fields.count(f) > 0; };
  // Nodal surface fields on the temperature dofs: the contact pressure and the frictional flux
  // of the step, from the same FrictionalHeatFlux the solver was loaded with.
  const DoFHandler<3>& dof = thermal.dof_handler();
  const IndexSet& owned = dof.locally_owned_dofs();
  IndexSet relevant;
  DoFTools::extract_locally_relevant_dofs(dof, relevant);
  TrilinosWrappers::MPI::Vector p_owned(owned, comm_), q_owned(owned, comm_);
  for (const FaceDof& d : face_dofs_) {
    p_owned(d.dof) = flux.pressure(d.side, d.r_m, d.phi_rad);
    q_owned(d.dof) = flux.flux(d.side, d.r_m, d.phi_rad);
  }
  p_owned.compress(VectorOperation::insert);
  q_owned.compress(VectorOperation::insert);
  TrilinosWrappers::MPI::Vector p_ghost(owned, relevant, comm_), q_ghost(owned, relevant, comm_);
  p_ghost = p_owned;
  q_ghost = q_owned;
  Vector<float> von_mises, subdomain;
  if (wanted("von_mises"))
    von_mises = mechanics.von_mises_per_cell(thermal.temperature());
  if (wanted("mpi_rank")) {
    subdomain.reinit(tria_.n_active_cells());
    for (const auto& cell : tria_.active_cell_iterators())
      subdomain(cell->active_cell_index()) = cell->subdomain_id();
  }

  // Both series: one piece per rank (solution-NNNNN.RRRR.vtu, faces-NNNNN.RRRR.vtu), the .pvtu
  // records and the .pvd series by rank 0.
  const unsigned n_ranks = Utilities::MPI::n_mpi_processes(comm_);
  const unsigned rank = Utilities::MPI::this_mpi_process(comm_);
  const std::string number = Utilities::int_to_string(step, 5);
  const auto write = [&](const VtuPiece& piece, const std::string& stem) {
    piece.write(folder_ / common::cat(stem, ".", Utilities::int_to_string(rank, 4), ".vtu"), t,
                step);
    if (!root_)
      return;
    std::vector<std::string> pieces;
    for (unsigned r = 0; r < n_ranks; ++r)
      pieces.push_back(common::cat(stem, ".", Utilities::int_to_string(r, 4), ".vtu"));
    piece.write_record(folder_ / (stem + ".pvtu"), pieces);
  };
  const auto add_nodal_fields = [&](VtuPiece& piece) {
    piece.clear_fields();
    if (wanted("temperature"))
      piece.add_point_field("temperature_C", dof, thermal.temperature());
    if (wanted("displacement"))
      piece.add_point_field("displacement_m", mechanics.dof_handler(), mechanics.displacement(), 0,
                            3);
    if (wanted("contact_pressure"))
      piece.add_point_field("contact_pressure_Pa", dof, p_ghost);
    if (wanted("heat_flux"))
      piece.add_point_field("heat_flux_W_m2", dof, q_ghost);
  };

  VtuPiece& volume = *volume_piece_;
  add_nodal_fields(volume);
  if (wanted("von_mises"))
    volume.add_cell_field("von_mises_Pa", von_mises);
  if (wanted("mpi_rank"))
    volume.add_cell_field("mpi_rank", subdomain);
  write(volume, "solution-" + number);
  if (root_) {
    pvd_.emplace_back(t, "solution-" + number + ".pvtu");
    write_pvd(folder_ / "thermal.pvd", pvd_);
  }
  if (!faces_piece_)
    return;

  // The boundary faces with their boundary_id (a Threshold on 10-11 shows the friction faces),
  // the nodal fields, and the thickness change on the friction faces.
  VtuPiece& faces = *faces_piece_;
  add_nodal_fields(faces);
  if (thickness_sampler_[0][0]) {
    TrilinosWrappers::MPI::Vector h_owned(owned, comm_), h_ghost(owned, relevant, comm_);
    for (unsigned s = 0; s < 2; ++s) {
      std::vector<double> u[2];
      for (unsigned f = 0; f < 2; ++f)
        u[f] = thickness_sampler_[s][f]->evaluate(mechanics.dof_handler(), mechanics.displacement(),
                                                  2);
      for (std::size_t j = 0; j < thickness_index_[s].size(); ++j) {
        const std::size_t i = thickness_offset_[s] + j;
        h_owned(face_dofs_[thickness_index_[s][j]].dof) =
            (away[0] * u[0][i] + away[1] * u[1][i]) * 1e6;
      }
    }
    h_owned.compress(VectorOperation::insert);
    h_ghost = h_owned;
    faces.add_point_field("thickness_change_um", dof, h_ghost);
  }
  write(faces, "faces-" + number);
  if (root_) {
    std::vector<std::pair<double, std::string>> faces_pvd;
    for (const auto& [time, record] : pvd_)
      faces_pvd.emplace_back(time, faces_record(record));
    write_pvd(folder_ / "thermal_faces.pvd", faces_pvd);
  }
}

void ThermalOutputs::write_tables(const std::string& coupling, const std::string& history) const {
  if (!root_)
    return;
  const unsigned n_angles = settings_.n_angles;
  std::vector<double> angles(n_angles + 1);
  for (unsigned j = 0; j <= n_angles; ++j)
    angles[j] = 360.0 * j / n_angles;
  std::vector<std::vector<double>> table_rows = dtv_rows_;
  for (auto& row : table_rows)
    row.push_back(row.front());
  const common::ThermalDtvTable table(settings_.dtv_radius_mm, row_times_, angles, table_rows,
                                      "dtvT");
  common::CsvMetadata dtv_meta;
  dtv_meta.properties = {{"coupling", coupling}, {"history", history}};
  table.write(folder_ / "dtvT.csv", dtv_meta);
  std::vector<std::string> header = {"time_s", "radius_mm", "side"};
  for (const double a : angles)
    header.push_back(common::ThermalDtvTable::angle_column_name(a));
  common::CsvMetadata face_meta;
  face_meta.table_format = "brake-judder-face-displacement/1";
  face_meta.description = {
      "axial displacement of each friction face away from the mid-plane [um]",
      "side = -1: inner (piston) face, +1: outer (finger) face; columns: disc-frame angle phi "
      "[deg] (phi_006p500deg = 6.5 deg; exact values in properties.angles_deg), last = closing "
      "point"};
  face_meta.properties["angles_deg"] = angles;
  common::write_csv(folder_ / "face_displacement.csv", header, face_rows_, face_meta);
  std::vector<std::string> sensor_header = {"time_s", "angle_deg", "temp_inner_C", "temp_outer_C"};
  const auto& disp_radii_mm = settings_.displacement_radii_mm;
  for (unsigned s = 0; s < 2; ++s)
    for (std::size_t k = 0; k < disp_radii_mm.size(); ++k)
      sensor_header.push_back(common::cat("disp_", face_name[s], "_", k + 1, "_um"));
  common::CsvMetadata sensor_meta;
  sensor_meta.table_format = "brake-judder-virtual-sensors/1";
  sensor_meta.description = {
      "virtual sensors fixed in the rig frame: a sensor at rig angle theta sees disc angle "
      "a(t) - theta (measured-run format)",
      common::cat("thermocouples: radius ", settings_.thermocouple_radius_mm, " mm, rig angle ",
                  settings_.thermocouple_angle_deg, " deg"),
      common::cat("displacement sensors: rig angle ", settings_.displacement_angle_deg,
                  " deg; face position away from the mid-plane minus its cold ring mean")};
  nlohmann::json positions = nlohmann::json::object();
  for (const char* c : {"temp_inner_C", "temp_outer_C"})
    positions[c] = {{"radius_mm", settings_.thermocouple_radius_mm},
                    {"rig_angle_deg", settings_.thermocouple_angle_deg}};
  for (unsigned s = 0; s < 2; ++s)
    for (std::size_t k = 0; k < disp_radii_mm.size(); ++k)
      positions[common::cat("disp_", face_name[s], "_", k + 1, "_um")] = {
          {"radius_mm", disp_radii_mm[k]}, {"rig_angle_deg", settings_.displacement_angle_deg}};
  sensor_meta.properties["sensor_positions"] = positions;
  common::write_csv(folder_ / "sensors.csv", sensor_header, sensor_rows_, sensor_meta);
  if (!settings_.map_times_s.empty()) {
    common::CsvMetadata map_meta;
    map_meta.table_format = "brake-judder-face-maps/1";
    map_meta.description = {"disc-frame maps of the friction faces at Output/Map times: "
                            "temperature, axial displacement away from the mid-plane (thermal, "
                            "cold run-out excluded), thickness change = inner + outer"};
    common::write_csv(folder_ / "face_maps.csv",
                      {"time_s", "radius_mm", "angle_deg", "temp_inner_C", "temp_outer_C",
                       "u_inner_um", "u_outer_um", "thickness_change_um"},
                      map_rows_, map_meta);
  }
  common::CsvMetadata energy_meta;
  energy_meta.description = {
      "cumulative energies since t = 0; heat_in = stored + convected + radiated + residual",
      "friction_heat_J: eta int mu P_b s omega (R_c,inner + R_c,outer) dt from the history (R_c: "
      "centroid radius of the revolution-averaged pressure)",
      "max_flux_W_m2: largest frictional heat flux on the faces in the step ending at the row; "
      "min/max_temperature_C: extreme nodal temperatures of the disc"};
  common::write_csv(folder_ / "energy.csv",
                    {"time_s", "heat_in_J", "stored_J", "convected_J", "radiated_J", "residual_J",
                     "heat_input_W", "friction_heat_J", "max_flux_W_m2", "min_temperature_C",
                     "max_temperature_C"},
                    energy_rows_, energy_meta);
}

void ThermalOutputs::write_summary(const ThermalRunSummary& s) const {
  if (!root_)
    return;
  nlohmann::json j;
  j["format"] = "brake-judder-thermal-summary/1";
  j["coupling"] = s.coupling;
  j["mesh"] = s.mesh;
  j["history"] = s.history;
  j["n_cells"] = s.n_cells;
  j["n_thermal_dofs"] = s.n_thermal_dofs;
  j["n_mechanical_dofs"] = s.n_mechanical_dofs;
  j["n_mpi_ranks"] = s.n_mpi_ranks;
  j["n_steps"] = s.n_steps;
  j["n_mechanics_solves"] = s.n_mechanics_solves;
  j["n_linear_iterations"] = {{"heat", s.n_heat_iterations},
                              {"mechanics", s.n_mechanics_iterations}};
  j["peak_surface_temperature_C"] = s.peak_surface_temperature_C;
  j["face_heating_estimate"] = {
      {"value_C", s.face_heating_estimate_C},
      {"time_s", s.face_heating_estimate_time_s},
      {"model", "semi-infinite face under the swept ring's mean flux, no cooling"},
      {"disc_mean_value_C", s.disc_mean_heating_estimate_C},
      {"disc_mean_model", "the whole disc's mean temperature at End time, all the heat kept"}};
  j["min_temperature"] = {{"value_C", s.min_temperature_C},
                          {"time_s", s.min_temperature_time_s},
                          {"radius_mm", s.min_temperature_radius_mm},
                          {"z_mm", s.min_temperature_z_mm}};
  j["final_dtv_T_second_order_peak_to_peak_um"] = s.final_dtv_second_order_pp_um;
  j["final_mean_thickness_change_um"] = s.final_mean_thickness_change_um;
  j["heat_partition_disc_share"] = s.heat_partition_disc_share;
  j["min_pad_contact_fraction"] = s.min_pad_contact_fraction;
  j["pad_position_weighting"] = {{"mode", s.pad_position_weighting},
                                 {"max_heat_weight_deviation", s.max_heat_weight_deviation}};
  if (s.pad_thermal_expansion) { // written only when on: the default summary is unchanged
    nlohmann::json pads;
    const char* name[2] = {"inner", "outer"};
    for (unsigned p = 0; p < 2; ++p) {
      const ThermalRunSummary::PadGrowth& g = s.pad_growth[p];
      pads[name[p]] = {{"absorbed_heat_J", g.absorbed_J},
                       {"growth_mean_um", g.mean_um},
                       {"growth_min_um", g.min_um},
                       {"growth_max_um", g.max_um},
                       {"growth_radial_spread_um", g.radial_spread_um},
                       {"growth_circumferential_spread_um", g.circumferential_spread_um},
                       {"growth_non_affine_rms_um", g.non_affine_rms_um},
                       {"growth_non_affine_max_um", g.non_affine_max_um}};
    }
    j["pad_thermal_expansion"] = {
        {"growth_per_energy_um_per_MJ_m2", s.pad_growth_per_energy_um_per_MJ_m2}, {"pads", pads}};
  }
  j["flux_quadrature_correction"] = {{"min", s.min_flux_correction},
                                     {"max", s.max_flux_correction}};
  j["energy_J"] = {{"heat_in", s.heat_in_J},          {"stored", s.stored_J},
                   {"convected", s.convected_J},      {"radiated", s.radiated_J},
                   {"residual", s.energy_residual_J}, {"friction_heat", s.friction_work_J}};
  j["face_map_times_s"] = map_written_s_;
  j["wall_time_s"] = s.wall_time_s;
  j["cpu_time_s"] = s.cpu_time_s;
  j["time_per_phase_s"] = {{"setup", s.setup_s},          {"pad_sweep", s.pad_sweep_s},
                           {"heat_steps", s.heat_s},      {"mechanics", s.mechanics_s},
                           {"output_rows", s.rows_s},     {"paraview", s.paraview_s},
                           {"checkpoint", s.checkpoint_s}};
  j["time_per_setup_phase_s"] = s.setup_phases_s;
  j["resumed_from_time_s"] =
      s.resumed_from_s >= 0 ? nlohmann::json(s.resumed_from_s) : nlohmann::json();
  common::write_file_atomically(folder_ / "summary.json", [&](std::ostream& os) {
    os << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
}

ThermalOutputs::Rows ThermalOutputs::rows() const {
  Rows r;
  r.times = row_times_;
  r.dtv = dtv_rows_;
  r.face = face_rows_;
  r.sensor = sensor_rows_;
  r.energy = energy_rows_;
  r.map = map_rows_;
  r.map_written = map_written_s_;
  r.pvd = pvd_;
  r.last_dtv2 = last_dtv2_;
  r.last_mean = last_mean_;
  return r;
}

void ThermalOutputs::set_rows(const Rows& r) {
  row_times_ = r.times;
  dtv_rows_ = r.dtv;
  face_rows_ = r.face;
  sensor_rows_ = r.sensor;
  energy_rows_ = r.energy;
  map_rows_ = r.map;
  map_written_s_ = r.map_written;
  pvd_ = r.pvd;
  last_dtv2_ = r.last_dtv2;
  last_mean_ = r.last_mean;
  for (std::size_t m = 0; m < settings_.map_times_s.size(); ++m)
    for (const double tw : map_written_s_)
      if (std::abs(tw - settings_.map_times_s[m]) <= 0.5 * settings_.row_interval_s * (1 + 1e-9))
        map_done_[m] = true;
}

std::vector<std::string> ThermalOutputs::written_files() const {
  std::vector<std::string> files;
  const unsigned n_ranks = Utilities::MPI::n_mpi_processes(comm_);
  for (const auto& [t, pvtu] : pvd_) {
    files.push_back(pvtu);
    const std::string stem = pvtu.substr(0, pvtu.size() - 5);
    for (unsigned r = 0; r < n_ranks; ++r)
      files.push_back(common::cat(stem, ".", Utilities::int_to_string(r, 4), ".vtu"));
    if (settings_.paraview_fields.count("boundary_faces")) {
      const std::string faces = faces_record(pvtu);
      files.push_back(faces);
      const std::string faces_stem = faces.substr(0, faces.size() - 5);
      for (unsigned r = 0; r < n_ranks; ++r)
        files.push_back(common::cat(faces_stem, ".", Utilities::int_to_string(r, 4), ".vtu"));
    }
  }
  return files;
}

} // namespace fe_thermal
