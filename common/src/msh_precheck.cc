#include "common/msh_precheck.h"

#include "common/errors.h"
#include "common/file_input_checks.h"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_set>
#include <vector>

namespace common {

namespace {

// The file as deal.II's operator>> sees it: whitespace-separated tokens, each with its line.
class Tokens {
public:
  Tokens(const std::string& text, std::string name)
      : text_(text)
      , name_(std::move(name)) {}

  const std::string& name() const { return name_; }
  std::size_t line() const { return line_; }

  // The next token; InputError at the end of the file, saying where we were.
  std::string next(const std::string& expected) {
    std::string t;
    if (!read(t))
      throw InputError(cat(name_, ":", line_, ": the file ends where ", expected, " is expected",
                           section_.empty() ? "" : " (in " + section_ + ")",
                           "; the file is incomplete (cut short?)"));
    return t;
  }
  bool at_end() {
    skip_blanks();
    return pos_ >= text_.size();
  }
  // Tokens left (an upper bound for any count still to be read).
  std::size_t remaining_upper_bound() const { return (text_.size() - pos_) / 2 + 1; }

  void expect(const std::string& word) {
    const std::string t = next("'" + word + "'");
    if (t != word)
      throw InputError(cat(name_, ":", line_, ": found '", shorten(t), "' where '", word,
                           "' is expected", in_section()));
  }

  // The tokens of the next line that holds any (blank lines skipped; deal.II's operator>> reads
  // across lines, Gmsh writes one node's tag or coordinates per line). line() is then that line;
  // cut_by_end() says whether the file ends on it, without a newline.
  std::vector<std::string> next_line(const std::string& expected) {
    std::vector<std::string> v{next(expected)};
    for (;;) {
      while (pos_ < text_.size() && text_[pos_] != '\n' &&
             std::isspace(static_cast<unsigned char>(text_[pos_])))
        ++pos_;
      if (pos_ >= text_.size() || text_[pos_] == '\n')
        return v;
      v.emplace_back();
      read(v.back());
    }
  }
  bool cut_by_end() const { return pos_ >= text_.size(); }

  long long integer(const std::string& what, long long lo, long long hi) {
    return integer(next(what), what, lo, hi);
  }
  long long integer(const std::string& t, const std::string& what, long long lo, long long hi) {
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (end == t.c_str() || end != t.c_str() + t.size() || errno == ERANGE)
      throw InputError(cat(name_, ":", line_, ": ", what, ": '", shorten(t), "' is not an integer",
                           in_section()));
    if (v < lo || v > hi)
      throw InputError(cat(name_, ":", line_, ": ", what, " = ", v, " outside [", lo, ", ", hi, "]",
                           in_section()));
    return v;
  }
  // A count of items that each take at least `tokens_per_item` further tokens.
  std::size_t count(const std::string& what, std::size_t tokens_per_item) {
    const long long n = integer(what, 0, INT_MAX);
    if (static_cast<std::size_t>(n) * tokens_per_item > remaining_upper_bound())
      throw InputError(cat(name_, ":", line_, ": ", what, " = ", n,
                           " but the rest of the file is too short to hold them", in_section(),
                           "; the file is incomplete (cut short?) or the count is wrong"));
    return static_cast<std::size_t>(n);
  }
  double real(const std::string& what) { return real(next(what), what); }
  double real(const std::string& t, const std::string& what) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    // Decimal notation only: strtod also reads "0x1p3" and "infinity"; deal.II's operator>>
    // reads "0x1p3" as 0, stops at the 'x' and fails on the next number (and on every later one).
    if (end == t.c_str() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v) ||
        t.find_first_not_of("0123456789+-.eE") != std::string::npos)
      throw InputError(cat(name_, ":", line_, ": ", what, ": '", shorten(t),
                           "' is not a finite number", in_section()));
    return v;
  }
  // Skips tokens up to and including `end_marker` (what deal.II does with sections it ignores).
  void skip_section(const std::string& end_marker) {
    std::string t;
    while (read(t))
      if (t == end_marker)
        return;
    throw InputError(cat(name_, ":", line_, ": the file ends inside ", section_, " without '",
                         end_marker, "'; the file is incomplete (cut short?)"));
  }

