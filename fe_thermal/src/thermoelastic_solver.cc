#include "fe_thermal/thermoelastic_solver.h"

#include "common/errors.h"
#include "fe_thermal/thermal_checkpoint.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Eigen/Dense>
#include <Epetra_CrsMatrix.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <cmath>

namespace fe_thermal {

using namespace dealii;

namespace {
struct Lame {
  double lambda, mu, beta; // beta = (3 lambda + 2 mu) alpha: the thermal stress modulus
};
Lame lame(const ElasticMaterial& m) {
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
  const double mu = E / (2 * (1 + nu));
  return {lambda, mu, (3 * lambda + 2 * mu) * m.expansion};
}
} // namespace

ThermoelasticSolver::ThermoelasticSolver(const DoFHandler<3>& thermal_dofs,
                                         MPI_Comm comm,
                                         std::map<types::material_id, ElasticMaterial> materials,
                                         Supports supports,
                                         const Settings& settings,
                                         double reference_temperature_C)
    : comm_(comm)
    , thermal_dofs_(thermal_dofs)
    , materials_(std::move(materials))
    , supports_(std::move(supports))
    , settings_(settings)
    , T_ref_(reference_temperature_C)
    , fe_(FE_Q<3>(settings.degree), 3)
    , dof_handler_(thermal_dofs.get_triangulation()) {
  for (const auto& [id, m] : materials_)
    common::require(m.youngs_modulus > 0 && m.poisson_ratio > -1 && m.poisson_ratio < 0.5 &&
                        m.expansion >= 0 && m.expansion < 1e-3,
                    common::cat("elastic properties of material id ", int(id),
                                ": E = ", m.youngs_modulus, " Pa, nu = ", m.poisson_ratio,
                                ", alpha = ", m.expansion,
                                " 1/K; expected E > 0, -1 < nu < 0.5, 0 <= alpha < 1e-3"));
  common::require(
      settings_.solver == "direct" || settings_.solver == "cg-amg",
      common::cat("mechanics solver '", settings_.solver, "': expected 'direct' or 'cg-amg'"));
  common::require(thermal_dofs_.get_fe().degree == settings_.degree,
                  "thermoelastic solver: degree differs from the thermal field's");
}

ThermoelasticSolver::~ThermoelasticSolver() {
  dof_handler_.clear();
}

void ThermoelasticSolver::setup_system() {
  const Triangulation<3>& tria = dof_handler_.get_triangulation();
  for (const auto& cell : tria.active_cell_iterators())
    common::require(materials_.count(cell->material_id()) > 0,
                    common::cat("mesh cell with material id ", int(cell->material_id()),
                                " has no elastic properties"));
  // The supports must exist, or the stiffness matrix is singular (a floating body).
  std::map<types::boundary_id, unsigned int> n_faces;
  for (const auto& cell : tria.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          ++n_faces[cell->face(f)->boundary_id()];
  auto count = [&](types::boundary_id b) {
    return dealii::Utilities::MPI::sum(n_faces.count(b) ? n_faces[b] : 0u, comm_);
  };
  for (const auto b : supports_.fixed)
    common::require(count(b) > 0, common::cat("mechanical support: the mesh has no boundary "
                                              "face with id ",
                                              int(b), " (the fixed mounting face)"));
  for (const auto& [b, axis] : supports_.rollers)
    common::require(count(b) > 0 && axis < 3,
                    common::cat("mechanical roller support on boundary id ", int(b),
                                ": no such boundary face, or axis ", axis, " not in {0,1,2}"));
  common::require(!supports_.fixed.empty() || supports_.rollers.size() >= 3,
                  "mechanical supports: need a fixed boundary or three roller planes");

  dof_handler_.distribute_dofs(fe_);
  owned_ = dof_handler_.locally_owned_dofs();
  DoFTools::extract_locally_relevant_dofs(dof_handler_, relevant_);

  constraints_.clear();
  constraints_.reinit(relevant_);
  for (const auto b : supports_.fixed)
    VectorTools::interpolate_boundary_values(dof_handler_, b, Functions::ZeroFunction<3>(3),
                                             constraints_);
  for (const auto& [b, axis] : supports_.rollers) {
    ComponentMask mask(3, false);
    mask.set(axis, true);
    VectorTools::interpolate_boundary_values(dof_handler_, b, Functions::ZeroFunction<3>(3),
                                             constraints_, mask);
  }
  constraints_.close();

  DynamicSparsityPattern dsp(relevant_);
  DoFTools::make_sparsity_pattern(dof_handler_, dsp, constraints_, false);
  SparsityTools::distribute_sparsity_pattern(dsp, owned_, comm_, relevant_);
  stiffness_.reinit(owned_, owned_, dsp, comm_);

  // Coupling pattern: displacement rows x temperature columns, cell by cell.
  const IndexSet& owned_T = thermal_dofs_.locally_owned_dofs();
  DynamicSparsityPattern dsp_c(dof_handler_.n_dofs(), thermal_dofs_.n_dofs(), relevant_);
  const unsigned int n_u = fe_.n_dofs_per_cell();
  const unsigned int n_T = thermal_dofs_.get_fe().n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs_u(n_u), dofs_T(n_T);
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned())
      continue;
    const typename DoFHandler<3>::active_cell_iterator tcell(&tria, cell->level(), cell->index(),
                                                             &thermal_dofs_);
    cell->get_dof_indices(dofs_u);
    tcell->get_dof_indices(dofs_T);
    for (const auto i : dofs_u)
      for (const auto j : dofs_T)
        dsp_c.add(i, j);
  }
  SparsityTools::distribute_sparsity_pattern(dsp_c, owned_, comm_, relevant_);
  coupling_.reinit(owned_, owned_T, dsp_c, comm_);

