#include "io/VtkWriter.hpp"

#include "support/RandomParticles.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTypeUInt64Array.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>
#include <iterator>
#include <random>

#include <unistd.h>

namespace sph {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

template <int Dim>
ParticleSet<Dim> randomSet(std::size_t owned, std::size_t halo, unsigned seed) {
  return test::randomParticles<Dim>(owned, halo, seed, {"water", "soil"});
}

vtkSmartPointer<vtkPolyData> readVtp(const fs::path& f) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(f.c_str());
  reader->Update();
  return reader->GetOutput();
}

class VtkWriterTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("sphVtkWriterTest-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  template <int Dim>
  void expectSameAsParticles(const ParticleSet<Dim>& p, vtkPolyData* out) {
    const std::size_t n = p.owned;
    ASSERT_EQ(out->GetNumberOfPoints(), static_cast<vtkIdType>(n));
    ASSERT_EQ(out->GetNumberOfVerts(), static_cast<vtkIdType>(n));
    ASSERT_EQ(out->GetNumberOfCells(), static_cast<vtkIdType>(n));
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < static_cast<vtkIdType>(n); ++c) {
      out->GetCellPoints(c, ids);
      ASSERT_EQ(ids->GetNumberOfIds(), 1);
      ASSERT_EQ(ids->GetId(0), c);
    }
    auto* pd = out->GetPointData();
    auto* vel = pd->GetArray("velocity");
    auto* stress = pd->GetArray("stress");
    ASSERT_TRUE(vel && stress);
    EXPECT_EQ(vel->GetNumberOfComponents(), 3);
    EXPECT_EQ(stress->GetNumberOfComponents(), 9);
    for (const char* name : {"mass", "density", "pressure", "plasticStrain", "material", "role"})
      ASSERT_TRUE(pd->GetArray(name)) << name;
    EXPECT_EQ(pd->GetArray("material")->GetDataType(), VTK_INT);
    EXPECT_EQ(pd->GetArray("role")->GetDataType(), VTK_INT);
    auto* id = pd->GetArray("id");
    ASSERT_TRUE(id);
    ASSERT_EQ(id->GetDataType(), VTK_TYPE_UINT64);
    const auto* idv = static_cast<const std::uint64_t*>(id->GetVoidPointer(0));

    for (std::size_t i = 0; i < n; ++i) {
      const auto vi = static_cast<vtkIdType>(i);
      double x[3];
      out->GetPoint(vi, x);
      for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(x[d], d < Dim ? p.position[i][d] : 0.0);
        EXPECT_EQ(vel->GetComponent(vi, d), d < Dim ? p.velocity[i][d] : 0.0);
      }
      const Mat3 m = p.stress[i].matrix();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          EXPECT_EQ(stress->GetComponent(vi, 3 * r + c), m(r, c));
      EXPECT_EQ(pd->GetArray("mass")->GetComponent(vi, 0), p.mass[i]);
      EXPECT_EQ(pd->GetArray("density")->GetComponent(vi, 0), p.density[i]);
      EXPECT_EQ(pd->GetArray("pressure")->GetComponent(vi, 0), p.pressure[i]);
      EXPECT_EQ(pd->GetArray("plasticStrain")->GetComponent(vi, 0), p.plasticStrain[i]);
      EXPECT_EQ(pd->GetArray("material")->GetComponent(vi, 0), p.material[i]);
      EXPECT_EQ(pd->GetArray("role")->GetComponent(vi, 0), static_cast<int>(p.role[i]));
      EXPECT_EQ(idv[i], p.id[i]);
    }

    auto* fd = out->GetFieldData();
    auto* mats = vtkStringArray::SafeDownCast(fd->GetAbstractArray("materialNames"));
    auto* roles = vtkStringArray::SafeDownCast(fd->GetAbstractArray("roleNames"));
    ASSERT_TRUE(mats && roles);
    ASSERT_EQ(mats->GetNumberOfValues(), 2);
    EXPECT_EQ(mats->GetValue(0), "water");
    EXPECT_EQ(mats->GetValue(1), "soil");
    ASSERT_EQ(roles->GetNumberOfValues(), 3);
    EXPECT_EQ(roles->GetValue(2), "wall");
  }

  fs::path dir;
};

} // namespace

TEST_F(VtkWriterTest, WritesEveryArray2D) {
  const auto p = randomSet<2>(301, 7, 1); // halo particles must not appear
  const fs::path f = dir / "VTK" / "case_3.vtp";
  writeVtp(f, p, {}, 0.25);
  auto out = readVtp(f);
  expectSameAsParticles(p, out);
  auto* t = out->GetFieldData()->GetArray("TimeValue");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->GetComponent(0, 0), 0.25);
  EXPECT_EQ(std::distance(fs::directory_iterator(f.parent_path()), fs::directory_iterator()), 1);
  // Compressed binary appended: the arrays are not readable text.
  std::ifstream in(f, std::ios::binary);
  const std::string s(std::istreambuf_iterator<char>(in), {});
  EXPECT_THAT(s, HasSubstr("compressor=\"vtkZLibDataCompressor\""));
  EXPECT_THAT(s, HasSubstr("format=\"appended\""));
}

TEST_F(VtkWriterTest, WritesEveryArray3D) {
  const auto p = randomSet<3>(200, 0, 2);
  const fs::path f = dir / "b.vtp";
  writeVtp(f, p);
  auto out = readVtp(f);
  expectSameAsParticles(p, out);
  EXPECT_EQ(out->GetFieldData()->GetArray("TimeValue"), nullptr);
}

