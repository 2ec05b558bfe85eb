#include "sim/robot/urdf_parser.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace nasgrasp {
namespace {

// urdfdom reports what is wrong through console_bridge; collect those lines so the exception can
// carry them. console_bridge's handler is process-wide, hence the lock.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) lines_.push_back(text);
  }
  std::string Joined() const {
    std::string out;
    for (const auto& line : lines_) out += (out.empty() ? "" : "; ") + line;
    return out;
  }

 private:
  std::vector<std::string> lines_;
};

std::mutex& ParserMutex() {
  static std::mutex mutex;
  return mutex;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

std::string ResolveMeshPath(const std::string& filename, const std::string& base_dir) {
  std::string path = filename;
  const std::string file_prefix = "file://";
  if (path.rfind(file_prefix, 0) == 0) path = path.substr(file_prefix.size());
  if (path.rfind("package://", 0) == 0) return path;  // reported as not found by the caller
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
  return p.lexically_normal().string();
}

ShapeDesc ConvertGeometry(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin,
                          const std::string& where, const std::string& base_dir) {
  if (!geometry) throw std::runtime_error(where + ": has no <geometry>");
  ShapeDesc shape;
  shape.X_LS = ToIsometry(origin);
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      shape.kind = ShapeDesc::Kind::kBox;
      shape.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      if (shape.box_size.minCoeff() <= 0.0) {
        throw std::runtime_error(where + ": <box size> must be positive");
      }
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      shape.kind = ShapeDesc::Kind::kCylinder;
      shape.radius = cylinder.radius;
      shape.length = cylinder.length;
      if (shape.radius <= 0.0 || shape.length <= 0.0) {
        throw std::runtime_error(where + ": <cylinder radius/length> must be positive");
      }
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(*geometry);
      shape.kind = ShapeDesc::Kind::kSphere;
      shape.radius = sphere.radius;
      if (shape.radius <= 0.0) throw std::runtime_error(where + ": <sphere radius> must be positive");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
      shape.kind = ShapeDesc::Kind::kMesh;
      shape.mesh_path = ResolveMeshPath(mesh.filename, base_dir);
      if (!std::filesystem::exists(shape.mesh_path)) {
        throw std::runtime_error(where + ": <mesh filename=\"" + mesh.filename +
                                 "\"> not found (looked for " + shape.mesh_path + ")");
      }
      try {
        shape.mesh = std::make_shared<TriangleMesh>(LoadTriangleMesh(
            shape.mesh_path, Eigen::Vector3f(static_cast<float>(mesh.scale.x),
                                             static_cast<float>(mesh.scale.y),
                                             static_cast<float>(mesh.scale.z))));
      } catch (const std::exception& e) {
        throw std::runtime_error(where + ": " + e.what());
      }
      break;
    }
  }
  return shape;
}

LinkDesc ConvertLink(const urdf::Link& link, const std::string& source,
                     const std::string& base_dir) {
  LinkDesc out;
  out.name = link.name;
  const std::string where = source + ": link '" + link.name + "'";
  if (link.inertial) {
    const urdf::Inertial& inertial = *link.inertial;
    if (!(inertial.mass >= 0.0)) throw std::runtime_error(where + ": <mass> must be >= 0");
    out.mass = inertial.mass;
    Eigen::Matrix3d inertia;
    inertia << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz,
        inertial.ixz, inertial.iyz, inertial.izz;
    // Bullet wants principal moments: rotate the inertial frame onto the principal axes.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
    Eigen::Matrix3d R_IP = eigen.eigenvectors();
    if (R_IP.determinant() < 0) R_IP.col(2) *= -1.0;
    out.X_LI = ToIsometry(inertial.origin);
    out.X_LI.linear() = out.X_LI.linear() * R_IP;
    out.inertia_diag = eigen.eigenvalues();
    if (out.inertia_diag.minCoeff() < 0.0) {
      throw std::runtime_error(where + ": <inertia> is not positive semi-definite");
    }
  }
  int index = 0;
  for (const auto& collision : link.collision_array) {
    out.collisions.push_back(ConvertGeometry(collision->geometry, collision->origin,
                                             where + " <collision> #" + std::to_string(index++),
                                             base_dir));
  }
  index = 0;
  for (const auto& visual : link.visual_array) {
    ShapeDesc shape = ConvertGeometry(visual->geometry, visual->origin,
                                      where + " <visual> #" + std::to_string(index++), base_dir);
    if (visual->material) {
      const auto& c = visual->material->color;
      shape.rgba = Eigen::Vector4f(c.r, c.g, c.b, c.a);
    }
    out.visuals.push_back(shape);
  }
  return out;
}

