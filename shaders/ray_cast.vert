// The ray-cast object's proxy: the box around the object, made from gl_VertexID with no vertex buffer;
// either its faces towards the eye or those away from it (the renderer culls the others) cover every
// pixel the object does, once each.
uniform mat4 model_view;
uniform mat4 projection;
uniform vec3 box_half_size;

out vec3 position_eye;
out vec3 position_object;  // the box's point as the object has it: rays measured from here keep float's digits

// The 36 corners of the cube's 12 triangles, counter-clockwise seen from outside, as bits of a
// corner index (x, y, z each 0 or 1).
const int CUBE_CORNERS[36] = int[36](0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                                     2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5);

void main() {
    int corner = CUBE_CORNERS[gl_VertexID];
    vec3 unit = vec3(float(corner & 1), float((corner >> 1) & 1), float((corner >> 2) & 1)) * 2.0 - 1.0;
    position_object = unit * box_half_size;
    vec4 eye = model_view * vec4(position_object, 1.0);
    position_eye = eye.xyz;
    gl_Position = projection * eye;
}
