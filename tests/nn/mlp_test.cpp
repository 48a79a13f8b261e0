// The MLP module and the initialisers.

#include "mthrl/nn/mlp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mthrl/nn/ops.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::nn {
namespace {

TEST(NnMlpSpec, ErrorsNameTheFieldAndTheValue) {
  std::string error;
  EXPECT_FALSE(MlpSpec{.widths = {4}}.is_valid(&error));
  EXPECT_EQ(error, "widths needs at least 2 entries (input and output), got 1");
  EXPECT_FALSE((MlpSpec{.widths = {4, 0, 2}}.is_valid(&error)));
  EXPECT_EQ(error, "widths[1] must be >= 1, got 0");
  EXPECT_FALSE((MlpSpec{.widths = {4, 2}, .leaky_slope = -1}.is_valid(&error)));
  EXPECT_EQ(error, "leaky_slope must be finite and >= 0, got -1");
  EXPECT_FALSE(
      (MlpSpec{.widths = {4, 2}, .output_init = {InitKind::kXavierUniform, 0}}.is_valid(&error)));
  EXPECT_EQ(error, "output_init.gain must be finite and > 0, got 0");
  EXPECT_TRUE((MlpSpec{.widths = {4, 2}}.is_valid(nullptr)));
  rl::Rng rng(1);
  EXPECT_THROW(Mlp(MlpSpec{.widths = {4, 0, 2}}, rng), std::invalid_argument);
}

TEST(NnMlp, LayersNamesAndShapes) {
  rl::Rng rng(1);
  Mlp net(MlpSpec{.widths = {42, 256, 128, 2}}, rng);
  EXPECT_EQ(net.num_layers(), 3);
  EXPECT_EQ(net.input_size(), 42);
  EXPECT_EQ(net.output_size(), 2);
  EXPECT_EQ(net.num_scalars(), 42 * 256 + 256 + 256 * 128 + 128 + 128 * 2 + 2);
  ASSERT_EQ(net.parameters().size(), 6u);
  EXPECT_EQ(net.parameters()[2]->name, "layer1.weight");
  EXPECT_EQ(net.parameters()[2]->value.rows(), 256);
  EXPECT_EQ(net.parameters()[2]->value.cols(), 128);
  EXPECT_EQ(net.parameters()[5]->name, "layer2.bias");
  EXPECT_TRUE(net.bias(0).value.isZero());
}

TEST(NnMlp, ForwardIsTheLayersComposed) {
  rl::Rng rng(2);
  Mlp net(MlpSpec{.widths = {3, 4, 2}, .output_activation = Activation::kTanh}, rng);
  net.bias(0).value.setConstant(0.1f);
  const Matrix x = Matrix::Ones(2, 3);
  Tape tape;
  const Matrix hidden =
      ((x * net.weight(0).value).rowwise() + net.bias(0).value.row(0)).cwiseMax(0.0f);
  const Matrix expected =
      ((hidden * net.weight(1).value).rowwise() + net.bias(1).value.row(0)).array().tanh().matrix();
  EXPECT_TRUE(net.forward(tape.input(x)).value().isApprox(expected, 1e-6f));
}

TEST(NnMlp, CopiesAreDeepAndIndependent) {
  rl::Rng rng(3);
  Mlp net(MlpSpec{.widths = {3, 4, 2}}, rng);
  Mlp target = net;
  EXPECT_EQ(target.weight(0).value, net.weight(0).value);
  EXPECT_NE(target.parameters()[0], net.parameters()[0]);
  EXPECT_EQ(target.parameters()[0], &target.weight(0));
  net.weight(0).value.setZero();
  EXPECT_FALSE(target.weight(0).value.isZero());
}

TEST(NnMlp, SameSeedSameWeightsOtherSeedOthers) {
  rl::Rng a(5);
  rl::Rng b(5);
  rl::Rng c(6);
  const MlpSpec spec{.widths = {5, 6, 3}};
  const Mlp x(spec, a);
  const Mlp y(spec, b);
  const Mlp z(spec, c);
  EXPECT_EQ(x.parameters()[0]->value, y.parameters()[0]->value);
  EXPECT_NE(x.parameters()[0]->value, z.parameters()[0]->value);
}

TEST(NnInit, OrthogonalHasOrthonormalColumnsOrRowsTimesGain) {
  rl::Rng rng(7);
  for (const auto& [rows, cols] : {std::pair{64, 16}, {16, 64}, {32, 32}}) {
    MatrixR<double> w(rows, cols);
    initialize(w, Init{InitKind::kOrthogonal, 2.0}, rng);
    const MatrixR<double> gram =
        rows >= cols ? MatrixR<double>(w.transpose() * w) : MatrixR<double>(w * w.transpose());
    EXPECT_TRUE(gram.isApprox(4.0 * MatrixR<double>::Identity(gram.rows(), gram.cols()), 1e-12))
        << rows << "x" << cols;
  }
}

TEST(NnInit, XavierStaysInsideItsBound) {
  rl::Rng rng(8);
  MatrixR<double> w(100, 50);
  initialize(w, Init{InitKind::kXavierUniform, 1.5}, rng);
  const double bound = 1.5 * std::sqrt(6.0 / 150.0);
  EXPECT_LE(w.cwiseAbs().maxCoeff(), bound);
  EXPECT_GT(w.cwiseAbs().maxCoeff(), 0.99 * bound);  // and fills it
  EXPECT_NEAR(w.mean(), 0, 0.02);
}

TEST(NnInit, HeNormalHasItsStandardDeviation) {
  rl::Rng rng(9);
  MatrixR<double> w(256, 256);
  initialize(w, Init{InitKind::kHeNormal, 1.0}, rng);
  const double std = std::sqrt((w.array() - w.mean()).square().mean());
  // 65536 draws: the sample deviation is within 1% of sqrt(2 / 256) by far.
  EXPECT_NEAR(std / std::sqrt(2.0 / 256), 1.0, 0.01);
  EXPECT_NEAR(w.mean(), 0, 0.002);
}

TEST(NnInit, ZerosAndNames) {
  rl::Rng rng(1);
  Matrix w = Matrix::Ones(3, 3);
  initialize(w, Init{InitKind::kZeros, 1.0}, rng);
  EXPECT_TRUE(w.isZero());
  for (const InitKind kind :
       {InitKind::kOrthogonal, InitKind::kXavierUniform, InitKind::kHeNormal, InitKind::kZeros}) {
    EXPECT_EQ(parse_init(to_string(kind)), kind);
  }
  EXPECT_EQ(parse_init("glorot"), std::nullopt);
  for (const Activation a : {Activation::kIdentity, Activation::kRelu, Activation::kLeakyRelu,
                             Activation::kTanh, Activation::kSigmoid, Activation::kSoftplus}) {
    EXPECT_EQ(parse_activation(to_string(a)), a);
  }
  EXPECT_EQ(parse_activation("gelu"), std::nullopt);
}

}  // namespace
}  // namespace mthrl::nn
