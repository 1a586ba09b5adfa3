#include "ui/views/part_view.h"

#include "core/inspection/defect_detector.h"
#include "ui/common/figure_text.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAxesActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkCoordinate.h>
#include <vtkDataArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIntArray.h>
#include <vtkInteractorStyle.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkLightKit.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkPolyDataNormals.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <QElapsedTimer>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QTimer>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <unordered_set>

#include "core/common/log.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class PartView::Prepared {
 public:
  vtkSmartPointer<vtkPolyData> polyData;  // mm, with point normals split at sharp edges
};

/// One poly data per layer with an "id" cell array (patch or region index) for picking, colours as cell or
/// point scalars; the cell model and the transforms that place the robot.
class PartView::PreparedPlan {
 public:
  vtkSmartPointer<vtkPolyData> layers[kPlanLayerCount];
  /// The level of detail drawn while the user drags: a fixed random subset of a large point layer (null
  /// where the layer is small enough to draw in full).
  vtkSmartPointer<vtkPolyData> lod[kPlanLayerCount];
  struct Label {
    Eigen::Vector3d positionMm;
    int number = 0;
  };
  std::vector<Label> tourLabels;
  core::UrKinematics kinematics{core::UrModel::kUr3};
  Eigen::Isometry3d T_part_base = Eigen::Isometry3d::Identity();  ///< m
  Eigen::Isometry3d T_flange_camera = Eigen::Isometry3d::Identity();
  int regionCount = 0;
  int patchCount = 0;
  int unreachableCount = -1;  ///< passes the arm cannot follow (-1: not checked)
  double gammaDeg = 0.0;
  double coverage = 0.0;
};

namespace {

constexpr double kMmPerMetre = 1000.0;
// Normals are split across edges sharper than this so flanges and mounting faces keep crisp edges.
constexpr double kFeatureAngleDeg = 35.0;
// Point layers above this many points get a level of detail of kLodPoints for interaction: under a software
// OpenGL (Mesa llvmpipe) the points' setup, not their pixels, is most of a moving frame (measured at the
// half interaction resolution with a 1 M point plan: 80,000 points 47 ms CPU per frame, 40,000 27 ms,
// 20,000 21 ms); 40,000 points of 1.5 px at half resolution still cover the part's surface.
constexpr vtkIdType kLodThreshold = 60000;
constexpr vtkIdType kLodPoints = 40000;
// Plans with more patches than this draw a subset of about this many patch outlines (1 px, no arrows)
// while the user drags.
constexpr size_t kLodPatches = 1000;
// The full detail comes back this long after the last interaction (a burst of wheel steps stays cheap).
constexpr int kStillDelayMs = 150;
// Defect markers: point size in px (times the device pixel ratio); the highlighted one grows to this.
constexpr double kDefectMarkerPx = 13.0;
constexpr double kHighlightMarkerPx = 22.0;
// A marker's axis line (a scratch's length on the part), drawn as a tube this wide in px; the highlighted
// one grows to the second.
constexpr double kAxisLinePx = 5.0;
constexpr double kHighlightAxisLinePx = 9.0;
constexpr double kHighlightRingPx = 19.0;
// Point sizes of the overlay layers in px (times the device pixel ratio): depth cloud, table plane,
// boundaries before / after ICP, defects.
constexpr double kOverlayPointPx[kOverlayLayerCount] = {2.0, 1.0, 4.0, 4.0, kDefectMarkerPx};
// Point sizes of the region and coverage clouds in px: the full cloud, and its sparser level of detail,
// drawn slightly bigger so the surface still looks filled while it moves.
constexpr double kCloudPointPx = 2.0;
constexpr double kLodCloudPointPx = 3.0;
// While the user drags, the view is drawn into a framebuffer this fraction of the widget's device pixels
// wide and high, which Qt's blit scales up to the widget: under a software OpenGL the fill (the gradient,
// the part's lit fragments, the table) is most of a frame's cost, and a quarter of the pixels cost about a
// quarter. Every pixel size (points, rings, the scale bar) follows, so the picture keeps its proportions.
constexpr double kInteractionPixelScale = 0.5;

/// A fixed random subset (seeded: the same every time) of at most `maxPoints` points of a cloud made of one
/// vertex cell per point, with every point and cell array carried along. Null when the cloud is small.
vtkSmartPointer<vtkPolyData> decimatedCloud(vtkPolyData* full, vtkIdType maxPoints) {
  if (!full || full->GetNumberOfPoints() <= kLodThreshold || full->GetNumberOfPolys() > 0 ||
      full->GetNumberOfLines() > 0 || full->GetNumberOfVerts() != full->GetNumberOfPoints())
    return nullptr;
  const vtkIdType n = full->GetNumberOfPoints();
  const vtkIdType m = std::min(n, maxPoints);
  std::vector<vtkIdType> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), vtkIdType{0});
  std::mt19937_64 rng(0x5EC5CA9ULL);
  for (vtkIdType i = 0; i < m; ++i) {  // partial Fisher-Yates: the first m are a uniform random subset
    const auto j = static_cast<vtkIdType>(i + static_cast<vtkIdType>(rng() % static_cast<uint64_t>(n - i)));
    std::swap(order[static_cast<size_t>(i)], order[static_cast<size_t>(j)]);
  }
  order.resize(static_cast<size_t>(m));
  std::sort(order.begin(), order.end());
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(full->GetPoints()->GetDataType());
  points->SetNumberOfPoints(m);
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(m, m);
  for (vtkIdType j = 0; j < m; ++j) {
    points->SetPoint(j, full->GetPoint(order[static_cast<size_t>(j)]));
    verts->InsertNextCell(1, &j);
  }
  out->SetPoints(points);
  out->SetVerts(verts);
  // Cell i is vertex i in these clouds, so point and cell arrays take the same subset.
  auto copyArrays = [&](vtkFieldData* from, vtkFieldData* to) {
    for (int a = 0; a < from->GetNumberOfArrays(); ++a) {
      vtkDataArray* src = from->GetArray(a);
      if (!src || src->GetNumberOfTuples() != n) continue;
      vtkSmartPointer<vtkDataArray> dst = vtkSmartPointer<vtkDataArray>::Take(src->NewInstance());
      dst->SetName(src->GetName());
      dst->SetNumberOfComponents(src->GetNumberOfComponents());
      dst->SetNumberOfTuples(m);
      for (vtkIdType j = 0; j < m; ++j) dst->SetTuple(j, order[static_cast<size_t>(j)], src);
      to->AddArray(dst);
    }
  };
  copyArrays(full->GetPointData(), out->GetPointData());
  copyArrays(full->GetCellData(), out->GetCellData());
  if (vtkDataArray* scalars = full->GetCellData()->GetScalars())
    out->GetCellData()->SetActiveScalars(scalars->GetName());
  if (vtkDataArray* scalars = full->GetPointData()->GetScalars())
    out->GetPointData()->SetActiveScalars(scalars->GetName());
  return out;
}

void styleAxisCaption(vtkCaptionActor2D* caption, double r, double g, double b) {
  vtkTextProperty* text = caption->GetCaptionTextProperty();
  text->SetColor(r, g, b);
  text->SetFontSize(14);
  text->BoldOn();
  text->ItalicOff();
  text->ShadowOff();
  caption->GetTextActor()->SetTextScaleModeToNone();
}

// ---- plan layer builders (worker thread) -------------------------------------------------------------

struct LayerBuilder {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> colours;  // per cell
  vtkNew<vtkIntArray> ids;               // per cell

  LayerBuilder() {
    points->SetDataTypeToFloat();
    colours->SetNumberOfComponents(3);
    colours->SetName("colour");
    ids->SetName("id");
  }
  vtkIdType point(const Eigen::Vector3d& pMm) { return points->InsertNextPoint(pMm.x(), pMm.y(), pMm.z()); }
  void tag(const QColor& c, int id) {
    const unsigned char rgb[3] = {static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()),
                                  static_cast<unsigned char>(c.blue())};
    colours->InsertNextTypedTuple(rgb);
    ids->InsertNextValue(id);
  }
  void polyline(const std::vector<Eigen::Vector3d>& pts, const QColor& c, int id) {
    std::vector<vtkIdType> idx;
    for (const auto& p : pts) idx.push_back(point(p));
    lines->InsertNextCell(static_cast<vtkIdType>(idx.size()), idx.data());
    tag(c, id);
  }
  void quad(const Eigen::Vector3d* corners, const QColor& c, int id) {
    vtkIdType idx[4];
    for (int i = 0; i < 4; ++i) idx[i] = point(corners[i]);
    polys->InsertNextCell(4, idx);
    tag(c, id);
  }
  // Cells must be ordered verts, lines, polys for cell data to line up: build each layer with one kind only,
  // except for boxes (polys only).
  vtkSmartPointer<vtkPolyData> finish() {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    if (verts->GetNumberOfCells() > 0) pd->SetVerts(verts);
    if (lines->GetNumberOfCells() > 0) pd->SetLines(lines);
    if (polys->GetNumberOfCells() > 0) pd->SetPolys(polys);
    pd->GetCellData()->SetScalars(colours);
    pd->GetCellData()->AddArray(ids);
    return pd;
  }
  // A cloud (vertex i is cell i) also carries its colours as point scalars, sharing the array: the mapper
  // then uploads one colour per vertex instead of building a cell-colour texture, which makes the first
  // frame of a 1 M point layer cheaper and every frame's fragments simpler.
  vtkSmartPointer<vtkPolyData> finishCloud() {
    vtkSmartPointer<vtkPolyData> pd = finish();
    if (points->GetNumberOfPoints() == verts->GetNumberOfCells()) pd->GetPointData()->SetScalars(colours);
    return pd;
  }
};

