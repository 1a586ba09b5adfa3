#include "ui/main/mesh_load_job.h"

#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>
#include <mutex>

#include "core/common/log.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

// The worker may outlive the job object. It posts only through this channel, which the job detaches from in
// its destructor; the lock makes "check receiver, post event" atomic against that detach, and Qt drops events
// still queued for a destroyed receiver.
struct MeshLoadJob::Channel {
  std::mutex mutex;
  MeshLoadJob* receiver = nullptr;

  template <typename Fn>
  void post(Fn fn) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!receiver) return;
    MeshLoadJob* target = receiver;
    QMetaObject::invokeMethod(
        target, [target, fn = std::move(fn)]() mutable { fn(target); }, Qt::QueuedConnection);
  }
};

MeshLoadJob::MeshLoadJob(QObject* parent) : QObject(parent), channel_(std::make_shared<Channel>()) {
  channel_->receiver = this;
}

MeshLoadJob::~MeshLoadJob() {
  if (token_) token_->cancel();
  std::lock_guard<std::mutex> lock(channel_->mutex);
  channel_->receiver = nullptr;
}

void MeshLoadJob::start(const QString& source, const core::MeshLoadOptions& options) {
  if (running_ && token_) {
    token_->cancel();
    core::logInfo("cancelling the load of " + source_.toStdString() + " for " + source.toStdString());
  }
  const quint64 id = ++currentId_;
  token_ = std::make_shared<core::CancelToken>();
  running_ = true;
  source_ = source;
  emit started(source);

  std::shared_ptr<Channel> channel = channel_;
  std::shared_ptr<core::CancelToken> token = token_;
  const std::string sourceUtf8 = source.toStdString();
  QtConcurrent::run([channel, token, id, source, sourceUtf8, options]() {
    core::JobContext job(
        [channel, id](double fraction, const std::string& stage) {
          const QString stageText = QString::fromStdString(stage);
          channel->post(
              [id, fraction, stageText](MeshLoadJob* j) { j->deliverProgress(id, fraction, stageText); });
        },
        token);
    try {
      core::Result<core::LoadedMesh> result = core::loadMesh(sourceUtf8, options, &job);
      if (!result) {
        core::Error error = result.error();
        channel->post([id, error](MeshLoadJob* j) { j->deliverFailed(id, error); });
        return;
      }
      auto part = std::make_shared<LoadedPart>();
      part->source = source;
      part->loaded = std::move(result).value();
      job.progress(0.92, "computing statistics");
      part->stats = core::computeMeshStats(part->loaded.mesh);
      if (job.cancelled()) {
        core::Error error = core::JobContext::cancelledError("computing statistics");
        channel->post([id, error](MeshLoadJob* j) { j->deliverFailed(id, error); });
        return;
      }
      job.progress(0.96, "preparing view");
      part->view = PartView::prepare(part->loaded.mesh);
      job.progress(1.0, "done");
      std::shared_ptr<const LoadedPart> done = std::move(part);
      channel->post([id, done](MeshLoadJob* j) { j->deliverFinished(id, done); });
    } catch (const std::exception& e) {
      // Out of memory or a third-party library throwing past the core's edge: report, never crash.
      core::Error error(core::ErrorCode::kInternal, e.what());
      error.withContext("loading " + sourceUtf8);
      channel->post([id, error](MeshLoadJob* j) { j->deliverFailed(id, error); });
    }
  });
}

void MeshLoadJob::cancel() {
  if (running_ && token_) token_->cancel();
}

void MeshLoadJob::deliverProgress(quint64 id, double fraction, const QString& stage) {
  if (id != currentId_ || !running_) return;
  emit progressChanged(fraction, stage);
}

void MeshLoadJob::deliverFinished(quint64 id, std::shared_ptr<const LoadedPart> part) {
  if (id != currentId_) return;  // superseded by a newer start()
  running_ = false;
  // Cancel pressed after the worker's last check: the user asked not to see it.
  if (token_ && token_->isCancelled()) {
    emit cancelled(source_);
    return;
  }
  emit finished(std::move(part));
}

void MeshLoadJob::deliverFailed(quint64 id, const core::Error& error) {
  if (id != currentId_) return;
  running_ = false;
  if (error.code == core::ErrorCode::kCancelled) {
    emit cancelled(source_);
  } else {
    emit failed(source_, error);
  }
}

}  // namespace ui
}  // namespace specscan
