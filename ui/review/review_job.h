// The threading behind the Review stage page: one worker thread owns the core::ReviewSession (which is not
// thread-safe) and answers with value snapshots; image files are decoded and cropped on the global thread
// pool through a small LRU cache of decoded images. The GUI thread only sends requests and receives results.
#pragma once

#include <QImage>
#include <QObject>
#include <QString>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/records/record_store.h"
#include "core/records/review.h"
#include "core/users/user_store.h"

class QThread;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

template <typename Receiver>
class PostChannel;

/// Everything the page shows about an open review, copied out of the ReviewSession on its worker thread.
struct ReviewSnapshot {
  std::string resultId;
  core::RunSummary run;
  bool readOnly = true;
  std::string user;                     ///< the reviewer the session records (empty when read-only)
  std::vector<core::ReviewItem> items;  ///< severity order, worst first (ReviewSession::items())
  core::ReviewProgress progress;
  bool complete = false;
  core::Verdict verdict = core::Verdict::kUndecided;
  std::string imageRoot;  ///< RecordStore::imageRoot()
};

/// A thumbnail of one defect: the crop around its box with the detection outline drawn in, or null with a
/// reason when the image cannot be read.
struct DefectCrop {
  long long defectId = 0;
  QImage image;     ///< RGB32, at most kCropSize x kCropSize; null when not available
  QString problem;  ///< why it is null (untranslated technical detail)
};

/// Decoded images for display (8-bit grey; 16-bit files scaled by their maximum), keyed by absolute path,
/// least recently used dropped beyond the capacity. Thread-safe (one mutex; decoding happens outside it).
class DecodedImageCache {
 public:
  explicit DecodedImageCache(int capacity = 4) : capacity_(capacity) {}
  /// The image at `path`, decoded once; a null pointer and `problem` set when it cannot be read.
  std::shared_ptr<const QImage> get(const std::string& path, QString* problem);
  int size() const;

 private:
  mutable std::mutex mutex_;
  int capacity_;
  std::vector<std::pair<std::string, std::shared_ptr<const QImage>>> entries_;  ///< most recent last
};

/// Runs a review session on its own thread. Create, use and destroy on the GUI thread; every result arrives
/// as a signal on the GUI thread. Requests are handled in the order sent. A new open() supersedes results
/// of the previous one still in flight (they are dropped). Destruction waits for the current request.
class ReviewJob : public QObject {
  Q_OBJECT

 public:
  static constexpr int kCropSize = 144;  ///< thumbnail edge, pixels

  explicit ReviewJob(QObject* parent = nullptr);
  ~ReviewJob() override;

  /// Opens the run (kReadOnly when `readOnly` or when `user` is empty). Ends in opened() or openFailed().
  void open(std::shared_ptr<core::RecordStore> store, const std::string& resultId, const std::string& user,
            bool readOnly);
  /// Records a decision on the item with `defectId` after the permission check (users may be null: none;
  /// the job shares ownership, so the caller may drop its accounts at any time).
  /// `cursor` is the gallery position the decision was taken at (for nextOpen()). Ends in decided() or
  /// decisionFailed().
  void decide(long long defectId, int cursor, core::ReviewDecision decision, const std::string& reasonCode,
              const std::string& comment, const core::Session& session,
              std::shared_ptr<core::UserStore> users);
  /// Closes the review (ReviewSession::close). Ends in closed() or closeFailed().
  void close(const core::Session& session, std::shared_ptr<core::UserStore> users);
  /// Drops the open session and the job's reference to its store (on the worker, after the request it is
  /// handling), and makes results still in flight stale. Does not wait: the worker shares ownership of
  /// everything it uses.
  void release();
  /// Crops of every item of the snapshot, delivered in batches through cropsReady().
  void requestCrops(const ReviewSnapshot& snapshot);
  /// The full-resolution display image of one defect's file; ends in imageReady().
  void requestImage(long long defectId, const std::string& path);

  DecodedImageCache& cache() { return *cache_; }

 signals:
  void opened(const specscan::ui::ReviewSnapshot& snapshot);
  void openFailed(const QString& message);
  /// The stored row is confirmed; `nextOpen` is ReviewSession::nextOpen() after it (-1 when none).
  void decided(long long defectId, int decision, int nextOpen, const specscan::ui::ReviewSnapshot& snapshot);
  void decisionFailed(long long defectId, const QString& message);
  /// The accounts refused a decision or the close (also reported through decisionFailed / closeFailed).
  void permissionRefused(const QString& message);
  void closed(int verdict, const specscan::ui::ReviewSnapshot& snapshot);
  void closeFailed(const QString& message);
  void cropsReady(const std::vector<specscan::ui::DefectCrop>& crops);
  /// `image` is null and `problem` says why when the file cannot be read.
  void imageReady(long long defectId, std::shared_ptr<const QImage> image, const QString& problem);

 private:
  struct State;
  template <typename Fn>
  void onWorker(Fn fn);
  /// On the worker: a permission refusal is also posted as permissionRefused().
  static void postRefusal(const std::shared_ptr<PostChannel<ReviewJob>>& channel, unsigned generation,
                          const core::Error& error);

  QThread* thread_ = nullptr;
  QObject* worker_ = nullptr;     ///< lives on thread_; requests are queued to it
  std::shared_ptr<State> state_;  ///< touched only on thread_
  std::shared_ptr<PostChannel<ReviewJob>> channel_;
  std::shared_ptr<DecodedImageCache> cache_;
  unsigned generation_ = 0;  ///< GUI thread: open() count; results of older opens are dropped
};

}  // namespace ui
}  // namespace specscan
