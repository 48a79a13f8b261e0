// export-highd keeps the format's relations, and highway -> export-highd -> highd replay puts
// every replayed vehicle where the highway simulator had it, within 0.01 m (the format's 2
// decimals), at control periods on and between frames, for egos of both driving directions; the
// ego starts at its track's logged state.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "export_highd.hpp"
#include "highd_environment.hpp"
#include "mthrl/highd/geometry.hpp"
#include "mthrl/highd/io.hpp"
#include "support/test_paths.hpp"

namespace {

using mthrl::highd::Recording;
using mthrl::highd::TrackMeta;
using mthrl::highd::TrackRow;

// The simulator's centre of track `id` at frame position p, linearly between frames.
void truth_centre(const Recording& r, int id, double p, double* x, double* y) {
  const std::size_t k = static_cast<std::size_t>(id - 1);
  const auto rows = r.rows_of(k);
  const double offset = p - r.tracks[k].initial_frame;
  const std::size_t i = std::min(static_cast<std::size_t>(offset), rows.size() - 1);
  const std::size_t j = std::min(i + 1, rows.size() - 1);
  const double u = offset - static_cast<double>(i);
  auto centre_x = [](const TrackRow& row) { return row.x + row.width / 2; };
  auto centre_y = [](const TrackRow& row) { return row.y + row.height / 2; };
  *x = centre_x(rows[i]) + (centre_x(rows[j]) - centre_x(rows[i])) * u;
  *y = centre_y(rows[i]) + (centre_y(rows[j]) - centre_y(rows[i])) * u;
}

// Egos of direction `direction` that traverse the section, at most `n`.
std::vector<int> egos(const Recording& r, int direction, std::size_t n) {
  std::vector<int> ids;
  for (const TrackMeta& t : r.tracks) {
    if (t.driving_direction == direction && t.traveled_distance > 380 && ids.size() < n) {
      ids.push_back(t.id);
    }
  }
  return ids;
}

// export-highd's recordings keep every consistency relation of the format, in both directions.
TEST(HighdExport, EveryRelationOfTheFormatHolds) {
  highway::HighdExportOptions options;
  options.episodes = 2;
  options.duration = 20;
  options.lanes = 2;
  const Recording r = highway::export_highd(options);
  ASSERT_GT(r.tracks.size(), 10u);
  std::size_t rows = 0;
  double time = 0, distance = 0;
  int cars = 0, directions[3] = {0, 0, 0};
  for (std::size_t k = 0; k < r.tracks.size(); ++k) {
    const TrackMeta& t = r.tracks[k];
    EXPECT_EQ(t.id, static_cast<int>(k) + 1);
    EXPECT_EQ(t.num_frames, t.final_frame - t.initial_frame + 1);
    EXPECT_LE(t.final_frame, std::lround(r.meta.duration * 25));
    for (const TrackRow& row : r.rows_of(k)) {
      EXPECT_EQ(row.id, t.id);
      EXPECT_GE(mthrl::highd::lane_index(r.meta, t.driving_direction, row.lane_id), 0);
      EXPECT_EQ(row.x_velocity > 0, t.driving_direction == 2);
      if (row.preceding_id > 0) {  // the preceding vehicle has this one as its follower
        const std::size_t p = static_cast<std::size_t>(row.preceding_id - 1);
        EXPECT_EQ(r.rows_of(p)[static_cast<std::size_t>(row.frame - r.tracks[p].initial_frame)]
                      .following_id,
                  t.id);
      }
    }
    rows += static_cast<std::size_t>(t.num_frames);
    time += (t.num_frames - 1) / 25.0;
    distance += t.traveled_distance;
    cars += t.vehicle_class == mthrl::highd::VehicleClass::kCar;
    ++directions[t.driving_direction];
  }
  EXPECT_EQ(r.rows.size(), rows);
  EXPECT_EQ(r.meta.num_vehicles, static_cast<int>(r.tracks.size()));
  EXPECT_EQ(r.meta.num_cars, cars);
  EXPECT_DOUBLE_EQ(r.meta.total_driven_time, time);
  EXPECT_DOUBLE_EQ(r.meta.total_driven_distance, distance);
  EXPECT_GT(directions[1], 0);
  EXPECT_GT(directions[2], 0);
  // Written and read back, it passes every check of the reader.
  const std::filesystem::path dir = mthrl::testing::scratch_dir();
  mthrl::highd::write_recording(r, dir);
  EXPECT_EQ(mthrl::highd::read_recording(mthrl::highd::recording_files(dir, 1)).rows.size(), rows);
}

TEST(HighdRoundTrip, ReplayReproducesTheSimulatorWithinOneCentimetre) {
  highway::HighdExportOptions options;
  options.duration = 40;
  const Recording truth = highway::export_highd(options);
  const std::filesystem::path dir = mthrl::testing::scratch_dir();
  mthrl::highd::write_recording(truth, dir);
  double worst = 0;
  std::size_t compared = 0;
  for (int frequency : {25, 10}) {  // control periods on frames, and between them
    for (int direction : {1, 2}) {
      const std::vector<int> ids = egos(truth, direction, 3);
      ASSERT_FALSE(ids.empty());
      for (int ego : ids) {
        highd::HighdConfig config;
        config.path = dir.string();
        config.recording = 1;
        config.ego = ego;
        config.simulation_frequency = config.policy_frequency = frequency;
        highd::HighdEnvironment env(config);
        env.reset(0);
        const TrackMeta& meta = truth.tracks[static_cast<std::size_t>(ego - 1)];
        const mthrl::highd::DirectionFrame& frame = env.traffic().frame();
        ASSERT_EQ(frame.direction(), direction);
        // The ego starts at its logged state.
        double ex = 0, ey = 0;
        frame.to_image(env.scene().ego().x, env.scene().ego().y, &ex, &ey);
        double tx = 0, ty = 0;
        truth_centre(truth, ego, meta.initial_frame, &tx, &ty);
        EXPECT_NEAR(ex, tx, 0.01);
        EXPECT_NEAR(ey, ty, 0.01);
        EXPECT_NEAR(env.scene().ego().speed,
                    std::abs(truth.rows_of(static_cast<std::size_t>(ego - 1))[0].x_velocity), 0.01);
        const std::vector<double> hold = {0.0, 0.0};
        for (bool done = false; !done;) {
          const double p = meta.initial_frame + env.scene().time() * 25;
          std::size_t present = 0;  // logged vehicles of this direction at p
          for (const TrackMeta& t : truth.tracks) {
            present += t.id != ego && t.driving_direction == direction && t.initial_frame <= p &&
                       p <= t.final_frame;
          }
          const auto vehicles = env.scene().vehicles();
          EXPECT_EQ(vehicles.size() - 1, present) << "t = " << env.scene().time();
          for (std::size_t i = 1; i < vehicles.size(); ++i) {
            double x = 0, y = 0;
            frame.to_image(vehicles[i].x, vehicles[i].y, &x, &y);
            truth_centre(truth, vehicles[i].id, p, &tx, &ty);
            worst = std::max({worst, std::abs(x - tx), std::abs(y - ty)});
            ++compared;
          }
          done = env.step(hold).done();
        }
      }
    }
  }
  EXPECT_GT(compared, 1000u);
  EXPECT_LE(worst, 0.01);
  RecordProperty("max_position_error_m", std::to_string(worst));
  std::printf("round trip: %zu positions, max error %.4f m\n", compared, worst);
}

}  // namespace
