# Building blocks of the guidance plugins (include/mthrl/guidance/): quintic paths, lane options,
# distance bounds, the incremental update and the encoding.
list(APPEND MTHRL_GUIDANCE_SOURCES
     src/guidance/action_check.cpp
     src/guidance/distance_bounds.cpp
     src/guidance/ego_frame.cpp
     src/guidance/encoding.cpp
     src/guidance/guidance_keys.cpp
     src/guidance/incremental_update.cpp
     src/guidance/lane_options.cpp
     src/guidance/path_guidance.cpp
     src/guidance/path_guidance_base.cpp
     src/guidance/quintic.cpp)
