#include "sim/physics/mass_properties.h"

#include <Eigen/Geometry>
#include <cmath>

namespace nasgrasp {

MassProperties ComputeMassProperties(const std::vector<TriangleMesh>& parts) {
  double volume = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // integral of x x^T over the volume
  for (const TriangleMesh& part : parts) {
    double v_part = 0.0;
    Eigen::Vector3d m_part = Eigen::Vector3d::Zero();
    Eigen::Matrix3d c_part = Eigen::Matrix3d::Zero();
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      // Tetrahedron (0, a, b, c): volume det/6, centroid (a+b+c)/4,
      // covariance det/120 (A A^T + s s^T) with A = [a b c], s = a + b + c.
      const Eigen::Vector3d a = part.vertices[part.indices[t]].cast<double>();
      const Eigen::Vector3d b = part.vertices[part.indices[t + 1]].cast<double>();
      const Eigen::Vector3d c = part.vertices[part.indices[t + 2]].cast<double>();
      const double det = a.dot(b.cross(c));
      const Eigen::Vector3d s = a + b + c;
      v_part += det / 6.0;
      m_part += det / 24.0 * s;
      c_part += det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
    const double sign = v_part < 0 ? -1.0 : 1.0;  // inward-facing parts flip sign
    volume += sign * v_part;
    first_moment += sign * m_part;
    covariance += sign * c_part;
  }
  MassProperties out;
  out.volume_m3 = volume;
  if (volume <= 0.0) return out;
  out.com = first_moment / volume;
  const Eigen::Matrix3d c_com = covariance / volume - out.com * out.com.transpose();
  out.inertia_per_kg = c_com.trace() * Eigen::Matrix3d::Identity() - c_com;
  return out;
}

}  // namespace nasgrasp
