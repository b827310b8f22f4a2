// Unlit lines: the light markers and the normal lines.
layout(location = POSITION_LOCATION) in vec3 position;

uniform mat4 model_view_projection;

void main() { gl_Position = model_view_projection * vec4(position, 1.0); }
