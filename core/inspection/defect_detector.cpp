#include "core/inspection/defect_detector.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <unordered_map>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace specscan::core {

const char* strategyName(DetectorStrategy s) {
  return s == DetectorStrategy::kPaper ? "paper" : "default";
}

const char* polarityName(DefectPolarity p) {
  switch (p) {
    case DefectPolarity::kBright:
      return "bright";
    case DefectPolarity::kDark:
      return "dark";
    case DefectPolarity::kBoth:
      return "both";
  }
  return "bright";
}

const char* defectClassName(DefectClass c) {
  switch (c) {
    case DefectClass::kScratch:
      return "scratch";
    case DefectClass::kPit:
      return "pit";
    case DefectClass::kDust:
      return "dust";
    case DefectClass::kOther:
      return "other";
  }
  return "other";
}

Result<DetectorStrategy> parseStrategy(const std::string& name) {
  if (name == "paper") return DetectorStrategy::kPaper;
  if (name == "default") return DetectorStrategy::kDefault;
  return Error(ErrorCode::kInvalidArgument,
               "unknown detection strategy '" + name + "' (expected paper or default)");
}

Result<DefectPolarity> parsePolarity(const std::string& name) {
  if (name == "bright") return DefectPolarity::kBright;
  if (name == "dark") return DefectPolarity::kDark;
  if (name == "both") return DefectPolarity::kBoth;
  return Error(ErrorCode::kInvalidArgument,
               "unknown defect polarity '" + name + "' (expected bright, dark or both)");
}

DetectorParams detectorPreset(DetectorPreset preset, DetectorStrategy strategy) {
  DetectorParams p;
  p.strategy = strategy;
  if (preset == DetectorPreset::kDarkField && strategy == DetectorStrategy::kDefault) {
    // Dents of 1-4 mm span 100-400 px at the cell's resolution: background opening over 21 cells (336 px),
    // ring arcs merged within half the dent's size; dust (4-12 um, below a pixel) stays within the 5x5
    // smoothing kernel plus a pixel each side.
    p.backgroundOpeningCells = 10;
    p.mergeRelative = 0.5;
    p.mergeCurveTurnDeg = 20.0;
    p.mergeCurveArc = true;
    // Two dents and a scratch 130-230 px apart, each whole (solidity 0.84-1), were one detection through a
    // large dent's reach (mirror pass 554 at seed 2); a dent's rim pieces measured a tenth of its size and
    // solidity 0.8 (mouse pass 1 at seed 1).
    p.mergeSolidApartRatio = 0.25;
    p.mergeRadialSpreadRatio = 0.5;
    // A bent scratch ending 1-2 px from a dent (mouse passes 68 and 281-282 at seed 51) was one detection
    // with it through the fixed distance.
    p.mergeRadialSpreadNear = true;
    // A curved scratch's dash of 18 x 22 px measured elongation 2.5 (bottle pass 421); a dent's arcs that
    // close on a scratch's end are rare, pits are round (below 2).
    p.mergeDashMinElongation = 2.0;
    p.mergeOutlineGap = true;
    p.mergeMaxScratchAngleDeg = 20.0;
    p.dustMaxExtentPx = 7;
    p.minEdgeStep = 6.0;
    // A faint dent cut by the field's left border measured an edge step of 3.2 (bottle pass 89, contrast 17,
    // sharpness 0.164): half the limit for regions cut by the border, which must then reach the cut
    // sharpness limit (0.15; a cut highlight of pass 88, step 4.5, measured 0.132).
    p.minEdgeStepCut = 3.0;
    // A large dent's bowl, partly taken in by the background opening, fails the edge tests while pieces of
    // its rim pass (mirror pass 1627): they join through it.
    p.mergeThroughShading = true;
    // Highlights measured 0.04-0.16 (mouse and bottle, elongated ones up to 0.16), dents 0.146 and more,
    // scratches 0.337 and more (simulated scans, `bench detection --diagnose`).
    p.minEdgeSharpness = 0.12;
    p.minEdgeSharpnessElongated = 0.17;
    // A dent cut down its length by the field's border measured 0.169 (mirror, pass 1754), elongated by
    // the cut only.
    p.minEdgeSharpnessCut = 0.15;
    p.maxPeakRatio = 2.2;
    p.minPeakEdgeSharpness = 0.25;
    // Crossing scratches split along the skeleton (the Hough split cut bent scratches at their kinks and
    // missed the bottle's curved, wide crossings; see docs/detection.md).
    p.splitMinAngleDeg = 20.0;
    p.splitBySkeleton = true;
    p.splitOwnStrokeWidth = true;
    p.splitJunctionGap = true;
    // A scratch running out of a dent (mouse passes 529-539 at seed 5: 8-12 px wide) is cut from it where a
    // disk of 16 px radius no longer fits.
    p.splitBlobRadiusPx = 16;
    // Scratches on dents (bottle passes 1542 and 1551 at seed 21, mouse pass 532 at seed 5) stood 83-119
    // grey levels above the dent's opening with walls of sharpness 0.37-0.45; highlights in a dent's bowl
    // (mouse pass 297 at seed 21, 632 at seed 5) 37-77 grey levels with 0.18-0.24.
    p.splitBrightStrokeGrey = 24.0;
    p.splitBrightStrokeSharpness = 0.3;
    // Scratches across broad highlights (bottle pass 1193 at seed 22, mirror pass 492 at seed 5) were
    // rejected with them.
    p.splitBrightStrokeOnShading = true;
    // Dents beside broad highlights at the frame's side (mirror pass 1595 at seed 41, 590 at seed 43) were
    // rejected with them.
    p.splitDentOnShading = true;
    // A glint's steep core inside a highlight passed as such a dent (bottle pass 1233 at seed 72: peak ratio
    // 2.52, sharpness 0.15); the dents found so measured peak ratios of 1.34-2.01.
    p.dentOnShadingGlint = true;
    p.classifyCutDents = true;
    // A highlight streak across a dent (mouse pass 503 at seed 51) and highlights that scratches end in at
    // the frame's end (bottle passes 277 and 665 at seed 51) were kept as parts of splits.
    p.judgeSplitParts = true;
    // A scratch running 79 px along the frame's side was split there as a cut dent (bottle pass 955 at seed
    // 51).
    p.splitCutDentArc = true;
    // Two overlapping dents were one detection (mouse passes 169-170 and 249-250 at seed 71).
    p.splitOverlappingDents = true;
    // A scratch as wide as the highlight streak it crosses (mouse pass 503 at seed 53) was rejected with it.
    p.splitCrossingOnShading = true;
    // A scratch meeting another within its width of the frame's first line was one detection with it
    // (mouse passes 137 and 235 at seed 72): the stub beyond the crossing ended at the side.
    p.splitSideArms = true;
    // Dents cut to caps 97 rows tall by the frame's first or last line measured sharpness 0.167-0.170 at
    // elongation 4.0-4.1 (mirror pass 765 at seed 83, mouse pass 373 at seed 81), under the elongated limit.
    p.cutDentAtFrameEnd = true;
    // A scratch 1 px wide, 19-60 grey levels above the surface and 233 rows long (mouse pass 634 at seed 81)
    // crossed the smoothed threshold only in dashes below the area limit.
    p.thinLineMinLengthPx = 40.0;
    p.maxPeakRatioAcross = 1.6;
    // Highlights of the mouse's surface (passes 144 and 632 at seeds 2, 5, 11-13) measured sharpness
    // 0.19-0.21 and peak ratio 1.65-2.0; true elongated regions under 0.23 (dents cut by the frame or seen
    // obliquely) peaked at 1.47 at most (seeds 1-5, 7, 11-13).
    p.maxPeakRatioBlunt = 1.6;
    p.bluntEdgeSharpness = 0.23;
  }
  if (preset == DetectorPreset::kBrightFieldPitting) {
    // Chosen by a sweep on BSData's 70 labelled images (no held-out split; see `bench detection`): pits are
    // dark, 5-200 px across, on a bright surface whose grooves and reflections vary over ~100 px. Long dark
    // marks along the grooves and large shading regions are not pitting, so this recipe reports pits and
    // "other" only. The paper's Canny pipeline was swept the same way (s in 30..1000, Canny 50/150 and
    // 100/300): s = 30 with 50/150 scored best.
    p.polarity = DefectPolarity::kDark;
    p.gaussianKernel = 5;
    p.cellSize = 16;
    p.backgroundCells = 9;
    p.noiseK = 6.0;
    p.minContrast = 50.0;
    p.closingRadius = 2;
    p.mergeDistancePx = 10.0;
    p.scratchElongation = 3.5;
    p.maxAreaPx = 3000.0;
    p.reportScratches = false;
    p.minAreaPx = 40.0;
    // A pit is a breakout with a sharp rim; the grooves' reflections and soiling shade smoothly. 0.06 drops
    // 27 of 314 false positives on BSData and no true pit (higher limits start losing pits).
    p.minEdgeSharpness = 0.06;
    if (strategy == DetectorStrategy::kPaper) {
      // The paper's pipeline as published: only s; no class or size filter.
      p.minAreaPx = 30.0;
      p.maxAreaPx = 0.0;
      p.reportScratches = true;
    }
  }
  return p;
}

Result<void> validateParams(const DetectorParams& p) {
  auto bad = [](const std::string& what) {
    return Error(ErrorCode::kInvalidArgument, "detector parameter " + what);
  };
  if (p.gaussianKernel < 1 || p.gaussianKernel > 31 || p.gaussianKernel % 2 == 0)
    return bad("gaussianKernel must be odd and in [1, 31]");
  if (!(p.gaussianSigma >= 0.0)) return bad("gaussianSigma must be >= 0");
  if (!(p.minAreaPx >= 0.0)) return bad("minAreaPx (s) must be >= 0");
  if (p.mono16Shift < 0 || p.mono16Shift > 8) return bad("mono16Shift must be in [0, 8]");
  if (!(p.cannyLow >= 0.0) || !(p.cannyHigh >= p.cannyLow))
    return bad("cannyLow/cannyHigh need 0 <= low <= high");
  if (p.cellSize < 4 || p.cellSize > 256) return bad("cellSize must be in [4, 256]");
  if (p.backgroundCells < 3 || p.backgroundCells > 255 || p.backgroundCells % 2 == 0)
    return bad("backgroundCells must be odd and in [3, 255]");
  if (!(p.noiseK >= 0.0)) return bad("noiseK must be >= 0");
  if (!(p.minContrast >= 0.0 && p.minContrast <= 255.0)) return bad("minContrast must be in [0, 255]");
  if (p.closingRadius < 0 || p.closingRadius > 15) return bad("closingRadius must be in [0, 15]");
  if (p.backgroundOpeningCells < 0 || p.backgroundOpeningCells > 64)
    return bad("backgroundOpeningCells must be in [0, 64]");
  if (!(p.mergeRelative >= 0.0 && p.mergeRelative <= 10.0)) return bad("mergeRelative must be in [0, 10]");
  if (!(p.mergeCurveTurnDeg >= 0.0 && p.mergeCurveTurnDeg <= 45.0))
    return bad("mergeCurveTurnDeg must be in [0, 45] degrees (0 = off)");
  if (!(p.mergeDashMinElongation == 0.0 ||
        (p.mergeDashMinElongation >= 1.0 && p.mergeDashMinElongation <= 100.0)))
    return bad("mergeDashMinElongation must be 0 (off) or in [1, 100]");
  if (p.splitBlobRadiusPx < 0 || p.splitBlobRadiusPx > 256)
    return bad("splitBlobRadiusPx must be in [0, 256] px (0 = off)");
  if (!(p.splitBrightStrokeGrey >= 0.0 && p.splitBrightStrokeGrey <= 255.0))
    return bad("splitBrightStrokeGrey must be in [0, 255] grey levels (0 = off)");
  if (!(p.mergeRadialSpreadRatio >= 0.0 && p.mergeRadialSpreadRatio <= 10.0))
    return bad("mergeRadialSpreadRatio must be in [0, 10]");
  if (!(p.splitBrightStrokeSharpness >= 0.0 && p.splitBrightStrokeSharpness <= 10.0))
    return bad("splitBrightStrokeSharpness must be in [0, 10]");
  if (p.splitDentOnShading && p.splitBlobRadiusPx == 0)
    return bad("splitDentOnShading needs splitBlobRadiusPx (the smallest dent's radius)");
  if (p.splitBrightStrokeGrey > 0.0 && p.splitBlobRadiusPx == 0)
    return bad("splitBrightStrokeGrey needs splitBlobRadiusPx (the stroke's width limit)");
  if (!(p.mergeSolidApartRatio >= 0.0 && p.mergeSolidApartRatio <= 1.0))
    return bad("mergeSolidApartRatio must be in [0, 1] (0 = off)");
  if (!(p.mergeMaxScratchAngleDeg >= 0.0 && p.mergeMaxScratchAngleDeg <= 90.0))
    return bad("mergeMaxScratchAngleDeg must be in [0, 90] degrees (0 = off)");
  if (p.dustMaxExtentPx < 0) return bad("dustMaxExtentPx must be >= 0");
  if (!(p.minEdgeStep >= 0.0 && p.minEdgeStep <= 255.0)) return bad("minEdgeStep must be in [0, 255]");
  if (!(p.minEdgeStepCut >= 0.0 && p.minEdgeStepCut <= 255.0))
    return bad("minEdgeStepCut must be in [0, 255] grey levels (0 = off)");
  if (!(p.minEdgeSharpness >= 0.0 && p.minEdgeSharpness <= 10.0))
    return bad("minEdgeSharpness must be in [0, 10]");
  if (!(p.minEdgeSharpnessElongated >= 0.0 && p.minEdgeSharpnessElongated <= 10.0))
    return bad("minEdgeSharpnessElongated must be in [0, 10]");
  if (!(p.minEdgeSharpnessCut >= 0.0 && p.minEdgeSharpnessCut <= 10.0))
    return bad("minEdgeSharpnessCut must be in [0, 10]");
  if (std::isnan(p.mergeDistancePx)) return bad("mergeDistancePx must be a number");
  if (!(p.splitMinAngleDeg == 0.0 || (p.splitMinAngleDeg >= 5.0 && p.splitMinAngleDeg <= 90.0)))
    return bad("splitMinAngleDeg must be 0 (off) or in [5, 90] degrees");
  if (!(p.maxPeakRatio == 0.0 || (p.maxPeakRatio >= 1.0 && p.maxPeakRatio <= 100.0)))
    return bad("maxPeakRatio must be 0 (off) or in [1, 100]");
  if (!(p.maxPeakRatioAcross == 0.0 || (p.maxPeakRatioAcross >= 1.0 && p.maxPeakRatioAcross <= 100.0)))
    return bad("maxPeakRatioAcross must be 0 (off) or in [1, 100]");
  if (!(p.maxPeakRatioBlunt == 0.0 || (p.maxPeakRatioBlunt >= 1.0 && p.maxPeakRatioBlunt <= 100.0)))
    return bad("maxPeakRatioBlunt must be 0 (off) or in [1, 100]");
  if (!(p.thinLineMinLengthPx >= 0.0 && p.thinLineMinLengthPx <= 100000.0))
    return bad("thinLineMinLengthPx must be in [0, 100000] px (0 = off)");
  if (!(p.bluntEdgeSharpness >= 0.0 && p.bluntEdgeSharpness <= 10.0))
    return bad("bluntEdgeSharpness must be in [0, 10]");
  if (!(p.minPeakEdgeSharpness >= 0.0 && p.minPeakEdgeSharpness <= 10.0))
    return bad("minPeakEdgeSharpness must be in [0, 10]");
  if (!(p.scratchElongation >= 1.0)) return bad("scratchElongation must be >= 1");
  if (!(p.pitSolidity >= 0.0 && p.pitSolidity <= 1.0)) return bad("pitSolidity must be in [0, 1]");
  if (!(p.dustMinAreaPx >= 0.0)) return bad("dustMinAreaPx must be >= 0");
  if (!(p.maxAreaPx >= 0.0)) return bad("maxAreaPx must be >= 0 (0 = no limit)");
  if (!(p.minScore >= 0.0 && p.minScore <= 1.0)) return bad("minScore must be in [0, 1]");
  return {};
}

namespace {

// The standard deviation is stored in 8 bits with this many steps per grey level (range 0..63.75).
constexpr double kStdScale = 4.0;

// Per-thread scratch buffers, grown to the largest window seen and reused: fresh multi-megabyte allocations
// cost more in page faults than the filters themselves (measured: ~3x slower per frame). Bounded by the
// largest window a thread processes; freed at thread exit.
struct Workspace {
  cv::Mat src8, smooth, mask, hiRows, loRows, edges, thinMask;
};
Workspace& workspace() {
  thread_local Workspace ws;
  return ws;
}

// A rows x cols header on `buf`, reallocating only when it is too small. The header stands alone, not as a
// region of `buf`: OpenCV's filters read the pixels beyond a region's edges where its parent has them, and
// the rows below a shorter window hold an earlier window's data (a window's last rows then came out
// differently from the whole image's).
cv::Mat scratch(cv::Mat& buf, int rows, int cols, int type) {
  if (buf.empty() || buf.rows < rows || buf.cols != cols || buf.type() != type)
    buf.create(std::max(rows, buf.cols == cols && buf.type() == type ? buf.rows : 0), cols, type);
  return cv::Mat(rows, cols, type, buf.data, buf.step[0]);
}

// findContours copies its whole input; on a sparse mask, run it only on bands of rows that hold pixels.
// Bands are separated by empty rows, so every outer contour lies inside one band and is traced identically.
void bandedContours(const cv::Mat& binary, std::vector<std::vector<cv::Point>>& contours, int mode) {
  contours.clear();
  const int h = binary.rows, w = binary.cols;
  std::vector<std::vector<cv::Point>> part;
  int y = 0;
  auto rowEmpty = [&](int r) {
    const std::uint8_t* p = binary.ptr<std::uint8_t>(r);
    std::uint8_t any = 0;
    for (int x = 0; x < w; ++x) any |= p[x];
    return any == 0;
  };
  while (y < h) {
    while (y < h && rowEmpty(y)) ++y;
    if (y >= h) break;
    int y1 = y;
    while (y1 < h && !rowEmpty(y1)) ++y1;
    cv::findContours(binary.rowRange(y, y1), part, mode, cv::CHAIN_APPROX_SIMPLE, cv::Point(0, y));
    for (auto& c : part) contours.push_back(std::move(c));
    y = y1;
  }
}

cv::Mat wrap(const ImageView& v) {
  const int type = v.format == PixelFormat::kMono8 ? CV_8UC1 : CV_16UC1;
  return cv::Mat(v.height, v.width, type, const_cast<std::uint8_t*>(v.data), v.strideBytes);
}

// 8-bit working copy (a header only for Mono8).
cv::Mat to8bit(const cv::Mat& src, int shift) {
  if (src.depth() == CV_8U) return src;
  cv::Mat out = scratch(workspace().src8, src.rows, src.cols, CV_8U);
  src.convertTo(out, CV_8U, 1.0 / static_cast<double>(1 << shift));
  return out;
}

cv::Mat smoothed(const cv::Mat& src8, const DetectorParams& p) {
  if (p.gaussianKernel <= 1) return src8;
  cv::Mat out = scratch(workspace().smooth, src8.rows, src8.cols, CV_8U);
  cv::GaussianBlur(src8, out, cv::Size(p.gaussianKernel, p.gaussianKernel), p.gaussianSigma, p.gaussianSigma,
                   cv::BORDER_REFLECT_101);
  return out;
}

PixelBox toBox(const cv::Rect& r, int dy) {
  return PixelBox{r.x, r.y + dy, r.width, r.height};
}

// The filled outline of contour `i` (window coordinates) drawn into a zero image covering `roi`.
cv::Mat drawFilled(const std::vector<std::vector<cv::Point>>& contours, int i, const cv::Rect& roi) {
  cv::Mat filled = cv::Mat::zeros(roi.size(), CV_8U);
  cv::drawContours(filled, contours, i, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX,
                   cv::Point(-roi.x, -roi.y));
  return filled;
}

// Fills the grey-level statistics of the pixels of `region` (a mask covering `rect`) into `d`; returns the
// pixel count. A degenerate contour (a line of pixels) fills nothing: its own pixels are used instead.
double regionStats(const std::vector<std::vector<cv::Point>>& contours, int i, const cv::Rect& rect,
                   const cv::Mat& src, cv::Mat& region, Detection& d, const cv::Mat& smooth8,
                   double* smoothMean, double* smoothMin, double* smoothMax) {
  // smoothMin / smoothMax: the 5th / 95th percentile of the smoothed grey level over the region.
  const int count = cv::countNonZero(region);
  if (count == 0) {
    region.setTo(0);
    cv::drawContours(region, contours, i, cv::Scalar(255), 1, cv::LINE_8, cv::noArray(), INT_MAX,
                     cv::Point(-rect.x, -rect.y));
  }
  double minV = 0.0, maxV = 0.0;
  cv::minMaxLoc(src(rect), &minV, &maxV, nullptr, nullptr, region);
  d.meanIntensity = cv::mean(src(rect), region)[0];
  d.maxIntensity = maxV;
  if (smoothMean) *smoothMean = cv::mean(smooth8(rect), region)[0];
  if (smoothMin || smoothMax) {
    // 5th and 95th percentiles: robust to a few bright pixels (a crossing of two scratches adds up).
    int hist[256] = {0};
    int total = 0;
    for (int y = 0; y < rect.height; ++y) {
      const std::uint8_t* m = region.ptr<std::uint8_t>(y);
      const std::uint8_t* v = smooth8.ptr<std::uint8_t>(rect.y + y) + rect.x;
      for (int x = 0; x < rect.width; ++x)
        if (m[x]) {
          ++hist[v[x]];
          ++total;
        }
    }
    auto quantile = [&](double q) {
      const int want = std::max(1, static_cast<int>(std::ceil(q * total)));
      int acc = 0;
      for (int g = 0; g < 256; ++g)
        if ((acc += hist[g]) >= want) return static_cast<double>(g);
      return 255.0;
    };
    if (smoothMin) *smoothMin = quantile(0.05);
    if (smoothMax) *smoothMax = quantile(0.95);
  }
  return count > 0 ? count : cv::countNonZero(region);
}

// The band half-width of the outline tests: edgeStep's bands and outlineGradient's 2 px + 1 px for Sobel.
constexpr int kOutlineBand = 3;

// Mean of the smoothed image in a band `kOutlineBand` px wide just inside a region's outline minus the mean
// in a band just outside it: a defect's edge is a step (scratch walls, a dent's rim), shading that merely
// crosses the threshold has a step of only its gradient times the band width. `filled` is the region's
// filled outline over `roi`, which extends the region's box by kOutlineBand px (clipped to the image).
double edgeStep(const cv::Mat& filled, const cv::Rect& roi, const cv::Mat& smooth8) {
  constexpr int b = kOutlineBand;
  const cv::Mat se = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * b + 1, 2 * b + 1));
  cv::Mat grown, shrunk, inner, outer;
  cv::dilate(filled, grown, se);
  cv::erode(filled, shrunk, se, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::subtract(filled, shrunk, inner);
  cv::subtract(grown, filled, outer);
  if (cv::countNonZero(inner) == 0) inner = filled;
  if (cv::countNonZero(outer) == 0) return 255.0;  // the region fills its surroundings: no edge to judge
  const cv::Mat patch = smooth8(roi);
  return cv::mean(patch, inner)[0] - cv::mean(patch, outer)[0];
}

