// The help overlay's letters, copied from the texture they were drawn into, pixel for pixel: where
// the texture has no letter the scene's pixel stays as it was.
uniform sampler2D letters;

out vec4 frag_colour;

void main() {
    vec4 texel = texelFetch(letters, ivec2(gl_FragCoord.xy), 0);
    if (texel.a == 0.0) discard;
    frag_colour = texel;
}
