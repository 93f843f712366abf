#pragma once
// Runs one stage of the chain into its own folder, or reuses the folder's earlier result.
//
// A stage is called through its typed API (MeshStage::run, JudderStage::run, ...; the spec holds
// the call). Its fingerprint is a hash of: its name, the code version (a hash of the running
// executable), the parameters it runs with (the text its parameters.prm will hold, i.e. its
// resolved Inputs), the contents of every input file it reads and the fingerprints of the stages
// upstream. After the stage succeeded, <folder>/stage.json records the fingerprint, the
// parameters' hash, the elapsed time and the outputs (written atomically, last). On the
// next run a matching fingerprint with every listed output present means "reusing finished stage
// <name> (inputs unchanged)"; anything else reruns the stage, whose command replaces the folder
// as a whole when it has finished (common::OutputFolder). A stage failing throws an error naming
// the stage; its folder keeps the earlier results (if any) with their stage.json, whose
// fingerprint does not match (so that a rerun redoes it), and other stages' folders are
// untouched.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace pipeline {

struct StageSpec {
  std::string name;             ///< e.g. "thermal", "judder (with T-M)"
  std::filesystem::path folder; ///< output folder of the stage (emptied before a rerun)
  /// The stage's resolved parameters (<Stage>::parameters_text of its Inputs, quiet off).
  std::string parameters;
  std::vector<std::filesystem::path> input_files; ///< files whose contents enter the fingerprint
  std::vector<std::string> upstream_fingerprints;
  std::vector<std::string> outputs; ///< paths relative to folder that must exist for reuse
  /// Runs the stage into `folder` (its typed API); quiet: no progress lines.
  std::function<void(bool quiet)> run;
};

struct StageOutcome {
  std::string name;
  std::string fingerprint; ///< 16 hex digits
  bool reused = false;
  double elapsed_s = 0;     ///< wall-clock of this invocation (≈ 0 when reused)
  double run_elapsed_s = 0; ///< wall-clock of the run that produced the outputs
};

class StageRunner {
public:
  /// force: rerun every stage regardless of fingerprints. log: progress lines.
  StageRunner(std::string code_version, bool force, std::ostream& log);

  /// Runs or reuses spec. Throws common::InputError / common::NumericalError whose message
  /// starts with "stage '<name>' failed: " for a failing stage (exceptions or non-zero status).
  StageOutcome run(const StageSpec& spec);

  /// The fingerprint spec would have (no side effects).
  std::string fingerprint(const StageSpec& spec) const;

  /// quiet: each stage runs quietly (not part of the fingerprint: a quiet run reuses the stages
  /// of a talkative one) and the runner's own lines are not written.
  void set_quiet(bool quiet) { quiet_ = quiet; }

private:
  std::string code_version_;
  bool force_;
  bool quiet_ = false;
  std::ostream& log_;
};

/// 64-bit FNV-1a of a byte string, as 16 hex digits (stable across runs and machines).
std::string hash_hex(const std::string& bytes);
/// Contents hash of a file; InputError naming the file if it cannot be read.
std::string file_hash(const std::filesystem::path& file);
/// Hash of the running executable (/proc/self/exe), computed once: any rebuild changes it.
const std::string& executable_version();

} // namespace pipeline