  void section(std::string s) { section_ = std::move(s); }
  // The section, and a hint if the token just read was cut by the end of the file.
  std::string in_section() const {
    std::string s = section_.empty() ? "" : " (in " + section_ + ")";
    if (pos_ >= text_.size() && !text_.empty() &&
        !std::isspace(static_cast<unsigned char>(text_.back())))
      s += "; the file ends in the middle of it: it is incomplete (cut short?)";
    return s;
  }

  static std::string shorten(const std::string& t) {
    return printable(t.size() > 40 ? t.substr(0, 40) + "..." : t);
  }

private:
  void skip_blanks() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n')
        ++line_;
      ++pos_;
    }
  }
  bool read(std::string& t) {
    skip_blanks();
    if (pos_ >= text_.size())
      return false;
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])))
      ++pos_;
    t.assign(text_, b, pos_ - b);
    return true;
  }

  const std::string& text_;
  std::string name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::string section_;
};

// One node's line: its tag and its three coordinates (MSH 1 and 2: "tag x y z"), or in MSH 4.1,
// where a block lists its tags and then its coordinates, one line each, the tag or the
// coordinates alone; nothing else on the line. deal.II reads the numbers regardless of lines: a
// line short of a coordinate shifted every later number by one, and the file was refused lines
// or blocks later ("node block 9 of 12 brings the node count to 2307, more than the 2304
// declared"), naming neither the line nor the missing coordinate. Returns the tag (0 if none).
long long node_line(Tokens& in, const std::string& node, bool tag, bool coordinates) {
  const std::string expected = tag && coordinates ? "a node tag and 3 coordinates (tag x y z)"
                               : tag              ? "1 node tag"
                                                  : "3 coordinates (x y z)";
  const std::vector<std::string> v = in.next_line(cat(expected, " of ", node));
  const std::size_t n = (tag ? 1 : 0) + (coordinates ? 3 : 0);
  if (v.size() != n) {
    std::string found;
    for (std::size_t i = 0; i < v.size() && i < 6; ++i)
      found += (i ? " " : "") + Tokens::shorten(v[i]);
    const std::string values = cat(v.size(), v.size() == 1 ? " value ('" : " values ('", found,
                                   v.size() > 6 ? " ...')" : "')");
    if (v.size() < n && in.cut_by_end())
      throw InputError(cat(in.name(), ":", in.line(), ": the file ends after ", values,
                           " on the line of ", node, ", where ", expected,
                           " are expected; the file is incomplete (cut short?)"));
    throw InputError(cat(in.name(), ":", in.line(), ": the line of ", node, " holds ", values,
                         "; expected ", expected, in.in_section()));
  }
  const long long t =
      tag ? in.integer(v[0], node + ": tag", tag && coordinates ? 0 : 1, INT_MAX) : 0;
  if (coordinates)
    for (std::size_t i = 0; i < 3; ++i)
      (void)in.real(v[n - 3 + i], cat(node, tag ? cat(" (tag ", t, ")") : "", ": ", "xyz"[i]));
  return t;
}

constexpr long long max_id = 254; // deal.II: 255 is the invalid material / internal-face id

MshSummary finish(const MshSummary& s, const std::string& name) {
  if (s.n_hexahedra == 0)
    throw InputError(name + ": no hexahedra (element type 5): not a volume mesh");
  return s;
}

