// Simulation<2> (the members are in SimulationMembers.hpp).
#include "solver/SimulationMembers.hpp"

namespace sph {

template class Simulation<2>;

} // namespace sph
