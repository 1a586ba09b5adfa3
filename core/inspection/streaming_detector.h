// Defect detection on a line-scan frame while it is being acquired, block by block, on worker threads.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/inspection/defect_detector.h"
#include "core/inspection/image.h"

namespace specscan::core {

/// How the frame is cut into tiles. Rows are lines of the scan; tiles are independent of the camera's block
/// size.
struct StreamingOptions {
  int threads = 2;      ///< worker threads (>= 1)
  int tileRows = 4096;  ///< rows a tile owns (rounded up to a multiple of the detector's cell size)
  /// Tallest defect (rows) that is guaranteed to be found exactly as on the whole image. A taller one is
  /// still reported once, by the tile that holds its top row, but cut at that tile's lower margin
  /// (Detection::clipped).
  int maxDefectRows = 128;
  int maxTilesInFlight = 3;  ///< bounded queue: pushBlock() waits while this many tiles are queued or running
};

/// Counters for monitoring and tests.
struct StreamingStats {
  int rows = 0;                   ///< rows received
  int tiles = 0;                  ///< tiles processed
  int marginRows = 0;             ///< context rows each side of a tile
  std::size_t ringBytes = 0;      ///< size of the ring of recent rows
  std::size_t peakTileBytes = 0;  ///< largest tile window copied for a worker
  int clipped = 0;                ///< detections cut at a tile margin
};

/// Receives a frame as blocks of lines, detects defects in tiles of rows on worker threads and returns the
/// detections of the whole frame from finish(), equal to detectDefects() on the assembled frame for every
/// defect no taller than maxDefectRows.
///
/// A tile owns rows [k * T, (k + 1) * T) and is processed on a window extended by a margin M above and below
/// (M = the detector's context + maxDefectRows). A region belongs to the tile that owns its top row, so a
/// defect crossing a tile border is reported once. Memory is bounded: a ring of T + 2M + one block of rows,
/// plus at most maxTilesInFlight windows of T + 2M rows; the frame is never assembled.
///
/// Thread-safety: pushBlock() and finish() must be called from one producer thread (the camera's); the
/// workers are internal. Reusable: after finish() the next pushBlock() starts a new frame of the same width
/// and format, with threads and buffers kept warm (keep one detector per camera, not per frame).
class StreamingDetector {
 public:
  /// Errors: kInvalidArgument (width <= 0, bad params or options).
  static Result<std::unique_ptr<StreamingDetector>> create(int width, PixelFormat format,
                                                           const DetectorParams& params,
                                                           const StreamingOptions& options = {});
  ~StreamingDetector();
  StreamingDetector(const StreamingDetector&) = delete;
  StreamingDetector& operator=(const StreamingDetector&) = delete;

  /// Appends rows (any count >= 1; width and format as created). Copies them; the caller may reuse its buffer
  /// on return. May wait for a worker when maxTilesInFlight tiles are pending (back-pressure). Errors:
  /// kInvalidArgument (wrong width/format), kCancelled (a finish() was cancelled: the detector is stopped),
  /// or the first error a worker hit.
  Result<void> pushBlock(const ImageView& block);

  /// Processes the rest of the frame, waits for the workers, and returns all detections (global coordinates,
  /// sorted like detectDefects()), and makes the detector ready for the next frame. Errors: kEmpty (no rows
  /// were pushed), kCancelled (job cancelled; the detector then stays stopped), or the first worker error.
  Result<std::vector<Detection>> finish(JobContext* job = nullptr);

  StreamingStats stats() const;

 private:
  StreamingDetector(int width, PixelFormat format, const DetectorParams& params,
                    const StreamingOptions& options);
  struct Tile {
    int windowY0 = 0;
    int ownY0 = 0;
    int ownY1 = 0;
    int imageHeight = 0;  ///< a large sentinel while the frame's end is not known yet
    int rows = 0;         ///< rows of `window` in use (buffers are recycled and may be taller)
    Image window;
  };
  void dispatch(int ownY0, int ownY1, int windowY1, int imageHeight);
  void workerLoop();
  void copyRows(int y0, int y1, std::uint8_t* dst) const;

  int width_;
  PixelFormat format_;
  DetectorParams params_;
  StreamingOptions options_;
  int margin_ = 0;
  int tileRows_ = 0;
  std::size_t rowBytes_ = 0;

  // Ring of the most recent rows (producer thread only).
  std::vector<std::uint8_t> ring_;
  int ringRows_ = 0;
  int received_ = 0;
  int nextTile_ = 0;       ///< first row of the next tile to dispatch
  bool finished_ = false;  ///< set by a cancelled finish(): the workers are gone

  mutable std::mutex mutex_;
  std::condition_variable workAvailable_;
  std::condition_variable slotFree_;
  std::deque<Tile> queue_;
  int inFlight_ = 0;
  bool stopping_ = false;
  std::vector<Image> pool_;  ///< window buffers returned by the workers, reused (no page faults per tile)
  std::vector<Detection> raw_;
  std::vector<Error> errors_;
  StreamingStats stats_;
  std::vector<std::thread> workers_;
};

}  // namespace specscan::core
