#include "core/mesh/assimp_reader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>

#include <exception>

namespace specscan::core {
namespace {

// Forwards assimp's progress and lets the user abort a long parse (assimp stops when Update returns false).
class JobProgress : public Assimp::ProgressHandler {
 public:
  explicit JobProgress(JobContext* job) : job_(job) {}
  bool Update(float percentage) override {
    if (!job_) return true;
    if (percentage >= 0.0f) job_->progress(0.9 * percentage, "reading mesh");
    return !job_->cancelled();
  }

 private:
  JobContext* job_;
};

size_t countTriangles(const aiNode* node, const aiScene* scene) {
  size_t n = 0;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
    if (m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) {
      for (unsigned f = 0; f < m->mNumFaces; ++f) n += m->mFaces[f].mNumIndices == 3 ? 1 : 0;
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) n += countTriangles(node->mChildren[c], scene);
  return n;
}

void appendNode(const aiNode* node, const aiScene* scene, const aiMatrix4x4& parent, Mesh& out) {
  const aiMatrix4x4 world = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D p = world * m->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                 base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) appendNode(node->mChildren[c], scene, world, out);
}

}  // namespace

const std::vector<std::string>& assimpExtensions() {
  static const std::vector<std::string> exts = {"stl", "obj", "ply", "off", "gltf", "glb", "dae", "3mf"};
  return exts;
}

Result<AssimpMesh> readWithAssimp(const std::string& path, const std::string& lowerExt, size_t maxTriangles,
                                  JobContext* job) {
  try {
    Assimp::Importer importer;
    importer.SetProgressHandler(new JobProgress(job));  // the importer owns and deletes it
    // Points and lines are split off and removed: only surfaces are inspected.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (job && job->cancelled()) return JobContext::cancelledError("reading " + path);
    if (!scene || !scene->mRootNode) {
      std::string why = importer.GetErrorString();
      if (why.empty()) why = "unknown reason";
      // A well-formed file without faces (e.g. an OBJ of bare vertices) fails assimp's validation.
      if (why.find("no faces") != std::string::npos)
        return Error(ErrorCode::kEmpty, "the file contains no triangles (no surface mesh)");
      return Error(ErrorCode::kCorruptData, "cannot parse the file as ." + lowerExt + ": " + why);
    }
    const size_t triangles = countTriangles(scene->mRootNode, scene);
    if (triangles == 0) return Error(ErrorCode::kEmpty, "the file contains no triangles (no surface mesh)");
    if (triangles > maxTriangles)
      return Error(ErrorCode::kLimitExceeded, "the mesh has " + std::to_string(triangles) +
                                                  " triangles, above the configured limit of " +
                                                  std::to_string(maxTriangles));

    AssimpMesh result;
    result.mesh.vertices.reserve(triangles * 3);
    result.mesh.triangles.reserve(triangles);
    appendNode(scene->mRootNode, scene, aiMatrix4x4(), result.mesh);

    // glTF is metres and +Y up by specification; assimp brings COLLADA to +Y up and applies its <unit>.
    const bool yUp = lowerExt == "gltf" || lowerExt == "glb" || lowerExt == "dae";
    if (lowerExt == "gltf" || lowerExt == "glb") result.metresPerUnit = 1.0;
    if (lowerExt == "dae") result.metresPerUnit = 1.0;
    if (yUp) {
      for (auto& v : result.mesh.vertices) v = Eigen::Vector3d(v.x(), -v.z(), v.y());  // +90 deg about x
      result.notes.push_back("the format is +Y up: rotated to SpecScan's +Z up");
    }
    if (job) job->progress(0.9, "reading mesh");
    return result;
  } catch (const std::exception& e) {
    return Error(ErrorCode::kInternal, std::string("mesh reader failed: ") + e.what());
  } catch (...) {
    return Error(ErrorCode::kInternal, "mesh reader failed with an unknown exception");
  }
}

}  // namespace specscan::core
