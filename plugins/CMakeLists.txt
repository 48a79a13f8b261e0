# Every plugin folder plugins/<kind>/<name>/ with a CMakeLists.txt is built.
file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*/*)
foreach(dir IN LISTS plugin_dirs)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
