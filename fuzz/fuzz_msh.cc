// The thermal stage's mesh input path: common::check_msh_structure_text (the structural
// pre-check), and for a file that passes it, deal.II's GridIn<3>::read_msh(std::istream&) into a
// Triangulation<3>, exactly as fe_thermal reads --mesh. After the pre-check deal.II may still
// refuse a mesh with its own exception (e.g. cells it cannot orient); a crash, hang, leak or
// sanitizer report is a finding.
#include "common/msh_precheck.h"
#include "fuzz_support.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool init = [] {
    dealii::deal_II_exceptions::disable_abort_on_exception();
    dealii::deal_II_exceptions::suppress_stacktrace_in_exceptions();
    return true;
  }();
  (void)init;
  const std::string text = fuzz::text(data, size);
  bool passed = false;
  common::MshSummary s;
  fuzz::refuse_only_with_input_error([&] {
    s = common::check_msh_structure_text(text, "fuzz.msh");
    passed = true;
  });
  if (!passed)
    return 0;
  dealii::Triangulation<3> tria;
  dealii::GridIn<3> in(tria);
  std::istringstream is(text);
  try {
    in.read_msh(is);
  } catch (const std::exception&) {
    return 0; // deal.II's own refusal (thermal_problem.cc turns it into an InputError)
  }
  fuzz::require(tria.n_active_cells() == s.n_hexahedra, "cell count differs from the pre-check");
  return 0;
}
