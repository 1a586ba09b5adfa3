#include "core/mesh/cad_reader.h"

#include "core/common/paths.h"
#include "core/geometry/voxel_key.h"

#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <IMeshTools_Parameters.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Message_ProgressIndicator.hxx>
#include <Message_ProgressRange.hxx>
#include <Message_ProgressScope.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <thread>
#include <unordered_map>

namespace specscan::core {

namespace {

constexpr double kMetresPerMm = 1e-3;
constexpr double kPi = 3.14159265358979323846;

// Gaps between loose IGES faces below this are closed by sewing. 10 um is far below anything a line-scan
// camera resolves on a part, yet large enough for the typical export gaps of CAD systems (1e-3..1e-2 mm).
constexpr double kSewingToleranceMm = 0.01;

// Nodes closer than this grid (after transformation, in metres) are the same point. BRepMesh writes the
// shared-edge nodes of neighbouring faces from the same 3D edge points, so they agree to the last bit or
// differ by a located transform's rounding only; 1 nm is far below any feature and far above rounding.
constexpr double kWeldGridM = 1e-9;

// Progress fractions of the stages; meshing dominates the run time of real parts.
constexpr double kReadEnd = 0.25;
constexpr double kTransferEnd = 0.40;
constexpr double kMeshEnd = 0.90;

// The XSTEP readers configure themselves through Interface_Static, which is process-wide and unguarded,
// and their controllers register on first use. Reading and transfer are therefore serialised; meshing
// and extraction work on our own shape and run concurrently.
std::mutex& xstepMutex() {
  static std::mutex mutex;
  return mutex;
}

// Open CASCADE's default messenger prints reader statistics to stdout, which would corrupt machine-readable
// output (specscan-cli --json). Its printers are removed once, under the reader lock.
void silenceOpenCascadeMessages() {
  static bool done = false;
  if (done) return;
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  done = true;
}

enum class CadFormat { kStep, kIges, kUnknown };

CadFormat formatOf(const std::string& lowerExt) {
  if (lowerExt == "step" || lowerExt == "stp") return CadFormat::kStep;
  if (lowerExt == "iges" || lowerExt == "igs") return CadFormat::kIges;
  return CadFormat::kUnknown;
}

void warn(std::vector<std::string>* warnings, std::string text) {
  if (warnings) warnings->push_back(std::move(text));
}

void report(JobContext* job, double fraction, const std::string& stage) {
  if (job) job->progress(fraction, stage);
}

bool isCancelled(const JobContext* job) {
  return job && job->cancelled();
}

/// Bridges Open CASCADE's progress/break mechanism to a JobContext, mapping its [0, 1] onto [from, to].
/// UserBreak() may run on mesher worker threads; it only reads the atomic cancel token. Show() forwards
/// progress only on the thread that owns the job, because JobContext promises its callback runs there.
class JobProgressIndicator : public Message_ProgressIndicator {
 public:
  JobProgressIndicator(JobContext* job, double from, double to, std::string stage)
      : job_(job), from_(from), to_(to), stage_(std::move(stage)), owner_(std::this_thread::get_id()) {}

 protected:
  Standard_Boolean UserBreak() override { return isCancelled(job_); }

  void Show(const Message_ProgressScope& /*scope*/, const Standard_Boolean /*isForce*/) override {
    if (!job_ || std::this_thread::get_id() != owner_) return;
    job_->progress(from_ + (to_ - from_) * std::clamp(GetPosition(), 0.0, 1.0), stage_);
  }

 private:
  JobContext* job_;
  double from_;
  double to_;
  std::string stage_;
  std::thread::id owner_;
};

/// Union-find over node indices; weld decisions come from topology (shared edges) and from coordinates.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), size_t{0}); }

  size_t find(size_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }

  void unite(size_t a, size_t b) {
    a = find(a);
    b = find(b);
    // Keep the lower index as root so the output order follows the input order.
    if (a == b) return;
    if (b < a) std::swap(a, b);
    parent_[b] = a;
  }

