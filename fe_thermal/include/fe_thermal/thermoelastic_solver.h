#pragma once
// Quasi-static linear thermoelasticity of the disc, driven by the temperature field.
//
// Strong form: div sigma = 0 in Omega, sigma = C : (eps(u) - alpha (T - T_ref) I),
//   C : e = lambda tr(e) I + 2 mu e (isotropic; lambda, mu from E and nu per material),
//   u = 0 on the fixed boundaries (the mounting face), u . e_k = 0 on roller boundaries,
//   sigma n = 0 elsewhere (inertia and the pad forces are neglected: they are small against the
//   thermal load for the thickness change, and the pads act on the disc through the heat input).
// Weak form: find u with (C eps(u), eps(v)) = ((3 lambda + 2 mu) alpha (T - T_ref), div v).
// Discretisation: Q_p vector elements on the thermal mesh, same p as the thermal field. The
// right-hand side is linear in T: f = B (T - T_ref) with the constant coupling matrix
// B_ij = ((3 lambda + 2 mu) alpha psi_j, div phi_i), assembled once; the stiffness matrix is
// constant too and is factorised (or its AMG built) once. A mechanics solve is therefore one
// matrix-vector product plus one solve with the stored factorisation.
#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

class Amesos_BaseSolver;
class Epetra_LinearProblem;
class Epetra_MultiVector;

namespace fe_thermal {

/// Elastic and thermal-expansion properties of one material id.
struct ElasticMaterial {
  double youngs_modulus = 120e9; ///< E [Pa]
  double poisson_ratio = 0.27;   ///< nu [-]
  double expansion = 12e-6;      ///< alpha [1/K] (paper Table 2: "12" means 12e-6 /C)
};

class ThermoelasticSolver {
public:
  struct Settings {
    unsigned int degree = 1;
    /// "direct" (Amesos MUMPS, factorised once) or "cg-amg" (CG + ML AMG with rigid-body modes).
    std::string solver = "direct";
    double relative_tolerance = 1e-10; ///< for cg-amg
  };
  struct Supports {
    std::set<dealii::types::boundary_id> fixed; ///< u = 0
    /// Roller supports: boundary id -> axis k (0, 1, 2) whose component is held at zero.
    std::map<dealii::types::boundary_id, unsigned int> rollers;
  };

  /// thermal_dofs: the temperature DoFHandler on the same triangulation (same degree).
  ThermoelasticSolver(const dealii::DoFHandler<3>& thermal_dofs,
                      MPI_Comm comm,
                      std::map<dealii::types::material_id, ElasticMaterial> materials,
                      Supports supports,
                      const Settings& settings,
                      double reference_temperature_C);
  ~ThermoelasticSolver();

  /// Dofs, constraints, stiffness and coupling matrices; factorises. InputError if the supports
  /// do not exist in the mesh (the body would float).
  void setup_system();
  /// Solves for the displacement caused by the temperature T (owned, non-ghosted) [C].
  void solve(const dealii::TrilinosWrappers::MPI::Vector& T);

  const dealii::DoFHandler<3>& dof_handler() const { return dof_handler_; }
  /// Displacement [m], ghosted.
  const dealii::TrilinosWrappers::MPI::Vector& displacement() const { return ghosted_; }
  /// von Mises stress [Pa] at each active cell's centre (0 on cells not owned here), for output.
  dealii::Vector<float>
  von_mises_per_cell(const dealii::TrilinosWrappers::MPI::Vector& T_ghosted) const;
  /// Max von Mises stress over the cell centres, all ranks [Pa].
  double max_von_mises(const dealii::TrilinosWrappers::MPI::Vector& T_ghosted) const;
  unsigned int n_solves() const { return n_solves_; }
  /// CG iterations of all cg-amg solves so far (0 for direct).
  unsigned long n_iterations() const { return n_iterations_; }
  /// Non-ghosted (owned) displacement [m].
  const dealii::TrilinosWrappers::MPI::Vector& owned_displacement() const { return solution_; }
  /// What a resumed run needs besides the displacement: the counters and the cg-amg initial
  /// guess's history (the last solutions and their right-hand sides), vectors in cell order
  /// (fe_thermal::to_cell_order of dof_handler()).
  struct State {
    std::vector<double> u;
    unsigned int n_solves = 0;
    unsigned long n_iterations = 0;
    std::vector<std::vector<double>> history_u, history_b;
  };
  /// Collective; every rank gets the whole state.
  State state() const;
  void set_state(const State& state);

private:
  MPI_Comm comm_;
  const dealii::DoFHandler<3>& thermal_dofs_;
  std::map<dealii::types::material_id, ElasticMaterial> materials_;
  Supports supports_;
  Settings settings_;
  double T_ref_;

  dealii::FESystem<3> fe_;
  dealii::DoFHandler<3> dof_handler_;
  dealii::IndexSet owned_, relevant_;
  dealii::AffineConstraints<double> constraints_;
  dealii::TrilinosWrappers::SparseMatrix stiffness_, coupling_;
  dealii::TrilinosWrappers::MPI::Vector reference_load_; // B 1 T_ref
  dealii::TrilinosWrappers::MPI::Vector solution_, ghosted_;
  std::unique_ptr<Epetra_LinearProblem> direct_problem_;
  std::unique_ptr<Amesos_BaseSolver> direct_;
  std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> amg_;
  unsigned int n_solves_ = 0;
  unsigned long n_iterations_ = 0;                       // CG iterations of all cg-amg solves
  std::unique_ptr<Epetra_MultiVector> rigid_body_modes_; // AMG near null space (cg-amg)
  // The last solutions and their right-hand sides (cg-amg initial guess).
  std::vector<dealii::TrilinosWrappers::MPI::Vector> history_u_, history_b_;
};

} // namespace fe_thermal
