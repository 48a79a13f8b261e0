// `mthrl tensorboard`: event files that TensorBoard reads, checked by decoding them here: the
// TFRecord frames and their CRC-32C (this test's own CRC, pinned to the standard check value),
// the file_version event, and one scalar per logged value at its episode.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <sstream>

#include "support/host_run.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

using testing::HostRun;
using testing::lines;
using testing::read;
using testing::run_host;
using testing::shipped_config;

constexpr bool kAllPlugins = MTHRL_ALL_PLUGINS;

std::uint32_t crc32c(std::string_view bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (char b : bytes) {
    c ^= static_cast<unsigned char>(b);
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0x82F63B78u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}

std::uint64_t le(std::string_view b, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[i]);
  return v;
}

// A protocol buffer read field by field: (field, wire type, payload) of the fields used here.
struct Reader {
  std::string_view data;
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0;; shift += 7) {
      const auto byte = static_cast<unsigned char>(data.front());
      data.remove_prefix(1);
      v |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
      if (!(byte & 0x80)) return v;
    }
  }
  bool next(int& field, int& wire, std::string_view& payload, std::uint64_t& number) {
    if (data.empty()) return false;
    const std::uint64_t key = varint();
    field = static_cast<int>(key >> 3);
    wire = static_cast<int>(key & 7);
    if (wire == 0) {
      number = varint();
    } else if (wire == 1 || wire == 5) {
      const int n = wire == 1 ? 8 : 4;
      number = le(data, n);
      data.remove_prefix(n);
    } else {
      const std::uint64_t n = varint();
      payload = data.substr(0, n);
      data.remove_prefix(n);
    }
    return true;
  }
};

struct Scalar {
  std::int64_t step;
  float value;
};

// Every scalar of an event file by tag, and its file_version; fails the test on a bad frame.
std::map<std::string, std::vector<Scalar>> decode(const std::string& file, std::string& version) {
  std::map<std::string, std::vector<Scalar>> out;
  const auto masked = [](std::uint32_t c) { return ((c >> 15) | (c << 17)) + 0xa282ead8u; };
  for (std::string_view rest = file; !rest.empty();) {
    const std::uint64_t n = le(rest, 8);
    EXPECT_EQ(le(rest.substr(8), 4), masked(crc32c(rest.substr(0, 8))));
    const std::string_view event = rest.substr(12, n);
    EXPECT_EQ(le(rest.substr(12 + n), 4), masked(crc32c(event)));
    rest.remove_prefix(16 + n);
    Reader r{event};
    int field = 0, wire = 0;
    std::string_view payload;
    std::uint64_t number = 0, step = 0;
    while (r.next(field, wire, payload, number)) {
      if (field == 2) step = number;
      if (field == 3) version = payload;
      if (field != 5) continue;
      Reader summary{payload};
      while (summary.next(field, wire, payload, number)) {
        Reader value{payload};
        std::string tag;
        float v = 0;
        while (value.next(field, wire, payload, number)) {
          if (field == 1) tag = payload;
          if (field == 2) {
            const auto bits = static_cast<std::uint32_t>(number);
            std::memcpy(&v, &bits, sizeof v);
          }
        }
        out[tag].push_back({static_cast<std::int64_t>(step), v});
      }
    }
  }
  return out;
}

TEST(Tensorboard, WritesEveryLoggedValueAsAScalarAtItsEpisode) {
  ASSERT_EQ(crc32c("123456789"), 0xE3069283u);  // the CRC-32C check value
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path run = testing::scratch_dir("run") / "run";
  ASSERT_EQ(run_host({"train", shipped_config("mthrl_h"), "--run-dir", run.string(), "--set",
                      "runner.episodes=3", "--set", "runner.eval_every=1", "--set",
                      "runner.eval_episodes=1", "--set", "env.duration=10"})
                .status,
            0);
  const HostRun tb = run_host({"tensorboard", run.string()});
  ASSERT_EQ(tb.status, 0) << tb.err;
  EXPECT_THAT(tb.out, ::testing::HasSubstr("tensorboard --logdir"));
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(run / "tensorboard" / "mthrl_h")) {
    files.push_back(e.path());
  }
  ASSERT_EQ(files.size(), 1u);
  EXPECT_THAT(files[0].filename().string(), ::testing::StartsWith("events.out.tfevents."));

  std::string version;
  const auto scalars = decode(read(files[0]), version);
  EXPECT_EQ(version, "brain.Event:2");
  // train/TR: progress.csv's TR column, episode by episode, as floats.
  const std::vector<std::string> progress = lines(read(run / "progress.csv"));
  ASSERT_EQ(progress.size(), 4u);
  ASSERT_EQ(scalars.count("train/TR"), 1u);
  const std::vector<Scalar>& tr = scalars.at("train/TR");
  ASSERT_EQ(tr.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<std::string> cells;
    std::istringstream row(progress[k + 1]);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    EXPECT_EQ(tr[k].step, static_cast<std::int64_t>(k + 1));
    EXPECT_EQ(tr[k].value, static_cast<float>(std::stod(cells[5])));  // TR is the 6th column
  }
  EXPECT_EQ(scalars.at("validation/TR").size(), 3u);
  EXPECT_EQ(scalars.count("train/seed"), 0u);
  EXPECT_EQ(scalars.count("train/wall_s"), 0u);
  EXPECT_EQ(run_host({"tensorboard", testing::scratch_dir("empty").string()}).status, 2);
}

}  // namespace
}  // namespace mthrl
