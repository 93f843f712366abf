#include "common/output_folder.h"

#include "common/csv_table.h"
#include "common/errors.h"
#include "common/interrupt.h"
#include "common/mpi_session.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace common {

namespace fs = std::filesystem;

namespace {

bool mpi_parallel() {
  return mpi::initialized() && mpi::size() > 1;
}

std::set<std::string> read_manifest(const fs::path& folder) {
  std::set<std::string> files;
  std::ifstream in(folder / OutputFolder::manifest_name);
  std::string line;
  std::getline(in, line); // "brake-judder-output/1 <command>"
  if (line.rfind("brake-judder-output/1", 0) != 0)
    return {};
  while (std::getline(in, line))
    if (!line.empty())
      files.insert(line);
  return files;
}

std::vector<std::string> files_in(const fs::path& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_directory(ec))
      continue;
    const std::string rel = fs::relative(it->path(), folder, ec).generic_string();
    if (rel != OutputFolder::manifest_name)
      out.push_back(rel);
  }
  std::sort(out.begin(), out.end()); // the manifest is a result file too: deterministic
  return out;
}

void write_manifest(const fs::path& folder,
                    const std::string& command,
                    const std::vector<std::string>& files) {
  const fs::path m = folder / OutputFolder::manifest_name;
  const fs::path tmp = folder / (std::string(OutputFolder::manifest_name) + ".tmp");
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << "brake-judder-output/1 " << command << "\n";
    for (const auto& f : files)
      out << f << "\n";
    out.close();
    if (out.fail())
      throw InputError("writing '" + m.string() + "' failed (disk full?)");
  }
  std::error_code ec;
  fs::rename(tmp, m, ec);
  if (ec)
    throw InputError("cannot write '" + m.string() + "': " + ec.message());
}

// The command named in the manifest's first line ("" without a manifest).
std::string manifest_command(const fs::path& folder) {
  std::ifstream in(folder / OutputFolder::manifest_name);
  std::string line;
  std::getline(in, line);
  const std::string tag = "brake-judder-output/1";
  if (line.rfind(tag, 0) != 0)
    return {};
  return trim(line.substr(tag.size()));
}

// Checks that replacing `final` loses nothing brake-judder did not write, and no measured run.
void require_replaceable(const fs::path& final, const std::string& command) {
  std::error_code ec;
  if (!fs::exists(final, ec))
    return;
  if (!fs::is_directory(final, ec))
    throw InputError("output '" + final.string() + "' exists and is not a folder");
  const auto present = files_in(final);
  if (present.empty())
    return;
  // A measured run (run.json + channels.csv, the brake-dyno-run layout) is an input of
  // close-loop, never a result to throw away -- even one `synth` wrote (it carries the manifest):
  // only `synth` may replace a run that `synth` wrote.
  const bool by_synth = manifest_command(final) == "synth";
  if (std::binary_search(present.begin(), present.end(), std::string("run.json")) &&
      std::binary_search(present.begin(), present.end(), std::string("channels.csv")) &&
      !(command == "synth" && by_synth))
    throw InputError("output folder '" + final.string() +
                     "' holds a measured run (run.json, channels.csv" +
                     (by_synth ? ", written by synth" : "") +
                     "): " + (command.empty() ? std::string("a command") : command) +
                     " replaces its output folder as a whole and would delete it; only synth "
                     "may replace a run synth wrote. Choose a new or empty folder for --output");
  // Another command's complete results are results too, not scratch: `judder --output` a
  // folder `mesh` wrote deleted disc.msh with exit 0 (a sixth probe). Only the command that
  // wrote a folder replaces it (a rerun), so a typo in --output loses nothing.
  const std::string owner = manifest_command(final);
  if (!owner.empty() && !command.empty() && owner != command)
    throw InputError("output folder '" + final.string() + "' holds the results of " + owner +
                     " (its " + OutputFolder::manifest_name + " record): " + command +
                     " replaces its output folder as a whole and would delete them; only " + owner +
                     " replaces its own results. Choose a new or empty folder for --output, or "
                     "remove that folder first");
  const auto listed = read_manifest(final);
  std::vector<std::string> foreign;
  for (const auto& f : present)
    if (!listed.count(f))
      foreign.push_back(f);
  if (foreign.empty())
    return;
  std::string names;
  for (std::size_t i = 0; i < foreign.size() && i < 3; ++i)
    names += (i ? ", " : "") + std::string("'") + foreign[i] + "'";
  if (foreign.size() > 3)
    names += common::cat(" and ", foreign.size() - 3, " more");
  throw InputError(
      "output folder '" + final.string() + "' holds files that brake-judder did not write (" +
      names +
      (listed.empty() ? "; no " + std::string(OutputFolder::manifest_name) + " record" : "") +
      "): a run replaces its output folder as a whole and would delete them; choose a new or "
      "empty folder for --output, or move those files");
}

