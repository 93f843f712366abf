// common::parse_csv: the reader under every CSV of the project. The first byte chooses the
// options (missing values allowed, minimum row count); the rest is the file.
#include "common/csv_table.h"
#include "fuzz_support.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0)
    return 0;
  common::CsvReadOptions o;
  o.allow_missing = data[0] & 1;
  o.min_rows = (data[0] >> 1) & 3;
  const std::string text = fuzz::text(data + 1, size - 1);
  fuzz::refuse_only_with_input_error([&] {
    const common::CsvTable t = common::parse_csv(text, "fuzz.csv", o);
    fuzz::require(t.rows.size() >= o.min_rows, "fewer rows than min_rows accepted");
    fuzz::require(t.line_of_row.size() == t.rows.size(), "line_of_row size");
    for (const auto& r : t.rows) {
      fuzz::require(r.size() == t.n_columns(), "row with a wrong field count accepted");
      for (double v : r)
        fuzz::require(std::isfinite(v) || (o.allow_missing && std::isnan(v)),
                      "non-finite value accepted");
    }
  });
  return 0;
}
