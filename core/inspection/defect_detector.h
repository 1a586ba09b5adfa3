// 2D defect detection on line-scan images: the paper's Canny/contour pipeline and SpecScan's default.
#pragma once

#include <string>
#include <vector>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/inspection/image.h"

namespace specscan::core {

/// Which pipeline runs.
enum class DetectorStrategy {
  /// The paper (§IV.C / §V.C): Gaussian smoothing -> Canny -> contours (approximated) -> keep contours with
  /// area >= s -> bounding boxes. Polarity-blind; no background model.
  kPaper,
  /// SpecScan's default: Gaussian smoothing -> local background and noise from robust cell statistics
  /// (median over neighbouring cells of each cell's mean and standard deviation) -> threshold at
  /// background + max(minContrast, k * noise) -> morphological closing -> connected regions with area >=
  /// minArea
  /// (optionally: the background opened over large cells, shading without an edge step dropped, point-like
  /// regions taken for dust) -> merging of nearby fragments (fixed distance, and optionally relative to a
  /// compact fragment's size or along collinear scratch dashes) -> class and score per defect.
  kDefault,
};

/// Whether defects are brighter than the surface (dark-field lighting: scratches and dents scatter light into
/// the lens) or darker (bright-field images such as BSData's pitting), or either.
enum class DefectPolarity { kBright, kDark, kBoth };

/// Classes assigned from shape and intensity (kDust is only reported when DetectorParams::reportDust is set).
enum class DefectClass { kScratch, kPit, kDust, kOther };

/// Stable lower-case names ("paper", "default"; "bright"...; "scratch", "pit", "dust", "other").
const char* strategyName(DetectorStrategy s);
const char* polarityName(DefectPolarity p);
const char* defectClassName(DefectClass c);
/// Parses the names above; kInvalidArgument naming the accepted values otherwise.
Result<DetectorStrategy> parseStrategy(const std::string& name);
Result<DefectPolarity> parsePolarity(const std::string& name);

/// Integer pixel coordinates (x right, y down; y counts lines of the scan).
struct PixelPoint {
  int x = 0;
  int y = 0;
  bool operator==(const PixelPoint& o) const { return x == o.x && y == o.y; }
};

/// Axis-aligned pixel box, half-open: columns [x, x + width), rows [y, y + height).
struct PixelBox {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  int right() const { return x + width; }
  int bottom() const { return y + height; }
  long long area() const { return static_cast<long long>(width) * height; }
  bool operator==(const PixelBox& o) const {
    return x == o.x && y == o.y && width == o.width && height == o.height;
  }
};

/// One detected defect, in the coordinates of the whole image (or the whole streamed frame).
struct Detection {
  PixelBox box;
  std::vector<PixelPoint>
      contour;          ///< outer outline (polygon, approximated); the convex hull for merged fragments
  double areaPx = 0.0;  ///< default: pixel count of the region; paper: contour area (as in the paper)
  DefectClass defectClass = DefectClass::kOther;
  double score = 0.0;          ///< confidence in [0, 1]; see DetectorParams for the formula
  double meanIntensity = 0.0;  ///< grey level of the input (Mono16: input units) over the region
  double maxIntensity = 0.0;
  double contrast = 0.0;  ///< |mean - local background| in 8-bit grey levels (default strategy; 0 for paper)
  double elongation = 1.0;  ///< long / short side of the minimum-area rectangle (>= 1)
  double solidity = 1.0;    ///< region area / convex hull area, in (0, 1]
  bool clipped = false;     ///< streaming only: taller than the tile margin, cut at a tile border
  /// Default strategy with DetectorParams::minEdgeSharpness set: the steepest grey-level gradient found near
  /// the region's outline (90th percentile, grey levels per pixel) divided by its contrast; merged: the
  /// largest of its fragments. 0 when not measured.
  double edgeSharpness = 0.0;
  /// Default strategy with DetectorParams::maxPeakRatio set: (peak - background) / (mean - background) of
  /// the smoothed grey level over the region, the peak being its 95th percentile (>= 1; merged: the largest
  /// of its fragments). A defect scatters about evenly over its width behind steep walls (a plateau: ~1-1.5);
  /// a specular glint is the lobe seen through a curving normal, rising to a peak in its middle (~3). 0 when
  /// not measured.
  double peakRatio = 0.0;
  /// Default strategy with DetectorParams::maxPeakRatioAcross set, elongated regions: the peak ratio across
  /// the region, the median over slices along its long axis (each as long as the region is wide) of each
  /// slice's (95th percentile - background) / (mean - background), background under each pixel (merged: the
  /// largest of its fragments). 0 when not measured.
  double peakRatioAcross = 0.0;
  /// Minimum-area rectangle of the outline (pixel centres, whole-image coordinates): centre, long and short
  /// side in pixels, direction of the long side in radians (x right, y down). Set with the outline.
  struct OrientedBox {
    double cx = 0.0, cy = 0.0, length = 0.0, width = 0.0, angle = 0.0;
  } orientedBox;
  /// Default strategy: lines split from one region (two crossing scratches) share this key and are never
  /// merged back into one detection; -1 for a region that was not split.
  long long splitGroup = -1;
  /// Default strategy: the defect's centre in pixel index coordinates (pixel (x, y) is centred on (x, y),
  /// the coordinates mapPixelExact() takes). A pit (or a region of class other) whose outline, off the
  /// image's sides, lies on a circle gets that circle's centre, even where a side cuts the defect and the
  /// centre lies beyond it; any other detection, and the paper strategy, the centre of its box.
  double centreX = 0.0, centreY = 0.0;
  /// Radius in pixels of the circle the centre came from; 0 when the centre is the box's.
  double circleRadiusPx = 0.0;
  int splitLine = 0;  ///< which line of its split region (0 or 1)
  /// Stage 1 only (DetectorParams::mergeThroughShading): a region the edge tests rejected as shading or a
  /// highlight, kept to join the fragments near it into one defect; never reported.
  bool bridge = false;
};

/// Every knob of detection; a recipe stores one of these. Units: pixels and 8-bit grey levels (a Mono16 input
/// is shifted right by `mono16Shift` first).
struct DetectorParams {
  DetectorStrategy strategy = DetectorStrategy::kDefault;
  int mono16Shift = 4;  ///< Mono16 -> 8 bit: value >> shift (4 suits 12-bit cameras)

