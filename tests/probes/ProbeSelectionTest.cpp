// A probe's selection (RunFunction::selection) holds every particle its sample reads: sampled
// over the particles it selects, in their order, or over those of several probes' selections
// together, as a parallel run's rank 0 samples them (share/docs/parallel.md), it gives the
// very bits it gives over the whole case.
#include "probes/EnergyBudget.hpp"
#include "probes/Interpenetration.hpp"
#include "probes/PointProbe.hpp"
#include "probes/ProbeFixture.hpp"
#include "probes/SlideProfile.hpp"
#include "probes/SurfaceFront.hpp"
#include "probes/WaveGauge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

namespace sph {
namespace {

constexpr double dp = 0.02;

// A soil block beside a water body on a wall bed, jittered (so that no sum is exact by the
// lattice's symmetry) and shuffled (so that the array's order is not the cells').
ParticleSet<2> scene() {
  ParticleSet<2> p;
  p.materialNames = {"water", "sand", "wall:bed"};
  test::addBlock<2>(p, 1, Role::Soil, {0, 0}, {1, 0}, {0, 1}, 20, 10, dp, 2000);
  test::addBlock<2>(p, 0, Role::Water, {0.4, 0}, {1, 0}, {0, 1}, 80, 25, dp, 1000);
  test::addBlock<2>(p, 2, Role::Wall, {-3 * dp, -3 * dp}, {1, 0}, {0, 1}, 126, 3, dp, 1000);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.1 * dp, 0.1 * dp);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] += Vec<2>(jitter(random), jitter(random));
    p.velocity[i] = Vec<2>(jitter(random), jitter(random)) / dp;
    p.density[i] *= 1.0 + jitter(random) / dp * 0.01;
    p.pressure[i] = 9.81 * p.density[i] * (0.5 - p.position[i][1]);
    if (p.role[i] == Role::Soil) p.stress[i][3] = p.pressure[i] * jitter(random) / dp;
  }
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), random);
  return test::pick(p, order);
}

// The particles of `p` that `s` holds, in their order.
template <int Dim>
ParticleSet<Dim> selected(const ParticleSet<Dim>& p, const ParticleSelection<Dim>& s) {
  std::vector<std::size_t> items;
  for (std::size_t i = 0; i < p.owned; ++i)
    if (s.contains(p.position[i], p.material[i])) items.push_back(i);
  return test::pick(p, items);
}

const RunMaterials materials{{"water", "sand", "wall:bed"}, {Role::Water, Role::Soil, Role::Wall}};

