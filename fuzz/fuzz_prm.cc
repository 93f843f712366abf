// Parameter files in deal.II's .prm syntax (fuzz_parameters.h).
#include "fuzz_parameters.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::parameter_file(data, size, "fuzz.prm");
  return 0;
}
