#pragma once
// Charge model of the print-process paper §6 (last part) and the development-nip paper ("Charge
// Model"): contacts are resistors, particles near the DI-drum are capacitors to it, and each
// particle charges through its least-resistance path to the grounded imaging roller as a 1-D RC
// circuit. Derivations, limits, choices and parameter suggestions: docs/physics-charge.md.
//
// Nodes are toner particles (rigid bodies) by storage index 0..n-1, each with a stable ID that
// breaks ties, so every result depends on the physics only (not on storage or edge order).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tonerdem::kernels {

/// Toner–toner contact: a resistor R_tt between nodes a and b [ohm], 0 < R <= +inf.
struct ResistorEdge {
  std::uint32_t a = 0, b = 0;
  double resistance = 0.0;
};

/// Toner–imaging-roller contact: a resistor R_ti from the node to ground [ohm], 0 < R <= +inf.
struct GroundEdge {
  std::uint32_t node = 0;
  double resistance = 0.0;
};

/// `GroundPaths::next` of a node whose path starts with one of its own ground edges.
inline constexpr std::uint32_t kNextIsGround = 0xFFFFFFFEu;
/// `GroundPaths::next` of a node without a conducting path.
inline constexpr std::uint32_t kNoPath = 0xFFFFFFFFu;

/// Least-resistance paths to ground, per node.
struct GroundPaths {
  std::vector<double> resistance;   ///< R_path [ohm]; +inf when no path
  std::vector<std::uint32_t> next;  ///< next node toward ground, kNextIsGround or kNoPath
};

/// Reusable buffers of the path search (kept between calls to avoid reallocation).
struct PathScratch {
  struct Link {
    std::uint32_t to = 0;
    double resistance = 0.0;
  };
  struct Label {
    double resistance = 0.0;
    std::uint32_t id = 0, node = 0;
  };
  std::vector<std::uint32_t> offsets, cursor;
  std::vector<Link> links;
  std::vector<Label> heap;
  std::vector<std::uint8_t> settled;
};

/// Multi-source Dijkstra from the ground over the contact graph:
///   R_path(v) = min over paths ground -> v of the series sum R_ti + R_tt + ... + R_tt,
/// accumulated from the ground outward (r <- r + R edge by edge), so the floating-point sum of a
/// path is canonical; floating-point addition of R >= 0 is monotone, hence the result is exactly
/// the minimum of those sums over all paths (no path: +inf). Nodes are settled in increasing
/// (R_path, stable ID); `next` is the first-settled neighbour, lowest stable ID on exact ties
/// (a ground edge first), so it is canonical too and follows a tree toward ground. Parallel
/// edges are not combined: a path uses one contact (the least resistance). O((n + E) log n).
/// Throws std::invalid_argument for a node index >= n or a resistance not in (0, +inf].
void least_resistance_to_ground(std::size_t n, const std::uint32_t* stable_id,
                                const std::vector<ResistorEdge>& edges,
                                const std::vector<GroundEdge>& ground, PathScratch& scratch,
                                GroundPaths& out);

/// One exact step of each node's 1-D circuit, with the drum voltage V_d held over the step:
///   ground --R_path-- particle (potential u) --(C || R_ul)-- drum track at V_d,
/// state q = C (u - V_d) (charge on the particle's plate). KCL at the particle:
///   dq/dt = -u/R_path - (u - V_d)/R_ul,  i.e.  dq/dt = -(q - q_inf)/tau,
///   1/tau = (1/R_path + 1/R_ul)/C,  q_inf = -C V_d R_ul/(R_ul + R_path),
/// solved exactly: q <- q exp(-dt/tau) + q_inf (1 - exp(-dt/tau)) (the second factor by expm1),
/// stable for any dt, q = q_inf exactly once dt/tau > 745 (exp underflows).
/// Limits: R_path = R_ul = inf, the charge is frozen; R_path = inf, pure leakage decay with
/// tau = R_ul C; C = 0 (not coupled to the drum), the charge is kept unchanged. A change of C
/// between steps conserves q (u follows from q/C). Output delta_v = V_d - u = -q/C, the
/// particle-to-drum voltage for the electric force (0 when C = 0).
/// Preconditions: r_path, r_leak in (0, +inf], capacitance >= 0 [F], dt >= 0 [s]. Data-parallel
/// over nodes (OpenMP), each node writes its own outputs only.
void update_charges(std::size_t n, const double* r_path, const double* capacitance,
                    const double* r_leak, double v_drum, double dt, double* charge,
                    double* delta_v);

/// Tangential bins along the drum: bin k spans [origin + k w, origin + (k+1) w).
struct ScreeningBins {
  double origin = 0.0;     ///< x of a bin edge [m]
  double bin_width = 0.0;  ///< w > 0 [m]; with a period, shrunk to tile it exactly
  double period = 0.0;     ///< > 0: x periodic with this period (x wrapped into one period)
};

/// Reusable buffers of the screening rule: the winner of each bin.
struct ScreeningScratch {
  struct Winner {
    double gap = 0.0;
    std::uint32_t id = 0, node = 0;
  };
  std::vector<Winner> winner;
};

/// Screening ("only the outer front particles nearest the drum are charged"): a depth buffer of
/// the particles' silhouettes seen from the drum. Node i (centre x_i along the drum, radius R_i,
/// surface gap g_i to the drum, negative when overlapping) covers the bins meeting
/// [x_i - R_i, x_i + R_i]; its local gap in bin k is that of its surface point nearest the drum
/// inside the bin,
///   h_ik = g_i + R_i - sqrt(R_i^2 - (X_k - x_i)^2),  X_k = clamp(x_i, bin edges),
/// which is g_i in the bin holding its centre. Each bin is won by the smallest h_ik (lowest stable
/// ID on ties); node i is exposed (1) iff it wins at least one bin and g_i < range, else 0.
/// The caller sets C_i = 0 for unexposed nodes. Open: one bin per w over the span of all
/// silhouettes (memory ~ span/w). Periodic: requires 2 R_i < period.
/// Throws std::invalid_argument for bin_width <= 0 or period < 0.
void mark_exposed(std::size_t n, const double* x, const double* gap, const double* radius,
                  const std::uint32_t* stable_id, const ScreeningBins& bins, double range,
                  ScreeningScratch& scratch, std::uint8_t* exposed);

}  // namespace tonerdem::kernels
