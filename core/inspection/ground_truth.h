// Ground truth for defect detection: regions read from masks, Pascal VOC, labelme, YOLO, or built in memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/inspection/image.h"

namespace specscan::core {

/// A point in continuous pixel coordinates: pixel (i, j) covers [i, i + 1) x [j, j + 1); its centre is (i +
/// .5, j + .5).
struct PointF {
  double x = 0.0;
  double y = 0.0;
};

/// Continuous axis-aligned box [x0, x1) x [y0, y1).
struct BoxF {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double area() const { return width() > 0 && height() > 0 ? width() * height() : 0.0; }
};

/// One true defect. Its shape is one of: a polygon (labelme, YOLO, simulator), a pixel mask (PNG masks,
/// simulator) or only its box (VOC). `box` is always set (the shape's bounds).
struct TruthRegion {
  enum class Shape { kBox, kPolygon, kMask };
  Shape shape = Shape::kBox;
  BoxF box;
  std::vector<PointF> polygon;  ///< kPolygon: vertices, continuous coordinates
  Image mask;  ///< kMask: Mono8, non-zero = defect, covering pixels [box.x0, box.x1) x [box.y0, box.y1)
  std::string label;  ///< class name from the file ("Pitting", "scratch"...), may be empty

  static TruthRegion fromBox(const BoxF& box, std::string label = {});
  /// The polygon needs >= 3 vertices (asserted).
  static TruthRegion fromPolygon(std::vector<PointF> polygon, std::string label = {});
  /// `mask` covers pixels starting at (x0, y0).
  static TruthRegion fromMask(Image mask, int x0, int y0, std::string label = {});

  /// Whether a point lies inside the region's exact shape.
  bool contains(const PointF& p) const;
};

/// The truth of one image. width/height are 0 when the format does not say.
struct GroundTruth {
  int width = 0;
  int height = 0;
  std::vector<TruthRegion> regions;
};

/// Formats on disk.
enum class TruthFormat { kMask, kVoc, kLabelme, kYolo };
const char* truthFormatName(TruthFormat f);  ///< "mask", "voc", "labelme", "yolo"
Result<TruthFormat> parseTruthFormat(const std::string& name);
/// The file extension of a format, with the dot: ".png", ".xml", ".json", ".txt".
const char* truthFileExtension(TruthFormat f);

/// Reading options.
struct TruthReadOptions {
  /// Masks: a pixel is defect when value >= maskThreshold * full scale (255 or 65535); soft masks work too.
  double maskThreshold = 0.5;
  /// Masks: connected components (8-connected) smaller than this are ignored as annotation noise.
  int maskMinAreaPx = 1;
  /// labelme / VOC: keep only regions with these labels (case-sensitive); empty = all.
  std::vector<std::string> labels;
  /// YOLO: image size to denormalise coordinates (required, > 0).
  int imageWidth = 0;
  int imageHeight = 0;
};

/// A PNG (or any image) mask: every connected component of defect pixels is one region.
/// Errors: those of loadImage(); kInvalidArgument (threshold outside (0, 1]).
Result<GroundTruth> loadMaskTruth(const std::string& path, const TruthReadOptions& options = {});
/// The same from a mask already in memory (any format).
Result<GroundTruth> truthFromMask(const ImageView& mask, const TruthReadOptions& options = {});

/// Pascal VOC XML: one region per <object> with a <bndbox>. VOC's 1-based, inclusive pixel indices
/// xmin..xmax become the continuous box [xmin - 1, xmax). Errors: kNotFound / kUnreadable, kCorruptData (not
/// well-formed XML, an <object> without <bndbox>, a non-numeric or inverted coordinate).
Result<GroundTruth> loadVocTruth(const std::string& path, const TruthReadOptions& options = {});
Result<GroundTruth> parseVocTruth(const std::string& xml, const TruthReadOptions& options = {});

/// labelme JSON: shapes of type polygon (>= 3 points), rectangle (2 corners) and circle (centre, rim point;
/// as a 32-gon) become regions; line, linestrip and point shapes have no area and are skipped.
/// Errors: kNotFound / kUnreadable, kCorruptData (invalid JSON, no "shapes" array, a bad point list).
Result<GroundTruth> loadLabelmeTruth(const std::string& path, const TruthReadOptions& options = {});
Result<GroundTruth> parseLabelmeTruth(const std::string& json, const TruthReadOptions& options = {});

/// YOLO segmentation, one region per line: `class x1 y1 x2 y2 ...` (>= 3 points) normalised to [0, 1]; a line
/// of exactly 5 numbers is read as a YOLO box `class cx cy w h`. A missing or empty file means defect-free.
/// Errors: kInvalidArgument (no image size), kCorruptData (a non-numeric token, an odd coordinate count,
/// fewer than 3 points, a coordinate outside [0, 1] by more than 1e-3), kUnreadable.
Result<GroundTruth> loadYoloTruth(const std::string& path, const TruthReadOptions& options);
Result<GroundTruth> parseYoloTruth(const std::string& text, const TruthReadOptions& options);

/// Reads the truth file of a format (dispatches to the loaders above).
Result<GroundTruth> loadTruth(const std::string& path, TruthFormat format,
                              const TruthReadOptions& options = {});

// ---- synthetic scenes (tests, benchmarks; the simulator will provide its own truth) -----------------------

/// A generated dark-field line-scan image: vignetted dark background with noise, bright scratches (lines),
/// pits (discs) and dust (tiny dots). Truth holds scratches and pits; dust is listed separately.
struct SyntheticSceneOptions {
  int width = 2048;
  int height = 2048;
  std::uint32_t seed = 1;
  int scratches = 6;
  int pits = 6;
  int dust = 30;
  double background = 30.0;      ///< grey level at the centre
  double vignetting = 0.5;       ///< fractional fall-off at the corners
  double noiseSigma = 3.0;       ///< grey levels (Gaussian)
  double defectContrast = 70.0;  ///< grey levels above background (scratches fainter: 0.6x .. 1x)
  int margin = 40;               ///< defects stay this far from the image edges
};
struct SyntheticScene {
  Image image;
  GroundTruth truth;
  std::vector<BoxF> dust;
};
/// Deterministic for a seed. Defects do not overlap each other.
SyntheticScene makeSyntheticScene(const SyntheticSceneOptions& options);

}  // namespace specscan::core