// The 90th percentile of the gradient magnitude (Sobel, grey levels per pixel) of the smoothed image within
// 2 px of a region's outline: how steep the region's edge is at its steepest parts (an arc of a dent may be
// sharp on its rim side only, so not the mean). `filled` / `roi` as for edgeStep.
// The image's own borders are no edge of the region (a highlight cut by the frame would show its steep
// flank there): band pixels within 3 px of the left / right border, and of the top / bottom when the window
// holds the image's first / last row, are left out, and so are those `exclude` (over `roi`) marks.
double outlineGradient(const cv::Mat& filled, const cv::Rect& roi, const cv::Mat& smooth8, bool imageTop,
                       bool imageBottom, const cv::Mat* exclude = nullptr) {
  const cv::Mat se = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5));
  cv::Mat grown, shrunk, band;
  cv::dilate(filled, grown, se);
  cv::erode(filled, shrunk, se, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::subtract(grown, shrunk, band);
  cv::Mat gx, gy;
  cv::Sobel(smooth8(roi), gx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth8(roi), gy, CV_32F, 0, 1, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
  std::vector<float> g;
  const int W = smooth8.cols, H = smooth8.rows;
  for (int y = 0; y < roi.height; ++y) {
    const int gy0 = roi.y + y;
    if ((imageTop && gy0 < 3) || (imageBottom && gy0 >= H - 3)) continue;
    const std::uint8_t* m = band.ptr<std::uint8_t>(y);
    const std::uint8_t* e = exclude ? exclude->ptr<std::uint8_t>(y) : nullptr;
    const float* a = gx.ptr<float>(y);
    const float* c = gy.ptr<float>(y);
    for (int x = 0; x < roi.width; ++x) {
      const int gx0 = roi.x + x;
      if (m[x] && !(e && e[x]) && gx0 >= 3 && gx0 < W - 3) g.push_back(std::sqrt(a[x] * a[x] + c[x] * c[x]));
    }
  }
  if (g.empty()) return 0.0;
  const size_t k = (g.size() * 9) / 10;
  std::nth_element(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(k), g.end());
  return g[k];
}

// The peak ratio of an elongated region across its length: the region is cut into slices along its long
// axis (each as long as the region is wide, so a slice holds whole cross-sections), and in each slice the
// 95th percentile of the smoothed grey level above the local background is divided by its mean; the median
// over the slices is returned (0 when no slice holds enough pixels). A scratch whose brightness fades along
// its length is peaked along it but flat across every slice; a glint's lobe peaks across it as well.
// `region` covers `rect` (window coordinates); the background is the cell value under each pixel.
double acrossPeakRatio(const cv::Mat& region, const cv::Rect& rect, const cv::Mat& smooth8,
                       const cv::Mat& bg8, int f, int windowY0, const Detection& d, bool bright) {
  const Detection::OrientedBox& o = d.orientedBox;
  const double slice = std::max(4.0, o.width + 1.0);
  const int bins = std::max(1, static_cast<int>(std::ceil((o.length + 1.0) / slice)));
  const double ca = std::cos(o.angle), sa = std::sin(o.angle);
  std::vector<std::vector<float>> vals(static_cast<size_t>(bins));
  for (int y = 0; y < rect.height; ++y) {
    const std::uint8_t* m = region.ptr<std::uint8_t>(y);
    const std::uint8_t* v = smooth8.ptr<std::uint8_t>(rect.y + y) + rect.x;
    const int cy = std::min((rect.y + y) / f, bg8.rows - 1);
    const std::uint8_t* b = bg8.ptr<std::uint8_t>(cy);
    for (int x = 0; x < rect.width; ++x) {
      if (!m[x]) continue;
      const int cx = std::min((rect.x + x) / f, bg8.cols - 1);
      const double t =
          (rect.x + x - o.cx) * ca + (rect.y + y + windowY0 - o.cy) * sa + 0.5 * (o.length + 1.0);
      const int k = std::clamp(static_cast<int>(t / slice), 0, bins - 1);
      const float above = static_cast<float>(v[x]) - static_cast<float>(b[cx]);
      vals[k].push_back(bright ? above : -above);
    }
  }
  std::vector<double> ratios;
  for (std::vector<float>& s : vals) {
    if (s.size() < 8) continue;
    double sum = 0.0;
    for (float a : s) sum += a;
    const double mean = sum / static_cast<double>(s.size());
    const size_t q = std::min(s.size() - 1, static_cast<size_t>(std::ceil(0.95 * s.size())) - 1);
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(q), s.end());
    ratios.push_back(s[q] / std::max(1.0, mean));
  }
  if (ratios.empty()) return 0.0;
  std::nth_element(ratios.begin(), ratios.begin() + static_cast<std::ptrdiff_t>(ratios.size() / 2),
                   ratios.end());
  return ratios[ratios.size() / 2];
}

// The minimum-area rectangle of `pts` (whole-image pixel centres) into d.orientedBox and d.elongation.
void setOrientation(Detection& d, const std::vector<cv::Point>& pts) {
  if (pts.empty()) return;
  const cv::RotatedRect rr = cv::minAreaRect(pts);
  const bool alongWidth = rr.size.width >= rr.size.height;
  Detection::OrientedBox& o = d.orientedBox;
  o.cx = rr.center.x;
  o.cy = rr.center.y;
  o.length = std::max(rr.size.width, rr.size.height);
  o.width = std::min(rr.size.width, rr.size.height);
  o.angle = (alongWidth ? rr.angle : rr.angle + 90.0) * CV_PI / 180.0;
  // Contour points are pixel centres: a one-pixel-wide line has a zero-width rectangle, hence the +1.
  d.elongation = (o.length + 1.0) / (o.width + 1.0);
}

std::vector<PixelPoint> toPoints(const std::vector<cv::Point>& c, int dy) {
  std::vector<PixelPoint> out;
  out.reserve(c.size());
  for (const auto& p : c) out.push_back(PixelPoint{p.x, p.y + dy});
  return out;
}

std::vector<cv::Point> cvPoints(const std::vector<PixelPoint>& c) {
  std::vector<cv::Point> out;
  out.reserve(c.size());
  for (const auto& p : c) out.emplace_back(p.x, p.y);
  return out;
}

// ---- the paper --------------------------------------------------------------------------------------------

std::vector<Detection> paperRegions(const cv::Mat& src, int windowY0, int imageHeight, int ownY0, int ownY1,
                                    const DetectorParams& p) {
  const cv::Mat src8 = to8bit(src, p.mono16Shift);
  const cv::Mat smooth = smoothed(src8, p);
  cv::Mat edges = scratch(workspace().edges, smooth.rows, smooth.cols, CV_8U);
  cv::Canny(smooth, edges, p.cannyLow, p.cannyHigh, 3, p.cannyL2Gradient);
  std::vector<std::vector<cv::Point>> contours;
  bandedContours(edges, contours, p.externalContoursOnly ? cv::RETR_EXTERNAL : cv::RETR_LIST);
  const int ctx = detail::contextRows(p);
  const bool windowEndsEarly = windowY0 + src.rows < imageHeight;
  std::vector<Detection> out;
  for (int i = 0; i < static_cast<int>(contours.size()); ++i) {
    const cv::Rect rect = cv::boundingRect(contours[i]);
    const int top = rect.y + windowY0;
    if (top < ownY0 || top >= ownY1) continue;
    const double area = cv::contourArea(contours[i]);
    if (area < p.minAreaPx) continue;
    Detection d;
    d.box = toBox(rect, windowY0);
    d.areaPx = area;
    cv::Mat region = drawFilled(contours, i, rect);
    regionStats(contours, i, rect, src, region, d, smooth, nullptr, nullptr, nullptr);
    d.contour = toPoints(contours[i], windowY0);
    setOrientation(d, cvPoints(d.contour));
    d.clipped = windowEndsEarly && rect.y + rect.height > src.rows - ctx;
    out.push_back(std::move(d));
  }
  return out;
}

// ---- the default ------------------------------------------------------------------------------------------

// Cell means and standard deviations of `img` over a grid of f x f cells anchored at the window's first row.
void cellStats(const cv::Mat& img, int f, cv::Mat& mean8, cv::Mat& std8) {
  const int w = img.cols, h = img.rows;
  const int ncx = (w + f - 1) / f, ncy = (h + f - 1) / f;
  mean8.create(ncy, ncx, CV_8U);
  std8.create(ncy, ncx, CV_8U);
  std::vector<std::uint32_t> colSum(static_cast<size_t>(w)), colSq(static_cast<size_t>(w));
  for (int cy = 0; cy < ncy; ++cy) {
    const int y0 = cy * f, y1 = std::min(h, y0 + f);
    std::fill(colSum.begin(), colSum.end(), 0u);
    std::fill(colSq.begin(), colSq.end(), 0u);
    for (int y = y0; y < y1; ++y) {
      const std::uint8_t* r = img.ptr<std::uint8_t>(y);
      std::uint32_t* s = colSum.data();
      std::uint32_t* q = colSq.data();
      for (int x = 0; x < w; ++x) {
        const std::uint32_t v = r[x];
        s[x] += v;
        q[x] += v * v;
      }
    }
    std::uint8_t* m = mean8.ptr<std::uint8_t>(cy);
    std::uint8_t* sd = std8.ptr<std::uint8_t>(cy);
    for (int cx = 0; cx < ncx; ++cx) {
      const int x0 = cx * f, x1 = std::min(w, x0 + f);
      std::uint64_t S = 0, Q = 0;
      for (int x = x0; x < x1; ++x) {
        S += colSum[x];
        Q += colSq[x];
      }
      const double n = static_cast<double>(x1 - x0) * (y1 - y0);
      const double mu = static_cast<double>(S) / n;
      const double var = std::max(0.0, static_cast<double>(Q) / n - mu * mu);
      m[cx] = cv::saturate_cast<std::uint8_t>(mu);
      sd[cx] = cv::saturate_cast<std::uint8_t>(std::sqrt(var) * kStdScale);
    }
  }
}

// Interpolation between cell centres along one axis, in global coordinates so that every window computes the
// same weights as the whole image does.
struct Lerp {
  int i0 = 0;
  float w = 0.0f;
};

// The image's last cell may be partial (a frame of 2900 lines ends with a 4-line cell): its statistics
// describe its own rows, so its centre is the middle of those rows, not of a full cell. Placing it a full
// cell's half-width further out would stretch the last interpolation interval, and on a frame's last lines
// (where shading rises towards a pass's end) the threshold would lag the background and a streak of shading
// would cross it.
Lerp cellLerp(int globalPos, int f, int cellsGlobal, int sizeGlobal) {
  const double c = (globalPos + 0.5) / f - 0.5;
  Lerp l;
  l.i0 = static_cast<int>(std::floor(c));
  l.w = static_cast<float>(c - l.i0);
  if (l.i0 < 0) {
    l.i0 = 0;
    l.w = 0.0f;
  } else if (l.i0 >= cellsGlobal - 1) {
    l.i0 = cellsGlobal - 1;
    l.w = 0.0f;
  }
  const int lastRows = sizeGlobal - (cellsGlobal - 1) * f;
  if (cellsGlobal >= 2 && lastRows < f && l.i0 >= cellsGlobal - 2) {
    // Centres in pixel coordinates: the second-to-last full cell's and the partial last cell's.
    const double c0 = (cellsGlobal - 2) * f + 0.5 * f - 0.5;
    const double c1 = (cellsGlobal - 1) * f + 0.5 * lastRows - 0.5;
    const double t = (globalPos - c0) / (c1 - c0);
    l.i0 = t >= 1.0 ? cellsGlobal - 1 : cellsGlobal - 2;
    l.w = t >= 1.0 ? 0.0f : static_cast<float>(std::max(0.0, t));
  }
  return l;
}

