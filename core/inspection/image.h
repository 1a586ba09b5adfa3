// Grey-level images for inspection: a small owning type and a non-owning view, free of OpenCV in the header.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace specscan::core {

/// Pixel layouts the detectors accept. Mono16 holds the camera's 10/12-bit modes in the low bits.
enum class PixelFormat { kMono8, kMono16 };

/// Bytes per pixel of a format (1 or 2).
inline int bytesPerPixel(PixelFormat f) {
  return f == PixelFormat::kMono8 ? 1 : 2;
}

/// A non-owning, read-only window on grey-level pixels: row y starts at data + y * strideBytes.
/// Valid only as long as the memory it points to. Copying is cheap; thread-safe for concurrent reads.
struct ImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;   ///< pixels
  int height = 0;  ///< rows (lines of a line-scan frame)
  std::size_t strideBytes = 0;
  PixelFormat format = PixelFormat::kMono8;

  bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
  const std::uint8_t* row(int y) const { return data + static_cast<std::size_t>(y) * strideBytes; }
  /// Rows [y0, y0 + count) of this view; the caller keeps them inside the view (asserted).
  ImageView rows(int y0, int count) const;
};

/// An owning, tightly packed grey-level image (stride = width * bytesPerPixel). Movable and copyable.
class Image {
 public:
  Image() = default;
  /// A zero-filled image; width/height must be >= 0.
  Image(int width, int height, PixelFormat format = PixelFormat::kMono8);

  int width() const { return width_; }
  int height() const { return height_; }
  PixelFormat format() const { return format_; }
  std::size_t strideBytes() const { return static_cast<std::size_t>(width_) * bytesPerPixel(format_); }
  bool empty() const { return width_ <= 0 || height_ <= 0; }

  std::uint8_t* row(int y) { return pixels_.data() + static_cast<std::size_t>(y) * strideBytes(); }
  const std::uint8_t* row(int y) const {
    return pixels_.data() + static_cast<std::size_t>(y) * strideBytes();
  }
  /// Mono8 pixel access (asserted format and bounds).
  std::uint8_t& at8(int x, int y);
  std::uint8_t at8(int x, int y) const;
  /// Mono16 pixel access (asserted format and bounds).
  std::uint16_t& at16(int x, int y);

  ImageView view() const;
  /// A deep copy of a view (any stride) into a packed image.
  static Image fromView(const ImageView& view);

 private:
  int width_ = 0;
  int height_ = 0;
  PixelFormat format_ = PixelFormat::kMono8;
  std::vector<std::uint8_t> pixels_;
};

/// Reads an image file (PNG, JPEG, TIFF, BMP, PGM ...) as grey levels: colour is converted to grey
/// (ITU-R BT.601 weights), 16-bit files stay Mono16, everything else becomes Mono8.
/// Errors: kNotFound (no such file), kUnreadable (not a regular file / no permission), kEmpty (zero bytes),
/// kCorruptData (the decoder rejected the content or the image has zero size). Thread-safe.
Result<Image> loadImage(const std::string& path);

/// Decodes an image held in memory (same rules as loadImage; `what` names it in errors).
Result<Image> decodeImage(const std::vector<std::uint8_t>& bytes, const std::string& what = "image data");

/// Writes a view to a file; the extension picks the format (.png recommended; lossless).
/// Errors: kInvalidArgument (empty view), kIoError (the encoder or the file system failed). Thread-safe.
Result<void> saveImage(const ImageView& view, const std::string& path);

/// Number of threads OpenCV's own parallel loops may use inside core (0 = OpenCV's default).
/// Global, not thread-safe against concurrent image processing: set it once at start-up (benchmarks do).
void setImageProcessingThreads(int threads);

}  // namespace specscan::core
