// World's soft bodies: Bullet deformables built from a SoftObjectSpec (explicit integration,
// face contacts, the pitfalls of Bullet 3.24 listed in ../shared/STACK_NOTES.md).

#include <BulletSoftBody/btDeformableGravityForce.h>
#include <BulletSoftBody/btDeformableMassSpringForce.h>
#include <BulletSoftBody/btDeformableNeoHookeanForce.h>
#include <BulletSoftBody/btSoftBodyHelpers.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sim/physics/bullet_conversions.h"
#include "sim/physics/world_internal.h"

namespace nasgrasp {
namespace {

using internal::ToBt;
using internal::ToEigen;

void ValidateSpec(const std::string& name, const SoftObjectSpec& s) {
  std::string problems;
  auto check = [&](bool ok, const std::string& message) {
    if (!ok) problems += (problems.empty() ? "" : "; ") + message;
  };
  check(s.size_m.minCoeff() > 0 || s.shape != SoftObjectSpec::Shape::kBox,
        "soft.size_m must be positive");
  check(s.cells.minCoeff() >= 1 && s.cells.maxCoeff() <= 64, "soft.cells must be in 1..64");
  check(s.mass_kg > 0, "soft.mass_kg must be positive");
  check(s.model != SoftObjectSpec::Model::kVolume || s.youngs_modulus_pa > 0,
        "soft.youngs_modulus_pa must be positive");
  check(s.poisson_ratio >= 0 && s.poisson_ratio < 0.5, "soft.poisson_ratio must be in [0, 0.5)");
  check(s.friction >= 0, "soft.friction must be >= 0");
  check(s.margin_m > 0 && s.margin_m < 0.02, "soft.margin_m must be in (0, 0.02) m");
  if (!problems.empty()) throw std::invalid_argument("soft object '" + name + "': " + problems);
}

// A regular grid of cubes, each cut into six tetrahedra around its main diagonal (conforming
// across cubes), built directly (Bullet's TetGen reader prints to stdout). Tetrahedra are
// positively oriented, with links along their edges and the boundary faces for contacts.
btSoftBody* TetrahedralGrid(btSoftBodyWorldInfo& info, const SoftObjectSpec& s) {
  const int nx = s.cells.x(), ny = s.cells.y(), nz = s.cells.z();
  auto index = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  std::vector<btVector3> positions;
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        positions.emplace_back(static_cast<btScalar>(s.size_m.x() * (static_cast<double>(i) / nx - 0.5)),
                               static_cast<btScalar>(s.size_m.y() * (static_cast<double>(j) / ny - 0.5)),
                               static_cast<btScalar>(s.size_m.z() * static_cast<double>(k) / nz));
      }
    }
  }
  auto* body = new btSoftBody(&info, static_cast<int>(positions.size()), positions.data(), nullptr);
  const int permutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        for (const auto& p : permutations) {
          int c[3] = {0, 0, 0};
          int v[4];
          v[0] = index(i, j, k);
          for (int step = 0; step < 3; ++step) {
            c[p[step]] = 1;
            v[step + 1] = index(i + c[0], j + c[1], k + c[2]);
          }
          // Odd permutations give negatively oriented tetrahedra: swap two vertices.
          const bool odd = (p[0] == 0 && p[1] == 2) || (p[0] == 1 && p[1] == 0) ||
                           (p[0] == 2 && p[1] == 1);
          if (odd) std::swap(v[2], v[3]);
          body->appendTetra(v[0], v[1], v[2], v[3]);
          for (int a = 0; a < 4; ++a) {
            for (int b = a + 1; b < 4; ++b) body->appendLink(v[a], v[b], nullptr, true);
          }
        }
      }
    }
  }
  body->initializeDmInverse();
  body->m_tetraScratches.resize(body->m_tetras.size());
  body->m_tetraScratchesTn.resize(body->m_tetras.size());
  btSoftBodyHelpers::generateBoundaryFaces(body);
  return body;
}

