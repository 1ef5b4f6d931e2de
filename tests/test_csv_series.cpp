// Tests of the CSV time series: bit-exact round trip, the flush contract (the file on disk is
// always complete, and holds exactly the rows up to the last flush), no temporary file left
// behind, restart, and error messages.
#include "io/atomic_file.hpp"
#include "io/csv_series.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "temp_dir.hpp"

namespace fs = std::filesystem;
using namespace houle;

namespace {

using test::directory_names;
using test::read_all;

/// A fresh directory per test, removed afterwards.
struct TempDir : test::TempDir {
  TempDir() : test::TempDir("houle_csv_") {}
};

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

/// A strict reader: every line ends with '\n', every row has one parsable number per column.
Csv read_csv(const fs::path& path) {
  const std::string text = read_all(path);
  if (text.empty() || text.back() != '\n') throw std::runtime_error("torn or empty file");
  Csv csv;
  std::size_t begin = 0;
  for (std::size_t line = 0; begin < text.size(); ++line) {
    const std::size_t end = text.find('\n', begin);
    std::vector<std::string> fields;
    for (std::size_t b = begin;;) {
      const std::size_t comma = std::min(text.find(',', b), end);
      fields.push_back(text.substr(b, comma - b));
      if (comma == end) break;
      b = comma + 1;
    }
    begin = end + 1;
    if (line == 0) {
      csv.header = fields;
      continue;
    }
    if (fields.size() != csv.header.size()) throw std::runtime_error("ragged row");
    std::vector<double> row;
    for (const std::string& f : fields) {
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc{} || ptr != f.data() + f.size()) throw std::runtime_error("bad " + f);
      row.push_back(v);
    }
    csv.rows.push_back(row);
  }
  return csv;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_rows(const std::vector<std::vector<double>>& got,
                 const std::vector<std::vector<double>>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t r = 0; r < got.size(); ++r) {
    ASSERT_EQ(got[r].size(), want[r].size()) << "row " << r;
    for (std::size_t c = 0; c < got[r].size(); ++c) {
      // NaN compares by "is NaN": the text "nan" does not keep a payload.
      if (std::isnan(want[r][c])) {
        EXPECT_TRUE(std::isnan(got[r][c])) << "row " << r << " col " << c;
      } else {
        EXPECT_TRUE(same_bits(got[r][c], want[r][c]))
            << "row " << r << " col " << c << ": " << got[r][c] << " vs " << want[r][c];
      }
    }
  }
}

const std::vector<std::string> kColumns = {"time", "eta", "pressure"};

} // namespace

TEST(CsvSeries, RoundTripsBitExactly) {
  TempDir dir;
  const fs::path file = dir.path() / "gauges.csv";
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> rows = {
      {0.0, -0.0, 101325.0},
      {0.1, 1.0 / 3.0, 1e-300},
      {0.30000000000000004, std::numeric_limits<double>::denorm_min(),
       std::numeric_limits<double>::max()},
      {1e-5, inf, -inf},
      {12345.678901234567, std::numeric_limits<double>::quiet_NaN(), -2.5e17},
  };
  {
    CsvSeries csv(file, kColumns);
    for (const auto& r : rows)
      csv.append(r);
    EXPECT_EQ(csv.rows(), rows.size());
    csv.flush();
  }
  const Csv got = read_csv(file);
  EXPECT_EQ(got.header, kColumns);
  expect_rows(got.rows, rows);
  EXPECT_TRUE(std::signbit(got.rows[0][1])) << "-0 keeps its sign";
  // Short where possible: 0.1 is written as 0.1, not 0.10000000000000001.
  EXPECT_NE(read_all(file).find("\n0.1,"), std::string::npos) << read_all(file);
}

TEST(CsvSeries, DiskHoldsExactlyTheRowsUpToTheLastFlush) {
  TempDir dir;
  const fs::path file = dir.path() / "energy.csv";
  CsvSeries csv(file, {"time", "e"});
  EXPECT_EQ(read_all(file), "time,e\n") << "header on disk at once";

  std::vector<std::vector<double>> flushed;
  for (int k = 0; k < 50; ++k) {
    csv.append({0.01 * k, 2.0 * k});
    if (k % 10 == 9) {
      csv.flush();
      for (int j = k - 9; j <= k; ++j)
        flushed.push_back({0.01 * j, 2.0 * j});
    }
    expect_rows(read_csv(file).rows, flushed);
    EXPECT_EQ(directory_names(dir.path()), std::vector<std::string>{"energy.csv"})
        << "no .tmp left after a rewrite";
  }
  csv.flush(); // nothing new: a no-op
  EXPECT_EQ(read_csv(file).rows.size(), 50u);
}

