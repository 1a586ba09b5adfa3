// Plans a part off the GUI thread (planScan, the view's layers, the path preview's inverse kinematics) and
// hands the result back on the GUI thread.
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "core/cell/cell_description.h"
#include "core/common/result.h"
#include "core/kinematics/reachability.h"
#include "core/mesh/mesh.h"
#include "core/planning/scan_plan.h"
#include "ui/views/part_view.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// One camera pose of the path preview: the first or the last line of a pass, with the arm's joints.
struct PreviewPose {
  int tourStep = 0;  ///< position in the tour (0-based)
  int patch = 0;     ///< patch index
  bool passEnd = false;
  Eigen::Isometry3d T_part_camera = Eigen::Isometry3d::Identity();  ///< m
  core::JointVector q = core::JointVector::Zero();                  ///< rad (the previous pose's where none)
  bool reachable = false;
  QString problem;  ///< why not reachable (core message), empty when reachable
};

/// Everything the Plan stage shows about a finished plan, computed on the worker.
struct PlannedPart {
  QString source;
  core::ScanPlan plan;
  std::shared_ptr<const PartView::PreparedPlan> view;
  /// Every pass checked on the cell's arm with the part at its nominal pose (core::checkReachability); the
  /// unreachable ones are the view's kUnreachable layer. Null when the check failed (logged).
  std::shared_ptr<const core::ReachabilityReport> reachability;
  double wallS = 0.0;  ///< planning, the reachability check and preparing the view, wall-clock seconds
};

/// The path preview's poses of a plan; computed after the plan is shown (inverse kinematics of every pose).
struct PreviewPoses {
  std::vector<PreviewPose> poses;  ///< 2 per tour step
  int unreachable = 0;             ///< poses without an IK solution within the joint limits
};

/// The preview poses of a plan in the cell: camera pose -> T_base_camera -> nearest IK solution (from the
/// previous pose, starting at `qStart`). Pure; thread-safe.
std::vector<PreviewPose> computePreviewPoses(const core::ScanPlan& plan, const core::CellDescription& cell,
                                             const core::JointVector& qStart);

/// One plan at a time: start() cancels a running one (its result, if it still arrives, is dropped). Every
/// signal is emitted on the GUI thread through queued delivery. Destroying the job cancels without waiting.
class PlanJob : public QObject {
  Q_OBJECT

 public:
  explicit PlanJob(QObject* parent = nullptr);
  ~PlanJob() override;

  /// Plans `mesh` (shared: the worker keeps it alive) with `params` in `cell`. Emits started() at once.
  void start(const QString& source, std::shared_ptr<const core::Mesh> mesh, const core::PlanParams& params,
             const core::CellDescription& cell);
  /// Requests cancellation (no-op when idle); cancelled() follows within ~100 ms.
  void cancel();
  bool isRunning() const { return running_; }

 signals:
  void started();
  void progressChanged(double fraction, const QString& stage);
  void finished(std::shared_ptr<const specscan::ui::PlannedPart> result);
  /// After finished(): the preview poses of the same plan (dropped when a newer plan started).
  void previewReady(std::shared_ptr<const specscan::ui::PreviewPoses> poses);
  void failed(const specscan::core::Error& error);
  void cancelled();

 private:
  struct Channel;
  std::shared_ptr<Channel> channel_;
  std::shared_ptr<core::CancelToken> token_;
  quint64 currentId_ = 0;
  bool running_ = false;

  void deliverProgress(quint64 id, double fraction, const QString& stage);
  void deliverFinished(quint64 id, std::shared_ptr<const PlannedPart> result);
  void deliverFailed(quint64 id, const core::Error& error);
  void deliverPreview(quint64 id, std::shared_ptr<const PreviewPoses> poses);
};

}  // namespace ui
}  // namespace specscan