  // --- shared ---
  int gaussianKernel = 5;      ///< odd, >= 1 (1 = no smoothing)
  double gaussianSigma = 0.0;  ///< 0 = derived from the kernel size as OpenCV does
  double minAreaPx = 30.0;     ///< the paper's threshold s: smaller regions are dust / noise and are dropped

  // --- paper ---
  double cannyLow = 50.0;
  double cannyHigh = 150.0;
  bool cannyL2Gradient = false;
  bool externalContoursOnly = true;  ///< RETR_EXTERNAL (true) or every contour, holes included (false)

  // --- default ---
  DefectPolarity polarity = DefectPolarity::kBright;
  int cellSize = 16;          ///< statistics cell edge, pixels (>= 4)
  int backgroundCells = 5;    ///< odd, >= 3: median over this many cells in each direction (5 -> 80 px)
  double noiseK = 6.0;        ///< threshold = background + max(minContrast, noiseK * local noise sigma)
  double minContrast = 12.0;  ///< grey levels
  /// Radius, in cells, of a grey opening (min then max filter) of the cell background after the median;
  /// 0 = off. The median alone takes a bright defect larger than half its window (a dent of several mm
  /// fills 80 px) for background and misses it; the opening keeps only structures wider than 2r + 1 cells
  /// (dark polarity: a closing). Needs 2r more cells of context (contextRows()).
  int backgroundOpeningCells = 0;
  int closingRadius = 1;          ///< px; 0 = no closing (joins broken scratch edges)
  double mergeDistancePx = 32.0;  ///< regions whose boxes come closer than this are one defect; < 0: off
  /// Also merge regions whose boxes come closer than this fraction of the longer box side of the larger
  /// compact region (elongation below scratchElongation: a dent's ring breaks into arcs a fixed distance
  /// cannot join on a large dent); two elongated regions only when collinear (parallel within ~15 degrees,
  /// each centre on the other's axis: dashes of one faint scratch); 0 = off.
  double mergeRelative = 0.0;
  /// With mergeRelative: two elongated regions also merge when they are dashes of one curved scratch: the
  /// gap between their nearest ends (no longer than the relative reach) continues each of them, turning
  /// from its direction by at most this many degrees (a circular arc turns equally at both ends of a
  /// chord). 0 = off (straight dashes only); else in (0, 45].
  double mergeCurveTurnDeg = 0.0;
  /// With mergeCurveTurnDeg: when the gap bends the same way at both ends (one arc), one end may turn by up
  /// to 1.5x mergeCurveTurnDeg as long as both turns together stay within twice it. A curved fragment's
  /// direction is its chord, which at the end facing the gap lags the curve's tangent by half the fragment's
  /// own bend. false = each end within mergeCurveTurnDeg.
  bool mergeCurveArc = false;
  /// With mergeRelative: a compact region (elongation below scratchElongation) whose elongation reaches this
  /// joins an elongated region as a dash of it when it continues it (collinear, or along the curve as
  /// above), within the relative reach of the longer of the two: a faint scratch breaks into dashes of any
  /// length, and the short ones are too short to be elongated. 0 = off; else in [1, 100].
  double mergeDashMinElongation = 0.0;
  /// With mergeRelative: two solid regions (solidity at least pitSolidity: a whole dent, a whole stroke), the
  /// smaller at least this fraction of the larger's size, are two defects, never joined by the compact
  /// regions' reach, which gathers the arcs of one dent's ring (hollow) and the small pieces of its rim.
  /// Dashes still join as dashes. 0 = off; else in (0, 1].
  double mergeSolidApartRatio = 0.0;
  /// With mergeRelative: a solid compact region (a whole dent) does not gather an elongated region by its
  /// reach when the elongated one's outline spans a range of distances from the dent's centre above this
  /// fraction of the dent's size: the dent's rim pieces and ring arcs lie around it at about one distance,
  /// a scratch passing it spans distances as long as itself (a bent scratch is hollow, so the solid-apart
  /// test above does not see it whole). Dashes still join as dashes. 0 = off; else in (0, 10].
  double mergeRadialSpreadRatio = 0.0;
  /// With mergeRadialSpreadRatio: such a dent and elongated region stay apart within mergeDistancePx too (a
  /// scratch that ends a few pixels from a dent, or passes it, is a defect of its own), when the dent's
  /// shorter box side is at least 3x the elongated region's stroke width (its area over its length; a wide
  /// scratch's piece cut off by the frame is compact and solid too). false = the fixed distance joins them.
  /// Nothing without mergeRadialSpreadRatio.
  bool mergeRadialSpreadNear = false;
  /// mergeDistancePx between two regions of which one is elongated (a scratch) is measured between their
  /// outlines (convex hulls), not their boxes: a long diagonal scratch's box covers much surface it does not,
  /// and a dash of another scratch crossing near it lies inside that box. false = boxes only.
  bool mergeOutlineGap = false;
  /// Two elongated regions (scratches) whose directions differ by more than this many degrees are two
  /// defects that come close (a scratch crossing near a dash of another), not fragments of one: they join
  /// only as dashes (mergeRelative, mergeCurveTurnDeg), never by mergeDistancePx. 0 = off; else in (0, 90].
  double mergeMaxScratchAngleDeg = 0.0;
  /// With mergeCurveTurnDeg: an elongated region's ends are read from its outline near each end (its
  /// outermost point, and the direction between the centroids of the outline's points in two end windows a
  /// tenth of its length long, at least three stroke widths) instead of its minimum-area rectangle (the
  /// chord's ends and direction): a long curved fragment's ends turn away from its chord.
  bool mergeEndTangent = false;
  /// Regions whose box fits in this many pixels in both directions are point-like (a particle smaller than
  /// a pixel, spread only by the optics and the smoothing kernel): dust, whatever their pixel count; 0 = off.
  /// A box that touches the image's side is measured without its outermost pixel there: the smoothing
  /// reflects the image at its edge, which spreads a particle by one more pixel towards it.
  int dustMaxExtentPx = 0;
  /// Smoothed grey level just inside a region's outline minus just outside (3 px bands) below which the
  /// region is shading (a specular lobe crossing the threshold), not a defect with an edge; 0 = off.
  double minEdgeStep = 0.0;
  /// The edge-step limit for regions that touch the image's left or right border, where it is lower than
  /// minEdgeStep; 0 = off (minEdgeStep for every region). The border cuts such a region: the outline the
  /// frame keeps may be only the fading flank of a defect whose steep rim lies beyond the border, so the
  /// step averaged along it is small. A region kept by this lower limit only must reach
  /// minEdgeSharpnessCut in the sharpness test whatever its shape (a rim as steep as a cut dent's).
  double minEdgeStepCut = 0.0;
  /// Fragments that come within mergeDistancePx of one region the edge tests rejected (minEdgeStep,
  /// minEdgeSharpness: shading without an edge) are one defect: a large dent whose bowl the background
  /// model partly takes in shades smoothly inside its rim, so its bowl is rejected while pieces of its rim
  /// are kept apart from each other. The rejected region joins them but adds nothing to the detection.
  bool mergeThroughShading = false;
  /// Relative edge sharpness (Detection::edgeSharpness) below which a region is a specular highlight, not a
  /// defect; 0 = off. A clean polished surface's highlight is the specular lobe imaged through a smoothly
  /// curving normal: its grey level rises and falls gradually (a Gaussian of tens of pixels), so near its
  /// outline the gradient is a small fraction of its contrast (~0.1-0.15). A defect changes the surface at a
  /// boundary narrower than a pixel (scratch walls, a dent's rim, a pit's edge): only the optics and the
  /// smoothing kernel spread that step, so the gradient near the outline reaches ~0.3 of the contrast
  /// (a step blurred by sigma s peaks at contrast / (2.5 s)).
  double minEdgeSharpness = 0.0;
  /// The same for elongated regions (elongation >= scratchElongation); 0 = minEdgeSharpness. An elongated
  /// defect is a scratch, whose walls are a step of its full contrast (~0.34 measured), or a dent cut by the
  /// frame; a highlight on a curved part is elongated along the surface's lines of equal normal, so it is
  /// the shape highlights take most, and a stricter limit costs no scratch.
  double minEdgeSharpnessElongated = 0.0;
  /// The limit for regions that touch the image's left or right border where it is lower than the limit by
  /// elongation above; 0 = off. The border cuts such a region, so its elongation is the cut's, not its own: a
  /// dent cut down its length by a narrow field is elongated but shades like a dent (its rim is steep only on
  /// the side the field keeps).
  double minEdgeSharpnessCut = 0.0;
  /// Regions whose pixels lie along two straight lines that cross (an X or a T: the crossing point inside at
  /// least one of them) at an angle of at least this many degrees are split into one detection per line:
  /// two scratches that cross are one connected region otherwise. 0 = off; else in [5, 90].
  double splitMinAngleDeg = 0.0;
  /// How crossing lines are found (with splitMinAngleDeg set): false = Hough voting for two straight bands
  /// (straight strokes only); true = the region's skeleton, one crossing whose arms pair up by direction
  /// continuity into two lines (follows curved strokes; see docs/detection.md, Crossing scratches).
  bool splitBySkeleton = false;
  /// With splitBySkeleton: each branch and line of the skeleton is judged by its own stroke width (read
  /// along its centre line) instead of the whole region's: a thin scratch that meets a wide one leaves a
  /// stub that is a line of its own, where the wide stroke's width would make it a spur. Never wider than
  /// the region's width (the spurs of a wide stroke's ends read its width).
  bool splitOwnStrokeWidth = false;
  /// With splitBySkeleton: junctions of the skeleton less than two band widths apart are one crossing even
  /// when no branch joins them, and loops shorter than that are part of it (thinning leaves a small cycle
  /// where two strokes cross at a shallow angle). false = only junctions a short branch joins.
  bool splitJunctionGap = false;
  /// With splitBySkeleton: a branch of the skeleton that ends at a side where the frame cuts the region is
  /// an arm of its own however short (the stroke goes on beyond the frame), not a spur: two scratches that
  /// cross just inside the frame split as a T. false = pruned as any short branch.
  bool splitSideArms = false;
  /// A region cut by the frame's first or last line whose outline off that line is one arc, its circle's
  /// centre beyond the line (a dent's cap, as cutDentCircle), needs at most minEdgeSharpnessCut, as a
  /// region cut by the left or right border: its elongation is the cut's. false = the limit of its shape.
  bool cutDentAtFrameEnd = false;
  /// Bright defects: a thin line the smoothing spreads below the threshold is found in the unsmoothed image
  /// against the same threshold. Outside the boxes of the regions judged on the smoothed image, its pixels
  /// at most 7 px apart (in x and in y) are one group; a group at least this long (its box's diagonal), at
  /// most 4 px wide on average, elongated at least twice scratchElongation, and a ridge (most of its pixels
  /// minContrast / 2 above the image 4 px to either side across it) is a detection. A window with more than
  /// 1 % of its pixels left is noise and has none. 0 = off.
  double thinLineMinLengthPx = 0.0;
  /// A region holding a dent and a scratch that runs out of it (they overlap) is split in two: the dent is
  /// the part a disk of this radius fits in (a morphological opening), the scratch the rest where it is
  /// thinner than the disk, long (6 radii), elongated (twice scratchElongation) and runs out of the dent
  /// (4 radii). 0 = off.
  int splitBlobRadiusPx = 0;
  /// A region holding a dent and a stroke at least this many grey levels brighter than the dent's broad
  /// level (a scratch across it, which scatters more light than its bowl) is split in two even where the
  /// scratch does not run out of the dent: the stroke is the part of the region above its grey opening by a
  /// square of 2 splitBlobRadiusPx + 1 px, thinner than the square, elongated like a scratch
  /// (scratchElongation) and, with its continuation beyond the dent, at least 4 radii long. Needs
  /// splitBlobRadiusPx. 0 = off; else in (0, 255].
  double splitBrightStrokeGrey = 0.0;
  /// With splitBrightStrokeGrey: the stroke's walls must be this steep for its height above the dent (the
  /// 90th percentile of the gradient along its outline over its mean height): a scratch's walls are a step,
  /// a highlight in a dent's bowl is a streak as thin and bright with soft flanks. 0 = not tested; else in
  /// [0, 10].
  double splitBrightStrokeSharpness = 0.0;
  /// With splitBrightStrokeGrey: a region the shading or glint tests reject (a broad highlight) is searched
  /// for such a stroke too (a scratch across the highlight), which is then kept as a detection of its own
  /// and the highlight dropped. false = rejected regions are dropped whole (or kept as bridges).
  bool splitBrightStrokeOnShading = false;
  /// A bright region the shading or glint tests reject (a highlight) is searched for a dent it holds: the
  /// steep points of its outline (gradient at least half the steepest's) that lie on one circle of at
  /// least 4 splitBlobRadiusPx, spanning 1 rad of arc or more. The region's part inside that circle is then
  /// judged alone by the sharpness test and, when it passes, kept as a detection and the highlight dropped.
  /// Needs splitBlobRadiusPx. false = rejected regions are dropped whole (or kept as bridges).
  bool splitDentOnShading = false;
  /// With splitDentOnShading (and maxPeakRatio): the dent found in a highlight must also pass the glint
  /// test a whole region passes (its peak ratio over its own contrast at most maxPeakRatio, or an outline of
  /// at least minPeakEdgeSharpness times it): a glint's steep core lies on a circle too. false = by the
  /// sharpness test alone.
  bool dentOnShadingGlint = false;
  /// An elongated detection the image's side cuts along its length, whose outline off that side is one arc
  /// of a circle centred beyond the side (a dent cut to a segment), is classed a pit, not a scratch, and
  /// centred on that circle. false = classed by its elongation alone.
  bool classifyCutDents = false;
  /// The two parts of a split region (a dent and the scratch running out of it or lying on it, two crossing
  /// strokes) are each judged alone by the sharpness test, on the free part of their outline (within 3 px
  /// of the other part it is a cut, not an edge), their level the median grey level: a part that fails (a
  /// highlight that a scratch ends in, a highlight streak across a dent) is dropped, the other kept alone.
  /// Where both fail the region stays whole. The limit is the region's (minEdgeSharpness and the fields
  /// after it); nothing is dropped without it. false = both parts kept as split.
  bool judgeSplitParts = false;
  /// With splitBlobRadiusPx: a dent that the disk fits only with the region continued beyond the frame's side
  /// (a dent cut to a segment) is split from a scratch only when its outline off the side is an arc of a
  /// circle centred beyond the side: a scratch running along the side fills a band there that the
  /// continuation widens as much, with a straight outline. false = the disk alone decides.
  bool splitCutDentArc = false;
  /// Two overlapping dents (one region, the union of two disks) are split into two detections: a solid
  /// region whose outline off the frame's sides has one or two concave cusps and, cut there, is two arcs of
  /// two overlapping circles whose disks cover the region; the lens goes to each along the chord through the
  /// circles' intersections. false = one detection.
  bool splitOverlappingDents = false;
  /// A region the shading or glint tests reject is split into two crossing strokes as an accepted one is
  /// (splitMinAngleDeg, splitBySkeleton): each stroke judged alone as with judgeSplitParts is kept (a
  /// scratch across a highlight streak, as wide as the streak), the others dropped. Nothing without
  /// splitMinAngleDeg. false = not split.
  bool splitCrossingOnShading = false;
  /// Regions with Detection::peakRatio above this are specular glints, not defects, unless their outline is
  /// steep for their peak (below); 0 = off, else in [1, 100].
  double maxPeakRatio = 0.0;
  /// A peaked region (peakRatio > maxPeakRatio) is kept when edgeSharpness / peakRatio (the outline's
  /// gradient over the peak's height above the background) reaches this: a dent cut by the frame shows its
  /// bright ring, peaked but behind a steep rim (measured 0.36), a glint's flanks are a small part of its
  /// peak (0.06-0.16). edgeSharpness is only measured with minEdgeSharpness set (0 otherwise). In [0, 10].
  double minPeakEdgeSharpness = 0.0;
  /// With maxPeakRatio: an elongated region (elongation >= scratchElongation) over maxPeakRatio is only a
  /// glint when it is also peaked across: Detection::peakRatioAcross above this. A scratch whose brightness
  /// fades along its length is peaked along it only (flat across every slice); a glint's lobe peaks across
  /// it too. 0 = off (the whole region's ratio decides); else in [1, 100].
  double maxPeakRatioAcross = 0.0;
  /// An elongated region whose edges are blunt (edgeSharpness below bluntEdgeSharpness) and whose profile is
  /// peaked (peakRatio above this, under maxPeakRatio) is a specular highlight: a dent seen obliquely or cut
  /// by the frame is as blunt but flat (a plateau inside its ring), a scratch is sharp. Needs maxPeakRatio's
  /// measurement and minEdgeSharpness's. 0 = off; else in [1, 100].
  double maxPeakRatioBlunt = 0.0;
  /// See maxPeakRatioBlunt; in [0, 10].
  double bluntEdgeSharpness = 0.0;
  double scratchElongation = 4.0;  ///< elongation at or above which a region is a scratch
  double pitSolidity = 0.7;        ///< solidity at or above which a compact region is a pit / dent
  bool reportDust = false;         ///< also report regions in [dustMinAreaPx, minAreaPx) as kDust
  double dustMinAreaPx = 3.0;
  double maxAreaPx =
      0.0;  ///< larger (merged) regions are shading, not defects, and are dropped; 0 = no limit
  bool reportScratches =
      true;  ///< a recipe for one defect type (BSData: pitting only) drops the other classes
  bool reportPits = true;
  bool reportOther = true;
  double minScore = 0.0;  ///< detections scoring below this are dropped
  // score = 0.6 * min(1, contrast / (3 * minContrast)) + 0.4 * min(1, area / (4 * minAreaPx)); dust: halved.
  // The paper strategy has no contrast: score = min(1, area / (4 * minAreaPx)).
};

/// Named parameter sets.
enum class DetectorPreset {
  kDarkField,           ///< SpecScan's line-scan cell: bright defects on a dark, vignetted background
  kBrightFieldPitting,  ///< BSData-like photographs: dark pits on a bright, textured, polished surface
};
/// The parameters of a preset for a strategy.
DetectorParams detectorPreset(DetectorPreset preset, DetectorStrategy strategy);

/// Checks ranges; kInvalidArgument naming the first bad field.
Result<void> validateParams(const DetectorParams& params);

/// Detects defects on a whole image. Detections are sorted by (box.y, box.x).
/// Errors: kInvalidArgument (bad params, empty image), kCancelled (job cancelled; checked between stages),
/// kInternal (OpenCV failed). Thread-safe: concurrent calls on different or the same (read-only) images are
/// fine.
Result<std::vector<Detection>> detectDefects(const ImageView& image, const DetectorParams& params,
                                             JobContext* job = nullptr);

/// The bare OpenCV pipeline of the paper as a yardstick: GaussianBlur -> Canny -> findContours ->
/// contourArea, nothing else; returns the number of contours with area >= minAreaPx. Used by `bench
/// detection`.
Result<int> runPaperBaseline(const ImageView& image, const DetectorParams& params);

namespace detail {

/// Rows of context either side a window needs so that its pixels, away from this margin, equal the
/// whole-image computation (filters, cell statistics). Always a multiple of params.cellSize.
int contextRows(const DetectorParams& params);

/// Stage 1 of detection on a horizontal window of an image: `window` holds global rows
/// [windowY0, windowY0 + window.height) of an image `imageHeight` rows tall; windowY0 must be a multiple of
/// params.cellSize. Returns the raw regions (global coordinates) whose top row lies in [ownY0, ownY1); a
/// region that reaches the inexact margin at the window's bottom is flagged clipped. Params must be valid.
Result<std::vector<Detection>> detectRegionsInWindow(const ImageView& window, int windowY0, int imageHeight,
                                                     int ownY0, int ownY1, const DetectorParams& params);

/// Stage 2, on all raw regions of an image: merges fragments (default strategy), classifies, scores, sorts.
/// `imageWidth` x `imageHeight` is the whole image's size: outline points on its sides are where the image
/// cut a defect, not its edge.
std::vector<Detection> finalizeDetections(std::vector<Detection> raw, const DetectorParams& params,
                                          int imageWidth, int imageHeight);

}  // namespace detail
}  // namespace specscan::core
