#include "mthrl/nn/init.hpp"

#include <Eigen/QR>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "name_table.hpp"

namespace mthrl::nn {
namespace {

Eigen::MatrixXd gaussian(Eigen::Index rows, Eigen::Index cols, rl::Rng& rng) {
  Eigen::MatrixXd m(rows, cols);
  // Row by row so that the stream order does not depend on Eigen's storage order.
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = rng.normal();
  }
  return m;
}

Eigen::MatrixXd orthogonal(Eigen::Index rows, Eigen::Index cols, rl::Rng& rng) {
  // QR of a tall Gaussian matrix; the sign fix makes Q uniformly distributed (Mezzadri 2007).
  const bool wide = cols > rows;
  const Eigen::Index tall = wide ? cols : rows;
  const Eigen::Index narrow = wide ? rows : cols;
  const Eigen::MatrixXd a = gaussian(tall, narrow, rng);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(tall, narrow);
  const Eigen::MatrixXd r = qr.matrixQR().topRows(narrow).triangularView<Eigen::Upper>();
  for (Eigen::Index j = 0; j < narrow; ++j) {
    if (r(j, j) < 0) q.col(j) *= -1.0;
  }
  if (wide) return q.transpose();
  return q;
}

constexpr std::array<std::pair<InitKind, std::string_view>, 4> kNames = {{
    {InitKind::kOrthogonal, "orthogonal"},
    {InitKind::kXavierUniform, "xavier_uniform"},
    {InitKind::kHeNormal, "he_normal"},
    {InitKind::kZeros, "zeros"},
}};

}  // namespace

template <typename T>
void initialize(MatrixR<T>& weight, const Init& init, rl::Rng& rng) {
  const Eigen::Index fan_in = weight.rows();
  const Eigen::Index fan_out = weight.cols();
  switch (init.kind) {
    case InitKind::kOrthogonal:
      weight = (init.gain * orthogonal(fan_in, fan_out, rng)).cast<T>();
      return;
    case InitKind::kXavierUniform: {
      const double a = init.gain * std::sqrt(6.0 / static_cast<double>(fan_in + fan_out));
      for (Eigen::Index i = 0; i < fan_in; ++i) {
        for (Eigen::Index j = 0; j < fan_out; ++j) {
          weight(i, j) = static_cast<T>(rng.uniform(-a, a));
        }
      }
      return;
    }
    case InitKind::kHeNormal:
      weight = (init.gain * std::sqrt(2.0 / static_cast<double>(fan_in)) *
                gaussian(fan_in, fan_out, rng))
                   .cast<T>();
      return;
    case InitKind::kZeros:
      weight.setZero();
      return;
  }
  throw std::invalid_argument("nn::initialize: unknown InitKind");
}

std::string_view to_string(InitKind kind) { return detail::name_in(kNames, kind); }

std::optional<InitKind> parse_init(std::string_view name) {
  return detail::value_in<InitKind>(kNames, name);
}

template void initialize(MatrixR<float>&, const Init&, rl::Rng&);
template void initialize(MatrixR<double>&, const Init&, rl::Rng&);

}  // namespace mthrl::nn
