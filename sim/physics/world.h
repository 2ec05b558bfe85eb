#pragma once
// The physics world: Bullet's deformable multibody world with Z up, a fixed time step and a table
// whose top is the plane z = 0 of the world frame W. Owns every Bullet object it creates.

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/physics/robot_description.h"
#include "sim/physics/soft_object_spec.h"

class btCollisionObject;
class btCollisionShape;
class btMultiBody;
class btMultiBodyConstraint;
class btRigidBody;
class btSoftBody;
class btDeformableMultiBodyDynamicsWorld;

namespace nasgrasp {

/// The version of the simulation's defaults as far as they decide what the dataset labeller's
/// grasps do. Bumped when a change moves its labels (docs/CHANGELOG.md has when): 1, no rolling
/// rows between the pads and an object (WorldConfig::robot_rolling_friction); 2, the solver
/// capped at 400 iterations, the labeller's too (WorldConfig::solver_iterations); 3, the
/// labeller's angular rows judged as contact speeds (WorldConfig::angular_residual_lever_m);
/// 4, a hull on the table takes the top face's normal (WorldConfig::table_contact_known_normal:
/// 19 of 20 scenes' labels identical, one pile settled differently); 5, the labeller's close ends
/// after 8 slow steps, not 12 (LabellerConfig); 6, the labeller closes at 0.25 m/s, ends the
/// close on the fingers' mean speed over 12 steps and holds 0.1 s (LabellerConfig).
/// A dataset records it (DatasetSettings), so a resume never mixes labels made under two physics.
/// Trial-only changes (setting 12's sleeping objects, TrialConfig::sleep_below_mps) leave it alone.
constexpr int kPhysicsVersion = 6;

struct WorldConfig {
  double time_step_s = 1.0 / 240.0;     ///< fixed physics step [s], (0, 0.01]
  /// Most constraint solver iterations per step, >= 1; a step stops earlier once its residual is
  /// below solver_residual_threshold. The cap binds where the solve converges slowly: a light
  /// object squeezed hard between the pads. At 150 a 10 g box gripped at 40 N per pad was dropped
  /// in 2 of 6 trials and at 80 N in 6 of 6, at 400 in none (F / m up to 8,000 m/s^2;
  /// docs/physics.md, setting 13). At 50 the toy block gripped 30-45 degrees off its faces drops
  /// (setting 9).
  int solver_iterations = 400;
  /// The solver stops a step early once every constraint row's last change of velocity, squared,
  /// is below this [(m/s)^2] (pybullet's default).
  double solver_residual_threshold = 1e-3;
  /// How the rolling and spinning friction rows of a robot link's contacts, and of a body a
  /// robot link touches, count in that test: 0 = their change of angular velocity as it is
  /// [rad/s] (Bullet's rule); > 0 = as the speed of a point this far from the contact [m]
  /// (sim/physics/world_solver.h). Bullet's rule kept a light object gripped between the pads iterating
  /// to the cap: its tiny inertia made the pads' spinning rows' residual 100 times the normal
  /// rows', at impulses too small to matter. The labeller uses 0.01 (about the pads' 22 x 15 mm
  /// patch): 43 -> 53 labels/s, agreement with the trial 0.9175 -> 0.925 (docs/physics.md,
  /// setting 14). The trials keep 0 (their baselines were measured with it).
  double angular_residual_lever_m = 0.0;
  double gravity_mps2 = 9.81;           ///< [m/s^2], along -Z of W
  double collision_margin_m = 0.001;    ///< margin of every convex shape [m]
  /// Bullet's multipoint iterations for convex pairs without a polyhedral clipping path (round
  /// shapes against the pads): 0 = one contact point per step. 3 measured: the cylinder's
  /// friction-law threshold at 20 N goes from 85 % to 99 % of the analytic one (docs/physics.md).
  int convex_multipoint_iterations = 3;
  /// Polyhedral pairs (pads, table, hulls) find their contact normal by Bullet's separating-axis
  /// test instead of GJK/EPA. With EPA a pad closing on a thin or many-sided hull (the 5 mm
  /// plate, a 2 cm 32-gon) got a vertical normal, rode over it and pushed it into the table:
  /// the distractors' hand-picked grasps held 15/30, with the test 30/30 (docs/physics.md).
  bool separating_axis_test = true;
  /// The same test between two hulls (objects touching objects: piles). Off: such pairs take
  /// GJK/EPA. The test's cost grows with the product of the two hulls' edges: with it three pile
  /// scenes of the dataset generator took 1.7x as long (docs/physics.md, setting 10), and the rim
  /// problem it fixes is a pad's, not an object's.
  bool object_pairs_separating_axis_test = false;
  /// With the test on: a hull over the table's top face takes that face's normal, which is what
  /// the test finds for it, without searching every face and edge pair of both shapes
  /// (sim/physics/world_table_contact.h; docs/physics.md, setting 15). Off: the test as for any pair.
  bool table_contact_known_normal = true;
  /// Start each step's solve of the arm's and fingers' constraint rows (motors, contacts) from
  /// the last step's impulses (SOLVER_USE_ARTICULATED_WARMSTARTING). The solver then reaches
  /// solver_residual_threshold in fewer iterations: a box trial 7.9 -> 12.1 trials/s; in the
  /// known-answer table the sphere at 20 N and the torsion rows moved (docs/physics.md, setting 9).
  bool articulated_warm_starting = true;
  /// Rolling resistance between the robot's links (the pads) and what they touch. Bullet gives a
  /// pair object rolling friction x pad friction, so every pad contact carried two rolling rows
  /// (solved as a friction cone, with atan2 and sincos) that resist tipping a gripped round
  /// object by 0.5 mm x the grip force: nothing a gripper pad models. Off: those rows are gone and
  /// rolling resistance acts where it is meant to, on the table; box trials 11.9 -> 16.6,
  /// cylinder trials 12.8 -> 20.8 a second in one sim_bench run (docs/physics.md, setting 11).
  bool robot_rolling_friction = false;
  Eigen::Vector3d table_size_m{1.4, 1.2, 0.05};  ///< table slab extents [m]; its top is z = 0
  Eigen::Vector2d table_center_xy_m{0.4, 0.0};   ///< table centre in W [m]
  double table_friction = 0.8;
  double max_body_speed_mps = 50.0;     ///< a body faster than this means the step blew up
  /// Internal physics steps per time step, >= 1. Soft bodies need small steps to stay stable
  /// (dt <~ 0.5 element size sqrt(density / E)); controllers still act once per time step.
  int substeps = 1;
  /// Relative tolerance of the deformable solver's linear solves (Bullet: 1e-8). Measured on the
  /// sponge's 10 N squeeze (`nasgrasp objects check sponge`): 1e-3 -> 16.8 s, 1e-2 -> 7.8 s,
  /// squeezed width 41.1 vs 41.2 mm.
  double deformable_tolerance = 1e-2;
};

/// A joint motor World owns (Bullet's velocity-level PD motor on one degree of freedom).
struct MotorId {
  int value = -1;
};

/// How a motor is made: its force limit and, optionally, Bullet's error reduction and a clamp on
/// the velocity it asks for.
struct JointMotorConfig {
  double max_force_n = 0.0;             ///< [N] or [N m]; impulse per internal step = force * dt
  std::optional<double> erp;            ///< Bullet's default when unset
  std::optional<double> max_speed;      ///< [m/s] or [rad/s]; no clamp when unset
};

/// Surface properties of a body or link.
struct ContactMaterial {
  double friction = 0.5;
  double spinning_friction = 0.0;
  double rolling_friction = 0.0;
  double restitution = 0.0;
};

/// A body of the world: one collision object (a rigid body, a soft body, a multibody link), and
/// the value its pixels carry in a rendered mask. 1 is the table; 0 means "nothing".
struct BodyId {
  int value = 0;
  bool operator==(BodyId other) const { return value == other.value; }
  bool operator!=(BodyId other) const { return value != other.value; }
  bool operator<(BodyId other) const { return value < other.value; }
};

/// What each rendered or simulated body is called and how it looks.
struct BodyInfo {
  BodyId id;
  std::string name;           ///< e.g. "table", "ur5/wrist_3_link", "object"
  std::vector<ShapeDesc> visuals;  ///< in the body's frame (see World::BodyPose)
  bool soft = false;          ///< a soft body: drawn from World::SoftBodySurface, in W
};

/// A multibody built from a RobotDescription. Fixed joints are merged into their parents.
struct MultiBodyHandle {
  btMultiBody* multibody = nullptr;
  std::vector<std::string> joint_names;       ///< by Bullet link index, "" for merged links
  std::vector<double> joint_lower, joint_upper;  ///< by Bullet link index
  std::vector<double> joint_effort, joint_velocity;
  /// Bullet link index (-1 = base) of a description link, and the link frame L in that body's
  /// Bullet frame (its principal inertial frame).
  struct LinkFrame {
    int bullet_link = -1;
    Eigen::Isometry3d X_BodyL = Eigen::Isometry3d::Identity();
  };
  std::vector<std::pair<std::string, LinkFrame>> link_frames;
  std::vector<BodyId> link_bodies;  ///< by Bullet link index + 1 (base first); 0 = no collider

