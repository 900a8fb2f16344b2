// Zones: groups of surfaces that exchange light only among themselves, so
// that each can be solved with its own surfaces alone (a closed room of a
// building never needs the other rooms' elements, shafts or gathers).
//
// Surfaces are planar and one-sided (they emit, receive and reflect on
// their front only; solver/enclosure.h). Light passes directly from
// surface i to surface j only if
//  (a) they face each other: each has a point strictly in front of the
//      other's plane, and
//  (b) some segment from a point of i to a point of j crosses no surface.
// Two surfaces are joined when (a) holds and (b) is not ruled out; a zone
// is a connected component of that relation, so light that reaches a zone
// never leaves it through a chain of reflections either.
//
// (b) is ruled out, conservatively, by a closed shell that has one of the
// two inside and the other outside (a closed convex room, however its walls
// are tiled: solver/closed_shells.h), or by a separator: one surface
// whose polygon covers the whole cross-section of the shaft between them
// (the convex hull of i and j) in its plane, with i and j on its two sides
// (meshing/separator.h). A wall between two rooms is such a separator for
// every pair of surfaces across it; a wall with a door, or two walls that
// together cover the shaft, are not, and the rooms stay one zone (joined
// through the door; see docs/zones.md for what is not detected).
//
// A zone is solved with its members only, so a surface of another zone
// that could block light between two members must not be missing from it:
// every surface that meets the inside of the shaft of two members that
// face each other (which holds every segment between them) is joined to
// the zone, repeatedly until none is left. Only surfaces that meet the
// interior of the zone's bounding box are tried: a closed room's walls lie
// outside its neighbours' boxes when walls have a thickness, and a wall
// that is a single polygon shared by two rooms lies on their boxes' faces.
// The faces of a building's outside, which see each other round its
// corners, have the building inside their box but not in their shafts.
//
// Cost: the facing test for every pair (O(n^2), a few dot products each),
// the separator search for the facing pairs of different zones (candidates
// from a box tree over the shaft's box), and the blocking closure (a
// box-tree query per zone and round; the zone's facing pairs' shafts only
// when something is inside its box).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "solver/radiosity_elements.h"

namespace isolux {

struct SceneZones {
  // Per surface, its zone's index; zones are ordered by their first
  // member, so a scene of one zone has zoneOf all 0.
  std::vector<int> zoneOf;
  // Per zone, its members (indices into the surfaces given), ascending.
  std::vector<std::vector<std::size_t>> members;
  struct Counts {
    std::size_t shells = 0;             // closed convex shells found (solver/closed_shells.h)
    std::size_t facingPairs = 0;        // pairs that face each other
    std::size_t separatedPairs = 0;     // of those, pairs a separator keeps apart
    std::size_t joinedForBlocking = 0;  // surfaces joined to a zone whose box they enter
  } counts;
};

// The zones of `surfaces` (their outer loops and holes; reflectance and
// radiance are not read: a black surface still blocks, and an emitter's
// zone is the receivers its light can reach). Every surface is a polygon
// (radiositySurfaces gives discs as polygons).
SceneZones findZones(std::span<const RadiositySurface> surfaces);

}  // namespace isolux
