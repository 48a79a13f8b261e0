mthrl_add_test(cli_test SOURCES cli_test.cpp doc_examples_test.cpp)
# `mthrl train` / `mthrl eval` over the shipped method configs.
mthrl_add_test(train_eval_test SOURCES train_eval_test.cpp)
# `mthrl train --resume` after kills, a corrupt checkpoint, SIGTERM, a divergence.
mthrl_add_test(resume_test SOURCES resume_test.cpp)
# `mthrl sweep`: local workers, Slurm-array verbs and, when MPI was found, mpirun.
mthrl_add_test(sweep_test SOURCES sweep_test.cpp)
# `mthrl view`: the replay page, in headless Chromium.
mthrl_add_test(view_test SOURCES view_test.cpp)
# `mthrl plot`: Figs. 3-6 through gnuplot.
mthrl_add_test(plot_test SOURCES plot_test.cpp)
# `mthrl tensorboard`: event files, decoded.
mthrl_add_test(tensorboard_test SOURCES tensorboard_test.cpp)
if(MPI_CXX_FOUND)
  target_compile_definitions(sweep_test PRIVATE MTHRL_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
# They run the real host binary, cli_test against the fixture plugins too.
add_dependencies(cli_test mthrl mthrl_fixtures)
add_dependencies(train_eval_test mthrl)
add_dependencies(resume_test mthrl)
add_dependencies(sweep_test mthrl)
add_dependencies(view_test mthrl)
add_dependencies(plot_test mthrl)
add_dependencies(tensorboard_test mthrl)
# The suites over every shipped plugin and config are skipped in builds of a subset of plugins.
foreach(suite cli_test train_eval_test resume_test sweep_test view_test plot_test tensorboard_test)
  if(MTHRL_ONLY_PLUGINS)
    target_compile_definitions(${suite} PRIVATE MTHRL_ALL_PLUGINS=0)
  else()
    target_compile_definitions(${suite} PRIVATE MTHRL_ALL_PLUGINS=1)
  endif()
endforeach()