// Closed box or open tube surfaces as triangle lists in the object frame.
void ShellSurface(const SoftObjectSpec& s, std::vector<btScalar>* vertices,
                  std::vector<int>* triangles) {
  std::map<std::tuple<long, long, long>, int> lookup;
  auto vertex = [&](const Eigen::Vector3d& p) {
    const auto key = std::make_tuple(std::lround(p.x() * 1e6), std::lround(p.y() * 1e6),
                                     std::lround(p.z() * 1e6));
    auto found = lookup.find(key);
    if (found != lookup.end()) return found->second;
    const int id = static_cast<int>(vertices->size() / 3);
    vertices->insert(vertices->end(), {static_cast<btScalar>(p.x()), static_cast<btScalar>(p.y()),
                                       static_cast<btScalar>(p.z())});
    lookup[key] = id;
    return id;
  };
  auto quad = [&](int a, int b, int c, int d) {
    triangles->insert(triangles->end(), {a, b, c, a, c, d});
  };
  if (s.shape == SoftObjectSpec::Shape::kTube) {
    const int around = s.cells.x(), rings = s.cells.z();
    const double r = 0.5 * s.size_m.x(), h = s.size_m.z();
    for (int k = 0; k < rings; ++k) {
      for (int a = 0; a < around; ++a) {
        auto p = [&](int aa, int kk) {
          const double t = 2 * M_PI * aa / around;
          return vertex({r * std::cos(t), r * std::sin(t), h * kk / rings});
        };
        quad(p(a, k), p(a + 1, k), p(a + 1, k + 1), p(a, k + 1));
      }
    }
    return;
  }
  // Box: each face a grid of cells; shared edge vertices are merged.
  const Eigen::Vector3d half(0.5 * s.size_m.x(), 0.5 * s.size_m.y(), 0.0);
  const Eigen::Vector3d lo(-half.x(), -half.y(), 0.0), hi(half.x(), half.y(), s.size_m.z());
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = s.cells[u], nv = s.cells[v];
    for (int side = 0; side < 2; ++side) {
      for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
          auto p = [&](int ii, int jj) {
            Eigen::Vector3d q;
            q[axis] = side ? hi[axis] : lo[axis];
            q[u] = lo[u] + (hi[u] - lo[u]) * ii / nu;
            q[v] = lo[v] + (hi[v] - lo[v]) * jj / nv;
            return vertex(q);
          };
          if (side) {
            quad(p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
          } else {
            quad(p(i, j), p(i, j + 1), p(i + 1, j + 1), p(i + 1, j));
          }
        }
      }
    }
  }
}

}  // namespace

btSoftBody* World::FindSoftBody(BodyId id) const { return impl_->soft_bodies[SoftBodyIndex(id)].get(); }

