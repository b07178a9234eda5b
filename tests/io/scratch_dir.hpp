// A scratch folder of the running test alone: ctest -j runs tests at the same time.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

inline std::string scratch() {
  const std::string dir =
      testing::TempDir() + "/gr_io_" + testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  return dir;
}
