// The ray tracing compute kernels' shared part (render/gpu_tracer.cpp puts "#version 450" and the
// kernel's defines before it and a kernel after it): the buffers, and the CPU's slab test
// (core/geometry/ray.h) and watertight triangle test with its tie rule (core/geometry/triangle.h),
// operation for operation, `precise` so that no compiler fuses a multiply and an add. The CPU
// computes each ray's constants (1/d, the shear) so both sides start from the same floats.

layout(local_size_x = 64) in;

struct GpuRay {
    vec4 org_tmin;   // origin, tmin
    vec4 dir_tmax;   // direction, tmax
    vec4 inv_flags;  // 1/d (RayBoxPrecomp), w: bits kx | ky << 2 | kz << 4 | neg xyz << 6 | precise << 9
    vec4 shear;      // sx, sy, sz (WatertightRay)
};

layout(std430, binding = 0) readonly buffer Rays { GpuRay rays[]; };
layout(std430, binding = 1) readonly buffer Tris { float tri[]; };  // v0, v1, v2: 9 floats each
layout(std430, binding = 5) writeonly buffer Hits { uvec4 hits[]; };  // t, u, v bits, prim
layout(std430, binding = 6) writeonly buffer Counts { uvec2 counts[]; };  // box, prim tests

uniform uint u_count;       // rays in this dispatch
uniform bool u_any;         // any hit instead of closest
uniform float u_far_scale;  // kSlabFarScale (core/geometry/slab_scale.h), passed bit-exact

const uint kInvalid = 0xffffffffu;
const uint kMaxSteps = 60000u;  // under llvmpipe's 65,535 loop iterations: a cut loop is reported

// The ray being traced.
vec3 g_org, g_dir, g_inv;
float g_tmin, g_tmax;
int g_kx, g_ky, g_kz;
bool g_neg[3];
bool g_precise;
float g_sx, g_sy, g_sz;
uint g_box_tests = 0u, g_prim_tests = 0u;
bool g_overflow = false;  // a kernel's stack was full: the ray is reported, never cut short
// A loop of the traversal ended before its condition did: llvmpipe ends a shader loop silently
// after 65,535 iterations (ENVIRONMENT.md), which could end a traversal early with a wrong hit.
// Every loop whose end is not fixed at compile time checks its own exit and sets this; the ray
// is then reported as unfinished. (Loops of a constant trip count are unrolled.)
bool g_cut = false;

// The closest hit so far.
float g_t;
float g_u = 0.0, g_v = 0.0;
uint g_prim = kInvalid;

void load_ray(uint i) {
    g_box_tests = 0u;
    g_prim_tests = 0u;
    g_overflow = false;
    g_cut = false;
    g_u = 0.0;
    g_v = 0.0;
    g_prim = kInvalid;
    const GpuRay r = rays[i];
    g_org = r.org_tmin.xyz;
    g_tmin = r.org_tmin.w;
    g_dir = r.dir_tmax.xyz;
    g_tmax = r.dir_tmax.w;
    g_inv = r.inv_flags.xyz;
    const uint f = floatBitsToUint(r.inv_flags.w);
    g_kx = int(f & 3u);
    g_ky = int((f >> 2) & 3u);
    g_kz = int((f >> 4) & 3u);
    g_neg[0] = ((f >> 6) & 1u) != 0u;
    g_neg[1] = ((f >> 7) & 1u) != 0u;
    g_neg[2] = ((f >> 8) & 1u) != 0u;
    g_precise = ((f >> 9) & 1u) != 0u;
    g_sx = r.shear.x;
    g_sy = r.shear.y;
    g_sz = r.shear.z;
    g_t = g_tmax;
}

// intersect_box: the clipped interval [t_enter, t_exit]; NaNs are absorbed by the comparisons'
// order.
bool box_interval(vec3 bmin, vec3 bmax, float lo, float hi, out float t_enter, out float t_exit) {
    precise float t0 = lo;
    precise float t1 = hi;
    for (int a = 0; a < 3; ++a) {
        const float nb = g_neg[a] ? bmax[a] : bmin[a];
        const float fb = g_neg[a] ? bmin[a] : bmax[a];
        precise float tn = (nb - g_org[a]) * g_inv[a];
        precise float tf = ((fb - g_org[a]) * g_inv[a]) * u_far_scale;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
    }
    ++g_box_tests;
    t_enter = t0;
    t_exit = t1;
    return t0 <= t1;
}

