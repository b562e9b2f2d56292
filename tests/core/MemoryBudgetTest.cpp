#include "core/MemoryBudget.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

using namespace sph;

TEST(MemoryBudget, AvailableIsPositiveAndAtMostTheMachine) {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double totalKb = 0;
  in >> key >> totalKb;
  ASSERT_EQ(key, "MemTotal:");
  const double available = availableMemoryBytes();
  EXPECT_GT(available, 0);
  EXPECT_LE(available, totalKb * 1024);
}

TEST(MemoryBudget, BytesReadInDecimalUnits) {
  EXPECT_EQ(bytesText(512), "512 B");
  EXPECT_EQ(bytesText(1.5e9), "1.5 GB");
  EXPECT_EQ(bytesText(8e16), "8e+04 TB");
}

TEST(MemoryBudget, RefusesOnlyWhatExceedsTheAvailable) {
  EXPECT_EQ(memoryRefusal("x", 1e9, 2e9, "smaller"), "");
  EXPECT_EQ(memoryRefusal("the run", 3e9, 2e9, "make dp larger"),
            "the run needs about 3 GB; this machine has 2 GB available: make dp larger (or "
            "-force to try anyway)");
}
