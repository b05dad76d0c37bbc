#pragma once
// The gnuplot side of `trustfly analyze`: each
// function returns a gnuplot script that reads the CSVs the command wrote; run_gnuplot()
// saves it beside them and runs gnuplot (Debian gnuplot-nox, pngcairo terminal).
#include <filesystem>
#include <string>
#include <vector>

namespace tf::report::analysis_plot {

/// A 2-D embedding coloured by wind: CSV columns x_column, y_column, colour_column (1-based).
struct ScatterPanel {
  std::string csv;  ///< file name in the output directory
  std::string title;
  int x_column = 0;
  int y_column = 0;
  int colour_column = 0;
};

/// One PNG with the panels on a grid (Fig. 5.7: (a) readout, (b)-(f) layers).
std::string scatter_script(const std::string& png, const std::vector<ScatterPanel>& panels,
                           const std::string& colour_label);

/// Fig. 5.3: per layer (one row each) the unit's state from every initial condition
/// (CSV columns 3 .. 3 + runs - 1 against column 2, time) and the distances to the
/// zero-start run (the next runs - 1 columns, log scale).
struct EspPanel {
  std::string csv;
  std::string title;
  int runs = 0;  ///< N_ic + 1
};
/// Both columns are drawn over [t_begin_s, t_end_s].
std::string esp_script(const std::string& png, const std::vector<EspPanel>& layers, int unit, double t_begin_s,
                       double t_end_s);

/// Writes `script` to dir/script_name and runs `gnuplot script_name` in dir. Throws
/// std::runtime_error if gnuplot cannot be started or fails (with its exit status).
void run_gnuplot(const std::filesystem::path& dir, const std::string& script_name, const std::string& script);

}  // namespace tf::report::analysis_plot
