#pragma once
// The feature/label table as CSV: a header "time_s,<features...>,u1,u2,u3,u4" and one row
// per sample with 17 significant digits (round-trip exact). Reading checks the header and
// every value; errors name the file, line and column.
#include <string>

#include "tf/dataset/feature_table.hpp"

namespace tf::dataset {

void write_table_csv(const std::string& path, const FeatureTable& table);
/// Throws std::runtime_error "<path>:<line>:<column>: <problem>".
FeatureTable read_table_csv(const std::string& path);

}  // namespace tf::dataset
