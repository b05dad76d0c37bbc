#include "cce_plot.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>

#include "tf/pinn/cce.hpp"
#include "tf/pinn/metrics.hpp"

namespace tf::cli {

namespace {

void write_ellipse(std::ofstream& dat, const pinn::ConfidenceEllipse& e) {
  for (const auto& p : pinn::ellipse_outline(e)) dat << p[0] << ' ' << p[1] << '\n';
  dat << "\n\n";
  // The major axis, dashed in the plot.
  const double a = e.angle_deg * std::numbers::pi / 180.0;
  dat << e.mean_x - e.semi_major * std::cos(a) << ' ' << e.mean_y - e.semi_major * std::sin(a) << '\n'
      << e.mean_x + e.semi_major * std::cos(a) << ' ' << e.mean_y + e.semi_major * std::sin(a) << "\n\n\n";
}

}  // namespace

bool write_cce_plot(const std::string& stem, const std::string& title, const dataset::FeatureTable& table,
                    std::span<const double> predictions, const std::string& prediction_name,
                    const dynamics::VehicleParams& vehicle) {
  const auto scale = pinn::AxisScale::from_vehicle(vehicle);
  const bool with_predictions = !predictions.empty();
  std::ofstream gp(stem + ".gp");
  gp << "set terminal pngcairo size 1500,520 noenhanced\nset output '" << stem << ".png'\n"
     << "set multiplot layout 1,3 title '" << title << "'\n";
  for (int axis = 0; axis < 3; ++axis) {
    const auto label = pinn::axis_series(table, table.labels, axis, scale);
    const std::string dat_path = stem + "." + pinn::kAxisNames[static_cast<std::size_t>(axis)] + ".dat";
    std::ofstream dat(dat_path);
    // index 0: labels, 1: label ellipse, 2: label axis, 3: predictions, 4/5: their ellipse/axis
    std::vector<double> lx, ly, px, py;
    for (std::size_t i = 0; i < label.angular_acceleration.size(); ++i) {
      lx.push_back(label.angular_acceleration[i]);
      ly.push_back(label.commanded_acceleration[i]);
      dat << lx.back() << ' ' << ly.back() << '\n';
    }
    dat << "\n\n";
    const auto le = pinn::confidence_ellipse(lx, ly);
    write_ellipse(dat, le);
    std::string pred_title;
    if (with_predictions) {
      const auto pred = pinn::axis_series(table, predictions, axis, scale);
      for (std::size_t i = 0; i < pred.angular_acceleration.size(); ++i) {
        px.push_back(pred.angular_acceleration[i]);
        py.push_back(pred.commanded_acceleration[i]);
        dat << px.back() << ' ' << py.back() << '\n';
      }
      dat << "\n\n";
      const auto pe = pinn::confidence_ellipse(px, py);
      write_ellipse(dat, pe);
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s (%.2f deg, dm %.2f deg)", prediction_name.c_str(), pe.angle_deg,
                    pinn::slope_difference_deg(le, pe));
      pred_title = buf;
    }
    char label_title[96];
    std::snprintf(label_title, sizeof label_title, "labels (%.2f deg, PCC %.2f)", le.angle_deg, le.pearson);
    gp << "set title '" << pinn::kAxisNames[static_cast<std::size_t>(axis)] << "'\nset xlabel 'w_dot_"
       << "xyz"[axis] << " [rad/s^2]'\nset ylabel 'tau_" << pinn::kAxisNames[static_cast<std::size_t>(axis)]
       << "(u) / J [rad/s^2]'\nset key top left\n"
       << "plot '" << dat_path << "' index 0 with dots lc rgb '#1f77b4' title '" << label_title << "', '" << dat_path
       << "' index 1 with lines lw 2 lc rgb '#ff7f0e' title '3-sigma CCE (labels)', '" << dat_path
       << "' index 2 with lines dt 2 lc rgb '#ff7f0e' notitle";
    if (with_predictions)
      gp << ", '" << dat_path << "' index 3 with points pt 1 ps 0.3 lc rgb '#2ca02c' title '" << pred_title << "', '"
         << dat_path << "' index 4 with lines lw 2 lc rgb '#d62728' title '3-sigma CCE (predictions)', '" << dat_path
         << "' index 5 with lines dt 2 lc rgb '#d62728' notitle";
    gp << "\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  const std::string command = "gnuplot '" + stem + ".gp' 2>'" + stem + ".gnuplot.log'";
  return std::system(command.c_str()) == 0;
}

}  // namespace tf::cli
