#pragma once
// Material and boundary ids of the ventilated-disc mesh: the contract between the mesher (which
// writes them as Gmsh physical groups) and the FE stage (which reads them as deal.II material and
// boundary ids). One header for both; tests/common/mesh_ids_test.cc checks that they are unique.
//
// Frame: global cylindrical (r, phi, z) with z along the axis of rotation. The inboard plate is
// the piston side ("inner" face in the measured-run format), the outboard plate the caliper-finger
// side ("outer"). Every boundary face of a generated mesh carries exactly one of these ids.
#include <array>
#include <cstdint>
#include <string_view>

namespace mesh_ids {

// ---- material (volume) ids: the paper's five parts (Section 4.1, Fig. 5)
inline constexpr std::uint8_t hat = 1;            ///< hub / hat with the mounting flange
inline constexpr std::uint8_t neck = 2;           ///< neck joining hat and friction ring
inline constexpr std::uint8_t inboard_plate = 3;  ///< friction plate on the piston side
inline constexpr std::uint8_t outboard_plate = 4; ///< friction plate on the finger side
inline constexpr std::uint8_t vanes = 5;          ///< radial cooling vanes between the plates

// ---- boundary ids
inline constexpr std::uint8_t inboard_friction_face = 10;  ///< swept by the inner (piston) pad
inline constexpr std::uint8_t outboard_friction_face = 11; ///< swept by the outer (finger) pad
inline constexpr std::uint8_t vent_channel_walls = 12;     ///< plate and vane walls in the vents
inline constexpr std::uint8_t outer_rim = 13;              ///< outer cylindrical edge of plates
inline constexpr std::uint8_t plate_inner_edges = 14;      ///< inner cylindrical edges of plates
inline constexpr std::uint8_t hat_neck_surfaces = 15;      ///< air-exposed hat and neck surfaces
inline constexpr std::uint8_t mounting_face = 16;          ///< bolt face on the hub: fixed

struct Named {
  std::uint8_t id;
  std::string_view name;
};

inline constexpr std::array<Named, 5> materials = {{{hat, "hat"},
                                                    {neck, "neck"},
                                                    {inboard_plate, "inboard_plate"},
                                                    {outboard_plate, "outboard_plate"},
                                                    {vanes, "vanes"}}};

inline constexpr std::array<Named, 7> boundaries = {{{inboard_friction_face, "inboard_friction_face"},
                                                     {outboard_friction_face, "outboard_friction_face"},
                                                     {vent_channel_walls, "vent_channel_walls"},
                                                     {outer_rim, "outer_rim"},
                                                     {plate_inner_edges, "plate_inner_edges"},
                                                     {hat_neck_surfaces, "hat_neck_surfaces"},
                                                     {mounting_face, "mounting_face"}}};

} // namespace mesh_ids
