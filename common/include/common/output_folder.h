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
// measured run): only an empty folder or one written by the same brake-judder command is
// replaced (another command's results are refused, naming that command). Two processes never write
// one folder at a time: the constructor takes a FolderLock (below), and a second command into the
// same folder is refused at its start, naming the first one's pid. Under MPI all ranks use rank 0's
// staging name; rank 0 creates and commits it (constructor and commit() are collective).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace common {

/// An output folder as the user named it (--output, --record), in the form the folder code
/// works with: trailing separators and trailing "." components dropped ("jt/", "jt/." and
/// "jt/./" are "jt": the same folder; a symbolic link "ln/." is the link "ln", as "ln/" always
/// was). InputError naming `what` and the value for an empty name and for a name whose last
/// component is ".." after a folder name ("jt/.."): which folder that is depends on symbolic
/// links, and the folder is replaced as a whole, so it must be named directly ("..", "../.."
/// are kept: they hold the working directory, which OutputFolder refuses with that reason). Inner
/// "." and ".." are kept (the safety checks resolve them on the real file system).
std::filesystem::path output_folder_argument(const std::string& value, const std::string& what);

/// Exclusive use of an output folder by one process: flock(2) on "<folder>.tmp-lock" beside it
/// (created if needed; it holds the owner's pid and command, so that a second process can name
/// it). A second FolderLock on the same folder, in any process, throws InputError naming the
/// folder and the owner; sibling folders have their own lock files. The lock ends with the
/// object, or with its process however it ends (the kernel drops flock locks); the file is
/// removed by the destructor and the interrupt handler, and a file left behind by a killed
/// process is reused by the next owner (the ".tmp-" name is one the folder checks accept).
/// A file system without flock support gives no lock (no error).
/// InputError if `folder` is a symbolic link (a loop, dangling or not), naming `option`
/// ("--output", "--record"), the link, its target and why: an output folder is replaced (or, for
/// run and sweep, written) as a whole, and must be named itself.
void require_output_not_a_link(const std::filesystem::path& folder, const std::string& option);

class FolderLock {
public:
  FolderLock(const std::filesystem::path& folder,
             const std::string& what,
             const std::string& command);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  /// "<folder>.tmp-lock".
  static std::filesystem::path lock_file_of(const std::filesystem::path& folder);

private:
  std::filesystem::path file_;
  int fd_ = -1;
  int slot_ = -1; // interrupt registry
};

/// The command named in folder's manifest (OutputFolder::manifest_name: the folder holds that
/// command's complete results); empty if it has none.
std::string output_folder_command(const std::filesystem::path& folder);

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
  std::unique_ptr<FolderLock> lock_; // rank 0: the folder is this process's until destruction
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
