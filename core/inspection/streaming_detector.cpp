#include "core/inspection/streaming_detector.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstring>

namespace specscan::core {

namespace {
// Height passed to tiles cut before the frame's end is known: their lower margin is never the image edge.
constexpr int kHeightUnknown = INT_MAX / 4;
}  // namespace

Result<std::unique_ptr<StreamingDetector>> StreamingDetector::create(int width, PixelFormat format,
                                                                     const DetectorParams& params,
                                                                     const StreamingOptions& options) {
  if (width <= 0) return Error(ErrorCode::kInvalidArgument, "streaming detector: frame width must be > 0");
  if (auto v = validateParams(params); !v)
    return std::move(v).withContext("creating the streaming detector").error();
  if (options.threads < 1 || options.threads > 64)
    return Error(ErrorCode::kInvalidArgument, "streaming detector: threads must be in [1, 64]");
  if (options.tileRows < 1 || options.maxDefectRows < 0 || options.maxTilesInFlight < 1)
    return Error(ErrorCode::kInvalidArgument,
                 "streaming detector: tileRows and maxTilesInFlight must be >= 1, maxDefectRows >= 0");
  return std::unique_ptr<StreamingDetector>(new StreamingDetector(width, format, params, options));
}

StreamingDetector::StreamingDetector(int width, PixelFormat format, const DetectorParams& params,
                                     const StreamingOptions& options)
    : width_(width), format_(format), params_(params), options_(options) {
  const int f = params_.cellSize;
  // Window starts must fall on the statistics grid, so tile and margin are multiples of the cell size.
  margin_ = (detail::contextRows(params_) + options_.maxDefectRows + 1 + f - 1) / f * f;
  tileRows_ = (options_.tileRows + f - 1) / f * f;
  rowBytes_ = static_cast<std::size_t>(width_) * bytesPerPixel(format_);
  ringRows_ = tileRows_ + 2 * margin_;
  ring_.resize(static_cast<std::size_t>(ringRows_) * rowBytes_);
  stats_.marginRows = margin_;
  stats_.ringBytes = ring_.size();
  for (int i = 0; i < options_.threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

StreamingDetector::~StreamingDetector() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  workAvailable_.notify_all();
  slotFree_.notify_all();
  for (auto& t : workers_) t.join();
}

void StreamingDetector::copyRows(int y0, int y1, std::uint8_t* dst) const {
  for (int y = y0; y < y1; ++y, dst += rowBytes_)
    std::memcpy(dst, ring_.data() + static_cast<std::size_t>(y % ringRows_) * rowBytes_, rowBytes_);
}

void StreamingDetector::dispatch(int ownY0, int ownY1, int windowY1, int imageHeight) {
  Tile tile;
  tile.ownY0 = ownY0;
  tile.ownY1 = ownY1;
  tile.windowY0 = std::max(0, ownY0 - margin_);
  tile.imageHeight = imageHeight;
  tile.rows = windowY1 - tile.windowY0;
  std::unique_lock<std::mutex> lock(mutex_);
  slotFree_.wait(lock, [&] { return inFlight_ < options_.maxTilesInFlight || stopping_; });
  if (stopping_) return;
  if (!pool_.empty()) {
    tile.window = std::move(pool_.back());
    pool_.pop_back();
  }
  lock.unlock();
  // Every window but the last has the full height, so buffers are allocated once per in-flight slot.
  if (tile.window.height() < tile.rows) tile.window = Image(width_, tileRows_ + 2 * margin_, format_);
  copyRows(tile.windowY0, windowY1, tile.window.row(0));
  const std::size_t bytes = tile.window.strideBytes() * static_cast<std::size_t>(tile.window.height());
  lock.lock();
  stats_.peakTileBytes = std::max(stats_.peakTileBytes, bytes);
  ++inFlight_;
  queue_.push_back(std::move(tile));
  lock.unlock();
  workAvailable_.notify_one();
}

void StreamingDetector::workerLoop() {
  for (;;) {
    Tile tile;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      workAvailable_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      tile = std::move(queue_.front());
      queue_.pop_front();
    }
    auto found = detail::detectRegionsInWindow(tile.window.view().rows(0, tile.rows), tile.windowY0,
                                               tile.imageHeight, tile.ownY0, tile.ownY1, params_);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pool_.push_back(std::move(tile.window));
      if (found) {
        for (auto& d : *found) {
          if (d.clipped && !d.bridge) ++stats_.clipped;  // a rejected shading region is no detection
          raw_.push_back(std::move(d));
        }
      } else {
        errors_.push_back(std::move(found.error())
                              .withContext("detecting rows " + std::to_string(tile.ownY0) + "-" +
                                           std::to_string(tile.ownY1)));
      }
      ++stats_.tiles;
      --inFlight_;
    }
    slotFree_.notify_all();
  }
}