JointDesc ConvertJoint(const urdf::Joint& joint, const std::string& source) {
  JointDesc out;
  out.name = joint.name;
  out.parent = joint.parent_link_name;
  out.child = joint.child_link_name;
  out.X_PJ = ToIsometry(joint.parent_to_joint_origin_transform);
  out.axis_J = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  const std::string where = source + ": joint '" + joint.name + "'";
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      out.type = JointType::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      out.type = JointType::kRevolute;
      break;
    case urdf::Joint::PRISMATIC:
      out.type = JointType::kPrismatic;
      break;
    case urdf::Joint::FIXED:
      out.type = JointType::kFixed;
      break;
    default:
      throw std::runtime_error(where +
                               ": unsupported joint type (valid: revolute, continuous, "
                               "prismatic, fixed)");
  }
  if (out.type != JointType::kFixed) {
    if (out.axis_J.norm() < 1e-9) throw std::runtime_error(where + ": <axis> is zero");
    out.axis_J.normalize();
  }
  if (joint.limits) {
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
    out.velocity = joint.limits->velocity;
    out.effort = joint.limits->effort;
  }
  if (joint.type == urdf::Joint::CONTINUOUS) {
    out.lower = -1e9;
    out.upper = 1e9;
  }
  if (out.type != JointType::kFixed && out.lower > out.upper) {
    throw std::runtime_error(where + ": <limit lower> exceeds upper");
  }
  if (joint.mimic) {
    out.mimic = MimicDesc{joint.mimic->joint_name, joint.mimic->multiplier, joint.mimic->offset};
  }
  return out;
}

}  // namespace

RobotDescription ParseUrdfString(const std::string& xml, const std::string& source_name,
                                 const std::string& base_dir) {
  urdf::ModelInterfaceSharedPtr model;
  std::string messages;
  {
    std::lock_guard<std::mutex> lock(ParserMutex());
    CollectingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, "", 0);
    }
    console_bridge::restorePreviousOutputHandler();
    messages = handler.Joined();
  }
  if (!model) {
    throw std::runtime_error(source_name + ": malformed URDF" +
                             (messages.empty() ? std::string() : ": " + messages));
  }
  RobotDescription robot;
  robot.name = model->getName();
  robot.source = source_name;
  // Keep the links in tree order (parents before children) so builders can go front to back.
  std::vector<urdf::LinkConstSharedPtr> stack{model->getRoot()};
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    robot.links.push_back(ConvertLink(*link, source_name, base_dir));
    for (auto it = link->child_joints.rbegin(); it != link->child_joints.rend(); ++it) {
      robot.joints.push_back(ConvertJoint(**it, source_name));
    }
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) {
      stack.push_back(*it);
    }
  }
  for (const auto& joint : robot.joints) {
    if (joint.mimic && robot.FindJoint(joint.mimic->joint) == nullptr) {
      throw std::runtime_error(source_name + ": joint '" + joint.name + "' <mimic joint=\"" +
                               joint.mimic->joint + "\"> names no joint");
    }
  }
  return robot;
}

RobotDescription ParseUrdfFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open URDF file");
  std::stringstream text;
  text << file.rdbuf();
  return ParseUrdfString(text.str(), path,
                         std::filesystem::path(path).parent_path().string());
}

}  // namespace nasgrasp
