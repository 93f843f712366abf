#pragma once
// The output folder of a command, replaced as a whole (docs/architecture.md, "Output folders").
//
//   common::OutputFolder out_folder(cl.value("--output", "results/judder"), "judder");
//   const std::filesystem::path out = out_folder.path(); // write everything here
//   ...
//   out_folder.commit(); // the results replace the old folder
//
// path() is a fresh, empty staging folder "<final>.tmp-<pid>" beside the final folder. commit()
// writes the manifest (".brake-judder-output": the command and every file of the folder) and
// exchanges the staging folder with the final one in one rename (renameat2 RENAME_EXCHANGE; on
// a file system without it, two renames with the interrupt signals held back), then deletes the
// old results. So the final folder always holds one complete set of results, never a mix of old
// and new, never a half-written set; an error or an interruption before commit() leaves the old
// results as they were and removes the staging folder (destructor, interrupt handler).
//
// Replacing a folder deletes what was in it. The constructor therefore refuses (InputError) a
// final folder that exists and holds anything the manifest does not list (a user's files, a
// measured run, another command's results): only an empty folder or one written by a
// brake-judder command is replaced. Under MPI all ranks use rank 0's staging name; rank 0
// creates and commits it (constructor and commit() are collective).
#include <filesystem>
#include <string>
#include <vector>

namespace common {

class OutputFolder {
public:
  static constexpr const char* manifest_name = ".brake-judder-output";

  /// command: the subcommand, recorded in the manifest ("judder", "mesh", ...).
  OutputFolder(std::filesystem::path final_path, std::string command);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The staging folder to write into (exists, empty at construction).
  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  /// Replaces the final folder by the staging folder (see above). Throws InputError if the
  /// rename fails; the old results are then still in place.
  void commit();

  /// Adds files (relative to folder) written into an already committed folder to its manifest,
  /// so that the next run may replace them (the stage record stage.json, written after the
  /// stage's command has committed).
  static void adopt(const std::filesystem::path& folder, const std::vector<std::string>& files);

private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  std::string command_;
  bool root_ = true; // MPI rank 0 (or no MPI)
  bool committed_ = false;
  int slot_ = -1; // interrupt registry
};

/// InputError unless `output` lies outside `input` (not the same folder, not inside it, and not
/// a folder that contains it): e.g. close-loop's --output and the measured run folder, synth's
/// --record and --output. Paths are compared after resolving symbolic links and "..". what names
/// the two options in the message, e.g. "close-loop --output" / "the run folder".
void require_output_outside(const std::filesystem::path& input,
                            const std::filesystem::path& output,
                            const std::string& output_what,
                            const std::string& input_what);

/// One input of a command: how messages name it (the option and/or parameter, e.g. "--mesh
/// (Mesh/File)") and its path (empty: not given, skipped).
struct CommandInput {
  std::string what;
  std::filesystem::path path;
};

/// require_output_outside for every input: InputError, before any work, if the output folder
/// is one of the inputs, contains one (replacing the folder would delete it) or lies inside an
/// input folder. output_what names the output option ("thermal --output").
void require_output_holds_no_input(const std::filesystem::path& output,
                                   const std::string& output_what,
                                   const std::vector<CommandInput>& inputs);

} // namespace common