// Exchanges two existing folders atomically; false if the file system cannot.
bool exchange(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  (void)a, (void)b;
  errno = EINVAL;
  return false;
#endif
}

} // namespace

std::string output_folder_command(const fs::path& folder) {
  return manifest_command(folder);
}

fs::path output_folder_argument(const std::string& value, const std::string& what) {
  common::require(!value.empty(), what + ": empty folder name");
  fs::path p(value);
  // "jt/" has the empty filename, "jt/." the filename ".": both name jt itself.
  while (p.has_relative_path() && (p.filename().empty() || p.filename() == ".") &&
         p.parent_path() != p && !p.parent_path().empty())
    p = p.parent_path();
  // "..", "../..": always a folder holding the working directory (refused by OutputFolder with
  // that reason). "jt/..": which folder depends on whether jt is a symbolic link.
  bool only_up = true;
  for (const auto& part : p)
    only_up = only_up && (part == ".." || part.empty());
  if (p.filename() == ".." && !only_up)
    throw InputError(what + " '" + printable(value) +
                     "' ends in '..': the output folder is replaced as a whole, so name it "
                     "directly (e.g. --output results/x)");
  return p;
}

fs::path FolderLock::lock_file_of(const fs::path& folder) {
  return folder.parent_path() / (folder.filename().string() + ".tmp-lock");
}

FolderLock::FolderLock(const fs::path& folder, const std::string& what, const std::string& command)
    : file_(lock_file_of(folder)) {
  std::error_code ec;
  // The folder's parent is created here: a failure is named as such (seventh probe: a parent
  // the user may not create was reported as the lock file's "No such file or directory").
  if (!file_.parent_path().empty() && !fs::create_directories(file_.parent_path(), ec) && ec)
    throw InputError(what + " '" + printable(folder.string()) + "': cannot create its parent '" +
                     printable(file_.parent_path().string()) + "': " + ec.message());
  // A holder removes the file before it lets go: a file opened just before that is no longer
  // the lock file, so after locking, the open file must still be the one at the path.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError(what + " '" + printable(folder.string()) +
                       "': cannot create the lock file '" + printable(file_.string()) +
                       "': " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      if (err != EWOULDBLOCK) { // no flock on this file system: no lock, as before
        ::close(fd);
        return;
      }
      std::string owner(256, '\0');
      const ssize_t n = ::pread(fd, owner.data(), owner.size(), 0);
      ::close(fd);
      owner.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
      owner = trim(owner);
      throw InputError(what + " '" + printable(folder.string()) +
                       "' is in use: another brake-judder process (" +
                       (owner.empty() ? std::string("starting") : printable(owner)) +
                       ") is writing into it; wait until it has finished, or choose another "
                       "folder (two commands into one folder would replace each other's "
                       "results)");
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) != 0 || ::stat(file_.c_str(), &named) != 0 ||
        held.st_ino != named.st_ino || held.st_dev != named.st_dev) {
      ::close(fd); // removed (and maybe recreated) by its previous owner meanwhile
      continue;
    }
    const std::string me = cat("pid ", static_cast<long>(::getpid()), ", ", command);
    if (::ftruncate(fd, 0) == 0)
      (void)!::pwrite(fd, me.data(), me.size(), 0);
    fd_ = fd;
    slot_ = interrupt::register_temporary(file_);
    return;
  }
  throw InputError(what + " '" + printable(folder.string()) + "': cannot take the lock file '" +
                   printable(file_.string()) + "' (it keeps being replaced)");
}