RunView<2> view(const ParticleSet<2>& p) {
  RunView<2> v = test::viewOf(p, dp, 0.5);
  v.materials = &materials;
  return v;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::string text(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The probe of `dict` sampled over the whole scene, over its own selection and over its
// selection with `other`'s: the same rows in each file. Returns the particles it selects.
std::size_t sameFilesOverItsSelection(const std::string& dict, const ParticleSelection<2>& other,
                                      const std::vector<std::string>& files) {
  const ParticleSet<2> all = scene();
  const auto dir = test::freshFolder("probeSelection");
  std::vector<std::filesystem::path> roots;
  std::size_t count = 0;
  for (int k = 0; k < 3; ++k) {
    roots.push_back(dir / std::to_string(k));
    auto probe = createProbe<2>("f", Dictionary::fromString(dict), test::contextIn(roots.back()));
    ParticleSelection<2> s = probe->selection(materials, view(all).h);
    if (k == 2) s.add(other);
    const ParticleSet<2> p = k == 0 ? all : selected(all, s);
    if (k == 1) count = p.size();
    probe->sample(view(p));
    probe->end();
  }
  for (const std::string& f : files) {
    const std::string whole = text(roots[0] / "postProcessing/f/0" / f);
    EXPECT_FALSE(whole.empty()) << f;
    EXPECT_EQ(text(roots[1] / "postProcessing/f/0" / f), whole) << f << " over its selection";
    EXPECT_EQ(text(roots[2] / "postProcessing/f/0" / f), whole) << f << " with another's";
  }
  std::filesystem::remove_all(dir);
  return count;
}

template <int Dim>
bool holdsNoWall(const ParticleSet<Dim>& q) {
  return std::none_of(q.role.begin(), q.role.end(), [](Role r) { return r == Role::Wall; });
}

ParticleSelection<2> aBox() { // some particles of every material
  ParticleSelection<2> s;
  s.add({0.3, -1}, {0.5, 1}, {});
  return s;
}

TEST(ProbeSelection, WaveGaugesReadTheirStripsOnly) {
  const ParticleSet<2> all = scene();
  const Dictionary d = Dictionary::fromString(
      "type waveGauge; phase water; locations (0.5 0.9 1.61 3); stillWaterLevel 0.3;");
  WaveGauge<2> g("waves", d, test::contextIn(test::freshFolder("probeSelectionGauges")));
  const ParticleSelection<2> s = g.selection(materials, view(all).h);
  const ParticleSet<2> strips = selected(all, s);
  // Four strips 2 * 2h = 0.096 m wide, of 2 m of water and soil; no wall.
  EXPECT_LT(strips.size(), all.size() / 6);
  EXPECT_TRUE(holdsNoWall(strips));
  const auto eta = g.surfaceElevations(view(all));
  EXPECT_NEAR(eta[1], 0.5, dp / 5);
  EXPECT_TRUE(std::isnan(eta[3])) << "a dry gauge";
  EXPECT_TRUE(sameBits(g.surfaceElevations(view(strips)), eta));
  ParticleSelection<2> more = s;
  more.add(aBox());
  EXPECT_TRUE(sameBits(g.surfaceElevations(view(selected(all, more))), eta));
  EXPECT_GT(sameFilesOverItsSelection(
                "type waveGauge; phase water; locations (0.5 0.9 1.61 3); interval 0;", aBox(),
                {"eta.dat"}),
            0u);
}

TEST(ProbeSelection, WaveGaugesAndPointsIn3DReadTheirStripsAndSupports) {
  // A jittered block of water, 0.4 m deep, on a wall bed; gauges and points read boxes in x
  // and y (unbounded in z for the gauges).
  ParticleSet<3> p;
  p.materialNames = {"water", "wall:bed"};
  const double d = 0.05;
  test::addBlock<3>(p, 0, Role::Water, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 16, 12, d, 1000, 8);
  test::addBlock<3>(p, 1, Role::Wall, {0, 0, -2 * d}, {1, 0, 0}, {0, 1, 0}, 16, 12, d, 1000, 2);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-0.1 * d, 0.1 * d);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] += Vec<3>(jitter(random), jitter(random), jitter(random));
    p.pressure[i] = 9810 * (0.4 - p.position[i][2]);
  }
  RunMaterials m{{"water", "wall:bed"}, {Role::Water, Role::Wall}};
  const auto viewOf = [&](const ParticleSet<3>& q) {
    RunView<3> v = test::viewOf(q, d);
    v.materials = &m;
    return v;
  };
  const auto dir = test::freshFolder("probeSelection3D");
  WaveGauge<3> g("waves",
                 Dictionary::fromString("type waveGauge; phase water; locations ((0.3 0.2) "
                                        "(0.52 0.31));"),
                 test::contextIn(dir));
  const ParticleSet<3> strips = selected(p, g.selection(m, viewOf(p).h));
  // Two columns 2 * 2h = 4.8 dp square, 8 deep, of a 16 x 12 x 8 block: about 2 x 23 x 8.
  EXPECT_LT(strips.size(), 400u);
  EXPECT_TRUE(holdsNoWall(strips));
  const auto eta = g.surfaceElevations(viewOf(p));
  EXPECT_NEAR(eta[0], 0.4, d / 5);
  EXPECT_TRUE(sameBits(g.surfaceElevations(viewOf(strips)), eta));
  PointProbe<3> points("points",
                       Dictionary::fromString("type points; fields (p); points ((0.3 0.2 0.1) "
                                              "(0.61 0.33 0.38));"),
                       test::contextIn(dir));
  const ParticleSet<3> near = selected(p, points.selection(m, viewOf(p).h));
  EXPECT_LT(near.size(), 500u);
  EXPECT_TRUE(sameBits(points.interpolate(viewOf(near))[0], points.interpolate(viewOf(p))[0]));
}

