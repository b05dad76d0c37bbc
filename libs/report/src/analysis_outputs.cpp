#include "tf/report/analysis_outputs.hpp"

#include <fstream>
#include <stdexcept>

namespace tf::report {
namespace {

std::ofstream open_csv(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out.precision(17);
  return out;
}

void finish(std::ofstream& out, const std::filesystem::path& file) {
  out.flush();
  if (!out) throw std::runtime_error("error writing " + file.string());
}

}  // namespace

EmbeddingColumns write_embedding_csv(const std::filesystem::path& file, const EmbeddingTable& table,
                                     const analysis::WindSeries& wind) {
  std::ofstream out = open_csv(file);
  const bool versions = !table.version.empty();
  out << "step,sim_time_s" << (versions ? ",version" : "") << "," << wind.column << ",tsne_x,tsne_y\n";
  for (std::size_t i = 0; i < table.step.size(); ++i) {
    out << table.step[i] << ',' << table.sim_time_s[i];
    if (versions) out << ',' << table.version[i];
    const auto r = static_cast<Eigen::Index>(i);
    out << ',' << table.wind[i] << ',' << table.result.embedding(r, 0) << ',' << table.result.embedding(r, 1) << '\n';
  }
  finish(out, file);
  const int colour = versions ? 4 : 3;
  return {colour, colour + 1, colour + 2};
}

void write_esp_index_csv(const std::filesystem::path& file, const esn::EspReport& report) {
  std::ofstream out = open_csv(file);
  out << "layer,esp_index,spectral_radius,initial_conditions,washout_steps,steps\n";
  for (std::size_t l = 0; l < report.index_per_layer.size(); ++l) {
    out << l + 1 << ',' << report.index_per_layer[l] << ',' << report.spectral_radius_per_layer[l] << ','
        << report.initial_conditions << ',' << report.washout_steps << ',' << report.steps << '\n';
  }
  finish(out, file);
}

void write_esp_layer_csv(const std::filesystem::path& file, const esn::EspTrajectories& t, int layer,
                         std::uint64_t first_step, const std::vector<double>& sim_time_s) {
  const Eigen::MatrixXd& x = t.unit_state[static_cast<std::size_t>(layer)];
  const Eigen::MatrixXd& d = t.distance[static_cast<std::size_t>(layer)];
  std::ofstream out = open_csv(file);
  out << "step,sim_time_s";
  for (Eigen::Index j = 0; j < x.cols(); ++j) out << ",x" << j << "_u" << t.unit;
  for (Eigen::Index j = 0; j < d.cols(); ++j) out << ",d" << j + 1;
  out << '\n';
  for (Eigen::Index k = 0; k < x.rows(); ++k) {
    out << first_step + static_cast<std::uint64_t>(k) << ',' << sim_time_s[static_cast<std::size_t>(k)];
    for (Eigen::Index j = 0; j < x.cols(); ++j) out << ',' << x(k, j);
    for (Eigen::Index j = 0; j < d.cols(); ++j) out << ',' << d(k, j);
    out << '\n';
  }
  finish(out, file);
}

void write_kl_csv(const std::filesystem::path& file, const std::vector<EmbeddingTable>& tables) {
  std::ofstream out = open_csv(file);
  out << "embedding,iteration,kl\n";
  for (const EmbeddingTable& t : tables) {
    for (const tsne::KlCheckpoint& c : t.result.kl_history) out << t.name << ',' << c.iteration << ',' << c.kl << '\n';
  }
  finish(out, file);
}

}  // namespace tf::report
