#include "core/mesh/mesh.h"

namespace specscan::core {

void Mesh::computeNormals() {
  faceNormals.assign(triangles.size(), Eigen::Vector3d::Zero());
  vertexNormals.assign(vertices.size(), Eigen::Vector3d::Zero());
  for (size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const Eigen::Vector3d cross =
        (vertices[tri[1]] - vertices[tri[0]]).cross(vertices[tri[2]] - vertices[tri[0]]);
    const double len = cross.norm();
    if (len > 0.0) faceNormals[t] = cross / len;
    // The un-normalised cross product is twice the area: summing it weights vertex normals by area.
    for (int k = 0; k < 3; ++k) vertexNormals[tri[k]] += cross;
  }
  for (auto& n : vertexNormals) {
    const double len = n.norm();
    if (len > 0.0) n /= len;
  }
}

Eigen::AlignedBox3d Mesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

double Mesh::triangleArea(size_t t) const {
  const auto& tri = triangles[t];
  return 0.5 * (vertices[tri[1]] - vertices[tri[0]]).cross(vertices[tri[2]] - vertices[tri[0]]).norm();
}

double Mesh::area() const {
  double sum = 0.0;
  for (size_t t = 0; t < triangles.size(); ++t) sum += triangleArea(t);
  return sum;
}

}  // namespace specscan::core
