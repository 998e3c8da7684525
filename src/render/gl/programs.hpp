#pragma once
// the glsl programs: lit shapes and ground (with or without the sun's shadow), the light map.
#include <Eigen/Core>
#include <string>

#include "gl.hpp"

namespace amosclimb::render::gl {

class Program {
 public:
  // throws amosclimb::Error with the compiler's log
  Program(const char* name, const std::string& vertex, const std::string& fragment);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  void use() const { glUseProgram(id_); }
  GLint uniform(const char* name) const;  // -1 when the program has none of that name

 private:
  GLuint id_ = 0;
};

// where and how big a shape is: every program's vertex stage
struct ShapeUniforms {
  GLint view_projection = -1;
  GLint model = -1;         // the shape's world pose
  GLint scale = -1;         // the unit mesh's scale along its axes
  GLint shape_length = -1;  // the capsule caps moved apart this far [m]
  GLint clip_plane = -1;    // kept where dot(plane, world point) >= 0
  explicit ShapeUniforms(const Program& p);
};

// what a surface program colours: a shape's flat colour, the ground plane's checker, or the
// checker on terrain (with its normals)
enum class Material { kShape, kGround, kTerrain };

// lambert shading under ambient light and the sun; shadowed: the sun masked by the light map
class SurfaceProgram {
 public:
  SurfaceProgram(Material material, bool shadowed);
  Program program;
  ShapeUniforms shape;
  GLint colour, sun, ambient, diffuse;
  GLint checker_light, checker_dark, checker_tile, eye;  // checker only
  GLint light_map, light_projection;                     // shadowed only
};

// the light map: receiver and robot depths seen from the sun
class LightMapProgram {
 public:
  LightMapProgram();
  Program program;
  ShapeUniforms shape;
  GLint caster;  // 1 while the robot is drawn, 0 for the receivers
};

void set_matrix(GLint location, const Eigen::Matrix4d& m);
void set_shape(const ShapeUniforms& u, const Eigen::Matrix4d& model, const Eigen::Vector3d& scale,
               double length);

}  // namespace amosclimb::render::gl
