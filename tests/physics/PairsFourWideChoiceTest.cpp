#include "physics/PairsFourWideChoice.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace sph {
namespace {

// SPH_SIMD: unset or avx2 takes the four-wide pairs where the CPU has AVX2, sse2 the two-wide
// ones on any CPU; another value is an InputError that names the variable.
TEST(PairsFourWideChoiceTest, SimdVariableChoosesTheWidth) {
#if defined(SPH_PAIRS_FOUR_WIDE)
  EXPECT_TRUE(pairsFourWideFor(nullptr, true));
  EXPECT_TRUE(pairsFourWideFor("avx2", true));
#endif
  EXPECT_FALSE(pairsFourWideFor("", false));
  EXPECT_FALSE(pairsFourWideFor("avx2", false));
  EXPECT_FALSE(pairsFourWideFor("sse2", true));
  try {
    pairsFourWideFor("avx512", true);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("SPH_SIMD: 'avx512'"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace sph
