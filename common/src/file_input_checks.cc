#include "common/file_input_checks.h"

#include "common/errors.h"

#include <cerrno>
#include <cstring>

#include <sys/stat.h>
#include <unistd.h>

namespace common {

namespace {

enum class Kind { regular, directory, other, missing, unknown };

// stat(2) rather than std::filesystem::status: the latter throws on a link loop and cannot tell
// a dangling link from a missing name without a second call either.
Kind kind_of(const std::filesystem::path& path, std::string& text) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ELOOP) {
      text = "a symbolic-link loop (too many levels of symbolic links)";
      return Kind::unknown;
    }
    if (err == ENOENT || err == ENOTDIR) {
      struct stat lst {};
      if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) {
        std::error_code ec;
        const auto target = std::filesystem::read_symlink(path, ec);
        text = "a symbolic link to a missing file" +
               (ec ? std::string() : " ('" + printable(target.string()) + "')");
        return Kind::unknown;
      }
      text = "missing";
      return Kind::missing;
    }
    text = std::string("not accessible (") + std::strerror(err) + ")";
    return Kind::unknown;
  }
  if (S_ISREG(st.st_mode)) {
    text = "a regular file";
    return Kind::regular;
  }
  if (S_ISDIR(st.st_mode)) {
    text = "a directory";
    return Kind::directory;
  }
  if (S_ISFIFO(st.st_mode))
    text = "a FIFO (named pipe)";
  else if (S_ISCHR(st.st_mode))
    text = "a character device";
  else if (S_ISBLK(st.st_mode))
    text = "a block device";
  else if (S_ISSOCK(st.st_mode))
    text = "a socket";
  else
    text = "not a regular file";
  return Kind::other;
}

std::string named(const std::filesystem::path& path, const std::string& what) {
  return what + " '" + printable(path.string()) + "'";
}

} // namespace

std::string describe_file_type(const std::filesystem::path& path) {
  std::string text;
  (void)kind_of(path, text);
  return text;
}

void require_regular_file(const std::filesystem::path& path, const std::string& what) {
  if (path.empty())
    throw InputError(what + ": empty file name");
  std::string text;
  switch (kind_of(path, text)) {
  case Kind::regular:
    return;
  case Kind::missing:
    throw InputError(named(path, what) + " does not exist");
  case Kind::directory:
  case Kind::other:
    throw InputError(named(path, what) + " is " + text + ", not a regular file");
  case Kind::unknown:
    throw InputError(named(path, what) + " cannot be read: it is " + text);
  }
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto resolved = [&ec](const fs::path& p) {
    fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? fs::absolute(p).lexically_normal() : c.lexically_normal();
  };
  if (resolved(a) == resolved(b))
    return true;
  const bool equivalent = fs::equivalent(a, b, ec);
  return !ec && equivalent;
}

void require_directory(const std::filesystem::path& path, const std::string& what) {
  if (path.empty())
    throw InputError(what + ": empty folder name");
  std::string text;
  switch (kind_of(path, text)) {
  case Kind::directory:
    return;
  case Kind::missing:
    throw InputError(named(path, what) + " does not exist");
  case Kind::regular:
  case Kind::other:
    throw InputError(named(path, what) + " is " + text + ", not a folder");
  case Kind::unknown:
    throw InputError(named(path, what) + " cannot be read: it is " + text);
  }
}

} // namespace common
