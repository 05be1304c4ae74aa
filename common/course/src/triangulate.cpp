#include "motor/triangulate.hpp"

#include <cmath>
#include <cstddef>

#include "motor/error.hpp"

namespace motor {

// [fan]
void fan_triangles(int corners, std::vector<PolygonTriangle>& triangles) {
    // BEGIN SOLUTION chapter-01
    // The polygon c0 c1 ... c(n-1) becomes the n-2 triangles (c0, ci, ci+1): a fan around
    // its first corner, each triangle wound like the polygon.
    triangles.clear();
    for (int i = 1; i + 1 < corners; ++i) triangles.push_back({0, i, i + 1});
    // END SOLUTION
}
// [fan]

namespace {

// [ear_clip]
// The polygon in the plane it faces, as 2D points: the axis its Newell normal leans on most
// is dropped. `orientation` is +1 or -1, the sign of the 2D winding, so that "convex" means
// the same for either winding.
struct Polygon2 {
    std::vector<std::array<double, 2>> p;
    double orientation = 0;  // 0: no area at all (every corner on one line)
};

Polygon2 project_polygon(std::span<const glm::vec3> corners) {
    const std::size_t n = corners.size();
    std::array<double, 3> normal{};
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 a = corners[i], b = corners[(i + 1) % n];
        normal[0] += (double(a.y) - b.y) * (double(a.z) + b.z);
        normal[1] += (double(a.z) - b.z) * (double(a.x) + b.x);
        normal[2] += (double(a.x) - b.x) * (double(a.y) + b.y);
    }
    const std::size_t drop = std::abs(normal[0]) > std::abs(normal[1])
                                 ? (std::abs(normal[0]) > std::abs(normal[2]) ? 0 : 2)
                                 : (std::abs(normal[1]) > std::abs(normal[2]) ? 1 : 2);
    Polygon2 polygon;
    for (const glm::vec3& a : corners) {
        const double xyz[3] = {a.x, a.y, a.z};
        polygon.p.push_back({xyz[(drop + 1) % 3], xyz[(drop + 2) % 3]});
    }
    polygon.orientation = normal[drop] > 0 ? 1.0 : normal[drop] < 0 ? -1.0 : 0.0;
    return polygon;
}

// Twice the signed area of the 2D triangle (a, b, c), times the polygon's orientation:
// > 0 where the turn a → b → c goes the polygon's way.
double turn(const Polygon2& polygon, int a, int b, int c) {
    const auto& p = polygon.p;
    return polygon.orientation * ((p[b][0] - p[a][0]) * (p[c][1] - p[a][1]) -
                                  (p[b][1] - p[a][1]) * (p[c][0] - p[a][0]));
}

bool is_convex(const Polygon2& polygon) {
    const int n = static_cast<int>(polygon.p.size());
    for (int i = 0; i < n; ++i)
        if (turn(polygon, (i + n - 1) % n, i, (i + 1) % n) < 0) return false;
    return true;
}

// Ear clipping: a corner whose turn goes the polygon's way and whose triangle with its two
// neighbours holds no other remaining corner is cut off, until three are left. A fan would
// put triangles outside such a polygon and cover parts of it twice. False when no ear is
// left (the polygon crosses itself).
bool clip_ears(const Polygon2& polygon, std::vector<PolygonTriangle>& triangles) {
    std::vector<int> left(polygon.p.size());
    for (std::size_t i = 0; i < left.size(); ++i) left[i] = static_cast<int>(i);
    triangles.clear();
    while (left.size() > 3) {
        const std::size_t m = left.size();
        bool cut = false;
        for (std::size_t k = 0; k < m && !cut; ++k) {
            const int a = left[(k + m - 1) % m], b = left[k], c = left[(k + 1) % m];
            if (!(turn(polygon, a, b, c) > 0)) continue;
            bool empty = true;
            for (int q : left)
                if (q != a && q != b && q != c && turn(polygon, a, b, q) >= 0 &&
                    turn(polygon, b, c, q) >= 0 && turn(polygon, c, a, q) >= 0)
                    empty = false;
            if (!empty) continue;
            triangles.push_back({a, b, c});
            left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
            cut = true;
        }
        if (!cut) return false;
    }
    triangles.push_back({left[0], left[1], left[2]});
    return true;
}
// [ear_clip]

}  // namespace

void triangulate_polygon(std::span<const glm::vec3> corners, std::vector<PolygonTriangle>& triangles) {
    // A triangle is its own fan; the fan is also what chapter 01 teaches for convex polygons,
    // which is what OBJ exporters write.
    const int n = static_cast<int>(corners.size());
    if (n >= 4) {
        const Polygon2 polygon = project_polygon(corners);
        if (polygon.orientation != 0 && !is_convex(polygon) && clip_ears(polygon, triangles)) return;
    }
    fan_triangles(n, triangles);
}

}  // namespace motor
