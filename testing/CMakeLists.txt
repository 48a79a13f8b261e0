# libmthrl_testing: the test doubles that tests and benchmarks link (a DrivingScene of straight
# lanes placed by hand, a double-integrator control problem). Plugins never link it: it is not
# part of the SDK.
add_library(mthrl_testing STATIC src/straight_road_scene.cpp)
add_library(mthrl::testing ALIAS mthrl_testing)
target_include_directories(mthrl_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mthrl_testing PUBLIC mthrl::core)
