#pragma once
// Up-front checks of the files a user names (a parameter file, --mesh, --history, --dtv, --dtvT,
// --sensors, --without/--with, the files of a run folder, Inputs/DTV0 file, ...): before a stage
// opens one, it must be a regular file after resolving symbolic links. A FIFO would block the
// reader forever (opening it waits for a writer), a directory reads as an empty or cut-short
// file, a device never ends, a symbolic-link loop makes std::filesystem throw its own error: each
// is an InputError naming the option or parameter, the path and what the path is instead.
#include <filesystem>
#include <string>

namespace common {

/// What `path` is, following symbolic links, as a message shows it: "a regular file",
/// "a directory", "a FIFO (named pipe)", "a character device", "a block device", "a socket",
/// or why it cannot be told: "missing", "a symbolic link to a missing file ('target')",
/// "a symbolic-link loop (too many levels of symbolic links)", "not accessible (<reason>)".
std::string describe_file_type(const std::filesystem::path& path);

/// InputError unless `path` is a regular file after resolving symbolic links. `what` names the
/// option or parameter as the user wrote it ("--mesh", "parameter file", "Inputs/DTV0 file");
/// the message reads "<what> '<path>' does not exist" or "<what> '<path>' is a FIFO (named
/// pipe), not a regular file", with the path escaped by common::printable.
void require_regular_file(const std::filesystem::path& path, const std::string& what);

/// Whether `a` and `b` name the same file: the same path once made absolute (relative to the
/// working directory) and symbolic links resolved, or, both existing, the same file (a hard
/// link). Used where a file may be given twice (an option and a parameter entry) and only a
/// different file is a conflict.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

/// InputError unless `path` is a directory after resolving symbolic links (the same wording).
void require_directory(const std::filesystem::path& path, const std::string& what);

} // namespace common
