#pragma once
// The figures tonerdem draws (docs/pictures.md says how to read them): plain structs of numbers
// and strings, independent of the simulation classes, each rendered to a PNG by one function.
//
// Text and line widths scale with the picture: font scale 1 below 700 pixels of width, 2 up to
// 1600, 3 above. Every function writes the PNG atomically (Canvas::write_png) and throws
// tonerdem::InputError for inconsistent data (sizes that do not match, an empty window, an
// unknown colour map) before anything is written, std::runtime_error when the file cannot be
// written.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace tonerdem::plot {

inline constexpr double unset = std::numeric_limits<double>::quiet_NaN();

/// The averaged coverage profile of a printed line with its sigmoid fits (papers' Fig. 9/11).
struct CoverageFigure {
  std::string title = "Coverage profile";
  std::string x_label = "position on the DI-drum (µm)";
  std::vector<double> x_um;                     ///< positions [µm], increasing
  std::vector<double> coverage;                 ///< the averaged coverage [%] at x_um
  std::vector<std::vector<double>> members;     ///< optional: each print's coverage [%] at x_um
  std::vector<double> front_fit, back_fit;      ///< the sigmoid fits sampled at x_um (empty: none)
  double front_x10 = unset, front_x90 = unset;  ///< where the front fit crosses 10 % and 90 % [µm]
  double back_x10 = unset, back_x90 = unset;    ///< the same for the back edge [µm]
  /// The coverage [%] at those points: 10% and 90% of each fit's plateau above its baseline (the
  /// papers scale the plateau to 100%; the fits are drawn over the data, unscaled).
  double front_y10 = 10.0, front_y90 = 90.0, back_y10 = 10.0, back_y90 = 90.0;
  double front_sharpness = unset, back_sharpness = unset;  ///< 10-90 % distances [µm]
  int width = 1200, height = 750;                          ///< pixels
};

/// A circle in the plane of the nip [m]; radius 0: not drawn.
struct RollerCircle {
  double cx = 0.0, cy = 0.0, radius = 0.0;
};

/// A snapshot of the nip: spheres as discs coloured by a scalar, between the two rollers (Fig. 10).
struct ParticleFigure {
  std::string title;
  std::vector<double> x, y, radius;  ///< sphere centres and radii [m]
  std::vector<double> value;         ///< one scalar per sphere (charge, force, speed, ...)
  std::string colormap = "viridis";  ///< "viridis" or "diverging"
  std::string value_label;           ///< the colour bar's title, with the unit
  /// Colour range; unset: the data's range (symmetric about 0 for "diverging").
  double value_min = unset, value_max = unset;
  RollerCircle drum;                                          ///< the DI-drum (above the nip)
  RollerCircle imaging_roller;                                ///< the imaging roller (below)
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;  ///< view window [m]
  int width = 1200;  ///< picture width [px]; the height keeps the window's aspect ratio
};

/// A scalar field on a grid as a heat map, blue (negative) - white (0) - red (positive).
struct FieldFigure {
  std::string title;
  std::string value_label;     ///< the colour bar's title, with the unit
  std::size_t nx = 0, ny = 0;  ///< grid nodes along x and y (at least 2 each)
  /// values[j * nx + i] at x_min + i (x_max - x_min) / (nx - 1), y_min + j (y_max - y_min) / (ny -
  /// 1)
  std::vector<double> values;
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;  ///< extent of the nodes [m]
  bool zero_contour = false;  ///< draw the line where the field changes sign
  int width = 1000;           ///< picture width [px]; the height keeps the extent's aspect ratio
};

struct Series {
  std::string label;  ///< legend text (empty: not in the legend)
  std::vector<double> x, y;
  std::vector<double> y_error;  ///< empty, or one half-width per point
  bool line = true, markers = true;
};

/// x-y line chart (a parameter sweep, e.g. edge sharpness vs voltage with error bars).
struct SeriesFigure {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  int width = 1000, height = 650;
};

void plot_coverage(const std::string& png, const CoverageFigure& f);
void plot_particles(const std::string& png, const ParticleFigure& f);
void plot_field(const std::string& png, const FieldFigure& f);
void plot_series(const std::string& png, const SeriesFigure& f);

}  // namespace tonerdem::plot
