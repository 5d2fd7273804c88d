#include "core/field_map_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/io/hdf5_file.hpp"

namespace tonerdem {
namespace {

using kernels::magnetic::FieldMap;
using kernels::magnetic::FieldMapGrid;

constexpr std::size_t kMaxNodes = 100'000'000;
constexpr double kGridTolerance = 1e-3;  // [spacings]
constexpr double kMaxField = 1e3;        // [T], beyond any magnet: keeps the gradients finite
constexpr double kMinSpacing = 1e-9;     // [m]
constexpr std::array<const char*, 4> kColumns = {"x", "y", "Bx", "By"};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError("field map '" + path + "': " + what);
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

bool parse_double(std::string_view text, double& value) {
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc{} && end == text.data() + text.size() && !text.empty();
}

/// A header names the columns x, y, Bx, By (case-insensitive), each optionally followed by a unit.
bool is_header_for_columns(const std::vector<std::string_view>& fields) {
  const auto lower = [](std::string_view text) {
    std::string out(text);
    for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return out;
  };
  if (fields.size() != kColumns.size()) return false;
  for (std::size_t c = 0; c < fields.size(); ++c) {
    if (lower(fields[c].substr(0, fields[c].find_first_of(" \t[("))) != lower(kColumns[c])) {
      return false;
    }
  }
  return true;
}

struct Row {
  std::array<double, 4> v;  // x, y, Bx, By
  std::size_t line;
};

struct Axis {
  double origin = 0.0, spacing = 0.0;
  std::size_t n = 0;
};

/// Grid nodes along one axis: the distinct coordinates, grouped at gaps above 1/4 of the largest.
Axis detect_axis(std::vector<double> c, const char* name, const std::string& path) {
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  double max_gap = 0.0;
  for (std::size_t k = 1; k < c.size(); ++k) max_gap = std::max(max_gap, c[k] - c[k - 1]);
  std::size_t n = 1;
  for (std::size_t k = 1; k < c.size(); ++k) n += c[k] - c[k - 1] > 0.25 * max_gap ? 1 : 0;
  if (n < FieldMap::kMinNodes) {
    fail(path,
         "fewer than 4 x 4 nodes: only " + std::to_string(n) + " distinct " + name + " value(s)");
  }
  const double spacing = (c.back() - c.front()) / static_cast<double>(n - 1);
  if (!(spacing >= kMinSpacing)) {
    fail(path, std::string("the ") + name + " spacing " + num(spacing) + " m is below 1e-9 m");
  }
  return {c.front(), spacing, n};
}

/// Index of coordinate v on the axis; InputError if it is more than the tolerance off a node.
std::size_t node_index(const Axis& a, double v, const char* name, std::size_t line,
                       const std::string& path) {
  const double f = (v - a.origin) / a.spacing;
  const double i = std::round(f);
  if (!(std::abs(f - i) <= kGridTolerance)) {
    fail(path, "line " + std::to_string(line) + ": irregular grid: " + name + " = " + num(v) +
                   " is " + num(std::abs(f - i)) + " spacings off the regular grid " + name +
                   "0 + i h (" + name + "0 = " + num(a.origin) + ", h = " + num(a.spacing) + ")");
  }
  return static_cast<std::size_t>(i);
}

std::vector<Row> read_csv_rows(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "does not exist or is not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened for reading");
  std::vector<Row> rows;
  std::string text;
  bool first_content = true;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    const std::string_view content = trim(text);
    if (content.empty() || content.front() == '#') continue;
    const std::vector<std::string_view> fields = split(content);
    // The first line is a header candidate when none of its fields is a number.
    if (std::exchange(first_content, false) &&
        std::none_of(fields.begin(), fields.end(), [](std::string_view f) {
          double v = 0.0;
          return parse_double(f, v);
        })) {
      if (is_header_for_columns(fields)) continue;
      fail(path, "line " + std::to_string(line) +
                     ": the header must name the columns x, y, Bx, By in this order, found '" +
                     std::string(content) + "'");
    }
    if (fields.size() != kColumns.size()) {
      fail(path, "line " + std::to_string(line) + ": expected 4 comma-separated columns " +
                     "(x, y, Bx, By), found " + std::to_string(fields.size()));
    }
    Row row{{}, line};
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string where = "line " + std::to_string(line) + ", column " +
                                std::to_string(c + 1) + " (" + kColumns[c] + "): ";
      if (!parse_double(fields[c], row.v[c])) {
        fail(path, where + "'" + std::string(fields[c]) + "' is not a number");
      }
      if (!std::isfinite(row.v[c])) fail(path, where + "value " + num(row.v[c]) + " is not finite");
      if (c >= 2 && std::abs(row.v[c]) > kMaxField) {
        fail(path, where + "value " + num(row.v[c]) + " T is beyond +-1e3 T");
      }
    }
    rows.push_back(row);
  }
  if (in.bad()) fail(path, "read error");
  if (rows.empty()) fail(path, "no data rows");
  return rows;
}

}  // namespace

