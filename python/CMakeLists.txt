# The Python module mthrl_highway (docs/python.md): the package python/mthrl_highway/ copied into
# <build>/python/mthrl_highway/ next to its compiled core _core*.so, so that
# PYTHONPATH=<build>/python imports it from the build tree. Built with MTHRL_PYTHON=ON only.
#
# The interpreter is Debian's /usr/bin/python3 unless Python_EXECUTABLE says otherwise: the first
# python3 on PATH may be another one, without python3-numpy.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(package_dir ${PROJECT_BINARY_DIR}/python/mthrl_highway)
set(highway ${PROJECT_SOURCE_DIR}/plugins/envs/highway)
# The simulator (highway_sim) and the *_init.csv reader the fixture replays use (as the
# init-CSV fuzz target takes it). NO_EXTRAS: no LTO (it would cover the module's few files only and
# slow the link) and no stripping.
pybind11_add_module(mthrl_highway_core MODULE NO_EXTRAS
  src/module.cpp src/python_config.cpp src/single_env.cpp src/vector_env.cpp
  ${highway}/init_csv.cpp ${highway}/csv_table.cpp)
target_link_libraries(mthrl_highway_core PRIVATE mthrl::core highway_sim)
set_target_properties(mthrl_highway_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                      BUILD_RPATH "$ORIGIN/../../lib" INSTALL_RPATH "$ORIGIN/../../lib")

# The pure-Python part, copied on every build so that edits show up in the build tree.
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mthrl_highway/*.py)
add_custom_target(mthrl_highway_package
  COMMAND ${CMAKE_COMMAND} -E make_directory ${package_dir}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${package_sources} ${package_dir}
  DEPENDS ${package_sources}
  COMMENT "Copying the mthrl_highway package")
add_custom_target(mthrl_highway ALL DEPENDS mthrl_highway_core mthrl_highway_package)

# The tests: unittest from the standard library, NumPy the only package needed.
add_test(NAME python.mthrl_highway
         COMMAND ${Python_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/tests
                 -t ${CMAKE_CURRENT_SOURCE_DIR}/tests -v)
set_tests_properties(python.mthrl_highway PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MTHRL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300)
