// The help overlay: one colour per draw, blended over the scene.
uniform vec4 colour;

out vec4 frag_colour;

void main() { frag_colour = colour; }
