#pragma once
// A numeric table written as CSV (header line, 17 significant digits) that plot scripts
// refer to by column name. No plotting here: the data half of a figure.
#include <filesystem>
#include <string>
#include <vector>

namespace tf::plot {

class Table {
 public:
  /// Column names: non-empty, unique, no commas or quotes (they become CSV headers).
  explicit Table(std::vector<std::string> columns);

  /// Appends a row; throws std::invalid_argument if it does not have one value per column.
  void add_row(const std::vector<double>& values);

  /// 1-based column index, as gnuplot counts; throws std::out_of_range naming the column.
  int column(const std::string& name) const;
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return values_.size() / columns_.size(); }
  bool empty() const { return values_.empty(); }

  /// Writes the CSV; throws std::runtime_error naming the file.
  void write_csv(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;  // row-major
};

}  // namespace tf::plot