Eigen::Vector3d mm(const Eigen::Vector3d& m) {
  return m * kMmPerMetre;
}

void addBox(LayerBuilder& b, const Eigen::Isometry3d& T_part_box, const Eigen::Vector3d& sizeM,
            const QColor& c, int id) {
  const Eigen::Vector3d h = sizeM / 2.0;
  auto corner = [&](int i) {
    return mm(T_part_box *
              Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  };
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  // The cell is drawn unlit with its shading baked into the face colours: lit, the table alone (a large
  // part of the screen) costs several times a whole frame's budget under a software OpenGL. The light
  // comes from above, front right, like the view's key light.
  const Eigen::Vector3d light = Eigen::Vector3d(0.35, -0.5, 0.8).normalized();
  const Eigen::Vector3d centre = mm(T_part_box.translation());
  for (const auto& f : faces) {
    const Eigen::Vector3d q[4] = {corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3])};
    const Eigen::Vector3d outward = ((q[0] + q[1] + q[2] + q[3]) / 4.0 - centre).normalized();
    const double shade = 0.45 + 0.75 * std::max(0.0, outward.dot(light));
    b.quad(q, c.lighter(static_cast<int>(std::lround(100.0 * shade))), id);
  }
}

/// Appends colour `c` as one RGB tuple (the "colours" arrays of the overlays).
void appendColour(vtkUnsignedCharArray* rgb, QRgb c) {
  const unsigned char v[3] = {static_cast<unsigned char>(qRed(c)), static_cast<unsigned char>(qGreen(c)),
                              static_cast<unsigned char>(qBlue(c))};
  rgb->InsertNextTypedTuple(v);
}

}  // namespace

QColor PartView::regionColour(int index) {
  // Golden-angle hues within [30, 330] deg (red is reserved for uncovered points), two brightness levels.
  const double hue = 30.0 + std::fmod(index * 137.50776, 300.0);
  const double value = (index % 2 == 0) ? 0.95 : 0.78;
  return QColor::fromHsvF(hue / 360.0, 0.62, value);
}

std::shared_ptr<const PartView::PreparedPlan> PartView::preparePlan(
    const core::ScanPlan& plan, const core::CellDescription& cell,
    const std::vector<int>* unreachablePatches) {
  auto out = std::make_shared<PreparedPlan>();
  // N_R as in Table I: the segmentation's regions (gap-fill passes add small regions of their own).
  out->regionCount = static_cast<int>(plan.stats.regions);
  out->patchCount = static_cast<int>(plan.patches.size());
  out->gammaDeg = plan.params.segmentation.gammaRad * 180.0 / 3.14159265358979323846;
  out->coverage = plan.coverage.area.fraction;
  const size_t n = std::min(plan.points.size(), plan.normals.size());

  {  // regions: one vertex cell per point (cell id = point id), nudged 0.3 mm out so the mesh does not hide
     // it
    LayerBuilder b;
    b.points->Allocate(static_cast<vtkIdType>(n));
    for (size_t i = 0; i < n; ++i) {
      const int region = i < plan.regions.labels.size() ? plan.regions.labels[i] : -1;
      const vtkIdType id = b.point(mm(plan.points[i] + plan.normals[i] * 0.0003));
      b.verts->InsertNextCell(1, &id);
      b.tag(region >= 0 ? regionColour(region) : QColor(128, 128, 128), region);
    }
    out->layers[static_cast<int>(PlanLayer::kRegions)] = b.finishCloud();
    out->lod[static_cast<int>(PlanLayer::kRegions)] =
        decimatedCloud(out->layers[static_cast<int>(PlanLayer::kRegions)], kLodPoints);
  }
  {  // patches: outline + arrow along the travel direction
    LayerBuilder b;
    LayerBuilder outlines;  // the level of detail: every stride-th outline alone, no arrow
    const size_t stride = (plan.patches.size() + kLodPatches - 1) / kLodPatches;
    const QColor outline(245, 246, 248);
    for (size_t k = 0; k < plan.patches.size(); ++k) {
      const core::Patch& p = plan.patches[k];
      const Eigen::Isometry3d& T = p.T_part_patch;
      const double l = p.lengthM, w = std::max(p.widthM, 1e-4) / 2.0;
      auto at = [&](double x, double y) { return mm(T * Eigen::Vector3d(x, y, 0.0)); };
      b.polyline({at(0, -w), at(l, -w), at(l, w), at(0, w), at(0, -w)}, outline, static_cast<int>(k));
      if (k % stride == 0)
        outlines.polyline({at(0, -w), at(l, -w), at(l, w), at(0, w), at(0, -w)}, outline,
                          static_cast<int>(k));
      const double head = std::min(0.25 * l, 1.5 * w + 0.001);
      b.polyline({at(0.15 * l, 0), at(0.85 * l, 0)}, outline, static_cast<int>(k));
      b.polyline({at(0.85 * l - head, -0.6 * head), at(0.85 * l, 0), at(0.85 * l - head, 0.6 * head)},
                 outline, static_cast<int>(k));
    }
    out->layers[static_cast<int>(PlanLayer::kPatches)] = b.finish();
    if (plan.patches.size() > kLodPatches)
      out->lod[static_cast<int>(PlanLayer::kPatches)] = outlines.finish();
  }
  {  // unreachable passes: their outline in red with a cross, lifted 0.2 mm off the patch plane so it draws
     // over the white outline
    LayerBuilder b;
    const QColor red(230, 40, 40);
    const std::vector<int> none;
    for (int k : unreachablePatches ? *unreachablePatches : none) {
      if (k < 0 || static_cast<size_t>(k) >= plan.patches.size()) continue;
      const core::Patch& p = plan.patches[static_cast<size_t>(k)];
      const Eigen::Isometry3d& T = p.T_part_patch;
      const double l = p.lengthM, w = std::max(p.widthM, 1e-4) / 2.0;
      auto at = [&](double x, double y) { return mm(T * Eigen::Vector3d(x, y, 0.0002)); };
      b.polyline({at(0, -w), at(l, -w), at(l, w), at(0, w), at(0, -w)}, red, k);
      b.polyline({at(0, -w), at(l, w)}, red, k);
      b.polyline({at(0, w), at(l, -w)}, red, k);
    }
    if (unreachablePatches) out->unreachableCount = static_cast<int>(unreachablePatches->size());
    out->layers[static_cast<int>(PlanLayer::kUnreachable)] = b.finish();
  }
  {  // frustums at each pass start: apex at the camera, base on the focal plane (V_F wide, 1/4 V_F deep)
    LayerBuilder b;
    const QColor colour(120, 200, 235);
    const double vf = plan.params.patches.optics.fieldOfViewM();
    const double wd = plan.params.patches.optics.workingDistanceM;
    for (size_t k = 0; k < plan.patches.size(); ++k) {
      const Eigen::Isometry3d& T = plan.patches[k].T_part_cameraStart;
      const Eigen::Vector3d apex = mm(T.translation());
      const Eigen::Vector3d c[4] = {
          mm(T * Eigen::Vector3d(-vf / 8, -vf / 2, wd)), mm(T * Eigen::Vector3d(vf / 8, -vf / 2, wd)),
          mm(T * Eigen::Vector3d(vf / 8, vf / 2, wd)), mm(T * Eigen::Vector3d(-vf / 8, vf / 2, wd))};
      const int id = static_cast<int>(k);
      b.polyline({c[0], c[1], c[2], c[3], c[0]}, colour, id);
      for (const auto& corner : c) b.polyline({apex, corner}, colour, id);
    }
    out->layers[static_cast<int>(PlanLayer::kFrustums)] = b.finish();
  }
  {  // tour: passes and transfers as one polyline, every k-th pass numbered
    LayerBuilder b;
    std::vector<Eigen::Vector3d> path;
    const size_t steps = plan.tour.order.size();
    const size_t every = std::max<size_t>(1, steps / 30);
    for (size_t k = 0; k < steps; ++k) {
      const Eigen::Isometry3d s = core::tourStartPose(plan.patches, plan.tour, k);
      const Eigen::Isometry3d e = core::tourEndPose(plan.patches, plan.tour, k);
      path.push_back(mm(s.translation()));
      path.push_back(mm(e.translation()));
      if (k % every == 0) out->tourLabels.push_back({mm(s.translation()), static_cast<int>(k + 1)});
    }
    if (path.size() >= 2) b.polyline(path, QColor(255, 214, 120), -1);
    out->layers[static_cast<int>(PlanLayer::kTour)] = b.finish();
  }
  {  // coverage: passes per planning point (heat map), uncovered surface pieces and check points red
    LayerBuilder b;
    std::vector<int> count(n, 0);
    for (const core::Patch& p : plan.patches) {
      for (int i : p.points) {
        if (i >= 0 && static_cast<size_t>(i) < n) ++count[static_cast<size_t>(i)];
      }
    }
    const QColor heat[4] = {QColor(200, 30, 30), QColor(60, 90, 170), QColor(70, 170, 160),
                            QColor(235, 225, 120)};
    for (size_t i = 0; i < n; ++i) {
      const vtkIdType id = b.point(mm(plan.points[i] + plan.normals[i] * 0.0003));
      b.verts->InsertNextCell(1, &id);
      b.tag(heat[std::min(count[i], 3)], count[i]);
    }
    for (const Eigen::Vector3d& u : plan.coverage.uncovered) {
      const vtkIdType id = b.point(mm(u));
      b.verts->InsertNextCell(1, &id);
      b.tag(heat[0], 0);
    }
    // The centres of the pieces of surface no pass provably sees (at most 20,000).
    const auto& pieces = plan.coverage.area.uncovered;
    const size_t step = std::max<size_t>(1, pieces.size() / 20000 + 1);
    for (size_t k = 0; k < pieces.size(); k += step) {
      const vtkIdType id = b.point(mm(pieces[k].piece.centroid()));
      b.verts->InsertNextCell(1, &id);
      b.tag(heat[0], 0);
    }
    out->layers[static_cast<int>(PlanLayer::kCoverage)] = b.finishCloud();
    out->lod[static_cast<int>(PlanLayer::kCoverage)] =
        decimatedCloud(out->layers[static_cast<int>(PlanLayer::kCoverage)], kLodPoints);
  }
  // The cell, in the part frame.
  out->T_part_base = cell.T_base_part.inverse();
  out->T_flange_camera = cell.T_flange_camera;
  out->kinematics = core::UrKinematics(cell.robotModel, cell.T_flange_camera);
  {
    LayerBuilder b;
    const Eigen::Vector3d nBase = cell.tableNormal_base.normalized();
    // Table: a 0.9 x 0.7 m slab under base and part, its top on the table plane.
    Eigen::Isometry3d T_base_table = Eigen::Isometry3d::Identity();
    T_base_table.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), nBase).toRotationMatrix();
    const Eigen::Vector3d mid = 0.5 * (Eigen::Vector3d::Zero() + cell.T_base_part.translation());
    T_base_table.translation() = mid - nBase * (nBase.dot(mid - cell.tablePoint_base)) - nBase * 0.01;
    addBox(b, out->T_part_base * T_base_table, Eigen::Vector3d(0.9, 0.7, 0.02), QColor(96, 100, 106), 0);
    // Robot base: a 0.12 m block of the mount.
    addBox(b, out->T_part_base * Eigen::Translation3d(0, 0, 0.03), Eigen::Vector3d(0.128, 0.128, 0.06),
           QColor(70, 74, 80), 1);
    // Depth camera: a 0.18 x 0.04 x 0.04 m housing, its field of view as thin lines is left out for clarity.
    addBox(b, out->T_part_base * cell.T_base_depth, Eigen::Vector3d(0.165, 0.04, 0.03), QColor(40, 42, 46),
           2);
    out->layers[static_cast<int>(PlanLayer::kCell)] = b.finish();
  }
  out->layers[static_cast<int>(PlanLayer::kRobot)] = vtkSmartPointer<vtkPolyData>::New();
  return out;
}

