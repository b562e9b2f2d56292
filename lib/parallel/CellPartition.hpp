#pragma once
// Zoltan's geometric partition of the occupied cells into subdomains: recursive coordinate
// bisection (rcb) or the Hilbert space-filling curve (hsfc) over the cells' centres, each
// cell weighted by the cost of its particles. MPI must be running (MpiSession); the
// partition is computed on this rank alone, for any number of parts.
#include "parallel/DecomposeSettings.hpp"
#include "parallel/OccupiedCells.hpp"

#include <vector>

namespace sph {

/// The subdomain, in [0, parts), of each occupied cell (parallel to cells.cell). A part may
/// own no cell when there are more parts than cells. Throws InputError for parts < 1,
/// RunError when Zoltan fails.
template <int Dim>
std::vector<int> partitionCells(const OccupiedCells<Dim>& cells, int parts, PartitionMethod method);

extern template std::vector<int> partitionCells<2>(const OccupiedCells<2>&, int, PartitionMethod);
extern template std::vector<int> partitionCells<3>(const OccupiedCells<3>&, int, PartitionMethod);

} // namespace sph
