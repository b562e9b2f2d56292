#pragma once
// A point or vector as messages and files write it: "(1.5 0)".
#include "core/Types.hpp"

#include <sstream>
#include <string>

namespace sph {

/// Its components in parentheses, separated by spaces, `precision` significant digits.
template <int Dim>
std::string formatVec(const Vec<Dim>& v, int precision = 6) {
  std::ostringstream o;
  o.precision(precision);
  o << "(";
  for (int d = 0; d < Dim; ++d)
    o << (d ? " " : "") << v[d];
  o << ")";
  return o.str();
}

} // namespace sph
