// the only urdfdom user: reads a urdf, checks it with line numbers, builds a RobotModel.
#include "amosclimb/model/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "amosclimb/core/error.hpp"

namespace amosclimb {
namespace {

struct Source {
  std::string file;
  [[noreturn]] void fail(const TiXmlElement* e, const std::string& msg) const {
    throw Error(located(file, e ? e->Row() : 0, msg));
  }
};

double attr_double(const Source& src, const TiXmlElement* e, const char* name) {
  const char* text = e->Attribute(name);
  if (!text) src.fail(e, std::string("<") + e->Value() + "> has no attribute '" + name + "'");
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) {
    src.fail(e, std::string("<") + e->Value() + "> attribute '" + name +
                    "' is not a finite number: '" + text + "'");
  }
  return v;
}

std::string element_name(const TiXmlElement* e) {
  const char* n = e->Attribute("name");
  return n ? n : "?";
}

// inertia checks urdfdom does not make: positive mass, positive definite, triangle inequality
void check_inertial(const Source& src, const TiXmlElement* link) {
  const TiXmlElement* inertial = link->FirstChildElement("inertial");
  if (!inertial) src.fail(link, "link '" + element_name(link) + "' has no <inertial>");
  const TiXmlElement* mass = inertial->FirstChildElement("mass");
  if (!mass) src.fail(inertial, "link '" + element_name(link) + "' has no <mass>");
  if (attr_double(src, mass, "value") <= 0.0) {
    src.fail(mass, "link '" + element_name(link) + "' has a non-positive mass");
  }
  const TiXmlElement* in = inertial->FirstChildElement("inertia");
  if (!in) src.fail(inertial, "link '" + element_name(link) + "' has no <inertia>");
  Mat3 m;
  m << attr_double(src, in, "ixx"), attr_double(src, in, "ixy"), attr_double(src, in, "ixz"),
      attr_double(src, in, "ixy"), attr_double(src, in, "iyy"), attr_double(src, in, "iyz"),
      attr_double(src, in, "ixz"), attr_double(src, in, "iyz"), attr_double(src, in, "izz");
  const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(m).eigenvalues();
  const bool triangle = ev(0) + ev(1) >= ev(2) * (1 - 1e-9);
  if (ev.minCoeff() <= 0.0 || !triangle) {
    src.fail(in, "link '" + element_name(link) + "' has an inertia that is not positive definite");
  }
}

void check_joint(const Source& src, const TiXmlElement* joint) {
  const char* type = joint->Attribute("type");
  const std::string t = type ? type : "";
  if (t != "revolute" && t != "fixed") {
    src.fail(joint, "joint '" + element_name(joint) + "' has unsupported type '" + t +
                        "' (revolute or fixed)");
  }
  if (t != "revolute") return;
  const TiXmlElement* limit = joint->FirstChildElement("limit");
  if (!limit) src.fail(joint, "joint '" + element_name(joint) + "' has no <limit>");
  for (const char* key : {"effort", "velocity", "lower", "upper"}) {
    if (!limit->Attribute(key)) {
      src.fail(limit, "joint '" + element_name(joint) + "' has no " + key + " limit");
    }
  }
  // the servo's stall torque and no-load speed: its torque-speed line needs both positive
  if (attr_double(src, limit, "effort") <= 0) {
    src.fail(limit, "joint '" + element_name(joint) +
                        "' needs a positive effort (stall torque), got " +
                        limit->Attribute("effort"));
  }
  if (attr_double(src, limit, "velocity") <= 0) {
    src.fail(limit, "joint '" + element_name(joint) +
                        "' needs a positive velocity (no-load speed), got " +
                        limit->Attribute("velocity"));
  }
  if (attr_double(src, limit, "lower") >= attr_double(src, limit, "upper")) {
    src.fail(limit, "joint '" + element_name(joint) + "' has lower >= upper");
  }
}

Pose parse_origin(const Source& src, const TiXmlElement* parent) {
  Pose pose;
  const TiXmlElement* o = parent ? parent->FirstChildElement("origin") : nullptr;
  if (!o) return pose;
  auto triple = [&](const char* key) {
    Vec3 v = Vec3::Zero();
    if (const char* t = o->Attribute(key)) {
      std::istringstream in(t);
      if (!(in >> v.x() >> v.y() >> v.z())) src.fail(o, std::string("bad origin ") + key);
    }
    return v;
  };
  const Vec3 rpy = triple("rpy");
  pose.position = triple("xyz");
  pose.rotation = quat_from_rpy(rpy.x(), rpy.y(), rpy.z());
  return pose;
}

void parse_ray(const Source& src, const TiXmlElement* e, Sensor& s) {
  const TiXmlElement* ray = e->FirstChildElement("ray");
  if (!ray) src.fail(e, "sensor '" + s.name + "' needs a <ray>");
  const TiXmlElement* scan = ray->FirstChildElement("scan");
  const TiXmlElement* range = ray->FirstChildElement("range");
  if (!scan || !range) src.fail(ray, "sensor '" + s.name + "' <ray> needs <scan> and <range>");
  const TiXmlElement* h = scan->FirstChildElement("horizontal");
  const TiXmlElement* v = scan->FirstChildElement("vertical");
  if (!h || !v) src.fail(scan, "sensor '" + s.name + "' <scan> needs <horizontal> and <vertical>");
  s.horizontal_samples = static_cast<int>(attr_double(src, h, "samples"));
  s.horizontal_min = attr_double(src, h, "min_angle");
  s.horizontal_max = attr_double(src, h, "max_angle");
  s.vertical_samples = static_cast<int>(attr_double(src, v, "samples"));
  s.vertical_min = attr_double(src, v, "min_angle");
  s.vertical_max = attr_double(src, v, "max_angle");
  s.range_min = attr_double(src, range, "min");
  s.range_max = attr_double(src, range, "max");
  if (s.horizontal_samples < 1 || s.vertical_samples < 1 || s.range_max <= s.range_min) {
    src.fail(ray, "sensor '" + s.name + "' has an empty scan or range");
  }
}

Sensor parse_sensor(const Source& src, const TiXmlElement* e, const RobotModel& model) {
  Sensor s;
  s.name = element_name(e);
  const TiXmlElement* parent = e->FirstChildElement("parent");
  const char* link = parent ? parent->Attribute("link") : nullptr;
  if (!link) src.fail(e, "sensor '" + s.name + "' needs <parent link=...>");
  s.link = model.link_index(link);
  if (s.link < 0) src.fail(parent, "sensor '" + s.name + "' names unknown link '" + link + "'");
  s.origin = parse_origin(src, e);
  const char* type = e->Attribute("type");
  const std::string t = type ? type : "";
  if (t == "contact") {
    s.type = SensorType::kContact;
    const TiXmlElement* c = e->FirstChildElement("contact");
    if (!c || !c->Attribute("collision"))
      src.fail(e, "sensor '" + s.name + "' needs <contact collision=...>");
    s.collision = c->Attribute("collision");
    s.threshold_n = attr_double(src, c, "threshold");
  } else if (t == "infrared" || t == "ultrasonic") {
    s.type = t == "infrared" ? SensorType::kInfrared : SensorType::kUltrasonic;
    parse_ray(src, e, s);
  } else {
    src.fail(
        e, "sensor '" + s.name + "' has unknown type '" + t + "' (contact, infrared, ultrasonic)");
  }
  return s;
}

Shape to_shape(const urdf::Collision& c, const std::string& link_name) {
  Shape s;
  s.name = c.name.empty() ? link_name + "_collision" : c.name;
  const auto& p = c.origin.position;
  const auto& r = c.origin.rotation;
  s.origin.position = Vec3(p.x, p.y, p.z);
  s.origin.rotation = Quat(r.w, r.x, r.y, r.z);
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& d = static_cast<const urdf::Box&>(*c.geometry).dim;
      s.type = ShapeType::kBox;
      s.size = Vec3(d.x, d.y, d.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      // cylinders are simulated as capsules of the same radius and straight length
      const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.type = ShapeType::kCapsule;
      s.radius = cy.radius;
      s.length = cy.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      s.type = ShapeType::kSphere;
      s.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
    default:
      throw Error("link '" + link_name + "': mesh collisions are not supported");
  }
  return s;
}

Link to_link(const urdf::Link& l, const std::string& file) {
  Link link;
  link.name = l.name;
  const auto& in = *l.inertial;
  link.mass = in.mass;
  const auto& p = in.origin.position;
  link.com = Vec3(p.x, p.y, p.z);
  Mat3 i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const auto& r = in.origin.rotation;
  const Mat3 rot = Quat(r.w, r.x, r.y, r.z).toRotationMatrix();
  link.inertia = rot * i * rot.transpose();
  for (const auto& c : l.collision_array) {
    try {
      link.shapes.push_back(to_shape(*c, l.name));
    } catch (const Error& e) {
      throw Error(located(file, 0, e.what()));
    }
  }
  return link;
}

// depth-first from the root so parents come before children
void add_subtree(const urdf::ModelInterface& urdf_model, const urdf::Link& l, int parent_joint,
                 RobotModel& model, const std::string& file) {
  Link link = to_link(l, file);
  link.parent_joint = parent_joint;
  const int index = static_cast<int>(model.links.size());
  model.links.push_back(link);
  for (const auto& j : l.child_joints) {
    if (j->type != urdf::Joint::REVOLUTE) {
      throw Error(located(file, 0, "joint '" + j->name + "' is not revolute"));
    }
    Joint joint;
    joint.name = j->name;
    joint.parent_link = index;
    const auto& p = j->parent_to_joint_origin_transform.position;
    const auto& r = j->parent_to_joint_origin_transform.rotation;
    joint.origin = Pose{Vec3(p.x, p.y, p.z), Quat(r.w, r.x, r.y, r.z)};
    joint.axis = Vec3(j->axis.x, j->axis.y, j->axis.z).normalized();
    joint.lower = j->limits->lower;
    joint.upper = j->limits->upper;
    joint.effort = j->limits->effort;
    joint.velocity = j->limits->velocity;
    joint.child_link = static_cast<int>(model.links.size());
    model.joints.push_back(joint);
    const auto child = urdf_model.getLink(j->child_link_name);
    add_subtree(urdf_model, *child, static_cast<int>(model.joints.size()) - 1, model, file);
  }
}

void check_elements(const Source& src, const TiXmlElement* robot) {
  for (auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    check_inertial(src, e);
  }
  for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    check_joint(src, e);
  }
}

}  // namespace

RobotModel parse_urdf(const std::string& xml, const std::string& source_name) {
  const Source src{source_name};
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw Error(
        located(source_name, doc.ErrorRow(), std::string("malformed XML: ") + doc.ErrorDesc()));
  }
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot") {
    src.fail(robot, "the root element is not <robot>");
  }
  check_elements(src, robot);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const auto urdf_model = urdf::parseURDF(xml);
  if (!urdf_model) {
    throw Error(located(source_name, 0,
                        "urdfdom rejected the model (a missing link, a loop or a bad value)"));
  }
  RobotModel model;
  model.name = urdf_model->getName();
  model.source = source_name;
  add_subtree(*urdf_model, *urdf_model->getRoot(), -1, model, source_name);
  for (auto* e = robot->FirstChildElement("sensor"); e; e = e->NextSiblingElement("sensor")) {
    model.sensors.push_back(parse_sensor(src, e, model));
  }
  return model;
}

RobotModel load_urdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(located(path, 0, "cannot open the URDF file"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_urdf(buffer.str(), path);
}

}  // namespace amosclimb
