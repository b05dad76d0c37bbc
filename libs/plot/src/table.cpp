#include "tf/plot/table.hpp"

#include <cstdio>
#include <fstream>
#include <set>
#include <stdexcept>

namespace tf::plot {

Table::Table(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("Table.columns: expected at least one column");
  std::set<std::string> seen;
  for (const auto& c : columns_) {
    if (c.empty() || c.find_first_of(",\"\n") != std::string::npos)
      throw std::invalid_argument("Table.columns: '" + c + "' must be non-empty without commas, quotes or newlines");
    if (!seen.insert(c).second) throw std::invalid_argument("Table.columns: '" + c + "' appears twice");
  }
}

void Table::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("Table::add_row: expected " + std::to_string(columns_.size()) + " values, got " +
                                std::to_string(values.size()));
  values_.insert(values_.end(), values.begin(), values.end());
}

int Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i + 1);
  throw std::out_of_range("Table: no column '" + name + "'");
}

void Table::write_csv(const std::filesystem::path& path) const {
  std::ofstream out(path);
  for (std::size_t i = 0; i < columns_.size(); ++i) out << (i ? "," : "") << columns_[i];
  out << '\n';
  char cell[32];
  for (std::size_t r = 0; r < rows(); ++r) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      std::snprintf(cell, sizeof cell, "%.17g", values_[r * columns_.size() + c]);
      out << (c ? "," : "") << cell;
    }
    out << '\n';
  }
  if (!out) throw std::runtime_error(path.string() + ": cannot write the table");
}

}  // namespace tf::plot
