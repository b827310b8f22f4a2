// The help overlay's quads, given in framebuffer pixels with y down (stb_easy_font's coordinates).
layout(location = POSITION_LOCATION) in vec2 position;

uniform vec2 framebuffer_size;

void main() {
    vec2 ndc = position / framebuffer_size * 2.0 - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);  // y down in pixels, y up in clip space
}
