#include "motor/projection.hpp"

#include <cmath>
#include <string>

#include <glm/trigonometric.hpp>

#include "motor/error.hpp"

namespace motor {

namespace {

void check_depth_range(const char* what, float aspect, float near, float far) {
    if (!std::isfinite(aspect) || !(aspect > 0.0f))
        throw Error("", std::string(what) + ": the aspect ratio must be positive");
    if (!std::isfinite(near) || !std::isfinite(far) || !(near > 0.0f) || !(far > near))
        throw Error("", std::string(what) + ": need 0 < near < far, got near " + std::to_string(near) +
                            ", far " + std::to_string(far));
}

}  // namespace

Projection perspective_fov(float fovy_degrees, float aspect, float near, float far) {
    if (!std::isfinite(fovy_degrees) || !(fovy_degrees > 0.0f) || !(fovy_degrees < 180.0f))
        throw Error("", "perspective: the field of view must be between 0 and 180 degrees, got " +
                            std::to_string(fovy_degrees));
    check_depth_range("perspective", aspect, near, far);
    Projection p;
    p.kind = ProjectionKind::perspective;
    // [focal]
    // BEGIN SOLUTION chapter-03
    p.focal = 1.0f / std::tan(glm::radians(fovy_degrees) * 0.5f);
    // END SOLUTION
    // [focal]
    p.aspect = aspect;
    p.near = near;
    p.far = far;
    return p;
}

Projection orthographic(float half_height, float aspect, float near, float far) {
    if (!std::isfinite(half_height) || !(half_height > 0.0f))
        throw Error("", "orthographic: the half height must be positive");
    check_depth_range("orthographic", aspect, near, far);
    Projection p;
    p.kind = ProjectionKind::orthographic;
    p.half_height = half_height;
    p.aspect = aspect;
    p.near = near;
    p.far = far;
    return p;
}

glm::mat4 projection_matrix(const Projection& p) {
    // BEGIN SOLUTION chapter-03
    glm::mat4 m(0.0f);  // m[column][row]
    const float depth = p.far - p.near;
    // [projection_matrix]
    if (p.kind == ProjectionKind::perspective) {
        m[0][0] = p.focal / p.aspect;
        m[1][1] = p.focal;
        m[2][2] = -(p.far + p.near) / depth;
        m[2][3] = -1.0f;  // w = −z: the divide by −z of x' = x·f/−z
        m[3][2] = -2.0f * p.far * p.near / depth;
    } else {
        m[0][0] = 1.0f / (p.half_height * p.aspect);
        m[1][1] = 1.0f / p.half_height;
        m[2][2] = -2.0f / depth;
        m[3][2] = -(p.far + p.near) / depth;
        m[3][3] = 1.0f;  // w = 1: nothing to divide
    }
    // [projection_matrix]
    return m;
    // END SOLUTION
}

// [project_point]
glm::vec2 project_point(const glm::vec3& c, float focal) {
    // BEGIN SOLUTION chapter-03
    return {c.x * focal / -c.z, c.y * focal / -c.z};
    // END SOLUTION
}
// [project_point]

namespace {

/// One of the two planes of the view volume that clipping must respect before the divide.
/// For a perspective projection whose near and far distances are known it carries them
/// (`exact`), so that distance() can measure a far-off point from w, which is exact.
struct Plane {
    enum Side { near, far };
    Side side;
    bool exact = false;   ///< near_w and far_w are known
    double near_w = 0.0;  ///< the near plane as a value of w (perspective: w = −z = near)
    double far_w = 0.0;   ///< the far plane as a value of w
    Plane(Side s) : side(s) {}  // NOLINT: a Side is the plane with nothing more known
    Plane(Side s, double near_distance, double far_distance)
        : side(s), exact(true), near_w(near_distance), far_w(far_distance) {}
    bool operator==(Side s) const { return side == s; }
};

/// How far from the planes' own scale a point must be before z + w loses them: z is a float
/// of the size of w, so z + w is off by up to |w|·2^-24, which at |w| = 2^12·near is 2^-12 of
/// the near plane's distance; beyond that the near plane is measured from w.
constexpr double far_off = 4096.0;

/// Signed distance (up to a positive factor) of a clip-space point to a plane, positive
/// inside. Double precision: the sum of two floats cannot overflow there, and its sign is
/// the sign of the exact sum, so every test below agrees with exact arithmetic.
/// A point far off in a perspective view whose planes are known is measured from w instead,
/// scaled to the same units (exactly z + w and w − z of the projection matrix): the float z
/// of a corner 1e7 away cannot hold a near plane of 0.1, and a ground plane of that extent
/// was clipped away whole. The choice is the point's own, so two triangles sharing an edge
/// still cut it alike, and an ordinary triangle is cut as it always was.
double distance(const glm::vec4& c, const Plane& plane) {
    const double w = c.w, n = plane.near_w, f = plane.far_w;
    if (plane.side == Plane::near) {
        if (plane.exact && std::abs(w) > far_off * n) return (w - n) * (2.0 * f / (f - n));
        return double(c.z) + w;
    }
    if (plane.exact && std::abs(w) > far_off * f) return (f - w) * (2.0 * n / (f - n));
    return w - double(c.z);
}

// [cut]
/// Where the edge from `inside` (distance d_in > 0) to `outside` (d_out < 0) meets the
/// plane. Always computed from the inside end, so a neighbour that walks the shared edge
/// the other way finds the same corner bit for bit.
ClipVertex cut(const ClipVertex& inside, const ClipVertex& outside, double d_in, double d_out,
               const Plane& plane) {
    // BEGIN SOLUTION chapter-03
    const double t = d_in / (d_in - d_out);  // 0 < t < 1
    ClipVertex v;
    for (int k = 0; k < 4; ++k)
        v.clip[k] = static_cast<float>(inside.clip[k] + t * (double(outside.clip[k]) - inside.clip[k]));
    for (int k = 0; k < 3; ++k)
        v.bary[k] = static_cast<float>(inside.bary[k] + t * (double(outside.bary[k]) - inside.bary[k]));
    // The corner is on the plane; rounding must not leave it a hair outside.
    v.clip.z = plane == Plane::near ? -v.clip.w : v.clip.w;
    return v;
    // END SOLUTION
}
// [cut]

/// One Sutherland–Hodgman pass: keeps the part of `in` on the inside of one plane. A corner
/// exactly on the plane is kept as it is; an edge is cut only where it truly crosses, so
/// no corner is ever repeated.
ClippedPolygon clip_against(const ClippedPolygon& in, const Plane& plane) {
    // BEGIN SOLUTION chapter-03
    ClippedPolygon out;
    for (int i = 0; i < in.count; ++i) {
        const ClipVertex& a = in.corners[i];
        const ClipVertex& b = in.corners[(i + 1) % in.count];
        const double da = distance(a.clip, plane), db = distance(b.clip, plane);
        if (da >= 0.0) out.corners[out.count++] = a;
        if (da > 0.0 && db < 0.0) out.corners[out.count++] = cut(a, b, da, db, plane);
        if (da < 0.0 && db > 0.0) out.corners[out.count++] = cut(b, a, db, da, plane);
    }
    return out;
    // END SOLUTION
}

bool finite(const glm::vec4& c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
}

bool inside_depth_range(const glm::vec4& c) {
    return c.z >= -c.w && c.z <= c.w && c.w >= min_clip_w;
}

/// clip_triangle() against the two planes given.
ClippedPolygon clip_by(const std::array<glm::vec4, 3>& clip, const Plane& near_plane, const Plane& far_plane) {
    ClippedPolygon polygon;
    for (const glm::vec4& c : clip)
        if (!finite(c)) return polygon;  // nothing from a corner that is not a number
    polygon.count = 3;
    polygon.corners[0] = {clip[0], {1, 0, 0}};
    polygon.corners[1] = {clip[1], {0, 1, 0}};
    polygon.corners[2] = {clip[2], {0, 0, 1}};
    // The common case, every corner inside both planes, costs a few comparisons a corner.
    if (inside_depth_range(clip[0]) && inside_depth_range(clip[1]) && inside_depth_range(clip[2]))
        return polygon;
    // [clip_passes]
    polygon = clip_against(polygon, near_plane);
    if (polygon.count < 3) return {};
    polygon = clip_against(polygon, far_plane);
    if (polygon.count < 3) return {};
    // [clip_passes]
    // Inside both planes w ≥ |z| ≥ 0; w near 0 survives only at the line z = w = 0, which no
    // projection matrix produces and where the divide would be 0/0.
    for (int k = 0; k < polygon.count; ++k)
        if (!(polygon.corners[k].clip.w >= min_clip_w)) return {};
    return polygon;
}

}  // namespace

ClippedPolygon clip_triangle(const std::array<glm::vec4, 3>& clip) {
    return clip_by(clip, Plane::near, Plane::far);
}

ClippedPolygon clip_triangle(const std::array<glm::vec4, 3>& clip, const Projection& projection) {
    if (projection.kind != ProjectionKind::perspective) return clip_triangle(clip);
    const double n = projection.near, f = projection.far;
    return clip_by(clip, Plane(Plane::near, n, f), Plane(Plane::far, n, f));
}

bool in_view_volume(const glm::vec4& c) {
    return c.w > 0.0f && c.x >= -c.w && c.x <= c.w && c.y >= -c.w && c.y <= c.w && c.z >= -c.w &&
           c.z <= c.w;
}

}  // namespace motor
