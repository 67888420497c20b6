#version 430 core
// Scene triangles as a plain triangle soup with one smooth normal per corner (computed at upload);
// flat shading ignores it and derives the face normal from screen-space derivatives.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_view;
uniform mat4 u_proj;

out vec3 v_view_pos;
out vec3 v_view_normal;

void main() {
    vec4 view_pos = u_view * vec4(a_position, 1.0);
    v_view_pos = view_pos.xyz;
    v_view_normal = mat3(u_view) * a_normal;  // the view matrix is a rotation plus translation
    gl_Position = u_proj * view_pos;
}
