// common::ThermalDtvTable::read: the DTV_T(t, phi) table (brake-judder-dtvT/1), FE -> judder.
#include "common/thermal_dtv_table.h"
#include "fuzz_support.h"

#include <cmath>

// An input with a "@@ meta.json @@" line is a table and its sidecar dtvT_s.meta.json (format,
// radius_mm, angles_deg); one without it is a table without a sidecar (either layout).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto in = fuzz::split_sidecar(fuzz::text(data, size));
  if (in.has_sidecar)
    fuzz::write_file("dtvT_s.meta.json", in.sidecar);
  const auto file = fuzz::write_file(in.has_sidecar ? "dtvT_s.csv" : "dtvT.csv", in.csv);
  fuzz::refuse_only_with_input_error([&] {
    const auto t = common::ThermalDtvTable::read(file);
    for (double time : {-1.0, 0.0, 0.37, 3.0, 1e3})
      for (double phi = -400.0; phi < 800.0; phi += 33.1)
        fuzz::require(std::isfinite(t.value_um(time, phi)) && std::isfinite(t.mean_um(time)),
                      "non-finite DTV_T from an accepted table");
  });
  return 0;
}