struct PartView::PreparedOverlay {
  vtkSmartPointer<vtkPolyData> polyData;  // mm, part frame, RGB point colours in "colours"
  vtkSmartPointer<vtkPolyData> lod;       // subset drawn while the user drags (null: small overlay)
  int count = 0;
  std::vector<int> sourceIndex;  // shown point -> index into the points given to prepareOverlay
  int sourceCount = 0;           // number of points given to prepareOverlay
  // Axis line k -> index into the points given to prepareOverlay. Its two ends are points count + 2k and
  // count + 2k + 1 of polyData (after the markers), joined by line cell k.
  std::vector<int> axisSource;
};

struct PartView::Impl {
  QVTKOpenGLNativeWidget* widget = nullptr;
  QLabel* placeholder = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkAxesActor> axes;
  vtkNew<vtkOrientationMarkerWidget> marker;
  vtkNew<vtkPolyData> scaleBarGeometry;
  vtkNew<vtkActor2D> scaleBar;
  vtkNew<vtkTextActor> scaleText;
  vtkNew<vtkCallbackCommand> startCallback;
  std::shared_ptr<const Prepared> part;
  QString label;

  // Plan layers: one mapper and actor each.
  vtkNew<vtkPolyDataMapper> layerMappers[kPlanLayerCount];
  vtkNew<vtkActor> layerActors[kPlanLayerCount];
  // Level of detail of the large point layers, shown instead of the full layer while interacting.
  vtkNew<vtkPolyDataMapper> lodMappers[kPlanLayerCount];
  vtkNew<vtkActor> lodActors[kPlanLayerCount];
  bool layerOn[kPlanLayerCount] = {true, true, false, false, false, true, true, true};
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> tourLabels;
  std::shared_ptr<const PreparedPlan> plan;
  vtkNew<vtkPolyData> robotSkeleton;
  vtkNew<vtkTubeFilter> robotTubes;
  vtkNew<vtkPolyData> markerGeometry;
  vtkNew<vtkPolyDataMapper> markerMapper;
  vtkNew<vtkActor> marker3d;
  vtkNew<vtkCellPicker> picker;
  QLabel* legend = nullptr;
  // Localise / Scan overlays: one mapper and actor each.
  vtkNew<vtkPolyDataMapper> overlayMappers[kOverlayLayerCount];
  vtkNew<vtkActor> overlayActors[kOverlayLayerCount];
  vtkNew<vtkPolyDataMapper> overlayLodMappers[kOverlayLayerCount];
  vtkNew<vtkActor> overlayLodActors[kOverlayLayerCount];
  std::shared_ptr<const PreparedOverlay> overlays[kOverlayLayerCount];
  // The highlighted defect: a bigger marker in the highlight colour and a screen-space ring over it.
  int highlightedDefect = -1;
  vtkNew<vtkPolyData> highlightGeometry;
  vtkNew<vtkPolyDataMapper> highlightMapper;
  vtkNew<vtkActor> highlightActor;
  vtkNew<vtkPolyData> ringGeometry;
  vtkNew<vtkActor2D> ringShadow;
  vtkNew<vtkActor2D> ring;
  // Interaction: level of detail on while the user drags or zooms, full detail again after kStillDelayMs.
  bool interacting = false;
  bool reducedResolution = false;  // drawing at kInteractionPixelScale (while interacting)
  // The light kit (key, fill, back and head lights) of a still frame, and the one headlight that replaces
  // it while the view moves: each light is a loop iteration in every lit fragment.
  vtkNew<vtkLightCollection> kitLights;
  vtkNew<vtkLight> headlight;
  QTimer* stillTimer = nullptr;
  vtkNew<vtkCallbackCommand> interactionCallback;
  double lastScaleBar[4] = {-1.0, -1.0, -1.0, -1.0};  // left, right, y, dpr of the built scale bar
  bool overlayOn[kOverlayLayerCount] = {true, true, true, true, true};
  bool planSuppressed = false;
  bool renderPending = false;
  bool firstPlanFrame = false;  // the next scheduled render is a new plan's first (timed, debug log)
  QPoint pressPos;
  bool pressed = false;

  void applyLayerVisibility() {
    for (int k = 0; k < kPlanLayerCount; ++k) {
      const bool on = plan != nullptr && layerOn[k] && !planSuppressed;
      const bool lod = interacting && plan != nullptr && plan->lod[k] != nullptr;
      layerActors[k]->SetVisibility(on && !lod);
      lodActors[k]->SetVisibility(on && lod);
    }
    for (int k = 0; k < kOverlayLayerCount; ++k) {
      const bool on = overlays[k] != nullptr && overlays[k]->count > 0 && overlayOn[k];
      const bool lod = interacting && on && overlays[k]->lod != nullptr;
      overlayActors[k]->SetVisibility(on && !lod);
      overlayLodActors[k]->SetVisibility(on && lod);
    }
    const bool highlight = highlightGeometry->GetNumberOfPoints() > 0 &&
                           overlayActors[static_cast<int>(OverlayLayer::kDefects)]->GetVisibility();
    highlightActor->SetVisibility(highlight);
    ring->SetVisibility(highlight);
    ringShadow->SetVisibility(highlight);
    // The tube filter has nothing to draw until the path preview has posed the arm.
    if (robotSkeleton->GetNumberOfPoints() < 2)
      layerActors[static_cast<int>(PlanLayer::kRobot)]->SetVisibility(false);
    // Tour numbers are text textures: hidden while the view moves.
    const bool labels =
        plan != nullptr && !planSuppressed && !interacting && layerOn[static_cast<int>(PlanLayer::kTour)];
    for (auto& a : tourLabels) a->SetVisibility(labels);
    marker3d->SetVisibility(plan != nullptr && !planSuppressed &&
                            layerOn[static_cast<int>(PlanLayer::kRobot)] &&
                            markerGeometry->GetNumberOfPoints() > 0);
  }

  static void onRenderStart(vtkObject*, unsigned long, void* clientData, void*) {
    static_cast<Impl*>(clientData)->updateScaleBar();
  }

  /// The interactor style's StartInteractionEvent / EndInteractionEvent (mouse drag, wheel step).
  static void onInteraction(vtkObject*, unsigned long event, void* clientData, void*) {
    auto* self = static_cast<Impl*>(clientData);
    if (event == vtkCommand::StartInteractionEvent) {
      self->stillTimer->stop();
      self->setInteracting(true);
    } else if (event == vtkCommand::EndInteractionEvent) {
      self->stillTimer->start(kStillDelayMs);
    }
  }

