#pragma once
// The dipole sums (dipole_sum.hpp) of one group of up to eight particles of a cell over the cells
// around it: in the x86-64 baseline's scalar code and, where the CPU has it, in AVX-512 vectors
// whose lanes are the group's particles. All particles of a cell meet the same partners in the
// same order (cell by cell, by ID inside a cell), so each lane adds the terms of its particle in
// the scalar order; the kernels are compiled without FMA contraction, so both versions give the
// same bits (tests/validation/test_dipole_sum.cpp).
#include <cstdint>

#include "kernels/views.hpp"

namespace tonerdem::kernels::magnetic {

/// Particles per group: one AVX-512 vector of doubles.
inline constexpr std::uint32_t dipole_group = 8;

/// The particles in the cell sum's binned order, and where each cell's slots start
/// (cell_start[c] to cell_start[c + 1]).
struct BinnedDipoles {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* mx = nullptr;
  const double* my = nullptr;
  const std::uint32_t* cell_start = nullptr;
};

/// The binned slots [first, first + count) of one cell, count <= dipole_group, and the cells whose
/// particles are its partners, in the summation order.
struct DipoleGroup {
  std::uint32_t first = 0, count = 0;
  const std::uint32_t* cells = nullptr;
  int n_cells = 0;
};

/// The field B_a and force F_a of lane l's particle (slot first + l); force only when asked for.
struct DipoleGroupSums {
  double bx[dipole_group], by[dipole_group], fx[dipole_group], fy[dipole_group];
};

/// Sums over the partners s != slot within r_c (|d|^2 < rc2, d the minimum image of x_i - x_s).
using DipoleGroupKernel = void (*)(const BinnedDipoles& d, const DipoleGroup& g,
                                   const PeriodicBox& box, double rc2, bool force,
                                   DipoleGroupSums& out);

DipoleGroupKernel dipole_group_kernel_baseline();
/// The AVX-512 kernel where the CPU runs it, else the baseline.
DipoleGroupKernel dipole_group_kernel_for_this_cpu();

}  // namespace tonerdem::kernels::magnetic
