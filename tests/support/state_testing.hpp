#pragma once
// Shared by the tests of everything with save_state/load_state (policies, envs): a damaged state
// never loads, and a failed load leaves the object exactly as it was.
//
//   EXPECT_TRUE(testing::bad_states_change_nothing(*policy, testing::state_of(*other),
//                                                  "td3 state", [&] { return greedy(*policy); }));
//
// The damaged copies of a good state: cut at every byte offset; every byte with a flipped bit
// (the archive's checksum or header catches it); and, re-encoded with a valid checksum, the
// state without each one of its entries and with one entry more. The last two get past every
// stream check, so the object's own fields must be checked before any is assigned.

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "mthrl/nn/archive.hpp"

namespace mthrl::testing {

// Everything an object's save_state() writes.
template <typename T>
std::string saved_state(const T& object) {
  std::ostringstream out;
  object.save_state(out);
  return out.str();
}

namespace detail {

constexpr std::size_t kFrameHeader = 16;  // "MTHRL-ST", u64 byte count (rl/state_io.hpp)

inline std::string framed(const std::string& archive) {
  std::string out = "MTHRL-ST";
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>(archive.size() >> (8 * i)));
  return out + archive;
}

// Copies entry `name` of `in`, of whichever type it is, into `out`.
inline void copy_entry(const nn::ArchiveReader& in, const std::string& name,
                       nn::ArchiveWriter& out) {
  try {
    out.add_int(name, in.read_int(name));
    return;
  } catch (const nn::ArchiveError&) {
  }
  try {
    const auto [rows, cols] = in.matrix_shape<float>(name);
    nn::MatrixR<float> m(rows, cols);
    in.read_matrix<float>(name, m);
    out.add_matrix<float>(name, m);
    return;
  } catch (const nn::ArchiveError&) {
  }
  const auto [rows, cols] = in.matrix_shape<double>(name);
  nn::MatrixR<double> m(rows, cols);
  in.read_matrix<double>(name, m);
  out.add_matrix<double>(name, m);
}

// `good` re-encoded without entry `dropped` (none if empty), plus an int entry `added` (none if
// empty).
inline std::string reencoded(const std::string& good, std::string_view dropped,
                             std::string_view added) {
  const nn::ArchiveReader in = nn::ArchiveReader::parse(good.substr(kFrameHeader), "good state");
  nn::ArchiveWriter out;
  for (const std::string& name : in.names()) {
    if (name != dropped) copy_entry(in, name, out);
  }
  if (!added.empty()) out.add_int(std::string(added), 0);
  return framed(out.bytes());
}

}  // namespace detail

// Loads every damaged copy of `good` into `object` and checks that each throws an
// nn::ArchiveError whose message names `source`, and that afterwards the object's saved state and
// `behaviour()` (what it does, e.g. its greedy actions) are what they were. Finally `good`
// itself must load and become the object's state, so that the damage, not the object, made the
// loads fail.
template <typename T>
::testing::AssertionResult bad_states_change_nothing(
    T& object, const std::string& good, std::string_view source,
    const std::function<std::string()>& behaviour) {
  const std::string before = saved_state(object);
  const std::string acts = behaviour();
  if (good == before) {
    return ::testing::AssertionFailure() << "the good state is the object's own: nothing to see";
  }
  const std::string prefix = "nn archive '" + std::string(source) + "': ";
  int tried = 0;
  const auto refused = [&](const std::string& bytes, const std::string& what) {
    ++tried;
    std::istringstream in(bytes);
    try {
      object.load_state(in);
    } catch (const nn::ArchiveError& e) {
      const std::string message = e.what();
      if (message.rfind(prefix, 0) != 0 || message.size() == prefix.size()) {
        return ::testing::AssertionFailure() << what << ": the error does not say '" << prefix
                                             << "' and what is wrong: " << message;
      }
      if (saved_state(object) != before) {
        return ::testing::AssertionFailure() << what << " (" << message << ") changed the state";
      }
      if (behaviour() != acts) {
        return ::testing::AssertionFailure() << what << " (" << message << ") changed what it does";
      }
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << what << " loaded";
  };

  for (std::size_t cut = 0; cut < good.size(); ++cut) {
    auto result = refused(good.substr(0, cut), "the state cut at byte " + std::to_string(cut));
    if (!result) return result;
  }
  for (std::size_t at = 0; at < good.size(); ++at) {
    std::string flipped = good;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    auto result = refused(flipped, "the state with byte " + std::to_string(at) + " flipped");
    if (!result) return result;
  }
  const nn::ArchiveReader entries =
      nn::ArchiveReader::parse(good.substr(detail::kFrameHeader), "good state");
  for (const std::string& name : entries.names()) {
    auto result = refused(detail::reencoded(good, name, ""), "the state without '" + name + "'");
    if (!result) return result;
  }
  auto result = refused(detail::reencoded(good, "", "zz_unknown"), "the state with an extra entry");
  if (!result) return result;

  std::istringstream in(good);
  object.load_state(in);
  if (saved_state(object) != good) {
    return ::testing::AssertionFailure() << "the good state loaded, but is not the object's state";
  }
  return ::testing::AssertionSuccess() << tried << " damaged states refused";
}

}  // namespace mthrl::testing
