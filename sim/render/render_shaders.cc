#include "sim/render/render_shaders.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace nasgrasp::internal {
namespace {

constexpr const char* kVertexShader = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat4 light_mvp;     // to the key light's clip space (shadow map)
uniform mat4 model_view;    // to the eye frame
uniform mat3 normal_to_eye;
uniform vec3 local_scale;   // the unit mesh to the shape's own frame [m]
out vec3 eye_normal;
out vec4 light_position;
#if LOOK
out vec3 local_position;
#endif
#if HIGHLIGHTS
out vec3 eye_position;
#endif
void main() {
  eye_normal = normal_to_eye * normal;
#if LOOK
  local_position = position * local_scale;
#endif
#if HIGHLIGHTS
  eye_position = (model_view * vec4(position, 1.0)).xyz;
#endif
  light_position = light_mvp * vec4(position, 1.0);
  gl_Position = mvp * vec4(position, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(
in vec3 eye_normal;
in vec4 light_position;
#if LOOK
in vec3 local_position;
#endif
#if HIGHLIGHTS
in vec3 eye_position;
#endif
uniform vec4 colour;
uniform uint body_id;
uniform vec3 light_weights;  // ambient, head light, key light
uniform vec3 key_direction;  // towards the key light, in the eye frame
uniform sampler2DShadow shadow_map;
uniform vec3 second;
uniform float pattern_scale; // [m]
uniform float specular;
uniform float shininess;
layout(location = 0) out vec4 out_colour;
layout(location = 1) out uint out_id;
// 1 where the key light reaches the surface, 0 in the shadow: percentage-closer filtered by one
// bilinear tap (it compares the 2 x 2 texels around the point; 4 taps cost 15-20 % of a frame).
float Lit() {
#if SHADOWS
  vec3 p = light_position.xyz / light_position.w * 0.5 + 0.5;
  if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) return 1.0;
  return texture(shadow_map, vec3(p.xy, p.z - 0.002));
#else
  return 1.0;  // a variant of its own: llvmpipe would run the taps even behind a uniform switch
#endif
}
#if LOOK
float Hash(vec3 p) {
  p = fract(p * 0.3183099 + vec3(0.71, 0.113, 0.419));
  p *= 17.0;
  return fract(p.x * p.y * p.z * (p.x + p.y + p.z));
}
float Noise(vec3 x) {  // value noise in [0, 1]
  vec3 i = floor(x), f = fract(x);
  f = f * f * (3.0 - 2.0 * f);
  return mix(mix(mix(Hash(i), Hash(i + vec3(1, 0, 0)), f.x), mix(Hash(i + vec3(0, 1, 0)), Hash(i + vec3(1, 1, 0)), f.x), f.y),
             mix(mix(Hash(i + vec3(0, 0, 1)), Hash(i + vec3(1, 0, 1)), f.x), mix(Hash(i + vec3(0, 1, 1)), Hash(i + vec3(1, 1, 1)), f.x), f.y),
             f.z);
}
float Fbm(vec3 x) {
  float sum = 0.0, amplitude = 0.5;
  for (int i = 0; i < 3; ++i) {
    sum += amplitude * Noise(x);
    x *= 2.03;
    amplitude *= 0.5;
  }
  return sum;
}
// How much of `second` the material mixes in at point p of the shape's frame [m].
float PatternWeight(vec3 p) {
  float s = pattern_scale;
#if PATTERN == 1  // wood: rings around the X axis, bent by noise, and fine grain along X
    float r = length(p.yz) / s + 1.5 * Noise(p * vec3(3.0, 30.0, 30.0)) + 0.3 * sin(p.x * 25.0);
    return 0.75 * pow(fract(r), 4.0) + 0.12 * sin(p.y * 1900.0 + 3.0 * sin(p.x * 40.0));
#elif PATTERN == 2  // paper: faint fibres
  return 0.25 * Fbm(p / (0.1 * s));
#elif PATTERN == 3  // cloth: a weave of period s
    vec2 q = p.xy / s * 6.2831853;
    return 0.5 + 0.35 * sin(q.x) * sin(q.y) + 0.15 * (Noise(p / (0.3 * s)) - 0.5);
#elif PATTERN == 4  // printed label: bands of height s every 3 s, with lines of marks
    float band = step(fract(p.z / (3.0 * s)), 0.34);
    float line = step(0.5, fract(p.z / (0.12 * s)));
    float mark = step(0.45, Noise(vec3((p.x + p.y) / (0.02 * s), floor(p.z / (0.24 * s)), 0.0)));
    return band * (0.55 + 0.45 * line * mark);
#elif PATTERN == 5  // stripes across X
  return step(0.5, fract(p.x / s));
#elif PATTERN == 6  // checks
  return mod(floor(p.x / s) + floor(p.y / s) + floor(p.z / s), 2.0);
#elif PATTERN == 7  // noise
  return Fbm(p / s);
#else
  return 0.0;
#endif
}
#endif
void main() {
  // A head light plus a key light, two-sided: enough shape cues for people and networks.
  vec3 n = normalize(eye_normal);
#if LOOK
  // With sRGB output `colour` and `second` arrive decoded to linear light (renderer.cc).
  vec3 albedo = colour.rgb;
#if PATTERN != 0
  albedo = mix(albedo, second, clamp(PatternWeight(local_position), 0.0, 1.0));
#endif
  float lit = Lit();
  float head = abs(n.z);
  float key = abs(dot(n, normalize(key_direction))) * lit;
  vec3 shaded = albedo * (light_weights.x + light_weights.y * head + light_weights.z * key);
#if HIGHLIGHTS  // Blinn-Phong, white highlights from both lights
  vec3 v = normalize(-eye_position);
  vec3 h = normalize(normalize(key_direction) + v);
  shaded += specular * (light_weights.y * pow(abs(dot(n, v)), shininess) +
                        light_weights.z * lit * pow(abs(dot(n, h)), shininess)) * vec3(1.0);
#endif
  out_colour = vec4(shaded, colour.a);  // an sRGB pass encodes it as it is stored (renderer.cc)
#else
  float head = abs(n.z);
  float key = abs(dot(n, normalize(key_direction))) * Lit();
  float light = light_weights.x + light_weights.y * head + light_weights.z * key;
  out_colour = vec4(colour.rgb * light, colour.a);
#endif
  out_id = body_id;
}
)";

// A variant's source: the version line, LOOK, PATTERN, SHADOWS and HIGHLIGHTS defined, then `body`.
std::string ShaderSource(const char* body, const ShaderVariant& variant) {
  return std::string("#version 330 core\n#define LOOK ") + (variant.look ? "1" : "0") + "\n#define PATTERN " +
         std::to_string(variant.pattern) + "\n#define SHADOWS " + (variant.shadows ? "1" : "0") +
         "\n#define HIGHLIGHTS " + (variant.highlights ? "1" : "0") + "\n" + body;
}

GLuint Compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("renderer shader does not compile: ") + log);
  }
  return shader;
}

}  // namespace

