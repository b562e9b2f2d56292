#pragma once
// A case built in memory for a test (solver/CaseSetup.hpp): no files. The caller sets the run
// control it needs and calls resolveCase; the run writes nothing (no case directory), so it
// runs with SolveOptions::writeResults false or steps with advance().
#include "io/Dictionary.hpp"
#include "solver/CaseSetup.hpp"

#include <string>

namespace sph::test {

template <int Dim>
CaseSetup<Dim> inMemoryCase(ParticleSet<Dim> particles, const std::string& materials,
                            const Vec<Dim>& g) {
  CaseSetup<Dim> s;
  s.controlFile = "(in memory)";
  s.materials = MaterialTable::fromDictionary(Dictionary::fromString(materials, "materials"));
  s.g = g;
  s.particles = std::move(particles);
  return s;
}

} // namespace sph::test
