// The 3D view of the loaded part (VTK inside, hidden behind a pimpl so this header stays VTK-free).
#pragma once

#include <QColor>
#include <QImage>
#include <QSurfaceFormat>
#include <QWidget>
#include <memory>
#include <string>

#include <vector>

#include "core/cell/cell_description.h"
#include "core/kinematics/ur_kinematics.h"
#include "core/mesh/mesh.h"
#include "core/planning/scan_plan.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Layers of a plan drawn over the part (each one actor: a 1,000-patch plan or 1 M points stay interactive).
enum class PlanLayer {
  kRegions = 0,      ///< exterior points coloured by region
  kPatches = 1,      ///< patch outlines with their scan direction (arrow)
  kFrustums = 2,     ///< the line camera at the start of each pass, as a small frustum
  kTour = 3,         ///< the tour as a polyline, every k-th pass numbered
  kCoverage = 4,     ///< passes covering each point as a heat map; uncovered check points in red
  kCell = 5,         ///< table, robot base, depth camera
  kRobot = 6,        ///< the UR arm at the path preview's joints
  kUnreachable = 7,  ///< outlines of the passes the arm cannot follow where the part lies, red
};
constexpr int kPlanLayerCount = 8;

/// Layers of the Localise and Scan stages (each one actor), drawn in the part frame like the plan layers.
enum class OverlayLayer {
  kDepthCloud = 0,      ///< the depth camera's points around the part (table grey, anything else amber)
  kTablePlane = 1,      ///< the fitted table plane, a translucent square under the part
  kBoundaryBefore = 2,  ///< the measured hole boundary placed with the nominal pose (before ICP), orange
  kBoundaryAfter = 3,   ///< the same boundary placed with the localised pose (after ICP), green
  kDefects = 4,         ///< defects found by the scan, one marker each (scratches with their axis), by class
};
constexpr int kOverlayLayerCount = 5;

/// Shows one part with a calm grey-blue metallic look on a grey gradient, an axes orientation marker
/// (bottom left) and a scale bar (bottom right). Everything inside is in millimetres.
/// While the user drags or zooms, the view is drawn at half the resolution (a quarter of the pixels, scaled
/// up to the widget by Qt's blit), large point layers (the region and coverage clouds, the depth cloud) are
/// drawn as a fixed random subset of 40,000 points built on the worker (level of detail), a large plan's
/// patches as a subset of about 1,000 outlines without arrows, every line 1 px wide, the tour numbers
/// hidden, the part lit by one headlight instead of the light kit, and anti-aliasing is off, so a frame
/// stays cheap under a software OpenGL; the full detail at full resolution is drawn again 150 ms after the
/// interaction ends, and before a pick or a screenshot. The cell (table, robot base,
/// depth camera) is always drawn unlit with its shading baked in on the worker.
/// GUI thread only, except the static prepare functions, which any thread may call.
class PartView : public QWidget {
  Q_OBJECT

 public:
  /// Render-ready geometry (VTK poly data with split normals, in mm). Opaque; immutable once built.
  class Prepared;

  /// Converts `mesh` (metres) into render-ready geometry. Pure and thread-safe: call it on a worker thread so
  /// the GUI thread never computes. An empty mesh gives an empty (but valid) result.
  static std::shared_ptr<const Prepared> prepare(const core::Mesh& mesh);

  /// Render-ready plan layers and the robot / cell model (mm, part frame). Opaque; immutable once built.
  class PreparedPlan;
  /// Builds every plan layer and the cell model (`cell` places robot, table and depth camera relative to the
  /// part); `unreachablePatches` (indices into plan.patches; null: reachability not checked) make the
  /// kUnreachable layer and the legend's count. Pure and thread-safe: call it on the planning worker.
  static std::shared_ptr<const PreparedPlan> preparePlan(
      const core::ScanPlan& plan, const core::CellDescription& cell,
      const std::vector<int>* unreachablePatches = nullptr);
  /// Passes of the shown plan drawn in the kUnreachable layer (-1: none shown, or not checked).
  int unreachablePatchCount() const;
  /// The colour of region `index` (distinct neighbours; red is kept for "not covered").
  static QColor regionColour(int index);

  /// Render-ready overlay geometry (points or one polygon, mm, part frame). Opaque; immutable once built.
  class PreparedOverlay;
  /// A marker's extent on the part, drawn as a line through the marker in its colour: a scratch's long
  /// axis (its two ends in the part frame, m). has = false: the marker is a point only.
  struct OverlayAxis {
    bool has = false;
    Eigen::Vector3d aM = Eigen::Vector3d::Zero();
    Eigen::Vector3d bM = Eigen::Vector3d::Zero();
  };
  /// Builds an overlay from points in the part frame (metres) with one colour each (`colours` empty: all
  /// grey; otherwise the same size as `pointsM`). polygon = true joins the points into one filled polygon
  /// (the table plane). `axes` (empty, or the same size as `pointsM`; otherwise ignored) adds a line per
  /// marker that has one; an axis with a non-finite end, or both ends equal, is left out. Non-finite points
  /// are left out (with their axes), but indices (defectPicked, setHighlightedDefect, setOverlayColours) stay
  /// those of `pointsM`. Pure and thread-safe: call it on a worker.
  static std::shared_ptr<const PreparedOverlay> prepareOverlay(const std::vector<Eigen::Vector3d>& pointsM,
                                                               const std::vector<QRgb>& colours,
                                                               bool polygon = false,
                                                               const std::vector<OverlayAxis>& axes = {});
  /// The marker colour of a defect class (core::DefectClass as int: scratch, pit, dust, other).
  static QColor defectClassColour(int defectClass);
  /// The same by the stored class name (core::defectClassName(): "scratch", "pit", "dust"; anything else:
  /// other).
  static QColor defectClassColour(const std::string& className);

