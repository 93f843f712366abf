// MPI for the FE tests: Trilinos matrices and vectors need MPI_Init even on one rank. gtest_main
// owns main(), so MPI is started and finalised by a global test environment.
#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

namespace {

class MpiEnvironment : public ::testing::Environment {
public:
  void SetUp() override {
    // BRAKE_TEST_NO_MPI: for the test that launches `mpiexec` itself (an MPI singleton cannot
    // start a child mpiexec job; see tests/fe_thermal/CMakeLists.txt).
    if (std::getenv("BRAKE_TEST_NO_MPI"))
      return;
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized)
      mpi_ = std::make_unique<dealii::Utilities::MPI::MPI_InitFinalize>(argc_, argv_, 1);
  }
  void TearDown() override { mpi_.reset(); }

private:
  int argc_ = 1;
  char name_[16] = "fe_thermal_test";
  char* argv_storage_[2] = {name_, nullptr};
  char** argv_ = argv_storage_;
  std::unique_ptr<dealii::Utilities::MPI::MPI_InitFinalize> mpi_;
};

[[maybe_unused]] ::testing::Environment* const mpi_environment =
    ::testing::AddGlobalTestEnvironment(new MpiEnvironment);

} // namespace
