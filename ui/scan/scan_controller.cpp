#include "ui/scan/scan_controller.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "core/common/log.h"
#include "core/inspection/defect_detector.h"
#include "core/records/record_store.h"
#include "core/version.h"
#include "ui/scan/tapped_line_camera.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

struct ScanController::Shared {
  std::mutex mutex;
  std::shared_ptr<devices::ScanRun> run;
  std::shared_ptr<TappedLineCamera> camera;
  std::shared_ptr<core::RecordStore> store;
  std::string serial;
  std::string resultId;
  std::atomic<bool> abortRequested{false};
};

namespace {

std::shared_ptr<const LiveFrame> convertFrame(const devices::LineFrame& f,
                                              const devices::LineCameraStats& stats, double exposureS,
                                              quint64 popped) {
  auto out = std::make_shared<LiveFrame>();
  out->width = f.width;
  out->lines = f.lines;
  out->bitDepth = f.pixelFormat == devices::LinePixelFormat::kMono12 ? 12 : 8;
  out->exposureS = exposureS;
  out->lineRateHz = f.lineRateHz;
  out->frames = stats.frames;
  out->dropped = stats.droppedFrames;
  out->popped = popped;
  out->missingLines = f.missingLines;
  if (f.width <= 0 || f.lines <= 0 || f.data.size() < static_cast<size_t>(f.width) * f.lines) return out;
  const int shift = out->bitDepth == 12 ? 4 : 0;
  // Histogram of the 8-bit values, then a display stretch from the 0.5th to the 99.9th percentile: a
  // dark-field image is almost black, and the operator must still see the part's texture and the defects.
  std::array<quint32, 256> counts{};
  const size_t n = static_cast<size_t>(f.width) * static_cast<size_t>(f.lines);
  for (size_t i = 0; i < n; ++i) ++counts[static_cast<size_t>(std::min(255, f.data[i] >> shift))];
  for (size_t v = 0; v < 256; ++v) out->histogram[v >> 2] += counts[v];
  size_t acc = 0;
  int lo = 0, hi = 255;
  for (int v = 0; v < 256; ++v) {
    acc += counts[static_cast<size_t>(v)];
    if (acc <= n / 200) lo = v;
    if (acc < n - n / 1000) hi = v + 1;
  }
  hi = std::min(255, std::max(hi, lo + 8));
  out->displayLow = lo;
  out->displayHigh = hi;
  std::array<uchar, 256> lut{};
  for (int v = 0; v < 256; ++v)
    lut[static_cast<size_t>(v)] =
        static_cast<uchar>(std::clamp((v - lo) * 255 / std::max(1, hi - lo), 0, 255));
  QImage image(f.width, f.lines, QImage::Format_Grayscale8);
  for (int y = 0; y < f.lines; ++y) {
    uchar* row = image.scanLine(y);
    const uint16_t* src = f.data.data() + static_cast<size_t>(y) * f.width;
    for (int x = 0; x < f.width; ++x) row[x] = lut[static_cast<size_t>(std::min(255, src[x] >> shift))];
  }
  out->image = std::move(image);
  return out;
}

}  // namespace

ScanController::ScanController(QObject* parent)
    : QObject(parent), channel_(std::make_shared<PostChannel<ScanController>>(this)) {
  liveTimer_.setInterval(150);
  connect(&liveTimer_, &QTimer::timeout, this, &ScanController::pollLiveFrame);
}

ScanController::~ScanController() {
  channel_->detach();
  if (shared_) {
    shared_->abortRequested = true;
    std::shared_ptr<devices::ScanRun> run;
    {
      std::lock_guard<std::mutex> lock(shared_->mutex);
      run = shared_->run;
    }
    if (run) run->abort();
  }
  if (thread_.joinable()) thread_.join();
}

