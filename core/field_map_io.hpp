#pragma once
// Field-map files for kernels::magnetic::FieldMap (docs/physics-magnetic.md §2). SI units: m, T.
//
// HDF5 layout (written by save_field_map_hdf5, read by load_field_map_hdf5):
//   /Bx, /By            2-D float datasets, ny x nx (row j = y index, column i = x index), so that
//                       the row-major element j nx + i is node (x0 + i hx, y0 + j hy)  [T]
//   attributes on "/":  x0, y0 (first node), hx, hy (spacing > 0), numeric scalars  [m]
//   at least 4 x 4 nodes, at most 1e8; spacings >= 1e-9 m; every value finite, |B| <= 1e3 T.
//
// CSV layout (load_field_map_csv): one node per line, four comma-separated columns x, y, Bx, By
// ([m], [m], [T], [T]), the nodes of a complete regular grid in any order. Blank lines and lines
// starting with '#' are skipped; an optional first line is a header naming the columns x, y, Bx,
// By in this order (case-insensitive; a unit suffix such as "x [m]" is allowed). The grid is
// detected from the coordinates: the distinct x (resp. y) values, grouped where they differ by
// less than a quarter of the largest gap, give nx (ny), x0 = min x and hx = (max x - min x)/(nx-1);
// every coordinate must then lie within 1e-3 spacings of a node x0 + i hx (this absorbs the
// rounding of printed coordinates; a position error of 1e-3 hx changes B by 1e-3 hx |grad B|).
// As for HDF5: spacings >= 1e-9 m, |Bx|, |By| <= 1e3 T (beyond any magnet; keeps grad B finite).
//
// Every malformed file throws tonerdem::InputError naming the file and the problem (and, for
// CSV, the line and column): missing or unreadable file, not HDF5, missing or misshapen dataset
// or attribute, a spacing below 1e-9 m, a field that is not a number, NaN, inf or beyond 1e3 T,
// a wrong number of columns, an irregular grid, a duplicate or missing node, fewer than 4 x 4
// nodes.
#include <string>

#include "kernels/magnetic/field_map.hpp"

namespace tonerdem {

/// Loads an HDF5 field map (layout above).
kernels::magnetic::FieldMap load_field_map_hdf5(const std::string& path);

/// Loads a CSV field map (layout above).
kernels::magnetic::FieldMap load_field_map_csv(const std::string& path);

/// Writes `map` in the HDF5 layout above, atomically (via `path + ".partial"`).
void save_field_map_hdf5(const kernels::magnetic::FieldMap& map, const std::string& path);

}  // namespace tonerdem
