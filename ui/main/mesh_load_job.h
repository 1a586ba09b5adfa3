// Loads a part off the GUI thread and hands the result back on the GUI thread.
#pragma once

#include <QObject>
#include <QString>
#include <memory>

#include "core/common/result.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/mesh_stats.h"
#include "ui/views/part_view.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Everything the window shows about a loaded part, all computed on the worker thread.
struct LoadedPart {
  QString source;                                  ///< as given to start()
  core::LoadedMesh loaded;                         ///< mesh (metres) and import report
  core::MeshStats stats;                           ///< topology and bounds of loaded.mesh
  std::shared_ptr<const PartView::Prepared> view;  ///< render-ready geometry for PartView
};

/// One load at a time: start() cancels a running load (its result, if it still arrives, is dropped).
/// loadMesh, computeMeshStats and PartView::prepare run on QThreadPool::globalInstance(); every signal is
/// emitted on the thread that owns this object (the GUI thread), through queued delivery.
/// Destroying the job cancels a running load without waiting for it.
class MeshLoadJob : public QObject {
  Q_OBJECT

 public:
  explicit MeshLoadJob(QObject* parent = nullptr);
  ~MeshLoadJob() override;

  /// Starts loading `source` (path or demo:name). Emits started() at once.
  void start(const QString& source, const core::MeshLoadOptions& options = {});
  /// Requests cancellation of the running load (no-op when idle); cancelled() follows once the worker stops.
  void cancel();
  bool isRunning() const { return running_; }
  QString currentSource() const { return source_; }

 signals:
  void started(const QString& source);
  /// fraction in [0, 1]; stage is the core's untranslated stage name.
  void progressChanged(double fraction, const QString& stage);
  void finished(std::shared_ptr<const specscan::ui::LoadedPart> part);
  void failed(const QString& source, const specscan::core::Error& error);
  void cancelled(const QString& source);

 private:
  struct Channel;
  void deliverProgress(quint64 id, double fraction, const QString& stage);
  void deliverFinished(quint64 id, std::shared_ptr<const LoadedPart> part);
  void deliverFailed(quint64 id, const core::Error& error);

  std::shared_ptr<Channel> channel_;
  std::shared_ptr<core::CancelToken> token_;
  quint64 currentId_ = 0;
  bool running_ = false;
  QString source_;
};

}  // namespace ui
}  // namespace specscan