void ScanController::start(ScanRequest request) {
  if (running_) return;
  if (thread_.joinable()) thread_.join();  // the previous run's thread has already posted its end
  running_ = true;
  defectCount_ = 0;
  shownSequence_ = 0;
  stage_ = devices::RunStage::kPreflight;
  progress_ = devices::RunProgress{};
  progress_.stage = stage_;
  shared_ = std::make_shared<Shared>();
  shared_->serial = request.serial;
  auto shared = shared_;
  auto channel = channel_;
  thread_ = std::thread([shared, channel, request = std::move(request)]() mutable {
#ifdef __linux__
    // The run's threads (created from this one: the run, the camera simulator's renderers) inherit a lower
    // CPU priority, so the GUI thread stays responsive on a machine the simulation keeps busy.
    (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 5);
#endif
    auto fail = [&channel](const core::Error& e) {
      const QString message = QString::fromStdString(e.toString());
      core::logError("scan: " + e.toString());
      channel->post([message](ScanController* c) {
        c->running_ = false;
        c->stage_ = devices::RunStage::kFailed;
        c->liveTimer_.stop();
        emit c->failed(message);
      });
    };
    try {
      if (!request.makeCell) {
        fail(core::Error(core::ErrorCode::kInvalidArgument, "no cell is configured for the scan"));
        return;
      }
      core::Result<ScanCell> cell = request.makeCell();
      if (!cell) {
        fail(core::Error(cell.error()).withContext("preparing the cell for the scan"));
        return;
      }
      const QFileInfo dbInfo(request.storePath);
      QDir().mkpath(dbInfo.absolutePath());
      auto store = core::RecordStore::open(request.storePath.toStdString());
      if (!store) {
        fail(core::Error(store.error()).withContext("opening the records database"));
        return;
      }
      std::shared_ptr<core::RecordStore> sharedStore(std::move(store).value());
      devices::ScanRunDevices devs = cell->devices;
      std::shared_ptr<TappedLineCamera> tap;
      if (devs.camera) {
        tap = std::make_shared<TappedLineCamera>(devs.camera);
        devs.camera = tap;
      }
      {
        std::lock_guard<std::mutex> lock(shared->mutex);
        shared->camera = tap;
        shared->store = sharedStore;
      }

      devices::ScanRunConfig config;
      config.recipe = request.recipe;
      config.part = request.part;
      config.plan = request.plan;
      config.planHash = devices::computePlanHash(request.recipe, request.cell);
      config.cell = request.cell;
      config.store = sharedStore;
      config.maxPatches = request.maxPatches;
      config.runInfo.part.serialNumber = request.serial;
      config.runInfo.part.lotNumber = request.lot;
      config.runInfo.operatorName = request.operatorName;
      config.runInfo.part.productId = request.recipe.partNumber;
      config.runInfo.recipe = {request.recipe.partNumber, request.recipe.version,
                               core::recipeContentHash(request.recipe), core::recipeToJson(request.recipe)};
      config.runInfo.softwareVersion = core::versionString();
      config.runInfo.simulated = request.simulated;
      QJsonObject serials;
      for (const char* key : {"robot", "line_camera", "strobe", "depth_camera"})
        serials[QLatin1String(key)] = request.simulated ? QStringLiteral("sim") : QStringLiteral("unknown");
      serials[QStringLiteral("max_patches")] = request.maxPatches;
      serials[QStringLiteral("cell")] =
          QJsonDocument::fromJson(QByteArray::fromStdString(core::toJson(request.cell))).object();
      config.runInfo.deviceSerialsJson = QJsonDocument(serials).toJson(QJsonDocument::Compact).toStdString();
      const devices::PartPose pose = request.pose;
      config.localiser = [pose](const devices::DepthFrame&) -> core::Result<devices::PartPose> {
        return pose;  // the pose the operator accepted in the Localise stage
      };
      config.onProgress = [channel](const devices::RunProgress& p) {
        channel->post([p](ScanController* c) {
          const bool more = p.patchesDone != c->progress_.patchesDone;
          c->progress_ = p;
          c->stage_ = p.stage;
          emit c->progressChanged(p);
          if (more) c->refreshDefects();
        });
      };
      config.onEvent = [channel](const devices::RunEvent& e) {
        channel->post([e](ScanController* c) { emit c->eventReported(e); });
      };
      if (cell->attach) cell->attach(config);

      auto run = std::make_shared<devices::ScanRun>(devs, config);
      const std::vector<devices::PreflightItem> items = run->preflight();
      channel->post([items](ScanController* c) { emit c->preflightReady(items); });
      std::string failedChecks;
      for (const devices::PreflightItem& item : items)
        if (!item.ok) failedChecks += (failedChecks.empty() ? "" : ", ") + item.check;
      if (!failedChecks.empty()) {
        fail(core::Error(core::ErrorCode::kDeviceError, "preflight failed: " + failedChecks));
        return;
      }
      if (shared->abortRequested) {
        fail(core::Error(core::ErrorCode::kCancelled, "the scan was aborted before it started"));
        return;
      }
      {
        std::lock_guard<std::mutex> lock(shared->mutex);
        shared->run = run;
      }
      if (auto r = run->start(); !r) {
        fail(core::Error(r.error()).withContext("starting the scan"));
        return;
      }
      const devices::RunOutcome outcome = run->wait();
      {
        std::lock_guard<std::mutex> lock(shared->mutex);
        shared->resultId = outcome.resultId;
        shared->run.reset();
      }
      run.reset();  // joins the run's thread here, never on the GUI thread
      channel->post([outcome](ScanController* c) {
        c->running_ = false;
        c->stage_ = outcome.stage;
        c->liveTimer_.stop();
        c->pollLiveFrame();
        c->refreshDefects();
        emit c->finished(outcome);
      });
      (void)cell->keepAlive;
    } catch (const std::exception& e) {
      fail(core::Error(core::ErrorCode::kInternal, std::string("scan failed: ") + e.what()));
    }
  });
  liveTimer_.start();
}