TEST(ProbeSelection, PointsReadTheSupportAroundEachPoint) {
  const ParticleSet<2> all = scene();
  const Dictionary d = Dictionary::fromString(
      "type points; fields (p U rho stress); points ((0.41 0.1) (1.2 0.3) (0.2 0.1));");
  PointProbe<2> probe("points", d, test::contextIn(test::freshFolder("probeSelectionPoints")));
  const ParticleSelection<2> s = probe.selection(materials, view(all).h);
  const ParticleSet<2> near = selected(all, s);
  // A support of 2h = 2.4 dp holds about pi 2.4^2 = 18 particles; the boxes 23.
  EXPECT_GT(near.size(), 40u);
  EXPECT_LT(near.size(), 100u);
  const auto values = probe.interpolate(view(all));
  const auto again = probe.interpolate(view(near));
  ASSERT_EQ(again.size(), values.size());
  for (std::size_t f = 0; f < values.size(); ++f)
    EXPECT_TRUE(sameBits(again[f], values[f])) << "field " << f;
  // The phase alone: the soil point reads no water, the water points no soil.
  PointProbe<2> sand("sand",
                     Dictionary::fromString("type points; fields (p); points ((0.2 0.1)); "
                                            "phase sand;"),
                     test::contextIn(test::freshFolder("probeSelectionSand")));
  const ParticleSet<2> soil = selected(all, sand.selection(materials, view(all).h));
  EXPECT_TRUE(
      std::all_of(soil.role.begin(), soil.role.end(), [](Role r) { return r == Role::Soil; }));
  EXPECT_TRUE(sameBits(sand.interpolate(view(soil))[0], sand.interpolate(view(all))[0]));
}

TEST(ProbeSelection, SlideMeasuresReadTheSlide) {
  const ParticleSet<2> all = scene();
  const std::string dict = "type slideProfile; phase sand; slope { origin (0 0); direction (1 0); }"
                           " positions (0.1 0.3 0.5); impact yes; interval 0;";
  SlideProfile<2> slide("slide", Dictionary::fromString(dict),
                        test::contextIn(test::freshFolder("probeSelectionSlide")));
  const ParticleSet<2> soil = selected(all, slide.selection(materials, view(all).h));
  EXPECT_EQ(soil.size(), 200u); // the 20 x 10 block, nothing else
  const auto xi = slide.thickness(view(all));
  EXPECT_NEAR(xi[0], 10 * dp, dp / 4);
  EXPECT_TRUE(sameBits(slide.thickness(view(soil)), xi));
  EXPECT_EQ(sameFilesOverItsSelection(dict, aBox(), {"thickness.dat", "front.dat", "centroid.dat"}),
            200u);
}

TEST(ProbeSelection, FrontsEnergyAndMixingReadTheirPhasesEverywhere) {
  EXPECT_EQ(sameFilesOverItsSelection(
                "type surfaceFront; phase water; direction (1 0); through (0 0.1); interval 0;",
                aBox(), {"front.dat"}),
            2000u);
  EXPECT_EQ(sameFilesOverItsSelection("type surfaceFront; phase water; direction (1 0);", aBox(),
                                      {"front.dat"}),
            2000u);
  EXPECT_EQ(sameFilesOverItsSelection("type energy;", aBox(), {"energy.dat"}), 2200u); // no wall
  EXPECT_EQ(sameFilesOverItsSelection("type interpenetration; phases (water sand);", aBox(),
                                      {"fraction.dat"}),
            2200u);
}