  /// Qt's device pixel ratio of the view (1 on a normal screen, 2 on a 200 % one).
  double qtPixelRatio() const { return widget ? widget->devicePixelRatioF() : 1.0; }
  /// Render-window pixels per widget pixel now: Qt's ratio, times kInteractionPixelScale while the view
  /// moves. Every size given in px is multiplied by this.
  double renderPixelRatio() const {
    return qtPixelRatio() * (reducedResolution ? kInteractionPixelScale : 1.0);
  }

  /// The highlight ring (a circle of `radius` render-window pixels around the origin).
  void buildRing(double radius) {
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    const int segments = 48;
    std::vector<vtkIdType> ids;
    for (int i = 0; i <= segments; ++i) {
      const double a = 2.0 * vtkMath::Pi() * i / segments;
      ids.push_back(pts->InsertNextPoint(radius * std::cos(a), radius * std::sin(a), 0.0));
    }
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    ringGeometry->SetPoints(pts);
    ringGeometry->SetLines(lines);
    ringGeometry->Modified();
  }

  /// Sets every size given in px (points, marker, ring) for the current render-window pixel ratio.
  void applyPixelSizes() {
    const double r = renderPixelRatio();
    auto px = [r](double size) { return static_cast<float>(std::max(1.0, size * r)); };
    for (int k : {static_cast<int>(PlanLayer::kRegions), static_cast<int>(PlanLayer::kCoverage)}) {
      layerActors[k]->GetProperty()->SetPointSize(px(kCloudPointPx));
      lodActors[k]->GetProperty()->SetPointSize(px(kLodCloudPointPx));
    }
    for (int k = 0; k < kOverlayLayerCount; ++k)
      overlayActors[k]->GetProperty()->SetPointSize(px(kOverlayPointPx[k]));  // the subset shares it
    overlayActors[static_cast<int>(OverlayLayer::kDefects)]->GetProperty()->SetLineWidth(px(kAxisLinePx));
    highlightActor->GetProperty()->SetPointSize(px(kHighlightMarkerPx));
    highlightActor->GetProperty()->SetLineWidth(px(kHighlightAxisLinePx));
    buildRing(kHighlightRingPx * r);
    ringShadow->GetProperty()->SetLineWidth(px(5.0));
    ring->GetProperty()->SetLineWidth(px(2.5));
  }

  /// Draws into a smaller framebuffer while the view moves (kInteractionPixelScale), at full resolution
  /// otherwise. Renders nothing itself.
  void setReducedResolution(bool on) {
    if (reducedResolution == on || !widget) return;
    vtkRenderWindow* renderWindow = widget->renderWindow();
    const int widthBefore = renderWindow->GetSize()[0];
    const int heightBefore = renderWindow->GetSize()[1];
    reducedResolution = on;
    widget->setCustomDevicePixelRatio(on ? qtPixelRatio() * kInteractionPixelScale : 0.0);
    // VTK 9.1 applies a new ratio to the render window (size, DPI, mouse coordinates) on the next resize
    // only: resize it now, so the next frame, a pick or a screenshot already uses the new size.
    QMetaObject::invokeMethod(widget, "updateSize", Qt::DirectConnection);
    // The press that started the drag was recorded in the old pixels (origin bottom left): convert it, or
    // the first mouse move would read as a jump of half the view and spin the camera.
    const int widthAfter = renderWindow->GetSize()[0];
    const int heightAfter = renderWindow->GetSize()[1];
    vtkRenderWindowInteractor* interactor = widget->interactor();
    if (interactor && widthBefore > 0 && heightBefore > 0 &&
        (widthAfter != widthBefore || heightAfter != heightBefore)) {
      const double sx = static_cast<double>(widthAfter) / widthBefore;
      const double sy = static_cast<double>(heightAfter) / heightBefore;
      auto convert = [&](const int* p, int* out) {
        out[0] = static_cast<int>(std::lround(p[0] * sx));
        out[1] = heightAfter - 1 - static_cast<int>(std::lround((heightBefore - 1 - p[1]) * sy));
      };
      int position[2], last[2];
      convert(interactor->GetEventPosition(), position);
      convert(interactor->GetLastEventPosition(), last);
      interactor->SetEventPosition(position);
      interactor->SetLastEventPosition(last[0], last[1]);
    }
    applyPixelSizes();
  }

  /// Swaps between the level of detail and the full view; renders nothing itself.
  void setInteracting(bool on) {
    if (interacting == on) return;
    interacting = on;
    setReducedResolution(on);
    // FXAA is a full-screen pass: worth it on a still frame, not while the view moves.
    renderer->SetUseFXAA(!on);
    // Lines wider than 1 px go through a geometry shader, slow under a software OpenGL: 1 px while moving.
    for (int k : {static_cast<int>(PlanLayer::kFrustums), static_cast<int>(PlanLayer::kTour),
                  static_cast<int>(PlanLayer::kUnreachable)})
      layerActors[k]->GetProperty()->SetLineWidth(on ? 1.0F : lineWidth(static_cast<PlanLayer>(k)));
    // The part's shading with the light kit costs about twice that with one headlight under a software
    // OpenGL; the headlight keeps the shape readable while it moves.
    renderer->RemoveAllLights();
    if (on) {
      renderer->AddLight(headlight);
    } else {
      kitLights->InitTraversal();
      while (vtkLight* light = kitLights->GetNextItem()) renderer->AddLight(light);
    }
    applyLayerVisibility();
  }

  static float lineWidth(PlanLayer layer) {
    return layer == PlanLayer::kTour || layer == PlanLayer::kUnreachable ? 2.0F : 1.5F;
  }

  /// Shows the full detail (the still timer's job, or before a pick); renders at once if asked.
  void endInteraction(bool renderNow) {
    stillTimer->stop();
    if (!interacting) return;
    setInteracting(false);
    if (renderNow) {
      render();
      widget->update();
    }
  }

  /// Places the highlight (bigger marker + ring) on the highlighted defect, or hides it.
  void updateHighlight() {
    highlightGeometry->Initialize();
    const auto& o = overlays[static_cast<int>(OverlayLayer::kDefects)];
    int shown = -1;
    if (o && highlightedDefect >= 0) {
      const auto it = std::find(o->sourceIndex.begin(), o->sourceIndex.end(), highlightedDefect);
      if (it != o->sourceIndex.end()) shown = static_cast<int>(it - o->sourceIndex.begin());
    }
    if (shown >= 0) {
      double p[3];
      o->polyData->GetPoint(shown, p);
      vtkNew<vtkPoints> pts;
      pts->InsertNextPoint(p);
      vtkNew<vtkCellArray> verts;
      const vtkIdType id = 0;
      verts->InsertNextCell(1, &id);
      highlightGeometry->SetPoints(pts);
      highlightGeometry->SetVerts(verts);
      const auto axis = std::find(o->axisSource.begin(), o->axisSource.end(), highlightedDefect);
      if (axis != o->axisSource.end()) {
        const vtkIdType first = o->count + 2 * static_cast<vtkIdType>(axis - o->axisSource.begin());
        const vtkIdType ends[2] = {pts->InsertNextPoint(o->polyData->GetPoint(first)),
                                   pts->InsertNextPoint(o->polyData->GetPoint(first + 1))};
        vtkNew<vtkCellArray> lines;
        lines->InsertNextCell(2, ends);
        highlightGeometry->SetLines(lines);
      }
      ring->GetPositionCoordinate()->SetValue(p);
      ringShadow->GetPositionCoordinate()->SetValue(p);
    }
    highlightGeometry->Modified();
    applyLayerVisibility();
  }

  /// The defect marker under display pixel (x, y) (device pixels, origin bottom left): the one nearest the
  /// camera among those whose marker disc contains the pixel; -1 when none or the overlay is hidden. Screen
  /// space, so a marker hidden behind the part is picked too (the markers are few and drawn large).
  int defectAt(double x, double y) {
    const int k = static_cast<int>(OverlayLayer::kDefects);
    const auto& o = overlays[k];
    if (!o || !overlayActors[k]->GetVisibility() || o->count == 0) return -1;
    const double radius = (kDefectMarkerPx / 2.0 + 3.0) * renderPixelRatio();
    int best = -1;
    double bestDepth = 2.0;
    vtkPoints* pts = o->polyData->GetPoints();
    auto toDisplay = [&](vtkIdType i, double d[3]) {
      double p[3];
      pts->GetPoint(i, p);
      renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
      renderer->WorldToDisplay();
      renderer->GetDisplayPoint(d);
      return d[2] >= 0.0 && d[2] <= 1.0;  // inside the clipping range
    };
    for (vtkIdType i = 0; i < o->count; ++i) {
      double d[3];
      if (!toDisplay(i, d)) continue;
      if (std::hypot(d[0] - x, d[1] - y) <= radius && d[2] < bestDepth) {
        bestDepth = d[2];
        best = o->sourceIndex[static_cast<size_t>(i)];
      }
    }
    // An axis line is picked within its half width (plus a margin) of the segment between its projected
    // ends; its depth at the nearest point competes with the markers'.
    const double lineRadius = (kAxisLinePx / 2.0 + 3.0) * renderPixelRatio();
    for (size_t line = 0; line < o->axisSource.size(); ++line) {
      double a[3], b[3];
      const vtkIdType first = o->count + 2 * static_cast<vtkIdType>(line);
      if (!toDisplay(first, a) || !toDisplay(first + 1, b)) continue;
      const double ux = b[0] - a[0], uy = b[1] - a[1];
      const double length2 = ux * ux + uy * uy;
      const double t =
          length2 > 0.0 ? std::clamp(((x - a[0]) * ux + (y - a[1]) * uy) / length2, 0.0, 1.0) : 0.0;
      const double depth = a[2] + t * (b[2] - a[2]);
      if (std::hypot(a[0] + t * ux - x, a[1] + t * uy - y) <= lineRadius && depth < bestDepth) {
        bestDepth = depth;
        best = o->axisSource[line];
      }
    }
    return best;
  }

