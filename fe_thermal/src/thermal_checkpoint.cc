#include "fe_thermal/thermal_checkpoint.h"

#include "common/atomic_file.h"
#include "common/errors.h"

#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace fe_thermal {

using namespace dealii;
// Parameters are the project's own handler (common/parameter_handler.h), not deal.II's.
using common::ParameterHandler;
namespace Patterns = common::Patterns;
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
  std::string hex() const {
    std::ostringstream os;
    os << std::hex << std::setw(16) << std::setfill('0') << h;
    return os.str();
  }
};

// Canonical index of every dof: the order of first appearance over the active cells.
std::vector<types::global_dof_index> cell_order(const DoFHandler<3>& dofs) {
  const types::global_dof_index none = numbers::invalid_dof_index;
  std::vector<types::global_dof_index> canonical(dofs.n_dofs(), none);
  std::vector<types::global_dof_index> local(dofs.get_fe().n_dofs_per_cell());
  types::global_dof_index next = 0;
  for (const auto& cell : dofs.active_cell_iterators()) {
    cell->get_dof_indices(local);
    for (const auto i : local)
      if (canonical[i] == none)
        canonical[i] = next++;
  }
  AssertThrow(next == dofs.n_dofs(),
              ExcMessage("checkpoint: the dofs of every cell must be known on every rank "
                         "(parallel::shared::Triangulation without artificial cells)"));
  return canonical;
}

void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (fs::exists(to, ec))
    return;
  fs::create_hard_link(from, to, ec);
  if (ec)
    fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

// A file name the checkpoint writes into its folder: state.bin, checkpoint.json, their
// temporaries ("state.tmp-<pid>.bin", "checkpoint.tmp-<pid>.json") and the linked ParaView
// pieces ("solution-*" / "faces-*" .pvtu/.vtu). Nothing else in the folder is the stage's.
bool checkpoint_file_name(const std::string& name) {
  const auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  const auto ends = [&](const std::string& e) {
    return name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
  };
  if (name == "state.bin" || name == "checkpoint.json")
    return true;
  if (starts("state.tmp-") || starts("checkpoint.tmp-"))
    return true;
  return (starts("solution-") || starts("faces-")) && (ends(".vtu") || ends(".pvtu")) &&
         name.find('/') == std::string::npos;
}

// Checks up front that the checkpoint folder can be the stage's: a folder holding only
// checkpoint files (or nothing), or a path that does not exist yet under a writable folder.
// A folder with any other file is refused: the stage removes its checkpoint when it completes.
void require_usable_folder(const fs::path& folder, bool given) {
  const std::string what =
      given ? "Checkpoint/Folder '" + folder.string() + "'"
            : "the checkpoint folder '" + folder.string() + "' (Checkpoint/Folder empty: "
              "'<output folder>.checkpoint')";
  std::error_code ec;
  const auto st = fs::status(folder, ec);
  if (fs::exists(st)) {
    common::require(fs::is_directory(st),
                    what + " exists and is not a folder: give a folder the stage may use for "
                           "its checkpoint (it is removed when the stage completes)");
    std::vector<std::string> foreign;
    for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
         it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (it->is_directory(ec) || !checkpoint_file_name(name))
        foreign.push_back(name);
    }
    common::require(!ec, what + ": cannot list the folder: " + ec.message());
    if (!foreign.empty()) {
      std::sort(foreign.begin(), foreign.end());
      std::string names;
      for (std::size_t i = 0; i < foreign.size() && i < 3; ++i)
        names += (i ? ", '" : "'") + foreign[i] + "'";
      if (foreign.size() > 3)
        names += common::cat(" and ", foreign.size() - 3, " more");
      throw common::InputError(
          what + " holds files that are not a checkpoint of the thermal stage (" + names +
          "): the stage writes state.bin, checkpoint.json and ParaView pieces there and removes "
          "them when it completes; give a new or empty folder, or one only the stage uses");
    }
    return;
  }
  // Not there yet: its nearest existing ancestor must be a writable folder.
  fs::path p = fs::absolute(folder, ec).lexically_normal();
  while (!p.empty() && p != p.root_path() && !fs::exists(fs::status(p, ec)))
    p = p.parent_path();
  if (p.empty())
    p = fs::current_path();
  common::require(fs::is_directory(p, ec),
                  what + " cannot be created: '" + p.string() +
                      "' exists and is not a folder; give a folder the stage may create");
  common::require(::access(p.c_str(), W_OK | X_OK) == 0,
                  what + " cannot be created: the folder '" + p.string() +
                      "' is not writable; give a folder the stage may create");
}

} // namespace

std::vector<double>
to_cell_order(const DoFHandler<3>& dofs, const TrilinosWrappers::MPI::Vector& v, MPI_Comm comm) {
  const auto canonical = cell_order(dofs);
  std::vector<double> values(dofs.n_dofs(), 0.0);
  for (const auto i : v.locally_owned_elements())
    values[canonical[i]] = v(i);
  // Each entry is owned by exactly one rank, the others add zeros: the sum is exact.
  Utilities::MPI::sum(values, comm, values);
  return values;
}

