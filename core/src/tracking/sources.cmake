# Shared guidance math and path-tracking helpers (include/mthrl/tracking/).
list(APPEND MTHRL_TRACKING_SOURCES
     src/tracking/action_check.cpp
     src/tracking/distance_bounds.cpp
     src/tracking/ego_frame.cpp
     src/tracking/encoding.cpp
     src/tracking/guidance_keys.cpp
     src/tracking/incremental_update.cpp
     src/tracking/lane_options.cpp
     src/tracking/path_guidance.cpp
     src/tracking/path_guidance_base.cpp
     src/tracking/quintic.cpp
     src/tracking/scene_controllers.cpp
     src/tracking/stanley.cpp
     src/tracking/straight_road_scene.cpp)
