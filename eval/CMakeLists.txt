# eval/: the thesis' protocols, metrics, sweeps and reports.
purkinje_add_library(NAME purkinje_eval DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS purkinje_core purkinje_sim)
