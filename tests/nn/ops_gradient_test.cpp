// Finite-difference checks of every op's gradient (double precision).

#include <fmt/format.h>

#include <deque>

#include "gradient_check.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/rl/rng.hpp"

namespace mthrl::nn::testing {
namespace {

class NnOpGradient : public ::testing::Test {
 protected:
  // A parameter with uniform random entries in [lo, hi].
  ParameterD* input(int rows, int cols, double lo = -1, double hi = 1) {
    params_.emplace_back(fmt::format("x{}", params_.size()), rows, cols);
    params_.back().value = random_matrix<double>(rows, cols, rng_, lo, hi);
    return &params_.back();
  }

  rl::Rng rng_{7};
  std::deque<ParameterD> params_;
};

// Widths 3 and 7 take the narrow (matrix-vector) and the wide (GEMM) product paths; inner
// sizes 2 and 6 do the same for the input gradient.
TEST_F(NnOpGradient, LinearWithEveryActivation) {
  for (const Activation activation :
       {Activation::kIdentity, Activation::kRelu, Activation::kLeakyRelu, Activation::kTanh,
        Activation::kSigmoid, Activation::kSoftplus}) {
    for (const auto& [in, out] : {std::pair{6, 3}, {2, 7}, {6, 7}}) {
      SCOPED_TRACE(::testing::Message() << to_string(activation) << " " << in << "->" << out);
      ParameterD* x = input(5, in);
      ParameterD* w = input(in, out);
      ParameterD* b = input(1, out);
      expect_gradients_match({x, w, b}, [&](const std::vector<VarD>& v) {
        return linear(v[0], v[1], v[2], activation, 0.1);
      });
    }
  }
}

// A batch and widths past one GEMM tile (12 rows and 16 doubles with AVX-512) and off their
// multiples, so that the three products run several row tiles and partial panels.
TEST_F(NnOpGradient, LinearPastOneGemmTile) {
  ParameterD* x = input(19, 17);
  ParameterD* w = input(17, 21);
  ParameterD* b = input(1, 21);
  expect_gradients_match({x, w, b}, [](const std::vector<VarD>& v) {
    return linear(v[0], v[1], v[2], Activation::kTanh);
  });
}

TEST_F(NnOpGradient, Matmul) {
  for (const auto& [inner, out] : {std::pair{6, 2}, {3, 7}, {6, 7}}) {
    SCOPED_TRACE(::testing::Message() << inner << "x" << out);
    expect_gradients_match({input(3, inner), input(inner, out)},
                           [](const std::vector<VarD>& v) { return matmul(v[0], v[1]); });
  }
}

TEST_F(NnOpGradient, StandaloneActivations) {
  for (const Activation activation :
       {Activation::kIdentity, Activation::kRelu, Activation::kLeakyRelu, Activation::kTanh,
        Activation::kSigmoid, Activation::kSoftplus}) {
    SCOPED_TRACE(std::string(to_string(activation)));
    expect_gradients_match({input(4, 3, -3, 3)}, [&](const std::vector<VarD>& v) {
      return activate(v[0], activation, 0.2);
    });
  }
}

TEST_F(NnOpGradient, NamedActivationsMatchActivate) {
  expect_gradients_match({input(3, 3)}, [](const std::vector<VarD>& v) {
    return relu(v[0]) + leaky_relu(v[0], 0.3) + tanh(v[0]) + sigmoid(v[0]) + softplus(v[0]);
  });
}

TEST_F(NnOpGradient, ExpLogSquare) {
  expect_gradients_match({input(3, 4)}, [](const std::vector<VarD>& v) { return exp(v[0]); });
  expect_gradients_match({input(3, 4, 0.3, 3)},
                         [](const std::vector<VarD>& v) { return log(v[0]); });
  expect_gradients_match({input(3, 4)}, [](const std::vector<VarD>& v) { return square(v[0]); });
}

TEST_F(NnOpGradient, ClampInsideAndOutside) {
  // Entries in [-2, 2] with bounds [-1, 1]: both the pass-through and the cut-off parts.
  expect_gradients_match({input(6, 5, -2, 2)},
                         [](const std::vector<VarD>& v) { return clamp(v[0], -1.0, 1.0); });
}

TEST_F(NnOpGradient, ScalarOperators) {
  expect_gradients_match({input(3, 2)}, [](const std::vector<VarD>& v) {
    return 2.0 * v[0] - v[0] / 4.0 + (1.0 - v[0]) * 3.0 + (v[0] + 0.5) - (-v[0]) - 2.0;
  });
}

TEST_F(NnOpGradient, BinaryOpsWithEveryBroadcast) {
  using Op = VarD (*)(VarD, VarD);
  const std::vector<std::pair<const char*, Op>> ops = {
      {"add", &add<double>}, {"sub", &sub<double>},         {"mul", &mul<double>},
      {"div", &div<double>}, {"minimum", &minimum<double>}, {"maximum", &maximum<double>}};
  for (const auto& [name, op] : ops) {
    for (const auto& [rows, cols] : {std::pair{4, 3}, {1, 3}, {4, 1}, {1, 1}}) {
      SCOPED_TRACE(::testing::Message() << name << " with right operand " << rows << "x" << cols);
      // Right operands away from zero so that div is smooth.
      ParameterD* b = input(rows, cols, 0.5, 2);
      expect_gradients_match({input(4, 3, -2, 2), b},
                             [&](const std::vector<VarD>& v) { return op(v[0], v[1]); });
    }
  }
}

TEST_F(NnOpGradient, SameVarOnBothSides) {
  expect_gradients_match({input(3, 3)}, [](const std::vector<VarD>& v) { return v[0] * v[0]; });
}

TEST_F(NnOpGradient, ConcatSliceRepeatReshape) {
  expect_gradients_match({input(3, 2), input(3, 4)},
                         [](const std::vector<VarD>& v) { return concat_cols(v[0], v[1]); });
  expect_gradients_match({input(3, 6)},
                         [](const std::vector<VarD>& v) { return slice_cols(v[0], 2, 3); });
  expect_gradients_match({input(3, 2)},
                         [](const std::vector<VarD>& v) { return repeat_rows(v[0], 4); });
  expect_gradients_match({input(4, 6)},
                         [](const std::vector<VarD>& v) { return reshape(v[0], 8, 3); });
}

TEST_F(NnOpGradient, GatherAndRowExtremes) {
  Indices index(5);
  index << 2, 0, 3, 3, 1;
  expect_gradients_match({input(5, 4)},
                         [&](const std::vector<VarD>& v) { return gather(v[0], index); });
  expect_gradients_match({input(5, 4)}, [](const std::vector<VarD>& v) { return row_max(v[0]); });
  expect_gradients_match({input(5, 4)}, [](const std::vector<VarD>& v) { return row_min(v[0]); });
}

TEST_F(NnOpGradient, Reductions) {
  expect_gradients_match({input(4, 3)}, [](const std::vector<VarD>& v) { return sum(v[0]); });
  expect_gradients_match({input(4, 3)}, [](const std::vector<VarD>& v) { return mean(v[0]); });
  expect_gradients_match({input(4, 3)}, [](const std::vector<VarD>& v) { return row_sum(v[0]); });
}

TEST_F(NnOpGradient, Losses) {
  expect_gradients_match({input(6, 2), input(6, 2)},
                         [](const std::vector<VarD>& v) { return mse(v[0], v[1]); });
  // Errors in [-2, 2] with delta 0.7: both the quadratic and the linear part.
  expect_gradients_match({input(8, 2, -1, 1), input(8, 2, -1, 1)},
                         [](const std::vector<VarD>& v) { return huber(v[0], v[1], 0.7); });
}

TEST_F(NnOpGradient, GaussianLogProb) {
  // Per-sample log_std (SAC) and one state-independent row (PPO).
  for (const int log_std_rows : {5, 1}) {
    SCOPED_TRACE(log_std_rows);
    expect_gradients_match(
        {input(5, 3), input(5, 3), input(log_std_rows, 3, -1, 0.5)},
        [](const std::vector<VarD>& v) { return gaussian_log_prob(v[0], v[1], v[2]); });
  }
}

TEST_F(NnOpGradient, TanhSquashing) {
  expect_gradients_match({input(4, 2, -3, 3)},
                         [](const std::vector<VarD>& v) { return tanh_log_det_jacobian(v[0]); });
  // Reparameterised SAC sample u = mean + exp(log_std) * noise: gradients reach mean and log_std
  // through u as well as directly.
  ParameterD* noise = input(4, 2);
  expect_gradients_match({input(4, 2), input(4, 2, -1, 0.5)}, [&](const std::vector<VarD>& v) {
    const VarD u = v[0] + exp(v[1]) * v[0].tape().input(noise->value);
    return squashed_gaussian_log_prob(u, v[0], v[1]);
  });
}

TEST_F(NnOpGradient, WholeMlp) {
  for (const Activation hidden : {Activation::kTanh, Activation::kRelu, Activation::kLeakyRelu}) {
    SCOPED_TRACE(std::string(to_string(hidden)));
    rl::Rng rng(3);
    BasicMlp<double> net(MlpSpec{.widths = {5, 7, 6, 3},
                                 .hidden_activation = hidden,
                                 .output_activation = Activation::kTanh},
                         rng);
    ParameterD* x = input(4, 5);
    ParameterD* target = input(4, 3);
    std::vector<ParameterD*> checked = {x, target};
    for (ParameterD* p : net.parameters()) {
      p->value +=
          random_matrix<double>(p->value.rows(), p->value.cols(), rng, -0.1, 0.1);  // biases too
      checked.push_back(p);
    }
    expect_gradients_match(
        checked, [&](const std::vector<VarD>& v) { return mse(net.forward(v[0]), v[1]); });
  }
}

TEST_F(NnOpGradient, ActorThroughCritic) {
  // The TD3/P-AC actor loss: -mean Q(s, mu(s)), with everything trainable.
  rl::Rng rng(5);
  BasicMlp<double> actor(MlpSpec{.widths = {4, 6, 2}, .output_activation = Activation::kTanh}, rng);
  BasicMlp<double> critic(MlpSpec{.widths = {6, 8, 1}}, rng);
  ParameterD* s = input(3, 4);
  std::vector<ParameterD*> checked = {s};
  for (ParameterD* p : actor.parameters()) checked.push_back(p);
  for (ParameterD* p : critic.parameters()) checked.push_back(p);
  expect_gradients_match(checked, [&](const std::vector<VarD>& v) {
    return -mean(critic.forward(concat_cols(v[0], actor.forward(v[0]))));
  });
}

}  // namespace
}  // namespace mthrl::nn::testing