  // The scale bar shows a round length at the focal plane, about a sixth of the view wide.
  void updateScaleBar() {
    const int* size = renderer->GetSize();
    const bool visible = part && size[0] > 0 && size[1] > 0;
    scaleBar->SetVisibility(visible);
    scaleText->SetVisibility(visible);
    if (!visible) return;
    vtkCamera* camera = renderer->GetActiveCamera();
    const double height = size[1];
    const double mmPerPixel = camera->GetParallelProjection()
                                  ? 2.0 * camera->GetParallelScale() / height
                                  : 2.0 * camera->GetDistance() *
                                        std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0) /
                                        height;
    if (!(mmPerPixel > 0.0) || !std::isfinite(mmPerPixel)) {
      scaleBar->SetVisibility(false);
      scaleText->SetVisibility(false);
      return;
    }
    const double dpr = renderPixelRatio();
    const double targetPx = std::clamp(size[0] / 6.0, 60.0 * dpr, 220.0 * dpr);
    const double raw = targetPx * mmPerPixel;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / decade;
    const double nice = (f >= 5.0 ? 5.0 : f >= 2.0 ? 2.0 : 1.0) * decade;
    const double lengthPx = nice / mmPerPixel;

    const double right = size[0] - 24.0 * dpr;
    const double left = right - lengthPx;
    const double y = 22.0 * dpr;
    const double tick = 5.0 * dpr;
    // Rebuilt only when it changes: a Modified() geometry every frame would re-upload it every frame.
    if (std::abs(left - lastScaleBar[0]) < 0.5 && std::abs(right - lastScaleBar[1]) < 0.5 &&
        std::abs(y - lastScaleBar[2]) < 1e-9 && std::abs(dpr - lastScaleBar[3]) < 1e-9)
      return;
    lastScaleBar[0] = left;
    lastScaleBar[1] = right;
    lastScaleBar[2] = y;
    lastScaleBar[3] = dpr;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(left, y, 0);
    points->InsertNextPoint(right, y, 0);
    points->InsertNextPoint(left, y - tick, 0);
    points->InsertNextPoint(left, y + tick, 0);
    points->InsertNextPoint(right, y - tick, 0);
    points->InsertNextPoint(right, y + tick, 0);
    vtkNew<vtkCellArray> lines;
    const vtkIdType segments[3][2] = {{0, 1}, {2, 3}, {4, 5}};
    for (const auto& s : segments) lines->InsertNextCell(2, s);
    scaleBarGeometry->SetPoints(points);
    scaleBarGeometry->SetLines(lines);
    scaleBarGeometry->Modified();

    const QLocale locale;
    const int decimals = nice >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(nice)));
    const QString text = PartView::tr("%1 mm").arg(locale.toString(nice, 'f', decimals));
    scaleText->SetInput(text.toUtf8().constData());
    scaleText->GetTextProperty()->SetFontSize(static_cast<int>(13 * dpr));
    scaleText->SetDisplayPosition(static_cast<int>((left + right) / 2.0),
                                  static_cast<int>(y + tick + 3 * dpr));
  }

  void render() {
    if (widget) widget->renderWindow()->Render();
  }

  /// One render at the next event-loop turn, however many overlay changes come before it.
  void scheduleRender() {
    if (renderPending || !widget) return;
    renderPending = true;
    QTimer::singleShot(0, widget, [this] {
      renderPending = false;
      QElapsedTimer clock;
      clock.start();
      render();
      if (firstPlanFrame) {
        firstPlanFrame = false;
        core::logDebug("plan view: first frame (uploads the layers) took " + std::to_string(clock.elapsed()) +
                       " ms");
      }
      widget->update();
    });
  }
};

std::shared_ptr<const PartView::Prepared> PartView::prepare(const core::Mesh& mesh) {
  auto prepared = std::make_shared<Prepared>();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d p = mesh.vertices[i] * kMmPerMetre;
    points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()),
                       static_cast<vtkIdType>(3 * mesh.triangles.size()));
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const vtkIdType ids[3] = {t.x(), t.y(), t.z()};
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> raw;
  raw->SetPoints(points);
  raw->SetPolys(polys);

  // The core already orients triangles outwards; only split normals at feature edges, never flip.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(raw);
  normals->SetFeatureAngle(kFeatureAngleDeg);
  normals->SplittingOn();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->Update();
  prepared->polyData = vtkSmartPointer<vtkPolyData>::New();
  prepared->polyData->ShallowCopy(normals->GetOutput());
  return prepared;
}

QSurfaceFormat PartView::defaultSurfaceFormat() {
  QSurfaceFormat format = QVTKOpenGLNativeWidget::defaultFormat();
  // No multisampled default framebuffer: FXAA smooths the edges, and multisampling is what makes a frame
  // expensive under a software OpenGL.
  format.setSamples(0);
  return format;
}

