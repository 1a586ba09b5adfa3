#include "core/inspection/image.h"

#include <sys/stat.h>

#include <algorithm>
#include <cassert>
#include <cstring>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace specscan::core {

ImageView ImageView::rows(int y0, int count) const {
  assert(y0 >= 0 && count >= 0 && y0 + count <= height);
  ImageView v = *this;
  v.data = data + static_cast<std::size_t>(y0) * strideBytes;
  v.height = count;
  return v;
}

Image::Image(int width, int height, PixelFormat format)
    : width_(width),
      height_(height),
      format_(format),
      pixels_(static_cast<std::size_t>(std::max(width, 0)) * std::max(height, 0) * bytesPerPixel(format), 0) {
  assert(width >= 0 && height >= 0);
}

std::uint8_t& Image::at8(int x, int y) {
  assert(format_ == PixelFormat::kMono8 && x >= 0 && y >= 0 && x < width_ && y < height_);
  return row(y)[x];
}

std::uint8_t Image::at8(int x, int y) const {
  assert(format_ == PixelFormat::kMono8 && x >= 0 && y >= 0 && x < width_ && y < height_);
  return row(y)[x];
}

std::uint16_t& Image::at16(int x, int y) {
  assert(format_ == PixelFormat::kMono16 && x >= 0 && y >= 0 && x < width_ && y < height_);
  return reinterpret_cast<std::uint16_t*>(row(y))[x];
}

ImageView Image::view() const {
  ImageView v;
  v.data = pixels_.empty() ? nullptr : pixels_.data();
  v.width = width_;
  v.height = height_;
  v.strideBytes = strideBytes();
  v.format = format_;
  return v;
}

Image Image::fromView(const ImageView& view) {
  if (view.empty()) return Image();
  Image img(view.width, view.height, view.format);
  const std::size_t bytes = img.strideBytes();
  for (int y = 0; y < view.height; ++y) std::memcpy(img.row(y), view.row(y), bytes);
  return img;
}

namespace {

// Converts whatever the decoder returned into Mono8 / Mono16.
Result<Image> fromDecoded(const cv::Mat& decoded, const std::string& what) {
  if (decoded.empty() || decoded.cols <= 0 || decoded.rows <= 0)
    return Error(ErrorCode::kCorruptData, "cannot decode " + what + " (corrupt, truncated or not an image)");
  cv::Mat grey;
  if (decoded.channels() == 1) {
    grey = decoded;
  } else if (decoded.channels() == 3) {
    cv::cvtColor(decoded, grey, cv::COLOR_BGR2GRAY);
  } else if (decoded.channels() == 4) {
    cv::cvtColor(decoded, grey, cv::COLOR_BGRA2GRAY);
  } else {
    return Error(ErrorCode::kUnsupportedFormat,
                 what + " has " + std::to_string(decoded.channels()) + " channels; expected 1, 3 or 4");
  }
  PixelFormat format = PixelFormat::kMono8;
  cv::Mat packed;
  switch (grey.depth()) {
    case CV_8U:
      packed = grey;
      break;
    case CV_16U:
      packed = grey;
      format = PixelFormat::kMono16;
      break;
    case CV_8S:
      grey.convertTo(packed, CV_8U, 1.0, 128.0);
      break;
    case CV_16S:
      grey.convertTo(packed, CV_16U, 1.0, 32768.0);
      format = PixelFormat::kMono16;
      break;
    default: {
      // Float images (TIFF, EXR): assume [0, 1] like most writers do.
      grey.convertTo(packed, CV_16U, 65535.0);
      format = PixelFormat::kMono16;
    }
  }
  Image img(packed.cols, packed.rows, format);
  const std::size_t bytes = img.strideBytes();
  for (int y = 0; y < packed.rows; ++y) std::memcpy(img.row(y), packed.ptr(y), bytes);
  return img;
}

}  // namespace

Result<Image> decodeImage(const std::vector<std::uint8_t>& bytes, const std::string& what) {
  if (bytes.empty()) return Error(ErrorCode::kEmpty, what + " is empty (0 bytes)");
  try {
    const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8U, const_cast<std::uint8_t*>(bytes.data()));
    return fromDecoded(cv::imdecode(buf, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR), what);
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kCorruptData, "cannot decode " + what + ": " + e.what());
  }
}

Result<Image> loadImage(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return Error(ErrorCode::kNotFound, "no such image file: " + path);
  if (!S_ISREG(st.st_mode)) return Error(ErrorCode::kUnreadable, "not a regular file: " + path);
  if (st.st_size == 0) return Error(ErrorCode::kEmpty, "image file is empty (0 bytes): " + path);
  // Read the bytes ourselves: cv::imread cannot tell "unreadable" from "corrupt" and prints to stderr.
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error(ErrorCode::kUnreadable, "cannot open image file (permissions?): " + path);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Error(ErrorCode::kIoError, "read error on image file: " + path);
  return decodeImage(bytes, path);
}

Result<void> saveImage(const ImageView& view, const std::string& path) {
  if (view.empty()) return Error(ErrorCode::kInvalidArgument, "cannot save an empty image to " + path);
  try {
    const int type = view.format == PixelFormat::kMono8 ? CV_8UC1 : CV_16UC1;
    const cv::Mat m(view.height, view.width, type, const_cast<std::uint8_t*>(view.data), view.strideBytes);
    if (!cv::imwrite(path, m)) return Error(ErrorCode::kIoError, "cannot write image file: " + path);
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kIoError, "cannot write image file " + path + ": " + e.what());
  }
  return {};
}

void setImageProcessingThreads(int threads) {
  cv::setNumThreads(threads <= 0 ? -1 : threads);
}

}  // namespace specscan::core