Result<void> StreamingDetector::pushBlock(const ImageView& block) {
  if (finished_) return Error(ErrorCode::kCancelled, "streaming detector: the previous frame was cancelled");
  if (block.empty()) return Error(ErrorCode::kInvalidArgument, "streaming detector: empty block");
  if (block.width != width_ || block.format != format_)
    return Error(ErrorCode::kInvalidArgument, "streaming detector: block is " + std::to_string(block.width) +
                                                  " px wide, expected " + std::to_string(width_) +
                                                  " (or the pixel format differs)");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!errors_.empty()) return errors_.front();
  }
  int done = 0;
  while (done < block.height) {
    // Rows from the next tile's window start must stay in the ring until that tile is cut.
    const int keepFrom = std::max(0, nextTile_ - margin_);
    const int room = ringRows_ - (received_ - keepFrom);
    const int n = std::min(block.height - done, room);
    for (int i = 0; i < n; ++i) {
      std::memcpy(ring_.data() + static_cast<std::size_t>((received_ + i) % ringRows_) * rowBytes_,
                  block.row(done + i), rowBytes_);
    }
    received_ += n;
    done += n;
    while (received_ >= nextTile_ + tileRows_ + margin_) {
      dispatch(nextTile_, nextTile_ + tileRows_, nextTile_ + tileRows_ + margin_, kHeightUnknown);
      nextTile_ += tileRows_;
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  stats_.rows = received_;
  return {};
}

Result<std::vector<Detection>> StreamingDetector::finish(JobContext* job) {
  if (finished_) return Error(ErrorCode::kCancelled, "streaming detector: the previous frame was cancelled");
  if (received_ == 0) return Error(ErrorCode::kEmpty, "streaming detector: no rows were pushed");
  const int height = received_;
  while (nextTile_ < height) {
    const int ownY1 = std::min(height, nextTile_ + tileRows_);
    dispatch(nextTile_, ownY1, std::min(height, ownY1 + margin_), height);
    nextTile_ = ownY1;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  while (inFlight_ > 0) {
    slotFree_.wait_for(lock, std::chrono::milliseconds(50));
    if (job && job->cancelled()) {
      finished_ = true;
      stopping_ = true;
      queue_.clear();
      lock.unlock();
      workAvailable_.notify_all();
      return JobContext::cancelledError("detecting defects while streaming");
    }
  }
  stats_.rows = received_;
  // Ready for the next frame: threads, ring, window buffers and the workers' scratch memory stay warm.
  received_ = 0;
  nextTile_ = 0;
  std::vector<Detection> raw = std::move(raw_);
  raw_.clear();
  if (!errors_.empty()) {
    Error e = errors_.front();
    errors_.clear();
    return e;
  }
  lock.unlock();
  auto dets = detail::finalizeDetections(std::move(raw), params_, width_, height);
  if (job) job->progress(1.0, "detecting");
  return dets;
}

StreamingStats StreamingDetector::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace specscan::core
