// the only osmesa and gl user: fixed-function drawing of the shapes into an off-screen buffer.
#include <GL/osmesa.h>

#include <chrono>
#include <cmath>
#include <string>

#include "amosclimb/core/error.hpp"
#include "amosclimb/render/renderer.hpp"
#include "camera.hpp"
#include "mesh.hpp"

namespace amosclimb {
namespace {

constexpr int kMaxSize = 8192;        // [px]
constexpr double kGroundHalf = 12.0;  // ground drawn this far around the focus [m]
constexpr double kGroundTile = 0.25;  // checker tile [m]
constexpr float kAmbient = 0.35f;     // light everywhere, fraction of the colour
constexpr float kDiffuse = 0.65f;     // sun at normal incidence; sums to 1, never clips

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

void check_camera(const CameraConfig& c) {
  const auto fail = [](const std::string& m) { throw Error("render: error: " + m); };
  if (c.width < 16 || c.height < 16 || c.width > kMaxSize || c.height > kMaxSize) {
    fail("image size " + size_text(c.width, c.height) + " outside 16..8192 px");
  }
  if (!(c.fov_deg > 1.0 && c.fov_deg < 170.0)) fail("fov_deg must be in (1, 170)");
  for (double d : {c.distance_m, c.side_distance_m}) {
    if (!(d > 0.0 && std::isfinite(d))) fail("camera distances must be positive");
  }
  if (!(c.near_m > 0.0 && c.far_m > c.near_m)) fail("need 0 < near_m < far_m");
}

// an osmesa context bound to its own rgba buffer
class OsmesaContext {
 public:
  OsmesaContext(int width, int height)
      : width_(width), height_(height), buffer_(static_cast<size_t>(width) * height * 4) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx_) throw Error("render: error: cannot create an osmesa context");
    make_current();
  }
  ~OsmesaContext() { OSMesaDestroyContext(ctx_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current() {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw Error("render: error: cannot bind the osmesa buffer " + size_text(width_, height_));
    }
  }
  // rgba rows bottom to top
  const std::vector<std::uint8_t>& pixels() const { return buffer_; }

 private:
  OSMesaContext ctx_ = nullptr;
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
};

// which palette entry a link's name asks for
Rgb link_colour(const std::string& name, const Palette& p) {
  const auto ends_with = [&](const std::string& tail) {
    return name.size() >= tail.size() &&
           name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (name == "trunk_rear") return p.trunk_rear;
  if (name == "trunk_front") return p.trunk_front;
  if (ends_with("_coxa")) return p.coxa;
  if (ends_with("_femur")) return p.femur;
  if (ends_with("_tibia")) return p.tibia;
  return p.other;
}

void draw_mesh(const render::Mesh& m) {
  glVertexPointer(3, GL_FLOAT, 0, m.vertices.data());
  glNormalPointer(GL_FLOAT, 0, m.normals.data());
  glDrawArrays(GL_TRIANGLES, 0, m.vertex_count());
}

Eigen::Matrix4d pose_matrix(const Pose& pose) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = pose.rotation.normalized().toRotationMatrix();
  m.block<3, 1>(0, 3) = pose.position;
  return m;
}

void set_colour(const Rgb& c) {
  glColor3f(c.r, c.g, c.b);
}

}  // namespace

struct Renderer::Impl {
  CameraConfig camera;
  Palette palette;
  std::vector<Rgb> link_colours;  // by link index
  OsmesaContext context;
  render::Mesh box = render::unit_box();
  render::Mesh sphere = render::unit_sphere(24, 12);
  render::Mesh cylinder = render::unit_cylinder(24);
  render::Mesh ground;
  RenderTimes times;

  Impl(const RobotModel& model, const CameraConfig& c, const Palette& p)
      : camera(c), palette(p), context(c.width, c.height) {
    for (const Link& l : model.links) link_colours.push_back(link_colour(l.name, p));
    ground = render::checker_ground(kGroundHalf, kGroundTile, p.ground_light, p.ground_dark);
    setup_gl();
  }

  void setup_gl();
  void draw_ground(const Vec3& focus);
  void draw_geom(const GeomView& g);
  void draw_cut_obstacles(const std::vector<GeomView>& geoms, const Vec3& focus);
  Image read_image() const;
};

void Renderer::Impl::setup_gl() {
  glViewport(0, 0, camera.width, camera.height);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat ambient[4] = {kAmbient, kAmbient, kAmbient, 1.0f};
  const GLfloat diffuse[4] = {kDiffuse, kDiffuse, kDiffuse, 1.0f};
  const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glShadeModel(GL_SMOOTH);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
}

// the checker follows the focus in whole double tiles so its pattern stays put in the world
void Renderer::Impl::draw_ground(const Vec3& focus) {
  const double period = 2.0 * kGroundTile;
  glPushMatrix();
  glTranslated(std::floor(focus.x() / period) * period, std::floor(focus.y() / period) * period,
               0.0);
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(3, GL_FLOAT, 0, ground.colours.data());
  draw_mesh(ground);
  glDisableClientState(GL_COLOR_ARRAY);
  glPopMatrix();
}

