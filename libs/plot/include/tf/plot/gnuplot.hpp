#pragma once
// Figures as gnuplot scripts: 2-D and 3-D line plots, several series per panel, several
// panels stacked in one PNG (multiplot). Data comes from CSV files (plot::Table); the
// script refers to them by path and 1-based column. Rendering runs the Debian `gnuplot`
// (gnuplot-nox) with the `pngcairo` terminal, or `png` when cairo is missing.
#include <filesystem>
#include <string>
#include <vector>

#include "tf/plot/table.hpp"

namespace tf::plot {

struct Series {
  std::string title;
  std::filesystem::path data_file;  ///< CSV with a header line
  int x_column = 1;                 ///< 1-based
  int y_column = 2;
  int z_column = 0;                 ///< 3-D panels only
  std::string style = "lines";      ///< gnuplot `with` clause: lines, points, linespoints, steps
  double line_width = 1.5;
  /// Dashed line (e.g. a reference against the flown trajectory).
  bool dashed = false;

  /// A series over the named columns of `table`, which is (or will be) written to `file`.
  static Series of(const Table& table, const std::filesystem::path& file, const std::string& x,
                   const std::string& y, const std::string& title);
  static Series of3(const Table& table, const std::filesystem::path& file, const std::string& x,
                    const std::string& y, const std::string& z, const std::string& title);
};

/// A shaded stretch of a 2-D panel's x axis, labelled at its top (e.g. the in- and
/// out-of-distribution spans of a test period, Fig. 5.6), drawn behind the series.
struct Band {
  double from_x = 0.0;
  double to_x = 0.0;
  std::string label;
};

struct Panel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string z_label;
  bool three_d = false;
  /// Same scale on every axis (trajectories); 2-D: `set size ratio -1`, 3-D: `view equal xyz`.
  bool equal_axes = false;
  /// Reverse an axis (e.g. NED down plotted as up).
  bool reverse_y = false;
  bool reverse_z = false;
  std::vector<Series> series;
  std::vector<Band> bands;  ///< 2-D panels only
};

struct Figure {
  std::string title;
  int width_px = 1000;
  int height_px = 600;
  std::vector<Panel> panels;  ///< stacked top to bottom
  /// Throws std::invalid_argument naming the field (no panels, a panel without series,
  /// a 3-D series without z, sizes outside 100..10000 px, bad columns, a band that is
  /// empty, not finite or on a 3-D panel).
  void validate() const;
};

/// The gnuplot script that draws `figure` into `png` with `terminal` ("pngcairo" or "png").
std::string gnuplot_script(const Figure& figure, const std::filesystem::path& png,
                           const std::string& terminal = "pngcairo");

/// "pngcairo" if this gnuplot has it, else "png"; throws std::runtime_error when gnuplot
/// is missing or has neither (naming the Debian package).
std::string png_terminal();

/// Writes the script beside the PNG (same name, .gp) and runs gnuplot on it; throws
/// std::runtime_error with gnuplot's messages when it fails or writes no image.
void render(const Figure& figure, const std::filesystem::path& png, const std::string& terminal);

}  // namespace tf::plot
