#include "mesher/mesh_stage.h"

#include "common/csv_table.h"
#include "common/dtv0_checks.h"
#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/material_plausibility.h"
#include "common/output_folder.h"
#include "common/text.h"
#include "mesher/disc_geometry.h"
#include "mesher/disc_mesh_builder.h"
#include "mesher/mesh_writers.h"

#include <chrono>
#include <cmath>
#include <iostream>

namespace mesher {

namespace {

void declare_runout_parameters(common::ParameterHandler& prm) {
  prm.enter_subsection("Face run-out");
  prm.declare_entry("Measured run-out file", "", common::Patterns::Anything(),
                    "[-] A dtv0.csv of the measured-run format (angle_deg, radius_mm, inner_um, "
                    "outer_um; one or several radii). A relative path is relative to the "
                    "parameter file's folder. Empty: use the harmonics below (or flat faces).");
  prm.declare_entry("DTV harmonics", "", common::Patterns::Anything(),
                    "[um] DTV0 as 'order:amplitude_um:phase_deg; ...' meaning A cos(n phi - psi), "
                    "split evenly between the faces (paper Eq. 13): '2:45:0' is a 2nd-order "
                    "DTV0 of 90 um peak-to-peak. Empty: none.");
  prm.declare_entry("Inboard face harmonics", "", common::Patterns::Anything(),
                    "[um] Run-out of the inboard (piston-side) face alone, same syntax, positive "
                    "away from the mid-plane. Used with 'Outboard face harmonics'.");
  prm.declare_entry("Outboard face harmonics", "", common::Patterns::Anything(),
                    "[um] Run-out of the outboard (finger-side) face alone, same syntax.");
  prm.leave_subsection();
  prm.enter_subsection("Output");
  prm.declare_entry("Write VTU", "true", common::Patterns::Bool(),
                    "[-] Also write disc.vtu and disc_boundary.vtu for ParaView.");
  prm.leave_subsection();
}

// The Face run-out entries as given (trimmed).
struct RunoutEntries {
  std::string file, dtv, inner, outer;
};
RunoutEntries runout_entries(common::ParameterHandler& prm) {
  prm.enter_subsection("Face run-out");
  RunoutEntries e{common::trim(prm.get("Measured run-out file")),
                  common::trim(prm.get("DTV harmonics")),
                  common::trim(prm.get("Inboard face harmonics")),
                  common::trim(prm.get("Outboard face harmonics"))};
  prm.leave_subsection();
  return e;
}

common::FaceRunout make_runout(common::ParameterHandler& prm,
                               const std::filesystem::path& prm_folder) {
  const auto [file, dtv, inner, outer] = runout_entries(prm);
  const int n_sources = !file.empty() + !dtv.empty() + (!inner.empty() || !outer.empty());
  common::require(n_sources <= 1,
                  "Face run-out: give only one of 'Measured run-out file', 'DTV harmonics' and "
                  "'Inboard/Outboard face harmonics' (found " +
                      std::to_string(n_sources) + ")");
  if (!file.empty()) {
    std::filesystem::path p(file);
    if (p.is_relative() && !prm_folder.empty())
      p = prm_folder / p;
    return common::FaceRunout::read_csv(p);
  }
  if (!dtv.empty())
    return common::FaceRunout::from_dtv_harmonics(
        common::parse_harmonics(dtv, "Face run-out/DTV harmonics"));
  if (!inner.empty() || !outer.empty())
    return common::FaceRunout::from_harmonics(
        common::parse_harmonics(inner, "Face run-out/Inboard face harmonics"),
        common::parse_harmonics(outer, "Face run-out/Outboard face harmonics"));
  return common::FaceRunout();
}

// The run-out as messages name it: the setting it came from and its value.
std::string runout_name(const MeshStage::Inputs& in,
                        common::ParameterHandler& prm,
                        const std::filesystem::path& prm_folder) {
  const auto [file, dtv, inner, outer] = runout_entries(prm);
  if (!file.empty()) {
    if (in.dtv0 && !in.dtv0->origin.empty())
      return common::printable(in.dtv0->origin);
    std::filesystem::path p(file);
    if (p.is_relative() && !prm_folder.empty())
      p = prm_folder / p;
    return in.dtv0 ? "--dtv '" + common::printable(p.string()) + "'"
                   : "Face run-out/Measured run-out file = '" + common::printable(p.string()) + "'";
  }
  if (!dtv.empty())
    return "Face run-out/DTV harmonics = " + common::shown_value(dtv);
  return "Face run-out/Inboard face harmonics = " + common::shown_value(inner) +
         ", Outboard face harmonics = " + common::shown_value(outer);
}

// A run-out no brake disc has, or a measured one in another unit (sixth probe: 20 mm of DTV0 on
// a 22 mm disc meshed without a word). The bounds are judder's and close-loop's
// (common/dtv0_checks.h): beyond 1000 um peak-to-peak an error, a measured DTV0 below what a
// gauge resolves or radii off the pads' ring a warning (legal: the faces are meshed as given).
void check_runout(const common::FaceRunout& runout,
                  const std::string& name,
                  const common::BrakeGeometry& brake) {
  const double pp = common::max_dtv0_peak_to_peak_um(runout);
  const auto radii = runout.radii_mm();
  if (runout.is_measured())
    common::require_plausible_dtv0(
        pp, name,
        radii.size() > 1 ? common::cat(" (inner_um + outer_um over the angles of a ring; the "
                                       "largest of its ",
                                       radii.size(), " radii)")
                         : std::string(" (inner_um + outer_um over the angles of its ring)"),
        "inner_um and outer_um must be in um (nm? a scaled file?)");
  else
    common::require_plausible_dtv0(
        pp, name, "",
        "the amplitudes are in um and half the peak-to-peak ('2:45:0' is 90 um peak-to-peak)");
  // Each face's own run-out too: +-5 mm in phase on both faces (10 mm of lateral run-out, no DTV)
  // bent the friction ring (scaled Jacobian 0.62 for a flat disc's 0.998) without a word
  // (seventh probe). The same bound as DTV0's: no brake disc runs out by a millimetre.
  double face_pp = 0;
  {
    const char* face = "inboard";
    for (const double r : radii.empty() ? std::vector<double>{brake.effective_radius_mm} : radii)
      for (const bool inboard : {true, false}) {
        double lo = 0, hi = 0;
        for (int k = 0; k < 3600; ++k) {
          const double v = inboard ? runout.inner_um(0.1 * k, r) : runout.outer_um(0.1 * k, r);
          lo = k == 0 ? v : std::min(lo, v);
          hi = k == 0 ? v : std::max(hi, v);
        }
        if (hi - lo > face_pp) {
          face_pp = hi - lo;
          face = inboard ? "inboard" : "outboard";
        }
      }
    common::require(face_pp <= common::max_plausible_dtv0_pp_um,
                    common::cat(name, ": the ", face, " face runs out by ", face_pp,
                                " um peak-to-peak, beyond any brake disc's run-out (at most ",
                                common::max_plausible_dtv0_pp_um,
                                " um): the faces' values are in um (a scaled input, or mm?)"));
  }
  // A run-out given that makes no DTV0 ('2:0:0', or a file whose thickness does not vary)
  // meshed without a word (eighth probe), where judder and run warn that nothing excites the
  // judder. Legal (a lateral run-out alone, a flat-face reference mesh): a warning.
  // Printed under --quiet too: they are about the input, not progress.
  if (!runout.is_flat() && pp < 1e-9)
    std::cerr << common::cat(
        "[mesh] warning: ", name, " gives a zero DTV0 (the thickness is the same at every angle",
        face_pp < 1e-9 ? common::cat(", and both faces are flat: the mesh is that of no run-out)")
                       : common::cat("; the faces run out together by ", face_pp,
                                     " um peak-to-peak: lateral run-out only)"),
        ": nothing excites the judder from this disc",
        runout.is_measured() ? " (inner_um + outer_um is the same at every angle of each ring)"
                             : " (leave the Face run-out entries empty for flat faces)",
        "\n");
  if (!runout.is_measured()) {
    // Harmonics in metres (2:4.6e-5:0) meshed flat faces without a word (seventh probe).
    if (const auto w = common::dtv0_resolution_warning(
            pp, name, "",
            "are the amplitudes in m or mm? They are in um, each half its order's peak-to-peak");
        !w.empty())
      std::cerr << "[mesh] warning: " << w << "\n";
    return;
  }
  if (const auto w = common::dtv0_resolution_warning(
          pp, name, radii.size() > 1 ? " (the largest over its radii)" : "");
      !w.empty())
    std::cerr << "[mesh] warning: " << w << "\n";
  if (const auto w = common::dtv0_radii_warning(
          radii, brake.pad_inner_radius_mm, brake.pad_outer_radius_mm, name,
          "the whole friction face takes the run-out of the nearest ring");
      !w.empty())
    std::cerr << "[mesh] warning: " << w << "\n";
}

// The faces are the run-out's linear interpolant between the node angles of each ring: an order
// of the harmonics with fewer than 2 nodes per period in the widest angular division is aliased
// onto a lower one (seventh probe: order 200 on the coarse disc's 72 angles meshed orders 16 and
// 20 of 16 and 6.5 um, its report claiming the run-out exact at the nodes), an error; below 6
// nodes per period the interpolant's amplitude falls short by more than 9 % (sinc^2(pi/6) = 0.91
// for the harmonic's linear interpolant), a warning.
void check_runout_orders(common::ParameterHandler& prm,
                         const DiscGeometry& geometry,
                         const common::FaceRunout& runout,
                         const std::string& runout_name) {
  const auto [file, dtv, inner, outer] = runout_entries(prm);
  const double widest_deg = geometry.widest_angular_division() * 180.0 / M_PI;
  const double aliased_above = 180.0 / widest_deg, coarse_above = 60.0 / widest_deg;
  const std::string resolution = common::cat(
      "the mesh's widest angular division is ", widest_deg,
      " deg (Mesh resolution/Circumferential divisions per vane, per channel, Refinement factor = ",
      geometry.refinement, ")");
  // A measured file declares no orders, but its rings have a spectrum: order 40 of a 1-deg gauge
  // file on the coarse disc was meshed as a spurious order 4 of 6.5 um without a word (eighth
  // probe). A warning, not the harmonics' error: a gauge file carries noise at every order. Its
  // threshold is an amplitude of min_resolved_dtv0_pp_um (0.1 um, a peak-to-peak twice what a
  // gauge resolves): gauge noise of 0.2 um rms on 360 angles stays below it (about 0.05 um at
  // its strongest order), a real order above the mesh's reach does not.
  if (runout.is_measured()) {
    const auto c = runout.strongest_order_above(static_cast<int>(std::floor(aliased_above)));
    if (c.amplitude_um >= common::min_resolved_dtv0_pp_um)
      std::cerr << common::cat(
          "[mesh] warning: ", runout_name, ": the measured run-out has order ", c.order, " of ",
          c.amplitude_um, " um (half its peak-to-peak; the ", c.inboard ? "inboard" : "outboard",
          " face at radius ", c.radius_mm,
          " mm), which has fewer than 2 nodes per period: ", resolution,
          ", enough for orders up to ", std::floor(aliased_above),
          ": the faces carry it aliased onto a lower order; refine the circumferential division "
          "or low-pass the file to orders up to ",
          std::floor(aliased_above), "\n");
    // Within the reach but with fewer than 6 nodes per period: as for harmonics, the
    // interpolant carries it more than 9 % short.
    else if (const auto s =
                 runout.strongest_order_above(static_cast<int>(std::floor(coarse_above)),
                                              static_cast<int>(std::floor(aliased_above)));
             s.amplitude_um >= common::min_resolved_dtv0_pp_um)
      std::cerr << common::cat(
          "[mesh] warning: ", runout_name, ": the measured run-out has order ", s.order, " of ",
          s.amplitude_um, " um (the ", s.inboard ? "inboard" : "outboard", " face at radius ",
          s.radius_mm, " mm), which has ", 360.0 / (s.order * widest_deg),
          " nodes per period in the widest division (", resolution,
          "): the faces' linear interpolant carries it more than 9 % short; 6 nodes per period "
          "or more keep it within 9 %\n");
  }
  for (const auto& [entry, text] :
       {std::pair<const char*, const std::string&>{"DTV harmonics", dtv},
        {"Inboard face harmonics", inner},
        {"Outboard face harmonics", outer}}) {
    if (text.empty())
      continue;
    const std::string name = std::string("Face run-out/") + entry;
    for (const auto& h : common::parse_harmonics(text, name)) {
      if (h.amplitude_um == 0)
        continue;
      common::require(
          h.order <= aliased_above,
          common::cat(name, " = ", common::shown_value(text), ": order ", h.order,
                      " has fewer than 2 nodes per period, ", resolution,
                      ": the faces would carry it aliased onto a lower order; expected orders up "
                      "to ",
                      std::floor(aliased_above), ", or a finer circumferential division"));
      if (h.order > coarse_above)
        std::cerr << common::cat("[mesh] warning: ", name, " = ", common::shown_value(text),
                                 ": order ", h.order, " has ", 360.0 / (h.order * widest_deg),
                                 " nodes per period in the widest division (", resolution,
                                 "): the faces' linear interpolant carries it more than 9 % short; "
                                 "6 nodes per period or more keep it within 9 %\n");
    }
  }
}

} // namespace

// Sixth probe: `mesh --dtv` with --set 'Face run-out/DTV harmonics=2:46:0' meshed the file's
// run-out and recorded the harmonics empty; seventh: a case whose Mesh/Parameter file set DTV
// harmonics = 2:10:0 meshed the case's 2:46:0 without a word.
void require_runout_entries_agree(common::ParameterHandler& prm,
                                  const common::Dtv0Input& d,
                                  const common::ParameterSource& parameters,
                                  const std::string& given_by,
                                  const std::string& remedy_prefix) {
  using S = common::Dtv0Input::Source;
  const auto [file, dtv, inner, outer] = runout_entries(prm);
  std::vector<std::string> conflicts;
  if (!file.empty()) {
    // A relative entry is relative to the parameter file's folder (as make_runout reads it).
    std::filesystem::path p(file);
    if (p.is_relative() && !parameters.file.empty())
      p = parameters.file.parent_path() / p;
    if (d.source != S::file || !common::same_file(p, d.file))
      // Paths whole (printable, not shown_value's 60 bytes): the file name is at their end.
      conflicts.push_back("Face run-out/Measured run-out file = '" + common::printable(file) + "'");
  }
  if (!dtv.empty() && !(d.source == S::harmonics && dtv == common::trim(d.harmonics)))
    conflicts.push_back("Face run-out/DTV harmonics = " + common::shown_value(dtv));
  if (!inner.empty())
    conflicts.push_back("Face run-out/Inboard face harmonics = " + common::shown_value(inner));
  if (!outer.empty())
    conflicts.push_back("Face run-out/Outboard face harmonics = " + common::shown_value(outer));
  if (conflicts.empty())
    return;
  std::string sets;
  for (std::size_t i = 0; i < conflicts.size(); ++i)
    sets += (i == 0 ? "" : i + 1 == conflicts.size() ? " and " : ", ") + conflicts[i];
  const std::string what = d.source == S::file ? "the file's"
                           : d.source == S::harmonics
                               ? common::shown_value(d.harmonics) + " (DTV harmonics)"
                               : "flat (no DTV0)";
  throw common::InputError(given_by + " makes the faces' run-out " + what + ", but " +
                           parameters.describe() + " sets " + sets +
                           ", which it would drop: give the run-out once (" + remedy_prefix + " " +
                           (conflicts.size() > 1 ? "those entries" : "that entry") + ")");
}

void MeshStage::declare_parameters(common::ParameterHandler& prm) {
  DiscGeometry::declare_parameters(prm); // also the shared Brake entries
  declare_runout_parameters(prm);
}

void MeshStage::resolve_parameters(const Inputs& in, common::ParameterHandler& prm) {
  declare_parameters(prm);
  in.brake.write(prm);
  in.parameters.apply(prm);
  common::require_shared_quantities_unchanged(prm, nullptr, &in.brake,
                                              "mesh: " + in.parameters.describe());
  if (in.dtv0) {
    const common::Dtv0Input& d = *in.dtv0;
    require_runout_entries_agree(
        prm, d, in.parameters,
        d.origin.empty() ? std::string("the run-out given to the mesh stage") : d.origin, "drop");
    prm.enter_subsection("Face run-out");
    prm.set("Measured run-out file", d.source == common::Dtv0Input::Source::file
                                         ? std::filesystem::absolute(d.file).string()
                                         : std::string());
    prm.set("DTV harmonics",
            d.source == common::Dtv0Input::Source::harmonics ? d.harmonics : std::string());
    prm.set("Inboard face harmonics", "");
    prm.set("Outboard face harmonics", "");
    prm.leave_subsection();
  }
}

std::string MeshStage::parameters_text(const Inputs& in) {
  common::ParameterHandler prm;
  resolve_parameters(in, prm);
  return common::parameters_as_text(prm);
}

MeshStage::Outputs MeshStage::run(const Inputs& in) {
  common::ParameterHandler prm;
  resolve_parameters(in, prm);

  {
    // The output folder is replaced as a whole: it must not hold an input (it would be deleted).
    prm.enter_subsection("Face run-out");
    std::filesystem::path runout_file(common::trim(prm.get("Measured run-out file")));
    prm.leave_subsection();
    if (!runout_file.empty() && runout_file.is_relative() && !in.parameters.file.empty())
      runout_file = in.parameters.file.parent_path() / runout_file;
    common::require_output_holds_no_input(
        in.output, "mesh --output",
        {{"the parameter file", in.parameters.file},
         {"the run-out file (--dtv / Face run-out/Measured run-out file)", runout_file}});
  }
  // Everything is read and checked before the first output file is written.
  const DiscGeometry geometry = DiscGeometry::from_parameters(prm);
  // The mesh report's mass: the thermal stage's plausibility band of a disc's metal (tenth
  // probe: 7.2, in g/cm^3, gave 0.005 kg without a word).
  if (const std::string w = common::material_plausibility_warning(
          "Disc", "Density", geometry.density,
          "Disc geometry/Density (the mesh report's mass only)");
      !w.empty())
    std::cerr << "[mesh] warning: " << w << "\n";
  const common::FaceRunout runout = make_runout(prm, in.parameters.file.parent_path());
  const std::string shown_runout = runout_name(in, prm, in.parameters.file.parent_path());
  check_runout_orders(prm, geometry, runout, shown_runout);
  check_runout(runout, shown_runout, in.brake);
  prm.enter_subsection("Output");
  const bool write_vtu_files = prm.get_bool("Write VTU");
  prm.leave_subsection();

  // Progress by phase: a fine mesh (Refinement factor 16: 4.7 million cells, ~800 MB of files)
  // takes a minute, which a silent command would spend looking hung.
  const auto t0 = std::chrono::steady_clock::now();
  const auto say = [&](const std::string& what) {
    if (!in.quiet)
      std::cerr << common::cat(
          "[mesh] ", what, " (elapsed ",
          std::round(10 *
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()) /
              10,
          " s)\n");
  };
  say(common::cat("building the hex mesh, up to ", std::round(geometry.max_cells()), " cells"));
  const DiscMesh mesh = build_disc_mesh(geometry, runout);
  say(common::cat(mesh.n_cells(), " hexahedra, ", mesh.n_nodes(), " nodes built; writing disc.msh",
                  write_vtu_files ? ", disc.vtu, disc_boundary.vtu" : ""));
  Outputs o;
  o.report = MeshReport::make(geometry, runout, mesh);
  o.n_cells = mesh.n_cells();
  o.n_nodes = mesh.n_nodes();
  o.n_boundary_faces = mesh.boundary.size();

  common::OutputFolder out_folder(in.output, "mesh");
  const std::filesystem::path out = out_folder.path();
  write_msh(mesh, out / "disc.msh");
  if (write_vtu_files)
    write_vtu(mesh, runout, out / "disc.vtu", out / "disc_boundary.vtu");
  write_face_runout_csv(mesh, out / "face_runout.csv");
  o.report.write_markdown(out / "mesh_report.md");
  o.report.write_json(out / "mesh_report.json");
  common::write_used_parameters(prm, out, "parameters");
  out_folder.commit();
  say("written");
  o.folder = out_folder.final_path();
  o.msh = o.folder / "disc.msh";
  return o;
}

} // namespace mesher
