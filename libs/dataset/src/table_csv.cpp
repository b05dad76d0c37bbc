#include "tf/dataset/table_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tf::dataset {

void write_table_csv(const std::string& path, const FeatureTable& table) {
  table.validate();
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "time_s";
  for (const auto& n : table.feature_names) out << ',' << n;
  for (const auto& n : table.label_names) out << ',' << n;
  out << '\n';
  out.precision(17);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    out << table.time_s[r];
    for (std::size_t c = 0; c < table.feature_count(); ++c) out << ',' << table.feature(r, c);
    for (std::size_t c = 0; c < table.label_count(); ++c) out << ',' << table.label(r, c);
    out << '\n';
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

FeatureTable read_table_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ":1:1: empty file, expected a header line");
  const auto header = split(line);
  FeatureTable t;
  const std::size_t n_labels = 4;
  if (header.size() < 1 + n_labels + 1 || header[0] != "time_s")
    throw std::runtime_error(path + ":1:1: expected header 'time_s,<features>,u1,u2,u3,u4', got '" + line + "'");
  for (std::size_t i = 0; i < n_labels; ++i) {
    const std::string want = "u" + std::to_string(i + 1);
    if (header[header.size() - n_labels + i] != want)
      throw std::runtime_error(path + ":1: expected label column '" + want + "' at column " +
                               std::to_string(header.size() - n_labels + i + 1) + ", got '" +
                               header[header.size() - n_labels + i] + "'");
  }
  t.feature_names.assign(header.begin() + 1, header.end() - static_cast<std::ptrdiff_t>(n_labels));
  t.label_names.assign(header.end() - static_cast<std::ptrdiff_t>(n_labels), header.end());
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected " + std::to_string(header.size()) +
                               " columns, got " + std::to_string(cells.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end != cells[c].c_str() + cells[c].size() || errno == ERANGE || !std::isfinite(v))
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ":" + std::to_string(c + 1) + ": column '" +
                                 header[c] + "': expected a finite number, got '" + cells[c] + "'");
      if (c == 0)
        t.time_s.push_back(v);
      else if (c + n_labels < cells.size())
        t.features.push_back(v);
      else
        t.labels.push_back(v);
    }
  }
  if (t.rows() == 0) throw std::runtime_error(path + ": no data rows after the header");
  t.validate();
  return t;
}

}  // namespace tf::dataset