// Grey opening (or closing) of a cell grid with a square of 2r + 1 cells. Beyond the image's edges the grid
// continues by point reflection (2 f(edge) - f(inside)), which extends a ramp as a ramp: shading that rises
// towards an edge (a specular lobe at the field's border) stays background, where a plain opening would clip
// its top and report it. Window edges inside the image (streaming) replicate: they lie in the inexact margin.
void openGrid(cv::Mat& grid8, int r, int op, bool padTop, bool padBottom) {
  cv::Mat g;
  grid8.convertTo(g, CV_32F);
  const int rows = g.rows, cols = g.cols;
  // Rows first (into a column-padded copy), then columns of the result.
  cv::Mat tall(rows + 2 * r, cols, CV_32F);
  for (int y = 0; y < tall.rows; ++y) {
    const int sy = y - r;
    float* dst = tall.ptr<float>(y);
    if (sy >= 0 && sy < rows) {
      std::memcpy(dst, g.ptr<float>(sy), sizeof(float) * static_cast<size_t>(cols));
      continue;
    }
    const bool above = sy < 0;
    const int ey = above ? 0 : rows - 1;
    const float* edge = g.ptr<float>(ey);
    if (above ? !padTop : !padBottom) {
      std::memcpy(dst, edge, sizeof(float) * static_cast<size_t>(cols));
      continue;
    }
    const int my = above ? std::min(-sy, rows - 1) : std::max(2 * (rows - 1) - sy, 0);
    const float* mirror = g.ptr<float>(my);
    for (int x = 0; x < cols; ++x) dst[x] = 2.0f * edge[x] - mirror[x];
  }
  cv::Mat padded(tall.rows, cols + 2 * r, CV_32F);
  for (int y = 0; y < tall.rows; ++y) {
    const float* src = tall.ptr<float>(y);
    float* dst = padded.ptr<float>(y);
    for (int x = 0; x < padded.cols; ++x) {
      const int sx = x - r;
      if (sx < 0)
        dst[x] = 2.0f * src[0] - src[std::min(-sx, cols - 1)];
      else if (sx >= cols)
        dst[x] = 2.0f * src[cols - 1] - src[std::max(2 * (cols - 1) - sx, 0)];
      else
        dst[x] = src[sx];
    }
  }
  const cv::Mat se = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1));
  // The corners beyond two reflected edges are reflected twice: a defect cut by both edges becomes a bright
  // (dark) quadrant there, which the opening's second step would spread into the image. That step ignores
  // them.
  const bool open = op == cv::MORPH_OPEN;
  cv::Mat first;
  if (open)
    cv::erode(padded, first, se);
  else
    cv::dilate(padded, first, se);
  const float ignore = open ? -FLT_MAX : FLT_MAX;
  for (int y = 0; y < first.rows; ++y) {
    if (!((y < r && padTop) || (y >= r + rows && padBottom))) continue;
    float* q = first.ptr<float>(y);
    std::fill(q, q + r, ignore);
    std::fill(q + r + cols, q + first.cols, ignore);
  }
  if (open)
    cv::dilate(first, padded, se);
  else
    cv::erode(first, padded, se);
  padded(cv::Rect(r, r, cols, rows)).convertTo(grid8, CV_8U);
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Two crossing scratches are one connected region. Finds the two straight lines (Hough voting over the
// region's pixels, each line a band about as wide as the region's strokes) that hold the region, and
// returns the pixels (region coordinates) of each, or nothing when the region is not two crossing lines:
// - the region fills less than half its minimum-area rectangle (a line or a blob fills it),
// - each line holds minAreaPx pixels, runs at least scratchElongation times its band width and is
//   continuous along its length (a band across a ring or a dent's arcs is not),
// - together they hold 95 % of the pixels within their bands (straight strokes: two chords of one curved
//   stroke leave its bulges out), at splitMinAngleDeg or more apart,
// - they cross inside at least one of them (an X or a T; a bent scratch is two lines meeting at their
//   ends, a V, and stays one), at a point of the region (tangents of one curved stroke meet off it).
// Pixels in both bands (the crossing) belong to both lines; the others to the nearer line.
// What both crossing splits start from: the region's pixels, its copy with a 1-px empty border and the band
// half-width of its strokes. Nothing when the region cannot be two strokes: it fills half its minimum-area
// rectangle or more (a line or a blob fills it), or has fewer than 2 minAreaPx pixels.
struct StrokeRegion {
  std::vector<cv::Point> pts;
  cv::Mat padded;
  cv::Mat dist;  ///< distance to the background over `padded`
  double halfWidth = 0.0;
};
std::optional<StrokeRegion> strokeRegion(const cv::Mat& region, const Detection& d, const DetectorParams& p) {
  const Detection::OrientedBox& o = d.orientedBox;
  if (d.areaPx > 0.5 * (o.length + 1.0) * (o.width + 1.0)) return std::nullopt;
  StrokeRegion out;
  cv::findNonZero(region, out.pts);
  const int n = static_cast<int>(out.pts.size());
  if (n < 2 * p.minAreaPx) return std::nullopt;
  // Band half-width: a stroke's distances to the background spread evenly up to half its width, so their
  // median is about a quarter of it (the crossing, a small part, hardly moves the median); 1.5 px slack.
  cv::copyMakeBorder(region, out.padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::distanceTransform(out.padded, out.dist, cv::DIST_L2, 3);
  const cv::Mat& dist = out.dist;
  std::vector<float> dv(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) dv[k] = dist.at<float>(out.pts[k].y + 1, out.pts[k].x + 1);
  std::nth_element(dv.begin(), dv.begin() + n / 2, dv.end());
  out.halfWidth = 2.0 * dv[static_cast<size_t>(n / 2)] + 1.5;
  return out;
}

std::vector<std::vector<cv::Point>> splitCrossingLines(const cv::Mat& region, const Detection& d,
                                                       const DetectorParams& p) {
  auto stroke = strokeRegion(region, d, p);
  if (!stroke) return {};
  const std::vector<cv::Point>& pts = stroke->pts;
  const int n = static_cast<int>(pts.size());
  const double hw = stroke->halfWidth;
  const int R = static_cast<int>(std::ceil(std::hypot(region.cols, region.rows))) + 2;
  const int win = std::max(1, static_cast<int>(std::lround(2.0 * hw)));
  struct Line {
    double theta = 0.0, rho = 0.0, c = 1.0, s = 0.0;
    int votes = 0;
  };
  std::vector<int> hist(static_cast<size_t>(2 * R + 2));
  auto strongest = [&](const std::vector<cv::Point>& q, const Line* other, double minSep) {
    Line best;
    for (int a = 0; a < 180; ++a) {
      const double th = a * CV_PI / 180.0;
      if (other) {
        double sep = std::abs(th - other->theta);
        sep = std::min(sep, CV_PI - sep);
        if (sep < minSep) continue;
      }
      const double c = std::cos(th), sn = std::sin(th);
      std::fill(hist.begin(), hist.end(), 0);
      for (const cv::Point& pt : q) ++hist[static_cast<size_t>(std::floor(pt.x * c + pt.y * sn) + R)];
      int sum = 0;
      for (int b = 0; b < static_cast<int>(hist.size()); ++b) {
        sum += hist[b];
        if (b >= win) sum -= hist[b - win];
        if (sum > best.votes) best = Line{th, b + 1 - 0.5 * win - R, c, sn, sum};
      }
    }
    // The window may lean towards the other stroke's pixels: centre it on the bins of this stroke (those
    // holding at least half the fullest bin's count).
    std::fill(hist.begin(), hist.end(), 0);
    for (const cv::Point& pt : q) ++hist[static_cast<size_t>(std::floor(pt.x * best.c + pt.y * best.s) + R)];
    const int b0 = std::max(0, static_cast<int>(std::floor(best.rho - 0.5 * win)) + R);
    const int b1 =
        std::min(static_cast<int>(hist.size()) - 1, static_cast<int>(std::ceil(best.rho + 0.5 * win)) + R);
    int peak = 0;
    for (int b = b0; b <= b1; ++b) peak = std::max(peak, hist[b]);
    double wsum = 0.0, rsum = 0.0;
    for (int b = b0; b <= b1; ++b)
      if (2 * hist[b] >= peak) {
        wsum += hist[b];
        rsum += hist[b] * (b - R + 0.5);
      }
    if (wsum > 0.0) best.rho = rsum / wsum;
    return best;
  };
  auto distTo = [](const Line& l, const cv::Point& pt) { return std::abs(pt.x * l.c + pt.y * l.s - l.rho); };
  const Line l1 = strongest(pts, nullptr, 0.0);
  std::vector<cv::Point> rest;
  for (const cv::Point& pt : pts)
    if (distTo(l1, pt) > hw) rest.push_back(pt);
  if (static_cast<double>(rest.size()) < p.minAreaPx) return {};
  const Line l2 = strongest(rest, &l1, p.splitMinAngleDeg * CV_PI / 180.0);
  if (static_cast<double>(l2.votes) < p.minAreaPx) return {};
  int covered = 0;
  for (const cv::Point& pt : pts) covered += std::min(distTo(l1, pt), distTo(l2, pt)) <= hw;
  if (covered < 0.95 * n) return {};
  // Extent along each line (t: the coordinate along its direction) and continuity in 2 px steps.
  struct Extent {
    double t0 = 1e30, t1 = -1e30;
    int count = 0;
  };
  auto along = [](const Line& l, double x, double y) { return -x * l.s + y * l.c; };
  const Line* lines[2] = {&l1, &l2};
  Extent ext[2];
  for (int k = 0; k < 2; ++k) {
    const Line& l = *lines[k];
    std::vector<double> ts;
    for (const cv::Point& pt : pts)
      if (distTo(l, pt) <= hw) ts.push_back(along(l, pt.x, pt.y));
    if (static_cast<double>(ts.size()) < p.minAreaPx) return {};
    Extent& e = ext[k];
    for (double t : ts) {
      e.t0 = std::min(e.t0, t);
      e.t1 = std::max(e.t1, t);
    }
    e.count = static_cast<int>(ts.size());
    if (e.t1 - e.t0 < p.scratchElongation * 2.0 * hw) return {};
    const int bins = static_cast<int>((e.t1 - e.t0) / 2.0) + 1;
    std::vector<char> used(static_cast<size_t>(bins), 0);
    for (double t : ts) used[std::min(bins - 1, static_cast<int>((t - e.t0) / 2.0))] = 1;
    if (std::count(used.begin(), used.end(), 1) < 0.8 * bins) return {};
  }
  // Where they cross, in each line's own coordinate: inside one of them by two band widths, measured on the
  // pixels only that line holds (a bend at a small angle stays within both bands beyond the bend).
  const double det = l1.c * l2.s - l1.s * l2.c;
  if (std::abs(det) < 1e-6) return {};
  const double X = (l1.rho * l2.s - l2.rho * l1.s) / det, Y = (l1.c * l2.rho - l2.c * l1.rho) / det;
  bool inside = false;
  for (int k = 0; k < 2; ++k) {
    const Line &l = *lines[k], &other = *lines[1 - k];
    const double t = along(l, X, Y);
    bool before = false, after = false;
    for (const cv::Point& pt : pts) {
      if (distTo(l, pt) > hw || distTo(other, pt) <= hw) continue;
      const double tp = along(l, pt.x, pt.y);
      before = before || tp <= t - 2.0 * hw;
      after = after || tp >= t + 2.0 * hw;
    }
    inside = inside || (before && after);
  }
  if (!inside) return {};
  // And on the region: two tangents of one curved stroke meet off it, on its convex side.
  double nearest = 1e30;
  for (const cv::Point& pt : pts) nearest = std::min(nearest, std::hypot(pt.x - X, pt.y - Y));
  if (nearest > 1.5) return {};
  std::vector<std::vector<cv::Point>> out(2);
  for (const cv::Point& pt : pts) {
    const double d1 = distTo(l1, pt), d2 = distTo(l2, pt);
    if (d1 <= hw || d1 <= d2) out[0].push_back(pt);
    if (d2 <= hw || d2 < d1) out[1].push_back(pt);
  }
  return out;
}

// Zhang-Suen thinning of a binary mask (255 = set) in place: a one-pixel-wide, 8-connected centre line.
// The mask's outermost rows and columns must be clear.
void thinMask(cv::Mat& m) {
  cv::Mat b;
  cv::threshold(m, b, 0, 1, cv::THRESH_BINARY);
  std::vector<cv::Point> drop;
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      drop.clear();
      for (int y = 1; y < b.rows - 1; ++y) {
        const std::uint8_t* up = b.ptr<std::uint8_t>(y - 1);
        const std::uint8_t* r = b.ptr<std::uint8_t>(y);
        const std::uint8_t* dn = b.ptr<std::uint8_t>(y + 1);
        for (int x = 1; x < b.cols - 1; ++x) {
          if (!r[x]) continue;
          // Neighbours clockwise from north: p2 .. p9.
          const int q[8] = {up[x], up[x + 1], r[x + 1], dn[x + 1], dn[x], dn[x - 1], r[x - 1], up[x - 1]};
          const int n = q[0] + q[1] + q[2] + q[3] + q[4] + q[5] + q[6] + q[7];
          if (n < 2 || n > 6) continue;
          int a = 0;
          for (int k = 0; k < 8; ++k) a += q[k] == 0 && q[(k + 1) % 8] == 1;
          if (a != 1) continue;
          if (pass == 0 ? (q[0] * q[2] * q[4] == 0 && q[2] * q[4] * q[6] == 0)
                        : (q[0] * q[2] * q[6] == 0 && q[0] * q[4] * q[6] == 0))
            drop.emplace_back(x, y);
        }
      }
      for (const cv::Point& pt : drop) b.at<std::uint8_t>(pt) = 0;
      changed = changed || !drop.empty();
    }
  }
  m = b * 255;
}

// Two crossing scratches are one connected region; curved or wide strokes defeat straight-line voting. This
// reads the region's centre line instead: the skeleton (thinning) is a graph of branches between end points
// and junctions. Branches shorter than three stroke half-widths that end freely are spurs (a wide stroke's
// ends and bulges) and are dropped; junctions joined by a branch shorter than two band widths are one
// crossing (wide strokes crossing at a shallow angle thin into two forks). The region is split when exactly
// one crossing remains, every other node is a free end (no loop: a dent's ring is one), and its arms pair up
// by direction continuity (each pair bends by at most kMaxBendDeg through the crossing; a T's third arm is
// a line on its own) into two lines at least splitMinAngleDeg apart, each at least scratchElongation band
// widths long. A bent scratch has no junction and stays one. Arm directions are read between two and six
// half-widths from the crossing (the skeleton bends towards a junction within about a half-width), so a
// curved stroke is followed by its local tangent. Each pixel goes to the line whose centre line is nearer;
// pixels within a band half-width of both (the crossing) belong to both.
constexpr double kMaxBendDeg = 35.0;
// A stroke whose own half-width is below this fraction of the other's is a thinner scratch.
constexpr double kThinnerStroke = 0.6;

// The band half-width of one stroke of a region, read along its centre line (skeleton pixels `path`, in the
// coordinates of `dist`): twice the median distance to the background plus 1.5 px, as strokeRegion() does
// over all pixels, but never more than the region's `hw`. A thin scratch that meets a wide one is judged by
// its own width: its stub is a line of its own, not a spur of the wide stroke (whose end forks and bulges
// lie inside the wide stroke and read its width).
double ownHalfWidth(const std::vector<cv::Point>& path, const cv::Mat& dist, double hw) {
  if (path.empty()) return hw;
  std::vector<float> dv;
  dv.reserve(path.size());
  for (const cv::Point& q : path) dv.push_back(dist.at<float>(q));
  std::nth_element(dv.begin(), dv.begin() + static_cast<std::ptrdiff_t>(dv.size() / 2), dv.end());
  return std::min(hw, 2.0 * dv[dv.size() / 2] + 1.5);
}

std::vector<std::vector<cv::Point>> splitCrossingSkeleton(const cv::Mat& region, const Detection& d,
                                                          const std::array<bool, 4>& cut,
                                                          const DetectorParams& p) {
  auto stroke = strokeRegion(region, d, p);
  if (!stroke) return {};
  const std::vector<cv::Point>& pts = stroke->pts;
  const cv::Mat& padded = stroke->padded;
  const double hw = stroke->halfWidth;

  cv::Mat skel = padded.clone();
  thinMask(skel);
  const int W = skel.cols, H = skel.rows;
  static const int kDx[8] = {0, 1, 1, 1, 0, -1, -1, -1}, kDy[8] = {-1, -1, 0, 1, 1, 1, 0, -1};
  auto on = [&](int x, int y) { return x >= 0 && y >= 0 && x < W && y < H && skel.at<std::uint8_t>(y, x); };
  // Node pixels: free ends (one neighbour) and junctions (three or more 0 -> 1 transitions around it, which
  // a staircase step of a thin line does not have).
  cv::Mat kind = cv::Mat::zeros(H, W, CV_8U);  // 1 line, 2 end, 3 junction
  std::vector<cv::Point> skelPts;
  for (int y = 1; y < H - 1; ++y)
    for (int x = 1; x < W - 1; ++x) {
      if (!on(x, y)) continue;
      skelPts.emplace_back(x, y);
      int nb = 0, trans = 0;
      for (int k = 0; k < 8; ++k) {
        nb += on(x + kDx[k], y + kDy[k]);
        trans += !on(x + kDx[k], y + kDy[k]) && on(x + kDx[(k + 1) % 8], y + kDy[(k + 1) % 8]);
      }
      kind.at<std::uint8_t>(y, x) = nb <= 1 ? 2 : trans >= 3 ? 3 : 1;
    }
  if (skelPts.size() < 8) return {};
  // Junction pixels that touch are one junction; every node gets an id.
  cv::Mat junction = kind == 3, labels;
  const int nJ = cv::connectedComponents(junction, labels, 8, CV_32S) - 1;
  if (nJ < 1) return {};
  cv::Mat nodeId(H, W, CV_32S, cv::Scalar(-1));
  int nodes = nJ;
  for (const cv::Point& q : skelPts) {
    const std::uint8_t k = kind.at<std::uint8_t>(q);
    if (k == 3) nodeId.at<int>(q) = labels.at<int>(q) - 1;
    if (k == 2) nodeId.at<int>(q) = nodes++;
  }
  struct Branch {
    int a = -1, b = -1;
    std::vector<cv::Point> path;  // from node a's side to node b's side, node pixels excluded
  };
  std::vector<Branch> branches;
  cv::Mat visited = cv::Mat::zeros(H, W, CV_8U);
  cv::Mat owner(H, W, CV_32S, cv::Scalar(-1));  // the branch a traced pixel belongs to
  for (const cv::Point& s : skelPts) {
    const int a = nodeId.at<int>(s);
    if (a < 0) continue;
    for (int k = 0; k < 8; ++k) {
      cv::Point cur(s.x + kDx[k], s.y + kDy[k]);
      if (!on(cur.x, cur.y)) continue;
      const int c = nodeId.at<int>(cur);
      if (c == a) continue;  // the same junction
      Branch br;
      br.a = a;
      if (c >= 0) {
        // Two nodes side by side: a branch of no length (only once per pair).
        if (c < a) continue;
        br.b = c;
        branches.push_back(std::move(br));
        continue;
      }
      if (visited.at<std::uint8_t>(cur)) continue;
      cv::Point prev = s;
      for (;;) {
        visited.at<std::uint8_t>(cur) = 1;
        br.path.push_back(cur);
        cv::Point next(-1, -1);
        int nextNode = -1;
        for (int j = 0; j < 8; ++j) {
          const cv::Point q(cur.x + kDx[j], cur.y + kDy[j]);
          if (q == prev || !on(q.x, q.y)) continue;
          const int id = nodeId.at<int>(q);
          if (id >= 0 && !(id == a && br.path.size() < 2)) {
            nextNode = id;
            next = q;
            break;
          }
          if (id < 0 && !visited.at<std::uint8_t>(q) && (next.x < 0 || (j % 2 == 0))) next = q;
        }
        if (nextNode >= 0) {
          br.b = nextNode;
          break;
        }
        if (next.x < 0) {
          // Ran into pixels traced already. Where they are a small loop of a junction (thinning leaves one
          // where strokes meet), the branch ends at that junction: the loop took the pixel that joined it
          // there (mouse pass 137 at seed 72 lost a scratch's whole arm so). Otherwise a stray step, no
          // branch.
          for (int j = 0; j < 8 && br.b < 0; ++j) {
            const cv::Point q(cur.x + kDx[j], cur.y + kDy[j]);
            if (q == prev || !on(q.x, q.y) || nodeId.at<int>(q) >= 0) continue;
            const int b = owner.at<int>(q);
            if (b >= 0 && branches[static_cast<size_t>(b)].a == branches[static_cast<size_t>(b)].b)
              br.b = branches[static_cast<size_t>(b)].a;
          }
          break;
        }
        prev = cur;
        cur = next;
      }
      if (br.b >= 0) {
        for (const cv::Point& q : br.path) owner.at<int>(q) = static_cast<int>(branches.size());
        branches.push_back(std::move(br));
      }
    }
  }
  const int N = nodes;
  auto isEnd = [&](int id) { return id >= nJ; };
  // Spurs: free-ending branches shorter than three half-widths (their own with splitOwnStrokeWidth). With
  // splitSideArms, one that ends at a side where the frame cuts the region (within its half-width and a
  // pixel) is an arm the frame cuts: the stroke goes on beyond the frame.
  // The side must cut a stroke, not run along the region: the region's run of pixels on the side there (the
  // one nearest the point, within the reach) is at most kMaxSideContact half-widths long (a stroke crossing
  // the side at 20 degrees meets it over 6; a dent cut to a segment along the side meets it over its length).
  constexpr double kMaxSideContact = 6.0;
  auto atCutSide = [&](const cv::Point& q, double own) {
    const double reach = own + 1.0;  // skeleton coordinates: the region's pixel (x, y) is (x + 1, y + 1)
    const int rx = q.x - 1, ry = q.y - 1;  // region coordinates
    const int R = region.rows, C = region.cols;
    const double dist[4] = {static_cast<double>(rx), static_cast<double>(ry), static_cast<double>(C - 1 - rx),
                            static_cast<double>(R - 1 - ry)};
    for (int k = 0; k < 4; ++k) {
      if (!cut[k] || dist[k] > reach) continue;
      // Pixels along side k: t runs along it, `on(t)` whether the region holds the side's pixel t.
      const int len = k % 2 == 0 ? R : C;
      auto onSide = [&](int t) {
        return t >= 0 && t < len &&
               region.at<std::uint8_t>(k % 2 == 0 ? t : (k == 1 ? 0 : R - 1),
                                       k % 2 == 0 ? (k == 0 ? 0 : C - 1) : t);
      };
      const int t0 = k % 2 == 0 ? ry : rx;
      int t = -1;
      for (int dt = 0; dt <= static_cast<int>(reach) && t < 0; ++dt) {
        if (onSide(t0 - dt))
          t = t0 - dt;
        else if (onSide(t0 + dt))
          t = t0 + dt;
      }
      if (t < 0) continue;
      int a = t, b = t;
      while (onSide(a - 1)) --a;
      while (onSide(b + 1)) ++b;
      if (b - a + 1 <= kMaxSideContact * own) return true;
    }
    return false;
  };
  std::vector<char> keep(branches.size(), 1);
  for (size_t i = 0; i < branches.size(); ++i) {
    const Branch& br = branches[i];
    const double own = p.splitOwnStrokeWidth ? ownHalfWidth(br.path, stroke->dist, hw) : hw;
    if (!(isEnd(br.a) || isEnd(br.b)) || static_cast<double>(br.path.size()) >= 3.0 * own) continue;
    const bool sideArm = p.splitSideArms && !br.path.empty() && !(isEnd(br.a) && isEnd(br.b)) &&
                         atCutSide(isEnd(br.a) ? br.path.front() : br.path.back(), own);
    if (!sideArm) keep[i] = 0;
  }
  // Junctions joined by a short branch are one crossing.
  UnionFind uf(N);
  for (size_t i = 0; i < branches.size(); ++i) {
    const Branch& br = branches[i];
    if (keep[i] && !isEnd(br.a) && !isEnd(br.b) && static_cast<double>(br.path.size()) < 2.0 * hw) {
      uf.unite(br.a, br.b);
      keep[i] = 2;  // part of the crossing
    }
  }
  if (p.splitJunctionGap) {
    // So are junctions less than two band widths apart that no branch joins: thinning may leave a small
    // cycle where two strokes cross at a shallow angle, whose pixels the tracing takes for loops of each
    // junction (mouse pass 393 at seed 22: junctions 2 px apart, each with a loop of 2 px).
    std::vector<cv::Point2d> centre(static_cast<size_t>(nJ), cv::Point2d(0.0, 0.0));
    std::vector<int> count(static_cast<size_t>(nJ), 0);
    for (const cv::Point& q : skelPts)
      if (kind.at<std::uint8_t>(q) == 3) {
        const int id = labels.at<int>(q) - 1;
        centre[id] += cv::Point2d(q.x, q.y);
        ++count[id];
      }
    for (int a = 0; a < nJ; ++a)
      for (int b = a + 1; b < nJ; ++b)
        if (cv::norm(centre[a] / count[a] - centre[b] / count[b]) < 2.0 * hw) uf.unite(a, b);
    for (size_t i = 0; i < branches.size(); ++i)
      if (keep[i] == 1 && branches[i].a == branches[i].b && !isEnd(branches[i].a) &&
          static_cast<double>(branches[i].path.size()) < 2.0 * hw)
        keep[i] = 2;
  }
  std::vector<int> degree(static_cast<size_t>(N), 0);
  for (size_t i = 0; i < branches.size(); ++i) {
    if (keep[i] != 1) continue;
    const int a = uf.find(branches[i].a), b = uf.find(branches[i].b);
    if (a == b) return {};  // a loop: a ring, not two lines
    ++degree[a];
    ++degree[b];
  }
  int crossing = -1;
  for (int id = 0; id < nJ; ++id) {
    if (uf.find(id) != id || degree[id] <= 2) continue;
    if (crossing >= 0 || degree[id] > 4) return {};  // more than one crossing, or a star
    crossing = id;
  }
  if (crossing < 0) return {};
  // Arms: from the crossing outwards, through junctions left with two branches (a spur pruned), to a free
  // end; every arm must end freely (a tree with one crossing).
  std::vector<std::vector<int>> incident(static_cast<size_t>(N));
  for (size_t i = 0; i < branches.size(); ++i) {
    if (keep[i] != 1) continue;
    incident[uf.find(branches[i].a)].push_back(static_cast<int>(i));
    incident[uf.find(branches[i].b)].push_back(static_cast<int>(i));
  }
  std::vector<std::vector<cv::Point>> armPaths;
  std::vector<char> used(branches.size(), 0);
  for (int first : incident[crossing]) {
    std::vector<cv::Point> path;
    int from = crossing, i = first;
    for (;;) {
      if (used[i]) return {};
      used[i] = 1;
      const Branch& br = branches[i];
      const bool forward = uf.find(br.a) == from;
      if (forward)
        path.insert(path.end(), br.path.begin(), br.path.end());
      else
        path.insert(path.end(), br.path.rbegin(), br.path.rend());
      const int to = uf.find(forward ? br.b : br.a);
      if (to == crossing) return {};  // back to the crossing: a loop
      if (isEnd(to) || degree[to] <= 1) break;
      if (degree[to] != 2) return {};
      i = incident[to][0] == i ? incident[to][1] : incident[to][0];
      from = to;
    }
    if (path.empty()) return {};
    armPaths.push_back(std::move(path));
  }
  // The crossing's centre: the mean of its junction pixels.
  cv::Point2d centre(0.0, 0.0);
  int cn = 0;
  std::vector<cv::Point> crossPix;
  for (const cv::Point& q : skelPts) {
    const int id = nodeId.at<int>(q);
    if (id >= 0 && id < nJ && uf.find(id) == crossing) {
      centre += cv::Point2d(q.x, q.y);
      ++cn;
      crossPix.push_back(q);
    }
  }
  for (size_t i = 0; i < branches.size(); ++i)
    if (keep[i] == 2 && uf.find(branches[i].a) == crossing)
      for (const cv::Point& q : branches[i].path) crossPix.push_back(q);
  if (cn == 0) return {};
  centre *= 1.0 / cn;
  // Each arm ordered from the crossing outwards; its direction from two to six half-widths out.
  struct Arm {
    std::vector<cv::Point> path;
    cv::Point2d dir;
  };
  std::vector<Arm> armInfo;
  for (std::vector<cv::Point>& path : armPaths) {
    Arm arm;
    arm.path = std::move(path);
    const int len = static_cast<int>(arm.path.size());
    const int i0 = std::min(len - 1, static_cast<int>(2.0 * hw)),
              i1 = std::min(len - 1, static_cast<int>(6.0 * hw));
    cv::Point2d m(0.0, 0.0);
    for (int k = i0; k <= i1; ++k) m += cv::Point2d(arm.path[k].x, arm.path[k].y);
    m *= 1.0 / (i1 - i0 + 1);
    const cv::Point2d v = m - centre;
    const double nv = std::hypot(v.x, v.y);
    if (nv < 1e-6) return {};
    arm.dir = v * (1.0 / nv);
    armInfo.push_back(std::move(arm));
  }
  const double straight = std::cos(kMaxBendDeg * CV_PI / 180.0);
  const double minSep = p.splitMinAngleDeg * CV_PI / 180.0;
  auto through = [&](int i, int j) { return -armInfo[i].dir.dot(armInfo[j].dir); };  // 1: straight on
  auto lineDir = [&](int i, int j) {
    cv::Point2d v = armInfo[i].dir - armInfo[j].dir;
    return v * (1.0 / std::max(1e-9, std::hypot(v.x, v.y)));
  };
  auto apart = [&](const cv::Point2d& u, const cv::Point2d& v) {
    const double c = std::min(1.0, std::abs(u.dot(v)));
    return std::acos(c);
  };
  std::vector<std::vector<int>> lineArms;
  if (armInfo.size() == 4) {
    const int pairs[3][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}};
    double best = -2.0;
    int bi = -1;
    for (int k = 0; k < 3; ++k) {
      const double s = std::min(through(pairs[k][0], pairs[k][1]), through(pairs[k][2], pairs[k][3]));
      if (s > best) {
        best = s;
        bi = k;
      }
    }
    if (best < straight) return {};
    const int* q = pairs[bi];
    if (apart(lineDir(q[0], q[1]), lineDir(q[2], q[3])) < minSep) return {};
    lineArms = {{q[0], q[1]}, {q[2], q[3]}};
  } else if (armInfo.size() == 3) {
    const int pairs[3][3] = {{0, 1, 2}, {0, 2, 1}, {1, 2, 0}};
    double best = -2.0;
    int bi = -1;
    for (int k = 0; k < 3; ++k) {
      const double s = through(pairs[k][0], pairs[k][1]);
      if (s > best) {
        best = s;
        bi = k;
      }
    }
    if (best < straight) return {};
    const int* q = pairs[bi];
    const cv::Point2d bar = lineDir(q[0], q[1]);
    if (apart(bar, armInfo[q[2]].dir) < minSep) return {};
    lineArms = {{q[0], q[1]}, {q[2]}};
  } else {
    return {};
  }
  // Centre lines of the two lines; each must be long enough for a scratch.
  std::vector<cv::Mat> far(2);
  double own[2] = {hw, hw}, len[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    cv::Mat line(H, W, CV_8U, cv::Scalar(255));
    std::vector<cv::Point> centreLine;
    for (int ai : lineArms[k]) {
      const Arm& arm = armInfo[ai];
      len[k] += static_cast<double>(arm.path.size());
      centreLine.insert(centreLine.end(), arm.path.begin(), arm.path.end());
      for (const cv::Point& q : arm.path) line.at<std::uint8_t>(q) = 0;
      cv::line(line, cv::Point(cvRound(centre.x), cvRound(centre.y)), arm.path.front(), cv::Scalar(0));
    }
    for (const cv::Point& q : crossPix) line.at<std::uint8_t>(q) = 0;
    if (p.splitOwnStrokeWidth) own[k] = ownHalfWidth(centreLine, stroke->dist, hw);
    cv::distanceTransform(line, far[k], cv::DIST_L2, 3);
  }
  // Each line at least a scratch's length; a line markedly thinner than the other (with own widths) is
  // another scratch whatever its length (a wide stroke grows no thin branches of its own): a stub of a
  // thin scratch that meets a wide one (the rest of it beyond a gap) only needs to outlast a spur.
  // With splitSideArms, a crossing at a cut side (within a line's half-width and a pixel) cuts both lines
  // there: each goes on beyond the frame and, like the stub, only needs to outlast a spur.
  for (int k = 0; k < 2; ++k) {
    const bool thinner = p.splitOwnStrokeWidth && own[k] < kThinnerStroke * own[1 - k];
    const bool cutAtCrossing =
        p.splitSideArms && atCutSide(cv::Point(cvRound(centre.x), cvRound(centre.y)), own[k]);
    if (len[k] < (thinner || cutAtCrossing ? 3.0 : p.scratchElongation * 2.0) * own[k]) return {};
  }
  // A pixel within a line's own half-width of its centre line belongs to it (to both at the crossing); one
  // outside both bands to the nearer line. With equal widths: within hw of either, or the nearer.
  std::vector<std::vector<cv::Point>> out(2);
  for (const cv::Point& pt : pts) {
    const double d1 = far[0].at<float>(pt.y + 1, pt.x + 1), d2 = far[1].at<float>(pt.y + 1, pt.x + 1);
    if (d1 <= own[0] || (d2 > own[1] && d1 <= d2)) out[0].push_back(pt);
    if (d2 <= own[1] || (d1 > own[0] && d2 < d1)) out[1].push_back(pt);
  }
  for (const auto& line : out)
    if (static_cast<double>(line.size()) < p.minAreaPx) return {};
  return out;
}

