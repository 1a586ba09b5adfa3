// A way for worker threads to post work to a QObject on the GUI thread that may be destroyed at any moment:
// the object detaches in its destructor, later posts are dropped.
#pragma once

#include <QMetaObject>
#include <QObject>
#include <mutex>
#include <utility>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Shared (std::shared_ptr) between a receiver and its workers. post() queues fn(receiver) on the
/// receiver's thread; after detach() nothing is queued any more. Thread-safe.
template <typename Receiver>
class PostChannel {
 public:
  explicit PostChannel(Receiver* receiver) : receiver_(receiver) {}

  template <typename Fn>
  void post(Fn fn) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!receiver_) return;
    Receiver* target = receiver_;
    QMetaObject::invokeMethod(
        target, [target, fn = std::move(fn)]() mutable { fn(target); }, Qt::QueuedConnection);
  }

  /// Called by the receiver's destructor (GUI thread). Queued calls die with the receiver (Qt drops them).
  void detach() {
    std::lock_guard<std::mutex> lock(mutex_);
    receiver_ = nullptr;
  }

 private:
  std::mutex mutex_;
  Receiver* receiver_ = nullptr;
};

}  // namespace ui
}  // namespace specscan
