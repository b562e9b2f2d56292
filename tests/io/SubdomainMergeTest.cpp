#include "io/SubdomainMerge.hpp"

#include "core/AppendParticles.hpp"
#include "neighbours/Reorder.hpp"
#include "support/InputErrorOf.hpp"
#include "support/RandomParticles.hpp"
#include "support/TankCase.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <numeric>


namespace sph {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

std::string bytesOf(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class SubdomainMergeTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir = test::freshFolder(std::string("SubdomainMerge-") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }

  /// p dealt round-robin into `parts` processor files (one of them empty when parts > size).
  std::vector<fs::path> writeParts(const ParticleSet<2>& p, int parts, double time, long step) {
    std::vector<fs::path> files;
    for (int k = 0; k < parts; ++k) {
      std::vector<std::size_t> members;
      for (std::size_t i = static_cast<std::size_t>(k); i < p.owned;
           i += static_cast<std::size_t>(parts))
        members.push_back(i);
      ParticleSet<2> part;
      part.materialNames = p.materialNames;
      appendParticles(part, p, members);
      files.push_back(dir / ("processor" + std::to_string(k)) / "0.5" / "particles");
      writeParticles(files.back(), part, time, step);
    }
    return files;
  }

  fs::path dir;
};

TEST_F(SubdomainMergeTest, SameBytesAsTheSerialFileSortedById) {
  const ParticleSet<2> p = test::randomParticles<2>(500, 7, 11, {"water", "soil"});
  const std::vector<fs::path> files = writeParts(p, 3, 0.5, 1234);
  const MergedParticles<2> m = mergeSubdomains<2>(files);
  EXPECT_EQ(m.time, 0.5);
  EXPECT_EQ(m.step, 1234);
  ASSERT_EQ(m.particles.size(), 500u);
  for (std::size_t i = 1; i < m.particles.size(); ++i)
    EXPECT_LT(m.particles.id[i - 1], m.particles.id[i]);

  ParticleSet<2> sorted;
  std::vector<std::size_t> all(p.owned);
  std::iota(all.begin(), all.end(), std::size_t{0});
  appendParticles(sorted, p, all);
  std::vector<std::uint32_t> order(sorted.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return sorted.id[a] < sorted.id[b]; });
  Reorder<2>().apply(sorted, order);
  writeParticles(dir / "serial", sorted, 0.5, 1234);
  writeParticles(dir / "merged", m.particles, m.time, m.step);
  EXPECT_EQ(bytesOf(dir / "merged"), bytesOf(dir / "serial"));
}

TEST_F(SubdomainMergeTest, EmptyProcessorFilesMergeToo) {
  const ParticleSet<2> p = test::randomParticles<2>(3, 0, 5, {"water"});
  const MergedParticles<2> m = mergeSubdomains<2>(writeParts(p, 5, 0.5, 1));
  EXPECT_EQ(m.particles.size(), 3u);
}

TEST_F(SubdomainMergeTest, DisagreeingFilesAreNamed) {
  const ParticleSet<2> p = test::randomParticles<2>(20, 0, 3, {"water", "soil"});
  std::vector<fs::path> files = writeParts(p, 2, 0.5, 10);
  ParticleSet<2> first = readParticles<2>(files[0]);

  writeParticles(dir / "late", first, 0.6, 10);
  EXPECT_THAT(test::inputErrorOf([&] {
                mergeSubdomains<2>({files[1], dir / "late"});
              }),
              AllOf(HasSubstr("late"), HasSubstr("time")));
  writeParticles(dir / "step", first, 0.5, 11);
  EXPECT_THAT(test::inputErrorOf([&] {
                mergeSubdomains<2>({files[1], dir / "step"});
              }),
              HasSubstr("step"));
  ParticleSet<2> renamed = first;
  renamed.materialNames = {"water", "sand"};
  writeParticles(dir / "renamed", renamed, 0.5, 10);
  EXPECT_THAT(test::inputErrorOf([&] {
                mergeSubdomains<2>({files[1], dir / "renamed"});
              }),
              HasSubstr("material"));
  EXPECT_THAT(test::inputErrorOf([&] {
                mergeSubdomains<2>({files[0], files[1], files[0]});
              }),
              AllOf(HasSubstr("particle id "),
                    HasSubstr("is in both " + files[0].string() + " and " + files[0].string())));
  EXPECT_THAT(test::inputErrorOf([&] { mergeSubdomains<3>(files); }), HasSubstr("2D"));
}

} // namespace
} // namespace sph
