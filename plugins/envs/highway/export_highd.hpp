#pragma once
// `mthrl export-highd`: episodes of the highway simulator written as a highD-format recording
// (all three files, every column), so that users and tests without highD access have data for the
// `highd` env. The data is synthetic: label it so.
//
// Each episode runs two independent paper-scenario simulations (seeds derived from --seed and the
// episode), one per carriageway, at 25 Hz for --duration seconds, with every vehicle, the ego
// included, driven by IDM + MOBIL. A section of --section-length metres starting at
// --section-start on the highway road is the recorded area: a vehicle is a track while its centre
// is inside it (a vehicle that leaves and comes back is a new track). The lower carriageway
// (direction 2) is the simulation translated (image x = x - section start, lanes below the
// median); the upper (direction 1) is the other simulation turned by 180 degrees about the
// section. Episodes follow one another in time. Derived columns: mthrl/highd/derive.hpp.

#include <cstdint>
#include <string>
#include <vector>

#include "mthrl/highd/recording.hpp"

namespace highway {

struct HighdExportOptions {
  int recording_id = 1;
  int episodes = 1;
  std::uint64_t seed = 0;
  double duration = 60;  // per episode [s]
  int lanes = 3;         // per direction
  double lane_width = 4;
  double vc_ratio = 0.3;
  double section_start = 300, section_length = 420;  // on the highway road [m]
};

// The image y of the markings: upper carriageway from y = 8.5 m, a 3 m median, then the lower.
struct HighdLayout {
  std::vector<double> upper, lower;
};
HighdLayout highd_layout(const HighdExportOptions& options);

// The recording, complete but not rounded (write_recording rounds to 2 decimals).
mthrl::highd::Recording export_highd(const HighdExportOptions& options);

// The command: parses its arguments, writes DIR/XX_*.csv.
int export_highd_command(const std::vector<std::string>& args);

}  // namespace highway