FolderLock::~FolderLock() {
  if (fd_ < 0)
    return;
  // Removed while still held: a process waiting on it then finds another file at the path.
  ::unlink(file_.c_str());
  ::close(fd_);
  interrupt::release_temporary(slot_);
}

// The folder is replaced as a whole by renames, which act on a link itself: through a link the
// results would replace the link (or, when it dangles, fail after the whole run). run and sweep,
// which write into their folder in place, refuse a link too (tenth probe: a loop or a dangling
// link was an internal error of create_directories).
void require_output_not_a_link(const fs::path& folder, const std::string& option) {
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(folder, ec)))
    return;
  const fs::path target = fs::read_symlink(folder, ec);
  // A loop (a -> b -> a) is neither a link to an existing folder nor to a missing one
  // (ninth probe: "to 'loop2', which does not exist" of an existing loop2).
  struct stat st {};
  const bool resolves = ::stat(folder.c_str(), &st) == 0;
  const int err = resolves ? 0 : errno;
  throw InputError(option + " '" + printable(folder.string()) + "' is a symbolic link (to '" +
                   printable(target.string()) + "'" +
                   (resolves       ? std::string()
                    : err == ELOOP ? std::string(", a symbolic-link loop")
                    : err == ENOENT
                        ? std::string(", which does not exist")
                        : ", which cannot be followed: " + std::string(std::strerror(err))) +
                   "): the output folder is replaced as a whole, so name the folder itself "
                   "(or remove the link)");
}

OutputFolder::OutputFolder(fs::path final_path, std::string command)
    : final_(output_folder_argument(final_path.string(), "--output"))
    , command_(std::move(command)) {
  {
    // The working directory (or a folder holding it) cannot be replaced: the process would go on
    // in a deleted folder. "--output ." is the usual way to ask for that.
    std::error_code ec;
    const fs::path here = fs::weakly_canonical(fs::current_path(ec), ec);
    fs::path f = fs::weakly_canonical(fs::absolute(final_, ec), ec).lexically_normal();
    if (f.filename().empty())
      f = f.parent_path();
    const auto rel = here.lexically_relative(f);
    common::require(ec || rel.empty() || *rel.begin() == "..",
                    "--output '" + final_.string() +
                        "' is the working directory or contains it; a command replaces its "
                        "output folder as a whole: give a new folder, e.g. --output results/x");
  }
  {
    // "synth --record" names its option; every other command's folder is its --output.
    const auto at = command_.find(" --");
    require_output_not_a_link(final_, at == std::string::npos ? std::string("--output")
                                                              : command_.substr(at + 1));
  }
  long pid = static_cast<long>(::getpid());
  const bool parallel = mpi_parallel();
  if (parallel) {
    root_ = mpi::rank() == 0;
    pid = mpi::broadcast(pid);
  }
  staging_ = final_.parent_path() / (final_.filename().string() + ".tmp-" + std::to_string(pid));
  if (root_) {
    // Before anything is checked or removed: a second process into this folder stops here.
    lock_ = std::make_unique<FolderLock>(final_, "output folder", command_);
    require_replaceable(final_, command_);
    (void)remove_stale_temporaries_of(final_, /*whole_name=*/true);
    std::error_code ec;
    fs::remove_all(staging_, ec);
    fs::create_directories(staging_, ec);
    if (ec)
      throw InputError("cannot create output folder '" + staging_.string() + "': " + ec.message());
    slot_ = interrupt::register_temporary(staging_);
  }
  if (parallel)
    mpi::barrier();
}