  // K_ij = (C eps(phi_j), eps(phi_i));  B_ij = (beta psi_j, div phi_i).
  const QGauss<3> quadrature(fe_.degree + 1);
  FEValues<3> fe_values(fe_, quadrature, update_gradients | update_JxW_values);
  FEValues<3> fe_values_T(thermal_dofs_.get_fe(), quadrature, update_values);
  const FEValuesExtractors::Vector disp(0);
  FullMatrix<double> cell_K(n_u, n_u), cell_B(n_u, n_T);
  std::vector<SymmetricTensor<2, 3>> eps(n_u);
  std::vector<double> div(n_u);
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned())
      continue;
    const typename DoFHandler<3>::active_cell_iterator tcell(&tria, cell->level(), cell->index(),
                                                             &thermal_dofs_);
    const Lame L = lame(materials_.at(cell->material_id()));
    fe_values.reinit(cell);
    fe_values_T.reinit(tcell);
    cell_K = 0;
    cell_B = 0;
    for (unsigned int q = 0; q < quadrature.size(); ++q) {
      for (unsigned int i = 0; i < n_u; ++i) {
        eps[i] = fe_values[disp].symmetric_gradient(i, q);
        div[i] = trace(eps[i]);
      }
      const double w = fe_values.JxW(q);
      for (unsigned int i = 0; i < n_u; ++i) {
        for (unsigned int j = 0; j < n_u; ++j)
          cell_K(i, j) += (L.lambda * div[i] * div[j] + 2 * L.mu * (eps[i] * eps[j])) * w;
        for (unsigned int j = 0; j < n_T; ++j)
          cell_B(i, j) += L.beta * div[i] * fe_values_T.shape_value(j, q) * w;
      }
    }
    cell->get_dof_indices(dofs_u);
    tcell->get_dof_indices(dofs_T);
    constraints_.distribute_local_to_global(cell_K, dofs_u, stiffness_);
    coupling_.add(dofs_u, dofs_T, cell_B);
  }
  stiffness_.compress(VectorOperation::add);
  coupling_.compress(VectorOperation::add);

  reference_load_.reinit(owned_, comm_);
  TrilinosWrappers::MPI::Vector ones(owned_T, comm_);
  ones = T_ref_;
  coupling_.vmult(reference_load_, ones);
  solution_.reinit(owned_, comm_);
  ghosted_.reinit(owned_, relevant_, comm_);

  if (settings_.solver == "direct") {
    // MUMPS through Amesos, told that K is symmetric positive definite (LDL^T, half the
    // factor of the general LU that TrilinosWrappers::SolverDirect asks for).
    direct_problem_ = std::make_unique<Epetra_LinearProblem>();
    direct_problem_->SetOperator(const_cast<Epetra_CrsMatrix*>(&stiffness_.trilinos_matrix()));
    Amesos factory;
    direct_.reset(factory.Create("Amesos_Mumps", *direct_problem_));
    common::require(direct_ != nullptr, "thermoelasticity: Amesos has no MUMPS solver");
    Teuchos::ParameterList parameters;
    parameters.set("MatrixType", "SPD");
    direct_->SetParameters(parameters);
    if (direct_->SymbolicFactorization() != 0 || direct_->NumericFactorization() != 0)
      throw common::NumericalError("thermoelasticity: the MUMPS factorisation of the stiffness "
                                   "matrix failed (is the body supported?)");
  } else {
    // Smoothed-aggregation AMG needs the operator's near null space: the six rigid-body modes
    // (three translations, three rotations about the axes), not only the translations; with
    // the translations alone CG took ~100x the iterations on the graded disc.
    std::vector<std::vector<bool>> modes;
    DoFTools::extract_constant_modes(dof_handler_, ComponentMask(3, true), modes);
    TrilinosWrappers::PreconditionAMG::AdditionalData amg;
    amg.constant_modes = modes; // sets "PDE equations" = 3
    amg.elliptic = true;
    amg.higher_order_elements = fe_.degree > 1;
    // Measured on the default disc at refinement 1.5 (130 680 mechanical dofs, CG iterations
    // per solve and CPU per step of the T-M stop; docs/fe_thermal.md, "Cost per step against
    // the mesh size"): aggregation threshold 0 (every connection kept in the aggregation graph;
    // why dropping the weak ones of these graded, flat hexahedra hurts was not analysed)
    // 17.0 its, 0.35 s, against 23.4 its, 0.59 s with 0.02 and 18.7 its, 0.42 s with 1e-4;
    // Chebyshev degree 2 (smoother_sweeps) as fast as degree 1 (28 its) or 3 (14 its) and
    // faster than symmetric Gauss-Seidel (19 its, 1.2 s); a W cycle, MIS aggregation, a larger
    // coarse problem or damping factor 1 were no faster.
    amg.smoother_sweeps = 2;
    amg.aggregation_threshold = 0.0;
    Teuchos::ParameterList ml;
    std::unique_ptr<Epetra_MultiVector> translations;
    amg.set_parameters(ml, translations, stiffness_);
    const Epetra_Map& map = stiffness_.trilinos_matrix().RowMap();
    rigid_body_modes_ = std::make_unique<Epetra_MultiVector>(map, 6);
    std::map<types::global_dof_index, Point<3>> support;
    DoFTools::map_dofs_to_support_points(MappingQ1<3>(), dof_handler_, support);
    for (unsigned int c = 0; c < 3; ++c) {
      ComponentMask mask(3, false);
      mask.set(c, true);
      const IndexSet dofs_c = DoFTools::extract_dofs(dof_handler_, mask);
      for (const auto i : dofs_c) {
        if (!owned_.is_element(i))
          continue;
        const int li = map.LID(static_cast<TrilinosWrappers::types::int_type>(i));
        const Point<3>& x = support.at(i);
        (*rigid_body_modes_)[c][li] = 1.0;
        // Rotations about z, x, y: u = e_z x r, e_x x r, e_y x r.
        (*rigid_body_modes_)[3][li] = c == 0 ? -x[1] : c == 1 ? x[0] : 0.0;
        (*rigid_body_modes_)[4][li] = c == 1 ? -x[2] : c == 2 ? x[1] : 0.0;
        (*rigid_body_modes_)[5][li] = c == 2 ? -x[0] : c == 0 ? x[2] : 0.0;
      }
    }
    ml.set("null space: type", "pre-computed");
    ml.set("null space: dimension", 6);
    ml.set("null space: vectors", rigid_body_modes_->Values());
    amg_ = std::make_unique<TrilinosWrappers::PreconditionAMG>();
    amg_->initialize(stiffness_, ml);
  }
  n_solves_ = 0;
  history_u_.clear();
  history_b_.clear();
}