void Renderer::Impl::draw_geom(const GeomView& g) {
  if (g.type == ShapeType::kSphere) {
    set_colour(g.link >= 0 ? palette.foot : palette.obstacle);
  } else if (g.link >= 0 && g.link < static_cast<int>(link_colours.size())) {
    set_colour(link_colours[g.link]);
  } else {
    set_colour(g.link >= 0 ? palette.other : palette.obstacle);
  }
  glPushMatrix();
  glMultMatrixd(pose_matrix(g.pose).data());
  switch (g.type) {
    case ShapeType::kBox:
      glScaled(g.size.x(), g.size.y(), g.size.z());
      draw_mesh(box);
      break;
    case ShapeType::kSphere:
      glScaled(g.radius, g.radius, g.radius);
      draw_mesh(sphere);
      break;
    case ShapeType::kCapsule:
      // a cylinder and a sphere at each end
      for (double end : {-0.5, 0.5}) {
        glPushMatrix();
        glTranslated(0.0, 0.0, end * g.length);
        glScaled(g.radius, g.radius, g.radius);
        draw_mesh(sphere);
        glPopMatrix();
      }
      glScaled(g.radius, g.radius, g.length);
      draw_mesh(cylinder);
      break;
  }
  glPopMatrix();
}

// section view: obstacles clipped at the plane y = cut_y beside the focus, their cut faces
// filled in. a point of the plane lies inside a closed shape when the ray beyond it crosses the
// clipped surface an odd number of times; the stencil counts the crossings
void Renderer::Impl::draw_cut_obstacles(const std::vector<GeomView>& geoms, const Vec3& focus) {
  const double cut_y = focus.y() - camera.side_cut_m;
  const GLdouble keep_beyond[4] = {0.0, 1.0, 0.0, -cut_y};
  glClipPlane(GL_CLIP_PLANE0, keep_beyond);
  glEnable(GL_CLIP_PLANE0);
  for (const GeomView& g : geoms) {
    if (g.link < 0) draw_geom(g);
  }
  // parity of the crossings into the stencil, nothing drawn
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDisable(GL_DEPTH_TEST);
  glStencilFunc(GL_ALWAYS, 0, 1);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  for (const GeomView& g : geoms) {
    if (g.link < 0) draw_geom(g);
  }
  glDisable(GL_CLIP_PLANE0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  // the cap: one large quad in the plane, kept where the parity is odd
  glStencilFunc(GL_EQUAL, 1, 1);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  set_colour(palette.obstacle);
  const double x0 = -kGroundHalf, x1 = kGroundHalf, z0 = -1.0, z1 = kGroundHalf;
  const Vec3& c = focus;
  glBegin(GL_QUADS);
  glNormal3d(0.0, -1.0, 0.0);
  glVertex3d(c.x() + x0, cut_y, z0);
  glVertex3d(c.x() + x1, cut_y, z0);
  glVertex3d(c.x() + x1, cut_y, z1);
  glVertex3d(c.x() + x0, cut_y, z1);
  glEnd();
  glDisable(GL_STENCIL_TEST);
}

// osmesa rows run bottom to top; the image's top to bottom
Image Renderer::Impl::read_image() const {
  Image img;
  img.width = camera.width;
  img.height = camera.height;
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  const auto& src = context.pixels();
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* in = &src[static_cast<size_t>(img.height - 1 - y) * img.width * 4];
    std::uint8_t* out = &img.rgb[static_cast<size_t>(y) * img.width * 3];
    for (int x = 0; x < img.width; ++x) {
      out[3 * x + 0] = in[4 * x + 0];
      out[3 * x + 1] = in[4 * x + 1];
      out[3 * x + 2] = in[4 * x + 2];
    }
  }
  return img;
}

Renderer::Renderer(const RobotModel& model, const CameraConfig& camera, const Palette& palette) {
  check_camera(camera);
  impl_ = std::make_unique<Impl>(model, camera, palette);
}

Renderer::~Renderer() = default;

Image Renderer::render(const std::vector<GeomView>& geoms, const Vec3& focus,
                       const std::string& overlay_text) {
  Impl& s = *impl_;
  const auto start = std::chrono::steady_clock::now();
  s.context.make_current();
  const Rgb& sky = s.palette.sky;
  glClearColor(sky.r, sky.g, sky.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // camera matrices, then the sun in world coordinates
  const render::CameraView view = render::camera_view(s.camera, focus);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(render::projection_matrix(s.camera).data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(render::view_matrix(view).data());
  const GLfloat sun[4] = {0.25f, -0.45f, 0.86f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, sun);

  s.draw_ground(focus);
  const bool cut = s.camera.kind == CameraConfig::kSide && s.camera.side_cut_m > 0;
  for (const GeomView& g : geoms) {
    if (g.link >= 0 || !cut) s.draw_geom(g);
  }
  if (cut) s.draw_cut_obstacles(geoms, focus);
  glFinish();
  s.times.draw_s = seconds_since(start);

  const auto read_start = std::chrono::steady_clock::now();
  Image img = s.read_image();
  s.times.readback_s = seconds_since(read_start);
  draw_overlay(img, overlay_text, s.palette);
  return img;
}

const CameraConfig& Renderer::camera() const {
  return impl_->camera;
}
const Palette& Renderer::palette() const {
  return impl_->palette;
}
const RenderTimes& Renderer::last_times() const {
  return impl_->times;
}

}  // namespace amosclimb