OutputFolder::~OutputFolder() {
  if (root_ && !committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  interrupt::release_temporary(slot_);
}

void OutputFolder::commit() {
  const bool parallel = mpi_parallel();
  if (parallel)
    mpi::barrier();
  if (root_) {
    write_manifest(staging_, command_, files_in(staging_));
    std::error_code ec;
    if (!fs::exists(final_, ec)) {
      fs::rename(staging_, final_, ec);
      if (ec)
        throw InputError("cannot rename '" + staging_.string() + "' to '" + final_.string() +
                         "': " + ec.message());
    } else if (exchange(staging_, final_)) {
      // staging_ now holds the old results (still registered: an interruption removes them).
      fs::remove_all(staging_, ec);
    } else {
      const fs::path old =
          final_.parent_path() / (final_.filename().string() + ".tmp-" +
                                  std::to_string(static_cast<long>(::getpid())) + ".old");
      {
        interrupt::Deferred hold; // the two renames happen together or not at all
        fs::rename(final_, old, ec);
        if (ec)
          throw InputError("cannot replace '" + final_.string() + "': " + ec.message());
        fs::rename(staging_, final_, ec);
        if (ec) {
          std::error_code ec2;
          fs::rename(old, final_, ec2);
          throw InputError("cannot rename '" + staging_.string() + "' to '" + final_.string() +
                           "': " + ec.message());
        }
      }
      fs::remove_all(old, ec);
    }
    committed_ = true;
    interrupt::release_temporary(slot_);
    slot_ = -1;
  }
  committed_ = true;
  if (parallel)
    mpi::barrier();
}

void OutputFolder::adopt(const fs::path& folder, const std::vector<std::string>& files) {
  const std::string command = manifest_command(folder);
  if (command.empty())
    return; // not an output folder of a command: nothing to record
  auto listed = read_manifest(folder);
  for (const auto& f : files)
    listed.insert(f);
  write_manifest(folder, command, {listed.begin(), listed.end()});
}

void require_output_outside(const fs::path& input,
                            const fs::path& output,
                            const std::string& output_what,
                            const std::string& input_what) {
  std::error_code ec;
  auto canonical = [&](const fs::path& p) {
    fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
    if (ec)
      c = fs::absolute(p).lexically_normal();
    c = c.lexically_normal();
    return c.filename().empty() ? c.parent_path() : c; // "run/" -> "run"
  };
  const fs::path in = canonical(input), out = canonical(output);
  const auto inside = [](const fs::path& inner, const fs::path& outer) {
    auto i = inner.begin(), o = outer.begin();
    for (; o != outer.end(); ++o, ++i) {
      if (o->empty() && std::next(o) == outer.end())
        break; // trailing separator
      if (i == inner.end() || *i != *o)
        return false;
    }
    return true;
  };
  if (inside(out, in))
    throw InputError(common::cat(output_what, " '", output.string(), "' is ",
                                 in == out ? "" : "inside ", input_what, " '", input.string(),
                                 "': results would be written into the input; choose a folder "
                                 "outside it"));
  if (inside(in, out))
    throw InputError(common::cat(output_what, " '", output.string(), "' contains ", input_what,
                                 " '", input.string(),
                                 "': the output folder is replaced as a whole and would delete "
                                 "the input; choose a folder outside it"));
}

void require_output_holds_no_input(const fs::path& output,
                                   const std::string& output_what,
                                   const std::vector<CommandInput>& inputs) {
  if (output.empty())
    return;
  for (const auto& in : inputs)
    if (!in.path.empty())
      require_output_outside(in.path, output, output_what, in.what);
}

} // namespace common