PartView::PartView(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>()) {
  setObjectName(QStringLiteral("partView"));
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  d_->widget = new QVTKOpenGLNativeWidget(this);
  d_->widget->setObjectName(QStringLiteral("partRenderWidget"));
  d_->widget->setRenderWindow(d_->window);
  d_->window->AddRenderer(d_->renderer);
  // FXAA instead of 8x multisampling: the same smooth edges on a GPU, and several times cheaper under a
  // software OpenGL (Mesa llvmpipe), where multisampled framebuffers dominate the frame time.
  d_->window->SetMultiSamples(0);
  d_->renderer->UseFXAAOn();
  d_->renderer->UseDepthPeelingOff();  // the one translucent layer (table plane) blends in one pass
  layout->addWidget(d_->widget, 0, 0);

  // Qt, not VTK, draws the placeholder: VTK's built-in font has no CJK glyphs.
  d_->placeholder = new QLabel(this);
  d_->placeholder->setObjectName(QStringLiteral("partPlaceholder"));
  d_->placeholder->setAlignment(Qt::AlignCenter);
  d_->placeholder->setWordWrap(true);
  // Fills the view and wraps to its width (no minimum width of its own, so it never widens the window).
  d_->placeholder->setMargin(40);
  d_->placeholder->setAttribute(Qt::WA_TransparentForMouseEvents);
  d_->placeholder->setStyleSheet(
      QStringLiteral("QLabel { color: #f2f3f5; font-size: 12pt; background: transparent; }"));
  layout->addWidget(d_->placeholder, 0, 0);
  d_->legend = new QLabel(this);
  d_->legend->setObjectName(QStringLiteral("planLegend"));
  d_->legend->setAttribute(Qt::WA_TransparentForMouseEvents);
  d_->legend->setStyleSheet(QStringLiteral(
      "QLabel { color: #f2f3f5; background: rgba(30, 32, 36, 150); padding: 6px; border-radius: 4px; }"));
  d_->legend->setVisible(false);
  layout->addWidget(d_->legend, 0, 0, Qt::AlignTop | Qt::AlignLeft);
  d_->widget->installEventFilter(this);
  setPlaceholderText(
      tr("No part loaded.\nOpen a mesh or CAD file with File \u25B8 Open\u2026, pick a demo part, "
         "or drop a file here."));

  vtkRenderer* r = d_->renderer;
  r->GradientBackgroundOn();
  r->SetBackground(0.29, 0.31, 0.34);   // bottom
  r->SetBackground2(0.73, 0.75, 0.78);  // top
  vtkNew<vtkLightKit> lights;
  lights->SetKeyLightIntensity(0.85);
  lights->AddLightsToRenderer(r);
  r->GetLights()->InitTraversal();
  while (vtkLight* light = r->GetLights()->GetNextItem()) d_->kitLights->AddItem(light);
  d_->headlight->SetLightTypeToHeadlight();
  d_->headlight->SetIntensity(0.95);

  d_->mapper->ScalarVisibilityOff();
  d_->actor->SetMapper(d_->mapper);
  vtkProperty* prop = d_->actor->GetProperty();
  prop->SetInterpolationToPhong();
  prop->SetColor(0.56, 0.64, 0.75);
  prop->SetAmbient(0.10);
  prop->SetDiffuse(0.78);
  prop->SetSpecular(0.55);
  prop->SetSpecularPower(40.0);
  prop->SetSpecularColor(1.0, 1.0, 1.0);
  d_->actor->SetVisibility(false);
  r->AddActor(d_->actor);

  // Plan layers. Points and lines are unlit flat colours so they read the same from every side.
  // The level-of-detail actor of layer k: unlit, direct colours per point (clouds) or per cell (outlines).
  auto addLodActor = [&](int k, bool pointColours) {
    vtkPolyDataMapper* lm = d_->lodMappers[k];
    if (pointColours)
      lm->SetScalarModeToUsePointData();
    else
      lm->SetScalarModeToUseCellData();
    lm->SetColorModeToDirectScalars();
    lm->ScalarVisibilityOn();
    vtkActor* la = d_->lodActors[k];
    la->SetMapper(lm);
    la->PickableOff();
    la->SetVisibility(false);
    la->GetProperty()->LightingOff();
    r->AddActor(la);
    return la;
  };
  for (int k = 0; k < kPlanLayerCount; ++k) {
    vtkPolyDataMapper* m = d_->layerMappers[k];
    m->SetScalarModeToUseCellData();
    m->SetColorModeToDirectScalars();
    m->ScalarVisibilityOn();
    vtkActor* a = d_->layerActors[k];
    a->SetMapper(m);
    a->SetVisibility(false);
    a->PickableOff();
    vtkProperty* p = a->GetProperty();
    const auto layer = static_cast<PlanLayer>(k);
    if (layer == PlanLayer::kRegions || layer == PlanLayer::kCoverage) {
      // Plain unlit vertices coloured per point; 1 M of them at 2 px stay affordable under a software OpenGL.
      m->SetScalarModeToUsePointData();
      p->LightingOff();
      addLodActor(k, true);
    } else if (layer == PlanLayer::kCell) {
      p->LightingOff();  // shading baked into the face colours (preparePlan)
    } else if (layer == PlanLayer::kRobot) {
      m->ScalarVisibilityOff();
      p->SetColor(0.80, 0.82, 0.85);
      p->SetSpecular(0.4);
    } else {
      p->SetLineWidth(Impl::lineWidth(layer));
      p->LightingOff();
    }
    if (layer == PlanLayer::kPatches) {
      // The level of detail of a large plan: the outlines alone, 1 px (no geometry-shader wide lines).
      addLodActor(k, false)->GetProperty()->SetLineWidth(1.0F);
    }
    r->AddActor(a);
  }
  d_->layerActors[static_cast<int>(PlanLayer::kRegions)]->PickableOn();
  d_->layerActors[static_cast<int>(PlanLayer::kPatches)]->PickableOn();
  d_->layerActors[static_cast<int>(PlanLayer::kFrustums)]->PickableOn();
  d_->layerActors[static_cast<int>(PlanLayer::kUnreachable)]->PickableOn();  // ids are patch indices
  d_->robotTubes->SetInputData(d_->robotSkeleton);
  d_->robotTubes->SetRadius(28.0);
  d_->robotTubes->SetNumberOfSides(16);
  d_->robotTubes->CappingOn();
  d_->layerMappers[static_cast<int>(PlanLayer::kRobot)]->SetInputConnection(d_->robotTubes->GetOutputPort());
  d_->markerMapper->SetInputData(d_->markerGeometry);
  d_->marker3d->SetMapper(d_->markerMapper);
  d_->marker3d->GetProperty()->SetColor(1.0, 1.0, 1.0);
  d_->marker3d->GetProperty()->SetLineWidth(3.0F);
  d_->marker3d->GetProperty()->LightingOff();
  d_->marker3d->SetVisibility(false);
  d_->marker3d->PickableOff();
  r->AddActor(d_->marker3d);
  // Overlays: the cloud as small points, boundaries and defects as shaded spheres, the plane translucent.
  for (int k = 0; k < kOverlayLayerCount; ++k) {
    vtkMapper* m = d_->overlayMappers[k];
    m->SetScalarModeToUsePointFieldData();
    m->SelectColorArray("colours");
    m->SetColorModeToDirectScalars();
    m->ScalarVisibilityOn();
    vtkActor* a = d_->overlayActors[k];
    a->SetMapper(m);
    a->PickableOff();
    a->GetProperty()->SetRenderPointsAsSpheres(k >= static_cast<int>(OverlayLayer::kBoundaryBefore));
    a->GetProperty()->LightingOff();
    if (k == static_cast<int>(OverlayLayer::kTablePlane)) a->GetProperty()->SetOpacity(0.28);
    if (k == static_cast<int>(OverlayLayer::kDefects)) {
      a->GetProperty()->LightingOn();
      a->GetProperty()->SetRenderLinesAsTubes(true);  // scratch axes: shaded like the markers
    }
    a->SetVisibility(false);
    r->AddActor(a);
    vtkMapper* lm = d_->overlayLodMappers[k];
    lm->SetScalarModeToUsePointFieldData();
    lm->SelectColorArray("colours");
    lm->SetColorModeToDirectScalars();
    lm->ScalarVisibilityOn();
    vtkActor* la = d_->overlayLodActors[k];
    la->SetMapper(lm);
    la->PickableOff();
    la->SetProperty(a->GetProperty());
    la->SetVisibility(false);
    r->AddActor(la);
  }
  // The highlighted defect: a bigger, shaded marker in highlight yellow over the class-coloured one, and a
  // dark-edged yellow ring in screen space (drawn over everything, so it shows even behind the part).
  d_->highlightMapper->SetInputData(d_->highlightGeometry);
  d_->highlightMapper->ScalarVisibilityOff();
  d_->highlightActor->SetMapper(d_->highlightMapper);
  d_->highlightActor->PickableOff();
  d_->highlightActor->GetProperty()->SetColor(1.0, 0.92, 0.23);
  d_->highlightActor->GetProperty()->SetRenderPointsAsSpheres(true);
  d_->highlightActor->GetProperty()->SetRenderLinesAsTubes(true);
  d_->highlightActor->SetVisibility(false);
  r->AddActor(d_->highlightActor);
  vtkActor2D* rings[2] = {d_->ringShadow, d_->ring};
  for (int i = 0; i < 2; ++i) {
    vtkNew<vtkPolyDataMapper2D> ringMapper;
    ringMapper->SetInputData(d_->ringGeometry);
    ringMapper->ScalarVisibilityOff();
    rings[i]->SetMapper(ringMapper);
    rings[i]->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    if (i == 0) {
      rings[i]->GetProperty()->SetColor(0.10, 0.10, 0.12);
    } else {
      rings[i]->GetProperty()->SetColor(1.0, 0.92, 0.23);
    }
    rings[i]->PickableOff();
    rings[i]->SetVisibility(false);
    r->AddActor2D(rings[i]);
  }
  d_->applyPixelSizes();
  d_->actor->PickableOff();
  d_->picker->SetTolerance(0.004);
  d_->picker->PickFromListOff();

  vtkNew<vtkPolyDataMapper2D> barMapper;
  barMapper->SetInputData(d_->scaleBarGeometry);
  d_->scaleBar->SetMapper(barMapper);
  d_->scaleBar->GetProperty()->SetColor(0.96, 0.96, 0.97);
  d_->scaleBar->GetProperty()->SetLineWidth(2.0F);
  d_->scaleBar->SetVisibility(false);
  r->AddActor2D(d_->scaleBar);
  vtkTextProperty* text = d_->scaleText->GetTextProperty();
  text->SetColor(0.96, 0.96, 0.97);
  text->SetJustificationToCentered();
  text->SetVerticalJustificationToBottom();
  text->ShadowOff();
  d_->scaleText->SetVisibility(false);
  r->AddActor2D(d_->scaleText);
  d_->startCallback->SetClientData(d_.get());
  d_->startCallback->SetCallback(&Impl::onRenderStart);
  r->AddObserver(vtkCommand::StartEvent, d_->startCallback);

  vtkRenderWindowInteractor* interactor = d_->widget->interactor();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  // Aim for 30 frames/s while moving (read by VTK's own LOD props), take any time for the still frame.
  interactor->SetDesiredUpdateRate(30.0);
  interactor->SetStillUpdateRate(0.001);
  d_->stillTimer = new QTimer(this);
  d_->stillTimer->setSingleShot(true);
  connect(d_->stillTimer, &QTimer::timeout, this, [this] { d_->endInteraction(true); });
  d_->interactionCallback->SetClientData(d_.get());
  d_->interactionCallback->SetCallback(&Impl::onInteraction);
  style->AddObserver(vtkCommand::StartInteractionEvent, d_->interactionCallback);
  style->AddObserver(vtkCommand::EndInteractionEvent, d_->interactionCallback);

  d_->axes->SetShaftTypeToCylinder();
  d_->axes->SetCylinderRadius(0.03);
  d_->axes->SetConeRadius(0.35);
  d_->axes->SetTotalLength(1.0, 1.0, 1.0);
  styleAxisCaption(d_->axes->GetXAxisCaptionActor2D(), 0.95, 0.45, 0.42);
  styleAxisCaption(d_->axes->GetYAxisCaptionActor2D(), 0.50, 0.85, 0.50);
  styleAxisCaption(d_->axes->GetZAxisCaptionActor2D(), 0.50, 0.65, 0.98);
  d_->marker->SetOrientationMarker(d_->axes);
  d_->marker->SetInteractor(interactor);
  d_->marker->SetViewport(0.0, 0.0, 0.14, 0.2);
  d_->marker->SetEnabled(1);
  d_->marker->InteractiveOff();
  resetCamera();
}

PartView::~PartView() {
  // The observers hold a raw pointer to Impl; detach them before Impl goes.
  d_->renderer->RemoveObserver(d_->startCallback);
  if (vtkInteractorObserver* style = d_->widget->interactor()->GetInteractorStyle())
    style->RemoveObserver(d_->interactionCallback);
  d_->stillTimer->stop();
  d_->marker->SetEnabled(0);
}

