#include "io/VtkWriter.hpp"

#include "io/ParticleFile.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkType.h>
#include <vtkTypeUInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <numeric>
#include <type_traits>

#include <fcntl.h>
#include <malloc.h>
#include <unistd.h>

namespace sph {

namespace fs = std::filesystem;

namespace {

// Arrays that can be handed to VTK as they are are not copied: VTK only reads them while
// writing, and a million particles would otherwise cost tens of MB of duplicates.
// save = 1 tells VTK the memory is not its own to free.
template <class VtkArray, class T>
vtkSmartPointer<vtkDataArray> wrap(const T* data, std::size_t values, int components) {
  static_assert(sizeof(T) == sizeof(typename VtkArray::ValueType));
  auto a = vtkSmartPointer<VtkArray>::New();
  a->SetNumberOfComponents(components);
  // VTK's API takes a non-const pointer; the array is never written through it.
  a->SetArray(reinterpret_cast<typename VtkArray::ValueType*>(const_cast<T*>(data)),
              static_cast<vtkIdType>(values), 1);
  return a;
}

template <class VtkArray>
vtkSmartPointer<VtkArray> allocate(std::size_t n, int components) {
  auto a = vtkSmartPointer<VtkArray>::New();
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return a;
}

vtkSmartPointer<vtkDataArray> toVtk(const std::vector<double>& v, std::size_t n) {
  return wrap<vtkDoubleArray>(v.data(), n, 1);
}

template <int D>
vtkSmartPointer<vtkDataArray> toVtk(const std::vector<Eigen::Matrix<double, D, 1>>& v,
                                    std::size_t n) {
  if constexpr (D == 3) {
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    // An empty piece (a decomposed case's empty subdomain) has no first element to point at.
    return wrap<vtkDoubleArray>(v.empty() ? nullptr : v.front().data(), 3 * n, 3);
  } else {
    auto a = allocate<vtkDoubleArray>(n, 3);
    double* out = a->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i) {
      out[3 * i] = v[i][0];
      out[3 * i + 1] = v[i][1];
      out[3 * i + 2] = 0.0;
    }
    return a;
  }
}

vtkSmartPointer<vtkDataArray> toVtk(const std::vector<SymTensor>& v, std::size_t n) {
  // Full 3x3 matrix, row-major as VTK expects for 9-component tensors.
  auto a = allocate<vtkDoubleArray>(n, 9);
  double* out = a->GetPointer(0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = v[i];
    double* t = out + 9 * i;
    t[0] = s[SymTensor::XX], t[1] = s[SymTensor::XY], t[2] = s[SymTensor::XZ];
    t[3] = s[SymTensor::XY], t[4] = s[SymTensor::YY], t[5] = s[SymTensor::YZ];
    t[6] = s[SymTensor::XZ], t[7] = s[SymTensor::YZ], t[8] = s[SymTensor::ZZ];
  }
  return a;
}

// Small integer codes become int: ParaView treats single-component unsigned char arrays as
// colours in some views, and int is what users threshold on.
template <class T>
requires(std::is_same_v<T, std::uint16_t> || std::is_same_v<T, std::uint8_t> ||
         std::is_same_v<T, Role>) vtkSmartPointer<vtkDataArray> toVtk(const std::vector<T>& v,
                                                                      std::size_t n) {
  auto a = allocate<vtkIntArray>(n, 1);
  int* out = a->GetPointer(0);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = static_cast<int>(v[i]);
  return a;
}

vtkSmartPointer<vtkDataArray> toVtk(const std::vector<std::uint64_t>& v, std::size_t n) {
  return wrap<vtkTypeUInt64Array>(v.data(), n, 1);
}

vtkSmartPointer<vtkStringArray> stringArray(const char* name,
                                            const std::vector<std::string>& values) {
  auto a = vtkSmartPointer<vtkStringArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  return a;
}

std::string formatDouble(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x); // shortest exact representation
  return std::string(buf, r.ptr);
}

std::string xmlAttribute(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : " ") + x;
  return s;
}

} // namespace

std::vector<std::string> vtkFieldNames() {
  std::vector<std::string> names;
  ParticleSet<3>().forEachField([&](const char* name, const auto&) {
    if (std::string_view(name) != "position") names.emplace_back(name);
  });
  return names;
}

namespace {

// The particles as VTK's data set: writeVtp writes it, writePvtp lists its arrays.
template <int Dim>
vtkSmartPointer<vtkPolyData> toPolyData(const fs::path& file, const ParticleSet<Dim>& p,
                                        const std::vector<std::string>& fields,
                                        std::optional<double> time) {
  const std::vector<std::string> available = vtkFieldNames();
  for (const auto& f : fields)
    if (f != "position" && std::find(available.begin(), available.end(), f) == available.end())
      throw InputError(file.string() + ": unknown field '" + f +
                       "'; available: " + joined(available));
  auto selected = [&](const char* name) {
    return fields.empty() || std::find(fields.begin(), fields.end(), name) != fields.end();
  };

  const std::size_t n = std::min(p.owned, p.size());
  auto poly = vtkSmartPointer<vtkPolyData>::New();

  vtkNew<vtkPoints> points;
  points->SetData(toVtk(p.position, n));
  poly->SetPoints(points);

  // One vertex cell per particle, built as the two arrays vtkCellArray stores internally.
  auto offsets = allocate<vtkIdTypeArray>(n + 1, 1);
  auto connectivity = allocate<vtkIdTypeArray>(n, 1);
  std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + n + 1, vtkIdType(0));
  std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkIdType(0));
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  poly->SetVerts(verts);

  p.forEachField([&](const char* name, const auto& v) {
    if (std::string_view(name) == "position" || !selected(name)) return;
    if (v.size() < n)
      throw RunError(file.string() + ": field '" + name + "' is shorter than the particle set");
    auto a = toVtk(v, n);
    a->SetName(name);
    poly->GetPointData()->AddArray(a);
  });

  std::vector<std::string> roles;
  for (int r = 0; r <= static_cast<int>(Role::Wall); ++r)
    roles.emplace_back(roleName(Role(r)));
  poly->GetFieldData()->AddArray(stringArray("materialNames", p.materialNames));
  poly->GetFieldData()->AddArray(stringArray("roleNames", roles));
  if (time) {
    vtkNew<vtkDoubleArray> t;
    t->SetName("TimeValue");
    t->SetNumberOfTuples(1);
    t->SetValue(0, *time);
    poly->GetFieldData()->AddArray(t);
  }
  return poly;
}

