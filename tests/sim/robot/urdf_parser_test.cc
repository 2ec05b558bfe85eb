#include "sim/robot/urdf_parser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.h"

#include <filesystem>
#include <fstream>

namespace nasgrasp {
namespace {

using ::testing::HasSubstr;

const std::string kRoot = NASGRASP_SOURCE_ROOT;

using nasgrasp::testing::ErrorOf;

TEST(UrdfParserTest, Ur5HasSixRevoluteJointsWithPublishedLimits) {
  const RobotDescription ur5 = ParseUrdfFile(kRoot + "/robots/ur5/ur5.urdf");
  EXPECT_EQ(ur5.name, "ur5");
  int revolute = 0;
  for (const auto& joint : ur5.joints) {
    if (joint.type != JointType::kRevolute) continue;
    ++revolute;
    const bool wrist = joint.name.rfind("wrist", 0) == 0;
    EXPECT_DOUBLE_EQ(joint.effort, wrist ? 28.0 : 150.0) << joint.name;
    EXPECT_NEAR(joint.velocity, M_PI, 1e-5) << joint.name;
  }
  EXPECT_EQ(revolute, 6);
  EXPECT_EQ(ur5.Root().name, "base_link");
  ASSERT_NE(ur5.FindLink("upper_arm_link"), nullptr);
  EXPECT_DOUBLE_EQ(ur5.FindLink("upper_arm_link")->mass, 8.393);
  EXPECT_EQ(ur5.FindLink("upper_arm_link")->collisions.size(), 2u);
}

TEST(UrdfParserTest, GripperFingersMimicEachOther) {
  const RobotDescription gripper = ParseUrdfFile(kRoot + "/robots/gripper/parallel_gripper.urdf");
  const JointDesc* right = gripper.FindJoint("right_finger_joint");
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(right->type, JointType::kPrismatic);
  ASSERT_TRUE(right->mimic.has_value());
  EXPECT_EQ(right->mimic->joint, "left_finger_joint");
  EXPECT_DOUBLE_EQ(right->upper, 0.0425);  // 85 mm stroke over two fingers
}

TEST(UrdfParserTest, AttachGraftsTheGripperOntoTheFlange) {
  RobotDescription robot = ParseUrdfFile(kRoot + "/robots/ur5/ur5.urdf");
  const RobotDescription gripper = ParseUrdfFile(kRoot + "/robots/gripper/parallel_gripper.urdf");
  robot.Attach(gripper, "tool0", Eigen::Isometry3d::Identity(), "gripper_mount");
  EXPECT_EQ(robot.Root().name, "base_link");
  ASSERT_NE(robot.FindJoint("gripper_mount"), nullptr);
  EXPECT_EQ(robot.FindJoint("gripper_mount")->child, "gripper_base");
  EXPECT_THAT(ErrorOf([&] { robot.Attach(gripper, "tool0", {}, "again"); }),
              HasSubstr("already used"));
  EXPECT_THAT(ErrorOf([&] { robot.Attach(gripper, "no_such_link", {}, "x"); }),
              HasSubstr("no link 'no_such_link'"));
}

TEST(UrdfParserTest, MalformedXmlNamesTheFile) {
  const std::string message =
      ErrorOf([] { ParseUrdfString("<robot name='r'><link name='a'>", "broken.urdf", "/tmp"); });
  EXPECT_THAT(message, HasSubstr("broken.urdf"));
  EXPECT_THAT(message, HasSubstr("malformed URDF"));
}

TEST(UrdfParserTest, UnknownJointTypeNamesTheJoint) {
  const std::string xml = R"(<robot name="r">
    <link name="a"/><link name="b"/>
    <joint name="j_weird" type="screw"><parent link="a"/><child link="b"/></joint>
  </robot>)";
  const std::string message = ErrorOf([&] { ParseUrdfString(xml, "weird.urdf", "/tmp"); });
  EXPECT_THAT(message, HasSubstr("weird.urdf"));
  EXPECT_THAT(message, HasSubstr("j_weird"));
}

TEST(UrdfParserTest, FloatingJointIsRejectedWithValidTypes) {
  const std::string xml = R"(<robot name="r">
    <link name="a"/><link name="b"/>
    <joint name="j_float" type="floating"><parent link="a"/><child link="b"/></joint>
  </robot>)";
  const std::string message = ErrorOf([&] { ParseUrdfString(xml, "float.urdf", "/tmp"); });
  EXPECT_THAT(message, HasSubstr("joint 'j_float'"));
  EXPECT_THAT(message, HasSubstr("valid: revolute, continuous, prismatic, fixed"));
}

TEST(UrdfParserTest, MissingMeshNamesFileLinkAndMesh) {
  const std::string xml = R"(<robot name="r">
    <link name="hand">
      <collision><geometry><mesh filename="meshes/nowhere.stl"/></geometry></collision>
    </link>
  </robot>)";
  const std::string message = ErrorOf([&] { ParseUrdfString(xml, "hand.urdf", "/tmp"); });
  EXPECT_THAT(message, HasSubstr("hand.urdf"));
  EXPECT_THAT(message, HasSubstr("link 'hand'"));
  EXPECT_THAT(message, HasSubstr("<collision>"));
  EXPECT_THAT(message, HasSubstr("meshes/nowhere.stl"));
  EXPECT_THAT(message, HasSubstr("not found"));
}

TEST(UrdfParserTest, MeshFileIsLoadedRelativeToTheUrdf) {
  const auto dir = std::filesystem::temp_directory_path() / "nasgrasp_urdf_mesh_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream obj(dir / "tetra.obj");
    obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  }
  const std::string xml = R"(<robot name="r">
    <link name="tip">
      <collision><geometry><mesh filename="tetra.obj" scale="0.1 0.1 0.1"/></geometry></collision>
    </link>
  </robot>)";
  const RobotDescription robot = ParseUrdfString(xml, "tip.urdf", dir.string());
  ASSERT_EQ(robot.links.size(), 1u);
  const ShapeDesc& shape = robot.links[0].collisions.at(0);
  ASSERT_TRUE(shape.mesh);
  EXPECT_EQ(shape.mesh->triangle_count(), 4u);
  EXPECT_NEAR(shape.mesh->Max().x(), 0.1f, 1e-6);
  std::filesystem::remove_all(dir);
}

TEST(UrdfParserTest, NonDiagonalInertiaIsRotatedToPrincipalAxes) {
  const std::string xml = R"(<robot name="r">
    <link name="a"><inertial><mass value="1"/>
      <inertia ixx="2" ixy="1" ixz="0" iyy="2" iyz="0" izz="1"/></inertial></link>
  </robot>)";
  const RobotDescription robot = ParseUrdfString(xml, "inertia.urdf", "/tmp");
  const LinkDesc& link = robot.links[0];
  // Eigenvalues of [[2,1,0],[1,2,0],[0,0,1]] are 1, 1, 3.
  EXPECT_NEAR(link.inertia_diag.sum(), 5.0, 1e-9);
  EXPECT_NEAR(link.inertia_diag.maxCoeff(), 3.0, 1e-9);
  const Eigen::Matrix3d R = link.X_LI.linear();
  const Eigen::Matrix3d back = R * link.inertia_diag.asDiagonal() * R.transpose();
  EXPECT_NEAR(back(0, 1), 1.0, 1e-9);
}

}  // namespace
}  // namespace nasgrasp
