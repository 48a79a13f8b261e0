// io::read_csv_columns: the picked columns of a CSV with a header, every problem located.

#include "mthrl/io/csv_columns.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mthrl/io/read_file.hpp"
#include "support/test_paths.hpp"

namespace mthrl::io {
namespace {

std::string refusal(const std::string& text, const std::vector<std::string>& names) {
  try {
    parse_csv_columns(text, "p.csv", names);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CsvColumns, PicksColumnsByNameInAnyOrder) {
  const CsvColumns c = parse_csv_columns("episode,seed,TR\n1,7,-0.5\n2,8,1e-3\r\n\n3,9,4\n",
                                         "p.csv", {"TR", "episode"});
  ASSERT_EQ(c.rows(), 3u);
  EXPECT_EQ(c.at("TR"), (std::vector<double>{-0.5, 1e-3, 4}));
  EXPECT_EQ(c.at("episode"), (std::vector<double>{1, 2, 3}));
  EXPECT_THROW(c.at("seed"), std::out_of_range);
  EXPECT_EQ(parse_csv_columns("a,b\n", "p.csv", {"b"}).rows(), 0u);
}

TEST(CsvColumns, ReadsEveryColumnWhenNoneIsNamedAndEmptyFieldsAsNaNWhenAsked) {
  const CsvColumns c = parse_csv_columns("e,loss\n1,\n2,0.5\n", "p.csv", {}, EmptyField::kNaN);
  EXPECT_EQ(c.names(), (std::vector<std::string>{"e", "loss"}));
  EXPECT_TRUE(std::isnan(c.at("loss")[0]));
  EXPECT_EQ(c.at("loss")[1], 0.5);
}

TEST(CsvColumns, NamesTheFileTheLineAndTheColumnOfAProblem) {
  EXPECT_EQ(refusal("", {"a"}), "p.csv: empty, no header");
  EXPECT_EQ(refusal("a,b\n1,2\n", {"c"}), "p.csv:1: no column 'c'");
  EXPECT_EQ(refusal("a,b\n1,2\n3\n", {"a"}), "p.csv:3: 1 fields, the header has 2");
  EXPECT_EQ(refusal("a,b\n1,x\n", {"b"}), "p.csv:2: column 'b': 'x' is not a number");
  EXPECT_EQ(refusal("a,b\n1,\n", {"b"}), "p.csv:2: column 'b': '' is not a number");
  EXPECT_EQ(refusal("a,b\n1,2\n", {"a"}), "accepted");  // an unread column may be anything
}

TEST(ReadFileBounded, RefusesAFileOverTheLimitBeforeReadingIt) {
  const std::filesystem::path path = testing::scratch_dir() / "p.csv";
  std::ofstream(path) << "a\n1\n2\n";
  EXPECT_EQ(read_csv_columns(path, {"a"}).at("a"), (std::vector<double>{1, 2}));
  EXPECT_EQ(read_file_bounded(path, 6), "a\n1\n2\n");
  try {
    read_file_bounded(path, 5);
    FAIL() << "read a file over the limit";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": 6 bytes exceeds the limit of 5");
  }
  EXPECT_THROW(read_file_bounded(path.parent_path() / "missing.csv", 5), std::runtime_error);
}

}  // namespace
}  // namespace mthrl::io