// The pixels of component k of connectedComponentsWithStats' output.
std::vector<cv::Point> componentPixels(const cv::Mat& labels, const cv::Mat& stats, int k) {
  std::vector<cv::Point> pts;
  const cv::Rect bb(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                    stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
  for (int y = bb.y; y < bb.y + bb.height; ++y)
    for (int x = bb.x; x < bb.x + bb.width; ++x)
      if (labels.at<int>(y, x) == k) pts.emplace_back(x, y);
  return pts;
}

// Where a disk of radius r fits in a region, by distances (linear in the region's size; a disk's erosion
// and dilation cost its area per pixel): the disk fits where the region reaches more than r from its
// border. Zeros around it: the box's sides are the region's border, except where `cut` (left, top, right,
// bottom) says the frame cuts it, which it continues beyond.
struct DiskFit {
  cv::Mat inside;  // distance to the region's border, over the region framed and continued
  cv::Rect own;    // the region's pixels within `inside`
  bool fits = false;
};
DiskFit fitDisk(const cv::Mat& region, const std::array<bool, 4>& cut, int r) {
  int pad[4];
  for (int k = 0; k < 4; ++k) pad[k] = cut[k] ? r + 1 : 0;
  cv::Mat continued, framed;
  cv::copyMakeBorder(region, continued, pad[1], pad[3], pad[0], pad[2], cv::BORDER_REPLICATE);
  cv::copyMakeBorder(continued, framed, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  DiskFit fit;
  cv::distanceTransform(framed, fit.inside, cv::DIST_L2, cv::DIST_MASK_5);
  double deepest = 0.0;
  cv::minMaxLoc(fit.inside, nullptr, &deepest);
  fit.fits = deepest > r;
  fit.own = cv::Rect(1 + pad[0], 1 + pad[1], region.cols, region.rows);
  return fit;
}
// The opening itself: the region's pixels within r of a point where the disk fits.
cv::Mat diskBlob(const DiskFit& fit, const cv::Mat& region, int r) {
  const cv::Mat centres = fit.inside > r;
  cv::Mat toCentre;
  cv::distanceTransform(~centres, toCentre, cv::DIST_L2, cv::DIST_MASK_5);
  return (toCentre(fit.own) <= r) & region;
}

// The minimum-area rectangle of a component's pixels, its long side and its mean width (area over length).
struct StrokeShape {
  cv::RotatedRect rect;
  double length = 0.0, width = 0.0;
};
StrokeShape strokeShape(const std::vector<cv::Point>& pts) {
  StrokeShape sh;
  sh.rect = cv::minAreaRect(pts);
  sh.length = std::max(sh.rect.size.width, sh.rect.size.height);
  sh.width = static_cast<double>(pts.size()) / std::max(1.0, sh.length);
  return sh;
}

// A dent's outline is the rim of a round hollow: its centre is the centre of the circle through the
// outline's points, which holds where the image's side (the line's end, the pass's first or last line)
// cuts the dent and the box's centre does not. Points are taken every 2 px along the outline's edges, the
// edges lying along a side left out. Algebraic (Kasa) fit, then Gauss-Newton on the distances to the circle
// (the algebraic fit draws a short arc's circle too small), in rounds that keep the points near the circle.
// The fit is refused, and the box's centre kept, when too few points or too small a share of them are
// kept, they span too short an arc or stray from the circle, or the circle is far larger than the region.
struct Circle {
  double cx = 0.0, cy = 0.0, r = 0.0;
};
constexpr int kCircleRounds = 3;
constexpr double kCircleInlierPx = 2.0;
constexpr double kCircleMaxRmsPx = 3.0, kCircleMinSpanRad = 0.15, kCircleMaxRadiusRatio = 10.0,
                 kCircleMinShare = 0.6;

// The circle through `pts` (see above); nullopt where refused. `extent`: the region's longer box side.
std::optional<Circle> fitCircle(std::vector<Eigen::Vector2d> pts, double extent,
                                double maxRmsPx = kCircleMaxRmsPx, double minSpanRad = kCircleMinSpanRad) {
  constexpr size_t kMinPoints = 12;
  if (pts.size() < kMinPoints) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : pts) mean += q;
  mean /= static_cast<double>(pts.size());
  for (auto& q : pts) q -= mean;  // about the mean, for conditioning
  // Kasa: x^2 + y^2 + D x + E y + F = 0.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& q : pts) {
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    A += row * row.transpose();
    rhs -= row * q.squaredNorm();
  }
  const Eigen::Vector3d def = A.ldlt().solve(rhs);
  if (!def.allFinite()) return std::nullopt;
  Eigen::Vector2d centre(-0.5 * def[0], -0.5 * def[1]);
  const double r2 = centre.squaredNorm() - def[2];
  if (!(r2 > 0.0)) return std::nullopt;
  double r = std::sqrt(r2);
  // Rounds of: the points near the circle (a scratch or a highlight joined to the dent strays from it),
  // then Gauss-Newton on their distances.
  std::vector<char> inlier(pts.size(), 1);
  std::vector<double> res(pts.size());
  size_t nIn = pts.size();
  for (int round = 0; round < kCircleRounds; ++round) {
    for (int it = 0; it < 10; ++it) {
      Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
      Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
      for (size_t i = 0; i < pts.size(); ++i) {
        if (!inlier[i]) continue;
        const Eigen::Vector2d v = pts[i] - centre;
        const double dist = v.norm();
        if (dist < 1e-9) continue;
        const Eigen::Vector3d J(-v.x() / dist, -v.y() / dist, -1.0);
        JtJ += J * J.transpose();
        Jtr += J * (dist - r);
      }
      const Eigen::Vector3d step = JtJ.ldlt().solve(-Jtr);
      if (!step.allFinite()) return std::nullopt;
      centre += step.head<2>();
      r += step[2];
      if (step.norm() < 1e-3) break;
    }
    if (!(r > 0.0)) return std::nullopt;
    for (size_t i = 0; i < pts.size(); ++i) res[i] = std::abs((pts[i] - centre).norm() - r);
    std::vector<double> sorted = res;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                     sorted.end());
    const double cut = std::max(kCircleInlierPx, 2.5 * sorted[sorted.size() / 2]);
    nIn = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
      inlier[i] = res[i] <= cut;
      nIn += inlier[i] ? 1 : 0;
    }
    if (nIn < kMinPoints) return std::nullopt;
  }
  // Residual and the arc the points span (the largest angular gap between neighbours, around the centre).
  double ss = 0.0;
  std::vector<double> angles;
  angles.reserve(nIn);
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!inlier[i]) continue;
    ss += res[i] * res[i];
    const Eigen::Vector2d v = pts[i] - centre;
    angles.push_back(std::atan2(v.y(), v.x()));
  }
  const double rms = std::sqrt(ss / static_cast<double>(nIn));
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2.0 * CV_PI - angles.back();
  for (size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  const double span = 2.0 * CV_PI - gap;
  const double share = static_cast<double>(nIn) / static_cast<double>(pts.size());
  if (rms > maxRmsPx || span < minSpanRad || r > kCircleMaxRadiusRatio * extent || share < kCircleMinShare)
    return std::nullopt;
  return Circle{centre.x() + mean.x(), centre.y() + mean.y(), r};
}

// A dent cut to a segment by the frame's side: its circle's radius is at most this times the segment's extent
// along the side (cutSegmentArc, cutDentCircle).
constexpr double kCutDentMaxRadiusRatio = 3.0;

// Whether `blob` (a region's part, region coordinates, cut by the frame's sides `cut`: left, top, right,
// bottom) is a dent the frame cuts to a segment: its outline off the cut sides, and off `strokes` (within 3
// px: the cut to them is no rim), lies on one circle (fitCircle) centred beyond a cut side, with a radius at
// most 3x the blob's extent along that side and a chord there no longer than 1.25x that extent (+ 4 px): the
// segment's contact with the side is the circle's chord. A scratch running along the side fills a band there
// whose outline is straight or, for a bent scratch, an arc far longer than the contact (a chord of 171 px for
// 79 px, bottle pass 955 at seed 51).
bool cutSegmentArc(const cv::Mat& blob, const std::array<bool, 4>& cut,
                   const std::vector<cv::Point>& strokes) {
  constexpr double kMaxChordRatio = 1.25, kChordSlackPx = 4.0;
  constexpr int kCutPx = 3;
  cv::Mat nearStroke = cv::Mat::zeros(blob.size(), CV_8U);
  for (const cv::Point& q : strokes) nearStroke.at<std::uint8_t>(q) = 255;
  cv::dilate(nearStroke, nearStroke,
             cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * kCutPx + 1, 2 * kCutPx + 1)));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(blob.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<Eigen::Vector2d> pts;
  const int W = blob.cols, H = blob.rows;
  for (const auto& c : contours)
    for (const cv::Point& q : c) {
      const bool onSide = (cut[0] && q.x <= 0) || (cut[1] && q.y <= 0) || (cut[2] && q.x >= W - 1) ||
                          (cut[3] && q.y >= H - 1);
      if (!onSide && !nearStroke.at<std::uint8_t>(q)) pts.emplace_back(q.x, q.y);
    }
  const cv::Rect box = cv::boundingRect(blob);
  const auto c = fitCircle(std::move(pts), std::max(box.width, box.height));
  if (!c) return false;
  // The circle's distance beyond each side; its chord there is the segment's contact with the side.
  const double beyond[4] = {-c->cx, -c->cy, c->cx - (W - 1), c->cy - (H - 1)};
  for (int k = 0; k < 4; ++k) {
    const double contact = k % 2 == 0 ? box.height : box.width;
    if (!cut[k] || beyond[k] <= 0.0 || c->r > kCutDentMaxRadiusRatio * contact) continue;
    const double chord = 2.0 * std::sqrt(std::max(0.0, c->r * c->r - beyond[k] * beyond[k]));
    if (chord <= kMaxChordRatio * contact + kChordSlackPx) return true;
  }
  return false;
}

// A dent with a scratch running out of it is one region: the dent is the part a disk of radius
// splitBlobRadiusPx fits in (an opening), the scratch the rest, where it is long and thin. Returns the blob's
// and the strokes' pixels (region coordinates), or nothing when the region is not such a pair.
// `cut`: whether the region is cut by the frame's left, top, right and bottom side (it goes on beyond it).
std::vector<std::vector<cv::Point>> splitBlobAndStroke(const cv::Mat& region, const std::array<bool, 4>& cut,
                                                       const DetectorParams& p) {
  const int r = p.splitBlobRadiusPx;
  if (std::max(region.cols, region.rows) < 6 * r || std::min(region.cols, region.rows) < 2 * r) return {};
  // The opening: a dent cut by the frame's side is continued beyond it (it would otherwise leave a sliver
  // along the side that the disk does not fit in, mouse pass 621).
  const DiskFit fit = fitDisk(region, cut, r);
  if (!fit.fits) return {};  // no dent: strokes, rings or slivers only
  const cv::Mat blob = diskBlob(fit, region, r);
  if (cv::countNonZero(blob) < 4 * r * r) return {};
  // The opening rounds the blob's corners: the strokes start a few pixels beyond it.
  cv::Mat fromBlob;
  cv::distanceTransform(~blob, fromBlob, cv::DIST_L2, cv::DIST_MASK_5);
  const cv::Mat nearBlob = fromBlob <= 3.0f;
  const cv::Mat rest = region & ~nearBlob;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(rest, labels, stats, centroids, 8, CV_32S);
  std::vector<cv::Point> strokes;
  for (int k = 1; k < n; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) < p.minAreaPx) continue;
    const std::vector<cv::Point> pts = componentPixels(labels, stats, k);
    // A scratch: thinner than the disk (its width from area over length; a scratch of 22 px crossed a dent
    // in bottle pass 1542 at seed 21), six radii long and elongated like a scratch. Arcs of a dent's rim
    // measured 64-101 px (radius 16).
    const StrokeShape sh = strokeShape(pts);
    const double len = sh.length, width = sh.width;
    if (len < 6.0 * r || width > 2.0 * r || (len + 1.0) / (width + 1.0) < 2.0 * p.scratchElongation) continue;
    float reach = 0.0f;
    for (const cv::Point& q : pts) reach = std::max(reach, fromBlob.at<float>(q));
    // Running out of the dent (arcs of its rim stay within 33 px of it, scratches reached 78-569 px).
    if (reach < 4.0f * r) continue;
    strokes.insert(strokes.end(), pts.begin(), pts.end());
  }
  if (strokes.empty()) return {};
  std::vector<cv::Point> blobPts;
  cv::Mat blobPart = region & nearBlob;
  if (p.splitCutDentArc && !fitDisk(region, {false, false, false, false}, r).fits &&
      !cutSegmentArc(blobPart, cut, strokes))
    return {};
  cv::findNonZero(blobPart, blobPts);
  return {blobPts, strokes};
}

