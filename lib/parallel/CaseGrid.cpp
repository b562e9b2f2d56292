#include "parallel/CaseGrid.hpp"

#include "solver/CaseSetup.hpp"

#include <utility>

namespace sph {

template <int Dim>
CaseGrid<Dim> caseGrid(const CaseDirectory& caseDir, ParticleSet<Dim>& particles) {
  // resolveCase takes the box of the particles when the case gives no domain.
  if (particles.owned == 0)
    throw InputError(caseDir.root().string() + ": no particles to decompose");
  CaseSetup<Dim> setup;
  setup.caseDir = caseDir;
  setup.controlFile = caseDir.systemFile("controlDict").string();
  const Dictionary controlDict = Dictionary::fromFile(caseDir.systemFile("controlDict"));
  setup.control = RunControl::fromDictionary(controlDict);
  if (const Dictionary* functions = controlDict.findSubDict("functions"))
    functions->allowKeys(functions->keys()); // the probes' keys, checked where they are made
  controlDict.checkUnknownKeys();
  const Dictionary materials = Dictionary::fromFile(caseDir.constantFile("materials"));
  setup.materials = MaterialTable::fromDictionary(materials);
  materials.checkUnknownKeys();
  // The particles are lent to the setup, not copied: a large case's arrays exist once.
  std::swap(setup.particles, particles);
  try {
    resolveCase(setup);
  } catch (...) {
    std::swap(setup.particles, particles);
    throw;
  }
  std::swap(setup.particles, particles);

  CaseGrid<Dim> grid;
  grid.dp = setup.dp;
  grid.h = setup.h;
  grid.cells.setup(setup.domainLo, setup.domainHi, 2.0 * setup.h); // as Simulation's
  return grid;
}

template CaseGrid<2> caseGrid<2>(const CaseDirectory&, ParticleSet<2>&);
template CaseGrid<3> caseGrid<3>(const CaseDirectory&, ParticleSet<3>&);

} // namespace sph