FieldMap load_field_map_csv(const std::string& path) {
  const std::vector<Row> rows = read_csv_rows(path);
  std::vector<double> xs(rows.size()), ys(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    xs[k] = rows[k].v[0];
    ys[k] = rows[k].v[1];
  }
  const Axis ax = detect_axis(std::move(xs), "x", path), ay = detect_axis(std::move(ys), "y", path);
  // (node index, row) sorted by node: duplicates are neighbours, the first gap is a missing node.
  std::vector<std::pair<std::size_t, std::size_t>> nodes(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t i = node_index(ax, rows[k].v[0], "x", rows[k].line, path);
    const std::size_t j = node_index(ay, rows[k].v[1], "y", rows[k].line, path);
    nodes[k] = {j * ax.n + i, k};
  }
  std::sort(nodes.begin(), nodes.end());
  const auto node_name = [&](std::size_t node) {
    const std::size_t i = node % ax.n, j = node / ax.n;
    return "(i, j) = (" + std::to_string(i) + ", " + std::to_string(j) + ") at (x, y) = (" +
           num(ax.origin + static_cast<double>(i) * ax.spacing) + ", " +
           num(ay.origin + static_cast<double>(j) * ay.spacing) + ")";
  };
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (k > 0 && nodes[k].first == nodes[k - 1].first) {
      fail(path, "line " + std::to_string(rows[nodes[k].second].line) + ": duplicate node " +
                     node_name(nodes[k].first) + ", first given on line " +
                     std::to_string(rows[nodes[k - 1].second].line));
    }
  }
  const std::size_t expected = ax.n * ay.n;
  std::size_t missing = nodes.size();  // nodes are distinct and sorted: node k == k until a gap
  for (std::size_t k = 0; k < nodes.size() && missing == nodes.size(); ++k) {
    if (nodes[k].first != k) missing = k;
  }
  if (missing < expected) {
    fail(path, "missing node " + node_name(missing) + ": a regular " + std::to_string(ax.n) +
                   " x " + std::to_string(ay.n) + " grid needs " + std::to_string(expected) +
                   " rows, found " + std::to_string(rows.size()));
  }
  std::vector<double> bx(expected), by(expected);
  for (const auto& [node, k] : nodes) {
    bx[node] = rows[k].v[2];
    by[node] = rows[k].v[3];
  }
  try {
    return FieldMap({ax.origin, ay.origin, ax.spacing, ay.spacing, ax.n, ay.n}, bx, by);
  } catch (const std::invalid_argument& e) {  // e.g. a grid that overflows the double range
    fail(path, e.what());
  }
}

FieldMap load_field_map_hdf5(const std::string& path) {
  try {
    const io::Hdf5File file = io::Hdf5File::open_read(path);
    const std::vector<std::uint64_t> shape = file.dims("/Bx");
    if (shape.size() != 2) {
      fail(path,
           "/Bx must be a 2-D dataset (ny x nx), its rank is " + std::to_string(shape.size()));
    }
    if (file.dims("/By") != shape) fail(path, "/Bx and /By differ in shape");
    const std::size_t ny = shape[0], nx = shape[1];
    const std::string dims = std::to_string(ny) + " x " + std::to_string(nx) + " (ny x nx)";
    if (nx < FieldMap::kMinNodes || ny < FieldMap::kMinNodes) {
      fail(path, "fewer than 4 x 4 nodes: /Bx is " + dims);
    }
    if (nx > kMaxNodes / ny) fail(path, "more than 1e8 nodes: /Bx is " + dims);
    std::array<double, 4> attr{};
    constexpr std::array<const char*, 4> kNames = {"x0", "y0", "hx", "hy"};
    for (std::size_t k = 0; k < kNames.size(); ++k) {
      attr[k] = file.get_attribute_double("/", kNames[k]);
      if (!std::isfinite(attr[k]))
        fail(path, std::string("attribute ") + kNames[k] + " is not finite");
      if (k >= 2 && !(attr[k] >= kMinSpacing)) {
        fail(path, std::string("attribute ") + kNames[k] + " = " + num(attr[k]) +
                       " must be a positive spacing of at least 1e-9 m");
      }
    }
    const std::vector<double> bx = file.read_doubles("/Bx"), by = file.read_doubles("/By");
    for (const auto& [values, name] : {std::pair{&bx, "/Bx"}, std::pair{&by, "/By"}}) {
      const auto bad = std::find_if(values->begin(), values->end(), [](double v) {
        return !(std::abs(v) <= kMaxField);  // NaN, inf or beyond any magnet
      });
      if (bad != values->end()) {
        const auto k = static_cast<std::size_t>(bad - values->begin());
        fail(path, std::string(name) + "[" + std::to_string(k / nx) + "][" +
                       std::to_string(k % nx) + "] (row = y index, column = x index) is " +
                       num(*bad) + (std::isfinite(*bad) ? " T, beyond +-1e3 T" : ", not finite"));
      }
    }
    return FieldMap({attr[0], attr[1], attr[2], attr[3], nx, ny}, bx, by);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // HDF5 failures on odd objects, FieldMap's own checks
    fail(path, e.what());
  }
}

void save_field_map_hdf5(const FieldMap& map, const std::string& path) {
  const FieldMapGrid& g = map.grid();
  std::vector<double> bx(g.nx * g.ny), by(g.nx * g.ny);
  for (std::size_t j = 0; j < g.ny; ++j) {
    for (std::size_t i = 0; i < g.nx; ++i) {
      const kernels::magnetic::Vec2 b = map.node_b(i, j);
      bx[j * g.nx + i] = b.x;
      by[j * g.nx + i] = b.y;
    }
  }
  io::Hdf5File file = io::Hdf5File::create(path);
  file.write_matrix("/Bx", bx, g.ny, g.nx);
  file.write_matrix("/By", by, g.ny, g.nx);
  file.set_attribute("/", "x0", g.x0);
  file.set_attribute("/", "y0", g.y0);
  file.set_attribute("/", "hx", g.hx);
  file.set_attribute("/", "hy", g.hy);
  file.commit();
}

}  // namespace tonerdem
