#include "ui/review/review_job.h"

#include <QPainter>
#include <QThread>
#include <QtConcurrent>
#include <algorithm>
#include <cstring>
#include <utility>

#include "core/inspection/image.h"
#include "ui/common/post_channel.h"

namespace specscan {
namespace ui {

namespace {

/// core::Image -> 8-bit grey QImage. 16-bit images (10/12-bit camera modes in the low bits) are scaled by
/// their maximum so a dark-field image stays visible whatever the bit depth.
QImage toDisplayImage(const core::Image& image) {
  QImage out(image.width(), image.height(), QImage::Format_Grayscale8);
  if (out.isNull()) return out;
  if (image.format() == core::PixelFormat::kMono8) {
    for (int y = 0; y < image.height(); ++y)
      std::memcpy(out.scanLine(y), image.row(y), static_cast<size_t>(image.width()));
    return out;
  }
  std::uint16_t maxValue = 1;
  for (int y = 0; y < image.height(); ++y) {
    const auto* row = reinterpret_cast<const std::uint16_t*>(image.row(y));
    maxValue = std::max(maxValue, *std::max_element(row, row + image.width()));
  }
  const double scale = 255.0 / maxValue;
  for (int y = 0; y < image.height(); ++y) {
    const auto* row = reinterpret_cast<const std::uint16_t*>(image.row(y));
    uchar* dst = out.scanLine(y);
    for (int x = 0; x < image.width(); ++x)
      dst[x] = static_cast<uchar>(std::min(255.0, row[x] * scale + 0.5));
  }
  return out;
}

/// The crop of one defect: a square around its box (three times its larger side, at least 48 px), scaled
/// to the thumbnail size, with the box outlined.
QImage makeCrop(const QImage& image, const core::DefectRecord& d) {
  const int side = std::max(48, 3 * std::max(d.boxWidth, d.boxHeight));
  const QPoint centre(d.boxX + d.boxWidth / 2, d.boxY + d.boxHeight / 2);
  QRect area(centre.x() - side / 2, centre.y() - side / 2, side, side);
  area = area.intersected(image.rect());
  if (area.isEmpty()) area = image.rect();
  QImage crop = image.copy(area).convertToFormat(QImage::Format_RGB32);
  const double scale = std::min(static_cast<double>(ReviewJob::kCropSize) / crop.width(),
                                static_cast<double>(ReviewJob::kCropSize) / crop.height());
  crop = crop.scaled(std::max(1, static_cast<int>(crop.width() * scale)),
                     std::max(1, static_cast<int>(crop.height() * scale)), Qt::IgnoreAspectRatio,
                     Qt::SmoothTransformation);
  QPainter p(&crop);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(QColor(255, 60, 60), 2.0));
  const QRectF box((d.boxX - area.x()) * scale, (d.boxY - area.y()) * scale,
                   std::max(1.0, d.boxWidth * scale), std::max(1.0, d.boxHeight * scale));
  p.drawRect(box.adjusted(-2, -2, 2, 2));
  return crop;
}

std::string imagePathOf(const ReviewSnapshot& s, const core::ReviewItem& item) {
  if (!item.image) return {};
  return s.imageRoot + "/" + item.image->relativePath;
}

}  // namespace

std::shared_ptr<const QImage> DecodedImageCache::get(const std::string& path, QString* problem) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->first == path) {
        auto entry = *it;
        entries_.erase(it);
        entries_.push_back(entry);
        return entry.second;
      }
  }
  auto loaded = core::loadImage(path);
  if (!loaded) {
    if (problem) *problem = QString::fromStdString(loaded.error().toString());
    return nullptr;
  }
  auto image = std::make_shared<const QImage>(toDisplayImage(*loaded));
  if (image->isNull()) {
    if (problem)
      *problem = QStringLiteral("%1: out of memory for the display image").arg(QString::fromStdString(path));
    return nullptr;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.emplace_back(path, image);
  while (static_cast<int>(entries_.size()) > capacity_) entries_.erase(entries_.begin());
  return image;
}

int DecodedImageCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(entries_.size());
}