// Two dents that overlap are one region, the union of two disks. Off the frame's cut sides its outline is
// two arcs meeting at concave cusps, the circles' intersections (where a side cuts the region, one of them
// may lie beyond it). The region is split when:
// - it is solid (at least kMinSolidity of its hull) and not a disk: one or two cusps off the cut sides, each
//   the deepest point of a cavity (a run of the outline more than kCuspRunDepth of the region's equivalent
//   radius inside its hull) at least kMinCuspDepth of that radius deep,
// - cutting the free outline at the cusps and the sides (less kCuspTrim of the radius on each side of a
//   cusp, where the mask's closing rounds it) leaves arcs that two circles hold, each arc on one of them and
//   the arcs on both sides of a cusp on different ones (fitCircle: RMS at most kMaxRmsPx over the points it
//   keeps, spanning at least kMinSpanRad, radius at least kMinRadiusPx; and at most kMaxOffShare of all the
//   points farther than kNearCirclePx or kNearCircleRatio of the radius from it; of the assignments that
//   fit, the one leaving the fewest points off),
// - the circles overlap without one holding the other, the deepest cusp is kMinCuspDepth of the smaller
//   radius deep too, and the two disks (within the region's box) cover the region: intersection over union
//   at least kMinCover.
// Each pixel goes to the disk of lower power (|p - c|^2 - r^2), which parts the lens both disks hold along
// the chord through the intersections. Returns the two parts' pixels (region coordinates) or nothing.
// `cut` as for splitBlobAndStroke. Two overlapping disks fill half their box or more: a region that fills
// less than kMinBoxFill of it (a diagonal scratch) is not searched.
std::vector<std::vector<cv::Point>> splitOverlappingDisks(const cv::Mat& region,
                                                          const std::array<bool, 4>& cut,
                                                          const DetectorParams& p) {
  constexpr double kMinRadiusPx = 12.0, kMinSolidity = 0.8, kCuspRunDepth = 0.02, kMinCuspDepth = 0.08,
                   kCuspTrim = 0.2, kMaxRmsPx = 2.0, kNearCirclePx = 3.0, kNearCircleRatio = 0.02,
                   kMaxOffShare = 0.25, kMinSpanRad = 0.8, kMinCover = 0.85, kMinBoxFill = 0.4;
  if (std::min(region.cols, region.rows) < 2.0 * kMinRadiusPx) return {};
  if (cv::countNonZero(region) < kMinBoxFill * region.total()) return {};
  // The region closed along its cut sides and filled: a gap between its pixels on a cut side opens a
  // cavity that the region closes beyond the frame (a dent's dark bowl centre reaching the frame's end,
  // mouse pass 169 at seed 71, was a cusp as deep as the dents' own). The parts are the region's pixels.
  cv::Mat framed;
  cv::copyMakeBorder(region, framed, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  const cv::Rect inner(1, 1, region.cols, region.rows);
  for (int k = 0; k < 4; ++k) {
    if (!cut[k]) continue;
    cv::Mat side = k == 0   ? framed(inner).col(0)
                   : k == 1 ? framed(inner).row(0)
                   : k == 2 ? framed(inner).col(region.cols - 1)
                            : framed(inner).row(region.rows - 1);
    std::vector<cv::Point> on;
    cv::findNonZero(side, on);
    if (on.size() < 2) continue;
    const auto [lo, hi] = std::minmax_element(
        on.begin(), on.end(),
        [k](const cv::Point& a, const cv::Point& b) { return k % 2 == 0 ? a.y < b.y : a.x < b.x; });
    cv::line(side, *lo, *hi, cv::Scalar(255));
  }
  cv::floodFill(framed, cv::Point(0, 0), cv::Scalar(128));
  framed = framed != 128;  // the region, its holes and the closed cavities
  const cv::Mat solid = framed(inner);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(framed.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.size() != 1 || contours[0].size() < 24) return {};
  std::vector<cv::Point>& outline = contours[0];
  for (cv::Point& q : outline) q -= cv::Point(1, 1);
  std::vector<cv::Point> hull;
  cv::convexHull(outline, hull);
  const double area = static_cast<double>(cv::countNonZero(solid)), hullArea = cv::contourArea(hull);
  if (hullArea <= 0.0 || area / hullArea < kMinSolidity) return {};
  const double rEq = std::sqrt(area / CV_PI);
  const int W = region.cols, H = region.rows, n = static_cast<int>(outline.size());
  std::vector<char> offSide(static_cast<size_t>(n));
  std::vector<double> depth(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const cv::Point& q = outline[static_cast<size_t>(i)];
    offSide[static_cast<size_t>(i)] = !((cut[0] && q.x <= 0) || (cut[1] && q.y <= 0) ||
                                        (cut[2] && q.x >= W - 1) || (cut[3] && q.y >= H - 1));
    depth[static_cast<size_t>(i)] = cv::pointPolygonTest(hull, cv::Point2f(q), true);
  }
  // Cusps: the deepest point of each run of free points off the hull (deeper than kCuspRunDepth of the
  // radius) that reaches the cusp depth. The run, not the cusp depth, bounds a cavity: its depth along an arc
  // dips and rises where the hull has a vertex.
  const double runDepth = std::max(2.0, kCuspRunDepth * rEq), minDepth = std::max(3.0, kMinCuspDepth * rEq);
  int start = 0;  // begin the cyclic scan at a point outside every run, so no run wraps around
  while (start < n && offSide[static_cast<size_t>(start)] && depth[static_cast<size_t>(start)] >= runDepth)
    ++start;
  if (start == n) return {};
  std::vector<int> cusps;
  for (int k = 0, best = -1; k <= n; ++k) {
    const int i = (start + k) % n;
    const bool inRun = k < n && offSide[static_cast<size_t>(i)] && depth[static_cast<size_t>(i)] >= runDepth;
    if (inRun && (best < 0 || depth[static_cast<size_t>(i)] > depth[static_cast<size_t>(best)])) best = i;
    if (!inRun && best >= 0) {
      if (depth[static_cast<size_t>(best)] >= minDepth) cusps.push_back(best);
      best = -1;
    }
  }
  if (cusps.empty() || cusps.size() > 2) return {};
  // The arcs: runs of points off the sides, cut at the cusps, less the points near a cusp. Each arc lies on
  // one circle; arcs parted by a cusp lie on different circles, arcs parted by a side on either (a dent cut
  // by the frame's side shows its outline on both sides of the other dent).
  const double trim = std::max(3.0, kCuspTrim * rEq);
  auto nearCusp = [&](const cv::Point& q) {
    for (int c : cusps)
      if (cv::norm(q - outline[static_cast<size_t>(c)]) < trim) return true;
    return false;
  };
  struct Arc {
    std::vector<Eigen::Vector2d> pts;
    bool cuspBefore = false;  // a cusp lies between it and the previous arc
  };
  std::vector<Arc> arcs;
  Arc arc;
  bool cuspSeen = false;
  const size_t minArc = static_cast<size_t>(std::max(12.0, 0.5 * rEq));
  auto close = [&] {
    if (arc.pts.size() >= minArc) {
      arc.cuspBefore = cuspSeen;
      arcs.push_back(std::move(arc));
      cuspSeen = false;
    }
    arc = Arc();
  };
  for (int k = 0; k < n; ++k) {  // from a cusp, so that no arc wraps around the scan's start
    const int i = (cusps.front() + k) % n;
    const cv::Point& q = outline[static_cast<size_t>(i)];
    const bool cusp = std::find(cusps.begin(), cusps.end(), i) != cusps.end();
    if (cusp || !offSide[static_cast<size_t>(i)]) {
      close();
      cuspSeen = cuspSeen || cusp;
      continue;
    }
    if (!nearCusp(q)) arc.pts.emplace_back(q.x, q.y);
  }
  close();
  constexpr size_t kMaxArcs = 6;
  if (arcs.size() < 2 || arcs.size() > kMaxArcs) return {};
  arcs.front().cuspBefore = true;  // the scan began at a cusp
  // Every assignment of the arcs to two circles that parts each cusp's neighbours; the one whose circles
  // leave the smallest shares of their points off.
  const size_t m = arcs.size();
  Circle c[2];
  double bestOff = std::numeric_limits<double>::infinity();
  for (unsigned mask = 0; mask < (1u << (m - 1)); ++mask) {  // arc 0 on circle 0
    auto group = [&](size_t k) { return k == 0 ? 0 : static_cast<int>((mask >> (k - 1)) & 1u); };
    bool parted = true;
    for (size_t k = 0; k < m; ++k)
      if (arcs[k].cuspBefore && group(k) == group((k + m - 1) % m)) parted = false;
    if (!parted) continue;
    Circle fit[2];
    double off = 0.0;
    for (int g = 0; g < 2 && std::isfinite(off); ++g) {
      std::vector<Eigen::Vector2d> pts;
      for (size_t k = 0; k < m; ++k)
        if (group(k) == g) pts.insert(pts.end(), arcs[k].pts.begin(), arcs[k].pts.end());
      const auto circle = fitCircle(pts, std::max(W, H), kMaxRmsPx, kMinSpanRad);
      if (!circle || circle->r < kMinRadiusPx) {
        off = std::numeric_limits<double>::infinity();
        break;
      }
      // The points of the group near the circle, not only those the fit kept: one circle holds nearly all
      // of its arcs (a notch where the frame's side darkens the rim strays); two circles' arcs do not.
      const double near = std::max(kNearCirclePx, kNearCircleRatio * circle->r);
      size_t stray = 0;
      for (const Eigen::Vector2d& q : pts)
        stray += std::abs(std::hypot(q.x() - circle->cx, q.y() - circle->cy) - circle->r) > near ? 1 : 0;
      const double offShare = static_cast<double>(stray) / static_cast<double>(pts.size());
      if (offShare > kMaxOffShare) off = std::numeric_limits<double>::infinity();
      off += offShare;
      fit[g] = *circle;
    }
    if (off < bestOff) {
      bestOff = off;
      c[0] = fit[0];
      c[1] = fit[1];
    }
  }
  if (!std::isfinite(bestOff)) return {};
  const double d = std::hypot(c[0].cx - c[1].cx, c[0].cy - c[1].cy);
  if (d >= c[0].r + c[1].r || d <= std::abs(c[0].r - c[1].r) + 0.2 * std::min(c[0].r, c[1].r)) return {};
  // The cusp as deep for the circles as for the region: a frame's side can cut two shallow arcs of one
  // dent's wavy rim to a region only a few times their depth tall (mirror pass 1633 at seed 7: a cusp 4 px
  // deep in a region 44 px tall, on circles of 99 and 126 px).
  double deepest = 0.0;
  for (int k : cusps) deepest = std::max(deepest, depth[static_cast<size_t>(k)]);
  if (deepest < kMinCuspDepth * std::min(c[0].r, c[1].r)) return {};
  // Each circle's centre in its own part (on its side of the chord): one dent seen across a bend of the
  // surface shows a small lobe whose circle's centre lies inside the large one's part (mirror pass 1825 at
  // seed 81: circles of 83 and 246 px, 193 px apart), where two dents each keep their own centre.
  if (d * d < std::abs(c[0].r * c[0].r - c[1].r * c[1].r)) return {};
  std::vector<cv::Point> parts[2];
  std::int64_t inter = 0, uni = 0;
  for (int y = 0; y < H; ++y) {
    const std::uint8_t* row = region.ptr<std::uint8_t>(y);
    const std::uint8_t* filled = solid.ptr<std::uint8_t>(y);
    for (int x = 0; x < W; ++x) {
      double power[2];
      for (int k = 0; k < 2; ++k)
        power[k] = (x - c[k].cx) * (x - c[k].cx) + (y - c[k].cy) * (y - c[k].cy) - c[k].r * c[k].r;
      const bool inDisks = power[0] <= 0.0 || power[1] <= 0.0;
      inter += filled[x] && inDisks ? 1 : 0;
      uni += filled[x] || inDisks ? 1 : 0;
      if (row[x]) parts[power[0] <= power[1] ? 0 : 1].emplace_back(x, y);
    }
  }
  if (uni == 0 || static_cast<double>(inter) < kMinCover * static_cast<double>(uni)) return {};
  for (const auto& part : parts)
    if (static_cast<double>(part.size()) < p.minAreaPx) return {};
  return {parts[0], parts[1]};
}

// A scratch across a dent is brighter than the dent under it (it scatters more of the line light than the
// dent's gently sloping bowl): the two are one region that the shape alone may not split when the scratch
// does not run far out of the dent. Within the region (outside it counts as bright, so that neither the
// frame nor the dark surface around the dent pulls the floor down), the grey opening by a square of
// 2 r + 1 px (r = splitBlobRadiusPx) is the region's broad level. A stroke's core is a connected part at
// least `minGrey` above it that is thinner than the square, elongated like a scratch and (with
// splitBrightStrokeSharpness) walled as steeply as a scratch for its height; the stroke is the core
// extended along its axis through the region's thin parts it touches (a scratch goes on beyond the dent),
// at least 4 r long and elongated like a scratch as a whole (a dent's ring arcs curve, which their
// minimum-area rectangle shows as width). The rest is the dent, which must hold a disk of radius r.
// Returns {dent, stroke} pixels (region coordinates) or nothing. `smoothRoi`: the smoothed image over the
// region's box.
std::vector<std::vector<cv::Point>> splitBrightStroke(const cv::Mat& region, const cv::Mat& smoothRoi,
                                                      double minGrey, const DetectorParams& p) {
  const int r = p.splitBlobRadiusPx;
  if (std::min(region.cols, region.rows) < 2 * r + 1 || std::max(region.cols, region.rows) < 4 * r) return {};
  const DiskFit fit = fitDisk(region, {false, false, false, false}, r);
  if (!fit.fits) return {};  // no dent to lie on
  cv::Mat level = smoothRoi.clone();
  level.setTo(cv::Scalar(255), ~region);
  cv::Mat opened;
  cv::morphologyEx(level, opened, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)),
                   cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::Mat above;
  cv::subtract(level, opened, above);
  cv::Mat strokeMask = (above >= minGrey) & region;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(strokeMask, labels, stats, centroids, 8, CV_32S);
  std::vector<cv::Point> stroke;
  struct Axis {
    cv::Point2f centre, dir;
    float halfWidth;
  };
  std::vector<Axis> axes;
  cv::Mat gx, gy;  // the smoothed image's gradient, computed for the first candidate
  for (int k = 1; k < n; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) < p.minAreaPx) continue;
    const std::vector<cv::Point> pts = componentPixels(labels, stats, k);
    // The part on the dent: thinner than the square, directed like a scratch.
    const StrokeShape sh = strokeShape(pts);
    const cv::RotatedRect& rr = sh.rect;
    const double len = sh.length, width = sh.width;
    const double elongation = (len + 1.0) / (std::min(rr.size.width, rr.size.height) + 1.0);
    if (width > 2.0 * r || elongation < p.scratchElongation) continue;
    // Walls as steep as a scratch's for its height above the dent (a highlight in a dent's bowl is a
    // streak as bright and thin, but its flanks are soft): the outline's gradient (90th percentile, 2 px
    // band) over its mean height above the opening.
    if (p.splitBrightStrokeSharpness > 0.0) {
      cv::Mat core = cv::Mat::zeros(region.size(), CV_8U);
      for (const cv::Point& q : pts) core.at<std::uint8_t>(q) = 255;
      cv::Mat outer, inner;
      cv::dilate(core, outer, cv::Mat(), cv::Point(-1, -1), 2);
      cv::erode(core, inner, cv::Mat(), cv::Point(-1, -1), 2);
      const cv::Mat band = outer & ~inner;
      if (gx.empty()) {
        cv::Sobel(smoothRoi, gx, CV_32F, 1, 0, 3, 0.125);
        cv::Sobel(smoothRoi, gy, CV_32F, 0, 1, 3, 0.125);
      }
      std::vector<float> grads;
      for (int y = 0; y < band.rows; ++y)
        for (int x = 0; x < band.cols; ++x)
          if (band.at<std::uint8_t>(y, x))
            grads.push_back(std::hypot(gx.at<float>(y, x), gy.at<float>(y, x)));
      if (grads.empty()) continue;
      const size_t q90 = grads.size() * 9 / 10;
      std::nth_element(grads.begin(), grads.begin() + static_cast<long>(q90), grads.end());
      const double height = cv::mean(above, core)[0];
      const double sharpness = grads[q90] / std::max(1.0, height);
      if (sharpness < p.splitBrightStrokeSharpness) continue;
    }
    const float angle = static_cast<float>(rr.angle * CV_PI / 180.0);
    cv::Point2f dir(std::cos(angle), std::sin(angle));
    if (rr.size.height > rr.size.width) dir = cv::Point2f(-dir.y, dir.x);
    axes.push_back({rr.center, dir, static_cast<float>(0.5 * width + 3.0)});
    stroke.insert(stroke.end(), pts.begin(), pts.end());
  }
  if (stroke.empty()) return {};
  cv::Mat strokeSet = cv::Mat::zeros(region.size(), CV_8U);
  for (const cv::Point& q : stroke) strokeSet.at<std::uint8_t>(q) = 255;
  // The dent: where the disk fits (within r of the points deeper than r), away from the stroke.
  const cv::Mat blob = diskBlob(fit, region, r);
  // The stroke goes on along its axis through the region's thin parts it touches (beyond the dent).
  cv::Mat thin = region & ~blob, grown;
  cv::dilate(strokeSet, grown, cv::Mat(), cv::Point(-1, -1), 2);
  cv::Mat thinLabels;
  const int nt = cv::connectedComponents(thin, thinLabels, 8, CV_32S);
  std::vector<char> touches(static_cast<size_t>(nt), 0);
  for (int y = 0; y < region.rows; ++y)
    for (int x = 0; x < region.cols; ++x) {
      const int l = thinLabels.at<int>(y, x);
      if (l > 0 && grown.at<std::uint8_t>(y, x)) touches[static_cast<size_t>(l)] = 1;
    }
  std::vector<cv::Point> dent, line;
  for (int y = 0; y < region.rows; ++y)
    for (int x = 0; x < region.cols; ++x) {
      if (!region.at<std::uint8_t>(y, x)) continue;
      const int l = thinLabels.at<int>(y, x);
      bool inStroke = strokeSet.at<std::uint8_t>(y, x) != 0;
      if (!inStroke && l > 0 && touches[static_cast<size_t>(l)])
        for (const Axis& a : axes) {
          const cv::Point2f d = cv::Point2f(static_cast<float>(x), static_cast<float>(y)) - a.centre;
          inStroke = inStroke || std::abs(d.x * a.dir.y - d.y * a.dir.x) <= a.halfWidth;
        }
      (inStroke ? line : dent).emplace_back(x, y);
    }
  if (static_cast<double>(dent.size()) < 4.0 * r * r) return {};
  // The whole stroke: long and elongated like a scratch (a dent's ring arcs curve, which their minimum-area
  // rectangle shows as width).
  const cv::RotatedRect rr = cv::minAreaRect(line);
  const double len = std::max(rr.size.width, rr.size.height);
  const double elongation = (len + 1.0) / (std::min(rr.size.width, rr.size.height) + 1.0);
  if (len < 4.0 * r || elongation < p.scratchElongation) return {};
  return {dent, line};
}

