// The triangle mesh every stage of SpecScan works on.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace specscan::core {

/// An indexed triangle mesh in metres, in the part frame.
/// Triangles are counter-clockwise seen from outside (outward normals) when the source was consistent.
/// Not thread-safe for concurrent modification; concurrent reads are fine.
struct Mesh {
  std::string name;                          ///< what the user called it (file name or demo name)
  std::vector<Eigen::Vector3d> vertices;     ///< metres
  std::vector<Eigen::Vector3i> triangles;    ///< indices into vertices
  std::vector<Eigen::Vector3d> faceNormals;  ///< unit, one per triangle (filled by computeNormals)
  std::vector<Eigen::Vector3d>
      vertexNormals;  ///< unit, area-weighted, one per vertex (filled by computeNormals)

  size_t vertexCount() const { return vertices.size(); }
  size_t triangleCount() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }

  /// Recomputes face normals and area-weighted vertex normals. A zero-area face gets a zero normal.
  void computeNormals();

  /// Axis-aligned bounding box of the vertices (empty box for an empty mesh).
  Eigen::AlignedBox3d bounds() const;

  /// Total surface area in m^2.
  double area() const;

  /// Area of triangle t in m^2.
  double triangleArea(size_t t) const;
};

}  // namespace specscan::core