  /// The OpenGL format VTK needs. Call QSurfaceFormat::setDefaultFormat(PartView::defaultSurfaceFormat())
  /// before constructing the QApplication (the app's main() and the UI test do).
  static QSurfaceFormat defaultSurfaceFormat();

  explicit PartView(QWidget* parent = nullptr);
  ~PartView() override;

  /// Replaces the shown part and resets the camera to an isometric view of it. `label` is only remembered.
  void showPart(std::shared_ptr<const Prepared> part, const QString& label);
  /// Removes the part and shows the placeholder text again.
  void clearPart();
  bool hasPart() const;
  QString partLabel() const;

  /// Shows a plan's layers over the current part (null removes them). Keeps the camera. Cheap: it only hands
  /// the worker-built geometry to the mappers; the first frame (which uploads it to the GPU) is drawn at the
  /// next event-loop turn, after the caller's slot returned.
  void showPlan(std::shared_ptr<const PreparedPlan> plan);
  bool hasPlan() const;
  void setLayerVisible(PlanLayer layer, bool visible);
  bool layerVisible(PlanLayer layer) const;
  /// Shows (or, with null, removes) an overlay layer. Keeps the camera.
  void setOverlay(OverlayLayer layer, std::shared_ptr<const PreparedOverlay> overlay);
  /// Number of points (markers) of an overlay layer; 0 when none is shown.
  int overlayPointCount(OverlayLayer layer) const;
  /// Number of axis lines (OverlayAxis) drawn in an overlay layer; 0 when none is shown.
  int overlayAxisCount(OverlayLayer layer) const;
  void setOverlayVisible(OverlayLayer layer, bool visible);
  bool overlayVisible(OverlayLayer layer) const;
  /// Recolours the shown overlay of `layer` without rebuilding its geometry (e.g. defect markers by review
  /// decision): `colours` in the order of the points given to prepareOverlay, one per point. Cheap (one
  /// colour array, the points and cells are shared). False, and nothing changes, when no overlay is shown
  /// or the sizes differ.
  bool setOverlayColours(OverlayLayer layer, const std::vector<QRgb>& colours);

  /// Emphasises marker `index` of the kDefects overlay (index into the points given to prepareOverlay): the
  /// marker (and its axis line) grows and turns highlight yellow, and a ring drawn on top circles it, so it
  /// shows without colour alone and even behind the part. Kept across setOverlay / setOverlayColours; shows
  /// nothing while the overlay is hidden or lacks the index. A negative index clears it.
  void setHighlightedDefect(int index);
  void clearHighlightedDefect();
  /// The highlighted defect's index, -1 when none.
  int highlightedDefect() const;
  /// Turns the camera's focal point to `pointPartM` (part frame, m), keeping the view direction and distance
  /// (no zoom jump), e.g. to bring the highlighted defect into the middle of the view. Non-finite: ignored.
  void focusPoint(const Eigen::Vector3d& pointPartM);
  /// Hides the plan layers without changing their View > Layers state (the Localise and Scan stages).
  void setPlanLayersSuppressed(bool suppressed);

  /// Poses the robot model at joints q (rad); nothing while no plan (and so no cell) is shown.
  void setRobotJoints(const core::JointVector& q);
  /// Highlights the camera pose T_part_camera (m) of the path preview; nullptr hides the marker.
  void setPreviewCamera(const Eigen::Isometry3d* T_part_camera);

  /// What benchmarkOrbit measured besides the wall-clock frame times.
  struct OrbitStats {
    QSize renderedSize;         ///< the framebuffer size the frames were drawn at (device pixels)
    std::vector<double> cpuMs;  ///< CPU time of the whole process per frame (all threads, ms)
  };
  /// Orbits the camera once around the part in `frames` steps, rendering each, and returns each frame's
  /// render time in ms (GPU finished). interactive = true renders the frames as during a mouse drag (level
  /// of detail at the reduced interaction resolution, then one still frame at the end, not counted), false
  /// at full detail and resolution. `stats`, if given, receives the framebuffer size and the CPU time per
  /// frame (under a software OpenGL the render is CPU work, and the CPU time is less disturbed by other
  /// processes on a busy machine than the wall-clock time). For the benchmark.
  std::vector<double> benchmarkOrbit(int frames, bool interactive = false, OrbitStats* stats = nullptr);
  /// True while the level of detail of an interaction is shown.
  bool isInteracting() const;
  /// The size the view is drawn at now (device pixels): the widget's while still, kInteractionPixelScale
  /// (one half) of it in each direction while the user drags or zooms.
  QSize renderSize() const;

  /// Frames the whole part (isometric, from the front-right-top).
  void resetCamera();

  /// Text shown while no part is loaded.
  void setPlaceholderText(const QString& text);

  /// Renders now and returns the view as the user sees it (device pixels).
  QImage grabFramebuffer();

  /// The QVTKOpenGLNativeWidget inside (for tests and focus handling).
  QWidget* renderWidget() const;

 signals:
  /// A click (no drag) on a patch outline / frustum / tour, or on a point of the region cloud.
  void patchPicked(int patch);
  void regionPicked(int region);
  /// A click on a marker of the kDefects overlay, or on its axis line (while it is shown); `index` into the
  /// points given to prepareOverlay. Takes precedence over the plan layers under the same pixel.
  void defectPicked(int index);
  /// A click on empty space.
  void pickCleared();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace ui
}  // namespace specscan