void ThermoelasticSolver::solve(const TrilinosWrappers::MPI::Vector& T) {
  TrilinosWrappers::MPI::Vector rhs(owned_, comm_);
  coupling_.vmult(rhs, T);
  rhs -= reference_load_;
  constraints_.set_zero(rhs);
  if (rhs.l2_norm() == 0.0) {
    solution_ = 0;
  } else if (direct_) {
    direct_problem_->SetLHS(&solution_.trilinos_vector());
    direct_problem_->SetRHS(&rhs.trilinos_vector());
    if (direct_->Solve() != 0)
      throw common::NumericalError("thermoelasticity: the MUMPS solve failed");
  } else {
    // Initial guess: the K-norm projection of the new solution onto the span of the last few
    // (Fischer 1998, successive right-hand sides): with K u_i = b_i,
    //   min_c |u - U c|_K  <=>  (U^T B) c = U^T b,
    // four dot products per stored pair; the displacement follows the smooth temperature, so
    // the guess is already close and CG needs a few iterations.
    const std::size_t m = history_u_.size();
    if (m > 0) {
      Eigen::MatrixXd G(m, m);
      Eigen::VectorXd g(m);
      for (std::size_t i = 0; i < m; ++i) {
        g(i) = history_u_[i] * rhs;
        for (std::size_t j = 0; j <= i; ++j)
          G(i, j) = G(j, i) = 0.5 * (history_u_[i] * history_b_[j] + history_u_[j] * history_b_[i]);
      }
      const Eigen::VectorXd c = G.completeOrthogonalDecomposition().solve(g);
      solution_ = 0;
      for (std::size_t i = 0; i < m; ++i)
        if (std::isfinite(c(i)))
          solution_.add(c(i), history_u_[i]);
    }
    SolverControl control(5000, settings_.relative_tolerance * rhs.l2_norm());
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    try {
      cg.solve(stiffness_, solution_, rhs, *amg_);
    } catch (const SolverControl::NoConvergence& e) {
      throw common::NumericalError(common::cat("thermoelasticity: CG did not converge (",
                                               e.last_step, " iterations, residual ",
                                               e.last_residual, ")"));
    }
    n_iterations_ += control.last_step();
    // Keep the last n_history pairs (oldest dropped).
    // 4: measured best on the default disc at refinement 1.5 (CG iterations per solve with
    // 2 / 4 / 8 pairs: 22.2 / 17.0 / 18.3).
    constexpr std::size_t n_history = 4;
    if (history_u_.size() == n_history) {
      history_u_.erase(history_u_.begin());
      history_b_.erase(history_b_.begin());
    }
    history_u_.push_back(solution_);
    history_b_.push_back(rhs);
  }
  constraints_.distribute(solution_);
  ghosted_ = solution_;
  ++n_solves_;
}

