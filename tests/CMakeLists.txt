add_executable(glint_tests
    smoke_test.cpp
)
target_link_libraries(glint_tests PRIVATE glint_lib GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(glint_tests)
