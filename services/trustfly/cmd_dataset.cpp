// `trustfly dataset --scenario configs/datasets/d1.yaml --out DIR`: flies the seeded
// pilot-like trajectory of a data-set file (thesis Sec. 3.4.2, D1/D2/D3) with the plant
// and a controller in the embedded runner, and writes
//   DIR/<name>.mcap       the run as a log (logger format: true and measured state,
//                         command, disturbance)
//   DIR/<name>.csv        the (3.1) feature/label table sampled every 0.05 s
//   DIR/<name>.info.txt   what was flown (samples, peak speeds, sources) and what the
//                         table contains (speeds, tilts, PCCs, affine fit; dataset_statistics.hpp)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>

#include "commands.hpp"
#include "tf/dataset/dataset_spec.hpp"
#include "tf/dataset/dataset_statistics.hpp"
#include "tf/dataset/table_csv.hpp"
#include "tf/runlog/writer.hpp"

namespace tf::cli {
namespace {

struct DatasetOptions {
  std::string spec;
  std::string out;
  bool no_mcap = false;
  bool run_csv = false;
};

int run_dataset(const DatasetOptions& o) {
  const auto spec = dataset::load_dataset_spec(o.spec);
  std::filesystem::create_directories(o.out);
  const auto generated = dataset::generate_dataset(spec);
  const auto base = std::filesystem::path(o.out) / spec.name;
  dataset::write_table_csv(base.string() + ".csv", generated.table);
  std::uint64_t mcap_messages = 0;
  if (!o.no_mcap) {
    runlog::RunLogWriter log(base.string() + ".mcap", generated.scenario.vehicle_id, "trustfly-dataset");
    log.write_rows(generated.run.rows, generated.scenario.control_period_s);
    log.finish();
    mcap_messages = log.messages();
  }
  if (o.run_csv) {
    std::ofstream rows(base.string() + ".run.csv");
    sim::write_csv(rows, generated.run.rows);
  }
  std::ofstream info(base.string() + ".info.txt");
  info << "dataset " << spec.name << " from " << spec.source_file << "\nscenario " << spec.scenario_path
       << "\ncontroller " << spec.controller << "\nflight_s " << generated.scenario.duration_s << "\nsamples "
       << generated.table.rows() << "\nfeatures " << generated.table.feature_count() << "\npeak_reference_speed_mps "
       << generated.peak_reference_speed_mps << "\npeak_flown_speed_mps " << generated.peak_flown_speed_mps
       << "\nmax_tracking_error_m " << generated.run.metrics.max_error_m << "\nmcap_messages " << mcap_messages
       << "\n";
  const auto statistics = dataset::format_statistics(dataset::dataset_statistics(generated.table));
  info << statistics;
  std::printf("%s: %zu samples (%zu features), %.0f s of flight, peak speed %.2f m/s (reference %.2f), "
              "max tracking error %.2f m -> %s.csv%s\n",
              spec.name.c_str(), generated.table.rows(), generated.table.feature_count(), generated.scenario.duration_s,
              generated.peak_flown_speed_mps, generated.peak_reference_speed_mps, generated.run.metrics.max_error_m,
              base.string().c_str(), o.no_mcap ? "" : (", " + base.string() + ".mcap").c_str());
  std::printf("%s", statistics.c_str());
  return 0;
}

}  // namespace

void register_dataset(CLI::App& app, Action& action) {
  auto options = std::make_shared<DatasetOptions>();
  auto* cmd = app.add_subcommand("dataset", "fly a Ch. 3 data set (pilot-like flight) and write its log and (3.1) table");
  cmd->add_option("--scenario", options->spec, "data-set file, e.g. configs/datasets/d1.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "output directory")->required();
  cmd->add_flag("--no-mcap", options->no_mcap, "write only the table (faster; for tests)");
  cmd->add_flag("--run-csv", options->run_csv, "also write every control step of the run as DIR/<name>.run.csv");
  cmd->callback([&action, options] { action = [options] { return run_dataset(*options); }; });
}

}  // namespace tf::cli
