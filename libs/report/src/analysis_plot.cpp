#include "tf/report/analysis_plot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace tf::report::analysis_plot {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void preamble(std::ostringstream& gp, const std::string& png, int width_px, int height_px) {
  gp << "set terminal pngcairo size " << width_px << "," << height_px << " font 'Sans,9'\n"
     << "set output " << quoted(png) << "\n"
     << "set datafile separator ','\n";
}

}  // namespace

std::string scatter_script(const std::string& png, const std::vector<ScatterPanel>& panels,
                           const std::string& colour_label) {
  const int n = static_cast<int>(panels.size());
  const int columns = n <= 1 ? 1 : (n <= 4 ? 2 : 3);
  const int rows = (n + columns - 1) / columns;
  std::ostringstream gp;
  preamble(gp, png, 480 * columns, 400 * rows);
  gp << "set palette rgbformulae 33,13,10\n"
     << "set cblabel " << quoted(colour_label) << "\n"
     << "unset key\nset size ratio -1\n"
     << "set xlabel 't-SNE 1'\nset ylabel 't-SNE 2'\n";
  if (n > 1) gp << "set multiplot layout " << rows << "," << columns << "\n";
  for (const ScatterPanel& p : panels) {
    gp << "set title " << quoted(p.title) << "\n"
       << "plot " << quoted(p.csv) << " every ::1 using " << p.x_column << ":" << p.y_column << ":" << p.colour_column
       << " with points pointtype 7 pointsize 0.4 palette\n";
  }
  if (n > 1) gp << "unset multiplot\n";
  return gp.str();
}

std::string esp_script(const std::string& png, const std::vector<EspPanel>& layers, int unit, double t_begin_s,
                       double t_end_s) {
  std::ostringstream gp;
  preamble(gp, png, 1000, 260 * static_cast<int>(layers.size()));
  gp << "unset key\nset xlabel 'time (s)'\n"
     << "set xrange [" << t_begin_s << ":" << t_end_s << "]\n"
     << "set multiplot layout " << layers.size() << ",2\n";
  for (const EspPanel& l : layers) {
    gp << "set title " << quoted(l.title + ": unit " + std::to_string(unit) + " from each initial state") << "\n"
       << "unset logscale y\nset ylabel 'x'\n"
       << "plot for [c=3:" << 2 + l.runs << "] " << quoted(l.csv) << " every ::1 using 2:c with lines lw 1\n"
       << "set title " << quoted(l.title + ": |x_0 - x_j| (5.13)") << "\n"
       << "set logscale y\nset ylabel 'distance'\n"
       << "plot for [c=" << 3 + l.runs << ":" << 1 + 2 * l.runs << "] " << quoted(l.csv)
       << " every ::1 using 2:(column(c) > 0 ? column(c) : NaN) with lines lw 1\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
}

void run_gnuplot(const std::filesystem::path& dir, const std::string& script_name, const std::string& script) {
  const std::filesystem::path script_path = dir / script_name;
  {
    std::ofstream out(script_path);
    out << script;
    if (!out) throw std::runtime_error("cannot write " + script_path.string());
  }
  // gnuplot resolves the CSV names relative to its working directory: run it in `dir`.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::string program = "gnuplot";
  std::string argument = script_name;
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw std::runtime_error("cannot start gnuplot (" + std::string(std::strerror(rc)) +
                             "); install gnuplot-nox (scripts/install-deps) or pass --no-plots; the script is " +
                             script_path.string());
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("gnuplot failed on " + script_path.string() + " (status " + std::to_string(status) + ")");
  }
}

}  // namespace tf::report::analysis_plot