ThermoelasticSolver::State ThermoelasticSolver::state() const {
  State s;
  s.u = to_cell_order(dof_handler_, solution_, comm_);
  s.n_solves = n_solves_;
  s.n_iterations = n_iterations_;
  for (std::size_t i = 0; i < history_u_.size(); ++i) {
    s.history_u.push_back(to_cell_order(dof_handler_, history_u_[i], comm_));
    s.history_b.push_back(to_cell_order(dof_handler_, history_b_[i], comm_));
  }
  return s;
}

void ThermoelasticSolver::set_state(const State& s) {
  common::require(s.history_u.size() == s.history_b.size(),
                  "checkpoint: the mechanics' initial-guess history is inconsistent");
  from_cell_order(dof_handler_, s.u, solution_);
  ghosted_ = solution_;
  n_solves_ = s.n_solves;
  n_iterations_ = s.n_iterations;
  history_u_.assign(s.history_u.size(), TrilinosWrappers::MPI::Vector(owned_, comm_));
  history_b_.assign(s.history_b.size(), TrilinosWrappers::MPI::Vector(owned_, comm_));
  for (std::size_t i = 0; i < s.history_u.size(); ++i) {
    from_cell_order(dof_handler_, s.history_u[i], history_u_[i]);
    from_cell_order(dof_handler_, s.history_b[i], history_b_[i]);
  }
}

Vector<float>
ThermoelasticSolver::von_mises_per_cell(const TrilinosWrappers::MPI::Vector& T) const {
  const Triangulation<3>& tria = dof_handler_.get_triangulation();
  Vector<float> result(tria.n_active_cells());
  const QGauss<3> centre(1);
  FEValues<3> fe_values(fe_, centre, update_gradients);
  FEValues<3> fe_values_T(thermal_dofs_.get_fe(), centre, update_values);
  const FEValuesExtractors::Vector disp(0);
  std::vector<SymmetricTensor<2, 3>> eps(1);
  std::vector<double> T_q(1);
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned())
      continue;
    const typename DoFHandler<3>::active_cell_iterator tcell(&tria, cell->level(), cell->index(),
                                                             &thermal_dofs_);
    fe_values.reinit(cell);
    fe_values_T.reinit(tcell);
    fe_values[disp].get_function_symmetric_gradients(ghosted_, eps);
    fe_values_T.get_function_values(T, T_q);
    const Lame L = lame(materials_.at(cell->material_id()));
    const SymmetricTensor<2, 3> sigma = L.lambda * trace(eps[0]) * unit_symmetric_tensor<3>() +
                                        2 * L.mu * eps[0] -
                                        L.beta * (T_q[0] - T_ref_) * unit_symmetric_tensor<3>();
    const SymmetricTensor<2, 3> s = deviator(sigma);
    result(cell->active_cell_index()) = static_cast<float>(std::sqrt(1.5 * (s * s)));
  }
  return result;
}

double ThermoelasticSolver::max_von_mises(const TrilinosWrappers::MPI::Vector& T) const {
  const Vector<float> vm = von_mises_per_cell(T);
  return dealii::Utilities::MPI::max(static_cast<double>(vm.linfty_norm()), comm_);
}

} // namespace fe_thermal
