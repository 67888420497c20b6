// Divide-and-conquer ray tracing (Mora 2011) through VBHH13's task pool (docs/algorithms.md
// section 10; render/gpu_dacrt.cpp). Compiled after trace_common.glsl (the rays, the triangles,
// the CPU's slab and watertight triangle tests and tie rule) and task_pool.glsl.
//
// No structure is stored: a task is a cell of space with the rays that cross it and the
// triangles that overlap it. A SPLIT task halves its cell at the middle of its longest axis and
// sends each ray and triangle to the halves it meets (both, when it meets both), in chunks of
// CHUNK rays and triangles that any workgroups take at once; the workgroup finishing the last
// chunk pushes the halves that still hold rays and triangles. A cell where testing every pair
// costs about what splitting it would (nr nt <= LEAF_FACTOR (nr + nt)), or that stopped
// shrinking, is a LEAF task: its ray-triangle pairs in tiles of CHUNK pairs.
//
// Cells are traced at once, not nearest first, so a ray's closest hit is a minimum over leaves:
// an atomicMin of t's bits per ray (t >= 0 orders as its bits do), and each candidate not beaten
// at that moment is logged (ray, prim, t). RESOLVE then takes per ray the smallest primitive
// logged at the final t (the CPU's tie rule) and STORE recomputes its barycentrics. A split
// tests a ray against the halves only up to its closest hit so far, so cells behind found hits
// lose their rays.

#define PER 16
#define CHUNK (WG * PER)
#define LEAF_FACTOR 16.0  // llvmpipe and the default scene: 8 was 1.4x slower, 32 1.1x
#define MAX_DEPTH 64u
#define MAX_STALE 3u  // levels in a row where neither count fell: the cell is a leaf
const uint PHASE_SPLIT = 0u, PHASE_LEAF = 1u;
const uint NO_SIDE = 0xffffu;

struct Cell {  // a task record's payload
    float lo[3];
    float hi[3];
    uint rays, nr;                // ray ids at ray_ids[rays, rays + nr)
    uint tris, nt;                // triangle ids at tri_ids[tris, tris + nt)
    uint depth, stale;
    uint child_rays, child_tris;  // SPLIT: the halves' storage, 2 nr and 2 nt slots
    uint cursor[4];               // SPLIT: rays left, right, triangles left, right written
};

layout(std430, binding = 2) coherent buffer Cells { Cell cell[]; };
layout(std430, binding = 3) coherent buffer RayIds { uint ray_ids[]; };
layout(std430, binding = 4) coherent buffer TriIds { uint tri_ids[]; };
layout(std430, binding = 7) coherent buffer Best { uvec2 best[]; };  // per ray: t bits, prim
layout(std430, binding = 8) coherent buffer Globals {
    uint ray_next, tri_next, log_next, mem_overflow;
    uint tests[4];     // ray-cell and ray-triangle tests, 64 bits each (low, high word)
    uvec4 hit_log[];   // ray, prim, t bits, 0
};
layout(std430, binding = 12) coherent buffer RayCounts { uvec2 ray_counts[]; };  // u_count_rays

uniform uint u_first, u_rays;  // the batch: rays [u_first, u_first + u_rays)
uniform uint u_tris;           // the scene's triangles
uniform uint u_ray_capacity, u_tri_capacity, u_log_capacity;
uniform vec3 u_lo, u_hi;       // the scene's box
uniform bool u_count_rays;     // per-ray test counts too (the heatmaps)

// t's bits as the minimum orders them (-0 as +0).
uint t_bits(float t) { return t == 0.0 ? 0u : floatBitsToUint(t); }

#ifdef PASS_FILL
// The root's ids and every batch ray's empty hit.
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i < u_rays) {
        ray_ids[i] = u_first + i;
        best[u_first + i] = uvec2(0x7f800000u, POOL_INVALID);
        if (u_count_rays) ray_counts[u_first + i] = uvec2(0u);
    }
    if (i < u_tris) tri_ids[i] = i;
}
#endif

bool is_leaf(Cell c) {
    return c.depth >= MAX_DEPTH || c.stale >= MAX_STALE ||
           float(c.nr) * float(c.nt) <= LEAF_FACTOR * (float(c.nr) + float(c.nt));
}

// A leaf's tiles: `width` triangles (a power of two up to CHUNK) by CHUNK / width rays.
uint tile_width(uint nt) { return min(1u << uint(findMSB(max(nt, 1u) - 1u) + 1), uint(CHUNK)); }
uint leaf_chunks(Cell c) {
    const uint w = tile_width(c.nt);
    return ((c.nr + CHUNK / w - 1u) / (CHUNK / w)) * ((c.nt + w - 1u) / w);
}

