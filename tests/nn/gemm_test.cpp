// The layer products' GEMM (core/src/nn/gemm.hpp) and its narrow special cases (products.hpp)
// against a naive double-precision reference, in float and double, over sizes that run every
// path: row tiles of every height, full and partial column panels, full and partial register
// transposes of the packing, depth 0.
//
// Tolerance: a dot product of depth k in precision eps is within about k eps sum|a b| of the
// exact value; the test allows 2 (k + 2) eps times sum|a b| + |bias| + |C before| (+1 for the
// activation's own rounding), i.e. about 1e-5 of that magnitude for float at k = 37.

#include "gemm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "mthrl/rl/rng.hpp"
#include "products.hpp"
#include "random_matrix.hpp"

namespace mthrl::nn::testing {
namespace {

using detail::gemm::ALayout;
using detail::gemm::Epilogue;

double activate(double z, Activation activation, double slope) {
  switch (activation) {
    case Activation::kIdentity:
      return z;
    case Activation::kRelu:
      return z > 0 ? z : 0;
    case Activation::kLeakyRelu:
      return z > 0 ? z : slope * z;
    case Activation::kTanh:
      return std::tanh(z);
    case Activation::kSigmoid:
      return 1 / (1 + std::exp(-z));
    case Activation::kSoftplus:
      return std::log1p(std::exp(z));
  }
  return z;
}

// One product C (m x n) op= op(A) op(B) with every operand stored with a larger row stride than
// it needs, so that the strides are exercised and writes outside C show up.
template <typename T>
struct Case {
  int m, n, k;
  ALayout layout;     // op(A) = A (m x k) or A^T (A is k x m)
  bool b_transposed;  // op(B) = B (k x n) or B^T (B is n x k)
  Epilogue<T> epilogue;
};

constexpr int kPad = 3;  // extra columns of every stored matrix

template <typename T>
void check(const Case<T>& c, rl::Rng& rng) {
  SCOPED_TRACE(::testing::Message()
               << c.m << "x" << c.n << "x" << c.k << (c.layout == ALayout::kColumns ? " A^T" : "")
               << (c.b_transposed ? " B^T" : "") << (c.epilogue.accumulate ? " +=" : " =")
               << (c.epilogue.bias != nullptr ? " bias " : " ")
               << to_string(c.epilogue.activation));
  const bool a_t = c.layout == ALayout::kColumns;
  const MatrixR<T> a =
      a_t ? random_matrix<T>(c.k, c.m + kPad, rng) : random_matrix<T>(c.m, c.k + kPad, rng);
  const MatrixR<T> b = c.b_transposed ? random_matrix<T>(c.n, c.k + kPad, rng)
                                      : random_matrix<T>(c.k, c.n + kPad, rng);
  // Assigning must overwrite every entry: start from NaN, which any entry left alone keeps.
  MatrixR<T> out = c.epilogue.accumulate
                       ? random_matrix<T>(c.m, c.n + kPad, rng)
                       : MatrixR<T>::Constant(c.m, c.n + kPad, std::numeric_limits<T>::quiet_NaN());
  const MatrixR<T> before = out;
  MatrixR<T> pack;
  detail::gemm::BOperand<T> b_operand{b.data(), b.cols(), c.b_transposed};
  if (a_t) {
    detail::gemm::multiply<T, ALayout::kColumns>(c.m, c.n, c.k, a.data(), a.cols(), b_operand,
                                                 out.data(), out.cols(), c.epilogue, pack);
  } else {
    detail::gemm::multiply<T, ALayout::kRows>(c.m, c.n, c.k, a.data(), a.cols(), b_operand,
                                              out.data(), out.cols(), c.epilogue, pack);
  }
  const double eps = std::numeric_limits<T>::epsilon();
  for (int i = 0; i < c.m; ++i) {
    for (int j = 0; j < c.n; ++j) {
      double sum = 0, magnitude = 0;
      for (int p = 0; p < c.k; ++p) {
        const double term =
            double(a_t ? a(p, i) : a(i, p)) * double(c.b_transposed ? b(j, p) : b(p, j));
        sum += term;
        magnitude += std::abs(term);
      }
      if (c.epilogue.bias != nullptr) {
        sum += c.epilogue.bias[j];
        magnitude += std::abs(c.epilogue.bias[j]);
      }
      if (c.epilogue.accumulate) {
        sum += before(i, j);
        magnitude += std::abs(before(i, j));
      }
      const double expected = activate(sum, c.epilogue.activation, c.epilogue.slope);
      const double tolerance = 2 * (c.k + 2) * eps * (magnitude + 1);
      ASSERT_NEAR(out(i, j), expected, tolerance) << "at (" << i << ", " << j << ")";
    }
    for (int j = c.n; j < c.n + kPad; ++j) {
      ASSERT_TRUE(std::isnan(out(i, j)) ? std::isnan(before(i, j)) : out(i, j) == before(i, j))
          << "wrote outside C at (" << i << ", " << j << ")";
    }
  }
}

template <typename T>
class NnGemm : public ::testing::Test {
 protected:
  rl::Rng rng_{11};
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(NnGemm, Scalars);

// Rows 0..25 run tiles of every height up to 12 rows (6 with 16 vector registers) and splits into
// several tiles; the columns run one and several panels of 8, 16 or 32 values, full and partial.
const std::vector<int> kRows = [] {
  std::vector<int> rows;
  for (int m = 0; m <= 25; ++m) rows.push_back(m);
  for (int m : {37, 63, 65, 129}) rows.push_back(m);
  return rows;
}();
const std::vector<int> kCols = {0, 1, 3, 5, 8, 15, 16, 17, 31, 32, 33, 47, 64, 65, 129};

TYPED_TEST(NnGemm, EveryLayoutShapeAndMode) {
  for (const ALayout layout : {ALayout::kRows, ALayout::kColumns}) {
    for (const bool b_transposed : {false, true}) {
      for (const bool accumulate : {false, true}) {
        for (const int m : kRows) {
          for (const int n : kCols) {
            for (const int k : {0, 1, 7, 37}) {
              check<TypeParam>({m, n, k, layout, b_transposed, {.accumulate = accumulate}},
                               this->rng_);
            }
          }
        }
      }
    }
  }
}

TYPED_TEST(NnGemm, Depths) {
  std::vector<int> depths;
  for (int k = 0; k <= 37; ++k) depths.push_back(k);
  for (int k : {63, 65, 129, 257}) depths.push_back(k);
  for (const ALayout layout : {ALayout::kRows, ALayout::kColumns}) {
    for (const bool b_transposed : {false, true}) {
      for (const int k : depths)
        check<TypeParam>({13, 33, k, layout, b_transposed, {}}, this->rng_);
    }
  }
}

// The forward's epilogue: bias row and every activation, assigning and accumulating.
TYPED_TEST(NnGemm, BiasAndEveryActivation) {
  const MatrixR<TypeParam> bias = random_matrix<TypeParam>(1, 129, this->rng_, -2, 2);
  for (const Activation activation :
       {Activation::kIdentity, Activation::kRelu, Activation::kLeakyRelu, Activation::kTanh,
        Activation::kSigmoid, Activation::kSoftplus}) {
    for (const bool accumulate : {false, true}) {
      for (const int m : {1, 5, 12, 25}) {
        for (const int n : {1, 17, 32, 33, 129}) {
          const Epilogue<TypeParam> e{.accumulate = accumulate,
                                      .bias = bias.data(),
                                      .activation = activation,
                                      .slope = TypeParam(0.1)};
          check<TypeParam>({m, n, 37, ALayout::kRows, false, e}, this->rng_);
        }
      }
    }
  }
}

// products.hpp's entry points, whose narrow cases (up to 4 output columns, or a depth of up to 4
// for a b^T) skip the GEMM: each against the reference, both sides of the threshold.
TYPED_TEST(NnGemm, ProductsNarrowAndWide) {
  using T = TypeParam;
  using Map = MatrixMap<T>;
  using ConstMap = ConstMatrixMap<T>;
  const double tolerance = 64 * std::numeric_limits<T>::epsilon();
  MatrixR<T> staging;
  // One row is the acting case, which has its own path.
  for (const int rows : {1, 7}) {
    for (const int narrow : {0, 1, 2, 4, 5, 9}) {
      SCOPED_TRACE(::testing::Message() << "narrow side " << narrow << ", rows " << rows);
      for (const bool accumulate : {false, true}) {
        const MatrixR<T> x = random_matrix<T>(rows, 6, this->rng_);
        const MatrixR<T> w = random_matrix<T>(6, narrow, this->rng_);
        const MatrixR<T> bias = random_matrix<T>(1, narrow, this->rng_);
        const MatrixR<T> start = random_matrix<T>(rows, narrow, this->rng_);
        MatrixR<T> y = start;
        detail::product<T>(
            Map(y.data(), rows, narrow), ConstMap(x.data(), rows, 6), ConstMap(w.data(), 6, narrow),
            {.accumulate = accumulate, .bias = bias.data(), .activation = Activation::kTanh},
            staging);
        MatrixR<T> expected = x * w;
        expected.rowwise() += bias.row(0);
        if (accumulate) expected += start;
        expected = expected.array().tanh().matrix();
        EXPECT_TRUE(y.isApprox(expected, tolerance) || (y - expected).norm() < tolerance)
            << "product\n"
            << y << "\nexpected\n"
            << expected;

        // x^T dz: 6 x narrow from rows x 6 and rows x narrow.
        const MatrixR<T> dz = random_matrix<T>(rows, narrow, this->rng_);
        MatrixR<T> dw = random_matrix<T>(6, narrow, this->rng_);
        const MatrixR<T> dw_expected =
            (accumulate ? dw : MatrixR<T>::Zero(6, narrow)) + x.transpose() * dz;
        detail::transposed_product<T>(Map(dw.data(), 6, narrow), accumulate,
                                      ConstMap(x.data(), rows, 6),
                                      ConstMap(dz.data(), rows, narrow), staging);
        EXPECT_LT((dw - dw_expected).norm(), tolerance * (1 + dw_expected.norm())) << "x^T dz";

        // dz w^T: rows x 6 from rows x narrow and 6 x narrow.
        MatrixR<T> dx = random_matrix<T>(rows, 6, this->rng_);
        const MatrixR<T> dx_expected =
            (accumulate ? dx : MatrixR<T>::Zero(rows, 6)) + dz * w.transpose();
        detail::product_transposed<T>(Map(dx.data(), rows, 6), accumulate,
                                      ConstMap(dz.data(), rows, narrow),
                                      ConstMap(w.data(), 6, narrow), staging);
        EXPECT_LT((dx - dx_expected).norm(), tolerance * (1 + dx_expected.norm())) << "dz w^T";
      }
    }
  }
}

// Fixed summation order: the same inputs give the same bits, whatever the pack buffer held.
TYPED_TEST(NnGemm, BitIdenticalAcrossCalls) {
  using T = TypeParam;
  const MatrixR<T> a = random_matrix<T>(65, 129, this->rng_);
  const MatrixR<T> b = random_matrix<T>(129, 47, this->rng_);
  MatrixR<T> first(65, 47), second(65, 47), pack;
  detail::gemm::multiply<T, ALayout::kRows>(65, 47, 129, a.data(), 129, {b.data(), 47, false},
                                            first.data(), 47, {}, pack);
  pack.setConstant(T(3));
  detail::gemm::multiply<T, ALayout::kRows>(65, 47, 129, a.data(), 129, {b.data(), 47, false},
                                            second.data(), 47, {}, pack);
  EXPECT_EQ(0, std::memcmp(first.data(), second.data(), sizeof(T) * first.size()));
}

}  // namespace
}  // namespace mthrl::nn::testing
