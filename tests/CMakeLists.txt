# Support code shared by the tests: paths to the reference files, scene builders, the seeded main.
add_library(ogsgg_test_support STATIC support/test_main.cpp support/test_paths.cpp)
target_link_libraries(ogsgg_test_support PUBLIC ogsgg_defaults GTest::gtest)
target_compile_definitions(ogsgg_test_support PUBLIC OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
