#include "mthrl/rl/state_io.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

namespace mthrl::rl {
namespace {

TEST(RlStateIo, RoundTripOfCountersRealsRngAndMatrices) {
  Rng rng(42);
  rng();
  StateWriter w;
  w.add_int("steps", -17);
  w.add_uint("big", std::numeric_limits<std::uint64_t>::max());
  w.add_real("eps", 0.1);
  w.add_rng("rng", rng);
  nn::Matrix m(2, 3);
  m << 1, 2, 3, 4, 5, 6.5f;
  w.archive().add_matrix<float>("m", m);
  std::stringstream stream;
  w.write(stream);
  stream << "trailing";  // a reader stops at the end of its frame

  const StateReader r = StateReader::read(stream, "test");
  EXPECT_EQ(r.read_int("steps"), -17);
  EXPECT_EQ(r.read_uint("big"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(r.read_real("eps"), 0.1);
  Rng restored(0);
  r.read_rng("rng", restored);
  EXPECT_EQ(restored(), rng());
  nn::Matrix back(2, 3);
  r.archive().read_matrix<float>("m", back);
  EXPECT_EQ(back, m);
  std::string rest;
  stream >> rest;
  EXPECT_EQ(rest, "trailing");
}

TEST(RlStateIo, BadStreamsThrowArchiveErrors) {
  std::stringstream not_state("hello world, not a state");
  EXPECT_THROW(StateReader::read(not_state, "test"), nn::ArchiveError);
  StateWriter w;
  w.add_int("x", 1);
  std::stringstream full;
  w.write(full);
  std::stringstream cut(full.str().substr(0, full.str().size() - 3));
  EXPECT_THROW(StateReader::read(cut, "test"), nn::ArchiveError);
  std::stringstream ok(full.str());
  const StateReader r = StateReader::read(ok, "test");
  EXPECT_THROW(r.read_int("missing"), nn::ArchiveError);
}

}  // namespace
}  // namespace mthrl::rl
