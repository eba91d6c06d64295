# Fixtures shared by the tests and the benchmarks; never part of glint itself.
add_library(glint_test_support STATIC bumpy_torus.cpp level_cameras.cpp surface_agreement.cpp)
target_include_directories(glint_test_support PUBLIC "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(glint_test_support PUBLIC glint_render)
