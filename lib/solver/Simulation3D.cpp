// Simulation<3> (the members are in SimulationMembers.hpp).
#include "solver/SimulationMembers.hpp"

namespace sph {

template class Simulation<3>;

} // namespace sph
