// glsl sources, compiled at start-up; a compile error is a bug, reported with the log.
#include "programs.hpp"

#include <Eigen/Core>
#include <vector>

#include "amosclimb/core/error.hpp"

namespace amosclimb::render::gl {
namespace {

// the shape's unit mesh scaled, its caps moved apart, placed at its pose. the colour is set
// here and passed on: llvmpipe pays far more for a fragment-stage uniform changed per draw
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float stretch;
uniform mat4 view_projection;
uniform mat4 model;
uniform vec3 scale;
uniform float shape_length;
uniform vec4 clip_plane;
uniform vec3 colour;
out vec3 world;
out vec3 world_normal;
flat out vec3 shape_colour;
invariant gl_Position;
void main() {
  shape_colour = colour;
  vec4 w = model * vec4(position * scale + vec3(0.0, 0.0, stretch * shape_length), 1.0);
  world = w.xyz;
  world_normal = mat3(model) * (normal / scale);
  gl_ClipDistance[0] = dot(clip_plane, w);
  gl_Position = view_projection * w;
}
)";

// lambert shading; CHECKER: the ground's checker in world xy (and terrain seen from below),
// else the shape's flat colour; FLAT: the ground plane, its normal +z without interpolation
// (a third of its cost); SHADOWED: the sun masked by the light map
const char* kSurfaceShader = R"(
in vec3 world;
in vec3 world_normal;
flat in vec3 shape_colour;
uniform vec3 sun;
uniform float ambient;
uniform float diffuse;
out vec4 frag;

#ifdef CHECKER
uniform vec3 checker_light;
uniform vec3 checker_dark;
uniform float checker_tile;
uniform vec3 eye;

// the share of dark tiles under the pixel: the checker box-filtered over the pixel's footprint,
// so far ground fades to the mean instead of flickering (tile corners on even integers light)
float dark_share(vec2 p) {
  vec2 w = fwidth(p) + 1e-4;
  vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
  return 0.5 - 0.5 * i.x * i.y;
}
#endif

#ifdef SHADOWED
uniform sampler2D light_map;
uniform mat4 light_projection;
#endif

void main() {
#if defined(FLAT)
  float lit = max(sun.z, 0.0);
#else
  vec3 n = normalize(world_normal);
#if defined(CHECKER)
  if (dot(n, eye - world) < 0.0) n = -n;
#else
  if (!gl_FrontFacing) n = -n;
#endif
  float lit = max(dot(n, sun), 0.0);
#endif
#ifdef CHECKER
  vec3 albedo = mix(checker_light, checker_dark, dark_share(world.xy / checker_tile));
#else
  vec3 albedo = shape_colour;
#endif
#ifdef SHADOWED
  lit *= texture(light_map, (light_projection * vec4(world, 1.0)).xy * 0.5 + 0.5).r;
#endif
  frag = vec4(albedo * (ambient + diffuse * lit), 1.0);
}
)";

// the light map: the depth of the nearest receiver (caster 0) and of the nearest robot part
// (caster 1) seen from the sun, kept by min blending
const char* kLightMapShader = R"(#version 330 core
uniform float caster;
out vec2 depths;
void main() {
  float d = gl_FragCoord.z;
  depths = caster > 0.5 ? vec2(1.0, d) : vec2(d, 1.0);
}
)";

GLuint compile(const char* name, GLenum kind, const std::string& source) {
  const GLuint shader = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  std::vector<char> log(4096);
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  glDeleteShader(shader);
  throw Error(std::string("render: error: the ") + name +
              " shader does not compile: " + log.data());
}

}  // namespace

Program::Program(const char* name, const std::string& vertex, const std::string& fragment) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex);
  const GLuint fs = compile(name, GL_FRAGMENT_SHADER, fragment);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok) return;
  std::vector<char> log(4096);
  glGetProgramInfoLog(id_, static_cast<GLsizei>(log.size()), nullptr, log.data());
  glDeleteProgram(id_);
  throw Error(std::string("render: error: the ") + name + " program does not link: " + log.data());
}

Program::~Program() {
  glDeleteProgram(id_);
}

GLint Program::uniform(const char* name) const {
  return glGetUniformLocation(id_, name);
}

ShapeUniforms::ShapeUniforms(const Program& p)
    : view_projection(p.uniform("view_projection")),
      model(p.uniform("model")),
      scale(p.uniform("scale")),
      shape_length(p.uniform("shape_length")),
      clip_plane(p.uniform("clip_plane")) {}

std::string surface_source(Material m, bool shadowed) {
  std::string s = "#version 330 core\n";
  if (m != Material::kShape) s += "#define CHECKER 1\n";
  if (m == Material::kGround) s += "#define FLAT 1\n";
  if (shadowed) s += "#define SHADOWED 1\n";
  return s + kSurfaceShader;
}

const char* material_name(Material m) {
  switch (m) {
    case Material::kShape:
      return "shape";
    case Material::kGround:
      return "ground";
    case Material::kTerrain:
      return "terrain";
  }
  return "surface";
}

SurfaceProgram::SurfaceProgram(Material material, bool shadowed)
    : program(material_name(material), kVertexShader, surface_source(material, shadowed)),
      shape(program),
      colour(program.uniform("colour")),
      sun(program.uniform("sun")),
      ambient(program.uniform("ambient")),
      diffuse(program.uniform("diffuse")),
      checker_light(program.uniform("checker_light")),
      checker_dark(program.uniform("checker_dark")),
      checker_tile(program.uniform("checker_tile")),
      eye(program.uniform("eye")),
      light_map(program.uniform("light_map")),
      light_projection(program.uniform("light_projection")) {}

LightMapProgram::LightMapProgram()
    : program("light map", kVertexShader, kLightMapShader),
      shape(program),
      caster(program.uniform("caster")) {}

void set_matrix(GLint location, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();
  glUniformMatrix4fv(location, 1, GL_FALSE, f.data());
}

void set_shape(const ShapeUniforms& u, const Eigen::Matrix4d& model, const Eigen::Vector3d& scale,
               double length) {
  set_matrix(u.model, model);
  glUniform3f(u.scale, static_cast<float>(scale.x()), static_cast<float>(scale.y()),
              static_cast<float>(scale.z()));
  glUniform1f(u.shape_length, static_cast<float>(length));
}

}  // namespace amosclimb::render::gl
