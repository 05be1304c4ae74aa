#pragma once
/// \file triangulate.hpp
/// \brief A polygon's corners cut into triangles: a fan when it is convex (chapter 01),
/// ears when it is not, every triangle wound like the polygon.

#include <array>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace motor {

/// One triangle of a polygon, as three of its corner numbers (0 … n−1).
using PolygonTriangle = std::array<int, 3>;

/// The fan of a convex polygon of `corners` corners: (0, i, i+1) for i = 1 … corners−2,
/// each wound like the polygon. `triangles` is cleared first (so a caller can reuse it).
void fan_triangles(int corners, std::vector<PolygonTriangle>& triangles);

/// The triangles of the polygon `corners` (3D positions, in order), into `triangles`
/// (cleared first): a fan when the polygon is convex in the plane it faces, else its ears
/// cut off one by one (ear clipping), so that no triangle lies outside it and none covers
/// another. Either way the triangles keep the polygon's winding and their areas add up to
/// the polygon's. A polygon with no area, or one that crosses itself so that no ear is
/// left, is fanned.
void triangulate_polygon(std::span<const glm::vec3> corners, std::vector<PolygonTriangle>& triangles);

}  // namespace motor
