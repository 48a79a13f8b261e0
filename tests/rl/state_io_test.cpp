#include "mthrl/rl/state_io.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/state_testing.hpp"

namespace mthrl::rl {
namespace {

// One field of every kind, nested once.
struct Inner {
  Rng rng{3};
  std::vector<double> mean = {0.5, -1.5};
  void visit_state(StateVisitor& v) {
    v.rng("rng", rng);
    v.values("mean", mean);
  }
};

struct Everything {
  std::int64_t count = 4;
  int index = 2;
  bool flag = true;
  double real = 0.1;
  nn::Matrix weights = nn::Matrix::Constant(2, 3, 1.5f);
  std::vector<float> sample = {1, 2, 3};
  nn::Matrix rows = nn::Matrix::Zero(5, 2);
  int filled = 0;
  nn::MatrixR<double> table = nn::MatrixR<double>::Zero(0, 2);
  std::int64_t capacity = 5;
  Inner inner;

  void visit_state(StateVisitor& v) {
    v.integer("count", count);
    v.integer("index", index, -1, 3);
    v.flag("flag", flag);
    v.real("real", real);
    v.matrix("weights", weights);
    v.values("sample", sample);
    v.rows("rows", rows, filled);
    v.table("table", table);
    v.constant("capacity", capacity);
    v.object("inner", inner);
  }
  void save_state(std::ostream& out) const { write_state(*this, out); }
  void load_state(std::istream& in) { read_state(*this, in, "test state"); }
};

Everything changed() {
  Everything e;
  e.count = 17;
  e.index = -1;
  e.flag = false;
  e.real = -2.75;
  e.weights(1, 2) = -4;
  e.sample = {7, 8, 9};
  e.rows.topRows(3).setConstant(6);
  e.filled = 3;
  e.table = nn::MatrixR<double>::Constant(4, 2, 0.25);
  e.inner.rng();
  e.inner.mean = {9, 10};
  return e;
}

std::string error_of(Everything& e, const std::string& bytes) {
  std::istringstream in(bytes);
  try {
    e.load_state(in);
  } catch (const nn::ArchiveError& error) {
    return error.what();
  }
  return "";
}

TEST(RlStateIo, EveryFieldKindRoundTripsBitExactly) {
  const Everything source = changed();
  std::stringstream stream;
  source.save_state(stream);
  stream << "trailing";  // a reader stops at the end of its frame
  Everything loaded;
  loaded.load_state(stream);
  EXPECT_EQ(loaded.count, 17);
  EXPECT_EQ(loaded.index, -1);
  EXPECT_FALSE(loaded.flag);
  EXPECT_EQ(loaded.real, -2.75);
  EXPECT_EQ(loaded.weights, source.weights);
  EXPECT_EQ(loaded.sample, source.sample);
  EXPECT_EQ(loaded.filled, 3);
  EXPECT_EQ(loaded.rows, source.rows);
  EXPECT_EQ(loaded.table, source.table);
  EXPECT_EQ(loaded.inner.mean, source.inner.mean);
  EXPECT_EQ(testing::saved_state(loaded), testing::saved_state(source));
  Rng copy = source.inner.rng;
  EXPECT_EQ(loaded.inner.rng(), copy());
  std::string rest;
  stream >> rest;
  EXPECT_EQ(rest, "trailing");
}

TEST(RlStateIo, DamagedStatesChangeNothing) {
  Everything target;
  EXPECT_TRUE(testing::bad_states_change_nothing(target, testing::saved_state(changed()),
                                                 "test state", [] { return std::string(); }));
}

// States that are well formed but do not fit: each names the entry and the problem, and the
// fields checked before the bad one are not assigned either.
TEST(RlStateIo, MisfitsAreNamedAndAssignNothing) {
  const auto state_with = [](auto change) {
    Everything e = changed();
    change(e);
    return testing::saved_state(e);
  };
  Everything target;
  const std::string before = testing::saved_state(target);
  EXPECT_EQ(error_of(target, state_with([](Everything& e) { e.index = 4; })),
            "nn archive 'test state': entry 'index' = 4 is outside [-1, 3]");
  EXPECT_EQ(error_of(target, state_with([](Everything& e) { e.count = -1; })),
            "nn archive 'test state': entry 'count' = -1 is outside [0, 9223372036854775807]");
  EXPECT_EQ(error_of(target, state_with([](Everything& e) { e.capacity = 6; })),
            "nn archive 'test state': entry 'capacity' is 6 in the state, 5 in this object");
  EXPECT_EQ(error_of(target, state_with([](Everything& e) { e.weights = nn::Matrix::Zero(3, 2); })),
            "nn archive 'test state': entry 'weights' is 3x2 in the file, the model has 2x3");
  EXPECT_EQ(error_of(target, state_with([](Everything& e) {
                       e.rows = nn::Matrix::Zero(6, 2);
                       e.filled = 6;
                     })),
            "nn archive 'test state': entry 'rows' is 6x2, this buffer holds at most 5 rows of 2 "
            "columns");
  EXPECT_EQ(error_of(target,
                     state_with([](Everything& e) { e.table = nn::MatrixR<double>::Zero(1, 3); })),
            "nn archive 'test state': entry 'table' has 3 columns, expected 2");
  EXPECT_EQ(testing::saved_state(target), before);
}

// Columns of one buffer share their row count: a state whose parts disagree does not load.
TEST(RlStateIo, RowsSharingACountMustAgree) {
  struct Columns {
    nn::Matrix a = nn::Matrix::Zero(4, 1), b = nn::Matrix::Zero(4, 1);
    int filled = 0;
    void visit_state(StateVisitor& v) {
      v.rows("a", a, filled);
      v.rows("b", b, filled);
    }
  };
  StateSaver saver;
  nn::Matrix three = nn::Matrix::Zero(3, 1), two = nn::Matrix::Zero(2, 1);
  std::int64_t n3 = 3, n2 = 2;
  saver.rows("a", three, n3);
  saver.rows("b", two, n2);
  std::stringstream stream;
  saver.write(stream);
  Columns columns;
  try {
    read_state(columns, stream, "columns");
    ADD_FAILURE() << "loaded";
  } catch (const nn::ArchiveError& e) {
    EXPECT_STREQ(
        e.what(),
        "nn archive 'columns': entry 'b' has 2 rows, another part of the same buffer has 3");
  }
  EXPECT_EQ(columns.filled, 0);
}

TEST(RlStateIo, AnAllZeroGeneratorStateIsRefused) {
  struct Words {
    std::int64_t w[4] = {0, 0, 0, 0};
    void visit_state(StateVisitor& v) {
      for (int i = 0; i < 4; ++i) v.integer("rng/" + std::to_string(i), w[i]);
    }
  };
  struct Generator {
    Rng rng{1};
    void visit_state(StateVisitor& v) { v.rng("rng", rng); }
  };
  std::stringstream stream;
  write_state(Words(), stream);
  Generator g;
  EXPECT_THROW(read_state(g, stream, "zero"), nn::ArchiveError);
}

TEST(RlStateIo, FirstNonFiniteNamesTheEntryThatDiverged) {
  Everything e = changed();
  const auto check = [&] {
    std::ostringstream out;
    e.save_state(out);
    std::istringstream in(out.str());
    return first_non_finite(in, "test state");
  };
  EXPECT_EQ(check(), std::nullopt);
  e.weights(0, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(check(), "weights");
  e.weights(0, 1) = 0;
  e.inner.mean[1] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(check(), "inner/mean");
  std::istringstream not_a_state("MTHRL-NN");
  EXPECT_THROW(first_non_finite(not_a_state, "test state"), nn::ArchiveError);
}

}  // namespace
}  // namespace mthrl::rl
