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
#include <sstream>
#include <string>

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

/// A private folder for the files a harness writes (tmpfs when available), made once per process.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
    const auto d = base / ("brake-judder-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes bytes to scratch()/name and returns the path.
inline std::filesystem::path write_file(const std::string& name, const std::string& bytes) {
  const auto p = scratch() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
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