 private:
  std::vector<size_t> parent_;
};

Result<TopoDS_Shape> readStep(const std::string& path, JobContext* job) {
  STEPControl_Reader reader;
  // Open CASCADE converts every STEP length unit to this one on transfer; we pin it rather than trust
  // whatever another component may have set, because the 1e-3 below depends on it.
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  const IFSelect_ReturnStatus status = reader.ReadFile(path.c_str());
  if (status != IFSelect_RetDone)
    return makeError(ErrorCode::kCorruptData, "the file is not a readable STEP file")
        .withContext("reading STEP");
  if (isCancelled(job)) return JobContext::cancelledError("reading STEP");
  report(job, kReadEnd, "transferring CAD");
  if (reader.NbRootsForTransfer() <= 0)
    return makeError(ErrorCode::kCorruptData, "the STEP file holds no shapes")
        .withContext("transferring STEP");
  Handle(JobProgressIndicator) indicator =
      new JobProgressIndicator(job, kReadEnd, kTransferEnd, "transferring CAD");
  const Standard_Integer transferred = reader.TransferRoots(indicator->Start());
  if (isCancelled(job)) return JobContext::cancelledError("transferring STEP");
  TopoDS_Shape shape = transferred > 0 ? reader.OneShape() : TopoDS_Shape();
  if (shape.IsNull())
    return makeError(ErrorCode::kCorruptData, "no shape of the STEP file could be transferred")
        .withContext("transferring STEP");
  return shape;
}

Result<TopoDS_Shape> readIges(const std::string& path, JobContext* job) {
  IGESControl_Reader reader;
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");  // see readStep
  const IFSelect_ReturnStatus status = reader.ReadFile(path.c_str());
  if (status != IFSelect_RetDone)
    return makeError(ErrorCode::kCorruptData, "the file is not a readable IGES file")
        .withContext("reading IGES");
  if (isCancelled(job)) return JobContext::cancelledError("reading IGES");
  report(job, kReadEnd, "transferring CAD");
  // Blanked IGES entities are construction geometry (trim curves, references), not part surface.
  reader.SetReadVisible(Standard_True);
  if (reader.NbRootsForTransfer() <= 0)
    return makeError(ErrorCode::kCorruptData, "the IGES file holds no visible shapes")
        .withContext("transferring IGES");
  Handle(JobProgressIndicator) indicator =
      new JobProgressIndicator(job, kReadEnd, kTransferEnd, "transferring CAD");
  const Standard_Integer transferred = reader.TransferRoots(indicator->Start());
  if (isCancelled(job)) return JobContext::cancelledError("transferring IGES");
  TopoDS_Shape shape = transferred > 0 ? reader.OneShape() : TopoDS_Shape();
  if (shape.IsNull())
    return makeError(ErrorCode::kCorruptData, "no shape of the IGES file could be transferred")
        .withContext("transferring IGES");
  return shape;
}

/// Edges used by exactly one face (not seams, not degenerate): the shape is open there.
int countFreeEdges(const TopoDS_Shape& shape) {
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  int freeEdges = 0;
  for (Standard_Integer i = 1; i <= edgeFaces.Extent(); ++i) {
    const TopoDS_Edge& edge = TopoDS::Edge(edgeFaces.FindKey(i));
    const TopTools_ListOfShape& faces = edgeFaces(i);
    if (BRep_Tool::Degenerated(edge) || faces.Extent() != 1) continue;
    if (BRep_Tool::IsClosed(edge, TopoDS::Face(faces.First()))) continue;  // seam of a periodic face
    ++freeEdges;
  }
  return freeEdges;
}

/// IGES (and some STEP surface models) deliver loose trimmed faces with an edge each, so nothing is shared
/// and no mesh could be watertight. Sewing joins them into shells; closed shells become solids oriented
/// outward, since sewing makes a shell's faces consistent with each other but not necessarily outward.
/// A single loose face is sewn too: IGES writes the seam of a periodic face as two coincident edges.
TopoDS_Shape sewLooseFaces(const TopoDS_Shape& shape, JobContext* job, std::vector<std::string>* warnings) {
  int looseFaces = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE, TopAbs_SHELL); ex.More(); ex.Next()) ++looseFaces;
  if (looseFaces == 0 || countFreeEdges(shape) == 0) return shape;

  BRepBuilderAPI_Sewing sewing(kSewingToleranceMm);
  sewing.Load(shape);
  // Sewing large IGES models takes seconds; the indicator only carries the user's break to it.
  Handle(JobProgressIndicator) indicator =
      new JobProgressIndicator(job, kTransferEnd, kTransferEnd, "sewing");
  sewing.Perform(indicator->Start());
  if (isCancelled(job)) return shape;  // the caller checks the token next
  const TopoDS_Shape sewn = sewing.SewedShape();
  if (sewn.IsNull()) {
    warn(warnings,
         "could not sew " + std::to_string(looseFaces) + " loose faces; the mesh will have open edges");
    return shape;
  }

  BRep_Builder builder;
  TopoDS_Compound result;
  builder.MakeCompound(result);
  int solids = 0;
  for (TopExp_Explorer ex(sewn, TopAbs_SOLID); ex.More(); ex.Next()) builder.Add(result, ex.Current());
  for (TopExp_Explorer ex(sewn, TopAbs_SHELL, TopAbs_SOLID); ex.More(); ex.Next()) {
    const TopoDS_Shell& shell = TopoDS::Shell(ex.Current());
    if (BRep_Tool::IsClosed(shell)) {
      BRepBuilderAPI_MakeSolid makeSolid(shell);
      if (makeSolid.IsDone()) {
        TopoDS_Solid solid = makeSolid.Solid();
        BRepLib::OrientClosedSolid(solid);
        builder.Add(result, solid);
        ++solids;
        continue;
      }
    }
    builder.Add(result, shell);
  }
  for (TopExp_Explorer ex(sewn, TopAbs_FACE, TopAbs_SHELL); ex.More(); ex.Next())
    builder.Add(result, ex.Current());
  warn(warnings, "sewed " + std::to_string(looseFaces) + " loose faces together (" + std::to_string(solids) +
                     " closed solids)");
  return result;
}

