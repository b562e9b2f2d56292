#pragma once
// Where a prescribed-motion wall comes to rest beside a fixed one (share/docs/sphGenerate.md,
// "Wall layers"): the fixed wall's particles that the moving wall's would double at rest, each
// within dp/2 of where a moving wall's particle lies once its motion has ended (the
// hellerSlide2D box floor's corner layers, braked on the ramp's first samples). A moving wall
// that on its way passes within dp/2 of other fixed particles (the solitaryWave2D piston's corner
// layers sliding through the floor's) takes none: dropping them would leave a hole that the
// fluid sees until the wall arrives.
#include "core/Types.hpp"
#include "generate/WallLayers.hpp"
#include "walls/PrescribedMotion.hpp"

#include <memory>
#include <vector>

namespace sph {

/// `motions[k]`: wall input k's motion, null for a fixed wall. Returns, for each point, whether
/// it is a fixed wall's particle taken by a moving wall at rest.
template <int Dim>
std::vector<char>
takenByMovingWallsAtRest(const std::vector<WallPoint<Dim>>& points,
                         const std::vector<std::shared_ptr<const PrescribedMotion<Dim>>>& motions,
                         double dp);

} // namespace sph
