#include "mthrl/runner/scene_snapshot.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "mthrl/testing/straight_road_scene.hpp"

namespace mthrl::runner {
namespace {

testing::StraightRoadScene scene_with_ego() {
  testing::StraightRoadScene scene(3, 4.0, 25.0);
  scene.ego_state() = {.id = 0, .x = 120, .y = 5.1, .heading = 0.05, .speed = 21, .lane = 1};
  scene.add_vehicle({.id = 1, .x = 150, .y = 4, .speed = 18, .lane = 1});
  scene.set_time(12.3);
  return scene;
}

TEST(SceneSnapshot, KeepsTheEgoAndTheRoadGeometry) {
  const testing::StraightRoadScene scene = scene_with_ego();
  const SceneSnapshot snapshot(scene);
  EXPECT_EQ(snapshot.lane_count(), 3);
  EXPECT_DOUBLE_EQ(snapshot.lane_width(2), 4.0);
  EXPECT_DOUBLE_EQ(snapshot.speed_limit(0), 25.0);
  EXPECT_DOUBLE_EQ(snapshot.time(), 12.3);
  EXPECT_DOUBLE_EQ(snapshot.ego().x, 120);
  EXPECT_DOUBLE_EQ(snapshot.ego_centre_offset(), scene.ego_centre_offset());
  for (int lane = 0; lane < 3; ++lane) {
    for (const auto& [x, y] : {std::pair{120.0, 5.1}, {180.0, -2.0}, {60.0, 11.0}}) {
      const Frenet a = scene.to_frenet(lane, x, y), b = snapshot.to_frenet(lane, x, y);
      EXPECT_NEAR(a.s, b.s, 1e-9);
      EXPECT_NEAR(a.r, b.r, 1e-9);
      double bx = 0, by = 0;
      snapshot.from_frenet(lane, b, &bx, &by);
      EXPECT_NEAR(bx, x, 1e-9);
      EXPECT_NEAR(by, y, 1e-9);
    }
  }
}

TEST(SceneSnapshot, HoldsNoOtherVehicle) {
  const SceneSnapshot snapshot(scene_with_ego());
  EXPECT_EQ(snapshot.vehicles().size(), 1u);
  EXPECT_FALSE(snapshot.neighbour(1, Side::kFront).has_value());
  EXPECT_DOUBLE_EQ(snapshot.ttc_to_leader(1, 10), 10);
  EXPECT_FALSE(snapshot.violation().any());
  EXPECT_NEAR(snapshot.predict(0, 1.0).x, 120 + 21 * std::cos(0.05), 1e-9);
  EXPECT_THROW(snapshot.lane_width(3), std::out_of_range);
}

TEST(SceneSnapshot, StoredValuesRestoreTheSameSnapshot) {
  const SceneSnapshot original(scene_with_ego());
  std::array<double, SceneSnapshot::kValues> values{};
  original.store(values);
  SceneSnapshot copy;
  copy.restore(values);
  std::array<double, SceneSnapshot::kValues> again{};
  copy.store(again);
  EXPECT_EQ(values, again);
  EXPECT_EQ(copy.lane_count(), 3);
  EXPECT_EQ(copy.ego().lane, 1);
  EXPECT_EQ(copy.to_frenet(2, 130, 3).s, original.to_frenet(2, 130, 3).s);
}

TEST(SceneSnapshot, RefusesValuesNoSnapshotHasAndStaysAsItWas) {
  const SceneSnapshot original(scene_with_ego());
  std::array<double, SceneSnapshot::kValues> values{};
  original.store(values);
  SceneSnapshot target(original);
  for (const auto& [index, bad] : {std::pair{12, 17.0}, {12, 1.5}, {7, 40.0}, {8, 0.5}}) {
    std::array<double, SceneSnapshot::kValues> broken = values;
    broken[static_cast<std::size_t>(index)] = bad;
    EXPECT_THROW(target.restore(broken), std::invalid_argument) << index;
    EXPECT_EQ(target.lane_count(), 3);
  }
}

}  // namespace
}  // namespace mthrl::runner
