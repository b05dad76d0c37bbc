#pragma once
// Reading the CSV tables the tools write (sim::write_csv, plot::Table): header names ->
// columns, rows as doubles.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace tf::testing {

/// A CSV written by sim::write_csv: header names -> column, rows as doubles.
struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const {
    const auto it = column.find(name);
    if (it == column.end()) {
      ADD_FAILURE() << "no CSV column " << name;
      return 0.0;
    }
    return rows.at(row).at(it->second);
  }
};

inline Csv read_csv(const std::filesystem::path& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::istringstream header(line);
  std::string name;
  for (std::size_t i = 0; std::getline(header, name, ','); ++i) csv.column[name] = i;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

}  // namespace tf::testing
