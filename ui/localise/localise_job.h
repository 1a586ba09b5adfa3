// Captures a depth frame and localises the part off the GUI thread (paper section IV.A), and prepares the
// view's overlays (depth cloud, table plane, hole boundary before / after ICP) on the same worker.
#pragma once

#include <Eigen/Geometry>
#include <QObject>
#include <QString>
#include <cstdint>
#include <memory>

#include "core/cell/cell_description.h"
#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/registration/depth_io.h"
#include "core/registration/part_localiser.h"
#include "devices/depth_camera.h"
#include "ui/common/post_channel.h"
#include "ui/views/part_view.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// The localiser's parameters for a cell: expected table plane from the cell's table point and normal
/// (depth frame), T_base_depth, the given RANSAC seed. Pure.
core::LocaliseParams localiseParamsForCell(const core::CellDescription& cell, uint64_t seed);

/// What one capture or localisation produced (built on the worker; immutable afterwards).
struct LocaliseOutcome {
  std::shared_ptr<const core::DepthCloud> cloud;  ///< depth frame, depth camera frame (m)
  size_t validPoints = 0;                         ///< pixels with a return
  double captureS = 0.0;                          ///< wall seconds of the capture (0 when reused)
  bool localised = false;                         ///< false: capture only, `localisation` unset
  core::Localisation localisation;
  Eigen::Isometry3d T_depth_partNominal = Eigen::Isometry3d::Identity();
  /// View overlays in the part frame (null when not computed): the cloud and plane placed with the found
  /// pose when the verdict is ok or ambiguous, with the nominal pose otherwise.
  std::shared_ptr<const PartView::PreparedOverlay> cloudOverlay, planeOverlay, beforeOverlay, afterOverlay;
};

/// One capture / localisation at a time: start() cancels a running one (its result is dropped). Signals are
/// emitted on the GUI thread. Destroying the job cancels without waiting.
class LocaliseJob : public QObject {
  Q_OBJECT

 public:
  explicit LocaliseJob(QObject* parent = nullptr);
  ~LocaliseJob() override;

  /// Captures a frame from `camera` (unless `cloud` is given) and, with `localise`, localises `mesh` at
  /// the cell's nominal pose. `camera` is connected first when it is not. Emits started() at once.
  void start(std::shared_ptr<devices::DepthCamera> camera, std::shared_ptr<const core::DepthCloud> cloud,
             std::shared_ptr<const core::Mesh> mesh, const core::CellDescription& cell, bool localise,
             uint64_t seed);
  /// Requests cancellation (no-op when idle); cancelled() follows within ~100 ms.
  void cancel();
  bool isRunning() const { return running_; }

 signals:
  void started();
  void progressChanged(double fraction, const QString& stage);
  void finished(std::shared_ptr<const specscan::ui::LocaliseOutcome> outcome);
  void failed(const specscan::core::Error& error);
  void cancelled();

 private:
  std::shared_ptr<PostChannel<LocaliseJob>> channel_;
  std::shared_ptr<core::CancelToken> token_;
  quint64 currentId_ = 0;
  bool running_ = false;
};

}  // namespace ui
}  // namespace specscan