void PartView::showPart(std::shared_ptr<const Prepared> part, const QString& label) {
  d_->part = std::move(part);
  d_->label = label;
  d_->mapper->SetInputData(d_->part ? d_->part->polyData.Get() : nullptr);
  d_->actor->SetVisibility(d_->part != nullptr);
  d_->placeholder->setVisible(d_->part == nullptr);
  showPlan(nullptr);
  resetCamera();
}

void PartView::clearPart() {
  showPart(nullptr, QString());
}

bool PartView::hasPart() const {
  return d_->part != nullptr;
}

QString PartView::partLabel() const {
  return d_->label;
}

void PartView::resetCamera() {
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  double bounds[6] = {-50, 50, -50, 50, -50, 50};
  if (d_->part && d_->part->polyData->GetNumberOfPoints() > 0) d_->part->polyData->GetBounds(bounds);
  const double center[3] = {(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                            (bounds[4] + bounds[5]) / 2};
  // Front-right-top isometric view with z up: how a part usually sits on the fixture.
  const double direction[3] = {0.55, -1.0, 0.75};
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0] + direction[0], center[1] + direction[1], center[2] + direction[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  d_->renderer->ResetCamera(bounds);
  camera->Zoom(1.15);
  d_->renderer->ResetCameraClippingRange(bounds);
  d_->render();
  d_->widget->update();
}

void PartView::showPlan(std::shared_ptr<const PreparedPlan> plan) {
  vtkRenderer* r = d_->renderer;
  for (auto& a : d_->tourLabels) r->RemoveActor(a);
  d_->tourLabels.clear();
  d_->plan = std::move(plan);
  const PreparedPlan* p = d_->plan.get();
  for (int k = 0; k < kPlanLayerCount; ++k) {
    if (k == static_cast<int>(PlanLayer::kRobot)) continue;
    d_->layerMappers[k]->SetInputData(p ? p->layers[k].Get() : nullptr);
    d_->lodMappers[k]->SetInputData(p ? p->lod[k].Get() : nullptr);
  }
  d_->robotSkeleton->Initialize();
  d_->markerGeometry->Initialize();
  if (p) {
    for (const PreparedPlan::Label& l : p->tourLabels) {
      vtkNew<vtkBillboardTextActor3D> a;
      a->SetInput(QString::number(l.number).toUtf8().constData());
      a->SetPosition(l.positionMm.x(), l.positionMm.y(), l.positionMm.z());
      a->GetTextProperty()->SetColor(1.0, 0.86, 0.5);
      a->GetTextProperty()->SetFontSize(static_cast<int>(12 * devicePixelRatioF()));
      a->GetTextProperty()->BoldOn();
      a->PickableOff();
      r->AddActor(a);
      d_->tourLabels.emplace_back(a);
    }
    const QLocale locale;
    QString legend = tr("Regions N<sub>R</sub> = %1 (γ = %2°)<br>Patches: %3<br>Coverage: %4 %"
                        "<br><span style='color:#f28b82'>■</span> not covered (coverage layer)")
                         .arg(p->regionCount)
                         .arg(locale.toString(p->gammaDeg, 'f', 0))
                         .arg(p->patchCount)
                         .arg(percentRoundedDown(p->coverage, 2, locale));
    if (p->unreachableCount >= 0)
      legend += QStringLiteral("<br>") + tr("<span style='color:#e62828'>☒</span> unreachable where the part "
                                            "lies: %1 of %2 passes")
                                             .arg(locale.toString(p->unreachableCount))
                                             .arg(locale.toString(p->patchCount));
    d_->legend->setText(legend);
  }
  d_->legend->setVisible(p != nullptr && !d_->planSuppressed);
  d_->applyLayerVisibility();
  d_->firstPlanFrame = p != nullptr;
  // Drawn at the next event-loop turn, not inside the caller's slot: the docks and the status bar update
  // first, and the render (the one that uploads the new layers to the GPU) is the window's only wait.
  d_->scheduleRender();
}

int PartView::unreachablePatchCount() const {
  return d_->plan ? d_->plan->unreachableCount : -1;
}

bool PartView::hasPlan() const {
  return d_->plan != nullptr;
}

std::shared_ptr<const PartView::PreparedOverlay> PartView::prepareOverlay(
    const std::vector<Eigen::Vector3d>& pointsM, const std::vector<QRgb>& colours, bool polygon,
    const std::vector<OverlayAxis>& axes) {
  auto out = std::make_shared<PreparedOverlay>();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("colours");
  rgb->SetNumberOfComponents(3);
  const bool perPoint = colours.size() == pointsM.size();
  auto colourOf = [&](size_t i) { return perPoint ? colours[i] : qRgb(170, 174, 180); };
  auto insert = [&](const Eigen::Vector3d& p) {
    return points->InsertNextPoint(p.x() * kMmPerMetre, p.y() * kMmPerMetre, p.z() * kMmPerMetre);
  };
  out->sourceCount = static_cast<int>(pointsM.size());
  out->sourceIndex.reserve(pointsM.size());
  for (size_t i = 0; i < pointsM.size(); ++i) {
    const Eigen::Vector3d& p = pointsM[i];
    if (!p.allFinite()) continue;
    out->sourceIndex.push_back(static_cast<int>(i));
    insert(p);
    appendColour(rgb, colourOf(i));
  }
  const vtkIdType n = points->GetNumberOfPoints();
  vtkNew<vtkCellArray> lines;
  if (!polygon && axes.size() == pointsM.size()) {
    for (int i : out->sourceIndex) {
      const OverlayAxis& axis = axes[static_cast<size_t>(i)];
      if (!axis.has || !axis.aM.allFinite() || !axis.bM.allFinite() || axis.aM == axis.bM) continue;
      out->axisSource.push_back(i);
      const vtkIdType ends[2] = {insert(axis.aM), insert(axis.bM)};
      appendColour(rgb, colourOf(static_cast<size_t>(i)));
      appendColour(rgb, colourOf(static_cast<size_t>(i)));
      lines->InsertNextCell(2, ends);
    }
  }
  vtkNew<vtkCellArray> cells;
  if (polygon && n >= 3) {
    std::vector<vtkIdType> ids(static_cast<size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) ids[static_cast<size_t>(i)] = i;
    cells->InsertNextCell(n, ids.data());
  } else {
    for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);
  }
  out->polyData = vtkSmartPointer<vtkPolyData>::New();
  out->polyData->SetPoints(points);
  if (polygon && n >= 3) {
    out->polyData->SetPolys(cells);
  } else {
    out->polyData->SetVerts(cells);
  }
  if (lines->GetNumberOfCells() > 0) out->polyData->SetLines(lines);
  out->polyData->GetPointData()->AddArray(rgb);
  out->count = static_cast<int>(n);
  if (!polygon) out->lod = decimatedCloud(out->polyData, kLodPoints);
  return out;
}

QColor PartView::defectClassColour(const std::string& className) {
  for (core::DefectClass c : {core::DefectClass::kScratch, core::DefectClass::kPit, core::DefectClass::kDust})
    if (className == core::defectClassName(c)) return defectClassColour(static_cast<int>(c));
  return defectClassColour(static_cast<int>(core::DefectClass::kOther));
}

QColor PartView::defectClassColour(int defectClass) {
  switch (defectClass) {
    case 0:
      return QColor(229, 57, 53);  // scratch: red
    case 1:
      return QColor(251, 140, 0);  // pit / dent: orange
    case 2:
      return QColor(30, 136, 229);  // dust: blue
    default:
      return QColor(142, 36, 170);  // other: purple
  }
}

void PartView::setOverlay(OverlayLayer layer, std::shared_ptr<const PreparedOverlay> overlay) {
  const int k = static_cast<int>(layer);
  d_->overlays[k] = std::move(overlay);
  d_->overlayMappers[k]->SetInputData(d_->overlays[k] ? d_->overlays[k]->polyData.Get() : nullptr);
  d_->overlayLodMappers[k]->SetInputData(d_->overlays[k] ? d_->overlays[k]->lod.Get() : nullptr);
  if (layer == OverlayLayer::kDefects) d_->updateHighlight();
  d_->applyLayerVisibility();
  d_->scheduleRender();
}

bool PartView::setOverlayColours(OverlayLayer layer, const std::vector<QRgb>& colours) {
  const int k = static_cast<int>(layer);
  const std::shared_ptr<const PreparedOverlay> old = d_->overlays[k];
  if (!old || colours.size() != static_cast<size_t>(old->sourceCount)) return false;
  auto out = std::make_shared<PreparedOverlay>(*old);  // shares the index maps
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("colours");
  rgb->SetNumberOfComponents(3);
  rgb->Allocate(3 * static_cast<vtkIdType>(old->sourceIndex.size() + 2 * old->axisSource.size()));
  for (int i : old->sourceIndex) appendColour(rgb, colours[static_cast<size_t>(i)]);
  for (int i : old->axisSource) {  // both ends of each axis line
    appendColour(rgb, colours[static_cast<size_t>(i)]);
    appendColour(rgb, colours[static_cast<size_t>(i)]);
  }
  out->polyData = vtkSmartPointer<vtkPolyData>::New();
  out->polyData->ShallowCopy(old->polyData);     // the same points and cells
  out->polyData->GetPointData()->AddArray(rgb);  // replaces "colours" in the copy only
  // A large cloud's subset takes the new colours too (rebuilt: the same seed picks the same points).
  if (old->lod) out->lod = decimatedCloud(out->polyData, kLodPoints);
  d_->overlays[k] = std::move(out);
  d_->overlayMappers[k]->SetInputData(d_->overlays[k]->polyData);
  d_->overlayLodMappers[k]->SetInputData(d_->overlays[k]->lod);
  d_->applyLayerVisibility();
  d_->scheduleRender();
  return true;
}

