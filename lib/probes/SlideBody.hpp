#pragma once
// The bulk of a slide along its slope: its centroid, mean velocity and the stretch that holds
// all but a small share of its mass at either end. Heller & Hager (2010) build the impulse
// product from the slide centroid's impact velocity; the foremost particle runs ahead of the
// body as a tongue that thins (and outruns the body more) as the particles get smaller, so a
// mass-fraction front measures the body, not the tongue.
#include "core/ParticleSet.hpp"

#include <optional>
#include <vector>

namespace sph {

template <int Dim>
struct SlideBody {
  double mass = 0;
  Vec<Dim> centroid = Vec<Dim>::Zero(); // sum m x / sum m
  Vec<Dim> velocity = Vec<Dim>::Zero(); // sum m u / sum m
  /// Along the slope from its origin: the position of the particle at which the mass counted
  /// from the front (rear) first reaches `massFraction` of the whole, so that less than that
  /// share lies strictly beyond it.
  double front = 0, rear = 0;
  std::size_t frontParticle = 0, rearParticle = 0; // those particles

  double length() const { return front - rear; }
};

/// The body of the particles of `materials` (walls excepted) along the unit direction d from
/// origin; nothing when no particle is selected. massFraction in [0, 1/2): 0 gives the
/// foremost and rearmost particles.
template <int Dim>
std::optional<SlideBody<Dim>> slideBody(const ParticleSet<Dim>& p,
                                        const std::vector<char>& materials, const Vec<Dim>& origin,
                                        const Vec<Dim>& d, double massFraction);

} // namespace sph
