#include "common/atomic_file.h"

#include "common/errors.h"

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
} // namespace

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& writer) {
  ensure_parent(path);
  const auto tmp = temporary_name(path);
  try {
    {
      std::ofstream out(tmp);
      if (!out)
        throw InputError("cannot open '" + tmp.string() + "' for writing");
      writer(out);
      out.flush();
      if (!out)
        throw InputError("writing '" + path.string() + "' failed (disk full?)");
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
}

AtomicPath::~AtomicPath() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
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
}

} // namespace common