void from_cell_order(const DoFHandler<3>& dofs,
                     const std::vector<double>& values,
                     TrilinosWrappers::MPI::Vector& v) {
  common::require(values.size() == dofs.n_dofs(),
                  common::cat("checkpoint: ", values.size(), " values for ", dofs.n_dofs(),
                              " dofs (the checkpoint is of another mesh)"));
  const auto canonical = cell_order(dofs);
  for (const auto i : v.locally_owned_elements())
    v(i) = values[canonical[i]];
  v.compress(VectorOperation::insert);
}

void ThermalCheckpoint::declare_parameters(ParameterHandler& prm) {
  prm.enter_subsection("Checkpoint");
  prm.declare_entry("Interval", "1", Patterns::Double(0, 1e6),
                    "[s] Simulated time between checkpoints of the whole state (0: none); an "
                    "interrupted run resumes from the last one");
  prm.declare_entry("Resume", "true", Patterns::Bool(),
                    "[-] Resume from a checkpoint of the same inputs (same code, parameters, "
                    "mesh and history) if one exists");
  prm.declare_entry("Folder", "", Patterns::Anything(),
                    "[-] Where the checkpoint lives; empty: '<output folder>.checkpoint' beside "
                    "the output folder. Its files are removed when the stage completes; a "
                    "folder holding any other file is refused");
  prm.leave_subsection();
}

ThermalCheckpoint::Settings ThermalCheckpoint::from_parameters(ParameterHandler& prm,
                                                               const fs::path& output) {
  Settings s;
  prm.enter_subsection("Checkpoint");
  s.interval_s = prm.get_double("Interval");
  s.resume = prm.get_bool("Resume");
  s.folder = prm.get("Folder");
  prm.leave_subsection();
  const bool given = !s.folder.empty();
  if (!given) {
    fs::path out = output.lexically_normal();
    if (!out.has_filename())
      out = out.parent_path();
    s.folder = out.string() + ".checkpoint";
  }
  require_usable_folder(s.folder, given);
  return s;
}

ThermalCheckpoint::ThermalCheckpoint(const Settings& settings, MPI_Comm comm, std::string key)
    : settings_(settings)
    , comm_(comm)
    , key_(std::move(key)) {}

bool ThermalCheckpoint::due(double t_old, double t_new) const {
  if (settings_.interval_s <= 0)
    return false;
  const double eps = 1e-9;
  return std::floor(t_new / settings_.interval_s + eps) >
         std::floor(t_old / settings_.interval_s + eps);
}

void ThermalCheckpoint::write(unsigned next_step,
                              double t,
                              const std::string& state,
                              const fs::path& output,
                              const std::vector<std::string>& files) const {
  if (Utilities::MPI::this_mpi_process(comm_) == 0) {
    std::error_code ec;
    const bool folder_existed = fs::is_directory(settings_.folder, ec);
    fs::create_directories(settings_.folder, ec);
    if (ec || !fs::is_directory(settings_.folder))
      throw common::InputError("Checkpoint/Folder '" + settings_.folder.string() +
                               "': cannot create the checkpoint folder (" +
                               (ec ? ec.message() : std::string("not a folder")) + ")");
    try {
      write_state(state);
    } catch (...) {
      // A folder this write made and could not fill (a full disk at the first checkpoint) is
      // not left behind empty. One that existed keeps what it held: the earlier state.bin and
      // checkpoint.json (a failed state.bin never replaces it) still resume.
      if (!folder_existed)
        fs::remove(settings_.folder, ec); // (only if empty)
      throw;
    }
    for (const auto& f : files)
      if (fs::exists(output / f))
        link_or_copy(output / f, settings_.folder / f);
    nlohmann::json j;
    j["format"] = "brake-judder-thermal-checkpoint/1";
    j["key"] = key_;
    j["next_step"] = next_step;
    j["time_s"] = t;
    j["state_bytes"] = state.size();
    j["state_hash"] = hash(state);
    j["files"] = files;
    common::write_file_atomically(settings_.folder / "checkpoint.json", [&](std::ostream& os) {
      os << j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    });
  }
  MPI_Barrier(comm_);
}

void ThermalCheckpoint::write_state(const std::string& state) const {
  // Written to a temporary and renamed (common/atomic_file.h); the message names the final file
  // and the reason, in the words of the project's other writers (common/atomic_file.cc).
  const fs::path final_path = settings_.folder / "state.bin";
  common::AtomicPath bin(final_path);
  const auto failed = [&](int error) {
    return common::InputError(
        "writing the checkpoint '" + final_path.string() + "' failed (" +
        (error ? std::string(std::strerror(error)) : std::string("disk full?")) +
        "); the earlier checkpoint, if any, is left as it was. Free space there or set "
        "Checkpoint/Folder to a folder with room (Checkpoint/Interval = 0: no checkpoints)");
  };
  {
    errno = 0;
    std::ofstream out(bin.temporary(), std::ios::binary | std::ios::trunc);
    if (!out)
      throw failed(errno);
    out.write(state.data(), static_cast<std::streamsize>(state.size()));
    // Every byte must reach the file: flush and close report a full disk (ENOSPC) or a file-size
    // limit (EFBIG) that the buffered write did not.
    if (out.good())
      out.flush();
    const int write_error = out.good() ? 0 : errno;
    errno = 0;
    out.close();
    if (write_error || out.fail())
      throw failed(write_error ? write_error : errno);
  }
  bin.commit();
}