BodyId World::AddSoftObject(const std::string& name, const SoftObjectSpec& spec,
                         const Eigen::Isometry3d& X_WO) {
  ValidateSpec(name, spec);
  btSoftBodyWorldInfo& info = world_->getWorldInfo();
  btSoftBody* raw = nullptr;
  using Model = SoftObjectSpec::Model;
  if (spec.model == Model::kVolume) {
    raw = TetrahedralGrid(info, spec);
  } else if (spec.model == Model::kCloth) {
    const double hx = 0.5 * spec.size_m.x(), hy = 0.5 * spec.size_m.y();
    raw = btSoftBodyHelpers::CreatePatch(info, btVector3(-hx, -hy, 0), btVector3(hx, -hy, 0),
                                         btVector3(-hx, hy, 0), btVector3(hx, hy, 0),
                                         spec.cells.x() + 1, spec.cells.y() + 1, 0, true);
  } else {
    std::vector<btScalar> vertices;
    std::vector<int> triangles;
    ShellSurface(spec, &vertices, &triangles);
    raw = btSoftBodyHelpers::CreateFromTriMesh(info, vertices.data(), triangles.data(),
                                               static_cast<int>(triangles.size() / 3));
  }
  std::unique_ptr<btSoftBody> body(raw);
  body->transform(ToBt(X_WO));
  if (spec.model == Model::kVolume) {
    body->setVolumeMass(static_cast<btScalar>(spec.mass_kg));
  } else {
    body->generateBendingConstraints(2);
    body->setTotalMass(static_cast<btScalar>(spec.mass_kg), true);
  }
  body->getCollisionShape()->setMargin(static_cast<btScalar>(spec.margin_m));
  body->m_cfg.kKHR = 1;
  body->m_cfg.kCHR = 1;
  body->m_cfg.kDF = static_cast<btScalar>(spec.friction);
  // Face contacts only: node contacts with multibody links give NaN in 3.24.
  body->m_cfg.collisions =
      btSoftBody::fCollision::SDF_RD | btSoftBody::fCollision::SDF_RDF | btSoftBody::fCollision::SDF_MDF;
  body->m_sleepingThreshold = 0;
  body->setActivationState(DISABLE_DEACTIVATION);
  world_->addSoftBody(body.get());

  const btVector3 gravity(0, 0, static_cast<btScalar>(-config_.gravity_mps2));
  std::vector<btDeformableLagrangianForce*> body_forces;
  auto add_force = [&](std::unique_ptr<btDeformableLagrangianForce> force) {
    world_->addForce(body.get(), force.get());
    body_forces.push_back(force.get());
    impl_->forces.push_back(std::move(force));
  };
  add_force(std::make_unique<btDeformableGravityForce>(gravity));
  if (spec.model == Model::kVolume) {
    const double E = spec.youngs_modulus_pa, nu = spec.poisson_ratio;
    const double mu = E / (2 * (1 + nu));
    const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
    // Bullet's force is the stable Neo-Hookean energy of Smith et al. (2018), which matches linear
    // elasticity at small strain only with its own parameters mu' = 4/3 mu and lambda' = lambda +
    // 5/6 mu. Given the plain Lame parameters, a sponge of E = 30 kPa was 0.68x as stiff as
    // E A / L under a plate (docs/physics.md, squeeze stiffness).
    add_force(std::make_unique<btDeformableNeoHookeanForce>(
        static_cast<btScalar>(4.0 / 3.0 * mu), static_cast<btScalar>(lambda + 5.0 / 6.0 * mu),
        static_cast<btScalar>(spec.elastic_damping)));
  } else {
    add_force(std::make_unique<btDeformableMassSpringForce>(
        static_cast<btScalar>(spec.spring_stiffness), static_cast<btScalar>(spec.spring_damping),
        true, static_cast<btScalar>(spec.bending_stiffness)));
  }

  BodyInfo info_entry;
  info_entry.name = name;
  info_entry.soft = true;
  ShapeDesc colour;  // carries the colour only; the geometry comes from the nodes
  colour.rgba = spec.rgba;
  info_entry.visuals.push_back(colour);
  const BodyId id = Register(info_entry, body.get());
  impl_->soft_body_ids.push_back(id);
  impl_->soft_bodies.push_back(std::move(body));
  impl_->soft_body_forces.push_back(body_forces);
  impl_->soft_body_parked.push_back(false);
  return id;
}

Eigen::Vector3d World::SoftBodyCentroid(BodyId id) const {
  const btSoftBody* body = FindSoftBody(id);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < body->m_nodes.size(); ++i) sum += ToEigen(body->m_nodes[i].m_x);
  return sum / std::max(1, body->m_nodes.size());
}

void World::SoftBodyBounds(BodyId id, Eigen::Vector3d* lo, Eigen::Vector3d* hi) const {
  const btSoftBody* body = FindSoftBody(id);
  *lo = Eigen::Vector3d::Constant(1e9);
  *hi = Eigen::Vector3d::Constant(-1e9);
  for (int i = 0; i < body->m_nodes.size(); ++i) {
    const Eigen::Vector3d p = ToEigen(body->m_nodes[i].m_x);
    *lo = lo->cwiseMin(p);
    *hi = hi->cwiseMax(p);
  }
}

double World::SoftBodyExtent(BodyId id, const Eigen::Vector3d& direction) const {
  const btSoftBody* body = FindSoftBody(id);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < body->m_nodes.size(); ++i) {
    const double s = ToEigen(body->m_nodes[i].m_x).dot(direction);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return hi - lo;
}

double World::SoftBodyMaxLinkStretch(BodyId id) const {
  const btSoftBody* body = FindSoftBody(id);
  double worst = 0.0;
  for (int i = 0; i < body->m_links.size(); ++i) {
    const btSoftBody::Link& link = body->m_links[i];
    const double length = (link.m_n[1]->m_x - link.m_n[0]->m_x).length();
    if (link.m_rl > 0) worst = std::max(worst, std::abs(length / link.m_rl - 1.0));
  }
  return worst;
}