void ScanController::command(std::function<void(devices::ScanRun&)> fn) {
  if (!shared_) return;
  auto shared = shared_;
  (void)QtConcurrent::run([shared, fn] {
    std::shared_ptr<devices::ScanRun> run;
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      run = shared->run;
    }
    if (run) fn(*run);
  });
}

void ScanController::pause() {
  command([](devices::ScanRun& run) { run.pause(); });
}

void ScanController::stop() {
  command([](devices::ScanRun& run) { run.stop(); });
}

void ScanController::abort() {
  if (shared_) shared_->abortRequested = true;
  command([](devices::ScanRun& run) { run.abort(); });
}

void ScanController::resume() {
  auto channel = channel_;
  command([channel](devices::ScanRun& run) {
    core::Result<void> r = run.resume();
    if (!r) {
      const QString message = QString::fromStdString(r.error().message);
      channel->post([message](ScanController* c) { emit c->resumeFailed(message); });
    }
  });
}

void ScanController::pollLiveFrame() {
  if (!shared_ || converting_) return;
  std::shared_ptr<TappedLineCamera> camera;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    camera = shared_->camera;
  }
  if (!camera) return;
  uint64_t sequence = 0;
  std::shared_ptr<const devices::LineFrame> frame = camera->latestFrame(&sequence);
  if (!frame || sequence == shownSequence_) return;
  shownSequence_ = sequence;
  converting_ = true;
  auto channel = channel_;
  (void)QtConcurrent::run([channel, camera, frame, sequence] {
    const std::shared_ptr<const LiveFrame> live =
        convertFrame(*frame, camera->stats(), camera->config().exposureS, sequence);
    channel->post([live](ScanController* c) {
      c->converting_ = false;
      emit c->liveFrameReady(live);
    });
  });
}

void ScanController::refreshDefects() {
  if (!shared_) return;
  if (refreshing_) {
    refreshAgain_ = true;
    return;
  }
  refreshing_ = true;
  auto shared = shared_;
  auto channel = channel_;
  (void)QtConcurrent::run([shared, channel] {
    std::shared_ptr<core::RecordStore> store;
    std::string resultId, serial;
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      store = shared->store;
      resultId = shared->resultId;
      serial = shared->serial;
    }
    std::shared_ptr<const PartView::PreparedOverlay> markers;
    int count = 0;
    if (store) {
      if (resultId.empty()) {
        core::RunFilter filter;
        filter.serialNumber = serial;
        filter.limit = 1;
        auto runs = store->listRuns(filter);
        if (runs && !runs->empty()) {
          resultId = runs->front().resultId;
          std::lock_guard<std::mutex> lock(shared->mutex);
          shared->resultId = resultId;
        }
      }
      if (!resultId.empty()) {
        auto detail = store->loadRun(resultId);
        if (detail) {
          std::vector<Eigen::Vector3d> points;
          std::vector<QRgb> colours;
          std::vector<PartView::OverlayAxis> axes;
          for (const core::DefectRow& row : detail->defects) {
            if (!row.defect.hasPosition) continue;
            points.push_back(row.defect.position);
            colours.push_back(PartView::defectClassColour(row.defect.defectClass).rgb());
            axes.push_back({row.defect.hasAxis, row.defect.axisA, row.defect.axisB});
          }
          count = static_cast<int>(points.size());
          markers = PartView::prepareOverlay(points, colours, false, axes);
        }
      }
    }
    channel->post([markers, count](ScanController* c) {
      c->refreshing_ = false;
      if (markers) {
        c->defectCount_ = count;
        emit c->defectsUpdated(markers, count);
      }
      if (c->refreshAgain_) {
        c->refreshAgain_ = false;
        c->refreshDefects();
      }
    });
  });
}

}  // namespace ui
}  // namespace specscan
