# Each bench/<area>/ folder with a CMakeLists.txt holds the benchmarks of one area.
mthrl_add_subdirectories()
