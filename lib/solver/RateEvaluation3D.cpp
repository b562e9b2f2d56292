#include "solver/RateEvaluation.tcc"

namespace sph {

template class RateEvaluation<3>;

} // namespace sph
