#pragma once
// Checkpoint and resume of the FE stage (docs/fe_thermal.md, "Checkpoint and resume").
//
// Every `Checkpoint/Interval` simulated seconds the stop's whole state -- temperature (this and
// the previous level), displacement, the heat solver's step counter and energy balance, the
// contact pressure and its clamp force, every output row so far, the ParaView record and the
// running extrema -- is written to the checkpoint folder (default: "<output folder>.checkpoint",
// beside the output folder, so that a caller who empties the output folder before a rerun keeps
// it). A run whose inputs have the same key (the code, every parameter, the mesh's geometry and
// ids, the history file's contents) resumes from it; any other run ignores it and overwrites it.
// When the stage completes it removes its own files (the names below), then the folder if that
// left it empty. A Checkpoint/Folder holding any other file (a user's folder), one that is a
// regular file or one that cannot be created is refused up front (from_parameters), naming it:
// the stage never deletes what it did not write.
//
// Files: state.bin (a Boost binary archive, the format of deal.II's own serialization) and
// checkpoint.json (key, time, step, a hash of state.bin), each written atomically, the json last;
// the ParaView pieces written so far are hard-linked into the folder (copied if the file system
// refuses), so a resumed run has its whole series even if the output folder was emptied.
// Vectors are stored in a rank-independent order (by first appearance over the active cells), so
// a run may resume on another number of MPI ranks.
#include "common/parameter_handler.h"
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fe_thermal {

class ThermalCheckpoint {
public:
  struct Settings {
    double interval_s = 1.0; ///< 0: no checkpoints
    bool resume = true;
    std::filesystem::path folder; ///< empty: "<output>.checkpoint"
  };
  /// Declares subsection "Checkpoint".
  static void declare_parameters(common::ParameterHandler& prm);
  /// Also checks the folder (InputError naming Checkpoint/Folder, see above).
  static Settings from_parameters(common::ParameterHandler& prm,
                                  const std::filesystem::path& output);

  /// key: what a resumable checkpoint must match (ThermalCheckpoint::key_of).
  ThermalCheckpoint(const Settings& settings, MPI_Comm comm, std::string key);

  /// Is a checkpoint due after the step that ends at t_new (t_old its start)?
  bool due(double t_old, double t_new) const;
  /// Writes the state (collective; rank 0 writes) and links `files` (names in `output`) into the
  /// folder.
  void write(unsigned next_step,
             double t,
             const std::string& state,
             const std::filesystem::path& output,
             const std::vector<std::string>& files) const;
  struct Loaded {
    unsigned next_step = 0;
    double time_s = 0.0;
    std::string state;
  };
  /// The stored state if resuming is on and a checkpoint with this key exists (collective; every
  /// rank gets it). Restores the linked files into `output` where missing. A checkpoint with
  /// another key is ignored (`why_not` says why).
  std::optional<Loaded> load(const std::filesystem::path& output, std::string* why_not) const;
  /// Removes the checkpoint's own files and then the folder if empty (rank 0), after the stage
  /// completed.
  void remove() const;
  const std::filesystem::path& folder() const { return settings_.folder; }

  /// 64-bit FNV-1a of the running executable (/proc/self/exe), computed once per process: a
  /// rebuilt program never resumes an older program's checkpoint.
  static const std::string& code_identity();
  /// Hash of a byte string / of a file's contents (16 hex digits).
  static std::string hash(const std::string& bytes);
  static std::string file_hash(const std::filesystem::path& file);

private:
  /// state.bin, atomically; an InputError naming it and the reason (errno) if it cannot be
  /// written (rank 0).
  void write_state(const std::string& state) const;

  Settings settings_;
  MPI_Comm comm_;
  std::string key_;
};

/// v (owned entries of a vector on dofs) in the cell order of dofs: entry k is the dof that
/// appears k-th over the active cells and their local dofs. Collective; every rank gets it.
std::vector<double> to_cell_order(const dealii::DoFHandler<3>& dofs,
                                  const dealii::TrilinosWrappers::MPI::Vector& v,
                                  MPI_Comm comm);
/// The inverse: fills the owned entries of v (layout kept) from values in cell order.
void from_cell_order(const dealii::DoFHandler<3>& dofs,
                     const std::vector<double>& values,
                     dealii::TrilinosWrappers::MPI::Vector& v);

} // namespace fe_thermal