/// Nodes of all faces before welding: positions in metres, triangles in global node indices, and the
/// pairs of nodes that topology says are one (shared edges, degenerate edges).
struct RawMesh {
  std::vector<Eigen::Vector3d> nodes;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<std::pair<size_t, size_t>> joins;
};

/// Records which nodes an edge's polygon uses in one face, so the next face on the same edge can be joined.
void joinEdgeNodes(const std::vector<size_t>& first, std::vector<size_t> second, RawMesh& raw) {
  if (first.size() != second.size() || first.empty()) return;  // coordinate welding still applies
  // The polygons of both faces follow the edge's parameter, but nothing in the API promises that, so
  // the direction is checked geometrically.
  const auto dist = [&raw](size_t a, size_t b) { return (raw.nodes[a] - raw.nodes[b]).norm(); };
  const double same = dist(first.front(), second.front()) + dist(first.back(), second.back());
  const double reversed = dist(first.front(), second.back()) + dist(first.back(), second.front());
  if (reversed < same) std::reverse(second.begin(), second.end());
  for (size_t i = 0; i < first.size(); ++i) raw.joins.emplace_back(first[i], second[i]);
}

Mesh weld(const RawMesh& raw) {
  DisjointSets sets(raw.nodes.size());
  for (const auto& [a, b] : raw.joins) sets.unite(a, b);

  std::unordered_map<VoxelKey, size_t, VoxelKeyHash> grid;
  grid.reserve(raw.nodes.size());
  for (size_t i = 0; i < raw.nodes.size(); ++i) {
    const Eigen::Vector3d& p = raw.nodes[i];
    const VoxelKey key{static_cast<std::int64_t>(std::llround(p.x() / kWeldGridM)),
                       static_cast<std::int64_t>(std::llround(p.y() / kWeldGridM)),
                       static_cast<std::int64_t>(std::llround(p.z() / kWeldGridM))};
    const auto [it, inserted] = grid.emplace(key, i);
    if (!inserted) sets.unite(it->second, i);
  }

  Mesh mesh;
  std::vector<int> newIndex(raw.nodes.size(), -1);
  for (size_t i = 0; i < raw.nodes.size(); ++i) {
    const size_t root = sets.find(i);
    if (newIndex[root] < 0) {
      newIndex[root] = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(raw.nodes[root]);
    }
    newIndex[i] = newIndex[root];
  }
  mesh.triangles.reserve(raw.triangles.size());
  for (const auto& t : raw.triangles) {
    const Eigen::Vector3i w(newIndex[static_cast<size_t>(t[0])], newIndex[static_cast<size_t>(t[1])],
                            newIndex[static_cast<size_t>(t[2])]);
    // Poles and other degenerate edges collapse to one vertex; their sliver triangles carry no surface.
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    mesh.triangles.push_back(w);
  }
  return mesh;
}

/// Counts undirected edges used by exactly one triangle.
size_t countOpenMeshEdges(const Mesh& mesh) {
  std::unordered_map<std::uint64_t, int> uses;
  uses.reserve(mesh.triangles.size() * 2);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint64_t>(t[k]);
      const auto b = static_cast<std::uint64_t>(t[(k + 1) % 3]);
      ++uses[std::min(a, b) << 32 | std::max(a, b)];
    }
  }
  return static_cast<size_t>(
      std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second == 1; }));
}

