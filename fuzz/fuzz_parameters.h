#pragma once
// The parameter-file harnesses (.prm and .json): the judder stage's full parameter set (the
// largest of the project), parsed by common::parse_parameter_text and then interpreted by
// JudderRunParameters::parse and AnalysisOptions (whose checks must refuse with InputError).
#include "common/parameters.h"
#include "fuzz_support.h"
#include "judder/analysis/run_analysis.h"
#include "judder/judder_parameters.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>

namespace fuzz {

inline void parameter_file(const std::uint8_t* data, std::size_t size, const char* name) {
  static const bool init = [] {
    dealii::deal_II_exceptions::disable_abort_on_exception();
    dealii::deal_II_exceptions::suppress_stacktrace_in_exceptions();
    return true;
  }();
  (void)init;
  silence_warnings();
  // A fresh handler per input: no state carries over from one input to the next.
  dealii::ParameterHandler prm;
  judder::JudderRunParameters::declare(prm);
  judder::analysis::AnalysisOptions::declare_parameters(prm);
  refuse_only_with_input_error([&] {
    common::parse_parameter_text(prm, text(data, size), name);
    (void)judder::JudderRunParameters::parse(prm);
    judder::analysis::AnalysisOptions::from_parameters(prm).check();
  });
}

} // namespace fuzz
