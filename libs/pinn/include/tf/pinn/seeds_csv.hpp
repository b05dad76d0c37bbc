#pragma once
// table-3.3-seeds.csv, every seed of a `reproduce table-3.3` run: written by the run, read
// back by `reproduce table-3.3 --from-seeds` to summarise and judge the findings of
// several runs together (e.g. seeds 1-5 of one run and 6-12 of a later one).
#include <iosfwd>
#include <string>
#include <vector>

#include "tf/pinn/table_3_3.hpp"

namespace tf::pinn {

inline constexpr const char* kSeedsCsvHeader =
    "model,dataset,description,seed,train_rows,test_rows,dy,rmse,dm_roll,dm_pitch,dm_yaw,cpu_seconds_per_epoch,"
    "wall_seconds_per_epoch,final_mse";

void write_seeds_csv(std::ostream& out, const std::vector<ModelSummary>& summaries);

/// The models of the files, each summarised over its seeds, in model-id order. Throws
/// std::runtime_error naming the file and line on a malformed row, an unknown model id, a
/// data set other than the model's, a (model, seed) given twice, or one model with
/// different split sizes in different rows (runs on different data).
std::vector<ModelSummary> read_seeds_csv(const std::vector<std::string>& paths);

}  // namespace tf::pinn
