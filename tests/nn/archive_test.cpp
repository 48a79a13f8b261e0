// Checkpoints: bit-exact round trips, full optimiser state, and the errors of bad files.

#include "mthrl/nn/archive.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "mthrl/nn/adam.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/nn/ops.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/rl/state_io.hpp"
#include "random_matrix.hpp"

namespace mthrl::nn {
namespace {

namespace fs = std::filesystem;

class NnArchive : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mthrl_nn_archive_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void overwrite(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
  }
  // The message of the ArchiveError that `load` throws.
  template <typename F>
  std::string error_of(F load) {
    try {
      load();
    } catch (const ArchiveError& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
  rl::Rng rng_{21};
};

TEST_F(NnArchive, RoundTripIsBitExact) {
  Mlp net(MlpSpec{.widths = {5, 7, 3}}, rng_);
  // Values that a text format would lose: signed zero, subnormals, infinities, a NaN payload.
  net.bias(0).value << -0.0f, std::numeric_limits<float>::denorm_min(),
      std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
      std::numeric_limits<float>::quiet_NaN(), 1e-38f, 3.4e38f;
  ArchiveWriter out;
  out.add_parameters("critic", net.parameters());
  out.add_int("env_steps", -123456789012345);
  out.add_matrix<double>("norm/mean", testing::random_matrix<double>(2, 3, rng_));
  out.write(dir_ / "net.nnar");

  rl::Rng other(99);
  Mlp loaded(MlpSpec{.widths = {5, 7, 3}}, other);
  const ArchiveReader in = ArchiveReader::open(dir_ / "net.nnar");
  in.load_parameters("critic", loaded.parameters());
  for (std::size_t i = 0; i < net.parameters().size(); ++i) {
    const Matrix& a = net.parameters()[i]->value;
    const Matrix& b = loaded.parameters()[i]->value;
    EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(float) * a.size()), 0) << i;
  }
  EXPECT_EQ(in.read_int("env_steps"), -123456789012345);
  EXPECT_EQ(in.names(), (std::vector<std::string>{"critic/layer0.bias", "critic/layer0.weight",
                                                  "critic/layer1.bias", "critic/layer1.weight",
                                                  "env_steps", "norm/mean"}));
  // Writing the loaded net again gives the same bytes.
  ArchiveWriter again;
  again.add_parameters("critic", loaded.parameters());
  ArchiveWriter first;
  first.add_parameters("critic", net.parameters());
  EXPECT_EQ(again.bytes(), first.bytes());
}

// A net and its Adam as one object with state (rl/state_io.hpp).
struct Trained {
  Mlp& net;
  Adam& adam;
  void visit_state(rl::StateVisitor& v) {
    v.parameters("net", net.parameters());
    v.object("adam", adam);
  }
};

TEST_F(NnArchive, AdamStateResumesBitExactly) {
  // Train 5 steps in one go, or 3, checkpoint, restore into fresh objects and train 2 more.
  const MlpSpec spec{.widths = {4, 6, 2}};
  const Matrix x = testing::random_matrix(8, 4, rng_);
  const Matrix y = testing::random_matrix(8, 2, rng_);
  const AdamOptions options{.lr = LrSchedule::linear(1e-2, 1e-3, 4)};
  const auto train = [&](Mlp& net, Adam& adam, int steps) {
    Tape tape;
    for (int i = 0; i < steps; ++i) {
      tape.clear();
      adam.zero_grad();
      tape.backward(mse(net.forward(tape.input(x)), tape.input(y)));
      adam.step();
    }
  };
  rl::Rng seed_a(1);
  Mlp straight(spec, seed_a);
  Adam straight_adam(straight.parameters(), options);
  train(straight, straight_adam, 5);

  rl::Rng seed_b(1);
  Mlp first(spec, seed_b);
  Adam first_adam(first.parameters(), options);
  train(first, first_adam, 3);
  std::stringstream saved;
  rl::write_state(Trained{first, first_adam}, saved);

  rl::Rng seed_c(2);
  Mlp resumed(spec, seed_c);
  Adam resumed_adam(resumed.parameters(), options);
  Trained into{resumed, resumed_adam};
  rl::read_state(into, saved, "resume");
  EXPECT_EQ(resumed_adam.steps(), 3);
  EXPECT_EQ(resumed_adam.learning_rate(), first_adam.learning_rate());
  train(resumed, resumed_adam, 2);
  for (std::size_t i = 0; i < straight.parameters().size(); ++i) {
    EXPECT_EQ(resumed.parameters()[i]->value, straight.parameters()[i]->value) << i;
  }
}

TEST_F(NnArchive, TruncatedCorruptAndForeignFiles) {
  Mlp net(MlpSpec{.widths = {3, 4, 2}}, rng_);
  ArchiveWriter out;
  out.add_parameters("actor", net.parameters());
  const fs::path path = dir_ / "actor.nnar";
  out.write(path);
  const std::string good = read(path);
  const auto load = [&] { ArchiveReader::open(path).load_parameters("actor", net.parameters()); };
  const std::string where = "nn archive '" + path.string() + "': ";

  overwrite(path, good.substr(0, good.size() - 10));
  EXPECT_EQ(error_of(load), where + "truncated: expected " + std::to_string(good.size()) +
                                " bytes, the file has " + std::to_string(good.size() - 10));
  overwrite(path, good.substr(0, 20));
  EXPECT_EQ(error_of(load),
            where + "truncated: 20 bytes, shorter than the 32-byte header and checksum");

  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  overwrite(path, flipped);
  EXPECT_EQ(error_of(load), where + "checksum mismatch: the file is corrupt");

  overwrite(path, good + "x");
  EXPECT_EQ(error_of(load), where + "1 unexpected bytes after the end of the archive (" +
                                std::to_string(good.size()) + " expected)");

  overwrite(path, "name: a YAML file, not an archive\n");
  EXPECT_EQ(error_of(load), where + "not an nn archive (bad magic bytes)");

  std::string newer = good;
  newer[8] = 2;  // the version field
  overwrite(path, newer);
  EXPECT_EQ(error_of(load), where + "unsupported format version 2 (this build reads version 1)");

  fs::remove(path);
  EXPECT_EQ(error_of(load), where + "cannot open the file");
}

TEST_F(NnArchive, ModelMismatchesLeaveTheModelUntouched) {
  Mlp saved(MlpSpec{.widths = {3, 4, 2}}, rng_);
  ArchiveWriter out;
  out.add_parameters("actor", saved.parameters());
  out.add_int("steps", 1);
  const ArchiveReader in = ArchiveReader::parse(out.bytes(), "policy.nnar");

  Mlp wider(MlpSpec{.widths = {3, 5, 2}}, rng_);
  const Mlp before = wider;
  EXPECT_EQ(error_of([&] { in.load_parameters("actor", wider.parameters()); }),
            "nn archive 'policy.nnar': entry 'actor/layer0.weight' is 3x4 in the file, the model "
            "has 3x5");
  EXPECT_EQ(wider.weight(1).value, before.weight(1).value);  // nothing was half-loaded

  Mlp deeper(MlpSpec{.widths = {3, 4, 4, 2}}, rng_);
  EXPECT_EQ(error_of([&] { in.load_parameters("actor", deeper.parameters()); }),
            "nn archive 'policy.nnar': entry 'actor/layer1.weight' is 4x2 in the file, the model "
            "has 4x4");
  Mlp shallower(MlpSpec{.widths = {3, 4}}, rng_);
  EXPECT_EQ(error_of([&] { in.load_parameters("actor", shallower.parameters()); }),
            "nn archive 'policy.nnar': entry 'actor/layer1.bias' matches no parameter of the "
            "model");
  EXPECT_EQ(error_of([&] { in.load_parameters("critic", saved.parameters()); }),
            "nn archive 'policy.nnar': missing entry 'critic/layer0.weight'");
  BasicMlp<double> in_double(MlpSpec{.widths = {3, 4, 2}}, rng_);
  EXPECT_EQ(error_of([&] { in.load_parameters("actor", in_double.parameters()); }),
            "nn archive 'policy.nnar': entry 'actor/layer0.weight' is float32, expected float64");
  EXPECT_EQ(error_of([&] { in.read_int("actor/layer0.bias"); }),
            "nn archive 'policy.nnar': entry 'actor/layer0.bias' is float32, expected int64");

  Adam adam(saved.parameters(), AdamOptions{});
  std::stringstream empty;
  rl::StateSaver().write(empty);
  EXPECT_EQ(error_of([&] { rl::read_state(adam, empty, "adam state"); }),
            "nn archive 'adam state': missing entry 'steps'");
}

TEST_F(NnArchive, DuplicateNamesAreRefusedWhenWriting) {
  ArchiveWriter out;
  out.add_int("a", 1);
  EXPECT_THROW(out.add_int("a", 2), std::invalid_argument);
}

}  // namespace
}  // namespace mthrl::nn