bool box_test(vec3 bmin, vec3 bmax, float lo, float hi, out float t_enter) {
    float t_exit;
    return box_interval(bmin, bmax, lo, hi, t_enter, t_exit);
}

float cull_distance() { return g_t * u_far_scale; }

vec3 vertex(uint prim, int k) {
    const uint b = prim * 9u + uint(k) * 3u;
    return vec3(tri[b], tri[b + 1u], tri[b + 2u]);
}

// intersect_triangle_double: the whole test in double, for rays whose shear is subnormal.
bool triangle_double(uint prim, float lo, float hi, out float t, out float u, out float v) {
    const dvec3 o = dvec3(g_org);
    const dvec3 a = dvec3(vertex(prim, 0)) - o, b = dvec3(vertex(prim, 1)) - o,
                c = dvec3(vertex(prim, 2)) - o;
    const double dsx = double(g_dir[g_kx]) / double(g_dir[g_kz]);
    const double dsy = double(g_dir[g_ky]) / double(g_dir[g_kz]);
    const double dsz = 1.0lf / double(g_dir[g_kz]);
    const double ax = a[g_kx] - dsx * a[g_kz], ay = a[g_ky] - dsy * a[g_kz];
    const double bx = b[g_kx] - dsx * b[g_kz], by = b[g_ky] - dsy * b[g_kz];
    const double cx = c[g_kx] - dsx * c[g_kz], cy = c[g_ky] - dsy * c[g_kz];
    const double du = cx * by - cy * bx, dv = ax * cy - ay * cx, dw = bx * ay - by * ax;
    t = 0.0;
    u = 0.0;
    v = 0.0;
    if ((du < 0.0lf || dv < 0.0lf || dw < 0.0lf) && (du > 0.0lf || dv > 0.0lf || dw > 0.0lf))
        return false;
    const double det = du + dv + dw;
    if (det == 0.0lf) return false;
    const double t_scaled = dsz * (du * a[g_kz] + dv * b[g_kz] + dw * c[g_kz]);
    t = float(t_scaled / det);
    if (!(t >= lo) || !(t <= hi)) return false;
    u = float(dv / det);
    v = float(dw / det);
    return true;
}

// intersect_triangle: watertight (Woop, Benthin and Wald 2013), edge functions of exactly 0
// redone in double, two-sided; t decided on the rounded float itself, as on the CPU.
bool triangle(uint prim, float lo, float hi, out float t, out float u_out, out float v_out) {
    ++g_prim_tests;
    if (g_precise) return triangle_double(prim, lo, hi, t, u_out, v_out);
    t = 0.0;
    u_out = 0.0;
    v_out = 0.0;
    precise vec3 a = vertex(prim, 0) - g_org;
    precise vec3 b = vertex(prim, 1) - g_org;
    precise vec3 c = vertex(prim, 2) - g_org;
    precise float ax = a[g_kx] - g_sx * a[g_kz];
    precise float ay = a[g_ky] - g_sy * a[g_kz];
    precise float bx = b[g_kx] - g_sx * b[g_kz];
    precise float by = b[g_ky] - g_sy * b[g_kz];
    precise float cx = c[g_kx] - g_sx * c[g_kz];
    precise float cy = c[g_ky] - g_sy * c[g_kz];
    precise float u = cx * by - cy * bx;
    precise float v = ax * cy - ay * cx;
    precise float w = bx * ay - by * ax;
    if (u == 0.0 || v == 0.0 || w == 0.0) {
        u = float(double(cx) * double(by) - double(cy) * double(bx));
        v = float(double(ax) * double(cy) - double(ay) * double(cx));
        w = float(double(bx) * double(ay) - double(by) * double(ax));
    }
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
    precise float det = u + v + w;
    if (det == 0.0) return false;
    precise float az = g_sz * a[g_kz];
    precise float bz = g_sz * b[g_kz];
    precise float cz = g_sz * c[g_kz];
    precise float t_scaled = u * az + v * bz + w * cz;
    const bool flip = det < 0.0;
    if (flip) {
        det = -det;
        t_scaled = -t_scaled;
    }
    precise float lo_s = lo * det * (1.0 - 1e-6) - 1e-30;
    precise float hi_s = hi * det * (1.0 + 1e-6);
    if (!(t_scaled >= lo_s) || !(t_scaled <= hi_s)) return false;
    precise float inv_det = 1.0 / det;
    precise float tt = t_scaled * inv_det;
    if (!(tt >= lo) || !(tt <= hi)) return false;
    const float sign = flip ? -1.0 : 1.0;
    t = tt;
    u_out = sign * v * inv_det;
    v_out = sign * w * inv_det;
    return true;
}

