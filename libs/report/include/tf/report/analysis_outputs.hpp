#pragma once
// The CSV files of `trustfly analyze` (doubles with 17 significant digits, one header line).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tf/analysis/wind.hpp"
#include "tf/esn/esp_trajectories.hpp"
#include "tf/tsne/tsne.hpp"

namespace tf::report {

/// One embedded point set: row i of `embedding` is the point of step[i].
struct EmbeddingTable {
  std::string name;  ///< "readout", "layer1", ...
  std::vector<std::uint64_t> step;
  std::vector<double> sim_time_s;
  std::vector<std::uint64_t> version;  ///< readout only (empty otherwise)
  std::vector<double> wind;
  tsne::TsneResult result;
  double seconds = 0.0;  ///< t-SNE wall time
};

/// step,sim_time_s[,version],<wind column>,tsne_x,tsne_y. Columns of x/y/colour for plots:
struct EmbeddingColumns {
  int colour = 0;
  int x = 0;
  int y = 0;
};
EmbeddingColumns write_embedding_csv(const std::filesystem::path& file, const EmbeddingTable& table,
                                     const analysis::WindSeries& wind);

/// layer,esp_index,spectral_radius,initial_conditions,washout_steps,steps
void write_esp_index_csv(const std::filesystem::path& file, const esn::EspReport& report);

/// Layer `layer`: step,sim_time_s,x0_u<unit>..x<N_ic>_u<unit>,d1..d<N_ic>.
void write_esp_layer_csv(const std::filesystem::path& file, const esn::EspTrajectories& t, int layer,
                         std::uint64_t first_step, const std::vector<double>& sim_time_s);

/// embedding,iteration,kl for every table.
void write_kl_csv(const std::filesystem::path& file, const std::vector<EmbeddingTable>& tables);

}  // namespace tf::report
