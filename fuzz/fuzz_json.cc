// common::parse_json_strict: the JSON reader under run.json, parameter .json files and the
// stage records. An accepted text must serialise and parse back to the same value.
#include "common/json_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::refuse_only_with_input_error([&] {
    const auto j = common::parse_json_strict(fuzz::text(data, size), "fuzz.json");
    const auto again = common::parse_json_strict(j.dump(), "dump");
    fuzz::require(again == j || j.dump() == again.dump(), "JSON does not round-trip");
  });
  return 0;
}
