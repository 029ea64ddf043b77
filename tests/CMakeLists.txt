# tests/: integration and accuracy-regression tests across components (label "regression").
# Unit tests live beside the code they test (x_test.cc).
file(GLOB regression_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(regression_srcs)
  purkinje_add_test(NAME purkinje_regression_tests SRCS ${regression_srcs}
                    DEPS purkinje_eval purkinje_sim purkinje_core LABELS regression)
endif()
