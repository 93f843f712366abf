#include "common/mpi_session.h"

#include <deal.II/base/mpi.h>

#include <csignal>
#include <cstdlib>
#include <iterator>
#include <memory>
#include <stdexcept>

namespace common {

namespace {
struct State {
  int* argc = nullptr;
  char*** argv = nullptr;
  std::unique_ptr<dealii::Utilities::MPI::MPI_InitFinalize> mpi;
};
State& state() {
  static State s;
  return s;
}
} // namespace

namespace mpi {

bool launched_by_mpi_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE",
                        "MPI_LOCALNRANKS", "HYDRA_CONTROL_FD"})
    if (std::getenv(v) != nullptr)
      return true;
  return false;
}

bool initialized() {
  return dealii::Utilities::MPI::job_supports_mpi();
}

void ensure_initialized() {
  if (initialized())
    return;
  State& s = state();
  if (s.argc == nullptr)
    throw std::logic_error("MPI requested outside an MpiSession (main() must own one)");
  // MPI_Init (Open MPI's run-time and PMIx) installs its own handlers for the termination
  // signals, which end the process at once: a Ctrl-C or SIGTERM during the thermal stage then
  // left the stage's staging folder behind, without a message. The handlers the process had
  // before (common/interrupt.h: children ended, temporaries removed, exit 130/143) are put back.
  constexpr int signals[] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction before[std::size(signals)];
  for (std::size_t i = 0; i < std::size(signals); ++i)
    ::sigaction(signals[i], nullptr, &before[i]);
  s.mpi = std::make_unique<dealii::Utilities::MPI::MPI_InitFinalize>(*s.argc, *s.argv, 1);
  for (std::size_t i = 0; i < std::size(signals); ++i)
    ::sigaction(signals[i], &before[i], nullptr);
}

} // namespace mpi

MpiSession::MpiSession(int& argc, char**& argv) {
  State& s = state();
  s.argc = &argc;
  s.argv = &argv;
  if (mpi::launched_by_mpi_launcher())
    mpi::ensure_initialized();
}

MpiSession::~MpiSession() {
  State& s = state();
  s.mpi.reset(); // MPI_Finalize (and deal.II's PETSc/Trilinos clean-up) if it was initialised
  s.argc = nullptr;
  s.argv = nullptr;
}

} // namespace common
