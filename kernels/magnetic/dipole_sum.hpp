#pragma once
// Dipole-dipole interactions of the magnetized toner (paper eq. 5.20, 5.23-5.24): for every
// particle i, the field of the others at its centre and the force on its moment,
//   B_a(x_i) = sum_{j != i} B_j(x_i),    F_a,i = sum_{j != i} (m_i . grad) B_j(x_i),
// with r = x_i - x_j and the closed forms of kernels/magnetic/dipole.hpp. Formulas, the cut-off
// study that sets the default r_c and the self-consistency choice: docs/physics-dipoles.md.
//
// Preconditions (all functions): distinct centres; coordinates of periodic dimensions wrapped into
// the box (as the engine does every step: PeriodicBox::min_image needs |d| < 1.5 period).
// Output arrays are indexed like the inputs; fx/fy may be null (field only).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "kernels/magnetic/dipole.hpp"
#include "kernels/magnetic/dipole_group_sums.hpp"
#include "kernels/views.hpp"

namespace tonerdem::kernels::magnetic {

/// Default cut-off radius in units of the mean particle spacing (about the mean diameter in a
/// dense toner layer): the smallest tested r_c with at most 1% RMS force error in every tested
/// layer (periodic, open, strip; aligned and random moments), worst 0.6% (docs/physics-dipoles.md
/// §3).
inline constexpr double kDefaultCutoffSpacings = 8.0;

/// O(N^2) reference: every pair, each partner j at its minimum image only (one image: no lattice
/// sum over the periodic copies, so in a periodic box the sum runs over the square of side L
/// centred on x_i, not over the infinite lattice). Summation order: storage order of j.
void dipole_sums_direct(std::size_t n, const double* x, const double* y, const double* mx,
                        const double* my, const PeriodicBox& box, double* out_bx, double* out_by,
                        double* out_fx, double* out_fy);

/// Truncated sum over a cell list with cells >= r_c (hard cut-off: partner j counts when its
/// minimum image is closer than r_c; for r_c <= period/2 that is the disc of radius r_c).
/// Data-parallel over groups of up to eight particles of a cell (OpenMP; each particle writes
/// only its own outputs), each group summed by one kernel of dipole_group_sums.hpp.
///
/// Determinism: particles are binned into cells whose geometry depends only on the positions
/// (open dimensions: their bounding box), each cell's members are sorted by stable ID, and a
/// particle visits the 3 x 3 neighbour cells in a fixed spatial order (rows bottom to top, cells
/// left to right). Its floating-point summation order therefore depends only on positions and
/// IDs: results are bitwise identical at any thread count and for any storage order. IDs must be
/// unique. When r_c covers the whole box (open: r_c > bounding-box diagonal; periodic: r_c >
/// half the box diagonal) every pair is included and the result equals dipole_sums_direct to
/// round-off (the order of the terms differs).
class DipoleCellSum {
 public:
  /// The group kernel: AVX-512 where the CPU has it; the baseline gives the same bits.
  explicit DipoleCellSum(DipoleGroupKernel kernel = dipole_group_kernel_for_this_cpu())
      : kernel_(kernel) {}

  /// Throws std::invalid_argument unless r_c is positive and finite.
  void compute(std::size_t n, const std::uint32_t* id, const double* x, const double* y,
               const double* mx, const double* my, const PeriodicBox& box, double r_c,
               double* out_bx, double* out_by, double* out_fx, double* out_fy);

 private:
  void bin(std::size_t n, const std::uint32_t* id, const double* x, const double* y,
           const double* mx, const double* my, const PeriodicBox& box, double r_c);

  DipoleGroupKernel kernel_;
  int nx_ = 1, ny_ = 1;
  bool periodic_x_ = false, periodic_y_ = false;
  std::vector<std::uint32_t> cell_of_;       ///< cell of each particle (storage order)
  std::vector<std::uint32_t> cell_start_;    ///< prefix offsets of the cells in the binned order
  std::vector<std::uint32_t> order_;         ///< storage index of each binned slot
  std::vector<std::uint32_t> group_first_;   ///< first binned slot of each group (in one cell)
  std::vector<double> xs_, ys_, mxs_, mys_;  ///< positions and moments in the binned order
};

/// The magnetization curve as the iteration sees it: the moment [A m^2] of particle i (storage
/// index) in the total field b [T], e.g. magnetic_moment(params, b, volume[i]). Called
/// concurrently from several threads: it must be a pure function.
using MomentCurve = std::function<Vec2(std::size_t i, Vec2 b)>;

struct SelfConsistencyParams {
  double tolerance = 1e-10;  ///< stop when max_i |m_i^{k+1} - m_i^k| <= tolerance max_i |m_i^{k+1}|
  int max_iterations = 100;  ///< >= 1
};

struct SelfConsistencyResult {
  int iterations = 0;   ///< field evaluations done
  double change = 0.0;  ///< the last relative change max|dm| / max|m|
  bool converged = false;
};

/// Fixed-point (Jacobi) iteration m^{k+1} = curve(B_m + B_a(m^k)) with B_a the cell sum of
/// radius r_c. mx, my hold the initial guess on entry (the previous step's moments, or
/// curve(B_m)) and the last iterate on return. The map is a contraction in the max norm with
/// factor q <= chi V/(4 pi) max_i sum_j 2/r_ij^3 (chi: the curve's largest slope, V: the largest
/// particle volume): q <= 0.92 chi for touching equal spheres on a hexagonal layer, so convergence
/// is guaranteed for chi < 1.09, and the error after k steps is <= q^k/(1-q) |m^1 - m^0|. The
/// asymptotic rate is the spectral radius of the linearized map, 0.25 chi on that layer
/// (docs/physics-dipoles.md §4).
SelfConsistencyResult self_consistent_moments(std::size_t n, const std::uint32_t* id,
                                              const double* x, const double* y, const double* bm_x,
                                              const double* bm_y, const PeriodicBox& box,
                                              double r_c, const MomentCurve& curve,
                                              const SelfConsistencyParams& params,
                                              DipoleCellSum& sum, double* mx, double* my);

}  // namespace tonerdem::kernels::magnetic
