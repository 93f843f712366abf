#pragma once
// Shared helpers of the mesher tests.
#include "common/errors.h"
#include "mesher/disc_geometry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

namespace mesher_test {

namespace fs = std::filesystem;

inline fs::path tmp_dir(const std::string& name) {
  const fs::path d = fs::path(BRAKE_TEST_TMP) / "mesher" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Expects an InputError whose message contains every fragment.
template <typename F>
void expect_input_error(F&& f, std::initializer_list<std::string> fragments) {
  try {
    f();
    FAIL() << "no InputError thrown";
  } catch (const common::InputError& e) {
    const std::string msg = e.what();
    for (const auto& frag : fragments)
      EXPECT_NE(msg.find(frag), std::string::npos)
          << "message '" << msg << "' lacks '" << frag << "'";
  }
}

/// The coarse resolution of meshes/paper-disc-coarse.prm on the default (paper) geometry.
inline mesher::DiscGeometry coarse_geometry() {
  mesher::DiscGeometry g;
  g.n_circ_channel = 1;
  g.n_rad_ring_inside = g.n_rad_ring_outside = 2;
  g.n_rad_neck = g.n_rad_hat_wall = g.n_rad_flange = g.n_rad_mounting = 1;
  g.n_ax_vane = g.n_ax_hat_wall = 1;
  return g;
}

} // namespace mesher_test