// Pushes the cell's task (invocation 0): a LEAF, or a SPLIT with its halves' storage. On a full
// record or id buffer the overflow is flagged and the batch is redone larger.
void push_cell(Cell c) {
    const bool leaf = is_leaf(c);
    if (!leaf) {
        if (atomicAdd(mem_overflow, 0u) != 0u) return;
        c.child_rays = atomicAdd(ray_next, 2u * c.nr);
        c.child_tris = atomicAdd(tri_next, 2u * c.nt);
        if (c.child_rays > u_ray_capacity - 2u * c.nr || c.child_tris > u_tri_capacity - 2u * c.nt) {
            atomicExchange(mem_overflow, 1u);
            return;
        }
        for (uint k = 0u; k < 4u; ++k) c.cursor[k] = 0u;
    }
    const uint rec = pool_reserve();
    if (rec == POOL_INVALID) return;
    cell[rec] = c;
    pool_publish(rec, leaf ? PHASE_LEAF : PHASE_SPLIT,
                 leaf ? leaf_chunks(c) : (c.nr + c.nt + CHUNK - 1u) / CHUNK);
}

#ifdef PASS_INIT
// The root: the scene's box, the batch's rays, every triangle.
void main() {
    if (gl_LocalInvocationIndex != 0u) return;
    Cell c;
    for (int a = 0; a < 3; ++a) {
        c.lo[a] = u_lo[a];
        c.hi[a] = u_hi[a];
    }
    c.rays = 0u;
    c.nr = u_rays;
    c.tris = 0u;
    c.nt = u_tris;
    c.depth = 0u;
    c.stale = 0u;
    c.child_rays = 0u;
    c.child_tris = 0u;
    for (uint k = 0u; k < 4u; ++k) c.cursor[k] = 0u;
    ray_next = u_rays;
    tri_next = u_tris;
    push_cell(c);
}
#endif

#ifdef PASS_WORKERS

shared uint s_count[4], s_base[4];

// An invocation's tests of one kind into the 64-bit total (no barrier: a chunk's own cost).
void add_tests(uint which, uint v) {
    if (v == 0u) return;
    const uint old = atomicAdd(tests[2u * which], v);
    if (old + v < old) atomicAdd(tests[2u * which + 1u], 1u);
}

int longest_axis(Cell c) {
    const vec3 d = vec3(c.hi[0] - c.lo[0], c.hi[1] - c.lo[1], c.hi[2] - c.lo[2]);
    return (d.x >= d.y && d.x >= d.z) ? 0 : (d.y >= d.z ? 1 : 2);
}

// A chunk of a SPLIT: its rays and triangles to the halves they meet, then (the last chunk) the
// halves' tasks.
void split_chunk(uint rec, uint chunk) {
    const Cell c = cell[rec];
    const uint t = gl_LocalInvocationIndex;
    const int axis = longest_axis(c);
    const float mid = 0.5 * (c.lo[axis] + c.hi[axis]);
    vec3 llo = vec3(c.lo[0], c.lo[1], c.lo[2]), rhi = vec3(c.hi[0], c.hi[1], c.hi[2]);
    vec3 lhi = rhi, rlo = llo;
    lhi[axis] = mid;
    rlo[axis] = mid;
    if (t < 4u) s_count[t] = 0u;
    barrier();
    uint id[PER], pos[PER];
    uint box_tests = 0u;
    for (uint k = 0u; k < PER; ++k) {
        const uint i = chunk * CHUNK + k * WG + t;
        pos[k] = POOL_INVALID;
        id[k] = POOL_INVALID;
        if (i >= c.nr + c.nt) continue;
        bool in_l, in_r;
        uint side0;
        if (i < c.nr) {
            const uint r = ray_ids[c.rays + i];
            id[k] = r;
            load_ray(r);
            const float hi = min(g_tmax, uintBitsToFloat(best[r].x));
            float t_in, t_out;
            in_l = box_interval(llo, lhi, g_tmin, hi, t_in, t_out);
            in_r = box_interval(rlo, rhi, g_tmin, hi, t_in, t_out);
            box_tests += 2u;
            if (u_count_rays) atomicAdd(ray_counts[r].x, 2u);
            side0 = 0u;
        } else {
            const uint p = tri_ids[c.tris + i - c.nr];
            id[k] = p;
            const vec3 a = vertex(p, 0), b = vertex(p, 1), v = vertex(p, 2);
            const vec3 tlo = min(a, min(b, v)), thi = max(a, max(b, v));
            in_l = all(lessThanEqual(tlo, lhi)) && all(greaterThanEqual(thi, llo));
            in_r = all(lessThanEqual(tlo, rhi)) && all(greaterThanEqual(thi, rlo));
            side0 = 2u;
        }
        const uint l = in_l ? atomicAdd(s_count[side0], 1u) : NO_SIDE;
        const uint r = in_r ? atomicAdd(s_count[side0 + 1u], 1u) : NO_SIDE;
        pos[k] = l | r << 16;
    }
    barrier();
    if (t < 4u) s_base[t] = atomicAdd(cell[rec].cursor[t], s_count[t]);
    barrier();
    for (uint k = 0u; k < PER; ++k) {
        if (pos[k] == POOL_INVALID) continue;
        const uint i = chunk * CHUNK + k * WG + t;
        const uint l = pos[k] & 0xffffu, r = pos[k] >> 16;
        if (i < c.nr) {
            if (l != NO_SIDE) ray_ids[c.child_rays + s_base[0] + l] = id[k];
            if (r != NO_SIDE) ray_ids[c.child_rays + c.nr + s_base[1] + r] = id[k];
        } else {
            if (l != NO_SIDE) tri_ids[c.child_tris + s_base[2] + l] = id[k];
            if (r != NO_SIDE) tri_ids[c.child_tris + c.nt + s_base[3] + r] = id[k];
        }
    }
    add_tests(0u, box_tests);
    if (!pool_last_chunk(rec)) return;
    if (t != 0u) return;
    for (uint side = 0u; side < 2u; ++side) {
        Cell h;
        for (int a = 0; a < 3; ++a) {
            h.lo[a] = side == 0u ? llo[a] : rlo[a];
            h.hi[a] = side == 0u ? lhi[a] : rhi[a];
        }
        h.rays = c.child_rays + side * c.nr;
        h.nr = atomicAdd(cell[rec].cursor[side], 0u);
        h.tris = c.child_tris + side * c.nt;
        h.nt = atomicAdd(cell[rec].cursor[2u + side], 0u);
        h.depth = c.depth + 1u;
        h.stale = h.nr == c.nr && h.nt == c.nt ? c.stale + 1u : 0u;
        h.child_rays = 0u;
        h.child_tris = 0u;
        for (uint k = 0u; k < 4u; ++k) h.cursor[k] = 0u;
        if (h.nr > 0u && h.nt > 0u) push_cell(h);
    }
    pool_retire();
}

