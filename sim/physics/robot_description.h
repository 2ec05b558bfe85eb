#pragma once
// The kinematic and inertial description of a robot, independent of any file format or physics
// engine: the urdf parser fills it, the multibody builder turns it into Bullet bodies, the renderer
// draws its visuals. Frames: L = a link frame, I = a link's principal inertial frame, J = a joint
// frame, S = a shape frame, P = the parent link frame of a joint.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/physics/triangle_mesh.h"

namespace nasgrasp {

/// A collision or visual primitive attached to a link. Cylinders have their axis along S's Z.
struct ShapeDesc {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full extents [m] (kBox)
  double radius = 0.0;                                 ///< [m] (kCylinder, kSphere)
  double length = 0.0;                                 ///< [m] along Z of S (kCylinder)
  std::string mesh_path;                               ///< resolved file path (kMesh)
  std::shared_ptr<const TriangleMesh> mesh;            ///< vertices already scaled, in S (kMesh)
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};        ///< visual colour, linear [0, 1]
};

struct LinkDesc {
  std::string name;
  double mass = 0.0;                                   ///< [kg]
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();  ///< principal inertial frame in L
  Eigen::Vector3d inertia_diag = Eigen::Vector3d::Zero();  ///< principal moments [kg m^2] in I
  std::vector<ShapeDesc> collisions;
  std::vector<ShapeDesc> visuals;
};

enum class JointType { kRevolute, kPrismatic, kFixed };

struct MimicDesc {
  std::string joint;        ///< the joint that is followed
  double multiplier = 1.0;  ///< q = multiplier * q_followed + offset
  double offset = 0.0;
};

struct JointDesc {
  std::string name;
  JointType type = JointType::kFixed;
  std::string parent;
  std::string child;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();       ///< unit axis in J
  double lower = 0.0;     ///< [rad] or [m]
  double upper = 0.0;     ///< [rad] or [m]
  double velocity = 0.0;  ///< limit [rad/s] or [m/s]
  double effort = 0.0;    ///< limit [N m] or [N]
  std::optional<MimicDesc> mimic;
};

/// A tree of links joined by joints. The child link of a joint has the joint frame J as its frame L.
struct RobotDescription {
  std::string name;
  std::string source;  ///< the file it came from, for error messages
  std::vector<LinkDesc> links;
  std::vector<JointDesc> joints;

  const LinkDesc* FindLink(const std::string& link_name) const;
  const JointDesc* FindJoint(const std::string& joint_name) const;
  /// The link that is nobody's child.
  /// @throws std::runtime_error when there is not exactly one.
  const LinkDesc& Root() const;
  /// Joints whose parent is `link_name`, in file order.
  std::vector<const JointDesc*> ChildJoints(const std::string& link_name) const;

  /// Grafts `child`'s tree onto `parent_link` of this robot with a fixed joint at X_PC.
  /// @throws std::runtime_error when the parent link is unknown or a name would be duplicated.
  void Attach(const RobotDescription& child, const std::string& parent_link,
              const Eigen::Isometry3d& X_PC, const std::string& joint_name);
};

}  // namespace nasgrasp
