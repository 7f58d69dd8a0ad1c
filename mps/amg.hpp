// Smoothed-aggregation algebraic multigrid (Vanek, Mandel & Brezina 1996) as the preconditioner of the PPE's
// conjugate gradients: one symmetric W-cycle (AmgOptions::cycle_index) per CG iteration. With the incomplete Cholesky
// the CG iterations grow like the square root of the unknowns; a multigrid cycle removes the smooth error on the
// coarse levels, so the iteration count stays nearly flat and the step time nearly linear in N (docs/results.md).
// Setup, per level: strong couplings |a_ij| >= theta sqrt(a_ii a_jj); greedy aggregation of strongly coupled unknowns
// (deterministic, in index order); the tentative prolongator P0 (one aggregate = one coarse unknown, constant on it);
// the smoothed prolongator P = (I - omega D_F^-1 A_F) P0 with the filtered matrix A_F (weak couplings lumped onto
// the diagonal) so that P stays sparse; the Galerkin coarse matrix P^T A P. The coarsest level is solved exactly
// (sparse LDL^T).
// Cycle: damped Jacobi before and after the coarse correction (cycle_index cycles of the next level) (the same number
// of sweeps, so the cycle is symmetric and CG-compatible); omega from the Gershgorin bound of D^-1 A, an upper bound of
// its spectral radius, so the smoother converges on every level. Everything in the cycle is a row-wise sparse product,
// parallel with OpenMP and independent of the thread count.
#pragma once

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <vector>

#include "mps/preconditioner.hpp"
#include "mps/team.hpp"

namespace mpsv::mps {

struct AmgOptions {
  double strength = 0.05;       // theta on the finest level, halved on each coarser one
  int coarsest_unknowns = 100;  // solve exactly at or below this size
  int max_levels = 12;
  int smoothing_sweeps = 1;            // Jacobi sweeps before and after the coarse correction
  double smoother_weight = 4.0 / 3.0;  // omega = weight / (Gershgorin bound of D^-1 A)
  // Coarse-level cycles per level: 1 = V-cycle, 2 = W-cycle. The aggregates are large (a row has about 30
  // neighbours, so a level is 10 to 20 times smaller than the one above it), and one cycle leaves much of the
  // coarse error; the W-cycle needs fewer CG iterations and less time per solve (docs/results.md).
  int cycle_index = 2;
  // Reuse of the hierarchy across solves: built for one matrix, it serves at most `reuse_solves` solves (1: a new
  // hierarchy for every solve); for each later matrix only the finest level is refreshed (its Jacobi weights from
  // the new matrix, the prolongator's rows carried over to the new set of unknowns), which keeps the cycle SPD. It is
  // rebuilt sooner once a solve takes more than `rebuild_growth` times the CG iterations of the first solve after
  // the last build.
  int reuse_solves = 1;
  double rebuild_growth = 2.0;
  // On the finest level the smoother and the residual it restricts read the matrix with its couplings to pairs at
  // least `smoother_radius` spacings apart (CsrView::weak_first) added to the diagonal: the cycle is then one for a
  // matrix with the same row sums and fewer entries, still symmetric and positive definite. 1.9 keeps the first two
  // shells of the lattice (l0 and sqrt(2) l0); each lumped coupling of the standard Laplacian at re = 3.1 l0 is at
  // most 3 % of the diagonal (docs/results.md). 0: the full rows.
  double smoother_radius = 1.9;
};

class SmoothedAggregationAmg : public Preconditioner {
 public:
  explicit SmoothedAggregationAmg(AmgOptions options = {}) : options_(options) {}

  void setup(const CsrView& a) override;
  void prepare(const CsrView& a, const std::vector<int>& previous_row) override;
  void solved(int iterations) override;
  bool startsAfresh() const override { return rebuild_next_ || levels_.empty(); }
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override;
  bool ok() const override { return ok_; }
  double weakCouplingRadius() const override { return options_.smoother_radius; }
  std::string describe() const override;

  // Hierarchies built, and solves that reused one, since construction.
  long builds() const override { return builds_; }
  long reuses() const { return reuses_; }
  int levels() const { return static_cast<int>(levels_.size()) + 1; }
  // Sum of the nonzeros of every level's matrix over the finest level's.
  double operatorComplexity() const;

 private:
  struct Level {
    CsrMatrix a;                      // this level's matrix (empty on the finest: that is the input, fine_)
    CsrMatrix prolongation;           // coarse -> this level
    CsrMatrix restriction;            // its transpose
    Eigen::VectorXd omega_over_diag;  // the Jacobi step omega / a_ii
    // Work space of the cycle.
    mutable Eigen::VectorXd residual, coarse_rhs, coarse_x, swept, coarse_residual, coarse_step;
  };
  // In the team of the CG solve (mps/team.hpp), or by one thread alone: a level too small to share runs its whole
  // cycle, coarser levels included, on one thread behind a single barrier.
  void cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x, team::Run run) const;
  // x ~ A_l^-1 b by cycle_index cycles of level l (x from 0; one cycle on the coarsest level, which is exact).
  void coarseCorrection(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x, team::Run run) const;
  void sizeWorkspace();  // every level's vectors at their level's size
  // The finest level's Jacobi weights, and the lumped diagonal where the smoother lumps (AmgOptions::
  // smoother_radius).
  void setFineSmoother(const CsrView& a);
  bool lumpsFineLevel() const { return !fine_lumped_.empty(); }
  // The hierarchy of an earlier matrix for the new matrix `a` (see AmgOptions::reuse_solves).
  void refreshFinestLevel(const CsrView& a, const std::vector<int>& previous_row);
  CsrView matrixAt(std::size_t level) const { return level == 0 ? fine_ : levels_[level].a.view(); }

  AmgOptions options_;
  CsrView fine_;               // the matrix of the last setup, not copied
  std::vector<double> fine_lumped_;  // per row of fine_: its diagonal plus its weak couplings (empty: no lumping)
  // Where the smoother lumps: each row's other couplings, copied out of fine_ into rows of their own, so that a
  // sweep streams them alone rather than a third of every row of fine_.
  CsrMatrix fine_near_;
  std::vector<Level> levels_;  // all but the coarsest
  Eigen::SparseMatrix<double> coarsest_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse_solver_;
  std::vector<long> level_unknowns_, level_nonzeros_;
  bool ok_ = true;
  bool rebuild_next_ = true;
  int solves_since_build_ = 0, iterations_after_build_ = -1;
  long builds_ = 0, reuses_ = 0;
};

}  // namespace mpsv::mps
