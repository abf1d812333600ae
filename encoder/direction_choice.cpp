#include "encoder/direction_choice.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/octahedral.h"

namespace ergc::encoder {
namespace {

// Directions closer than this (|cos| above it) slice the mesh alike.
const double kSameDirection = std::cos(2.0 * 3.14159265358979323846 / 180.0);

Vec3 with_positive_largest(Vec3 v) {
  const double largest = std::abs(v.x) >= std::abs(v.y) && std::abs(v.x) >= std::abs(v.z) ? v.x
                         : std::abs(v.y) >= std::abs(v.z)                                 ? v.y
                                                                                          : v.z;
  return largest < 0 ? v * -1.0 : v;
}

}  // namespace

std::array<Vec3, 3> principal_axes(const Mesh& mesh) {
  // The second moment of a uniform triangle about the origin is
  // A/12 (sum of v v^T + 9 m m^T), m its centroid; centred on the area's
  // centroid afterwards.
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  double total = 0;
  const Vec3 origin = mesh.positions.empty() ? Vec3{} : mesh.positions.front();
  for (const Triangle& t : mesh.triangles) {
    Eigen::Vector3d v[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = mesh.positions[t[k]] - origin;
      v[k] = {p.x, p.y, p.z};
    }
    const double area = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
    if (!(area > 0)) continue;
    const Eigen::Vector3d m = (v[0] + v[1] + v[2]) / 3;
    moment += area / 12 *
              (v[0] * v[0].transpose() + v[1] * v[1].transpose() + v[2] * v[2].transpose() +
               9 * m * m.transpose());
    first += area * m;
    total += area;
  }
  std::array<Vec3, 3> axes{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  if (!(total > 0)) return axes;
  const Eigen::Vector3d mean = first / total;
  const Eigen::Matrix3d covariance = moment / total - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success) return axes;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = solver.eigenvectors().col(2 - k);  // ascending eigenvalues
    axes[k] = with_positive_largest(Vec3{e.x(), e.y(), e.z()} * (1.0 / e.norm()));
  }
  return axes;
}

std::vector<Vec3> candidate_directions(const Mesh& mesh) {
  std::vector<Vec3> out{Vec3{0, 0, 1}};
  for (const Vec3& axis : principal_axes(mesh)) {
    const Vec3 snapped = octahedral_direction(octahedral_code(axis));
    bool known = false;
    for (const Vec3& d : out) known = known || std::abs(dot(d, snapped)) > kSameDirection;
    if (!known) out.push_back(snapped);
  }
  return out;
}

}  // namespace ergc::encoder
