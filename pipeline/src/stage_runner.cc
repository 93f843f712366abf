#include "pipeline/stage_runner.h"

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/output_folder.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace pipeline {

namespace fs = std::filesystem;

namespace {

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add(const char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(p[i]);
      h *= 1099511628211ull;
    }
  }
  // Length-prefixed so that ("ab","c") and ("a","bc") differ.
  void add_field(const std::string& s) {
    const std::uint64_t n = s.size();
    add(reinterpret_cast<const char*>(&n), sizeof n);
    add(s.data(), s.size());
  }
  std::string hex() const {
    std::ostringstream os;
    os << std::hex << std::setw(16) << std::setfill('0') << h;
    return os.str();
  }
};

std::string stream_hash(std::istream& in) {
  Fnv1a f;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    f.add(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return f.hex();
}

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

} // namespace

std::string hash_hex(const std::string& bytes) {
  Fnv1a f;
  f.add(bytes.data(), bytes.size());
  return f.hex();
}

std::string file_hash(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  common::require(in.good(), "cannot read input file '" + file.string() + "'");
  return stream_hash(in);
}

const std::string& executable_version() {
  static const std::string v = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    return in.good() ? "exe-" + stream_hash(in) : std::string("exe-unknown");
  }();
  return v;
}

StageRunner::StageRunner(std::string code_version, bool force, std::ostream& log)
    : code_version_(std::move(code_version))
    , force_(force)
    , log_(log) {}

std::string StageRunner::fingerprint(const StageSpec& s) const {
  Fnv1a f;
  f.add_field("brake-judder-stage/2");
  f.add_field(s.name);
  f.add_field(code_version_);
  f.add_field("parameters:" + s.parameters);
  for (const auto& file : s.input_files)
    f.add_field("file:" + file_hash(file));
  for (const auto& u : s.upstream_fingerprints)
    f.add_field("up:" + u);
  return f.hex();
}

StageOutcome StageRunner::run(const StageSpec& s) {
  StageOutcome o;
  o.name = s.name;
  o.fingerprint = fingerprint(s);
  const fs::path record = s.folder / "stage.json";

  if (!force_ && fs::is_regular_file(record)) {
    try {
      std::ifstream in(record);
      const nlohmann::json j = nlohmann::json::parse(in);
      bool complete = j.at("fingerprint").get<std::string>() == o.fingerprint;
      for (const auto& out : s.outputs)
        complete = complete && fs::exists(s.folder / out);
      if (complete) {
        o.reused = true;
        o.run_elapsed_s = j.value("elapsed_s", 0.0);
        log_ << "[run] reusing finished stage " << s.name
             << " (inputs unchanged): " << s.folder.string() << "\n";
        return o;
      }
      log_ << "[run] stage " << s.name << ": inputs or code changed, rerunning\n";
    } catch (const std::exception&) {
      log_ << "[run] stage " << s.name << ": unreadable stage.json, rerunning\n";
    }
  }

  // The stage's command writes into a fresh staging folder and replaces s.folder only when it
  // has finished (common::OutputFolder): no stale file of an earlier, different run can survive
  // beside the new results, and a failing or interrupted stage leaves the earlier results (and
  // their stage.json, whose fingerprint then no longer matches) as they were.
  log_ << "[run] ---- stage " << s.name << " ----\n" << std::flush;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string prefix = "stage '" + s.name + "' failed: ";
  try {
    s.run(quiet_);
  } catch (const common::InputError& e) {
    throw common::InputError(prefix + e.what());
  } catch (const common::NumericalError& e) {
    throw common::NumericalError(prefix + e.what());
  } catch (const std::exception& e) {
    throw common::NumericalError(prefix + "internal error: " + e.what());
  }
  for (const auto& out : s.outputs)
    if (!fs::exists(s.folder / out))
      throw common::NumericalError(prefix + "expected output '" + (s.folder / out).string() +
                                   "' was not written");
  o.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.run_elapsed_s = o.elapsed_s;

  nlohmann::json j;
  j["format"] = "brake-judder-stage/2";
  j["stage"] = s.name;
  j["fingerprint"] = o.fingerprint;
  j["code_version"] = code_version_;
  j["parameters_hash"] = hash_hex(s.parameters); // the text is the stage's parameters.prm
  nlohmann::json inputs = nlohmann::json::array();
  for (const auto& file : s.input_files)
    inputs.push_back({{"file", file.string()}, {"hash", file_hash(file)}});
  j["input_files"] = inputs;
  j["upstream_fingerprints"] = s.upstream_fingerprints;
  j["outputs"] = s.outputs;
  j["elapsed_s"] = o.elapsed_s;
  j["finished_at"] = now_iso();
  common::write_file_atomically(record, [&](std::ostream& os) {
    os << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });
  common::OutputFolder::adopt(s.folder, {"stage.json"});
  log_ << common::cat("[run] stage ", s.name, " finished in ", o.elapsed_s, " s\n");
  return o;
}

} // namespace pipeline