// A distributed function (RunFunction::distributed) sampled over parts of the scene that stand
// for ranks (2, 3 and 5 parts, cut across x and dealt at random), its parts reduced, writes the
// whole case's files byte for byte, from the first part alone. Returns the folder of the
// whole case's files (its subfolder whole), for the caller to remove.
std::filesystem::path sameFilesFromParts(const std::string& dict,
                                         const std::vector<std::string>& files,
                                         const ParticleSet<2>& all = scene()) {
  const auto dir = test::freshFolder("probeParts");
  {
    auto probe = createProbe<2>("f", Dictionary::fromString(dict), test::contextIn(dir / "whole"));
    if (!probe->distributed()) {
      ADD_FAILURE() << "not distributed: " << dict;
      return dir;
    }
    probe->sample(view(all));
    probe->end();
  }
  for (const std::string& f : files)
    EXPECT_FALSE(text(dir / "whole/postProcessing/f/0" / f).empty()) << f;
  double lo = 1e9, hi = -1e9;
  for (const Vec<2>& x : all.position) {
    lo = std::min(lo, x[0]);
    hi = std::max(hi, x[0]);
  }
  std::mt19937 random(11);
  for (const int parts : {2, 3, 5})
    for (const bool dealt : {false, true}) {
      std::vector<int> partOf(all.size());
      for (std::size_t i = 0; i < all.size(); ++i)
        partOf[i] = dealt
                        ? static_cast<int>(random() % parts)
                        : std::min(parts - 1,
                                   static_cast<int>((all.position[i][0] - lo) / (hi - lo) * parts));
      const std::string name = std::to_string(parts) + (dealt ? "dealt" : "cut");
      test::runInParts<2>(
          all, partOf, parts, [&](int k, const ParticleSet<2>& mine, RunReduction<2>& reduction) {
            auto probe = createProbe<2>("f", Dictionary::fromString(dict),
                                        test::contextIn(dir / (name + "." + std::to_string(k))));
            RunView<2> v = view(mine);
            v.reducer = &reduction;
            probe->sample(v);
            if (reduction.writes()) probe->end();
          });
      for (const std::string& f : files)
        EXPECT_EQ(text(dir / (name + ".0") / "postProcessing/f/0" / f),
                  text(dir / "whole/postProcessing/f/0" / f))
            << f << " from " << name << " parts";
      for (int k = 1; k < parts; ++k)
        EXPECT_FALSE(std::filesystem::exists(dir / (name + "." + std::to_string(k))))
            << "part " << k << " wrote";
    }
  return dir;
}

TEST(ProbeSelection, DistributedFunctionsWriteTheWholeCasesBitsFromParts) {
  std::filesystem::remove_all(sameFilesFromParts("type energy;", {"energy.dat"}));
  std::filesystem::remove_all(
      sameFilesFromParts("type surfaceFront; phase water; direction (1 0);", {"front.dat"}));
  std::filesystem::remove_all(sameFilesFromParts(
      "type surfaceFront; phase water; direction (1 0); through (0 0.1);", {"front.dat"}));
  std::filesystem::remove_all(
      sameFilesFromParts("type slideProfile; phase sand; slope { origin (0 0); direction (1 0); }"
                         " positions (0.1 0.3 0.5); impact yes;",
                         {"thickness.dat", "front.dat", "centroid.dat", "impact.dat"}));
  // Along the lattice's rows: ties along the slope at the body's ends, by id across the parts.
  std::filesystem::remove_all(sameFilesFromParts(
      "type slideProfile; phase sand; slope { origin (0 0.1); direction (0 -1); }"
      " frontMassFraction 0.05;",
      {"front.dat", "centroid.dat"}));
}

// The mixing count over parts: every other water particle of the columns beside the soil
// (x < 0.5 m, under its top) moved 0.15 m into the soil, where it is inside the soil and the
// soil around it has about half its support filled with water. Each part counts its own
// particles over them and the other parts' near them, and the counts add to the whole's.
TEST(ProbeSelection, TheMixingCountFromPartsIsTheWholeCases) {
  ParticleSet<2> mixed = scene();
  for (std::size_t i = 0; i < mixed.size(); ++i)
    if (mixed.role[i] == Role::Water && mixed.position[i][0] < 0.5 && mixed.position[i][1] < 0.2 &&
        mixed.id[i] % 2 == 0)
      mixed.position[i][0] -= 0.15;
  const auto dir =
      sameFilesFromParts("type interpenetration; phases (water sand);", {"fraction.dat"}, mixed);
  const auto rows = readProbeFile(dir / "whole/postProcessing/f/0/fraction.dat");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_GT(rows[0][3], 20.0) << "water in the soil";
  EXPECT_GT(rows[0][4], 0.0) << "soil in the water";
}

} // namespace
} // namespace sph
