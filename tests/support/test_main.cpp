// main() of every test binary: the runner's zygote first, while the process has one thread
// (tests/support/vitrail_runner.hpp), then GoogleTest.
#include "support/vitrail_runner.hpp"

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  vitrail::test::start_vitrail_runner(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