void ShaderProgram::Build(const ShaderVariant& variant) {
  const std::string vertex = ShaderSource(internal::kVertexShader, variant);
  const std::string fragment = ShaderSource(internal::kFragmentShader, variant);
  const GLuint vs = Compile(GL_VERTEX_SHADER, vertex.c_str());
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, fragment.c_str());
  id = glCreateProgram();
  glAttachShader(id, vs);
  glAttachShader(id, fs);
  glLinkProgram(id);
  GLint ok = 0;
  glGetProgramiv(id, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("renderer shader program does not link");
  glDeleteShader(vs);
  glDeleteShader(fs);
  const std::pair<GLint*, const char*> uniforms[] = {
      {&mvp_location, "mvp"}, {&normal_location, "normal_to_eye"}, {&colour_location, "colour"},
      {&id_location, "body_id"}, {&light_location, "light_weights"}, {&key_location, "key_direction"},
      {&light_mvp_location, "light_mvp"}, {&model_view_location, "model_view"},
      {&local_scale_location, "local_scale"}, {&second_location, "second"},
      {&pattern_scale_location, "pattern_scale"}, {&specular_location, "specular"},
      {&shininess_location, "shininess"}};
  for (const auto& [location, name] : uniforms) *location = glGetUniformLocation(id, name);  // -1: not in this variant
  glUseProgram(id);
  glUniform1i(glGetUniformLocation(id, "shadow_map"), 0);  // texture unit 0
}

}  // namespace nasgrasp::internal
