#pragma once
// For the tests of every command that writes CSV tables: tests/python/check_csv_loading.py on its
// output folder (every CSV loads with pandas.read_csv and numpy.genfromtxt without arguments, to
// the same columns, rows and values, and agrees with its sidecar; docs/formats.md).
//
//   const auto c = python_csv_check(out);
//   if (c.available) EXPECT_EQ(c.status, 0) << c.log;
//
// Not available (the test skips that part) only without /usr/bin/python3 with pandas, which
// scripts/install-deps.sh installs.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace test_support {

struct PythonCsvCheck {
  bool available = false;
  int status = -1;
  std::string log;
};

inline bool python_has_pandas() {
  return std::filesystem::exists("/usr/bin/python3") &&
         std::system("/usr/bin/python3 -c 'import pandas' > /dev/null 2>&1") == 0;
}

/// Runs the check on `folder`; `expect` lists tables (relative paths) that must be there.
inline PythonCsvCheck python_csv_check(const std::filesystem::path& folder,
                                       const std::string& expect = "") {
  PythonCsvCheck r;
  if (!python_has_pandas())
    return r;
  r.available = true;
  const std::filesystem::path log = folder.string() + ".csv-check.log";
  const std::string cmd = "PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 '" +
                          std::string(BRAKE_SOURCE_DIR) + "/tests/python/check_csv_loading.py' '" +
                          folder.string() + "'" + (expect.empty() ? "" : " --expect " + expect) +
                          " > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in(log);
  std::ostringstream os;
  os << in.rdbuf();
  r.log = os.str();
  return r;
}

} // namespace test_support