// Formats 1 ($NOD ... $ENDELM, what deal.II's GridOut writes) and 2.x: one node list and one
// element list, read by deal.II exactly as parsed here.
void check_legacy(Tokens& in, int version, MshSummary& s) {
  const std::string& name = in.name();
  const bool v1 = version == 1;
  in.section(v1 ? "$NOD" : "$Nodes");
  std::unordered_set<long long> nodes;
  const std::size_t n_nodes = in.count("number of nodes", 4);
  nodes.reserve(n_nodes);
  for (std::size_t k = 0; k < n_nodes; ++k) {
    const long long tag = node_line(in, cat("node ", k + 1, " of ", n_nodes), true, true);
    if (!nodes.insert(tag).second)
      throw InputError(cat(name, ":", in.line(), ": node tag ", tag, " appears twice"));
  }
  in.expect(v1 ? "$ENDNOD" : "$EndNodes");
  s.n_nodes = n_nodes;
  in.section("");
  in.expect(v1 ? "$ELM" : "$Elements");
  in.section(v1 ? "$ELM" : "$Elements");
  const std::size_t n_elements = in.count("number of elements", 3);
  for (std::size_t k = 0; k < n_elements; ++k) {
    const long long element = in.integer(cat("element ", k + 1, ": number"), INT_MIN, INT_MAX);
    const long long type = in.integer(cat("element ", element, ": type"), INT_MIN, INT_MAX);
    int n_vertices = 0;
    switch (type) {
    case 1:
      n_vertices = 2;
      break; // line: a boundary edge
    case 3:
      n_vertices = 4;
      break; // quadrilateral: a boundary face
    case 5:
      n_vertices = 8;
      break; // hexahedron
    case 15:
      n_vertices = 1;
      break; // point
    default:
      throw InputError(cat(name, ":", in.line(), ": element ", element, " has type ", type,
                           "; the thermal stage reads linear hexahedra (5) with quadrilateral "
                           "boundary faces (3), lines (1) and points (15)"));
    }
    long long id = 0;
    if (v1) {
      id = in.integer(cat("element ", element, ": physical id"), 0, max_id);
      (void)in.integer(cat("element ", element, ": elementary id"), INT_MIN, INT_MAX);
      const long long n = in.integer(cat("element ", element, ": number of nodes"), 0, 64);
      if (n != n_vertices)
        throw InputError(cat(name, ":", in.line(), ": element ", element, " of type ", type,
                             " lists ", n, " nodes; that type has ", n_vertices));
    } else {
      const long long n_tags = in.integer(cat("element ", element, ": number of tags"), 0, 64);
      for (long long i = 0; i < n_tags; ++i) {
        const long long tag = in.integer(cat("element ", element, ": tag"), INT_MIN, INT_MAX);
        if (i == 0) {
          if (tag < 0 || tag > max_id)
            throw InputError(cat(name, ":", in.line(), ": element ", element, ": physical tag ",
                                 tag, " outside [0, ", max_id, "]"));
          id = tag;
        }
      }
    }
    long long v[8];
    for (int j = 0; j < n_vertices; ++j) {
      v[j] = in.integer(cat("element ", element, ": node"), INT_MIN, INT_MAX);
      if (!nodes.count(v[j]))
        throw InputError(cat(name, ":", in.line(), ": element ", element, " refers to node ", v[j],
                             ", which is not in ", v1 ? "$NOD" : "$Nodes"));
      for (int i = 0; i < j; ++i)
        if (v[i] == v[j])
          throw InputError(cat(name, ":", in.line(), ": element ", element, " lists node ", v[j],
                               " twice (a degenerate element)"));
    }
    if (type == 5)
      ++s.n_hexahedra, s.material_ids.insert(static_cast<int>(id));
    else if (type == 3)
      ++s.n_quadrilaterals, s.boundary_ids.insert(static_cast<int>(id));
  }
  in.expect(v1 ? "$ENDELM" : "$EndElements");
}

} // namespace

