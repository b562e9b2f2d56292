// checkParticles: a test-only program for the whole-chain reliability tests
// (tests/cases/crashSafety.sh, restart*.sh; share/docs/reliability.md).
//
//   checkParticles CASE                    every time folder's particles must read back
//   checkParticles -compare A B [-tol X]   two particle files (or time folders) hold the same
//                                          state: |a - b| <= X max(1, |a|, |b|) per value
//   checkParticles -info FILE              prints "time T step N count C" of a particle file
//   checkParticles -mass FILE              prints "MATERIAL count N mass M" for each material
//                                          (kg; per metre of depth in 2D): what a case test
//                                          compares between the generated and the last state
//
// CASE mode reads every folder whose name is a time, with the library's own reader (sizes,
// checksums, roles, materials), checks the header's time against the folder name, and checks
// that CaseDirectory::times() lists exactly the folders that hold a complete `particles`
// (a folder with only a `particles.tmp.<pid>` left by a crash is not a time). It prints one
// line per bad folder and a summary ending "latest NAME step N", and exits 1 when any folder
// is bad. Exit status 2: wrong usage.
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;

namespace {

/// The shortest text that reads back to the same double ("0.1", not 0.10000000000000001).
std::string exact(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

int usage() {
  std::fprintf(stderr, "usage: checkParticles CASE\n"
                       "       checkParticles -compare A B [-tol X]\n"
                       "       checkParticles -info FILE\n"
                       "       checkParticles -mass FILE\n");
  return 2;
}

/// Reads a particle file of either dimension; only validation matters here.
ParticleFileInfo readAny(const fs::path& file) {
  ParticleFileInfo info;
  if (readParticleHeader(file).dimension == 2)
    (void)readParticles<2>(file, &info);
  else
    (void)readParticles<3>(file, &info);
  return info;
}

int checkCase(const fs::path& root) {
  const CaseDirectory c(root);
  std::set<std::string> complete; // folders with a particles file that reads back
  std::size_t bad = 0, badFiles = 0, incomplete = 0, strays = 0;
  std::string latestName;
  double latest = -1;
  long latestStep = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    const auto value = CaseDirectory::parseTime(name);
    if (!value || !entry.is_directory()) continue;
    bool hasParticles = false;
    for (const fs::directory_entry& f : fs::directory_iterator(entry.path())) {
      const std::string file = f.path().filename().string();
      if (file == "particles")
        hasParticles = true;
      else if (file.starts_with("particles.tmp."))
        ++strays;
    }
    if (!hasParticles) {
      ++incomplete;
      continue;
    }
    const fs::path file = entry.path() / "particles";
    try {
      const ParticleFileInfo info = readAny(file);
      if (CaseDirectory::timeName(info.time) != name && !CaseDirectory::sameTime(info.time, *value))
        throw InputError(file.string() + ": header time " + exact(info.time) +
                         " does not match the folder name");
      complete.insert(name);
      if (*value > latest) {
        latest = *value;
        latestName = name;
        latestStep = info.step;
      }
    } catch (const std::exception& e) {
      std::printf("checkParticles: BAD %s\n", e.what());
      ++bad;
      ++badFiles;
    }
  }
  // The case's own listing must hold the complete folders (and the bad ones, which do have a
  // particles file) and nothing else: never a folder with only a temporary file.
  std::size_t listed = 0;
  for (const TimeDirectory& t : c.times()) {
    ++listed;
    if (!complete.count(t.name) && !fs::is_regular_file(t.path / "particles")) {
      std::printf("checkParticles: BAD CaseDirectory::times() lists %s, which has no particles\n",
                  t.path.string().c_str());
      ++bad;
    }
  }
  if (listed != complete.size() + badFiles) {
    std::printf("checkParticles: BAD CaseDirectory::times() lists %zu folders, %zu expected\n",
                listed, complete.size() + badFiles);
    ++bad;
  }
  if (complete.empty() && bad == 0) {
    std::printf("checkParticles: %s has no time folder with particles\n", root.string().c_str());
    return 1;
  }
  std::printf("checkParticles: %zu times ok, %zu bad, %zu incomplete folders (ignored), "
              "%zu stray temporary files; latest %s step %ld\n",
              complete.size(), bad, incomplete, strays, latestName.c_str(), latestStep);
  return bad == 0 ? 0 : 1;
}

fs::path particlesOf(const fs::path& p) {
  return fs::is_directory(p) ? p / "particles" : p;
}

template <int Dim>
int compare(const fs::path& fa, const fs::path& fb, double tol) {
  ParticleFileInfo ia, ib;
  const ParticleSet<Dim> a = readParticles<Dim>(fa, &ia);
  const ParticleSet<Dim> b = readParticles<Dim>(fb, &ib);
  int failures = 0;
  const auto fail = [&](const std::string& what) {
    std::printf("checkParticles: DIFFER %s\n", what.c_str());
    ++failures;
  };
  if (a.size() != b.size())
    fail("count " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
  if (ia.step != ib.step)
    fail("step " + std::to_string(ia.step) + " vs " + std::to_string(ib.step));
  if (std::abs(ia.time - ib.time) > tol * std::max(1.0, std::abs(ia.time)))
    fail("time " + exact(ia.time) + " vs " + exact(ib.time));
  if (a.materialNames != b.materialNames) fail("material names");
  if (failures) return 1;

  // Particles are matched by id: the order (by cell) may differ once positions do.
  std::map<std::uint64_t, std::size_t> indexB;
  for (std::size_t i = 0; i < b.size(); ++i)
    indexB[b.id[i]] = i;
  std::vector<std::size_t> match(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto it = indexB.find(a.id[i]);
    if (it == indexB.end()) {
      fail("particle id " + std::to_string(a.id[i]) + " is missing from " + fb.string());
      return 1;
    }
    match[i] = it->second;
  }

  std::vector<const void*> fieldsB;
  b.forEachField([&](const char*, const auto& v) { fieldsB.push_back(v.data()); });
  std::size_t k = 0;
  bool sameOrder = true;
  for (std::size_t i = 0; i < a.size(); ++i)
    sameOrder = sameOrder && match[i] == i;
  a.forEachField([&](const char* name, const auto& va) {
    using T = typename std::decay_t<decltype(va)>::value_type;
    const T* vb = static_cast<const T*>(fieldsB[k++]);
    double maxDiff = 0;
    std::size_t worst = 0;
    bool over = false;
    for (std::size_t i = 0; i < va.size(); ++i) {
      const T& x = va[i];
      const T& y = vb[match[i]];
      if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
        if (x != y && !over) {
          over = true;
          worst = i;
        }
      } else {
        constexpr std::size_t m = sizeof(T) / sizeof(double);
        const double* px = reinterpret_cast<const double*>(&x);
        const double* py = reinterpret_cast<const double*>(&y);
        for (std::size_t c = 0; c < m; ++c) {
          const double d = std::abs(px[c] - py[c]);
          if (!(d <= maxDiff)) { // NaN counts as the largest difference
            maxDiff = std::isnan(d) ? INFINITY : d;
            worst = i;
          }
          if (!(d <= tol * std::max({1.0, std::abs(px[c]), std::abs(py[c])}))) over = true;
        }
      }
    }
    std::printf("  %-14s max |a - b| %.3e%s\n", name, maxDiff,
                over ? "  (over the tolerance)" : "");
    if (over)
      fail(std::string("field '") + name + "' at particle id " + std::to_string(a.id[worst]) +
           " (max difference " + std::to_string(maxDiff) + ")");
  });
  if (failures) return 1;
  std::printf("checkParticles: same state (%zu particles, step %ld, tolerance %g%s)\n", a.size(),
              ia.step, tol, sameOrder ? ", same order" : ", order differs");
  return 0;
}

template <int Dim>
int printMasses(const fs::path& file) {
  const ParticleSet<Dim> set = readParticles<Dim>(file);
  std::vector<std::size_t> count(set.materialNames.size(), 0);
  std::vector<double> mass(set.materialNames.size(), 0.0);
  for (std::size_t i = 0; i < set.size(); ++i) {
    ++count[set.material[i]];
    mass[set.material[i]] += set.mass[i];
  }
  for (std::size_t m = 0; m < count.size(); ++m)
    std::printf("%s count %zu mass %s\n", set.materialNames[m].c_str(), count[m],
                exact(mass[m]).c_str());
  return 0;
}

int run(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string first = argv[1];
  if (first == "-info") {
    if (argc != 3) return usage();
    const fs::path file = particlesOf(argv[2]);
    const ParticleFileInfo info = readAny(file);
    std::printf("time %s step %ld count %zu\n", exact(info.time).c_str(), info.step, info.count);
    return 0;
  }
  if (first == "-mass") {
    if (argc != 3) return usage();
    const fs::path file = particlesOf(argv[2]);
    return readParticleHeader(file).dimension == 2 ? printMasses<2>(file) : printMasses<3>(file);
  }
  if (first == "-compare") {
    if (argc != 4 && argc != 6) return usage();
    double tol = 1e-12;
    if (argc == 6) {
      if (std::strcmp(argv[4], "-tol") != 0) return usage();
      char* end = nullptr;
      tol = std::strtod(argv[5], &end);
      if (end == argv[5] || *end != '\0' || !(tol >= 0)) return usage();
    }
    const fs::path a = particlesOf(argv[2]), b = particlesOf(argv[3]);
    const int da = readParticleHeader(a).dimension, db = readParticleHeader(b).dimension;
    if (da != db) {
      std::printf("checkParticles: DIFFER dimension %d vs %d\n", da, db);
      return 1;
    }
    return da == 2 ? compare<2>(a, b, tol) : compare<3>(a, b, tol);
  }
  if (argc != 2 || first.starts_with("-")) return usage();
  return checkCase(first);
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::printf("checkParticles: error: %s\n", e.what());
    return 1;
  }
}