/// The worker thread's state: only touched by lambdas running on ReviewJob::thread_.
struct ReviewJob::State {
  std::shared_ptr<core::RecordStore> store;
  std::optional<core::ReviewSession> session;
  unsigned generation = 0;

  ReviewSnapshot snapshot() const {
    ReviewSnapshot s;
    if (!session) return s;
    s.resultId = session->run().resultId;
    s.run = session->run();
    s.readOnly = session->readOnly();
    s.user = session->user();
    s.items = session->items();
    s.progress = session->progress();
    s.complete = session->complete();
    s.verdict = session->verdict();
    s.imageRoot = store->imageRoot();
    return s;
  }
};

ReviewJob::ReviewJob(QObject* parent)
    : QObject(parent),
      state_(std::make_shared<State>()),
      channel_(std::make_shared<PostChannel<ReviewJob>>(this)),
      cache_(std::make_shared<DecodedImageCache>(4)) {
  thread_ = new QThread(this);
  thread_->setObjectName(QStringLiteral("review"));
  worker_ = new QObject;
  worker_->moveToThread(thread_);
  connect(thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_->start();
}

ReviewJob::~ReviewJob() {
  channel_->detach();
  // The session and its store pointer are released on the worker thread, where the session lived.
  onWorker([state = state_] {
    state->session.reset();
    state->store.reset();
  });
  state_.reset();
  thread_->quit();
  thread_->wait();
}

template <typename Fn>
void ReviewJob::onWorker(Fn fn) {
  QMetaObject::invokeMethod(worker_, std::move(fn), Qt::QueuedConnection);
}

void ReviewJob::open(std::shared_ptr<core::RecordStore> store, const std::string& resultId,
                     const std::string& user, bool readOnly) {
  const unsigned generation = ++generation_;
  onWorker(
      [state = state_, channel = channel_, store = std::move(store), resultId, user, readOnly, generation] {
        state->session.reset();
        state->store = store;
        state->generation = generation;
        if (!store) {
          channel->post([generation](ReviewJob* job) {
            if (generation == job->generation_) emit job->openFailed(tr("No records database is open."));
          });
          return;
        }
        const core::ReviewMode mode =
            readOnly || user.empty() ? core::ReviewMode::kReadOnly : core::ReviewMode::kEdit;
        auto session = core::ReviewSession::open(*store, resultId, user, mode);
        if (!session) {
          const QString message = QString::fromStdString(session.error().toString());
          channel->post([generation, message](ReviewJob* job) {
            if (generation == job->generation_) emit job->openFailed(message);
          });
          return;
        }
        state->session.emplace(std::move(*session));
        ReviewSnapshot snap = state->snapshot();
        channel->post([generation, snap = std::move(snap)](ReviewJob* job) {
          if (generation == job->generation_) emit job->opened(snap);
        });
      });
}

void ReviewJob::postRefusal(const std::shared_ptr<PostChannel<ReviewJob>>& channel, unsigned generation,
                            const core::Error& error) {
  if (error.code != core::ErrorCode::kPermissionDenied) return;
  channel->post([generation, message = QString::fromStdString(error.message)](ReviewJob* job) {
    if (generation == job->generation_) emit job->permissionRefused(message);
  });
}

void ReviewJob::decide(long long defectId, int cursor, core::ReviewDecision decision,
                       const std::string& reasonCode, const std::string& comment,
                       const core::Session& session, std::shared_ptr<core::UserStore> users) {
  onWorker([state = state_, channel = channel_, defectId, cursor, decision, reasonCode, comment, session,
            users] {
    const unsigned generation = state->generation;
    auto fail = [&](const QString& message) {
      channel->post([generation, defectId, message](ReviewJob* job) {
        if (generation == job->generation_) emit job->decisionFailed(defectId, message);
      });
    };
    if (!state->session) return fail(tr("No run is open for review."));
    core::ReviewSession& review = *state->session;
    if (!session.valid() || session.user != review.user())
      return fail(tr("Log in to record review decisions (the review records who decided)."));
    if (users) {
      auto ok = users->authorize(session, core::Permission::kReview, "review run " + review.run().resultId);
      if (!ok) {
        postRefusal(channel, generation, ok.error());
        return fail(QString::fromStdString(ok.error().message));
      }
    }
    const int index = review.indexOf(defectId);
    if (index < 0) return fail(tr("Defect %1 is not listed in this review.").arg(defectId));
    auto r = review.decide(index, decision, reasonCode, comment);
    if (!r) return fail(QString::fromStdString(r.error().toString()));
    review.setCurrent(cursor >= 0 ? cursor : index);
    const int next = review.nextOpen();
    ReviewSnapshot snap = state->snapshot();
    channel->post([generation, defectId, decision, next, snap = std::move(snap)](ReviewJob* job) {
      if (generation == job->generation_) emit job->decided(defectId, static_cast<int>(decision), next, snap);
    });
  });
}

void ReviewJob::close(const core::Session& session, std::shared_ptr<core::UserStore> users) {
  onWorker([state = state_, channel = channel_, session, users] {
    const unsigned generation = state->generation;
    auto fail = [&](const QString& message) {
      channel->post([generation, message](ReviewJob* job) {
        if (generation == job->generation_) emit job->closeFailed(message);
      });
    };
    if (!state->session) return fail(tr("No run is open for review."));
    core::ReviewSession& review = *state->session;
    if (!session.valid() || session.user != review.user())
      return fail(tr("Log in to close the review (the review records who closed it)."));
    if (users) {
      auto ok = users->authorize(session, core::Permission::kReview,
                                 "close the review of run " + review.run().resultId);
      if (!ok) {
        postRefusal(channel, generation, ok.error());
        return fail(QString::fromStdString(ok.error().message));
      }
    }
    auto v = review.close();
    if (!v) return fail(QString::fromStdString(v.error().toString()));
    ReviewSnapshot snap = state->snapshot();
    const int verdict = static_cast<int>(*v);
    channel->post([generation, verdict, snap = std::move(snap)](ReviewJob* job) {
      if (generation == job->generation_) emit job->closed(verdict, snap);
    });
  });
}

void ReviewJob::release() {
  ++generation_;
  onWorker([state = state_] {
    state->session.reset();
    state->store.reset();
  });
}

void ReviewJob::requestCrops(const ReviewSnapshot& snapshot) {
  // Items grouped by image so each file is decoded once; batches keep the gallery filling in as it goes.
  std::vector<std::pair<std::string, core::DefectRecord>> work;
  std::vector<long long> ids;
  std::vector<size_t> order(snapshot.items.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return imagePathOf(snapshot, snapshot.items[a]) < imagePathOf(snapshot, snapshot.items[b]);
  });
  for (size_t i : order) {
    work.emplace_back(imagePathOf(snapshot, snapshot.items[i]), snapshot.items[i].defect.defect);
    ids.push_back(snapshot.items[i].defect.id);
  }
  const unsigned generation = generation_;
  QtConcurrent::run(
      [work = std::move(work), ids = std::move(ids), cache = cache_, channel = channel_, generation] {
        std::vector<DefectCrop> batch;
        auto flush = [&] {
          if (batch.empty()) return;
          channel->post([generation, b = std::move(batch)](ReviewJob* job) {
            if (generation == job->generation_) emit job->cropsReady(b);
          });
          batch.clear();
        };
        for (size_t i = 0; i < work.size(); ++i) {
          DefectCrop crop;
          crop.defectId = ids[i];
          if (work[i].first.empty()) {
            crop.problem = QStringLiteral("the defect has no stored image");
          } else {
            auto image = cache->get(work[i].first, &crop.problem);
            if (image) crop.image = makeCrop(*image, work[i].second);
          }
          batch.push_back(std::move(crop));
          if (batch.size() >= 8) flush();
        }
        flush();
      });
}

void ReviewJob::requestImage(long long defectId, const std::string& path) {
  const unsigned generation = generation_;
  QtConcurrent::run([defectId, path, cache = cache_, channel = channel_, generation] {
    QString problem;
    std::shared_ptr<const QImage> image;
    if (path.empty())
      problem = QStringLiteral("the defect has no stored image");
    else
      image = cache->get(path, &problem);
    channel->post([generation, defectId, image, problem](ReviewJob* job) {
      if (generation == job->generation_) emit job->imageReady(defectId, image, problem);
    });
  });
}

}  // namespace ui
}  // namespace specscan
