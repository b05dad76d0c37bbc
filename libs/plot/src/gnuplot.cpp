#include "tf/plot/gnuplot.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tf::plot {
namespace {

/// A gnuplot single-quoted string: only ' needs escaping (doubled).
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    if (c == '\n') {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "'";
}

struct Captured {
  int exit_code = -1;
  std::string output;
};

Captured run(const std::string& command) {
  Captured r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) r.output += buffer;
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

void panel_script(std::ostringstream& out, const Panel& p) {
  // Every panel starts from gnuplot's defaults (reset keeps terminal, output and multiplot).
  // The key goes below the panel, outside the data: an opaque key inside (top right)
  // painted over the series running there (Fig. 5.4's f_a north/east from ~15 s on).
  // Below rather than beside keeps the stacked panels' time axes the same width; one
  // line of extra height keeps it off the x label.
  out << "reset\nset datafile separator ','\nset datafile columnheaders\nset grid\nset key below horizontal height 1\n";
  if (!p.title.empty()) out << "set title " << quoted(p.title) << "\n";
  if (!p.x_label.empty()) out << "set xlabel " << quoted(p.x_label) << "\n";
  if (!p.y_label.empty()) out << "set ylabel " << quoted(p.y_label) << "\n";
  if (p.three_d && !p.z_label.empty()) out << "set zlabel " << quoted(p.z_label) << " rotate parallel\n";
  if (p.reverse_y) out << "set yrange [*:*] reverse\n";
  if (p.reverse_z && p.three_d) out << "set zrange [*:*] reverse\n";
  if (p.equal_axes) out << (p.three_d ? "set view equal xyz\n" : "set size ratio -1\n");
  if (p.three_d) out << "set ticslevel 0\n";
  // 5 % headroom above and below, so a constant series does not vanish into the border.
  if (!p.three_d) out << "set offsets 0, 0, graph 0.05, graph 0.05\n";
  // Bands: light fills behind the data in alternating tints, their labels inside the top
  // on two alternating lines (neighbouring short spans would print over each other).
  static constexpr const char* kBandColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd"};
  for (std::size_t b = 0; b < p.bands.size(); ++b) {
    const Band& band = p.bands[b];
    out << "set object " << b + 1 << " rect from " << band.from_x << ", graph 0 to " << band.to_x
        << ", graph 1 behind fillcolor rgb '" << kBandColours[b % 4] << "' fillstyle transparent solid 0.12 noborder\n";
    if (!band.label.empty())
      out << "set label " << b + 1 << " " << quoted(band.label) << " at " << 0.5 * (band.from_x + band.to_x)
          << ", graph " << (b % 2 == 0 ? "0.96" : "0.89") << " center front font ',9'\n";
  }
  out << (p.three_d ? "splot " : "plot ");
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    out << (i ? ", \\\n     " : "") << quoted(s.data_file.string()) << " using " << s.x_column << ":" << s.y_column;
    if (p.three_d) out << ":" << s.z_column;
    out << " with " << s.style << " lw " << s.line_width << " dt " << (s.dashed ? 2 : 1) << " title "
        << quoted(s.title);
  }
  out << "\n";
}

}  // namespace

Series Series::of(const Table& table, const std::filesystem::path& file, const std::string& x, const std::string& y,
                  const std::string& title) {
  Series s;
  s.title = title;
  s.data_file = file;
  s.x_column = table.column(x);
  s.y_column = table.column(y);
  return s;
}

Series Series::of3(const Table& table, const std::filesystem::path& file, const std::string& x, const std::string& y,
                   const std::string& z, const std::string& title) {
  Series s = of(table, file, x, y, title);
  s.z_column = table.column(z);
  return s;
}

void Figure::validate() const {
  if (width_px < 100 || width_px > 10000 || height_px < 100 || height_px > 10000)
    throw std::invalid_argument("Figure.width_px/height_px: expected 100..10000 px, got " + std::to_string(width_px) +
                                " x " + std::to_string(height_px));
  if (panels.empty()) throw std::invalid_argument("Figure.panels: expected at least one panel ('" + title + "')");
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    const std::string where = "Figure.panels[" + std::to_string(i) + "] ('" + p.title + "')";
    if (p.series.empty()) throw std::invalid_argument(where + ".series: expected at least one series");
    for (const Series& s : p.series) {
      if (s.data_file.empty()) throw std::invalid_argument(where + ": series '" + s.title + "' has no data_file");
      if (s.x_column < 1 || s.y_column < 1 || (p.three_d && s.z_column < 1))
        throw std::invalid_argument(where + ": series '" + s.title + "': columns are 1-based" +
                                    (p.three_d ? " and a 3-D panel needs z_column" : ""));
      if (s.style.empty() || s.style.find_first_of("\n;'") != std::string::npos)
        throw std::invalid_argument(where + ": series '" + s.title + "': style '" + s.style + "' is not a plot style");
    }
    for (const Band& b : p.bands) {
      if (p.three_d) throw std::invalid_argument(where + ".bands: only 2-D panels take bands");
      if (!std::isfinite(b.from_x) || !std::isfinite(b.to_x) || !(b.to_x > b.from_x))
        throw std::invalid_argument(where + ": band '" + b.label + "': expected finite from_x < to_x, got " +
                                    std::to_string(b.from_x) + " .. " + std::to_string(b.to_x));
    }
  }
}

std::string gnuplot_script(const Figure& figure, const std::filesystem::path& png, const std::string& terminal) {
  figure.validate();
  if (terminal != "pngcairo" && terminal != "png")
    throw std::invalid_argument("gnuplot_script terminal: expected pngcairo or png, got '" + terminal + "'");
  std::ostringstream out;
  out << "# written by trustfly (libs/plot): " << figure.title << "\n";
  out << "set terminal " << terminal << " size " << figure.width_px << "," << figure.height_px << " noenhanced\n";
  out << "set output " << quoted(png.string()) << "\n";
  const bool multi = figure.panels.size() > 1;
  if (multi) out << "set multiplot layout " << figure.panels.size() << ",1 title " << quoted(figure.title) << "\n";
  for (const Panel& p : figure.panels) {
    Panel panel = p;
    if (!multi && panel.title.empty()) panel.title = figure.title;
    panel_script(out, panel);
  }
  if (multi) out << "unset multiplot\n";
  out << "set output\n";
  return out.str();
}

std::string png_terminal() {
  const Captured r = run("gnuplot -e 'set terminal'");
  if (r.exit_code != 0)
    throw std::runtime_error("gnuplot is not available (Debian package gnuplot-nox; scripts/install-deps installs it): " +
                             r.output);
  if (r.output.find("pngcairo") != std::string::npos) return "pngcairo";
  if (r.output.find(" png ") != std::string::npos) return "png";
  throw std::runtime_error("gnuplot has neither the pngcairo nor the png terminal (install gnuplot-nox)");
}

void render(const Figure& figure, const std::filesystem::path& png, const std::string& terminal) {
  const std::string script = gnuplot_script(figure, png, terminal);
  auto script_path = png;
  script_path.replace_extension(".gp");
  {
    std::ofstream out(script_path);
    out << script;
    if (!out) throw std::runtime_error(script_path.string() + ": cannot write the gnuplot script");
  }
  std::filesystem::remove(png);
  const Captured r = run("gnuplot " + quoted(script_path.string()));
  std::error_code ec;
  const auto size = std::filesystem::file_size(png, ec);
  if (r.exit_code != 0 || ec || size == 0)
    throw std::runtime_error("gnuplot failed on " + script_path.string() + " (exit " + std::to_string(r.exit_code) +
                             "): " + r.output);
}

}  // namespace tf::plot
