#version 430 core
// Scene triangles as a plain triangle soup: no normals are stored, the fragment shader derives the
// flat normal from screen-space derivatives (half the memory for the 871k-triangle dragon).
layout(location = 0) in vec3 a_position;

uniform mat4 u_view;
uniform mat4 u_proj;

out vec3 v_view_pos;

void main() {
    vec4 view_pos = u_view * vec4(a_position, 1.0);
    v_view_pos = view_pos.xyz;
    gl_Position = u_proj * view_pos;
}