void PartView::setHighlightedDefect(int index) {
  d_->highlightedDefect = index >= 0 ? index : -1;
  d_->updateHighlight();
  d_->scheduleRender();
}

void PartView::clearHighlightedDefect() {
  setHighlightedDefect(-1);
}

int PartView::highlightedDefect() const {
  return d_->highlightedDefect;
}

void PartView::focusPoint(const Eigen::Vector3d& pointPartM) {
  if (!pointPartM.allFinite()) return;
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  const Eigen::Vector3d target = mm(pointPartM);
  const Eigen::Vector3d offset(position[0] - focal[0], position[1] - focal[1], position[2] - focal[2]);
  camera->SetFocalPoint(target.x(), target.y(), target.z());
  camera->SetPosition(target.x() + offset.x(), target.y() + offset.y(), target.z() + offset.z());
  d_->renderer->ResetCameraClippingRange();
  d_->scheduleRender();
}

int PartView::overlayPointCount(OverlayLayer layer) const {
  const auto& o = d_->overlays[static_cast<int>(layer)];
  return o ? o->count : 0;
}

int PartView::overlayAxisCount(OverlayLayer layer) const {
  const auto& o = d_->overlays[static_cast<int>(layer)];
  return o ? static_cast<int>(o->axisSource.size()) : 0;
}

void PartView::setOverlayVisible(OverlayLayer layer, bool visible) {
  d_->overlayOn[static_cast<int>(layer)] = visible;
  d_->applyLayerVisibility();
  d_->scheduleRender();
}

bool PartView::overlayVisible(OverlayLayer layer) const {
  return d_->overlayOn[static_cast<int>(layer)];
}

void PartView::setPlanLayersSuppressed(bool suppressed) {
  d_->planSuppressed = suppressed;
  d_->legend->setVisible(d_->plan != nullptr && !suppressed);
  d_->applyLayerVisibility();
  d_->scheduleRender();
}

void PartView::setLayerVisible(PlanLayer layer, bool visible) {
  d_->layerOn[static_cast<int>(layer)] = visible;
  d_->applyLayerVisibility();
  d_->render();
  d_->widget->update();
}

bool PartView::layerVisible(PlanLayer layer) const {
  return d_->layerOn[static_cast<int>(layer)];
}

void PartView::setRobotJoints(const core::JointVector& q) {
  if (!d_->plan) return;
  const PreparedPlan& p = *d_->plan;
  const std::array<Eigen::Isometry3d, 7> frames = p.kinematics.forwardFrames(q);
  vtkNew<vtkPoints> pts;
  // Base column, then the DH frame origins (shoulder, elbow, wrists, flange) and the camera on its holder.
  std::vector<Eigen::Vector3d> chain;
  chain.push_back(mm(p.T_part_base * Eigen::Vector3d(0, 0, 0.0)));
  for (const Eigen::Isometry3d& f : frames) chain.push_back(mm(p.T_part_base * f.translation()));
  chain.push_back(mm(p.T_part_base * (frames[6] * p.T_flange_camera).translation()));
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> ids;
  for (const Eigen::Vector3d& c : chain) {
    // Consecutive identical points (zero-length links) break the tube filter's normals.
    if (!ids.empty()) {
      double last[3];
      pts->GetPoint(ids.back(), last);
      if ((Eigen::Vector3d(last[0], last[1], last[2]) - c).norm() < 1e-3) continue;
    }
    ids.push_back(pts->InsertNextPoint(c.x(), c.y(), c.z()));
  }
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  d_->robotSkeleton->SetPoints(pts);
  d_->robotSkeleton->SetLines(lines);
  d_->robotSkeleton->Modified();
  d_->applyLayerVisibility();
  d_->widget->update();  // coalesced: one render per paint, however often the preview ticks
}

void PartView::setPreviewCamera(const Eigen::Isometry3d* T_part_camera) {
  d_->markerGeometry->Initialize();
  if (T_part_camera && d_->plan) {
    LayerBuilder b;
    const Eigen::Isometry3d& T = *T_part_camera;
    const double s = 0.008;
    const Eigen::Vector3d apex = mm(T.translation());
    const Eigen::Vector3d c[4] = {mm(T * Eigen::Vector3d(-s, -s, 2 * s)),
                                  mm(T * Eigen::Vector3d(s, -s, 2 * s)), mm(T * Eigen::Vector3d(s, s, 2 * s)),
                                  mm(T * Eigen::Vector3d(-s, s, 2 * s))};
    b.polyline({c[0], c[1], c[2], c[3], c[0]}, QColor(255, 255, 255), 0);
    for (const auto& corner : c) b.polyline({apex, corner}, QColor(255, 255, 255), 0);
    d_->markerGeometry->ShallowCopy(b.finish());
  }
  d_->applyLayerVisibility();
  d_->widget->update();  // coalesced: one render per paint, however often the preview ticks
}

bool PartView::isInteracting() const {
  return d_->interacting;
}

QSize PartView::renderSize() const {
  const int* size = d_->widget->renderWindow()->GetSize();
  return QSize(size[0], size[1]);
}

std::vector<double> PartView::benchmarkOrbit(int frames, bool interactive, OrbitStats* stats) {
  std::vector<double> ms;
  if (frames <= 0) return ms;
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  vtkRenderWindow* window = d_->widget->renderWindow();
  d_->endInteraction(false);
  // As the trackball style does on a button press: the level of detail, the interactive update rate.
  if (interactive) {
    d_->setInteracting(true);
    window->SetDesiredUpdateRate(d_->widget->interactor()->GetDesiredUpdateRate());
  }
  window->Render();
  if (stats) {
    stats->renderedSize = renderSize();
    stats->cpuMs.clear();
  }
  auto cpuNowMs = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
  };
  QElapsedTimer timer;
  for (int i = 0; i < frames; ++i) {
    camera->Azimuth(360.0 / frames);
    d_->renderer->ResetCameraClippingRange();
    const double cpuStart = cpuNowMs();
    timer.start();
    window->Render();
    window->WaitForCompletion();
    ms.push_back(static_cast<double>(timer.nsecsElapsed()) / 1.0e6);
    if (stats) stats->cpuMs.push_back(cpuNowMs() - cpuStart);
  }
  if (interactive) {
    window->SetDesiredUpdateRate(d_->widget->interactor()->GetStillUpdateRate());
    d_->endInteraction(true);
  }
  d_->widget->update();
  return ms;
}

bool PartView::eventFilter(QObject* watched, QEvent* event) {
  const bool defectsShown = d_->overlays[static_cast<int>(OverlayLayer::kDefects)] != nullptr &&
                            d_->overlayActors[static_cast<int>(OverlayLayer::kDefects)]->GetVisibility() != 0;
  if (watched == d_->widget && (d_->plan || defectsShown)) {
    if (event->type() == QEvent::MouseButtonPress) {
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() == Qt::LeftButton) {
        d_->pressed = true;
        d_->pressPos = e->pos();
      }
    } else if (event->type() == QEvent::MouseButtonRelease && d_->pressed) {
      auto* e = static_cast<QMouseEvent*>(event);
      d_->pressed = false;
      if ((e->pos() - d_->pressPos).manhattanLength() <= 3) {
        // Pick on what a still frame shows, at full resolution (the press switched to the level of
        // detail and the smaller framebuffer), so the window size below is the full one.
        d_->endInteraction(false);
        const double dpr = d_->renderPixelRatio();
        const int* size = d_->renderer->GetRenderWindow()->GetSize();
        const double x = e->pos().x() * dpr;
        const double y = size[1] - 1 - e->pos().y() * dpr;
        const int defect = d_->defectAt(x, y);
        if (defect >= 0) {
          emit defectPicked(defect);
        } else if (d_->plan && d_->picker->Pick(x, y, 0.0, d_->renderer) && d_->picker->GetCellId() >= 0) {
          vtkActor* actor = d_->picker->GetActor();
          vtkDataSet* picked = d_->picker->GetDataSet();
          auto* ids = picked ? vtkIntArray::SafeDownCast(picked->GetCellData()->GetArray("id")) : nullptr;
          const int id = ids ? ids->GetValue(d_->picker->GetCellId()) : -1;
          if (actor == d_->layerActors[static_cast<int>(PlanLayer::kRegions)].Get()) {
            emit regionPicked(id);
          } else if (id >= 0) {
            emit patchPicked(id);
          }
        } else {
          emit pickCleared();
        }
      }
    }
  }
  return QWidget::eventFilter(watched, event);
}

void PartView::setPlaceholderText(const QString& text) {
  d_->placeholder->setText(text);
}

QImage PartView::grabFramebuffer() {
  d_->endInteraction(false);  // a screenshot shows the full detail at full resolution
  return d_->widget->grabFramebuffer();
}

QWidget* PartView::renderWidget() const {
  return d_->widget;
}

void PartView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    setPlaceholderText(
        tr("No part loaded.\nOpen a mesh or CAD file with File \u25B8 Open\u2026, pick a demo part, "
           "or drop a file here."));
    d_->widget->update();
  }
  QWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