  int LinkIndexOfJoint(const std::string& joint_name) const;   ///< -2 when unknown
  const LinkFrame* FindLinkFrame(const std::string& link_name) const;
};

class World {
 public:
  explicit World(const WorldConfig& config = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Builds `robot` as one btMultiBody with its root link at X_WR. Mimic joints become gear
  /// constraints, limited joints get limit constraints. `materials` maps link names to surface
  /// properties (others get `default_material`).
  MultiBodyHandle& AddMultiBody(
      const RobotDescription& robot, const Eigen::Isometry3d& X_WR, bool fixed_base,
      const ContactMaterial& default_material,
      const std::vector<std::pair<std::string, ContactMaterial>>& materials = {});

  /// Adds a rigid body made of `shapes` (collision = visual) with its frame at X_WO.
  /// `mass_kg` 0 makes it static. `principal_inertia` [kg m^2] (the body frame must then be the
  /// principal frame at the centre of mass); without it Bullet estimates it from the shapes.
  /// Returns the body's instance id.
  BodyId AddRigidBody(const std::string& name, const std::vector<ShapeDesc>& shapes, double mass_kg,
                   const Eigen::Isometry3d& X_WO, const ContactMaterial& material,
                   const Eigen::Vector3d* principal_inertia = nullptr);

  /// Adds a soft body made from `spec` with its object frame at X_WO (standing on the table when
  /// X_WO is on it). Returns the body's instance id.
  /// @throws std::invalid_argument for a spec out of range, naming the field.
  BodyId AddSoftObject(const std::string& name, const SoftObjectSpec& spec,
                    const Eigen::Isometry3d& X_WO);
  /// Mean node position [m] in W.
  Eigen::Vector3d SoftBodyCentroid(BodyId id) const;
  /// Axis-aligned bounds of the nodes in W.
  void SoftBodyBounds(BodyId id, Eigen::Vector3d* lo, Eigen::Vector3d* hi) const;
  /// Extent of the nodes along a unit direction [m] (max - min of their projections).
  double SoftBodyExtent(BodyId id, const Eigen::Vector3d& direction) const;
  /// The largest relative length change |l / l_rest - 1| of any link (edge) of the body: 0 at
  /// rest shape, whatever its pose.
  double SoftBodyMaxLinkStretch(BodyId id) const;
  /// Whether the soft body has a contact with `other` (a rigid body or multibody link).
  bool SoftBodyTouches(BodyId id, BodyId other) const;
  /// The largest principal Green strain over its tetrahedra; `inverted` set when any tetrahedron
  /// turned inside out. 0 for bodies without tetrahedra.
  double SoftBodyMaxStrain(BodyId id, bool* inverted) const;
  /// The current surface triangles in W.
  void SoftBodySurface(BodyId id, TriangleMesh* out) const;
  /// Moves every node by `offset_m` (setting up a drop).
  void TranslateSoftBody(BodyId id, const Eigen::Vector3d& offset_m);
  /// Takes a soft body out of the simulation when no node moves faster than `rest_speed_mps`:
  /// parked, its nodes stop where they are and nothing collides with it. Returns whether it is
  /// parked. A soft body at rest costs several times the UR5 per step (bench/soft_bench), so a
  /// trial parks it while the gripper is far.
  bool ParkSoftBody(BodyId id, double rest_speed_mps);
  /// Puts a parked soft body back into the simulation, at rest where it stopped.
  void UnparkSoftBody(BodyId id);
  bool SoftBodyParked(BodyId id) const;

  /// Adds a motor on the joint of Bullet link `link` of a multibody of this world; World keeps
  /// and steps it until it is destroyed.
  MotorId AddJointMotor(const MultiBodyHandle& body, int link, const JointMotorConfig& config);
  /// Position target [m or rad] with gain kp (fraction of the error corrected per step).
  void SetMotorPositionTarget(MotorId motor, double position, double kp);
  /// Velocity target [m/s or rad/s] with gain kd.
  void SetMotorVelocityTarget(MotorId motor, double velocity, double kd);
  void SetMotorMaxForce(MotorId motor, double max_force_n);
  /// The force [N or N m] the motor applied during the last step.
  double MotorForce(MotorId motor) const;

  /// Advances one fixed step. Returns a reason when the state went numerically wrong
  /// (NaN, a body faster than max_body_speed_mps); the world should then be discarded.
  std::optional<std::string> Step();

  double time_s() const { return time_s_; }
  double time_step_s() const { return config_.time_step_s; }
  /// The step Bullet integrates with: time_step_s / substeps.
  double internal_step_s() const { return config_.time_step_s / config_.substeps; }
  const WorldConfig& config() const { return config_; }

  /// Pose and velocity of a rigid body added with AddRigidBody.
  Eigen::Isometry3d RigidBodyPose(BodyId id) const;
  Eigen::Vector3d RigidBodyLinearVelocity(BodyId id) const;
  void SetRigidBodyPose(BodyId id, const Eigen::Isometry3d& X_WO);
  /// Sets a rigid body's velocity: linear [m/s] of its centre of mass and angular [rad/s], in W.
  void SetRigidBodyVelocity(BodyId id, const Eigen::Vector3d& v_W, const Eigen::Vector3d& w_W);
  /// Stops a resting rigid body and lets Bullet skip it (its contacts with the table too) until
  /// a moving body comes near: Bullet's broadphase pads each bounding box by 5 cm, so within
  /// about 10 cm. Setting its pose or velocity wakes it too. Bodies never fall asleep by
  /// themselves (docs/physics.md, setting 12).
  void PutToSleep(BodyId id);
  bool Asleep(BodyId id) const;

  /// Total normal contact force [N] between two bodies during the last step.
  double NormalForceBetween(BodyId a, BodyId b) const;
  /// Whether two bodies have a contact point closer than `distance_m`.
  bool Touching(BodyId a, BodyId b, double distance_m = 0.002) const;
  /// Largest normal force [N] between `a` and any body in `others` during the last step.
  double NormalForceWithAny(BodyId a, const std::vector<BodyId>& others) const;

  /// Calls f(a, b, normal_force_n, closest_distance_m) once per contact manifold of the last step.
  void ForEachContact(const std::function<void(BodyId, BodyId, double, double)>& f) const;

  const std::vector<BodyInfo>& bodies() const { return bodies_; }
  /// Pose of a body (the frame its visuals are given in) in W.
  Eigen::Isometry3d BodyPose(const BodyInfo& body) const;
  const BodyInfo* FindBody(BodyId id) const;
  /// Pose in W of a description link of a multibody of this world (MultiBodyHandle::FindLinkFrame).
  Eigen::Isometry3d LinkPose(const MultiBodyHandle& body, const MultiBodyHandle::LinkFrame& frame) const;
  /// The name of a body ("?" when unknown).
  std::string BodyName(BodyId id) const;
  BodyId table() const { return BodyId{1}; }

 private:
  struct Impl;
  /// Box-hull pairs with the table take TableContactAlgorithm (WorldConfig::table_contact_known_normal).
  void InstallTableContacts();
  btCollisionShape* MakeShape(const std::vector<ShapeDesc>& shapes,
                              const Eigen::Isometry3d& X_FrameCompound);
  const btCollisionObject* CollisionObject(BodyId id) const;
  BodyId Register(BodyInfo info, btCollisionObject* object);
  btRigidBody* FindRigidBody(BodyId id) const;
  btSoftBody* FindSoftBody(BodyId id) const;
  std::size_t SoftBodyIndex(BodyId id) const;  ///< into the soft bodies' parallel arrays

  WorldConfig config_;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<btDeformableMultiBodyDynamicsWorld> world_;
  std::vector<BodyInfo> bodies_;
  std::vector<std::unique_ptr<MultiBodyHandle>> multibodies_;
  double time_s_ = 0.0;
};

}  // namespace nasgrasp