MshSummary check_msh_structure_text(const std::string& text, const std::string& name) {
  Tokens in(text, name);
  MshSummary s;
  bool legacy_version = false;

  // ---- $MeshFormat
  in.section("$MeshFormat");
  {
    const std::string first = in.next("'$MeshFormat'");
    if (first == "$NOD") { // MSH 1.0, as deal.II's GridOut writes it
      check_legacy(in, 1, s);
      return finish(s, name);
    }
    if (first != "$MeshFormat")
      throw InputError(cat(name, ":", in.line(), ": found '", Tokens::shorten(first),
                           "' where '$MeshFormat' is expected: not a Gmsh MSH file (the "
                           "thermal stage reads MSH 4.1 ASCII, as `brake-judder mesh` writes, or "
                           "MSH 2.x / 1.0)"));
    const std::string version = in.next("the format version");
    legacy_version = version == "2" || version == "2.0" || version == "2.1" || version == "2.2";
    if (version != "4.1" && !legacy_version)
      throw InputError(cat(name, ":", in.line(), ": MSH version '", Tokens::shorten(version),
                           "', expected 4.1 (or 2.x; write the mesh with `brake-judder mesh`, or "
                           "`gmsh -format msh41`)"));
    if (in.integer("file type", INT_MIN, INT_MAX) != 0)
      throw InputError(cat(name, ":", in.line(),
                           ": binary MSH file (file type != 0); expected ASCII (file type 0)"));
    if (in.integer("data size", INT_MIN, INT_MAX) != 8)
      throw InputError(cat(name, ":", in.line(), ": data size != 8; expected 8 (double)"));
    in.expect("$EndMeshFormat");
  }

  std::string t = in.next("'$Nodes'");
  if (t == "$PhysicalNames") {
    in.section("$PhysicalNames");
    in.skip_section("$EndPhysicalNames");
    t = in.next("'$Nodes'");
  }

  if (legacy_version) {
    if (t != "$Nodes")
      throw InputError(cat(name, ":", in.line(), ": found '", Tokens::shorten(t),
                           "' where '$Nodes' is expected (an MSH 2 file has no $Entities)"));
    check_legacy(in, 2, s);
    return finish(s, name);
  }

  // ---- $Entities: the physical tag of every entity, per dimension
  std::map<long long, long long> physical[4];
  if (t == "$Entities") {
    in.section("$Entities");
    std::size_t n[4];
    const char* kind[4] = {"points", "curves", "surfaces", "volumes"};
    for (int d = 0; d < 4; ++d)
      n[d] = in.count(cat("number of ", kind[d]), d == 0 ? 5 : 9);
    for (int d = 0; d < 4; ++d)
      for (std::size_t i = 0; i < n[d]; ++i) {
        const std::string what = cat(kind[d], " entity ", i + 1, " of ", n[d]);
        const long long tag = in.integer(what + ": tag", INT_MIN, INT_MAX);
        for (int k = 0; k < (d == 0 ? 3 : 6); ++k)
          (void)in.real(what + ": bounding box");
        const long long n_phys = in.integer(what + ": number of physical tags", 0, INT_MAX);
        if (n_phys > 1)
          throw InputError(cat(name, ":", in.line(), ": ", what, " (tag ", tag, ") has ", n_phys,
                               " physical tags; deal.II reads at most one per entity"));
        long long ph = 0;
        if (n_phys == 1)
          ph = in.integer(what + ": physical tag", 0, max_id);
        if (!physical[d].emplace(tag, ph).second)
          throw InputError(cat(name, ":", in.line(), ": ", kind[d], " entity tag ", tag,
                               " appears twice in $Entities"));
        if (d > 0) {
          const std::size_t n_bound = in.count(what + ": number of bounding entities", 1);
          for (std::size_t j = 0; j < n_bound; ++j)
            (void)in.integer(what + ": bounding entity tag", INT_MIN, INT_MAX);
        }
      }
    in.expect("$EndEntities");
    t = in.next("'$Nodes'");
  }
  if (t == "$PartitionedEntities") {
    in.section("$PartitionedEntities");
    in.skip_section("$EndPartitionedEntities");
    t = in.next("'$Nodes'");
  }
  in.section("");
  if (t != "$Nodes")
    throw InputError(cat(name, ":", in.line(), ": found '", Tokens::shorten(t),
                         "' where '$Nodes' (or $PhysicalNames, $Entities) is expected"));

  // ---- $Nodes
  in.section("$Nodes");
  std::unordered_set<long long> nodes;
  {
    const std::size_t n_blocks = in.count("number of node blocks", 4);
    const std::size_t n_nodes = in.count("number of nodes", 4);
    (void)in.integer("minimum node tag", INT_MIN, INT_MAX);
    (void)in.integer("maximum node tag", INT_MIN, INT_MAX);
    nodes.reserve(n_nodes);
    std::size_t listed = 0;
    for (std::size_t b = 0; b < n_blocks; ++b) {
      const std::string what = cat("node block ", b + 1, " of ", n_blocks);
      (void)in.integer(what + ": entity dimension", 0, 3);
      (void)in.integer(what + ": entity tag", INT_MIN, INT_MAX);
      if (in.integer(what + ": parametric flag", INT_MIN, INT_MAX) != 0)
        throw InputError(cat(name, ":", in.line(), ": ", what,
                             " has parametric coordinates; expected none (parametric = 0)"));
      const std::size_t m = in.count(what + ": number of nodes", 4);
      if (listed + m > n_nodes)
        throw InputError(cat(name, ":", in.line(), ": ", what, " brings the node count to ",
                             listed + m, ", more than the ", n_nodes,
                             " declared in the "
                             "$Nodes header"));
      std::vector<long long> tags(m);
      for (std::size_t k = 0; k < m; ++k) {
        tags[k] = node_line(in, cat("node ", k + 1, " of ", m, " (", what, ")"), true, false);
        if (!nodes.insert(tags[k]).second)
          throw InputError(cat(name, ":", in.line(), ": node tag ", tags[k], " appears twice"));
      }
      for (std::size_t k = 0; k < m; ++k)
        (void)node_line(in, cat("node ", tags[k], " (", what, ")"), false, true);
      listed += m;
    }
    if (listed != n_nodes)
      throw InputError(cat(name, ":", in.line(), ": the node blocks hold ", listed,
                           " nodes, the $Nodes header declares ", n_nodes));
    in.expect("$EndNodes");
    s.n_nodes = n_nodes;
  }

  // ---- $Elements
  in.section("");
  in.expect("$Elements");
  in.section("$Elements");
  {
    const std::size_t n_blocks = in.count("number of element blocks", 4);
    const std::size_t n_elements = in.count("number of elements", 2);
    (void)in.integer("minimum element tag", INT_MIN, INT_MAX);
    (void)in.integer("maximum element tag", INT_MIN, INT_MAX);
    std::size_t listed = 0;
    for (std::size_t b = 0; b < n_blocks; ++b) {
      const std::string what = cat("element block ", b + 1, " of ", n_blocks);
      const long long dim = in.integer(what + ": entity dimension", 0, 3);
      const long long tag = in.integer(what + ": entity tag", INT_MIN, INT_MAX);
      const long long type = in.integer(what + ": element type", INT_MIN, INT_MAX);
      if (!((type == 5 && dim == 3) || (type == 3 && dim == 2)))
        throw InputError(cat(name, ":", in.line(), ": ", what, ": element type ", type, " on a ",
                             dim,
                             "-dimensional entity; the thermal stage reads "
                             "linear hexahedra (type 5) on volumes and quadrilaterals (type 3) "
                             "on surfaces"));
      const int n_vertices = type == 5 ? 8 : 4;
      const std::size_t m = in.count(what + ": number of elements", n_vertices + 1);
      if (listed + m > n_elements)
        throw InputError(cat(name, ":", in.line(), ": ", what, " brings the element count to ",
                             listed + m, ", more than the ", n_elements,
                             " declared in the $Elements header"));
      const auto it = physical[dim].find(tag);
      const long long id = it == physical[dim].end() ? 0 : it->second;
      (type == 5 ? s.material_ids : s.boundary_ids).insert(static_cast<int>(id));
      for (std::size_t k = 0; k < m; ++k) {
        const long long element = in.integer(what + ": element tag", INT_MIN, INT_MAX);
        long long v[8];
        for (int j = 0; j < n_vertices; ++j) {
          v[j] = in.integer(cat("element ", element, ": node tag"), INT_MIN, INT_MAX);
          if (!nodes.count(v[j]))
            throw InputError(cat(name, ":", in.line(), ": element ", element, " refers to node ",
                                 v[j], ", which is not in $Nodes"));
          for (int i = 0; i < j; ++i)
            if (v[i] == v[j])
              throw InputError(cat(name, ":", in.line(), ": element ", element, " lists node ",
                                   v[j], " twice (a degenerate element)"));
        }
      }
      (type == 5 ? s.n_hexahedra : s.n_quadrilaterals) += m;
      listed += m;
    }
    if (listed != n_elements)
      throw InputError(cat(name, ":", in.line(), ": the element blocks hold ", listed,
                           " elements, the $Elements header declares ", n_elements));
    in.expect("$EndElements");
  }
  return finish(s, name);
}

MshSummary check_msh_structure(const std::filesystem::path& file) {
  require_regular_file(file, "mesh file");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError("mesh file '" + file.string() + "' does not exist or cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return check_msh_structure_text(ss.str(), file.string());
}

} // namespace common