// The circle of a detection's outline: points every 2 px along its edges, those lying along the image's
// sides left out.
std::optional<Circle> fitOutlineCircle(const Detection& d, int width, int height) {
  constexpr double kStepPx = 2.0;
  const std::vector<PixelPoint>& c = d.contour;
  if (c.size() < 3) return std::nullopt;
  auto onSide = [&](const PixelPoint& a, const PixelPoint& b) {
    return (a.x == b.x && (a.x <= 0 || a.x >= width - 1)) || (a.y == b.y && (a.y <= 0 || a.y >= height - 1));
  };
  std::vector<Eigen::Vector2d> pts;
  for (size_t i = 0; i < c.size(); ++i) {
    const PixelPoint& a = c[i];
    const PixelPoint& b = c[(i + 1) % c.size()];
    if (onSide(a, b)) continue;
    const Eigen::Vector2d pa(a.x, a.y), pb(b.x, b.y);
    const int n = std::max(1, static_cast<int>(std::ceil((pb - pa).norm() / kStepPx)));
    for (int k = 0; k < n; ++k) pts.push_back(pa + (pb - pa) * (static_cast<double>(k) / n));
  }
  return fitCircle(std::move(pts), std::max(d.box.width, d.box.height));
}

// A dent inside a region rejected as a highlight (see DetectorParams::splitDentOnShading): the outline
// points (every pixel of `contour`, window coordinates) whose grey-level gradient is at least half the
// steepest's, off the image's sides, fitted by one circle. Returns the region's pixels (region
// coordinates) inside it, or nothing.
std::vector<cv::Point> dentOnShading(const cv::Mat& region, const cv::Rect& rect,
                                     const std::vector<cv::Point>& contour, const cv::Mat& smooth8,
                                     bool imageTop, bool imageBottom, const DetectorParams& p) {
  constexpr double kMinGradient = 4.0;  // grey levels per pixel: below it nothing is a rim
  constexpr double kMinSpanRad = 1.0;
  // Highlights cut into bands hold steep arcs of 27-40 px radius (bottle passes 58 and 928 at seeds 42 and
  // 43); the dents beside highlights are 335-342 px tall (boxes).
  constexpr int kMinRadiusBlobs = 4;
  const int W = smooth8.cols, H = smooth8.rows;
  std::vector<std::pair<cv::Point, float>> steep;
  float top = 0.0f;
  for (size_t i = 0; i < contour.size(); ++i) {
    const cv::Point a = contour[i], b = contour[(i + 1) % contour.size()];
    const int n = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    for (int k = 0; k < std::max(1, n); ++k) {
      const cv::Point q = n > 0 ? a + (b - a) * k / n : a;
      if (q.x < 3 || q.x >= W - 3 || q.y < 1 || q.y >= H - 1) continue;
      if ((imageTop && q.y < 3) || (imageBottom && q.y >= H - 3)) continue;
      const float gx =
          0.5f * (smooth8.at<std::uint8_t>(q.y, q.x + 1) - smooth8.at<std::uint8_t>(q.y, q.x - 1));
      const float gy =
          0.5f * (smooth8.at<std::uint8_t>(q.y + 1, q.x) - smooth8.at<std::uint8_t>(q.y - 1, q.x));
      const float g = std::sqrt(gx * gx + gy * gy);
      steep.emplace_back(q, g);
      top = std::max(top, g);
    }
  }
  if (top < kMinGradient) return {};
  std::vector<Eigen::Vector2d> pts;
  for (const auto& [q, g] : steep)
    if (g >= 0.5f * top && g >= kMinGradient) pts.emplace_back(q.x, q.y);
  const auto c = fitCircle(std::move(pts), std::max(rect.width, rect.height), 2.0, kMinSpanRad);
  if (!c || c->r < kMinRadiusBlobs * p.splitBlobRadiusPx) return {};
  std::vector<cv::Point> inside;
  const double r2 = (c->r + 2.0) * (c->r + 2.0);
  int total = 0;
  for (int y = 0; y < region.rows; ++y) {
    const std::uint8_t* m = region.ptr<std::uint8_t>(y);
    for (int x = 0; x < region.cols; ++x) {
      if (!m[x]) continue;
      ++total;
      const double dx = rect.x + x - c->cx, dy = rect.y + y - c->cy;
      if (dx * dx + dy * dy <= r2) inside.emplace_back(x, y);
    }
  }
  const double minArea = 4.0 * p.splitBlobRadiusPx * p.splitBlobRadiusPx;
  if (static_cast<double>(inside.size()) < minArea || inside.size() * 10 > static_cast<size_t>(total) * 9)
    return {};
  return inside;
}

// A dent cut to a segment by the image's side (DetectorParams::classifyCutDents): its outline runs along
// the side for most of the region's extent there, and off the side it is one arc whose circle's centre lies
// beyond that side. A scratch crossing the side meets it with its width only; one running along the side
// has a straight outline off it (no circle, or one far larger than the region).
std::optional<Circle> cutDentCircle(const Detection& d, int width, int height) {
  constexpr double kMinContact = 0.7;
  const std::vector<PixelPoint>& c = d.contour;
  double along[4] = {0.0, 0.0, 0.0, 0.0};  // left, right, top, bottom
  for (size_t i = 0; i < c.size(); ++i) {
    const PixelPoint& a = c[i];
    const PixelPoint& b = c[(i + 1) % c.size()];
    if (a.x == b.x && a.x <= 0) along[0] += std::abs(b.y - a.y);
    if (a.x == b.x && a.x >= width - 1) along[1] += std::abs(b.y - a.y);
    if (a.y == b.y && a.y <= 0) along[2] += std::abs(b.x - a.x);
    if (a.y == b.y && a.y >= height - 1) along[3] += std::abs(b.x - a.x);
  }
  const int side = static_cast<int>(std::max_element(along, along + 4) - along);
  const double span = side < 2 ? d.box.height : d.box.width;
  if (along[side] < kMinContact * span || span < std::max(d.box.width, d.box.height)) return std::nullopt;
  const auto circle = fitOutlineCircle(d, width, height);
  if (!circle || circle->r > kCutDentMaxRadiusRatio * span) return std::nullopt;
  const bool beyond = side == 0   ? circle->cx < 0.0
                      : side == 1 ? circle->cx > width - 1
                      : side == 2 ? circle->cy < 0.0
                                  : circle->cy > height - 1;
  return beyond ? circle : std::nullopt;
}

