# Every plugin folder plugins/<kind>/<name>/ with a CMakeLists.txt is built, unless
# MTHRL_ONLY_PLUGINS names a subset ("envs/highway;guidance/hybrid_quintic"): handy for a fast
# edit-build loop on one plugin.
set(MTHRL_ONLY_PLUGINS "" CACHE STRING "Build only these plugin folders (<kind>/<name>); empty: all")

file(GLOB plugin_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*)
foreach(dir IN LISTS plugin_dirs)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    continue()
  endif()
  if(MTHRL_ONLY_PLUGINS AND NOT dir IN_LIST MTHRL_ONLY_PLUGINS)
    continue()
  endif()
  add_subdirectory(${dir})
endforeach()
