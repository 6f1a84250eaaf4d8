// Test main: every random generator the tests use is seeded from here, so runs repeat.

#include <cstdlib>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  std::srand(20221);
  return RUN_ALL_TESTS();
}
