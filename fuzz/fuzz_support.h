#pragma once
// Shared by the fuzz harnesses (fuzz/README.md).
//
// A harness feeds arbitrary bytes to one reader of the project. The reader may accept them or
// refuse them with common::InputError (a clear message for the user); anything else is a
// finding: a crash, a hang, a leak, a sanitizer report, another exception type (an "internal
// error" for the user) or an accepted input whose result breaks the reader's own guarantees
// (e.g. a non-finite value). fuzz::fail() reports such a result and aborts, which libFuzzer and
// the corpus replay both record as a failure.
#include "common/errors.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

inline void require(bool cond, const std::string& what) {
  if (!cond)
    fail(what);
}

/// Runs f; an InputError is the expected way to refuse an input, every other exception a finding.
template <typename F>
void refuse_only_with_input_error(F&& f) {
  try {
    f();
  } catch (const common::InputError&) {
  } catch (const std::exception& e) {
    fail(std::string("exception other than InputError: ") + e.what());
  } catch (...) {
    fail("unknown exception");
  }
}

/// A private folder for the files a harness writes (tmpfs when available), made once per process
/// and removed at its normal exit (a crash leaves it, with the input that caused it).
inline const std::filesystem::path& scratch() {
  // Never destroyed, so that the removal at exit cannot run after the path's destructor.
  static const std::filesystem::path* dir = [] {
    const std::filesystem::path base =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
    auto* d = new std::filesystem::path(base / ("brake-judder-fuzz-" + std::to_string(::getpid())));
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(*dir, ec);
    });
    return d;
  }();
  return *dir;
}

/// Writes bytes to scratch()/name and returns the path, for a reader that takes a path. The file
/// is created once per name and then rewritten in place (truncated, written at offset 0): no
/// path lookup, stream buffer or close per execution. The reader still opens, stats and reads
/// the file by its path as it does in the stages.
inline std::filesystem::path write_file(const std::string& name, const std::string& bytes) {
  static std::map<std::string, int> open_files;
  const auto p = scratch() / name;
  auto it = open_files.find(name);
  if (it == open_files.end()) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
      fail("cannot create the scratch file " + p.string());
    it = open_files.emplace(name, fd).first;
  }
  const int fd = it->second;
  if (::ftruncate(fd, 0) != 0)
    fail("cannot truncate the scratch file " + p.string());
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ::ssize_t n =
        ::pwrite(fd, bytes.data() + done, bytes.size() - done, static_cast<::off_t>(done));
    if (n <= 0)
      fail("cannot write the scratch file " + p.string());
    done += static_cast<std::size_t>(n);
  }
  return p;
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A table and its sidecar in one input: the bytes before the line "@@ meta.json @@" are the
/// CSV, those after it the sidecar <stem>.meta.json (common/csv_table.h). has_sidecar is false
/// (and sidecar empty) if the input has no such line.
struct TableWithSidecar {
  std::string csv, sidecar;
  bool has_sidecar = false;
};
inline TableWithSidecar split_sidecar(const std::string& input) {
  static const std::string mark = "\n@@ meta.json @@\n";
  const auto k = input.find(mark);
  if (k == std::string::npos)
    return {input, "", false};
  return {input.substr(0, k), input.substr(k + mark.size()), true};
}

/// The readers' warnings go to std::cerr; a fuzz campaign would spend its time printing them.
inline void silence_warnings() {
  static std::ostringstream sink;
  static bool done = false;
  if (!done) {
    std::cerr.rdbuf(sink.rdbuf());
    done = true;
  }
  sink.str("");
}

} // namespace fuzz
