# sim/: synthetic IR eyes, subjects, console, endoscope and dVRK with exact ground truth.
purkinje_add_library(NAME purkinje_sim DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS purkinje_core)
