// Runs one inspection (devices::ScanRun) for the Scan stage: builds the run's devices on a worker, shows
// the preflight, starts the run on its own thread and hands progress, events, the live line-scan image and
// the defects found so far to the GUI thread.
#pragma once

#include <Eigen/Geometry>
#include <QImage>
#include <QObject>
#include <QString>
#include <QTimer>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/cell/cell_description.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/planning/scan_plan.h"
#include "core/records/recipe.h"
#include "devices/run/scan_run.h"
#include "ui/cell/cell_status.h"
#include "ui/common/post_channel.h"
#include "ui/views/part_view.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Everything one run needs. `makeCell` runs on the worker (building a camera simulator takes a moment).
struct ScanRequest {
  std::function<core::Result<ScanCell>()> makeCell;
  core::Recipe recipe;
  std::shared_ptr<const core::Mesh> part;      ///< part frame, m
  std::shared_ptr<const core::ScanPlan> plan;  ///< part frame
  core::CellDescription cell;                  ///< nominal poses
  devices::PartPose pose;    ///< the localisation the operator accepted (T_base_part in m, quality)
  QString storePath;         ///< records database
  int maxPatches = 0;        ///< 0 = every pass of the tour
  std::string serial;        ///< serial number the record is filed under
  std::string lot;           ///< lot number (may be empty)
  std::string operatorName;  ///< who started the scan (stored with the run)
  bool simulated = false;
};

/// The newest frame as the live view shows it (built on a worker).
struct LiveFrame {
  QImage image;                         ///< Grayscale8, width x lines (Mono12 scaled to 8 bit)
  std::array<quint32, 64> histogram{};  ///< of the 8-bit values, 4 values per bin
  int width = 0;
  int lines = 0;
  int bitDepth = 8;
  double exposureS = 0.0;
  double lineRateHz = 0.0;
  quint64 frames = 0;   ///< frames the camera delivered in this pass
  quint64 dropped = 0;  ///< frames lost because the queue was full, this pass
  quint64 popped = 0;   ///< frames the run took in total
  int missingLines = 0;
  int displayLow = 0, displayHigh = 255;  ///< 8-bit values stretched to black and white in `image`
};

/// One run at a time. GUI thread only; every signal is emitted on the GUI thread. Destroying the controller
/// aborts a running scan and waits for its thread to end (the run closes its record as aborted).
class ScanController : public QObject {
  Q_OBJECT

 public:
  explicit ScanController(QObject* parent = nullptr);
  ~ScanController() override;

  /// Starts a run (no-op while one runs). The preflight follows in preflightReady(); a failed preflight ends
  /// in failed() without moving anything.
  void start(ScanRequest request);
  bool isRunning() const { return running_; }
  /// The newest stage reported (kIdle before the first run).
  devices::RunStage stage() const { return stage_; }
  const devices::RunProgress& progress() const { return progress_; }
  /// Defects shown so far (markers in the view).
  int defectCount() const { return defectCount_; }

  /// Forwarded to the run on a worker (they never block the GUI thread). resume() reports a refusal in
  /// resumeFailed() (e.g. the robot is still in a protective stop).
  void pause();
  void resume();
  void stop();
  void abort();

 signals:
  void preflightReady(const std::vector<specscan::devices::PreflightItem>& items);
  void progressChanged(const specscan::devices::RunProgress& progress);
  void eventReported(const specscan::devices::RunEvent& event);
  void liveFrameReady(std::shared_ptr<const specscan::ui::LiveFrame> frame);
  void defectsUpdated(std::shared_ptr<const specscan::ui::PartView::PreparedOverlay> markers, int count);
  void finished(const specscan::devices::RunOutcome& outcome);
  /// The run could not start (devices, database, preflight); message names why.
  void failed(const QString& message);
  void resumeFailed(const QString& message);

 private:
  struct Shared;
  void pollLiveFrame();
  void refreshDefects();
  void command(std::function<void(devices::ScanRun&)> fn);

  std::shared_ptr<PostChannel<ScanController>> channel_;
  std::shared_ptr<Shared> shared_;
  std::thread thread_;
  QTimer liveTimer_;
  bool running_ = false;
  bool converting_ = false;
  bool refreshing_ = false;
  bool refreshAgain_ = false;
  quint64 shownSequence_ = 0;
  devices::RunStage stage_ = devices::RunStage::kIdle;
  devices::RunProgress progress_;
  int defectCount_ = 0;
};

}  // namespace ui
}  // namespace specscan