std::vector<Detection> defaultRegions(const cv::Mat& src, int windowY0, int imageHeight, int ownY0, int ownY1,
                                      const DetectorParams& p) {
  const cv::Mat src8 = to8bit(src, p.mono16Shift);
  const cv::Mat smooth = smoothed(src8, p);
  const int w = smooth.cols, h = smooth.rows, f = p.cellSize;

  // Robust local background and noise: the median, over neighbouring cells, of each cell's mean and sigma.
  // A defect occupies a minority of the cells around it, so it raises neither its own background nor its
  // noise.
  cv::Mat mean8, std8, bg8, noise8;
  cellStats(smooth, f, mean8, std8);
  cv::medianBlur(mean8, bg8, p.backgroundCells);
  cv::medianBlur(std8, noise8, p.backgroundCells);
  if (p.backgroundOpeningCells > 0) {
    // Bright defects: the floor under them (opening); dark ones: the ceiling over them (closing); both
    // polarities keep the median. The noise is the quietest level around (opening), not a defect's edges.
    // Beyond the image's edges the noise is the edge's own (replicated), not continued as a ramp: the edges
    // of a scratch along the frame's end raise the sigma of its last cells, which point reflection extended
    // into a rising ramp that the opening kept (117 grey levels against 1 around; bottle pass 521 at seed
    // 51, whose scratch then lost its middle at the last lines).
    const bool top = windowY0 == 0, bottom = windowY0 + h >= imageHeight;
    if (p.polarity == DefectPolarity::kBright)
      openGrid(bg8, p.backgroundOpeningCells, cv::MORPH_OPEN, top, bottom);
    if (p.polarity == DefectPolarity::kDark)
      openGrid(bg8, p.backgroundOpeningCells, cv::MORPH_CLOSE, top, bottom);
    const int k = 2 * p.backgroundOpeningCells + 1;
    cv::morphologyEx(noise8, noise8, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)), cv::Point(-1, -1), 1,
                     cv::BORDER_REPLICATE);
  }
  const int ncx = mean8.cols, ncy = mean8.rows;
  const bool wantBright = p.polarity != DefectPolarity::kDark;
  const bool wantDark = p.polarity != DefectPolarity::kBright;

  // Thresholds per cell, then upsampled along x once per cell row (vertical interpolation happens per row).
  Workspace& ws = workspace();
  cv::Mat hiRows = scratch(ws.hiRows, ncy, w, CV_32F), loRows = scratch(ws.loRows, ncy, w, CV_32F);
  std::vector<Lerp> lx(static_cast<size_t>(w));
  for (int x = 0; x < w; ++x) lx[x] = cellLerp(x, f, ncx, w);
  std::vector<float> hiCell(static_cast<size_t>(ncx)), loCell(static_cast<size_t>(ncx));
  for (int cy = 0; cy < ncy; ++cy) {
    for (int cx = 0; cx < ncx; ++cx) {
      const double bg = bg8.at<std::uint8_t>(cy, cx);
      const double delta = std::max(p.minContrast, p.noiseK * noise8.at<std::uint8_t>(cy, cx) / kStdScale);
      hiCell[cx] = static_cast<float>(bg + delta);
      loCell[cx] = static_cast<float>(bg - delta);
    }
    float* hr = hiRows.ptr<float>(cy);
    float* lr = loRows.ptr<float>(cy);
    for (int x = 0; x < w; ++x) {
      const Lerp& l = lx[x];
      const int i1 = std::min(l.i0 + 1, ncx - 1);
      hr[x] = hiCell[l.i0] + l.w * (hiCell[i1] - hiCell[l.i0]);
      lr[x] = loCell[l.i0] + l.w * (loCell[i1] - loCell[l.i0]);
    }
  }

  const int cellsGlobalY = (imageHeight + f - 1) / f;
  const int cellY0 = windowY0 / f;
  cv::Mat mask = scratch(ws.mask, h, w, CV_8U);
  // thinLineMinLengthPx: the unsmoothed image against the same threshold (thin lines, see below).
  const bool wantLines = wantBright && p.thinLineMinLengthPx > 0.0;
  cv::Mat thinMask = wantLines ? scratch(ws.thinMask, h, w, CV_8U) : cv::Mat();
  for (int y = 0; y < h; ++y) {
    const Lerp ly = cellLerp(windowY0 + y, f, cellsGlobalY, imageHeight);
    // Outside the window's cells only inside the inexact margin (see contextRows()).
    const int c0 = std::clamp(ly.i0 - cellY0, 0, ncy - 1);
    const int c1 = std::clamp(ly.i0 + 1 - cellY0, 0, ncy - 1);
    const std::uint8_t* s = smooth.ptr<std::uint8_t>(y);
    std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    const float wy = ly.w;
    if (wantBright) {
      const float* a = hiRows.ptr<float>(c0);
      const float* b = hiRows.ptr<float>(c1);
      if (wantLines) {  // one threshold for the smoothed and the unsmoothed pixel
        const std::uint8_t* r = src8.ptr<std::uint8_t>(y);
        std::uint8_t* l = thinMask.ptr<std::uint8_t>(y);
        for (int x = 0; x < w; ++x) {
          const float t = a[x] + wy * (b[x] - a[x]);
          m[x] = static_cast<float>(s[x]) > t ? 255 : 0;
          l[x] = static_cast<float>(r[x]) > t ? 255 : 0;
        }
      } else {
        for (int x = 0; x < w; ++x) m[x] = static_cast<float>(s[x]) > a[x] + wy * (b[x] - a[x]) ? 255 : 0;
      }
    } else {
      std::memset(m, 0, static_cast<size_t>(w));
    }
    if (wantDark) {
      const float* a = loRows.ptr<float>(c0);
      const float* b = loRows.ptr<float>(c1);
      for (int x = 0; x < w; ++x)
        m[x] = static_cast<std::uint8_t>(m[x] |
                                         (static_cast<float>(s[x]) < a[x] + wy * (b[x] - a[x]) ? 255 : 0));
    }
  }
  if (p.closingRadius > 0) {
    const int k = 2 * p.closingRadius + 1;
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }

  std::vector<std::vector<cv::Point>> contours;
  bandedContours(mask, contours, cv::RETR_EXTERNAL);
  const double keepArea = p.reportDust ? std::min(p.minAreaPx, p.dustMinAreaPx) : p.minAreaPx;
  const int ctx = detail::contextRows(p);
  const bool windowEndsEarly = windowY0 + h < imageHeight;
  std::vector<Detection> out;
  for (int i = 0; i < static_cast<int>(contours.size()); ++i) {
    const cv::Rect rect = cv::boundingRect(contours[i]);
    const int top = rect.y + windowY0;
    if (top < ownY0 || top >= ownY1) continue;
    if (static_cast<double>(rect.area()) < keepArea) continue;  // cannot hold enough pixels: dust or noise
    // Where the frame cuts the region (it goes on beyond the frame's left, top, right, bottom side).
    const std::array<bool, 4> cutSides{rect.x == 0, rect.y == 0 && windowY0 == 0, rect.x + rect.width >= w,
                                       rect.y + rect.height >= h && windowY0 + h >= imageHeight};
    // The filled outline is drawn once, kOutlineBand px beyond the box: the region's pixels (AND the
    // mask: holes stay out) for its statistics, the outline for the edge tests.
    const cv::Rect roi =
        (rect + cv::Size(2 * kOutlineBand, 2 * kOutlineBand) - cv::Point(kOutlineBand, kOutlineBand)) &
        cv::Rect(0, 0, w, h);
    const cv::Mat filled = drawFilled(contours, i, roi);
    cv::Mat region;
    cv::bitwise_and(filled(rect - roi.tl()), mask(rect), region);
    Detection d;
    double smoothMean = 0.0, smoothMin = 0.0, smoothMax = 0.0;
    const bool wantPeak = p.maxPeakRatio > 0.0;
    d.areaPx = regionStats(contours, i, rect, src, region, d, smooth, &smoothMean,
                           wantPeak ? &smoothMin : nullptr, wantPeak ? &smoothMax : nullptr);
    if (d.areaPx < keepArea) continue;
    d.box = toBox(rect, windowY0);
    d.contour = toPoints(contours[i], windowY0);
    setOrientation(d, cvPoints(d.contour));
    const int ccx = std::min((rect.x + rect.width / 2) / f, ncx - 1);
    const int ccy = std::min((rect.y + rect.height / 2) / f, ncy - 1);
    const double bg = bg8.at<std::uint8_t>(ccy, ccx);
    const bool bright = smoothMean >= bg;
    d.contrast = std::abs(smoothMean - bg);
    const bool judged = d.areaPx >= p.minAreaPx;  // dust candidates are judged by their extent only
    // mergeThroughShading: a region the edge tests reject still joins the fragments it touches.
    auto keepAsBridge = [&](Detection& det) {
      det.bridge = true;
      det.clipped = windowEndsEarly && rect.y + rect.height > h - ctx;
      out.push_back(std::move(det));
    };
    // One line of a split region (`pts`, region coordinates) as a detection of its own; `other`: the other
    // line, whose shared pixels (a crossing) do not turn this one's direction.
    auto partOf = [&](const Detection& whole, const std::vector<cv::Point>& pts,
                      const std::vector<cv::Point>* other) {
      Detection part = whole;
      cv::Mat lineMask = cv::Mat::zeros(rect.size(), CV_8U);
      for (const cv::Point& q : pts) lineMask.at<std::uint8_t>(q) = 255;
      const cv::Rect lr = cv::boundingRect(lineMask) + rect.tl();
      cv::Mat lm = lineMask(lr - rect.tl());
      double minV = 0.0, maxV = 0.0;
      cv::minMaxLoc(src(lr), &minV, &maxV, nullptr, nullptr, lm);
      part.meanIntensity = cv::mean(src(lr), lm)[0];
      part.maxIntensity = maxV;
      part.areaPx = static_cast<double>(pts.size());
      part.box = toBox(lr, windowY0);
      const int lcx = std::min((lr.x + lr.width / 2) / f, ncx - 1);
      const int lcy = std::min((lr.y + lr.height / 2) / f, ncy - 1);
      part.contrast = std::abs(cv::mean(smooth(lr), lm)[0] - bg8.at<std::uint8_t>(lcy, lcx));
      std::vector<cv::Point> global = pts, hull;
      for (cv::Point& q : global) q += cv::Point(rect.x, rect.y + windowY0);
      cv::convexHull(global, hull);
      part.contour.clear();
      for (const cv::Point& q : hull) part.contour.push_back(PixelPoint{q.x, q.y});
      setOrientation(part, hull);
      if (p.splitOwnStrokeWidth && other) {
        // Its direction and elongation are its own stroke's, outside the crossing it shares: a thin
        // scratch's stub keeps a chunk of the wide one it ends on, which would turn its axis.
        cv::Mat otherMask = cv::Mat::zeros(rect.size(), CV_8U);
        for (const cv::Point& q : *other) otherMask.at<std::uint8_t>(q) = 255;
        std::vector<cv::Point> own, ownHull;
        for (const cv::Point& q : pts)
          if (!otherMask.at<std::uint8_t>(q)) own.push_back(q + cv::Point(rect.x, rect.y + windowY0));
        if (static_cast<double>(own.size()) >= p.minAreaPx) {
          cv::convexHull(own, ownHull);
          setOrientation(part, ownHull);
        }
      }
      part.bridge = false;
      part.clipped = windowEndsEarly && lr.y + lr.height > h - ctx;
      return part;
    };
    // The sharpness a region's outline needs: by its shape; a region cut by the frame's left or right
    // border has the shape of the cut, not its own, and needs at most the cut limit.
    auto sharpnessLimit = [&](bool elongated, bool cut) {
      const double byShape =
          elongated && p.minEdgeSharpnessElongated > 0.0 ? p.minEdgeSharpnessElongated : p.minEdgeSharpness;
      return cut && p.minEdgeSharpnessCut > 0.0 ? std::min(byShape, p.minEdgeSharpnessCut) : byShape;
    };
    // A part of the region (`pts`, region coordinates) judged alone: its outline's gradient (outlineGradient)
    // off the frame's sides and, with `other`, off the cut to the other part (within 3 px of its pixels),
    // over its median grey level above the background (a highlight may cover part of it and saturate).
    auto aloneSharpness = [&](const std::vector<cv::Point>& pts, const std::vector<cv::Point>* other) {
      const cv::Rect pr = cv::boundingRect(pts) + rect.tl();
      const cv::Rect proi =
          (pr + cv::Size(2 * kOutlineBand, 2 * kOutlineBand) - cv::Point(kOutlineBand, kOutlineBand)) &
          cv::Rect(0, 0, w, h);
      cv::Mat pf = cv::Mat::zeros(proi.size(), CV_8U);
      for (const cv::Point& q : pts) pf.at<std::uint8_t>(q + rect.tl() - proi.tl()) = 255;
      cv::Mat cutOff;
      if (other) {
        constexpr int kCutPx = 3;
        cv::Mat grown = cv::Mat::zeros(proi.height + 2 * kCutPx, proi.width + 2 * kCutPx, CV_8U);
        const cv::Rect inGrown(0, 0, grown.cols, grown.rows);
        for (const cv::Point& q : *other) {
          const cv::Point g = q + rect.tl() - proi.tl() + cv::Point(kCutPx, kCutPx);
          if (inGrown.contains(g)) grown.at<std::uint8_t>(g) = 255;
        }
        cv::dilate(grown, grown,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * kCutPx + 1, 2 * kCutPx + 1)));
        cutOff = grown(cv::Rect(kCutPx, kCutPx, proi.width, proi.height));
      }
      std::vector<std::uint8_t> levels;
      levels.reserve(pts.size());
      for (const cv::Point& q : pts) levels.push_back(smooth.at<std::uint8_t>(q + rect.tl()));
      std::nth_element(levels.begin(), levels.begin() + static_cast<std::ptrdiff_t>(levels.size() / 2),
                       levels.end());
      const int pcx = std::min((pr.x + pr.width / 2) / f, ncx - 1);
      const int pcy = std::min((pr.y + pr.height / 2) / f, ncy - 1);
      const double median = levels[levels.size() / 2], under = bg8.at<std::uint8_t>(pcy, pcx);
      const double level = bright ? median - under : under - median;
      return outlineGradient(pf, proi, smooth, windowY0 == 0, windowY0 + h >= imageHeight,
                             other ? &cutOff : nullptr) /
             std::max(1.0, level);
    };
    // With dentOnShadingGlint: whether a part (its pixels `pts`, region coordinates; its edgeSharpness set)
    // peaks like a glint, by the glint test of a whole region (its peak ratio over its own contrast).
    auto glintAlone = [&](Detection& part, const std::vector<cv::Point>& pts) {
      if (!p.dentOnShadingGlint || !wantPeak) return false;
      std::uint8_t peak = 0;
      for (const cv::Point& q : pts) peak = std::max(peak, smooth.at<std::uint8_t>(q + rect.tl()));
      const int pcx = std::min((part.box.x + part.box.width / 2) / f, ncx - 1);
      const int pcy = std::min((part.box.y - windowY0 + part.box.height / 2) / f, ncy - 1);
      const double under = bg8.at<std::uint8_t>(pcy, pcx);
      part.peakRatio = (bright ? peak - under : under - peak) / std::max(1.0, part.contrast);
      return part.peakRatio > p.maxPeakRatio && part.edgeSharpness < p.minPeakEdgeSharpness * part.peakRatio;
    };
    // Whether a part (as aloneSharpness) passes the sharpness test for its shape.
    auto sharpAlone = [&](Detection& part, const std::vector<cv::Point>& pts,
                          const std::vector<cv::Point>* other) {
      const bool cut = part.box.x == 0 || part.box.x + part.box.width >= w;
      part.edgeSharpness = aloneSharpness(pts, other);
      return part.edgeSharpness >= sharpnessLimit(part.elongation >= p.scratchElongation, cut);
    };
    // A region the shading tests reject may carry a scratch (a scratch across a highlight): with
    // splitBrightStrokeOnShading the stroke above the region's broad level is kept as a detection and the
    // rest dropped; otherwise the region is kept as a bridge (mergeThroughShading) or dropped.
    auto reject = [&](Detection& det, bool bridge) {
      if (p.splitDentOnShading && bright && judged) {
        const std::vector<cv::Point> dent =
            dentOnShading(region, rect, contours[i], smooth, windowY0 == 0, windowY0 + h >= imageHeight, p);
        if (!dent.empty()) {
          Detection part = partOf(det, dent, nullptr);
          // Judged alone: its outline must be as steep as any region's (a cut one's limit where cut), and
          // it must not peak like a glint (with dentOnShadingGlint).
          part.edgeSharpness = aloneSharpness(dent, nullptr);
          if (!glintAlone(part, dent) &&
              part.edgeSharpness >=
                  sharpnessLimit(false, part.box.x == 0 || part.box.x + part.box.width >= w)) {
            out.push_back(std::move(part));
            return;
          }
        }
      }
      if (p.splitBrightStrokeOnShading && p.splitBrightStrokeGrey > 0.0 && judged) {
        const auto lines = splitBrightStroke(region, smooth(rect), p.splitBrightStrokeGrey, p);
        if (lines.size() == 2) {
          out.push_back(partOf(det, lines[1], nullptr));
          return;
        }
      }
      if (p.splitCrossingOnShading && p.splitMinAngleDeg > 0.0 && judged && det.areaPx >= 2.0 * p.minAreaPx) {
        const auto lines = p.splitBySkeleton ? splitCrossingSkeleton(region, det, cutSides, p)
                                             : splitCrossingLines(region, det, p);
        if (lines.size() == 2) {
          bool kept = false;
          for (int k = 0; k < 2; ++k) {
            Detection part = partOf(det, lines[k], &lines[1 - k]);
            if (!sharpAlone(part, lines[k], &lines[1 - k])) continue;
            out.push_back(std::move(part));
            kept = true;
          }
          if (kept) return;
        }
      }
      if (bridge && p.mergeThroughShading) keepAsBridge(det);
    };
    // With cutDentAtFrameEnd: whether the region is a dent's cap cut by the frame's first or last line
    // (cutDentCircle: one arc off that line, its circle's centre beyond it).
    auto cutDentAtEnd = [&] {
      return p.cutDentAtFrameEnd && (cutSides[1] || cutSides[3]) &&
             cutDentCircle(d, w, imageHeight).has_value();
    };
    bool weakStep = false;  // kept by minEdgeStepCut only: its rim must then be as steep as a cut dent's
    if (p.minEdgeStep > 0.0 && judged) {
      const double step = edgeStep(filled, roi, smooth);
      // A region cut by the frame's left or right border keeps only part of its outline (a dent's rim may
      // lie beyond the border, the threshold then cuts its fading flank): a lower limit where set; the
      // sharpness test then asks for at least its cut limit.
      const bool cut = rect.x == 0 || rect.x + rect.width >= w;
      const double stepLimit =
          cut && p.minEdgeStepCut > 0.0 ? std::min(p.minEdgeStep, p.minEdgeStepCut) : p.minEdgeStep;
      if ((bright ? step : -step) < stepLimit) {  // shading, not a defect
        reject(d, true);
        continue;
      }
      weakStep = (bright ? step : -step) < p.minEdgeStep;
    }
    if (p.minEdgeSharpness > 0.0 && judged) {
      d.edgeSharpness = outlineGradient(filled, roi, smooth, windowY0 == 0, windowY0 + h >= imageHeight) /
                        std::max(1.0, d.contrast);
      const bool elongated = d.elongation >= p.scratchElongation;
      // A region cut by the frame's left or right border has the shape of the cut, not its own (a dent
      // cut down its length looks elongated); with cutDentAtFrameEnd so has a dent's cap at the frame's
      // first or last line.
      const bool cut = rect.x == 0 || rect.x + rect.width >= w || cutDentAtEnd();
      double limit = sharpnessLimit(elongated, cut);
      // Kept by the border's lower step limit: the weaker step is only a defect's behind a rim as steep as
      // the cut limit asks, whatever the region's shape (a compact highlight cut by the border passes the
      // compact limit).
      if (weakStep) limit = std::max(limit, p.minEdgeSharpnessCut);
      if (d.edgeSharpness < limit) {  // a specular highlight, not a defect
        reject(d, true);
        continue;
      }
    }
    if (wantPeak && judged) {
      d.peakRatio = (bright ? smoothMax - bg : bg - smoothMin) / std::max(1.0, d.contrast);
      const bool elongated = d.elongation >= p.scratchElongation;
      if (p.maxPeakRatioAcross > 0.0 && elongated && d.peakRatio > p.maxPeakRatio)
        d.peakRatioAcross = acrossPeakRatio(region, rect, smooth, bg8, f, windowY0, d, bright);
      // A scratch fading along its length is peaked along it only: flat across its slices.
      const bool fading = d.peakRatioAcross > 0.0 && d.peakRatioAcross <= p.maxPeakRatioAcross;
      // A glint: the lobe peaks in its middle and its flanks are a small part of the peak's height. A peaked
      // region with walls steep for its peak (a dent cut by the frame, showing its bright ring) is kept.
      const bool glint =
          d.peakRatio > p.maxPeakRatio && !fading && d.edgeSharpness < p.minPeakEdgeSharpness * d.peakRatio;
      // A blunt, peaked elongated region: a highlight (a dent is as blunt but flat inside its ring).
      const bool blunt = p.maxPeakRatioBlunt > 0.0 && elongated && d.peakRatio > p.maxPeakRatioBlunt &&
                         d.edgeSharpness < p.bluntEdgeSharpness;
      if (glint || blunt) {
        reject(d, false);  // a glint joins nothing
        continue;
      }
    }
    d.clipped = windowEndsEarly && rect.y + rect.height > h - ctx;
    std::vector<std::vector<cv::Point>> lines;
    if (p.splitBlobRadiusPx > 0 && judged) lines = splitBlobAndStroke(region, cutSides, p);
    if (lines.empty() && p.splitOverlappingDents && judged)
      lines = splitOverlappingDisks(region, cutSides, p);
    if (lines.empty() && p.splitBrightStrokeGrey > 0.0 && judged)
      lines = splitBrightStroke(region, smooth(rect), p.splitBrightStrokeGrey, p);
    if (lines.empty() && p.splitMinAngleDeg > 0.0 && judged && d.areaPx >= 2.0 * p.minAreaPx)
      lines = p.splitBySkeleton ? splitCrossingSkeleton(region, d, cutSides, p)
                                : splitCrossingLines(region, d, p);
    if (lines.size() == 2 && p.judgeSplitParts) {
      // A part that fails alone is no defect (a highlight a scratch ends in); the other is kept alone.
      Detection part0 = partOf(d, lines[0], &lines[1]), part1 = partOf(d, lines[1], &lines[0]);
      const bool keep0 = sharpAlone(part0, lines[0], &lines[1]);
      const bool keep1 = sharpAlone(part1, lines[1], &lines[0]);
      if (keep0 != keep1) {
        Detection kept = partOf(d, keep0 ? lines[0] : lines[1], nullptr);
        kept.edgeSharpness = (keep0 ? part0 : part1).edgeSharpness;
        out.push_back(std::move(kept));
        continue;
      }
      if (!keep0) lines.clear();  // both fail alone: the region, which passed, stays whole
    }
    if (lines.size() == 2) {
      const long long key = (static_cast<long long>(top) << 32) | (static_cast<long long>(rect.x) << 16) |
                            (rect.width & 0xffff);
      for (int k = 0; k < 2; ++k) {
        Detection part = partOf(d, lines[k], &lines[1 - k]);
        part.splitGroup = key;
        part.splitLine = k;
        out.push_back(std::move(part));
      }
      continue;
    }
    out.push_back(std::move(d));
  }
  if (wantLines) {
    // Thin lines (DetectorParams::thinLineMinLengthPx): a scratch a pixel or two wide keeps only a third of
    // its height through the 5 x 5 smoothing, and only its brightest dashes cross the threshold there, each
    // too small to be judged. In the unsmoothed image it crosses the same threshold along its length, in
    // dashes where it is thinner than a pixel. Outside the boxes of the regions judged above (those are
    // theirs; the dashes too small to be judged stay), that mask's pixels at most kJoinPx apart (in x and
    // in y) are one group. A group is a line where it is long, at most kMaxMeanWidthPx wide on average,
    // elongated like a scratch twice over, and a ridge (below). Noise does not line up over that length. The
    // pixels left are few (116-154 of a 10 Mpx window on the throughput benchmark's frames), so they are
    // grouped as points; a window with more than kMaxPointShare of its pixels left is noise and has no lines.
    constexpr int kJoinPx = 7;
    constexpr double kMaxMeanWidthPx = 4.0;
    constexpr int kSidePx = 4;
    constexpr double kMinRidge = 0.5;
    constexpr double kMaxPointShare = 0.01;
    const cv::Rect frame(0, 0, w, h);
    for (const Detection& d : out)
      if (d.areaPx >= p.minAreaPx)
        thinMask(cv::Rect(d.box.x, d.box.y - windowY0, d.box.width, d.box.height) & frame).setTo(0);
    std::vector<cv::Point> left;
    const size_t maxPoints = static_cast<size_t>(kMaxPointShare * static_cast<double>(w) * h);
    for (int y = 0; y < h && left.size() <= maxPoints; ++y) {
      const std::uint8_t* l = thinMask.ptr<std::uint8_t>(y);
      for (const void* q = std::memchr(l, 255, static_cast<size_t>(w)); q != nullptr;) {
        const int x = static_cast<int>(static_cast<const std::uint8_t*>(q) - l);
        left.emplace_back(x, y);
        q = x + 1 < w ? std::memchr(l + x + 1, 255, static_cast<size_t>(w - x - 1)) : nullptr;
      }
    }
    if (left.size() > maxPoints) left.clear();
    // Union-find over the points; cells of kJoinPx + 1 px hold the candidates within kJoinPx.
    std::vector<int> parent(left.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto findRoot = [&](int a) {
      while (parent[static_cast<size_t>(a)] != a) {
        parent[static_cast<size_t>(a)] = parent[static_cast<size_t>(parent[static_cast<size_t>(a)])];
        a = parent[static_cast<size_t>(a)];
      }
      return a;
    };
    constexpr int kCell = kJoinPx + 1;
    const long long cellsX = w / kCell + 1;
    std::unordered_map<long long, std::vector<int>> cells;
    for (size_t k = 0; k < left.size(); ++k)
      cells[(left[k].y / kCell) * cellsX + left[k].x / kCell].push_back(static_cast<int>(k));
    for (size_t k = 0; k < left.size(); ++k) {
      const cv::Point a = left[k];
      for (int cy = a.y / kCell - 1; cy <= a.y / kCell + 1; ++cy)
        for (int cx = a.x / kCell - 1; cx <= a.x / kCell + 1; ++cx) {
          const auto it = cells.find(static_cast<long long>(cy) * cellsX + cx);
          if (cx < 0 || it == cells.end()) continue;
          for (int o : it->second) {
            const cv::Point b = left[static_cast<size_t>(o)];
            if (std::abs(b.x - a.x) <= kJoinPx && std::abs(b.y - a.y) <= kJoinPx)
              parent[static_cast<size_t>(findRoot(o))] = findRoot(static_cast<int>(k));
          }
        }
    }
    // Each group under its root's index: visited in index order, the same in every run.
    std::vector<std::vector<cv::Point>> groups(left.size());
    for (size_t k = 0; k < left.size(); ++k)
      groups[static_cast<size_t>(findRoot(static_cast<int>(k)))].push_back(left[k]);
    for (std::vector<cv::Point>& pts : groups) {
      const double area = static_cast<double>(pts.size());
      if (area < p.minAreaPx) continue;  // also every index that is no root
      const cv::Rect bb = cv::boundingRect(pts);
      const double extent = std::hypot(bb.width, bb.height);
      if (extent < p.thinLineMinLengthPx || area > kMaxMeanWidthPx * extent) continue;
      const int top = bb.y + windowY0;
      if (top < ownY0 || top >= ownY1) continue;
      cv::Mat own = cv::Mat::zeros(bb.size(), CV_8U);
      for (const cv::Point& q : pts) own.at<std::uint8_t>(q - bb.tl()) = 255;
      for (cv::Point& q : pts) q.y += windowY0;
      Detection d;
      setOrientation(d, pts);
      if (d.elongation < 2.0 * p.scratchElongation) continue;
      // A ridge: most of its pixels stand minContrast / 2 above the image kSidePx to either side across it.
      // The top of a ramp is not one (a band of shading along the frame's end rises to its last line).
      const cv::Point off(cvRound(-kSidePx * std::sin(d.orientedBox.angle)),
                          cvRound(kSidePx * std::cos(d.orientedBox.angle)));
      int ridge = 0;
      for (const cv::Point& q : pts) {
        const cv::Point wq(q.x, q.y - windowY0);
        const cv::Point s1 = wq + off, s2 = wq - off;
        if (!frame.contains(s1) || !frame.contains(s2)) continue;
        const double side = std::max(src8.at<std::uint8_t>(s1), src8.at<std::uint8_t>(s2));
        if (src8.at<std::uint8_t>(wq) - side >= 0.5 * p.minContrast) ++ridge;
      }
      if (ridge < kMinRidge * area) continue;
      std::vector<cv::Point> hull;
      cv::convexHull(pts, hull);
      for (const cv::Point& q : hull) d.contour.push_back(PixelPoint{q.x, q.y});
      double minV = 0.0, maxV = 0.0;
      cv::minMaxLoc(src(bb), &minV, &maxV, nullptr, nullptr, own);
      d.meanIntensity = cv::mean(src(bb), own)[0];
      d.maxIntensity = maxV;
      d.areaPx = area;
      d.box = toBox(bb, windowY0);
      const int ccx = std::min((bb.x + bb.width / 2) / f, ncx - 1);
      const int ccy = std::min((bb.y + bb.height / 2) / f, ncy - 1);
      d.contrast = std::max(0.0, cv::mean(src8(bb), own)[0] - bg8.at<std::uint8_t>(ccy, ccx));
      d.clipped = windowEndsEarly && bb.y + bb.height > h - ctx;
      out.push_back(std::move(d));
    }
  }
  return out;
}

// ---- stage 2 ----------------------------------------------------------------------------------------------

// Solidity from the outline's convex hull; the elongation was set with the outline (setOrientation).
void shapeFeatures(Detection& d, bool pixelArea) {
  const std::vector<cv::Point> pts = cvPoints(d.contour);
  if (pts.empty()) return;
  std::vector<cv::Point> hull;
  cv::convexHull(pts, hull);
  const double hullArea = cv::contourArea(hull);
  const double hullLen = cv::arcLength(hull, true);
  const double hullPixels = pixelArea ? hullArea + hullLen / 2.0 + 1.0 : hullArea;
  d.solidity = hullPixels > 0.0 ? std::min(1.0, d.areaPx / hullPixels) : 1.0;
}

bool boxOrder(const Detection& a, const Detection& b) {
  if (a.box.y != b.box.y) return a.box.y < b.box.y;
  if (a.box.x != b.box.x) return a.box.x < b.box.x;
  if (a.box.width != b.box.width) return a.box.width < b.box.width;
  if (a.box.height != b.box.height) return a.box.height < b.box.height;
  return a.areaPx < b.areaPx;
}

// The distance between two convex outlines (0 when they overlap): between disjoint convex polygons it is
// reached from a vertex of one to the other.
double outlineGap(const std::vector<cv::Point>& a, const std::vector<cv::Point>& b) {
  if (a.size() < 3 || b.size() < 3) return 0.0;  // degenerate: no better than the boxes
  double best = 1e30;
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<cv::Point>& from = pass == 0 ? a : b;
    const std::vector<cv::Point>& to = pass == 0 ? b : a;
    for (const cv::Point& q : from) {
      const double d =
          cv::pointPolygonTest(to, cv::Point2f(static_cast<float>(q.x), static_cast<float>(q.y)), true);
      if (d >= 0.0) return 0.0;
      best = std::min(best, -d);
    }
  }
  return best;
}

constexpr double kDentOverStroke = 3.0;

