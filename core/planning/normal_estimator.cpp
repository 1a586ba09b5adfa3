#include "core/planning/normal_estimator.h"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>

#include <chrono>
#include <exception>

#include "core/planning/parallel_chunks.h"
#include "core/planning/scan_plan.h"

namespace specscan::core {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const std::vector<Eigen::Vector3d>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    (*cloud)[i] = pcl::PointXYZ(static_cast<float>(points[i].x()), static_cast<float>(points[i].y()),
                                static_cast<float>(points[i].z()));
  return cloud;
}

// Barycentric coordinates of p in triangle (a, b, c); p lies in the triangle's plane.
Eigen::Vector3d barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  const Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double den = d00 * d11 - d01 * d01;
  if (den <= 0.0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  const double v = (d11 * d20 - d01 * d21) / den;
  const double w = (d00 * d21 - d01 * d20) / den;
  return {1.0 - v - w, v, w};
}

}  // namespace

Result<void> meshNormalsInto(const Mesh& mesh, const SurfaceSamples& samples, const std::vector<int>& indices,
                             NormalSource source, std::vector<Eigen::Vector3d>& out, JobContext* job) {
  if (source != NormalSource::kMeshFace && source != NormalSource::kMeshInterpolated)
    return Error(ErrorCode::kInvalidArgument, "only the mesh normal sources can be written in place");
  if (mesh.faceNormals.size() != mesh.triangles.size() || mesh.vertexNormals.size() != mesh.vertices.size())
    return Error(ErrorCode::kInvalidArgument, "the mesh has no normals (call Mesh::computeNormals)");
  for (int i : indices)
    if (i < 0 || static_cast<size_t>(i) >= samples.size())
      return Error(ErrorCode::kInvalidArgument, "point index " + std::to_string(i) + " is out of range");
  out.resize(indices.size());
  if (job) job->progress(0.0, "normals");
  // Point by point, in chunks over the cores (each point writes only its own normal).
  const std::shared_ptr<CancelToken> token = job ? job->token() : nullptr;
  const bool finished = parallelChunks(indices.size(), 8192, [&](size_t begin, size_t end) {
    if (token && token->isCancelled()) return false;
    for (size_t k = begin; k < end; ++k) {
      const int i = indices[k];
      const int t = samples.triangles[i];
      const Eigen::Vector3d& face = mesh.faceNormals[t];
      if (source == NormalSource::kMeshFace) {
        out[k] = face;
        continue;
      }
      const auto& tri = mesh.triangles[t];
      const Eigen::Vector3d bc =
          barycentric(samples.points[i], mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
      Eigen::Vector3d n = bc[0] * mesh.vertexNormals[tri[0]] + bc[1] * mesh.vertexNormals[tri[1]] +
                          bc[2] * mesh.vertexNormals[tri[2]];
      out[k] = blendOrFaceNormal(n, face);
    }
    return true;
  });
  if (!finished || (token && token->isCancelled())) return JobContext::cancelledError("estimating normals");
  if (job) job->progress(1.0, "normals");
  return {};
}

Result<std::vector<Eigen::Vector3d>> estimateNormals(const Mesh& mesh, const SurfaceSamples& samples,
                                                     const std::vector<int>& indices, NormalSource source,
                                                     int neighbours, JobContext* job) {
  if (mesh.faceNormals.size() != mesh.triangles.size() || mesh.vertexNormals.size() != mesh.vertices.size())
    return Error(ErrorCode::kInvalidArgument, "the mesh has no normals (call Mesh::computeNormals)");
  for (int i : indices)
    if (i < 0 || static_cast<size_t>(i) >= samples.size())
      return Error(ErrorCode::kInvalidArgument, "point index " + std::to_string(i) + " is out of range");
  std::vector<Eigen::Vector3d> normals(indices.size());
  if (job) job->progress(0.0, "normals");

  if (source == NormalSource::kMeshFace || source == NormalSource::kMeshInterpolated) {
    if (auto ok = meshNormalsInto(mesh, samples, indices, source, normals, job); !ok) return ok.error();
    return normals;
  }

  if (neighbours < 3)
    return Error(ErrorCode::kInvalidArgument, "normal estimation needs at least 3 neighbours");
  try {
    std::vector<Eigen::Vector3d> pts(indices.size());
    for (size_t k = 0; k < indices.size(); ++k) pts[k] = samples.points[indices[k]];
    auto cloud = toPcl(pts);
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(2);
    ne.setInputCloud(cloud);
    ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    ne.setKSearch(neighbours);
    pcl::PointCloud<pcl::Normal> out;
    ne.compute(out);  // not cancellable inside PCL; ~1 s per million points on 2 cores
    if (job && job->cancelled()) return JobContext::cancelledError("estimating normals");
    for (size_t k = 0; k < indices.size(); ++k) {
      Eigen::Vector3d n(out[k].normal_x, out[k].normal_y, out[k].normal_z);
      const Eigen::Vector3d& face = mesh.faceNormals[samples.triangles[indices[k]]];
      if (!n.allFinite() || n.norm() < 1e-6) {
        normals[k] = face;  // too few distinct neighbours: fall back to the surface's own normal
        continue;
      }
      n.normalize();
      normals[k] = n.dot(face) < 0 ? Eigen::Vector3d(-n) : n;
    }
  } catch (const std::exception& e) {
    return Error(ErrorCode::kInternal, std::string("PCL normal estimation failed: ") + e.what());
  }
  if (job) job->progress(1.0, "normals");
  return normals;
}

Result<size_t> pclNormalsAndRegionGrowing(const std::vector<Eigen::Vector3d>& points, int neighbours,
                                          double angleThresholdRad, double* normalsSeconds,
                                          double* regionGrowingSeconds) {
  using Clock = std::chrono::steady_clock;
  try {
    auto cloud = toPcl(points);
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    const auto t0 = Clock::now();
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(2);
    ne.setInputCloud(cloud);
    ne.setSearchMethod(tree);
    ne.setKSearch(neighbours);
    pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
    ne.compute(*normals);
    const auto t1 = Clock::now();
    pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> rg;
    rg.setMinClusterSize(1);
    rg.setSearchMethod(tree);
    rg.setNumberOfNeighbours(neighbours);
    rg.setInputCloud(cloud);
    rg.setInputNormals(normals);
    rg.setSmoothnessThreshold(static_cast<float>(angleThresholdRad));
    rg.setCurvatureTestFlag(false);
    std::vector<pcl::PointIndices> clusters;
    rg.extract(clusters);
    const auto t2 = Clock::now();
    if (normalsSeconds) *normalsSeconds = std::chrono::duration<double>(t1 - t0).count();
    if (regionGrowingSeconds) *regionGrowingSeconds = std::chrono::duration<double>(t2 - t1).count();
    return clusters.size();
  } catch (const std::exception& e) {
    return Error(ErrorCode::kInternal, std::string("PCL failed: ") + e.what());
  }
}

}  // namespace specscan::core
