#include "common/atomic_file.h"

#include "common/errors.h"
#include "common/interrupt.h"

#include <cstring>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace common {

namespace {
std::filesystem::path temporary_name(const std::filesystem::path& final_path) {
  // Keep the extension last so that libraries which choose the format by extension still work.
  const auto stem = final_path.stem().string();
  const auto ext = final_path.extension().string();
  return final_path.parent_path() /
         (stem + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + ext);
}

void ensure_parent(const std::filesystem::path& path) {
  const auto parent = path.parent_path();
  if (parent.empty())
    return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec)
    throw InputError("cannot create output folder '" + parent.string() + "': " + ec.message());
}

// Registered with the interrupt handler while it exists.
struct Registration {
  explicit Registration(const std::filesystem::path& p)
      : slot(interrupt::register_temporary(p)) {}
  ~Registration() { interrupt::release_temporary(slot); }
  int slot;
};
} // namespace

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& writer) {
  ensure_parent(path);
  (void)remove_stale_temporaries_of(path);
  const auto tmp = temporary_name(path);
  Registration reg(tmp);
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out)
        throw InputError("cannot open '" + tmp.string() + "' for writing: " + std::strerror(errno));
      writer(out);
      // Every byte must have reached the file: flush and close report a full disk (ENOSPC),
      // a file-size limit (EFBIG) or an I/O error that the buffered writes did not.
      out.flush();
      errno = 0;
      out.close();
      if (out.fail())
        throw InputError("writing '" + path.string() + "' failed" +
                         (errno ? std::string(" (") + std::strerror(errno) + ")"
                                : std::string(" (disk full?)")) +
                         "; the earlier file, if any, is left as it was");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
      throw InputError("cannot rename '" + tmp.string() + "' to '" + path.string() +
                       "': " + ec.message());
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

AtomicPath::AtomicPath(std::filesystem::path final_path)
    : final_(std::move(final_path))
    , tmp_(temporary_name(final_)) {
  ensure_parent(final_);
  (void)remove_stale_temporaries_of(final_);
  slot_ = interrupt::register_temporary(tmp_);
}

AtomicPath::~AtomicPath() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove_all(tmp_, ec);
  }
  interrupt::release_temporary(slot_);
}

void AtomicPath::commit() {
  std::error_code ec;
  if (!std::filesystem::exists(tmp_))
    throw InputError("output '" + final_.string() + "' was not written (no temporary file)");
  std::filesystem::rename(tmp_, final_, ec);
  if (ec)
    throw InputError("cannot rename '" + tmp_.string() + "' to '" + final_.string() +
                     "': " + ec.message());
  committed_ = true;
  interrupt::release_temporary(slot_);
  slot_ = -1;
}

} // namespace common
