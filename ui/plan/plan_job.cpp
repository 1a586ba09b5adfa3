#include "ui/plan/plan_job.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <exception>
#include <mutex>

#include "core/common/log.h"
#include "core/planning/tour_planner.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

// Same pattern as MeshLoadJob: the worker posts only through this channel, detached in the destructor.
struct PlanJob::Channel {
  std::mutex mutex;
  PlanJob* receiver = nullptr;

  template <typename Fn>
  void post(Fn fn) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!receiver) return;
    PlanJob* target = receiver;
    QMetaObject::invokeMethod(
        target, [target, fn = std::move(fn)]() mutable { fn(target); }, Qt::QueuedConnection);
  }
};

std::vector<PreviewPose> computePreviewPoses(const core::ScanPlan& plan, const core::CellDescription& cell,
                                             const core::JointVector& qStart) {
  std::vector<PreviewPose> poses;
  const core::UrKinematics kin(cell.robotModel, cell.T_flange_camera);
  core::JointVector q = qStart;
  const size_t steps = plan.tour.order.size();
  poses.reserve(2 * steps);
  for (size_t k = 0; k < steps; ++k) {
    for (int end = 0; end < 2; ++end) {
      PreviewPose pose;
      pose.tourStep = static_cast<int>(k);
      pose.patch = plan.tour.order[k];
      pose.passEnd = end == 1;
      pose.T_part_camera = end == 0 ? core::tourStartPose(plan.patches, plan.tour, k)
                                    : core::tourEndPose(plan.patches, plan.tour, k);
      const Eigen::Isometry3d T_base_camera = cell.T_base_part * pose.T_part_camera;
      const core::Result<core::IkSolution> ik = kin.nearestInverseTool(T_base_camera, q);
      if (ik) {
        pose.q = ik.value().q;
        pose.reachable = true;
        q = pose.q;
      } else {
        pose.q = q;
        pose.problem = QString::fromStdString(ik.error().message);
      }
      poses.push_back(std::move(pose));
    }
  }
  return poses;
}

PlanJob::PlanJob(QObject* parent) : QObject(parent), channel_(std::make_shared<Channel>()) {
  channel_->receiver = this;
}

PlanJob::~PlanJob() {
  if (token_) token_->cancel();
  std::lock_guard<std::mutex> lock(channel_->mutex);
  channel_->receiver = nullptr;
}