Result<Mesh> readCadFileImpl(const std::string& path, const CadTessellation& tessellation, JobContext* job,
                             std::vector<std::string>* warnings) {
  if (!(tessellation.chordalToleranceMm > 0.0) || !std::isfinite(tessellation.chordalToleranceMm))
    return makeError(ErrorCode::kInvalidArgument, "the chordal tolerance must be a positive length");
  if (!(tessellation.angularToleranceDeg > 0.0 && tessellation.angularToleranceDeg < 90.0))
    return makeError(ErrorCode::kInvalidArgument, "the angular tolerance must lie between 0 and 90 degrees");

  const CadFormat format = formatOf(lowerExtension(path));
  if (format == CadFormat::kUnknown)
    return makeError(ErrorCode::kUnsupportedFormat, "only .step, .stp, .iges and .igs are CAD files");
  std::error_code fsError;
  if (!std::filesystem::exists(path, fsError))
    return makeError(ErrorCode::kNotFound, "the file does not exist");
  if (!std::filesystem::is_regular_file(path, fsError))
    return makeError(ErrorCode::kUnreadable, "the path is not a regular file");

  if (isCancelled(job)) return JobContext::cancelledError("reading CAD");
  report(job, 0.0, "reading CAD");

  TopoDS_Shape shape;
  {
    std::lock_guard<std::mutex> lock(xstepMutex());
    silenceOpenCascadeMessages();
    Result<TopoDS_Shape> read = format == CadFormat::kStep ? readStep(path, job) : readIges(path, job);
    if (!read) return std::move(read.error());
    shape = std::move(read.value());
  }
  if (isCancelled(job)) return JobContext::cancelledError("transferring CAD");

  shape = sewLooseFaces(shape, job, warnings);
  if (isCancelled(job)) return JobContext::cancelledError("sewing");
  int faceCount = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) ++faceCount;
  if (faceCount == 0)
    return makeError(ErrorCode::kEmpty, "the file holds no surfaces (only curves or points)");
  const int freeEdges = countFreeEdges(shape);
  if (isCancelled(job)) return JobContext::cancelledError("preparing CAD");

  report(job, kTransferEnd, "tessellating");
  IMeshTools_Parameters params;
  // The shape is in mm. BRepMesh enforces the deflection on edges and on sampled interior points, so a few
  // triangles next to seams may sag up to ~1.7x the tolerance (measured on a sphere); we pass the user's
  // value unchanged rather than halve it and double every triangle count for them.
  params.Deflection = tessellation.chordalToleranceMm;
  params.Angle = tessellation.angularToleranceDeg * (kPi / 180.0);
  params.Relative = Standard_False;
  params.InParallel = Standard_True;
  Handle(JobProgressIndicator) indicator =
      new JobProgressIndicator(job, kTransferEnd, kMeshEnd, "tessellating");
  BRepMesh_IncrementalMesh mesher(shape, params, indicator->Start());
  // IMeshData_UserBreak overlaps other status bits, so the token is the reliable cancel signal.
  if (isCancelled(job)) return JobContext::cancelledError("tessellating");
  if (!mesher.IsDone()) return makeError(ErrorCode::kInternal, "Open CASCADE could not tessellate the part");

  report(job, kMeshEnd, "extracting triangles");
  RawMesh raw;
  // Polygon nodes of each edge, per edge as first met; TopTools_IndexedMapOfShape ignores orientation, so
  // both sides of an edge (and both sides of a seam) land on one entry.
  TopTools_IndexedMapOfShape edgeIndex;
  std::vector<std::vector<size_t>> edgeNodes;
  int emptyFaces = 0;
  int faceNumber = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next(), ++faceNumber) {
    if (isCancelled(job)) return JobContext::cancelledError("extracting triangles");
    report(job, kMeshEnd + (1.0 - kMeshEnd) * faceNumber / faceCount, "extracting triangles");
    const TopoDS_Face& face = TopoDS::Face(ex.Current());
    TopLoc_Location location;
    const Handle(Poly_Triangulation)& triangulation = BRep_Tool::Triangulation(face, location);
    if (triangulation.IsNull() || triangulation->NbTriangles() == 0) {
      ++emptyFaces;
      continue;
    }
    const gp_Trsf trsf = location.Transformation();
    const size_t base = raw.nodes.size();
    for (Standard_Integer i = 1; i <= triangulation->NbNodes(); ++i) {
      const gp_Pnt p = triangulation->Node(i).Transformed(trsf);
      raw.nodes.emplace_back(p.X() * kMetresPerMm, p.Y() * kMetresPerMm, p.Z() * kMetresPerMm);
    }
    // The triangulation follows the surface's parametrisation; a reversed face points the other way.
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (Standard_Integer i = 1; i <= triangulation->NbTriangles(); ++i) {
      Standard_Integer n1 = 0, n2 = 0, n3 = 0;
      triangulation->Triangle(i).Get(n1, n2, n3);
      if (reversed) std::swap(n2, n3);
      raw.triangles.emplace_back(static_cast<int>(base) + n1 - 1, static_cast<int>(base) + n2 - 1,
                                 static_cast<int>(base) + n3 - 1);
    }
    for (TopExp_Explorer edgeEx(face, TopAbs_EDGE); edgeEx.More(); edgeEx.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(edgeEx.Current());
      const Handle(Poly_PolygonOnTriangulation) polygon =
          BRep_Tool::PolygonOnTriangulation(edge, triangulation, location);
      if (polygon.IsNull()) continue;
      std::vector<size_t> nodes;
      nodes.reserve(static_cast<size_t>(polygon->NbNodes()));
      for (Standard_Integer i = 1; i <= polygon->NbNodes(); ++i) {
        const Standard_Integer n = polygon->Node(i);
        if (n < 1 || n > triangulation->NbNodes()) break;
        nodes.push_back(base + static_cast<size_t>(n) - 1);
      }
      if (nodes.size() != static_cast<size_t>(polygon->NbNodes())) continue;
      if (BRep_Tool::Degenerated(edge)) {
        // A pole: several (u, v) nodes of one 3D point.
        for (size_t i = 1; i < nodes.size(); ++i) raw.joins.emplace_back(nodes[0], nodes[i]);
        continue;
      }
      const Standard_Integer index = edgeIndex.Add(edge);
      if (static_cast<size_t>(index) > edgeNodes.size()) {
        edgeNodes.push_back(std::move(nodes));
      } else {
        joinEdgeNodes(edgeNodes[static_cast<size_t>(index) - 1], std::move(nodes), raw);
      }
    }
  }
  if (emptyFaces > 0)
    warn(warnings, std::to_string(emptyFaces) + " of " + std::to_string(faceCount) +
                       " faces produced no triangles and are missing from the mesh");
  if (raw.triangles.empty())
    return makeError(ErrorCode::kEmpty, "tessellation produced no triangles").withContext("tessellating");

  Mesh mesh = weld(raw);
  if (mesh.triangles.empty())
    return makeError(ErrorCode::kEmpty, "tessellation produced only degenerate triangles")
        .withContext("tessellating");
  // Free edges alone are no reason to worry when their twins coincide and the weld closed the mesh.
  if (const size_t open = countOpenMeshEdges(mesh); open > 0)
    warn(warnings, "the part has open shells (" + std::to_string(freeEdges) + " free edges); its mesh has " +
                       std::to_string(open) + " open edges and is not watertight");
  mesh.name = std::filesystem::path(path).filename().string();
  mesh.computeNormals();
  report(job, 1.0, "extracting triangles");
  return mesh;
}

}  // namespace

bool isCadExtension(const std::string& lowerExtension) {
  std::string ext = lowerExtension;
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return formatOf(ext) != CadFormat::kUnknown;
}

Result<Mesh> readCadFile(const std::string& path, const CadTessellation& tessellation, JobContext* job,
                         std::vector<std::string>* warnings) {
  // Open CASCADE reports failures by exceptions (and the STL by bad_alloc); none may leave core.
  const auto context = "reading CAD file " + path;
  try {
    return std::move(readCadFileImpl(path, tessellation, job, warnings)).withContext(context);
  } catch (const Standard_Failure& failure) {
    const char* what = failure.GetMessageString();
    return makeError(ErrorCode::kCorruptData, std::string("Open CASCADE failed: ") +
                                                  (what && *what ? what : failure.DynamicType()->Name()))
        .withContext(context);
  } catch (const std::bad_alloc&) {
    return makeError(ErrorCode::kLimitExceeded, "out of memory while tessellating").withContext(context);
  } catch (const std::exception& e) {
    return makeError(ErrorCode::kInternal, e.what()).withContext(context);
  } catch (...) {
    return makeError(ErrorCode::kInternal, "unknown failure in Open CASCADE").withContext(context);
  }
}

}  // namespace specscan::core
