#include "sim/physics/robot_description.h"

#include <set>
#include <stdexcept>

namespace nasgrasp {

const LinkDesc* RobotDescription::FindLink(const std::string& link_name) const {
  for (const auto& link : links) {
    if (link.name == link_name) return &link;
  }
  return nullptr;
}

const JointDesc* RobotDescription::FindJoint(const std::string& joint_name) const {
  for (const auto& joint : joints) {
    if (joint.name == joint_name) return &joint;
  }
  return nullptr;
}

const LinkDesc& RobotDescription::Root() const {
  std::set<std::string> children;
  for (const auto& joint : joints) children.insert(joint.child);
  const LinkDesc* root = nullptr;
  for (const auto& link : links) {
    if (children.count(link.name)) continue;
    if (root != nullptr) {
      throw std::runtime_error(source + ": robot '" + name + "' has two root links, '" + root->name +
                               "' and '" + link.name + "'");
    }
    root = &link;
  }
  if (root == nullptr) throw std::runtime_error(source + ": robot '" + name + "' has no root link");
  return *root;
}

std::vector<const JointDesc*> RobotDescription::ChildJoints(const std::string& link_name) const {
  std::vector<const JointDesc*> result;
  for (const auto& joint : joints) {
    if (joint.parent == link_name) result.push_back(&joint);
  }
  return result;
}

void RobotDescription::Attach(const RobotDescription& child, const std::string& parent_link,
                              const Eigen::Isometry3d& X_PC, const std::string& joint_name) {
  if (FindLink(parent_link) == nullptr) {
    throw std::runtime_error(source + ": cannot attach '" + child.name + "': no link '" +
                             parent_link + "'");
  }
  for (const auto& link : child.links) {
    if (FindLink(link.name) != nullptr) {
      throw std::runtime_error(child.source + ": link name '" + link.name + "' already used by '" +
                               name + "'");
    }
  }
  for (const auto& joint : child.joints) {
    if (FindJoint(joint.name) != nullptr || joint.name == joint_name) {
      throw std::runtime_error(child.source + ": joint name '" + joint.name + "' already used by '" +
                               name + "'");
    }
  }
  JointDesc mount;
  mount.name = joint_name;
  mount.type = JointType::kFixed;
  mount.parent = parent_link;
  mount.child = child.Root().name;
  mount.X_PJ = X_PC;
  links.insert(links.end(), child.links.begin(), child.links.end());
  joints.push_back(mount);
  joints.insert(joints.end(), child.joints.begin(), child.joints.end());
}

}  // namespace nasgrasp