// VTK's XML name of an array's type ("Float64", "Int32", "UInt64").
std::string xmlTypeName(vtkDataArray* a) {
  const std::string bits = std::to_string(8 * a->GetDataTypeSize());
  if (a->GetDataType() == VTK_DOUBLE || a->GetDataType() == VTK_FLOAT) return "Float" + bits;
  return (a->GetDataTypeMin() < 0 ? "Int" : "UInt") + bits;
}

std::string pDataArray(vtkDataArray* a, const char* name) {
  return "<PDataArray type=\"" + xmlTypeName(a) + "\" Name=\"" + xmlAttribute(name) +
         "\" NumberOfComponents=\"" + std::to_string(a->GetNumberOfComponents()) + "\"/>\n";
}

} // namespace

template <int Dim>
void writeVtp(const fs::path& file, const ParticleSet<Dim>& p,
              const std::vector<std::string>& fields, std::optional<double> time) {
  const vtkSmartPointer<vtkPolyData> poly = toPolyData(file, p, fields, time);

  // zlib allocates and frees ~300 kB of state for every 32 kB block; with glibc's default
  // 128 kB trim threshold each free shrinks the heap (brk), and in a process with threads
  // every shrink is a TLB shootdown: at that threshold they take 6 of the 10 s that writing a
  // million particles lasts.
  // Keeping up to 64 MB of free heap instead is harmless next to the particle arrays.
  static const bool trimRaised = mallopt(M_TRIM_THRESHOLD, 64 << 20) == 1;
  (void)trimRaised;

  const fs::path tmp = prepareAtomicWrite(file);
  {
    // Create the temporary file ourselves: a clear message naming the path, rather than
    // VTK's generic error on stderr.
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError(file.string() + ": cannot create " + tmp.filename().string() + ": " +
                       std::strerror(errno));
    ::close(fd);
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(poly);
  writer->SetFileName(tmp.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff(); // raw binary, not base64: smaller and faster
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64(); // arrays over 4 GiB uncompressed
  // Level 1: a third faster than VTK's default 5 for about 1% larger files of particle data.
  writer->SetCompressionLevel(1);
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    ::unlink(tmp.c_str());
    throw RunError(file.string() + ": VTK could not write the file");
  }
  commitAtomicWrite(tmp, file);
}

void writePvd(const fs::path& pvdFile,
              const std::vector<std::pair<double, std::string>>& timesAndRelativeFiles) {
  std::string xml = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
  for (const auto& [t, f] : timesAndRelativeFiles)
    xml += "    <DataSet timestep=\"" + formatDouble(t) + "\" part=\"0\" file=\"" +
           xmlAttribute(f) + "\"/>\n";
  xml += "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(pvdFile, xml);
}

template <int Dim>
void writePvtp(const fs::path& file, const std::vector<std::string>& pieces,
               const std::vector<std::string>& fields) {
  // The arrays of the pieces: those writeVtp writes for the same fields, from an empty set.
  const ParticleSet<Dim> none;
  const vtkSmartPointer<vtkPolyData> poly = toPolyData(file, none, fields, {});
  std::string xml = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                    "header_type=\"UInt64\">\n"
                    "  <PPolyData GhostLevel=\"0\">\n"
                    "    <PPointData>\n";
  vtkPointData* arrays = poly->GetPointData();
  for (int k = 0; k < arrays->GetNumberOfArrays(); ++k)
    xml += "      " + pDataArray(arrays->GetArray(k), arrays->GetArrayName(k));
  xml += "    </PPointData>\n    <PPoints>\n      " +
         pDataArray(poly->GetPoints()->GetData(), "Points") + "    </PPoints>\n";
  for (const std::string& piece : pieces)
    xml += "    <Piece Source=\"" + xmlAttribute(piece) + "\"/>\n";
  xml += "  </PPolyData>\n</VTKFile>\n";
  writeFileAtomically(file, xml);
}

template void writeVtp<2>(const fs::path&, const ParticleSet<2>&, const std::vector<std::string>&,
                          std::optional<double>);
template void writeVtp<3>(const fs::path&, const ParticleSet<3>&, const std::vector<std::string>&,
                          std::optional<double>);

template void writePvtp<2>(const fs::path&, const std::vector<std::string>&,
                           const std::vector<std::string>&);
template void writePvtp<3>(const fs::path&, const std::vector<std::string>&,
                           const std::vector<std::string>&);

} // namespace sph