bool World::SoftBodyTouches(BodyId id, BodyId other_id) const {
  const btSoftBody* body = FindSoftBody(id);
  const btCollisionObject* other = CollisionObject(other_id);
  for (int i = 0; i < body->m_faceRigidContacts.size(); ++i) {
    if (body->m_faceRigidContacts[i].m_cti.m_colObj == other) return true;
  }
  for (int i = 0; i < body->m_nodeRigidContacts.size(); ++i) {
    if (body->m_nodeRigidContacts[i].m_cti.m_colObj == other) return true;
  }
  return false;
}

double World::SoftBodyMaxStrain(BodyId id, bool* inverted) const {
  const btSoftBody* body = FindSoftBody(id);
  double worst = 0.0;
  if (inverted != nullptr) *inverted = false;
  for (int t = 0; t < body->m_tetras.size(); ++t) {
    const btSoftBody::Tetra& tetra = body->m_tetras[t];
    Eigen::Matrix3d Ds;
    for (int c = 0; c < 3; ++c) Ds.col(c) = ToEigen(tetra.m_n[c + 1]->m_x - tetra.m_n[0]->m_x);
    Eigen::Matrix3d Dm_inverse;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) Dm_inverse(r, c) = tetra.m_Dm_inverse[r][c];
    }
    const Eigen::Matrix3d F = Ds * Dm_inverse;
    if (F.determinant() <= 0 && inverted != nullptr) *inverted = true;
    const Eigen::Matrix3d E = 0.5 * (F.transpose() * F - Eigen::Matrix3d::Identity());
    const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(E).eigenvalues();
    worst = std::max(worst, principal.cwiseAbs().maxCoeff());
  }
  return worst;
}

void World::SoftBodySurface(BodyId id, TriangleMesh* out) const {
  const btSoftBody* body = FindSoftBody(id);
  out->vertices.resize(body->m_nodes.size());
  for (int i = 0; i < body->m_nodes.size(); ++i) {
    const btVector3& x = body->m_nodes[i].m_x;
    out->vertices[i] = Eigen::Vector3f(x.x(), x.y(), x.z());
  }
  out->indices.clear();
  const btSoftBody::Node* first = &body->m_nodes[0];
  for (int f = 0; f < body->m_faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      out->indices.push_back(static_cast<std::uint32_t>(body->m_faces[f].m_n[k] - first));
    }
  }
}

void World::TranslateSoftBody(BodyId id, const Eigen::Vector3d& offset_m) {
  btSoftBody* body = FindSoftBody(id);
  btTransform shift = btTransform::getIdentity();
  shift.setOrigin(ToBt(offset_m));
  body->transform(shift);
}

std::size_t World::SoftBodyIndex(BodyId id) const {
  for (std::size_t i = 0; i < impl_->soft_body_ids.size(); ++i) {
    if (impl_->soft_body_ids[i] == id) return i;
  }
  throw std::out_of_range("no soft body with id " + std::to_string(id.value));
}

bool World::ParkSoftBody(BodyId id, double rest_speed_mps) {
  const std::size_t i = SoftBodyIndex(id);
  if (impl_->soft_body_parked[i]) return true;
  btSoftBody* body = impl_->soft_bodies[i].get();
  for (int n = 0; n < body->m_nodes.size(); ++n) {
    if (body->m_nodes[n].m_v.length() > rest_speed_mps) return false;
  }
  for (int n = 0; n < body->m_nodes.size(); ++n) {
    body->m_nodes[n].m_v.setZero();
    body->m_nodes[n].m_vn.setZero();
  }
  body->m_faceRigidContacts.clear();
  body->m_nodeRigidContacts.clear();
  world_->removeSoftBody(body);  // also takes it out of its forces and the solver's indices
  impl_->soft_body_parked[i] = true;
  return true;
}

void World::UnparkSoftBody(BodyId id) {
  const std::size_t i = SoftBodyIndex(id);
  if (!impl_->soft_body_parked[i]) return;
  btSoftBody* body = impl_->soft_bodies[i].get();
  world_->addSoftBody(body);
  // Bullet merges forces by type: each goes back to the force object it was first added to.
  for (btDeformableLagrangianForce* force : impl_->soft_body_forces[i]) world_->addForce(body, force);
  impl_->soft_body_parked[i] = false;
}

bool World::SoftBodyParked(BodyId id) const { return impl_->soft_body_parked[SoftBodyIndex(id)]; }

}  // namespace nasgrasp
