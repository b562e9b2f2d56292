#include "solver/RateEvaluation.tcc"

namespace sph {

template class RateEvaluation<2>;

} // namespace sph