std::vector<Detection> mergeFragments(std::vector<Detection> dets, const DetectorParams& p) {
  const int n = static_cast<int>(dets.size());
  if (n < 2) return dets;
  UnionFind uf(n);
  // Shape of each fragment for the relative distance: compact fragments (arcs of a dent's ring) reach a
  // fraction of their own size; elongated ones (scratch dashes) only join a collinear elongated one.
  struct Shape {
    bool compact = true;
    double size = 0.0;  // longer box side
    cv::Point2f centre;
    cv::Point2f axis;  // unit direction of the long side
    double halfWidth = 0.0;
    double halfLength = 0.0;
    double elongation = 1.0;
    bool solid = false;  // solidity at least pitSolidity
    // Tip and outward direction at each end (0: the -axis end, 1: the +axis end).
    cv::Point2f endPos[2], endDir[2];
  };
  std::vector<Shape> shapes(static_cast<size_t>(n));
  int largest = 0;
  for (int i = 0; i < n; ++i) {
    const Detection& d = dets[i];
    if (d.defectClass == DefectClass::kDust || d.bridge) continue;  // a shading region joins by distance only
    largest = std::max({largest, d.box.width, d.box.height});
    Shape& sh = shapes[i];
    sh.size = std::max(d.box.width, d.box.height);
    sh.elongation = d.elongation;
    if (!d.contour.empty())
      sh.axis = cv::Point2f(static_cast<float>(std::cos(d.orientedBox.angle)),
                            static_cast<float>(std::sin(d.orientedBox.angle)));
    if (p.mergeRelative <= 0.0 || d.contour.empty()) continue;
    const Detection::OrientedBox& o = d.orientedBox;
    sh.compact = d.elongation < p.scratchElongation;
    sh.solid = d.solidity >= p.pitSolidity;
    sh.axis = cv::Point2f(static_cast<float>(std::cos(o.angle)), static_cast<float>(std::sin(o.angle)));
    sh.centre = cv::Point2f(static_cast<float>(o.cx), static_cast<float>(o.cy));
    sh.halfWidth = 0.5 * (o.width + 1.0);
    sh.halfLength = 0.5 * o.length;
    for (int e = 0; e < 2; ++e) {
      const float sgn = e == 0 ? -1.0f : 1.0f;
      sh.endPos[e] = sh.centre + sh.axis * static_cast<float>(sgn * sh.halfLength);
      sh.endDir[e] = sh.axis * sgn;
    }
    if (p.mergeEndTangent && !sh.compact) {
      // A curved fragment's ends turn away from its chord: read each end's tangent from the outline
      // points near it (two windows of a tenth of its length, at least three widths) and its tip from the
      // outermost one.
      // The stroke's width from its area (the rectangle's width of a curved fragment is its bulge).
      const double strokeWidth = d.areaPx / std::max(1.0, static_cast<double>(o.length));
      const double endLen = std::min(0.5 * sh.halfLength, std::max(3.0 * strokeWidth, 0.1 * o.length));
      for (int e = 0; e < 2; ++e) {
        const float sgn = e == 0 ? -1.0f : 1.0f;
        // The secant between the centroids of the outline's points in the last two end windows (the
        // centroids average the stroke's two edges).
        cv::Point2f c0(0.0f, 0.0f), c1(0.0f, 0.0f);
        int n0 = 0, n1 = 0;
        double tipT = -1e30;
        for (const PixelPoint& q : d.contour) {
          const cv::Point2f pt(static_cast<float>(q.x), static_cast<float>(q.y));
          const double t = sgn * (pt - sh.centre).dot(sh.axis);
          if (t > tipT) {
            tipT = t;
            sh.endPos[e] = pt;
          }
          if (t >= sh.halfLength - endLen) {
            c1 += pt;
            ++n1;
          } else if (t >= sh.halfLength - 2.0 * endLen) {
            c0 += pt;
            ++n0;
          }
        }
        if (n0 == 0 || n1 == 0) continue;
        const cv::Point2f dir = c1 * (1.0f / n1) - c0 * (1.0f / n0);
        const double len = cv::norm(dir);
        if (len > 1e-3 && dir.dot(sh.axis * sgn) > 0.0f) sh.endDir[e] = dir * static_cast<float>(1.0 / len);
      }
    }
  }
  // Whether a and b are dashes of one scratch within `reach`: collinear, or (mergeCurveTurnDeg) on one
  // smooth curve.
  auto dashes = [&](const Shape& a, const Shape& b, double reach) {
    {
      // Collinear dashes: parallel within ~15 degrees, each centre on the other's axis line.
      if (std::abs(a.axis.dot(b.axis)) >= 0.966f) {
        const cv::Point2f d = b.centre - a.centre;
        const double offA = std::abs(d.x * a.axis.y - d.y * a.axis.x);
        const double offB = std::abs(d.x * b.axis.y - d.y * b.axis.x);
        const double tol = std::max(a.halfWidth, b.halfWidth) + 3.0;
        if (offA <= tol && offB <= tol) return true;
      }
      if (p.mergeCurveTurnDeg <= 0.0) return false;
      // Dashes of one curved scratch: the gap between their nearest ends continues both smoothly (a
      // circular arc turns by the same angle at either end of a chord), each turning by at most
      // mergeCurveTurnDeg; and the gap is no longer than the reach.
      const double cosTurn = std::cos(p.mergeCurveTurnDeg * CV_PI / 180.0);
      double best = 1e30;
      cv::Point2f ea, eb, ua, ub;
      for (int sa = -1; sa <= 1; sa += 2)
        for (int sb = -1; sb <= 1; sb += 2) {
          const int ia = sa > 0 ? 1 : 0, ib = sb > 0 ? 1 : 0;
          const cv::Point2f pa = a.endPos[ia];
          const cv::Point2f pb = b.endPos[ib];
          const double dist = cv::norm(pb - pa);
          if (dist < best) {
            best = dist;
            ea = pa;
            eb = pb;
            ua = a.endDir[ia];   // out of a at its end
            ub = -b.endDir[ib];  // into b at its end
          }
        }
      if (best > reach) return false;
      if (best < 1.0) return ua.dot(ub) >= 2.0 * cosTurn * cosTurn - 1.0;
      const cv::Point2f g = (eb - ea) * static_cast<float>(1.0 / best);
      if (ua.dot(g) >= cosTurn && g.dot(ub) >= cosTurn) return true;
      if (!p.mergeCurveArc) return false;
      // One arc bending one way: a fragment's direction is its chord, which at the end facing the gap lags
      // the curve's tangent by half the fragment's own bend, so one end may turn by up to 1.5x the limit
      // while the two together stay within twice it (turns under 2 degrees count as either way).
      const double turnA = std::atan2(ua.x * g.y - ua.y * g.x, ua.dot(g)) * 180.0 / CV_PI;
      const double turnB = std::atan2(g.x * ub.y - g.y * ub.x, g.dot(ub)) * 180.0 / CV_PI;
      const bool oneWay = turnA * turnB >= 0.0 || std::min(std::abs(turnA), std::abs(turnB)) < 2.0;
      const double limit = p.mergeCurveTurnDeg;
      return oneWay && std::max(std::abs(turnA), std::abs(turnB)) <= 1.5 * limit &&
             std::abs(turnA) + std::abs(turnB) <= 2.0 * limit;
    }
  };
  // A solid dent's rim pieces and ring arcs lie around its centre at about one distance (their width
  // apart); a scratch that passes the dent spans a range of distances as long as itself.
  auto passesBy = [&](int dent, int other) {
    const Shape &c = shapes[dent], &o = shapes[other];
    if (p.mergeRadialSpreadRatio <= 0.0 || !c.compact || !c.solid || o.compact) return false;
    double lo = 1e30, hi = 0.0;
    for (const PixelPoint& q : dets[other].contour) {
      const double r = std::hypot(q.x - c.centre.x, q.y - c.centre.y);
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    return hi - lo > p.mergeRadialSpreadRatio * c.size;
  };
  // Within the fixed distance the dent must also be far wider than the scratch's stroke: a wide scratch's
  // piece cut off by the frame's side is compact and solid too (35 x 29 px beside a scratch 30 px wide,
  // bottle pass 418 at seed 11), and belongs to it.
  auto passesNear = [&](int dent, int other) {
    const Detection &c = dets[dent], &o = dets[other];
    const double strokeWidth = o.areaPx / std::max(1.0, o.orientedBox.length);
    return std::min(c.box.width, c.box.height) >= kDentOverStroke * strokeWidth && passesBy(dent, other);
  };
  auto relativeReach = [&](int i, int j) {
    const Shape &a = shapes[i], &b = shapes[j];
    if (p.mergeRelative <= 0.0) return 0.0;
    const double reach = p.mergeRelative * std::max(a.size, b.size);
    if (!a.compact && !b.compact) return dashes(a, b, reach) ? reach : 0.0;
    // Two solid regions of comparable size (a whole dent, a whole stroke) are two defects: the compact
    // reach gathers the arcs of one ring, which are hollow, and the small pieces of its rim.
    const bool wholeApart = p.mergeSolidApartRatio > 0.0 && a.solid && b.solid &&
                            std::min(a.size, b.size) >= p.mergeSolidApartRatio * std::max(a.size, b.size);
    const bool twoDefects = wholeApart || passesBy(i, j) || passesBy(j, i);
    const double compactReach =
        twoDefects ? 0.0 : p.mergeRelative * std::max(a.compact ? a.size : 0.0, b.compact ? b.size : 0.0);
    // A dash too short to be elongated like a scratch, yet clearly directed, that continues a scratch is
    // part of it (a faint curved scratch breaks into dashes of any length).
    if (p.mergeDashMinElongation > 0.0 && a.compact != b.compact &&
        (a.compact ? a.elongation : b.elongation) >= p.mergeDashMinElongation && dashes(a, b, reach))
      return std::max(reach, compactReach);
    return compactReach;
  };
  // Lines split from one region (crossing scratches) stay apart, also through a fragment near both.
  std::vector<std::vector<std::pair<long long, int>>> splitTags(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    if (dets[i].splitGroup >= 0) splitTags[i].emplace_back(dets[i].splitGroup, dets[i].splitLine);
  auto compatible = [&](int i, int j) {
    const auto &a = splitTags[uf.find(i)], &b = splitTags[uf.find(j)];
    for (const auto& x : a)
      for (const auto& y : b)
        if (x.first == y.first && x.second != y.second) return false;
    return true;
  };
  std::vector<std::vector<cv::Point>> hulls(static_cast<size_t>(n));
  const double cosScratchAngle = std::cos(p.mergeMaxScratchAngleDeg * CV_PI / 180.0);
  auto hullOf = [&](int i) -> const std::vector<cv::Point>& {
    if (hulls[i].empty() && !dets[i].contour.empty()) cv::convexHull(cvPoints(dets[i].contour), hulls[i]);
    return hulls[i];
  };
  // The reach of the largest region bounds every gap (sorted by top row, so a sweep suffices).
  const double maxGap = std::max(p.mergeDistancePx, p.mergeRelative * largest);
  for (int i = 0; i < n; ++i) {
    if (dets[i].defectClass == DefectClass::kDust) continue;
    const PixelBox& a = dets[i].box;
    for (int j = i + 1; j < n; ++j) {
      const PixelBox& b = dets[j].box;
      if (b.y - a.bottom() > maxGap) break;  // sorted by top row: no later box can come closer
      if (dets[j].defectClass == DefectClass::kDust) continue;
      const double dx = std::max({0, b.x - a.right(), a.x - b.right()});
      const double dy = std::max({0, b.y - a.bottom(), a.y - b.bottom()});
      const double gap = std::max(dx, dy);
      // The fixed distance between a scratch and another region is measured between their outlines: a
      // long diagonal scratch's box covers much surface it does not (a dash of another scratch crossing it
      // lies inside its box).
      // Two scratches at an angle are two defects that come close (one crossing near the other's dash),
      // not fragments of one: they join only as dashes (relativeReach).
      const bool scratchA = !dets[i].bridge && shapes[i].elongation >= p.scratchElongation,
                 scratchB = !dets[j].bridge && shapes[j].elongation >= p.scratchElongation;
      const bool atAngle = p.mergeMaxScratchAngleDeg > 0.0 && scratchA && scratchB &&
                           std::abs(shapes[i].axis.dot(shapes[j].axis)) < cosScratchAngle;
      // A scratch ending by a whole dent or passing it is a defect of its own (mergeRadialSpreadNear).
      const bool passing = p.mergeRadialSpreadNear && gap <= p.mergeDistancePx && !dets[i].bridge &&
                           !dets[j].bridge && (passesNear(i, j) || passesNear(j, i));
      const bool nearEnough = gap <= p.mergeDistancePx && !atAngle && !passing &&
                              (!p.mergeOutlineGap || !(scratchA || scratchB) ||
                               outlineGap(hullOf(i), hullOf(j)) <= p.mergeDistancePx);
      // A shading region only joins what its outline comes within the fixed distance of.
      const double reach =
          dets[i].bridge || dets[j].bridge ? 0.0 : relativeReach(i, j);  // 0: no relative rule joins them
      if ((nearEnough || (reach > 0.0 && gap <= reach)) && compatible(i, j)) {
        const int ri = uf.find(i), rj = uf.find(j);
        uf.unite(ri, rj);
        const int root = uf.find(ri), other = root == ri ? rj : ri;
        if (root != other) {
          auto& t = splitTags[root];
          t.insert(t.end(), splitTags[other].begin(), splitTags[other].end());
        }
      }
    }
  }
  std::vector<std::vector<int>> groups(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) groups[uf.find(i)].push_back(i);
  std::vector<Detection> out;
  for (int r = 0; r < n; ++r) {
    std::vector<int> g;  // shading regions only join fragments; they are no part of the defect
    for (int i : groups[r])
      if (!dets[i].bridge) g.push_back(i);
    if (g.empty()) continue;
    if (g.size() == 1) {
      out.push_back(std::move(dets[g[0]]));
      continue;
    }
    Detection m;
    int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;
    double area = 0.0, sumMean = 0.0, sumContrast = 0.0, maxI = 0.0;
    std::vector<cv::Point> pts;
    for (int i : g) {
      const Detection& d = dets[i];
      x0 = std::min(x0, d.box.x);
      y0 = std::min(y0, d.box.y);
      x1 = std::max(x1, d.box.right());
      y1 = std::max(y1, d.box.bottom());
      area += d.areaPx;
      sumMean += d.meanIntensity * d.areaPx;
      sumContrast += d.contrast * d.areaPx;
      maxI = std::max(maxI, d.maxIntensity);
      m.edgeSharpness = std::max(m.edgeSharpness, d.edgeSharpness);
      m.peakRatio = std::max(m.peakRatio, d.peakRatio);
      m.peakRatioAcross = std::max(m.peakRatioAcross, d.peakRatioAcross);
      m.clipped = m.clipped || d.clipped;
      for (const auto& q : d.contour) pts.emplace_back(q.x, q.y);
    }
    std::vector<cv::Point> hull;
    cv::convexHull(pts, hull);
    m.box = PixelBox{x0, y0, x1 - x0, y1 - y0};
    m.areaPx = area;
    m.meanIntensity = area > 0 ? sumMean / area : 0.0;
    m.contrast = area > 0 ? sumContrast / area : 0.0;
    m.maxIntensity = maxI;
    m.contour.reserve(hull.size());
    for (const auto& q : hull) m.contour.push_back(PixelPoint{q.x, q.y});
    setOrientation(m, hull);
    shapeFeatures(m, true);
    out.push_back(std::move(m));
  }
  std::sort(out.begin(), out.end(), boxOrder);
  return out;
}

double clamp01(double v) {
  return std::min(1.0, std::max(0.0, v));
}

}  // namespace

namespace detail {

int contextRows(const DetectorParams& p) {
  const int f = p.cellSize;
  const int gr = p.gaussianKernel / 2;
  int rows = 0;
  if (p.strategy == DetectorStrategy::kPaper) {
    rows = gr + 4;  // Sobel 1 + non-maximum suppression 1 + slack
  } else {
    // First/last cell row of a window is inexact (smoothing), the median spreads that by backgroundCells / 2
    // cells, interpolation by one more; closing by 2 * radius.
    // The background opening spreads it by 2 * backgroundOpeningCells cells more.
    rows = (p.backgroundCells / 2 + 2 + 2 * p.backgroundOpeningCells) * f + gr + 2 * p.closingRadius + 2;
  }
  return (rows + f - 1) / f * f;
}

Result<std::vector<Detection>> detectRegionsInWindow(const ImageView& window, int windowY0, int imageHeight,
                                                     int ownY0, int ownY1, const DetectorParams& params) {
  assert(windowY0 % params.cellSize == 0);
  if (window.empty()) return std::vector<Detection>{};
  try {
    const cv::Mat src = wrap(window);
    return params.strategy == DetectorStrategy::kPaper
               ? paperRegions(src, windowY0, imageHeight, ownY0, ownY1, params)
               : defaultRegions(src, windowY0, imageHeight, ownY0, ownY1, params);
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kInternal, std::string("OpenCV failed: ") + e.what())
        .withContext("detecting defects");
  } catch (const std::bad_alloc&) {
    return Error(ErrorCode::kLimitExceeded, "out of memory").withContext("detecting defects");
  }
}

std::vector<Detection> finalizeDetections(std::vector<Detection> raw, const DetectorParams& p, int imageWidth,
                                          int imageHeight) {
  // A fixed order first: streaming delivers tiles in any order, and merging sums floating-point values.
  std::sort(raw.begin(), raw.end(), boxOrder);
  const bool isDefault = p.strategy == DetectorStrategy::kDefault;
  // Solidity once per region (the merging reads it; a merged detection computes its own).
  // A particle at the image's edge spreads one pixel further towards it (the smoothing reflects the image
  // there; a speck 5 rows tall at a frame's last rows gave a box of 8, mouse pass 288 at seed 73).
  auto extent = [](int size, int start, int limit) {
    return size - (start <= 0 || start + size >= limit ? 1 : 0);
  };
  for (auto& d : raw) {
    shapeFeatures(d, isDefault);
    if (isDefault &&
        (d.areaPx < p.minAreaPx || (extent(d.box.width, d.box.x, imageWidth) <= p.dustMaxExtentPx &&
                                    extent(d.box.height, d.box.y, imageHeight) <= p.dustMaxExtentPx)))
      d.defectClass = DefectClass::kDust;
  }
  std::vector<Detection> dets =
      isDefault && p.mergeDistancePx >= 0.0 ? mergeFragments(std::move(raw), p) : std::move(raw);
  std::vector<Detection> kept;
  kept.reserve(dets.size());
  for (auto& d : dets) {
    const double areaScore = p.minAreaPx > 0 ? clamp01(d.areaPx / (4.0 * p.minAreaPx)) : 1.0;
    if (d.defectClass == DefectClass::kDust) {
      d.score = 0.5 * (0.6 * clamp01(d.contrast / (3.0 * std::max(1.0, p.minContrast))) + 0.4 * areaScore);
      continue;
    }
    if (d.elongation >= p.scratchElongation) {
      d.defectClass = DefectClass::kScratch;
      if (isDefault && p.classifyCutDents && !d.clipped)
        if (auto c = cutDentCircle(d, imageWidth, imageHeight)) {
          d.defectClass = DefectClass::kPit;
          d.centreX = c->cx;
          d.centreY = c->cy;
          d.circleRadiusPx = c->r;
        }
    } else if (d.solidity >= p.pitSolidity)
      d.defectClass = DefectClass::kPit;
    else
      d.defectClass = DefectClass::kOther;
    d.score = isDefault ? 0.6 * clamp01(d.contrast / (3.0 * std::max(1.0, p.minContrast))) + 0.4 * areaScore
                        : areaScore;
  }
  for (auto& d : dets) {
    if (d.bridge) continue;  // rejected as shading (mergeThroughShading with merging off)
    if (p.maxAreaPx > 0.0 && d.areaPx > p.maxAreaPx) continue;
    if (d.score < p.minScore) continue;
    if (d.defectClass == DefectClass::kDust && !p.reportDust) continue;
    if ((d.defectClass == DefectClass::kScratch && !p.reportScratches) ||
        (d.defectClass == DefectClass::kPit && !p.reportPits) ||
        (d.defectClass == DefectClass::kOther && !p.reportOther))
      continue;
    kept.push_back(std::move(d));
  }
  for (auto& d : kept) {
    if (d.circleRadiusPx > 0.0) continue;  // a cut dent, centred when classed
    d.centreX = d.box.x + 0.5 * (d.box.width - 1);
    d.centreY = d.box.y + 0.5 * (d.box.height - 1);
    if (!isDefault || d.clipped ||
        (d.defectClass != DefectClass::kPit && d.defectClass != DefectClass::kOther))
      continue;
    if (auto c = fitOutlineCircle(d, imageWidth, imageHeight)) {
      d.centreX = c->cx;
      d.centreY = c->cy;
      d.circleRadiusPx = c->r;
    }
  }
  std::sort(kept.begin(), kept.end(), boxOrder);
  return kept;
}

}  // namespace detail

Result<std::vector<Detection>> detectDefects(const ImageView& image, const DetectorParams& params,
                                             JobContext* job) {
  if (auto v = validateParams(params); !v) return v.error();
  if (image.empty()) return Error(ErrorCode::kInvalidArgument, "cannot detect defects on an empty image");
  if (job && job->cancelled()) return JobContext::cancelledError("detecting defects");
  auto raw = detail::detectRegionsInWindow(image, 0, image.height, 0, image.height, params);
  if (!raw) return raw.error();
  if (job && job->cancelled()) return JobContext::cancelledError("detecting defects");
  auto dets = detail::finalizeDetections(std::move(*raw), params, image.width, image.height);
  if (job) job->progress(1.0, "detecting");
  return dets;
}

Result<int> runPaperBaseline(const ImageView& image, const DetectorParams& p) {
  if (auto v = validateParams(p); !v) return v.error();
  if (image.empty()) return Error(ErrorCode::kInvalidArgument, "cannot run the baseline on an empty image");
  try {
    // Buffers reused across calls like any production loop would; the contour step is OpenCV's, untouched.
    const cv::Mat src8 = to8bit(wrap(image), p.mono16Shift);
    thread_local cv::Mat blurred, edges;
    cv::GaussianBlur(src8, blurred, cv::Size(p.gaussianKernel, p.gaussianKernel), p.gaussianSigma);
    cv::Canny(blurred, edges, p.cannyLow, p.cannyHigh, 3, p.cannyL2Gradient);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(edges, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    int kept = 0;
    for (const auto& c : contours)
      if (cv::contourArea(c) >= p.minAreaPx) ++kept;
    return kept;
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kInternal, std::string("OpenCV failed: ") + e.what())
        .withContext("paper baseline");
  }
}

}  // namespace specscan::core
