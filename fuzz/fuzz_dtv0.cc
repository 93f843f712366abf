// common::FaceRunout::read_csv: the measured cold run-out dtv0.csv (mesher, judder, close-loop).
// An accepted file must interpolate to finite values everywhere.
#include "common/face_runout.h"
#include "fuzz_support.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::silence_warnings();
  const auto file = fuzz::write_file("dtv0.csv", fuzz::text(data, size));
  fuzz::refuse_only_with_input_error([&] {
    const auto r = common::FaceRunout::read_csv(file);
    fuzz::require(r.is_measured(), "accepted file without a measured ring");
    for (double radius : {0.0, 50.0, 95.7, 200.0})
      for (double phi = -30.0; phi < 400.0; phi += 17.3)
        fuzz::require(std::isfinite(r.dtv_um(phi, radius)) &&
                          std::isfinite(r.inner_um(phi, radius)) &&
                          std::isfinite(r.outer_um(phi, radius)),
                      "non-finite run-out from an accepted dtv0.csv");
  });
  return 0;
}
