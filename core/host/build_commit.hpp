#pragma once
// The commit the host was built from (cmake/build_commit.cmake generates its definition):
// "1a2b3c4d5e6f", "1a2b3c4d5e6f-dirty" for a build with local changes, or "unknown".

namespace mthrl::host {

extern const char* const kBuildCommit;

}  // namespace mthrl::host
