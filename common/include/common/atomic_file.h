#pragma once
// Atomic file output: a run that fails or is interrupted never leaves a half-written file under
// the final name. Everything is written to "<name>.tmp-<pid>" in the same folder and renamed onto
// the final name only when complete (rename(2) is atomic within one file system). The temporary
// is registered with the interrupt handler (common/interrupt.h), which removes it on SIGINT or
// SIGTERM; stale temporaries of a killed process are removed the next time the same file is
// written.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace common {

/// Writes a file atomically. `writer` fills the stream; if it throws, the temporary file is
/// removed, the final file (if any) is left untouched and the exception propagates. Creates the
/// parent folder if needed. Throws InputError if the folder or file cannot be written, including
/// a write that fails only when the stream is flushed or closed (full disk, file-size limit).
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& writer);

/// For files written by a third-party library that takes a file name (Gmsh, deal.II, VTK):
///   AtomicPath out(final_path); library_write(out.temporary()); out.commit();
/// If commit() is never called (an exception was thrown), the destructor removes the temporary.
class AtomicPath {
public:
  explicit AtomicPath(std::filesystem::path final_path);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;

  /// The temporary name to write to (same folder and extension as the final file).
  const std::filesystem::path& temporary() const { return tmp_; }
  const std::filesystem::path& final_path() const { return final_; }
  /// Renames the temporary onto the final name. Throws InputError if the temporary is missing.
  void commit();

private:
  std::filesystem::path final_;
  std::filesystem::path tmp_;
  bool committed_ = false;
  int slot_ = -1; // interrupt registry
};

} // namespace common
