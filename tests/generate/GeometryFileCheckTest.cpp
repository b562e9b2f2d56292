#include "generate/GeometryFileCheck.hpp"

#include "support/InputErrorOf.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace sph;
namespace fs = std::filesystem;

namespace {

/// A case folder (root/case) with room beside it (root/outside.geo) for files out of the case.
class CheckCase {
public:
  explicit CheckCase(const std::string& name)
      : top_(fs::temp_directory_path() /
             ("sph-geocheck-" + std::to_string(::getpid()) + "-" + name)),
        root_(top_ / "case") {
    fs::remove_all(top_);
    fs::create_directories(root_ / "geometry");
  }
  ~CheckCase() { fs::remove_all(top_); }
  const fs::path& root() const { return root_; }
  fs::path write(const fs::path& rel, const std::string& text) const {
    const fs::path p = root_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  std::vector<GeoFinding> check(const std::string& geo) const {
    return checkGeometryFiles(write("geometry/case.geo", geo), root_);
  }

private:
  fs::path top_, root_;
};

} // namespace

TEST(GeometryFileCheck, FindsACommandInAnIncludedFileWithItsFileAndLine) {
  const CheckCase c("include");
  c.write("geometry/common.geo", "lc = 0.1;\n\nSystemCall \"touch PWNED\";\n");
  const auto f = c.check("Include \"common.geo\";\nPoint(1) = {0, 0, 0, lc};\n");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].file, "geometry/common.geo");
  EXPECT_EQ(f[0].line, 3);
  EXPECT_EQ(f[0].command, "SystemCall");
}

TEST(GeometryFileCheck, FollowsIncludesAndMergesRecursively) {
  const CheckCase c("recursive");
  c.write("geometry/a.geo", "Include \"sub/b.geo\";\n");
  c.write("geometry/sub/b.geo", "Merge \"c.txt\";\n"); // relative to b.geo's folder
  c.write("geometry/sub/c.txt", "\nSave \"x.msh\";\n");
  const auto f = c.check("Include \"a.geo\";");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].file, "geometry/sub/c.txt");
  EXPECT_EQ(f[0].line, 2);
}

TEST(GeometryFileCheck, AReadOutsideTheCaseIsAFinding) {
  const CheckCase c("outside");
  std::ofstream(c.root().parent_path() / "outside.geo") << "lc = 1;\n";
  auto f = c.check("Include \"../../outside.geo\";");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].command, "Include");
  EXPECT_NE(f[0].effect.find("outside the case"), std::string::npos);
  f = c.check("Merge \"/etc/hostname\";");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].effect.find("/etc/hostname"), std::string::npos);
  // A link inside the case that leads out of it.
  fs::create_symlink(c.root().parent_path() / "outside.geo", c.root() / "geometry/link.geo");
  f = c.check("Include \"link.geo\";");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].effect.find("outside the case"), std::string::npos);
}

TEST(GeometryFileCheck, MeshDataIsNotAScriptButAFakeMeshIs) {
  const CheckCase c("data");
  c.write("geometry/terrain.stl", "solid t\nSystemCall \"no script\";\nendsolid t\n");
  c.write("geometry/good.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\nSave \"x\";\n");
  c.write("geometry/fake.msh", "\nSystemCall \"touch PWNED\";\n"); // gmsh runs it
  EXPECT_TRUE(c.check("Merge \"terrain.stl\";\nMerge \"good.msh\";").empty());
  const auto f = c.check("Merge \"fake.msh\";");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].file, "geometry/fake.msh");
  EXPECT_EQ(f[0].line, 2);
  EXPECT_TRUE(isGeometryData(c.root() / "geometry/good.msh"));
  EXPECT_FALSE(isGeometryData(c.root() / "geometry/fake.msh"));
}

TEST(GeometryFileCheck, AnIncludeLoopIsAnErrorNotAHang) {
  const CheckCase c("loop");
  c.write("geometry/b.geo", "Include \"case.geo\";\n");
  const std::string e = test::inputErrorOf([&] { c.check("\nInclude \"b.geo\";"); });
  EXPECT_NE(e.find("geometry/b.geo:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("loop"), std::string::npos) << e;
  // The same file included twice, one after the other, is no loop.
  c.write("geometry/lc.geo", "lc = 1;\n");
  EXPECT_TRUE(c.check("Include \"lc.geo\";\nInclude \"lc.geo\";").empty());
}

TEST(GeometryFileCheck, GuardRefusesByDefaultAndListsWhenAllowed) {
  const CheckCase c("guard");
  const fs::path geo =
      c.write("geometry/case.geo", "Point(1) = {0,0,0};\nSystemCall \"touch PWNED\";\n"
                                   "Save \"x.msh\";\n");
  std::ostringstream out;
  const std::string e =
      test::inputErrorOf([&] { guardGeometry(geo, c.root(), false, "system/generateDict", out); });
  EXPECT_NE(e.find("geometry/case.geo:2: SystemCall runs a program"), std::string::npos) << e;
  EXPECT_NE(e.find("and 1 more"), std::string::npos) << e;
  EXPECT_NE(e.find("'allowSystemCalls yes;' in system/generateDict"), std::string::npos) << e;
  EXPECT_NE(e.find("SPH_ALLOW_SYSTEM_CALLS"), std::string::npos) << e;
  EXPECT_EQ(out.str(), "");
  guardGeometry(geo, c.root(), true, "system/generateDict", out);
  EXPECT_NE(out.str().find("geometry/case.geo:2: SystemCall \"touch PWNED\" (runs a program)"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("geometry/case.geo:3: Save"), std::string::npos) << out.str();
}
