# Test suites of the core and the host; each tests/<area>/ with a CMakeLists.txt is one area.
mthrl_add_subdirectories()
