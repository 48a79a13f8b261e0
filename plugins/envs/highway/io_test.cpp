// The highway-replay command end to end, and the errors of its inputs.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "csv_table.hpp"
#include "init_csv.hpp"
#include "reference_test_support.hpp"
#include "replay.hpp"

namespace highway {
namespace {

namespace fs = std::filesystem;
using testing::reference_file;

fs::path temp_dir() {
  const fs::path dir =
      fs::temp_directory_path() / ("highway_io_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(HighwayReplayCommand, WritesBothFilesLikeTheReference) {
  const fs::path out = temp_dir() / "crash.csv";
  const std::string name = "env_highway_fast_v0_seed0_crash";
  ASSERT_EQ(replay_command({"--init", reference_file(name + "_init.csv"), "--lanes", "3",
                            "--sim-frequency", "5", "--policy-frequency", "1", "--actions", "1,0",
                            "--until-terminated", "--out", out.string()}),
            0);
  const CsvTable sim = CsvTable::read(out.string());
  const CsvTable policy = CsvTable::read((out.parent_path() / "crash.policy.csv").string());
  const CsvTable ref_sim = CsvTable::read(reference_file(name + "_sim.csv"));
  const CsvTable ref_policy = CsvTable::read(reference_file(name + "_policy.csv"));
  EXPECT_EQ(sim.header(), ref_sim.header());
  EXPECT_EQ(policy.header(), ref_policy.header());
  testing::expect_tables_near(ref_sim, sim, ref_sim.header(), 1e-9);
  testing::expect_tables_near(ref_policy, policy, ref_policy.header(), 1e-9);
}

TEST(HighwayReplayCommand, RejectsBadArguments) {
  EXPECT_NE(error_of([] { replay_command({"--lanes", "3"}); }).find("--init"), std::string::npos);
  EXPECT_NE(error_of([] { parse_actions("0.1,0;nan,0"); }).find("item 1"), std::string::npos);
  EXPECT_NE(error_of([] { parse_actions("0.1"); }).find("item 0"), std::string::npos);
}

TEST(HighwayInitCsv, MalformedFieldNamesFileLineAndColumn) {
  const fs::path path = temp_dir() / "bad_init.csv";
  std::ofstream(path) << "vehicle,class,x,y,heading,speed,target_speed,DELTA,timer,lane_id,"
                         "check_collisions\n"
                      << "0,Vehicle,150,8,0,25,,,,2,1\n"
                      << "1,IDMVehicle,171,4,0,21,21,4.3,abc,1,0\n";
  const Road road(3, 4.0, 10000.0, 30.0);
  const std::string e = error_of([&] { read_init_csv(path.string(), road); });
  EXPECT_NE(e.find(path.string() + ":3: column 'timer'"), std::string::npos) << e;

  std::ofstream(path) << "vehicle,class,x,y,heading,speed,target_speed,DELTA,timer,lane_id,"
                         "check_collisions\n"
                      << "0,Vehicle,150,8,0,25,,,,7,1\n";
  EXPECT_NE(error_of([&] { read_init_csv(path.string(), road); }).find(":2: column 'lane_id'"),
            std::string::npos);
  std::ofstream(path) << "vehicle,class,x\n0,Vehicle\n";
  EXPECT_NE(error_of([&] { read_init_csv(path.string(), road); }).find(":2: expected 3 fields"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_init_csv((temp_dir() / "missing.csv").string(), road);
            }).find("missing.csv: No such file or directory"),
            std::string::npos);
}

TEST(HighwayInitCsv, ADirectoryOrAnOversizedFileIsRefusedUnread) {
  const Road road(3, 4.0, 10000.0, 30.0);
  const fs::path dir = temp_dir();
  EXPECT_EQ(error_of([&] { read_init_csv(dir.string(), road); }),
            dir.string() + ": Is a directory");
  const fs::path big = dir / "big_init.csv";
  std::ofstream(big).close();
  fs::resize_file(big, CsvTable::kMaxBytes + 1);  // sparse: no data on disk
  EXPECT_EQ(error_of([&] { read_init_csv(big.string(), road); }),
            fmt::format("{}: {} bytes exceeds the limit of {}", big.string(),
                        CsvTable::kMaxBytes + 1, CsvTable::kMaxBytes));
  fs::remove(big);
}

}  // namespace
}  // namespace highway