std::optional<ThermalCheckpoint::Loaded> ThermalCheckpoint::load(const fs::path& output,
                                                                 std::string* why_not) const {
  // Rank 0 decides and reads; the verdict and the bytes are broadcast.
  std::string reason;
  Loaded loaded;
  bool ok = false;
  if (Utilities::MPI::this_mpi_process(comm_) == 0) {
    const fs::path meta = settings_.folder / "checkpoint.json";
    if (!settings_.resume) {
      reason = "Checkpoint/Resume is off";
    } else if (!fs::is_regular_file(meta)) {
      reason = "no checkpoint";
    } else {
      try {
        std::ifstream in(meta);
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.at("key").get<std::string>() != key_) {
          reason = "its inputs differ (code, parameters, mesh or history)";
        } else {
          std::ifstream bin(settings_.folder / "state.bin", std::ios::binary);
          std::ostringstream ss;
          ss << bin.rdbuf();
          loaded.state = ss.str();
          if (loaded.state.size() != j.at("state_bytes").get<std::size_t>() ||
              hash(loaded.state) != j.at("state_hash").get<std::string>()) {
            reason = "state.bin does not match checkpoint.json";
          } else {
            loaded.next_step = j.at("next_step").get<unsigned>();
            loaded.time_s = j.at("time_s").get<double>();
            for (const auto& f : j.at("files"))
              if (!fs::exists(output / f.get<std::string>())) {
                fs::create_directories(output);
                link_or_copy(settings_.folder / f.get<std::string>(),
                             output / f.get<std::string>());
              }
            ok = true;
          }
        }
      } catch (const std::exception& e) {
        reason = std::string("unreadable checkpoint: ") + e.what();
      }
    }
  }
  ok = Utilities::MPI::broadcast(comm_, ok, 0);
  if (!ok) {
    if (why_not)
      *why_not = Utilities::MPI::broadcast(comm_, reason, 0);
    return std::nullopt;
  }
  loaded.state = Utilities::MPI::broadcast(comm_, loaded.state, 0);
  loaded.next_step = Utilities::MPI::broadcast(comm_, loaded.next_step, 0);
  loaded.time_s = Utilities::MPI::broadcast(comm_, loaded.time_s, 0);
  return loaded;
}

void ThermalCheckpoint::remove() const {
  // Only the checkpoint's own files, then the folder if that left it empty: never a file the
  // stage did not write (the folder was checked up front, require_usable_folder).
  if (Utilities::MPI::this_mpi_process(comm_) == 0) {
    std::error_code ec;
    if (!fs::is_directory(settings_.folder, ec))
      return;
    std::vector<fs::path> own;
    for (auto it = fs::directory_iterator(settings_.folder, ec);
         !ec && it != fs::directory_iterator(); it.increment(ec))
      if (!it->is_directory(ec) && checkpoint_file_name(it->path().filename().string()))
        own.push_back(it->path());
    if (own.empty())
      return; // nothing of ours (e.g. a user's empty folder, checkpoints off): leave it
    for (const auto& f : own)
      fs::remove(f, ec);
    fs::remove(settings_.folder, ec); // fails (and keeps it) unless empty
  }
}

const std::string& ThermalCheckpoint::code_identity() {
  static const std::string id = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in.good())
      return std::string("exe-unknown");
    // FNV-1a on 8-byte words (the executable is ~150 MB: a byte loop would take ~0.3 s).
    std::uint64_t h = 1469598103934665603ull;
    std::vector<char> buf(1 << 20);
    while (in) {
      in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
      const std::size_t n = static_cast<std::size_t>(in.gcount());
      std::size_t i = 0;
      for (; i + 8 <= n; i += 8) {
        std::uint64_t w;
        std::memcpy(&w, buf.data() + i, 8);
        h = (h ^ w) * 1099511628211ull;
      }
      for (; i < n; ++i)
        h = (h ^ static_cast<unsigned char>(buf[i])) * 1099511628211ull;
    }
    std::ostringstream os;
    os << "exe-" << std::hex << std::setw(16) << std::setfill('0') << h;
    return os.str();
  }();
  return id;
}

std::string ThermalCheckpoint::hash(const std::string& bytes) {
  Fnv1a f;
  f.add(bytes.data(), bytes.size());
  return f.hex();
}

std::string ThermalCheckpoint::file_hash(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  common::require(in.good(), common::cat("cannot read '", file.string(), "'"));
  std::ostringstream ss;
  ss << in.rdbuf();
  return hash(ss.str());
}

} // namespace fe_thermal