TEST(CsvSeries, DestructorFlushesAndMovedFromWritesNothing) {
  TempDir dir;
  const fs::path file = dir.path() / "a.csv";
  {
    CsvSeries csv(file, {"time", "x"});
    csv.append({1.0, 2.0});
    std::optional<CsvSeries> moved;
    moved.emplace(std::move(csv));
    moved->append({2.0, 3.0});
    moved.reset(); // flushes both rows
    expect_rows(read_csv(file).rows, {{1.0, 2.0}, {2.0, 3.0}});
    write_file_atomic(file, "time,x\n9,9\n"); // the moved-from destructor must not overwrite
  }
  expect_rows(read_csv(file).rows, {{9.0, 9.0}});
}

TEST(CsvSeries, RejectsBadRowsAndColumnNames) {
  TempDir dir;
  CsvSeries csv(dir.path() / "a.csv", {"time", "x"});
  EXPECT_THROW(csv.append({1.0}), std::invalid_argument);
  EXPECT_THROW(csv.append({1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_EQ(csv.rows(), 0u);
  EXPECT_THROW(CsvSeries(dir.path() / "b.csv", {}), std::invalid_argument);
  EXPECT_THROW(CsvSeries(dir.path() / "b.csv", {"time", "a,b"}), std::invalid_argument);
  EXPECT_THROW(CsvSeries(dir.path() / "b.csv", {"time", ""}), std::invalid_argument);
  EXPECT_THROW(CsvSeries(dir.path() / "b.csv", {"time", "a\nb"}), std::invalid_argument);
}

TEST(CsvSeries, ResumeDropsRowsAfterTheRestartTime) {
  TempDir dir;
  const fs::path file = dir.path() / "g.csv";
  {
    CsvSeries csv(file, kColumns);
    for (int k = 0; k <= 10; ++k)
      csv.append({0.1 * k, -1.0 * k, 1000.0 + k});
  }
  CsvSeries resumed = CsvSeries::resume(file, kColumns, 0.5);
  std::vector<std::vector<double>> want;
  for (int k = 0; k <= 10 && 0.1 * k <= 0.5; ++k)
    want.push_back({0.1 * k, -1.0 * k, 1000.0 + k});
  EXPECT_EQ(resumed.rows(), want.size());
  expect_rows(read_csv(file).rows, want); // truncated on disk at once
  resumed.append({0.55, 1.0, 2.0});
  resumed.flush();
  want.push_back({0.55, 1.0, 2.0});
  expect_rows(read_csv(file).rows, want);
  EXPECT_EQ(directory_names(dir.path()), std::vector<std::string>{"g.csv"});
}

TEST(CsvSeries, ResumeRejectsAForeignOrDamagedFile) {
  TempDir dir;
  const fs::path file = dir.path() / "g.csv";
  write_file_atomic(file, "time,eta\n0,1\n");
  try {
    CsvSeries::resume(file, kColumns, 1.0);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  write_file_atomic(file, "time,eta,pressure\n0,1,2\n0.1,x,3\n");
  try {
    CsvSeries::resume(file, kColumns, 1.0);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  write_file_atomic(file, "time,eta,pressure\n0,1\n");
  EXPECT_THROW(CsvSeries::resume(file, kColumns, 1.0), IoError);
  EXPECT_EQ(read_all(file), "time,eta,pressure\n0,1\n") << "a failed resume leaves the file";
  EXPECT_THROW(CsvSeries::resume(dir.path() / "absent.csv", kColumns, 1.0), IoError);
}

TEST(CsvSeries, MissingDirectoryOrDirectoryPathThrowsIoErrorNamingThePath) {
  TempDir dir;
  const fs::path missing = dir.path() / "no_such_dir" / "g.csv";
  try {
    CsvSeries csv(missing, kColumns);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  const fs::path occupied = dir.path() / "occupied";
  fs::create_directory(occupied);
  try {
    CsvSeries csv(occupied, kColumns);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(occupied.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(directory_names(dir.path()), std::vector<std::string>{"occupied"});
}
