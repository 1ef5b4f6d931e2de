#pragma once
// A CSV series houle wrote (src/io/csv_series.hpp), read back whole for a test: the header and
// the rows as numbers, and one column by name.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace houle::test {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    std::size_t j = 0;
    while (j < header.size() && header[j] != name)
      ++j;
    EXPECT_LT(j, header.size()) << "no column " << name;
    std::vector<double> out;
    for (const auto& r : rows)
      out.push_back(r.at(j));
    return out;
  }
};

inline Csv read_csv(const std::filesystem::path& p) {
  std::ifstream in(p);
  Csv c;
  std::string line;
  std::getline(in, line);
  std::istringstream h(line);
  for (std::string f; std::getline(h, f, ',');)
    c.header.push_back(f);
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::vector<double> row;
    for (std::string f; std::getline(r, f, ',');)
      row.push_back(std::stod(f));
    c.rows.push_back(row);
  }
  return c;
}

} // namespace houle::test
