#include "generate/GeoScriptScan.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace sph;

namespace {

/// "Command@line" of every finding, space separated.
std::string found(const std::string& text) {
  std::string s;
  for (const GeoFinding& f : scanGeoText(text, "a.geo").findings)
    s += (s.empty() ? "" : " ") + f.command + "@" + std::to_string(f.line);
  return s;
}

} // namespace

TEST(GeoScriptScan, RefusesEveryCommandThatRunsAProgram) {
  EXPECT_EQ(found("Point(1) = {0, 0, 0};\nSystemCall \"touch PWNED\";\n"), "SystemCall@2");
  EXPECT_EQ(found("System \"ls\";"), "System@1");
  EXPECT_EQ(found("NonBlockingSystemCall \"sleep 100\";"), "NonBlockingSystemCall@1");
  EXPECT_EQ(found("OnelabRun \"x\", \"sh -c y\";"), "OnelabRun@1");
  EXPECT_EQ(found("If (1)\n  SystemCall StrCat(\"to\", \"uch x\");\nEndIf"), "SystemCall@2");
}

TEST(GeoScriptScan, RefusesWritesDeletesAndExits) {
  EXPECT_EQ(found("Save \"out.msh\";"), "Save@1");
  EXPECT_EQ(found("Print \"shot.png\";"), "Print@1");
  EXPECT_EQ(found("CreateDir \"d\";"), "CreateDir@1");
  EXPECT_EQ(found("DeleteFile \"d\";\nRenameFile \"a\", \"b\";"), "DeleteFile@1 RenameFile@2");
  EXPECT_EQ(found("Exit;"), "Exit@1");
  EXPECT_EQ(found("Abort;"), "Abort@1");
  EXPECT_EQ(found("Error(\"e\") > \"f\";\nWarning(\"w\") >> \"f\";"), "Error@1 Warning@2");
  EXPECT_EQ(found("Printf(\"x = %g\", 1) > \"/tmp/f\";"), "Printf@1");
  EXPECT_EQ(found("Printf(\"x\") >> \"f\";"), "Printf@1");
  EXPECT_EQ(found("Solver.Executable0 = \"/bin/sh\";"), "Solver.Executable0@1");
  EXPECT_EQ(found("General.OptionsFileName = \"x\";"), "General.OptionsFileName@1");
  EXPECT_EQ(found("General.SaveOptions = 1;"), "General.SaveOptions@1");
}

TEST(GeoScriptScan, LeavesGeometryMessagesAndMembersAlone) {
  EXPECT_EQ(found("Printf(\"a > b: %g\", (2 > 1));\nMesh.Algorithm = 6;"), "");
  EXPECT_EQ(found("s.System = 1; System = 2; Save = 3;"), "");
  EXPECT_EQ(found("lc = 1e-2; Point(1) = {.5, 0, 0, lc};"), "");
}

TEST(GeoScriptScan, SkipsCommentsAndStrings) {
  EXPECT_EQ(found("// SystemCall \"a\";\n/* Save \"b\";\n Exit; */\nx = \"SystemCall 'c'\";"), "");
  // A comment or string that does not end hides nothing after it: there is nothing after it.
  EXPECT_EQ(found("/* SystemCall \"a\";"), "");
}

TEST(GeoScriptScan, StringsEndAtTheNextQuoteAsInGmsh) {
  // gmsh 4.8 runs this SystemCall: the first string is "a\", backslash and all.
  EXPECT_EQ(found("x = \"a\\\"; SystemCall \"touch PWNED\";"), "SystemCall@1");
  // A gmsh reading \" as an escape would run this one; it is found too.
  EXPECT_EQ(found("x = \"a\\\" \"; SystemCall \"b\"; y = \";"), "SystemCall@1");
  // Lines are counted inside multi-line strings and comments.
  EXPECT_EQ(found("x = \"one\ntwo\";\n/*\n*/\nSave \"f\";"), "Save@5");
}

TEST(GeoScriptScan, ReportsTheFilesItReads) {
  const GeoScan s = scanGeoText(
      "Include \"common.geo\";\nMerge \"../terrain.stl\";\nv() = ShapeFromFile(\"part.brep\");\n"
      "MergeWithBoundingBox \"view.pos\";",
      "a.geo");
  EXPECT_EQ(s.findings.size(), 0u);
  ASSERT_EQ(s.references.size(), 4u);
  EXPECT_EQ(s.references[0].path, "common.geo");
  EXPECT_EQ(s.references[0].command, "Include");
  EXPECT_EQ(s.references[1].path, "../terrain.stl");
  EXPECT_EQ(s.references[1].line, 2);
  EXPECT_EQ(s.references[2].path, "part.brep");
  EXPECT_EQ(s.references[2].command, "ShapeFromFile");
  EXPECT_EQ(s.references[3].path, "view.pos");
  EXPECT_EQ(s.references[3].command, "MergeWithBoundingBox");
}

TEST(GeoScriptScan, AComputedFileNameIsAFinding) {
  EXPECT_EQ(found("Include StrCat(\"com\", \"mon.geo\");"), "Include@1");
  EXPECT_EQ(found("f = \"x.geo\";\nMerge f;"), "Merge@2");
  const GeoScan s = scanGeoText("Merge StrCat(\"a\", \"b\");", "a.geo");
  ASSERT_EQ(s.findings.size(), 1u);
  EXPECT_NE(s.findings[0].effect.find("computed"), std::string::npos);
  EXPECT_EQ(s.findings[0].statement, "Merge StrCat(\"a\", \"b\")");
}

TEST(GeoScriptScan, ATextWithoutSemicolonsScansInLinearTime) {
  // Each word's statement runs to the end of such a text: found per word, the scan would
  // take 10^10 steps here (a hang on a file from someone else).
  std::string text;
  for (int k = 0; k < 100000; ++k)
    text += "Save Printf( ";
  const GeoScan s = scanGeoText(text, "a.geo");
  EXPECT_EQ(s.findings.size(), 100000u);
  EXPECT_EQ(s.findings.front().command, "Save");
}