// The CPU's tie rule (closer()): the smaller t, on equal t the smaller primitive id.
bool closer(float t, uint prim) { return t < g_t || (t == g_t && prim < g_prim); }

// Tests one primitive against the closest hit so far (any hit: against [tmin, tmax]); returns
// true when an any-hit query is answered.
bool test_prim(uint prim) {
    float t, u, v;
    if (u_any) {
        if (triangle(prim, g_tmin, g_tmax, t, u, v)) {
            g_t = t;
            g_u = u;
            g_v = v;
            g_prim = prim;
            return true;
        }
        return false;
    }
    if (triangle(prim, g_tmin, g_t, t, u, v) && closer(t, prim)) {
        g_t = t;
        g_u = u;
        g_v = v;
        g_prim = prim;
    }
    return false;
}

// The result of ray i; `finished` false when the loop budget ran out or the stack overflowed
// (the ray is marked, not silently dropped: prim 0xfffffffe or 0xfffffffd).
void store(uint i, bool finished) {
    const uint prim = g_overflow ? 0xfffffffdu : finished ? g_prim : 0xfffffffeu;
    const bool hit = prim != kInvalid && finished && !g_overflow;
    hits[i] = uvec4(floatBitsToUint(hit ? g_t : uintBitsToFloat(0x7f800000u)),
                    floatBitsToUint(hit ? g_u : 0.0), floatBitsToUint(hit ? g_v : 0.0), prim);
    counts[i] = uvec2(g_box_tests, g_prim_tests);
}

// The kernel's traversal of the loaded ray (defined after this file); false when it could not
// finish (its step budget or its stack).
bool traverse();

uniform uint u_two;  // 2, the probe's trip count: unknown to the compiler, so the loop stays

// Whether llvmpipe's loop budget is still there. It is one count per invocation (per SIMD vector)
// over all its loops, and the loop that exhausts it ends as if its condition had, possibly
// without any exit check noticing (a traversal then returns "finished" with a wrong hit); every
// later loop runs once. So a loop of two steps after each ray says whether the budget ran out
// while that ray was traced. (Elsewhere loops have no budget and this is always true.)
bool budget_left() {
    uint k = 0u;
    for (uint j = 0u; j < u_two; ++j) k = k * 3u + 1u;  // no closed form: 0, 1, 4
    return k == 4u;
}

#if defined(NO_RAY_MAIN)

// The including program has its own main() (gpu_dacrt.glsl: the rays through a task pool).

#elif !defined(PERSISTENT)

// One invocation per ray, in the order of the ray array (rows of the image, or 8 x 8 tiles).
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    load_ray(i);
    const bool finished = traverse();
    store(i, finished && !g_cut && budget_left());
}

#else

// Persistent threads (Aila & Laine 2009, section 3): a fixed set of invocations fetching the rays
// of the pool from a global counter until it is empty, a batch of consecutive rays per subgroup
// (their warp) where ballots exist (one atomic per batch; its lanes take the rays in lane order),
// else one ray per atomic. An invocation never waits for another (no barrier, no spin), so it
// cannot hang where workgroups do not run at once. u_count: the rays in the pool; pool_rays:
// their indices into the ray array.
layout(std430, binding = 8) buffer Pool {
    uint pool_next;
    uint pool_rays[];
};

uint fetch() {
#if defined(GL_ARB_shader_ballot) && defined(GL_ARB_gpu_shader_int64)
    const uvec2 lanes = unpackUint2x32(ballotARB(true));
    const uvec2 before = lanes & unpackUint2x32(gl_SubGroupLtMaskARB);
    const uint rank = uint(bitCount(before.x) + bitCount(before.y));
    uint base = 0u;
    if (rank == 0u) base = atomicAdd(pool_next, uint(bitCount(lanes.x) + bitCount(lanes.y)));
    return readFirstInvocationARB(base) + rank;
#else
    return atomicAdd(pool_next, 1u);
#endif
}

void main() {
    for (;;) {
        const uint k = fetch();
        if (k >= u_count) return;
        const uint i = pool_rays[k];
        load_ray(i);
        const bool finished = traverse();
        const bool budget = budget_left();
        store(i, finished && !g_cut && budget);
        if (!budget) return;  // the ray is marked cut; the next round traces it afresh
    }
}

#endif
