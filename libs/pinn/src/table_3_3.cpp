#include "tf/pinn/table_3_3.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "tf/pinn/linearized_model.hpp"

namespace tf::pinn {

const char* structure_name(Structure s) {
  switch (s) {
    case Structure::kLinearized: return "linearized";
    case Structure::kDnn: return "dnn";
    case Structure::kPinn: return "pinn";
  }
  return "?";
}

std::string GridModel::describe() const {
  std::string d = structure_name(structure);
  if (structure != Structure::kLinearized) d += batch_norm ? "+bn" : "";
  if (structure == Structure::kPinn) d += lambda == LambdaSchedule::Kind::kConstant ? " const" : " ca";
  if (train_fraction < 0.5) d += " 20%";
  return d;
}

std::vector<GridModel> table_3_2_models() {
  using K = LambdaSchedule::Kind;
  auto m = [](int id, Structure s, bool bn, K k, const char* data, double train, double test) {
    GridModel g;
    g.id = id;
    g.structure = s;
    g.batch_norm = bn;
    g.lambda = k;
    g.dataset = data;
    g.train_fraction = train;
    g.test_fraction = test;
    return g;
  };
  return {
      m(1, Structure::kLinearized, false, K::kConstant, "d1", 0.6, 0.2),
      m(2, Structure::kDnn, false, K::kConstant, "d1", 0.6, 0.2),
      m(3, Structure::kPinn, false, K::kConstant, "d1", 0.6, 0.2),
      m(4, Structure::kPinn, false, K::kCyclical, "d1", 0.6, 0.2),
      m(5, Structure::kDnn, true, K::kConstant, "d1", 0.6, 0.2),
      m(6, Structure::kPinn, true, K::kCyclical, "d1", 0.6, 0.2),
      m(7, Structure::kDnn, true, K::kConstant, "d1", 0.2, 0.4),
      m(8, Structure::kPinn, true, K::kCyclical, "d1", 0.2, 0.4),
      m(9, Structure::kDnn, true, K::kConstant, "d1", 0.2, 0.8),
      m(10, Structure::kPinn, true, K::kCyclical, "d1", 0.2, 0.8),
      m(11, Structure::kDnn, true, K::kConstant, "d2", 0.6, 0.2),
      m(12, Structure::kPinn, true, K::kCyclical, "d2", 0.6, 0.2),
      m(13, Structure::kDnn, true, K::kConstant, "d3", 0.6, 0.2),
      m(14, Structure::kPinn, true, K::kCyclical, "d3", 0.6, 0.2),
  };
}

std::span<const PublishedRow> table_3_3_published() {
  constexpr double na = kNotApplicable;
  static const PublishedRow rows[] = {
      {1, "d1", 1.023e-1, na, {1.321, 6.327, 9.200e-2}, {na, na, na}},
      {2, "d1", 3.867e-3, 2.424e-4, {22.669, 25.309, 1.402}, {4.603, 4.626, 0.466}},
      {3, "d1", 3.775e-3, 3.525e-4, {12.507, 1.706, 0.118}, {1.666, 1.498, 9.611e-2}},
      {4, "d1", 3.493e-3, 3.296e-4, {16.550, 23.543, 0.463}, {2.517, 4.238, 0.204}},
      {5, "d1", 2.625e-3, 1.160e-4, {26.409, 28.281, 0.499}, {4.746, 5.491, 0.118}},
      {6, "d1", 2.480e-3, 1.030e-4, {24.337, 28.604, 0.273}, {3.555, 4.618, 0.0677}},
      {7, "d1", 4.874e-3, 6.764e-4, {33.717, 22.997, 0.347}, {4.994, 4.762, 0.142}},
      {8, "d1", 3.793e-3, 3.444e-4, {6.550, 6.472, 0.136}, {1.546, 1.478, 4.227e-2}},
      {9, "d1", 5.981e-3, 1.190e-3, {40.489, 23.196, 0.269}, {7.631, 6.782, 0.141}},
      {10, "d1", 4.405e-3, 6.185e-4, {12.053, 1.171, 0.316}, {1.176, 1.383, 3.021e-2}},
      {11, "d2", 2.747e-4, 4.570e-5, {4.582, 1.615, 57.040}, {1.829, 0.796, 11.849}},
      {12, "d2", 2.580e-4, 4.290e-5, {5.662, 1.724, 23.399}, {2.031, 0.631, 5.521}},
      {13, "d3", 4.771e-3, 3.661e-4, {9.526, 18.904, 6.954}, {4.686, 5.065, 0.997}},
      {14, "d3", 4.525e-3, 3.087e-4, {5.754, 16.587, 1.729}, {3.315, 3.202, 0.716}},
  };
  return rows;
}

Split chronological_split(const dataset::FeatureTable& table, double train_fraction, double test_fraction) {
  if (!(train_fraction > 0.0 && test_fraction > 0.0 && train_fraction + test_fraction <= 1.0 + 1e-12))
    throw std::invalid_argument("chronological_split: expected train, test > 0 and train + test <= 1, got " +
                                std::to_string(train_fraction) + " and " + std::to_string(test_fraction));
  const auto n = table.rows();
  const auto train_end = static_cast<std::size_t>(std::floor(train_fraction * static_cast<double>(n)));
  const auto test_begin = n - static_cast<std::size_t>(std::floor(test_fraction * static_cast<double>(n)));
  if (train_end < 2 || n - test_begin < 2 || test_begin < train_end)
    throw std::invalid_argument("chronological_split: " + std::to_string(n) + " rows are too few for the split");
  return Split{table.slice(0, train_end), table.slice(test_begin, n)};
}

namespace {

void mean_sd(const std::vector<double>& v, double& mean, double& sd) {
  mean = 0.0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  if (v.size() < 2) {
    sd = kNotApplicable;
    return;
  }
  double var = 0.0;
  for (double x : v) var += (x - mean) * (x - mean) / static_cast<double>(v.size() - 1);
  sd = std::sqrt(var);
}

}  // namespace

ModelSummary summarize(const GridModel& model, std::vector<SeedResult> seeds) {
  if (seeds.empty()) throw std::invalid_argument("summarize: no seeds");
  ModelSummary s;
  s.model = model;
  std::vector<double> dy, t;
  std::array<std::vector<double>, 3> dm;
  for (const auto& r : seeds) {
    dy.push_back(r.evaluation.mean_abs_error);
    t.push_back(r.seconds_per_epoch);
    for (std::size_t a = 0; a < 3; ++a) dm[a].push_back(r.evaluation.axes[a].dm_deg);
  }
  mean_sd(dy, s.dy_mean, s.dy_sd);
  double unused = 0.0;
  mean_sd(t, s.seconds_per_epoch, unused);
  for (std::size_t a = 0; a < 3; ++a) mean_sd(dm[a], s.dm_mean[a], s.dm_sd[a]);
  s.seeds = std::move(seeds);
  return s;
}

SeedResult run_grid_model(const GridModel& model, const Split& split, const dynamics::VehicleParams& vehicle,
                          const TrainOptions& base, std::uint64_t seed) {
  SeedResult r;
  r.seed = seed;
  if (model.structure == Structure::kLinearized) {
    r.test_predictions = linearized_model_predict(split.test, vehicle);
    r.evaluation = evaluate(split.test, r.test_predictions, AxisScale::from_vehicle(vehicle));
    return r;
  }
  TrainOptions o = base;
  o.seed = seed;
  o.kind = model.structure == Structure::kPinn ? ModelKind::kPinn : ModelKind::kDnn;
  o.network.batch_norm = model.batch_norm;
  o.lambda.kind = model.lambda;
  o.lambda.epochs = o.epochs;
  const auto trained = train_model(split.train, o);
  r.test_predictions = trained.predict(split.test);
  r.evaluation = evaluate(split.test, r.test_predictions, AxisScale::from_vehicle(vehicle));
  double cpu = 0.0, wall = 0.0;
  for (const auto& e : trained.log()) {
    cpu += e.cpu_seconds;
    wall += e.seconds;
  }
  r.seconds_per_epoch = cpu / static_cast<double>(trained.log().size());
  r.wall_seconds_per_epoch = wall / static_cast<double>(trained.log().size());
  r.final_mse = trained.log().back().mse;
  return r;
}

namespace {

std::string num(double v, const char* fmt = "%.3e") {
  if (std::isnan(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

const PublishedRow* published(int id) {
  for (const auto& p : table_3_3_published())
    if (p.id == id) return &p;
  return nullptr;
}

const ModelSummary* find(const std::vector<ModelSummary>& v, int id) {
  for (const auto& s : v)
    if (s.model.id == id) return &s;
  return nullptr;
}

}  // namespace

std::string format_table_3_3(const std::vector<ModelSummary>& ours, const std::string& heading) {
  std::ostringstream o;
  o << heading << "\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-4s %-3s %-16s %-6s %10s %10s %8s %8s %8s %8s %8s %8s %9s\n", "data", "id", "model",
                "source", "|dy|", "sd(|dy|)", "dm_phi", "sd", "dm_theta", "sd", "dm_psi", "sd", "cpu s/ep");
  o << line;
  std::string last_dataset;
  for (const auto& s : ours) {
    if (s.model.dataset != last_dataset && !last_dataset.empty()) o << std::string(118, '-') << "\n";
    last_dataset = s.model.dataset;
    std::snprintf(line, sizeof line, "%-4s %-3d %-16s %-6s %10s %10s %8s %8s %8s %8s %8s %8s %9s\n",
                  s.model.dataset.c_str(), s.model.id, s.model.describe().c_str(), "ours", num(s.dy_mean).c_str(),
                  num(s.dy_sd).c_str(), num(s.dm_mean[0], "%.3f").c_str(), num(s.dm_sd[0], "%.3f").c_str(),
                  num(s.dm_mean[1], "%.3f").c_str(), num(s.dm_sd[1], "%.3f").c_str(), num(s.dm_mean[2], "%.3f").c_str(),
                  num(s.dm_sd[2], "%.3f").c_str(),
                  s.model.structure == Structure::kLinearized ? "-" : num(s.seconds_per_epoch, "%.3f").c_str());
    o << line;
    if (const auto* p = published(s.model.id)) {
      std::snprintf(line, sizeof line, "%-4s %-3s %-16s %-6s %10s %10s %8s %8s %8s %8s %8s %8s %9s\n", "", "", "",
                    "thesis", num(p->dy).c_str(), num(p->dy_sd).c_str(), num(p->dm[0], "%.3f").c_str(),
                    num(p->dm_sd[0], "%.3f").c_str(), num(p->dm[1], "%.3f").c_str(), num(p->dm_sd[1], "%.3f").c_str(),
                    num(p->dm[2], "%.3f").c_str(), num(p->dm_sd[2], "%.3f").c_str(), "");
      o << line;
    }
  }
  o << "\nfindings (thesis Sec. 3.4.3) on our data:\n";
  for (const auto& f : check_findings(ours)) o << "  [" << (f.undecided ? "undecided" : f.holds ? "holds" : "DOES NOT HOLD") << "] " << f.claim << ": " << f.detail << "\n";
  return o.str();
}

PairedComparison::Verdict PairedComparison::verdict() const {
  if (test.different) return mean_difference < 0.0 ? Verdict::kPinnBetter : Verdict::kDnnBetter;
  if (test.equivalent) return Verdict::kEquivalent;
  return Verdict::kUndecided;
}

std::string PairedComparison::describe() const {
  const char* fmt = unit.empty() ? "%+.2e" : "%+.2f";
  const char* plain = unit.empty() ? "%.2e" : "%.2f";
  std::string d = "PINN lower on " + std::to_string(pinn_better) + " of " + std::to_string(pairs) +
                  " paired seeds, mean paired difference " + num(mean_difference, fmt) + unit;
  if (pairs < 2) return d + " (" + std::to_string(pairs) + " pair: undecided)";
  d += " (paired t = " + num(t_statistic, "%.2f") + ", two-sided 5 % critical " + num(t_critical, "%.2f");
  if (test.margin > 0.0) {
    d += "; TOST margin +-" + num(test.margin, plain) + unit + " (" + num(100.0 * kDyEquivalenceFraction, "%.0f") +
         " % of the DNN's " + num(dnn_mean, plain) + unit + "): 90 % CI [" + num(test.ci90_low, fmt) + ", " +
         num(test.ci90_high, fmt) + "]" + unit;
  }
  d += ": ";
  switch (verdict()) {
    case Verdict::kPinnBetter: d += "PINN better"; break;
    case Verdict::kDnnBetter: d += "DNN better"; break;
    case Verdict::kEquivalent: d += "equivalent within the margin"; break;
    case Verdict::kUndecided: d += "undecided"; break;
  }
  if (test.different && test.equivalent) d += ", by less than the margin";
  return d + ")";
}

namespace {

PairedComparison compare(const ModelSummary& dnn, const ModelSummary& pinn, double (*metric)(const SeedResult&),
                         double margin_fraction, std::string unit) {
  PairedComparison c;
  c.unit = std::move(unit);
  std::vector<double> diff;
  double dnn_sum = 0.0;
  for (const auto& p : pinn.seeds)
    for (const auto& d : dnn.seeds)
      if (p.seed == d.seed) {
        diff.push_back(metric(p) - metric(d));
        dnn_sum += metric(d);
      }
  c.pairs = diff.size();
  if (diff.empty()) return c;
  for (double x : diff) c.pinn_better += x < 0.0 ? 1 : 0;
  c.dnn_mean = dnn_sum / static_cast<double>(diff.size());
  c.test = paired_test(diff, margin_fraction * c.dnn_mean);
  c.mean_difference = c.test.mean;
  c.t_statistic = c.test.t;
  c.t_critical = c.test.t_critical_two_sided;
  c.decided = c.test.decided();
  return c;
}

double dy_of(const SeedResult& r) { return r.evaluation.mean_abs_error; }
double mean_dm_of(const SeedResult& r) {
  return (r.evaluation.axes[0].dm_deg + r.evaluation.axes[1].dm_deg + r.evaluation.axes[2].dm_deg) / 3.0;
}

}  // namespace

PairedComparison paired_comparison(const ModelSummary& dnn, const ModelSummary& pinn) {
  return compare(dnn, pinn, dy_of, kDyEquivalenceFraction, "");
}

PairedComparison paired_dm_comparison(const ModelSummary& dnn, const ModelSummary& pinn) {
  return compare(dnn, pinn, mean_dm_of, kNotApplicable, " deg");
}

std::vector<Finding> check_findings(const std::vector<ModelSummary>& ours) {
  std::vector<Finding> out;
  const auto* lin = find(ours, 1);
  if (lin) {
    for (int id : {2, 3, 4, 5, 6}) {
      const auto* m = find(ours, id);
      if (!m) continue;
      Finding f;
      f.claim = "model " + std::to_string(id) + " |dy| at least 10x below the linearised model (3.2)";
      const double ratio = lin->dy_mean / m->dy_mean;
      f.holds = ratio >= 10.0;
      f.detail = "ratio " + num(ratio, "%.1f");
      out.push_back(f);
    }
  }
  for (auto [dnn, pinn] : {std::pair{7, 8}, std::pair{9, 10}, std::pair{11, 12}, std::pair{13, 14}, std::pair{2, 4}}) {
    const auto* d = find(ours, dnn);
    const auto* p = find(ours, pinn);
    if (!d || !p) continue;
    // "PINN beats DNN" holds when the paired seeds show the PINN lower; it does not hold
    // when they show the DNN lower or the two equivalent; otherwise it is undecided.
    const auto judge = [](Finding& f, const PairedComparison& c) {
      f.holds = c.verdict() == PairedComparison::Verdict::kPinnBetter;
      f.undecided = c.verdict() == PairedComparison::Verdict::kUndecided;
      f.detail += "; " + c.describe();
    };
    Finding f;
    f.claim = "PINN (model " + std::to_string(pinn) + ") beats DNN (model " + std::to_string(dnn) + ") in |dy|";
    f.detail = num(p->dy_mean) + " vs " + num(d->dy_mean);
    judge(f, paired_comparison(*d, *p));
    out.push_back(f);
    Finding g;
    g.claim = "PINN (model " + std::to_string(pinn) + ") beats DNN (model " + std::to_string(dnn) +
              ") in mean dm over the three axes";
    const double dp = (p->dm_mean[0] + p->dm_mean[1] + p->dm_mean[2]) / 3.0;
    const double dd = (d->dm_mean[0] + d->dm_mean[1] + d->dm_mean[2]) / 3.0;
    g.detail = num(dp, "%.3f") + " vs " + num(dd, "%.3f") + " deg";
    judge(g, paired_dm_comparison(*d, *p));
    out.push_back(g);
  }
  return out;
}

}  // namespace tf::pinn
