#pragma once
// Structural check of a Gmsh MSH 4.1 ASCII file before deal.II's GridIn::read_msh(std::istream&)
// sees it.
//
// deal.II 9.4's stream reader trusts the file: the counts it reads size its arrays (a node block
// longer than the declared total writes past the end of the vertex array), an early end of file
// leaves its counters uninitialised and is noticed only in debug builds, an entity dimension
// outside 0..3 indexes past its tag maps, a boundary face naming an unknown node gets the index
// "invalid" and a skipped section ($PhysicalNames) without its end marker loops forever. A file
// cut inside $Nodes therefore ends in SIGSEGV without a message. This check reads the file's
// tokens exactly as deal.II does (whitespace-separated) and verifies everything deal.II relies
// on, so that a file which passes cannot crash or hang the reader. Formats: MSH 4.1 ASCII (what
// `brake-judder mesh` writes), and the flat formats 2.x and 1.0 ($NOD, what deal.II's GridOut
// writes: node list, element list with the physical id of each element, same rules as below).
// For MSH 4.1:
//  - $MeshFormat 4.1, ASCII (file type 0), data size 8; optional $PhysicalNames and
//    $PartitionedEntities closed by their end markers; $Entities with at most one physical tag
//    per entity, no entity tag twice in one dimension, physical tags in [0, 254];
//  - $Nodes: the per-block counts add up to the declared total, node tags in [1, 2^31 - 1] and
//    unique, no parametric coordinates, one line per tag and per node's x y z (finite numbers);
//  - $Elements: entity dimension 0..3, only linear hexahedra (type 5, on volume entities) and
//    quadrilaterals (type 3, on surface entities), the counts add up, every node tag exists, no
//    node twice in one element, at least one hexahedron;
//  - the section end markers ($EndMeshFormat, $EndEntities, $EndNodes, $EndElements).
// Any violation is an InputError naming the file, the line, what was found and what was expected
// (an early end of file says "the file ends ... (cut short?)").
#include <cstddef>
#include <filesystem>
#include <set>
#include <string>

namespace common {

struct MshSummary {
  std::size_t n_nodes = 0;
  std::size_t n_hexahedra = 0;
  std::size_t n_quadrilaterals = 0;
  std::set<int> material_ids; ///< physical tags of the volume entities holding hexahedra
  std::set<int> boundary_ids; ///< physical tags of the surface entities holding quadrilaterals
};

/// Checks the file (see above); returns what it holds. InputError if it cannot be read.
MshSummary check_msh_structure(const std::filesystem::path& file);
/// Same, on the file's text (name is used in messages).
MshSummary check_msh_structure_text(const std::string& text, const std::string& name);

} // namespace common