// A tile of a LEAF's ray-triangle pairs: each hit that is not beaten yet lowers the ray's
// closest t and is logged.
void leaf_chunk(uint rec, uint chunk) {
    const Cell c = cell[rec];
    const uint t = gl_LocalInvocationIndex;
    const uint w = tile_width(c.nt), tiles_across = (c.nt + w - 1u) / w;
    const uint r0 = (chunk / tiles_across) * (CHUNK / w), p0 = (chunk % tiles_across) * w;
    uint tri_tests = 0u;
    for (uint k = 0u; k < PER; ++k) {
        const uint j = k * WG + t;
        const uint ri = r0 + j / w, pi = p0 + j % w;
        if (ri >= c.nr || pi >= c.nt) continue;
        const uint r = ray_ids[c.rays + ri], prim = tri_ids[c.tris + pi];
        load_ray(r);
        ++tri_tests;
        if (u_count_rays) atomicAdd(ray_counts[r].y, 1u);
        float th, u, v;
        if (!triangle(prim, g_tmin, min(g_tmax, uintBitsToFloat(best[r].x)), th, u, v)) continue;
        const uint bits = t_bits(th);
        if (bits > atomicMin(best[r].x, bits)) continue;
        const uint at = atomicAdd(log_next, 1u);
        if (at < u_log_capacity)
            hit_log[at] = uvec4(r, prim, bits, 0u);
        else
            atomicExchange(mem_overflow, 1u);
    }
    add_tests(1u, tri_tests);
    if (pool_last_chunk(rec) && t == 0u) pool_retire();
}

void run_task(uint rec, uint chunk, uint phase) {
    if (phase == PHASE_SPLIT)
        split_chunk(rec, chunk);
    else
        leaf_chunk(rec, chunk);
}

void main() { pool_main(); }

#endif

#ifdef PASS_RESOLVE
// Per logged candidate at its ray's final t: the smallest primitive wins (the CPU's tie rule).
uniform uint u_logged;
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= u_logged) return;
    const uvec4 e = hit_log[i];
    if (e.z == best[e.x].x) atomicMin(best[e.x].y, e.y);
}
#endif

#ifdef PASS_STORE
// The batch's hits as the tracers store them: t, u, v of the winning primitive, recomputed.
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= u_rays) return;
    const uint r = u_first + i;
    const uint prim = best[r].y;
    float t = uintBitsToFloat(0x7f800000u), u = 0.0, v = 0.0;
    uint stored = POOL_INVALID;
    if (prim != POOL_INVALID) {
        load_ray(r);
        stored = triangle(prim, g_tmin, g_tmax, t, u, v) ? prim : 0xfffffffeu;
    }
    hits[r] = uvec4(floatBitsToUint(t), floatBitsToUint(u), floatBitsToUint(v), stored);
}
#endif
