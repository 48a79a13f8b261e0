#pragma once
// Test support: the highway-env reference fixtures and a column-by-column CSV comparison.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "csv_table.hpp"

namespace highway::testing {

// Path of a highway-env reference file vendored in tests/fixtures/highway-env/ (see its README).
inline std::string reference_file(const std::string& name) {
  return std::string(MTHRL_SOURCE_DIR "/tests/fixtures/highway-env/") + name;
}

// The largest absolute difference found per numeric column, for reporting the tolerance reached.
struct ColumnError {
  std::string column;
  double max_abs = 0;
};

// Compares `actual` against `expected` row by row for the given columns: numbers within `tol`,
// empty fields must match exactly. Returns the max error per column.
inline std::vector<ColumnError> expect_tables_near(const CsvTable& expected, const CsvTable& actual,
                                                   const std::vector<std::string>& columns,
                                                   double tol) {
  std::vector<ColumnError> errors;
  EXPECT_EQ(actual.rows(), expected.rows()) << "row count";
  const std::size_t rows = std::min(actual.rows(), expected.rows());
  for (const std::string& name : columns) {
    const std::size_t ce = expected.column(name), ca = actual.column(name);
    ColumnError err{name, 0};
    int reported = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      if (expected.empty(r, ce) || actual.empty(r, ca)) {
        EXPECT_EQ(expected.field(r, ce), actual.field(r, ca))
            << name << " at line " << expected.line(r);
        continue;
      }
      const double e = expected.number(r, ce), a = actual.number(r, ca);
      const double d = std::abs(e - a);
      err.max_abs = std::max(err.max_abs, d);
      if (!(d <= tol) && reported++ < 5) {
        ADD_FAILURE() << name << " at line " << expected.line(r) << ": expected "
                      << expected.field(r, ce) << ", got " << actual.field(r, ca);
      }
    }
    errors.push_back(err);
  }
  return errors;
}

inline void print_errors(const std::string& what, const std::vector<ColumnError>& errors) {
  double worst = 0;
  for (const ColumnError& e : errors) worst = std::max(worst, e.max_abs);
  std::printf("%s: max |error| over all columns %.3g\n", what.c_str(), worst);
}

}  // namespace highway::testing
