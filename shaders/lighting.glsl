// The lighting equations (docs/lab-tasks.md) in GLSL 330 core, and as GLSL ES 3.00 in the web build
// (docs/web.md): the twin of src/core/model/lighting.cpp, function for function, in eye space (eye at the
// origin). No #version line: the renderer prepends it (and ES's precision) and its defines.

struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct Attenuation { float constant; float linear; float quadratic; };
struct PointLight { vec3 position; vec3 ambient; vec3 diffuse; vec3 specular; Attenuation attenuation; };

const int MAX_LIGHTS = 8;
const int LIGHTING_MODEL_PHONG = 0;
const int LIGHTING_MODEL_FIXED_FUNCTION = 1;
const int ATTENUATION_DISTANCE_LIGHT = 0;
const int ATTENUATION_DISTANCE_VIEWER = 1;

// LightingTerm: what shade() returns, the colour or one term alone (0, the colour, where unset).
const int TERM_COLOUR = 0;
const int TERM_AMBIENT = 1;
const int TERM_DIFFUSE = 2;
const int TERM_SPECULAR = 3;
const int TERM_ATTENUATION = 4;
const int TERM_N_DOT_L = 5;

struct LightingModelSettings {
    int model; int attenuation_distance; vec3 global_ambient; int term; float term_scale;
};

vec3 safe_normalize(vec3 v) {
    // Divide by the largest component first: |v|² would underflow for tiny v and overflow for huge v.
    float largest = max(max(abs(v.x), abs(v.y)), abs(v.z));
    if (!(largest > 0.0)) return vec3(0.0);
    v /= largest;
    return v / length(v);
}

float attenuation_factor(Attenuation attenuation, float d) {
    float denominator = attenuation.constant + attenuation.linear * d + attenuation.quadratic * d * d;
    // Below the smallest normal float, 1 / denominator would overflow to infinity.
    return abs(denominator) >= 1.17549435e-38 ? 1.0 / denominator : 0.0;
}

// pow(x, y) is undefined for x < 0, and for x = 0 with y <= 0: never call it so.
float specular_power(float x, float n) { return n == 0.0 ? 1.0 : (x <= 0.0 ? 0.0 : pow(x, n)); }

// One light's terms, each as the equation writes it before the attenuation (lighting.h's LightTerms).
struct LightTerms {
    vec3 light_position; float distance; float attenuation; float n_dot_l; float specular_dot;
    vec3 ambient; vec3 diffuse; vec3 specular; vec3 contribution;
};

LightTerms phong_light_terms(Material material, PointLight light, vec3 position, vec3 normal, int distance_to) {
    LightTerms t;
    t.light_position = light.position;
    vec3 light_dir = safe_normalize(light.position - position);  // zero when the light is at the point
    vec3 view_dir = safe_normalize(-position);
    t.distance = distance_to == ATTENUATION_DISTANCE_VIEWER ? length(position) : length(light.position - position);
    t.attenuation = attenuation_factor(light.attenuation, t.distance);
    // ambient
    t.ambient = material.ambient * light.ambient;
    // diffuse
    t.n_dot_l = dot(normal, light_dir);
    t.diffuse = material.diffuse * light.diffuse * max(t.n_dot_l, 0.0);
    // specular: s = 0 on the unlit side, tested before the power: shininess 0 (x⁰ = 1) stays dark there
    vec3 reflect_dir = 2.0 * t.n_dot_l * normal - light_dir;
    t.specular_dot = dot(reflect_dir, view_dir);
    float spec = t.n_dot_l > 0.0 ? specular_power(t.specular_dot, material.shininess) : 0.0;
    t.specular = material.specular * light.specular * spec;
    t.contribution = t.ambient + (t.diffuse + t.specular) * t.attenuation;
    return t;
}

LightTerms fixed_function_light_terms(Material material, PointLight light, vec3 position, vec3 normal) {
    LightTerms t;
    t.light_position = light.position;
    vec3 light_dir = safe_normalize(light.position - position);
    vec3 halfway_dir = safe_normalize(light_dir + vec3(0.0, 0.0, 1.0));  // infinite viewer
    t.distance = length(light.position - position);
    t.attenuation = attenuation_factor(light.attenuation, t.distance);
    // ambient
    t.ambient = material.ambient * light.ambient;
    // diffuse
    t.n_dot_l = dot(normal, light_dir);
    t.diffuse = material.diffuse * light.diffuse * max(t.n_dot_l, 0.0);
    // specular: f = 0 on the unlit side, and no highlight where L + (0, 0, 1) = 0 leaves H undefined
    bool has_halfway = halfway_dir != vec3(0.0);
    t.specular_dot = dot(normal, halfway_dir);
    float spec = t.n_dot_l > 0.0 && has_halfway ? specular_power(t.specular_dot, material.shininess) : 0.0;
    t.specular = material.specular * light.specular * spec;
    t.contribution = t.attenuation * (t.ambient + t.diffuse + t.specular);
    return t;
}

vec3 phong_light(Material material, PointLight light, vec3 position, vec3 normal, int distance_to) {
    return phong_light_terms(material, light, position, normal, distance_to).contribution;
}

vec3 fixed_function_light(Material material, PointLight light, vec3 position, vec3 normal) {
    return fixed_function_light_terms(material, light, position, normal).contribution;
}

vec3 term_value(LightTerms terms, int term) {
    if (term == TERM_AMBIENT) return terms.ambient;
    if (term == TERM_DIFFUSE) return terms.diffuse;
    if (term == TERM_SPECULAR) return terms.specular;
    if (term == TERM_ATTENUATION) return vec3(terms.attenuation);
    if (term == TERM_N_DOT_L) return vec3(max(terms.n_dot_l, 0.0));
    return terms.contribution;
}

// lighting.cpp's unlit_base and light_terms are written out in shade() here, so that a program built
// for one model (ONLY_LIGHTING_MODEL) compiles the other away.
vec3 shade(Material material, PointLight lights[MAX_LIGHTS], int light_count, LightingModelSettings settings,
           vec3 position, vec3 normal) {
    vec3 unit_normal = safe_normalize(normal);  // interpolated normals are not unit; zero stays zero
#ifdef ONLY_LIGHTING_MODEL  // a program for one model: a constant, so the other model compiles away
    const bool fixed_function = ONLY_LIGHTING_MODEL == LIGHTING_MODEL_FIXED_FUNCTION;
#else
    bool fixed_function = settings.model == LIGHTING_MODEL_FIXED_FUNCTION;
#endif
    vec3 color = fixed_function ? material.ambient * settings.global_ambient : vec3(0.0);
#ifdef LIGHT_COUNT  // a program for this many lights: the loop unrolls, the array is indexed by constants
    const int count = LIGHT_COUNT;
#else
    int count = light_count;
#endif
    vec3 view = vec3(0.0);  // the term view's sum
    for (int i = 0; i < min(count, MAX_LIGHTS); ++i) {  // never index past the array
        LightTerms terms;  // an if, not ?:, which GLSL ES (WebGL) does not allow on structures
        if (fixed_function)
            terms = fixed_function_light_terms(material, lights[i], position, unit_normal);
        else
            terms = phong_light_terms(material, lights[i], position, unit_normal, settings.attenuation_distance);
        color += terms.contribution;
        view += term_value(terms, settings.term);
    }
    return clamp(settings.term == TERM_COLOUR ? color : view * settings.term_scale, 0.0, 1.0);
}
