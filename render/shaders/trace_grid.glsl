// The uniform grid's 3D-DDA kernel (Amanatides & Woo; core/grid/grid_traverse.h), after
// trace_common.glsl: the scene box test, the entry cell from the entry point, then cell by cell
// to the nearest boundary, each cell's references tested, stopping once the closest hit lies
// before the cell's exit. The CPU's per-ray mailbox over every primitive does not fit a GPU
// thread: a ring of the last kMailbox primitives tested catches a triangle met again in the next
// cells, so the hits are the CPU's and the primitive tests at least as many.

layout(std430, binding = 2) readonly buffer CellStart { uint cell_start[]; };
layout(std430, binding = 3) readonly buffer Refs { uint refs[]; };

uniform vec3 u_grid_min;
uniform vec3 u_grid_max;
uniform uvec3 u_grid_res;
uniform vec3 u_cell_size;
uniform vec3 u_inv_cell_size;

const int kMailbox = 8;

float plane(int a, uint k) {
    precise float p = u_grid_min[a] + float(k) * u_cell_size[a];
    return k >= u_grid_res[a] ? u_grid_max[a] : p;
}

uint coord(int a, float p) {
    precise float f = (p - u_grid_min[a]) * u_inv_cell_size[a];
    if (!(f > 0.0)) return 0u;
    const float hi = float(u_grid_res[a] - 1u);
    return f >= hi ? u_grid_res[a] - 1u : uint(f);
}

bool traverse() {
    float t0, t1;
    if (!box_interval(u_grid_min, u_grid_max, g_tmin, u_any ? g_tmax : g_t, t0, t1)) return true;
    uint c[3];
    int step[3];
    float t_next[3];
    precise vec3 p = g_org + t0 * g_dir;
    for (int a = 0; a < 3; ++a) {
        c[a] = coord(a, p[a]);
        if (g_dir[a] > 0.0) {
            step[a] = 1;
            precise float tn = (plane(a, c[a] + 1u) - g_org[a]) * g_inv[a];
            t_next[a] = tn;
        } else if (g_dir[a] < 0.0) {
            step[a] = -1;
            precise float tn = (plane(a, c[a]) - g_org[a]) * g_inv[a];
            t_next[a] = tn;
        } else {
            step[a] = 0;
            t_next[a] = uintBitsToFloat(0x7f800000u);
        }
    }
    uint mailbox[kMailbox];
    for (int m = 0; m < kMailbox; ++m) mailbox[m] = kInvalid;
    int next_slot = 0;
    for (uint s = 0u; s < kMaxSteps; ++s) {
        const int a = t_next[0] <= t_next[1] ? (t_next[0] <= t_next[2] ? 0 : 2)
                                             : (t_next[1] <= t_next[2] ? 1 : 2);
        const float t_out = t1 < t_next[a] ? t1 : t_next[a];
        const uint cell = c[0] + u_grid_res.x * (c[1] + u_grid_res.y * c[2]);
        const uint begin = cell_start[cell], end = cell_start[cell + 1u];
        uint k = begin;
        for (; k < end; ++k) {
            const uint prim = refs[k];
            bool seen = false;
            for (int m = 0; m < kMailbox; ++m) seen = seen || mailbox[m] == prim;
            if (seen) continue;
            mailbox[next_slot] = prim;
            next_slot = (next_slot + 1) % kMailbox;
            if (test_prim(prim)) return true;
        }
        if (k < end) g_cut = true;
        if ((u_any ? g_tmax : g_t) <= t_out) return true;
        if (!(t_out < t1)) return true;
        if (step[a] > 0) {
            if (++c[a] >= u_grid_res[a]) return true;
            precise float tn = (plane(a, c[a] + 1u) - g_org[a]) * g_inv[a];
            t_next[a] = tn;
        } else {
            if (c[a] == 0u) return true;
            --c[a];
            precise float tn = (plane(a, c[a]) - g_org[a]) * g_inv[a];
            t_next[a] = tn;
        }
    }
    return false;
}
