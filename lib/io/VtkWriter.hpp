#pragma once
// ParaView output: one VTK XML PolyData file (.vtp) per time and a .pvd time series; for a
// decomposed case one .vtp per processor and time, joined by a parallel file (.pvtp) per time.
//
// A .vtp holds particles [0, owned) as points (z = 0 in 2D) with one vertex cell each, so that
// ParaView draws them without a Glyph filter. Point arrays follow ParticleSet::forEachField:
// vectors get 3 components (z = 0 in 2D), stress becomes the full symmetric 3x3 tensor
// (9 components, so ParaView's tensor filters work), material and role become int. Field
// data: materialNames, roleNames (string arrays indexed by material / role) and TimeValue.
// Binary appended, zlib-compressed. Both files are written atomically.
#include "core/Error.hpp"
#include "core/ParticleSet.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph {

/// Names of the point arrays writeVtp can write ("position" is always written, as points).
std::vector<std::string> vtkFieldNames();

/// Writes `file` (.vtp). `fields` selects point arrays (empty: all); an unknown name is an
/// InputError listing the available ones. `time`, when given, is stored as TimeValue.
template <int Dim>
void writeVtp(const std::filesystem::path& file, const ParticleSet<Dim>& p,
              const std::vector<std::string>& fields = {},
              std::optional<double> time = std::nullopt);

/// Writes a ParaView parallel PolyData file (.pvtp) whose pieces are `pieces`: .vtp files
/// written by writeVtp<Dim> with the same `fields`, named relative to the .pvtp's folder.
/// Written atomically.
template <int Dim>
void writePvtp(const std::filesystem::path& file, const std::vector<std::string>& pieces,
               const std::vector<std::string>& fields = {});

/// Writes a ParaView collection: one <DataSet timestep="t" part="0" file="f"/> per entry,
/// file names relative to the .pvd's folder.
void writePvd(const std::filesystem::path& pvdFile,
              const std::vector<std::pair<double, std::string>>& timesAndRelativeFiles);

extern template void writeVtp<2>(const std::filesystem::path&, const ParticleSet<2>&,
                                 const std::vector<std::string>&, std::optional<double>);
extern template void writeVtp<3>(const std::filesystem::path&, const ParticleSet<3>&,
                                 const std::vector<std::string>&, std::optional<double>);

extern template void writePvtp<2>(const std::filesystem::path&, const std::vector<std::string>&,
                                  const std::vector<std::string>&);
extern template void writePvtp<3>(const std::filesystem::path&, const std::vector<std::string>&,
                                  const std::vector<std::string>&);

} // namespace sph
