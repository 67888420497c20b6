#version 430 core
// One instance per BVH node box; the 24 vertices of an instance are the 12 cube edges, generated
// from gl_VertexID, so the only buffer is the per-instance box and colour.
layout(location = 0) in vec3 a_min;
layout(location = 1) in vec3 a_max;
layout(location = 2) in vec4 a_color;

uniform mat4 u_view_proj;

out vec4 v_color;

// Corner c of the cube has x = bit 0, y = bit 1, z = bit 2 of c.
const ivec2 kEdges[12] = ivec2[12](
    ivec2(0, 1), ivec2(2, 3), ivec2(4, 5), ivec2(6, 7),   // along x
    ivec2(0, 2), ivec2(1, 3), ivec2(4, 6), ivec2(5, 7),   // along y
    ivec2(0, 4), ivec2(1, 5), ivec2(2, 6), ivec2(3, 7));  // along z

void main() {
    ivec2 edge = kEdges[gl_VertexID / 2];
    int corner = (gl_VertexID & 1) == 0 ? edge.x : edge.y;
    vec3 t = vec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    gl_Position = u_view_proj * vec4(mix(a_min, a_max, t), 1.0);
    v_color = a_color;
}
