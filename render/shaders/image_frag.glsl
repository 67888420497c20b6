#version 430 core
// The texel under this pixel; image row 0 is the top of the viewport.
uniform sampler2D u_image;
uniform vec2 u_viewport;
out vec4 frag_color;

void main() {
    ivec2 size = textureSize(u_image, 0);
    vec2 uv = vec2(gl_FragCoord.x / u_viewport.x, 1.0 - gl_FragCoord.y / u_viewport.y);
    ivec2 texel = clamp(ivec2(uv * vec2(size)), ivec2(0), size - 1);
    frag_color = texelFetch(u_image, texel, 0);
}
