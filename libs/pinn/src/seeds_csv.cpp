#include "tf/pinn/seeds_csv.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <cstdint>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace tf::pinn {

void write_seeds_csv(std::ostream& out, const std::vector<ModelSummary>& summaries) {
  // Every digit a double needs, so a table summarised from the file (--from-seeds) is the
  // run's own table to the last printed digit.
  const auto precision = out.precision(std::numeric_limits<double>::max_digits10);
  out << kSeedsCsvHeader << '\n';
  for (const auto& s : summaries)
    for (const auto& r : s.seeds)
      out << s.model.id << ',' << s.model.dataset << ',' << s.model.describe() << ',' << r.seed << ',' << s.train_rows
          << ',' << s.test_rows << ',' << r.evaluation.mean_abs_error << ',' << r.evaluation.rmse << ','
          << r.evaluation.axes[0].dm_deg << ',' << r.evaluation.axes[1].dm_deg << ',' << r.evaluation.axes[2].dm_deg
          << ',' << r.seconds_per_epoch << ',' << r.wall_seconds_per_epoch << ',' << r.final_mse << '\n';
  out.precision(precision);
}

namespace {

struct Collected {
  GridModel model;
  std::vector<SeedResult> seeds;
  std::vector<std::string> where;  // file:line of each seed, for the error messages
  std::size_t train_rows = 0, test_rows = 0;
};

double number(const std::string& field, const std::string& where, const char* column) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != field.size())
    throw std::runtime_error(where + ": column " + column + ": expected a number, got '" + field + "'");
  return v;
}

}  // namespace

std::vector<ModelSummary> read_seeds_csv(const std::vector<std::string>& paths) {
  const auto grid = table_3_2_models();
  std::map<int, Collected> by_id;
  for (const auto& path : paths) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open the seeds file");
    std::string line;
    if (!std::getline(in, line) || line != kSeedsCsvHeader)
      throw std::runtime_error(path + ":1: expected the header '" + std::string(kSeedsCsvHeader) + "'");
    for (std::size_t number_of_line = 2; std::getline(in, line); ++number_of_line) {
      if (line.empty()) continue;
      const std::string where = path + ":" + std::to_string(number_of_line);
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string field; std::getline(ss, field, ',');) f.push_back(field);
      if (f.size() != 14) throw std::runtime_error(where + ": expected 14 comma-separated fields, got " + std::to_string(f.size()));
      const double id = number(f[0], where, "model");
      const auto model = std::find_if(grid.begin(), grid.end(), [&](const GridModel& g) { return g.id == id; });
      if (model == grid.end()) throw std::runtime_error(where + ": column model: no model " + f[0] + " in Table 3.2 (ids 1..14)");
      if (f[1] != model->dataset)
        throw std::runtime_error(where + ": column dataset: model " + f[0] + " is trained on " + model->dataset + ", not " + f[1]);
      SeedResult r;
      const double seed = number(f[3], where, "seed");
      if (seed < 0.0 || seed != static_cast<double>(static_cast<std::uint64_t>(seed)))
        throw std::runtime_error(where + ": column seed: expected a whole number >= 0, got '" + f[3] + "'");
      r.seed = static_cast<std::uint64_t>(seed);
      const auto train_rows = static_cast<std::size_t>(number(f[4], where, "train_rows"));
      const auto test_rows = static_cast<std::size_t>(number(f[5], where, "test_rows"));
      r.evaluation.mean_abs_error = number(f[6], where, "dy");
      r.evaluation.rmse = number(f[7], where, "rmse");
      r.evaluation.axes[0].dm_deg = number(f[8], where, "dm_roll");
      r.evaluation.axes[1].dm_deg = number(f[9], where, "dm_pitch");
      r.evaluation.axes[2].dm_deg = number(f[10], where, "dm_yaw");
      r.seconds_per_epoch = number(f[11], where, "cpu_seconds_per_epoch");
      r.wall_seconds_per_epoch = number(f[12], where, "wall_seconds_per_epoch");
      r.final_mse = number(f[13], where, "final_mse");
      auto& c = by_id[model->id];
      if (c.seeds.empty()) {
        c.model = *model;
        c.train_rows = train_rows;
        c.test_rows = test_rows;
      } else if (c.train_rows != train_rows || c.test_rows != test_rows) {
        throw std::runtime_error(where + ": model " + f[0] + " has " + f[4] + " / " + f[5] + " train / test rows, but " +
                                 std::to_string(c.train_rows) + " / " + std::to_string(c.test_rows) + " at " +
                                 c.where.front() + ": runs on different data");
      }
      for (std::size_t k = 0; k < c.seeds.size(); ++k)
        if (c.seeds[k].seed == r.seed)
          throw std::runtime_error(where + ": seed " + f[3] + " of model " + f[0] + " is also at " + c.where[k]);
      c.seeds.push_back(r);
      c.where.push_back(where);
    }
  }
  std::vector<ModelSummary> out;
  for (auto& [id, c] : by_id) {
    std::sort(c.seeds.begin(), c.seeds.end(), [](const auto& a, const auto& b) { return a.seed < b.seed; });
    auto s = summarize(c.model, std::move(c.seeds));
    s.train_rows = c.train_rows;
    s.test_rows = c.test_rows;
    out.push_back(std::move(s));
  }
  if (out.empty()) throw std::runtime_error("--from-seeds: the files hold no seeds");
  return out;
}

}  // namespace tf::pinn
