#pragma once
// Shared by the pipeline tests (run_test.cc, sweep_test.cc, the probes' tests): the short case
// they use, running a `brake-judder` subcommand into the scratch folder, small file helpers and
// EXPECT_HAS.
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace pipeline_test {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string log;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

inline nlohmann::json json_of(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

/// A folder (or file) in the tests' scratch folder.
inline fs::path folder(const std::string& name) {
  return fs::path(BRAKE_TEST_TMP) / name;
}

/// The scratch folder group/name, emptied (removed and made again).
inline fs::path fresh_folder(const std::string& group, const std::string& name) {
  const fs::path d = folder(group) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// A path single-quoted for the shell command line run_command_line runs.
inline std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

/// A GoogleTest expectation that `text` holds `fragment`, printing both otherwise.
#define EXPECT_HAS(text, fragment)                                                                 \
  EXPECT_NE(std::string(text).find(fragment), std::string::npos)                                   \
      << "'" << (text) << "' lacks '" << (fragment) << "'"

// The coarse disc and a 300 rpm stop (about 1.5 s, 7 revolutions) with a 50 ms FE step: the
// whole chain in well under a minute. Everything else is the default case. `replace` gives
// other values to some of these entries (one entry may be set once: a second --set of it is an
// error), e.g. short_case_args({{"Stop/Initial speed", "1200"}}).
inline std::string
short_case_args(const std::vector<std::pair<std::string, std::string>>& replace = {}) {
  std::vector<std::pair<std::string, std::string>> sets = {
      {"Mesh/Parameter file", std::string(BRAKE_SOURCE_DIR) + "/meshes/paper-disc-coarse.prm"},
      {"Stop/Initial speed", "300"},
      {"Judder/Overrides", "Output/Sample rate=1000"},
      {"Analysis/Overrides", "Analysis/Judder order=2"},
      {"Thermal/Overrides",
       "Time stepping/Time step=0.05 | Time stepping/Output interval=0.05 | Output/ParaView "
       "interval=0.5"}};
  for (const auto& [key, value] : replace) {
    bool found = false;
    for (auto& s : sets)
      if (s.first == key)
        s.second = value, found = true;
    if (!found)
      sets.emplace_back(key, value);
  }
  std::string out;
  for (const auto& [key, value] : sets)
    out += " --set '" + key + "=" + value + "'";
  return out;
}

/// `brake-judder <args>` (a shell command line), stdout and stderr in <scratch>/<log_name>.log.
inline Result run_command_line(const std::string& args, const std::string& log_name) {
  const fs::path log = folder(log_name + ".log");
  fs::create_directories(log.parent_path());
  const std::string cmd =
      std::string(BRAKE_JUDDER_EXE) + " " + args + " > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(log)};
}

/// `brake-judder <subcommand> --output <scratch>/<name> <extra>`, its log in <name>.log.
inline Result
run_subcommand(const std::string& subcommand, const std::string& name, const std::string& extra) {
  return run_command_line(subcommand + " --output '" + folder(name).string() + "'" + extra, name);
}

inline bool python_has_matplotlib() {
  return fs::exists("/usr/bin/python3") &&
         std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
}

} // namespace pipeline_test
