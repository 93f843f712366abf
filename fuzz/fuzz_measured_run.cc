// closeloop::MeasuredRun::read: a measured run folder (brake-dyno-run/1). The input is the
// folder's three files separated by lines "=====channels.csv" and "=====dtv0.csv"; a part that
// is absent is a small valid default, so that an input of run.json alone fuzzes run.json. An
// accepted run is also put through close-loop's requirements (require_usable_for_close_loop) and
// must give a finite disc angle at every sample.
#include "closeloop/measured_run.h"
#include "closeloop/run_requirements.h"
#include "fuzz_support.h"

#include <cmath>

namespace {
const char* default_channels =
    "time_s,speed_rpm,pressure_bar,torque_Nm,angle_deg\n"
    "0,600,40,500,0\n0.01,599,41,510,36\n0.02,598,42,505,71.9\n0.03,597,41,500,107.8\n"
    "0.04,596,40,495,143.6\n0.05,595,39,500,179.4\n0.06,594,40,505,215.2\n"
    "0.07,593,41,510,250.9\n0.08,592,42,505,286.6\n0.09,591,41,500,322.3\n"
    "0.1,590,40,495,357.9\n0.11,589,39,500,33.5\n0.12,588,40,505,69\n";
const char* default_dtv0 = "angle_deg,radius_mm,inner_um,outer_um\n"
                           "0,95.7,1,1\n45,95.7,2,0\n90,95.7,1,-1\n135,95.7,0,0\n"
                           "180,95.7,1,1\n225,95.7,2,0\n270,95.7,1,-1\n315,95.7,0,0\n";
const std::string sep_channels = "\n=====channels.csv\n";
const std::string sep_dtv0 = "\n=====dtv0.csv\n";
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::silence_warnings();
  std::string all = fuzz::text(data, size);
  std::string run_json = all, channels = default_channels, dtv0 = default_dtv0;
  if (const auto d = all.find(sep_dtv0); d != std::string::npos) {
    dtv0 = all.substr(d + sep_dtv0.size());
    all.resize(d);
    run_json = all;
  }
  if (const auto c = all.find(sep_channels); c != std::string::npos) {
    channels = all.substr(c + sep_channels.size());
    run_json = all.substr(0, c);
  }
  const auto folder = fuzz::scratch() / "run";
  std::filesystem::create_directories(folder);
  fuzz::write_file("run/run.json", run_json);
  fuzz::write_file("run/channels.csv", channels);
  fuzz::write_file("run/dtv0.csv", dtv0);
  fuzz::refuse_only_with_input_error([&] {
    const auto run = closeloop::MeasuredRun::read(folder);
    for (double a : run.disc_angle_deg())
      fuzz::require(std::isfinite(a), "non-finite disc angle from an accepted run");
    fuzz::require(std::isfinite(run.conditions().sample_rate_Hz) &&
                      run.conditions().sample_rate_Hz > 0,
                  "non-finite or non-positive sample rate from an accepted run");
    (void)run.missing_information();
    closeloop::require_usable_for_close_loop(run, folder, 3);
  });
  return 0;
}