TEST_F(VtkWriterTest, WritesAnEmptySet) {
  ParticleSet<2> p;
  writeVtp(dir / "e.vtp", p, {}, 0.0);
  auto out = readVtp(dir / "e.vtp");
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
}

TEST_F(VtkWriterTest, SelectsFields) {
  const auto p = randomSet<2>(10, 0, 3);
  writeVtp(dir / "s.vtp", p, {"pressure", "velocity", "position"});
  auto out = readVtp(dir / "s.vtp");
  EXPECT_EQ(out->GetNumberOfPoints(), 10);
  EXPECT_EQ(out->GetPointData()->GetNumberOfArrays(), 2);
  EXPECT_TRUE(out->GetPointData()->GetArray("pressure"));
  EXPECT_TRUE(out->GetPointData()->GetArray("velocity"));
  try {
    writeVtp(dir / "u.vtp", p, {"presure"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown field 'presure'"));
    EXPECT_THAT(e.what(), HasSubstr("available: velocity mass density pressure stress"));
  }
  EXPECT_FALSE(fs::exists(dir / "u.vtp"));
}

TEST_F(VtkWriterTest, WritesPvdCollection) {
  const fs::path f = dir / "VTK" / "case.pvd";
  writePvd(f, {{0.0, "case_0.vtp"}, {0.1, "case_1.vtp"}, {0.30000000000000004, "a&b.vtp"}});
  std::ifstream in(f);
  const std::string s(std::istreambuf_iterator<char>(in), {});
  EXPECT_THAT(s, HasSubstr("<VTKFile type=\"Collection\""));
  EXPECT_THAT(s, HasSubstr("<DataSet timestep=\"0\" part=\"0\" file=\"case_0.vtp\"/>"));
  EXPECT_THAT(s, HasSubstr("<DataSet timestep=\"0.1\" part=\"0\" file=\"case_1.vtp\"/>"));
  EXPECT_THAT(s, HasSubstr("timestep=\"0.30000000000000004\" part=\"0\" file=\"a&amp;b.vtp\""));
  EXPECT_THAT(s, HasSubstr("</Collection>\n</VTKFile>\n"));
  EXPECT_EQ(std::distance(fs::directory_iterator(f.parent_path()), fs::directory_iterator()), 1);
}

// ParaView's parallel reader joins the pieces, an empty one among them, with every array of
// the pieces declared in the .pvtp (a type or component count that disagrees fails the read).
template <int Dim>
void expectPiecesJoin(const fs::path& dir, const std::vector<std::string>& fields) {
  const ParticleSet<Dim> a = test::randomParticles<Dim>(30, 2, 7, {"water", "soil"});
  const ParticleSet<Dim> none = test::randomParticles<Dim>(0, 0, 8, {"water", "soil"});
  const ParticleSet<Dim> b = test::randomParticles<Dim>(12, 0, 9, {"water", "soil"});
  writeVtp(dir / "processor0" / "case_3.vtp", a, fields, 0.5);
  writeVtp(dir / "processor1" / "case_3.vtp", none, fields, 0.5);
  writeVtp(dir / "processor2" / "case_3.vtp", b, fields, 0.5);
  writePvtp<Dim>(dir / "case_3.pvtp",
                 {"processor0/case_3.vtp", "processor1/case_3.vtp", "processor2/case_3.vtp"},
                 fields);
  vtkNew<vtkXMLPPolyDataReader> reader;
  reader->SetFileName((dir / "case_3.pvtp").c_str());
  reader->Update();
  ASSERT_EQ(reader->GetErrorCode(), 0);
  vtkPolyData* out = reader->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), 42);
  EXPECT_EQ(out->GetNumberOfVerts(), 42);
  const std::vector<std::string> expected = fields.empty() ? vtkFieldNames() : fields;
  ASSERT_EQ(out->GetPointData()->GetNumberOfArrays(), static_cast<int>(expected.size()));
  for (const std::string& name : expected)
    EXPECT_NE(out->GetPointData()->GetArray(name.c_str()), nullptr) << name;
  // The pieces in their order: the first particle of the third piece comes after the first's 30.
  if (auto* ids = vtkTypeUInt64Array::SafeDownCast(out->GetPointData()->GetArray("id"))) {
    EXPECT_EQ(ids->GetValue(30), b.id[0]);
  }
}

TEST_F(VtkWriterTest, PvtpJoinsThePiecesOfADecomposedCase) {
  expectPiecesJoin<2>(dir / "2D", {});
  expectPiecesJoin<3>(dir / "3D", {});
  expectPiecesJoin<2>(dir / "some", {"pressure", "stress", "id"});
  std::ifstream in(dir / "2D" / "case_3.pvtp");
  const std::string s(std::istreambuf_iterator<char>(in), {});
  EXPECT_THAT(s, HasSubstr("<PDataArray type=\"UInt64\" Name=\"id\" NumberOfComponents=\"1\"/>"));
  EXPECT_THAT(s, HasSubstr("<PDataArray type=\"Float64\" Name=\"stress\" "
                           "NumberOfComponents=\"9\"/>"));
  EXPECT_THAT(s, HasSubstr("<Piece Source=\"processor1/case_3.vtp\"/>"));
}

TEST_F(VtkWriterTest, FieldNamesFollowTheParticleSet) {
  EXPECT_EQ(vtkFieldNames(),
            (std::vector<std::string>{"velocity", "mass", "density", "pressure", "stress",
                                      "plasticStrain", "material", "role", "id"}));
}

} // namespace sph
