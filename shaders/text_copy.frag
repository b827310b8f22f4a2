// The help overlay's letters, copied from the texture they were drawn into, pixel for pixel, and
// blended by their alpha, which is 1 on a letter or its outline and 0 elsewhere: there the scene's
// pixel stays exactly as it was.
uniform sampler2D letters;

out vec4 frag_colour;

void main() { frag_colour = texelFetch(letters, ivec2(gl_FragCoord.xy), 0); }
