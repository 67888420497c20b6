#include "core/kdtree/kd_clip.h"

#include <cmath>
#include <limits>

namespace accelscope {

namespace {

struct P3 {
    double c[3];
};

// Keeps the part of the polygon with sign * (p[axis] - plane) >= 0. New vertices get the plane
// coordinate exactly, so a polygon clipped to a plane lies on the plane's side without rounding.
int clip_plane(const P3* in, int n, P3* out, int axis, double plane, double sign) {
    int m = 0;
    for (int i = 0; i < n; ++i) {
        const P3& p = in[i];
        const P3& q = in[(i + 1) % n];
        const double dp = sign * (p.c[axis] - plane), dq = sign * (q.c[axis] - plane);
        if (dp >= 0.0) out[m++] = p;
        if ((dp >= 0.0) != (dq >= 0.0) && dp != 0.0 && dq != 0.0) {
            const double t = dp / (dp - dq);
            P3 r;
            for (int a = 0; a < 3; ++a) r.c[a] = p.c[a] + t * (q.c[a] - p.c[a]);
            r.c[axis] = plane;
            out[m++] = r;
        }
    }
    return m;
}

float round_down(double d) {
    float f = static_cast<float>(d);
    if (double(f) > d) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}
float round_up(double d) {
    float f = static_cast<float>(d);
    if (double(f) < d) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

}  // namespace

Aabb clip_triangle_to_box(const Triangle& tri, const Aabb& voxel) {
    // 3 vertices + at most one more per clipping plane.
    P3 a[12], b[12];
    const glm::vec3 v[3] = {tri.v0, tri.v1, tri.v2};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) a[i].c[k] = v[i][k];
    int n = 3;
    P3* cur = a;
    P3* nxt = b;
    for (int axis = 0; axis < 3 && n > 0; ++axis) {
        n = clip_plane(cur, n, nxt, axis, voxel.min[axis], 1.0);
        std::swap(cur, nxt);
        if (n == 0) break;
        n = clip_plane(cur, n, nxt, axis, voxel.max[axis], -1.0);
        std::swap(cur, nxt);
    }
    Aabb box;
    if (n == 0) return box;
    double lo[3] = {cur[0].c[0], cur[0].c[1], cur[0].c[2]};
    double hi[3] = {lo[0], lo[1], lo[2]};
    for (int i = 1; i < n; ++i)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], cur[i].c[k]);
            hi[k] = std::max(hi[k], cur[i].c[k]);
        }
    for (int k = 0; k < 3; ++k) {
        box.min[k] = std::max(round_down(lo[k]), voxel.min[k]);
        box.max[k] = std::min(round_up(hi[k]), voxel.max[k]);
    }
    return box;
}

}  // namespace accelscope