void PlanJob::start(const QString& source, std::shared_ptr<const core::Mesh> mesh,
                    const core::PlanParams& params, const core::CellDescription& cell) {
  if (running_ && token_) token_->cancel();
  const quint64 id = ++currentId_;
  token_ = std::make_shared<core::CancelToken>();
  running_ = true;
  emit started();

  std::shared_ptr<Channel> channel = channel_;
  std::shared_ptr<core::CancelToken> token = token_;
  QtConcurrent::run([channel, token, id, source, mesh, params, cell]() {
    QElapsedTimer timer;
    timer.start();
    // At most one progress update waits in the GUI thread's queue: under a software OpenGL every repaint of
    // the window composes the 3D view again, so a queue of updates would delay the result by seconds.
    auto inFlight = std::make_shared<std::atomic<bool>>(false);
    core::JobContext job(
        [channel, id, inFlight](double fraction, const std::string& stage) {
          if (inFlight->exchange(true)) return;  // the GUI has not shown the previous one yet: skip this one
          const QString stageText = QString::fromStdString(stage);
          // The planner's stages take 0..0.95; preparing the view and the preview the rest.
          channel->post([id, fraction, stageText, inFlight](PlanJob* j) {
            inFlight->store(false);
            j->deliverProgress(id, 0.95 * fraction, stageText);
          });
        },
        token);
    try {
      core::Result<core::ScanPlan> plan = core::planScan(*mesh, params, job);
      if (!plan) {
        core::Error error = plan.error();
        channel->post([id, error](PlanJob* j) { j->deliverFailed(id, error); });
        return;
      }
      auto result = std::make_shared<PlannedPart>();
      result->source = source;
      result->plan = std::move(plan).value();
      channel->post([id](PlanJob* j) { j->deliverProgress(id, 0.95, QStringLiteral("reachability")); });
      // Which passes the arm can follow with the part where the cell puts it (about 0.1 s for 3,000 passes).
      std::vector<int> unreachable;
      auto reach = core::checkReachability(result->plan, cell, core::ReachabilityParams{}, job);
      if (reach) {
        for (const core::PatchReachability& p : reach->patches)
          if (!p.reachable) unreachable.push_back(p.patch);
        result->reachability = std::make_shared<const core::ReachabilityReport>(std::move(reach).value());
      } else if (reach.error().code != core::ErrorCode::kCancelled) {
        core::logWarning("plan: the reachability check failed: " + reach.error().toString());
      }
      channel->post([id](PlanJob* j) { j->deliverProgress(id, 0.96, QStringLiteral("preparing view")); });
      QElapsedTimer prepare;
      prepare.start();
      result->view = PartView::preparePlan(result->plan, cell, result->reachability ? &unreachable : nullptr);
      core::logDebug("plan worker: planning " + std::to_string(timer.elapsed() - prepare.elapsed()) +
                     " ms, preparing the view " + std::to_string(prepare.elapsed()) + " ms");
      if (job.cancelled()) {
        core::Error error = core::JobContext::cancelledError("preparing the view");
        channel->post([id, error](PlanJob* j) { j->deliverFailed(id, error); });
        return;
      }
      result->wallS = static_cast<double>(timer.nsecsElapsed()) / 1e9;
      std::shared_ptr<const PlannedPart> done = std::move(result);
      QElapsedTimer posted;
      posted.start();
      channel->post([id, done, posted](PlanJob* j) {
        const qint64 waitedMs = posted.elapsed();
        QElapsedTimer inSlots;
        inSlots.start();
        j->deliverFinished(id, done);
        core::logDebug("plan hand-over: " + std::to_string(waitedMs) + " ms in the GUI queue, " +
                       std::to_string(inSlots.elapsed()) + " ms in the finished() slots");
      });
      // The plan is on screen now; the preview's inverse kinematics follow.
      const core::JointVector qReady = (core::JointVector() << 1.94, -1.4, 1.6, -1.77, -1.57, 0).finished();
      auto preview = std::make_shared<PreviewPoses>();
      preview->poses = computePreviewPoses(done->plan, cell, qReady);
      for (const PreviewPose& p : preview->poses) preview->unreachable += p.reachable ? 0 : 1;
      std::shared_ptr<const PreviewPoses> ready = std::move(preview);
      channel->post([id, ready](PlanJob* j) { j->deliverPreview(id, ready); });
    } catch (const std::exception& e) {
      core::Error error(core::ErrorCode::kInternal, e.what());
      error.withContext("planning " + source.toStdString());
      channel->post([id, error](PlanJob* j) { j->deliverFailed(id, error); });
    }
  });
}

void PlanJob::cancel() {
  if (running_ && token_) token_->cancel();
}

void PlanJob::deliverProgress(quint64 id, double fraction, const QString& stage) {
  if (id != currentId_ || !running_) return;
  emit progressChanged(fraction, stage);
}

void PlanJob::deliverFinished(quint64 id, std::shared_ptr<const PlannedPart> result) {
  if (id != currentId_) return;
  running_ = false;
  if (token_ && token_->isCancelled()) {
    emit cancelled();
    return;
  }
  emit finished(std::move(result));
}

void PlanJob::deliverPreview(quint64 id, std::shared_ptr<const PreviewPoses> poses) {
  if (id != currentId_ || running_) return;  // a newer plan started meanwhile
  emit previewReady(std::move(poses));
}

void PlanJob::deliverFailed(quint64 id, const core::Error& error) {
  if (id != currentId_) return;
  running_ = false;
  if (error.code == core::ErrorCode::kCancelled) {
    emit cancelled();
  } else {
    emit failed(error);
  }
}

}  // namespace ui
}  // namespace specscan
