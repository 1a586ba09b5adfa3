#include "core/calibration/calibration_board.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/calibration/board_internal.h"

namespace specscan::core {
namespace {

struct DictionaryName {
  const char* name;
  int id;
  int size;
};

constexpr DictionaryName kDictionaries[] = {
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50, 50},
    {"DICT_4X4_100", cv::aruco::DICT_4X4_100, 100},
    {"DICT_4X4_250", cv::aruco::DICT_4X4_250, 250},
    {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000, 1000},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50, 50},
    {"DICT_5X5_100", cv::aruco::DICT_5X5_100, 100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250, 250},
    {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000, 1000},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50, 50},
    {"DICT_6X6_100", cv::aruco::DICT_6X6_100, 100},
    {"DICT_6X6_250", cv::aruco::DICT_6X6_250, 250},
    {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000, 1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50, 50},
    {"DICT_7X7_100", cv::aruco::DICT_7X7_100, 100},
    {"DICT_7X7_250", cv::aruco::DICT_7X7_250, 250},
    {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000, 1000},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL, 1024},
};

const DictionaryName* findDictionary(const std::string& name) {
  for (const auto& d : kDictionaries)
    if (name == d.name) return &d;
  return nullptr;
}

Error bad(const std::string& what) {
  return Error(ErrorCode::kInvalidArgument, "board: " + what);
}

// Bilinear grey value at (x, y) (pixel centres at integers); false outside the image.
bool sampleGrey(const cv::Mat& grey, double x, double y, double& value) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= grey.cols || y0 + 1 >= grey.rows) return false;
  const double ax = x - x0, ay = y - y0;
  const std::uint8_t* r0 = grey.ptr<std::uint8_t>(y0);
  const std::uint8_t* r1 = grey.ptr<std::uint8_t>(y0 + 1);
  value = (1 - ay) * ((1 - ax) * r0[x0] + ax * r0[x0 + 1]) + ay * ((1 - ax) * r1[x0] + ax * r1[x0 + 1]);
  return true;
}

// Removes / applies the lens distortion of pixel points (identity without distortion), so that the marker
// edges are straight lines where they are fitted.
class EdgeSpace {
 public:
  EdgeSpace(const cv::Mat& K, const cv::Mat& D) : K_(K), D_(D), distorted_(cv::countNonZero(D) > 0) {}
  std::vector<cv::Point2f> undistort(const std::vector<cv::Point2f>& px) const {
    if (!distorted_ || px.empty()) return px;
    std::vector<cv::Point2f> out;
    cv::undistortPoints(px, out, K_, D_, cv::noArray(), K_);
    return out;
  }
  cv::Point2f distort(const cv::Point2d& px) const {
    if (!distorted_) return {static_cast<float>(px.x), static_cast<float>(px.y)};
    const double fx = K_.at<double>(0, 0), fy = K_.at<double>(1, 1);
    const double cx = K_.at<double>(0, 2), cy = K_.at<double>(1, 2);
    const std::vector<cv::Point3d> ray = {{(px.x - cx) / fx, (px.y - cy) / fy, 1.0}};
    std::vector<cv::Point2d> out;
    cv::projectPoints(ray, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K_, D_, out);
    return {static_cast<float>(out[0].x), static_cast<float>(out[0].y)};
  }

 private:
  cv::Mat K_, D_;
  bool distorted_;
};

// Refines the four outer corners of one marker (cv::aruco order) to the intersections of its four edge
// lines. cv::cornerSubPix on the convex corner of a square is pulled about 0.1 px towards the square (its
// window sees the rounded tip of the anti-aliased corner), and with its fixed window it jumps to the
// neighbouring bit corners when a tilted marker's bits are smaller than the window. Along the middle 70 %
// of every edge, the edge is located on the normal to the current estimate (centroid of the dark-to-light
// derivative within half a bit), the points get a least-squares line, and neighbouring lines intersect.
// False (corners unchanged) where an edge leaves the image or the result moves implausibly far.
bool refineMarkerCorners(const cv::Mat& grey, int cells, const EdgeSpace& space,
                         std::vector<cv::Point2f>& corners) {
  std::vector<cv::Point2f> c = corners;
  double minEdge = 1e30;
  for (int e = 0; e < 4; ++e)
    minEdge = std::min(minEdge, static_cast<double>(cv::norm(c[e] - c[(e + 1) % 4])));
  const double bit = minEdge / cells;
  if (bit < 1.5) return false;  // too small to locate edges between bits
  // Half a bit either side of the edge (the nearest other edge is one bit inside), at most 8 px: the start
  // is within a pixel or two of the edge, and a longer profile only adds noise and time.
  const double radius = std::clamp(0.5 * bit, 1.5, 8.0), step = 0.25;
  for (int pass = 0; pass < 2; ++pass) {
    cv::Point2d centre(0, 0);
    for (const auto& q : c) centre += cv::Point2d(q.x, q.y) * 0.25;
    cv::Vec3d lines[4];
    for (int e = 0; e < 4; ++e) {
      const cv::Point2d a(c[e].x, c[e].y), b(c[(e + 1) % 4].x, c[(e + 1) % 4].y);
      const double len = cv::norm(b - a);
      const cv::Point2d d = (b - a) / len;
      cv::Point2d n(-d.y, d.x);
      if ((a - centre).dot(n) < 0) n = -n;  // outwards: from the black border to the white surround
      std::vector<cv::Point2f> points;
      std::vector<double> profile;
      const double spacing = std::max(0.5, len / 200);  // at most about 140 points per edge
      for (double t = 0.15 * len; t <= 0.85 * len; t += spacing) {
        const cv::Point2d p = a + d * t;
        profile.clear();
        bool inside = true;
        for (double s = -radius - step / 2; s <= radius + step / 2 + 1e-9 && inside; s += step) {
          double v = 0;
          inside = sampleGrey(grey, p.x + n.x * s, p.y + n.y * s, v);
          profile.push_back(v);
        }
        if (!inside) return false;
        // Centroid of the dark-to-light derivative: unbiased for any symmetric blur of the edge.
        double sw = 0, ss = 0;
        for (size_t k = 1; k < profile.size(); ++k) {
          const double g = profile[k] - profile[k - 1];
          if (g <= 0) continue;
          sw += g;
          ss += g * (-radius + (static_cast<double>(k) - 1) * step);
        }
        if (sw <= 0) continue;
        const cv::Point2d q = p + n * (ss / sw);
        points.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y));
      }
      if (points.size() < 4) return false;
      cv::Vec4f l;
      cv::fitLine(space.undistort(points), l, cv::DIST_L2, 0, 0.001, 0.001);
      lines[e] = cv::Vec3d(-l[1], l[0], static_cast<double>(l[1]) * l[2] - static_cast<double>(l[0]) * l[3]);
    }
    for (int k = 0; k < 4; ++k) {
      const cv::Vec3d h = lines[(k + 3) % 4].cross(lines[k]);
      if (std::abs(h[2]) < 1e-12) return false;
      c[k] = space.distort({h[0] / h[2], h[1] / h[2]});
    }
  }
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(c[k].x) || !std::isfinite(c[k].y) ||
        cv::norm(c[k] - corners[k]) > std::max(1.0, 0.5 * bit))
      return false;
  corners = c;
  return true;
}

// This board's markers in a grey image: cv::aruco::detectMarkers (no refinement of its own), then per
// corner cv::cornerSubPix with a window that fits inside one bit, then refineMarkerCorners(). Markers of
// other boards or dictionaries' ids outside the board are dropped.
void detectRefined(const cv::Mat& grey, const BoardSpec& spec,
                   const cv::Ptr<cv::aruco::Dictionary>& dictionary, const cv::Mat& K, const cv::Mat& D,
                   std::vector<std::vector<cv::Point2f>>& boardCorners, std::vector<int>& boardIds) {
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
  std::vector<std::vector<cv::Point2f>> corners, rejected;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, dictionary, corners, ids, params, rejected);
  const int cells = dictionary->markerSize + 2;
  const EdgeSpace space(K, D);
  boardCorners.clear();
  boardIds.clear();
  for (size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] < spec.firstId || ids[i] >= spec.firstId + spec.markerCount()) continue;
    std::vector<cv::Point2f>& c = corners[i];
    for (int k = 0; k < 4; ++k) {
      const double edge = std::min(cv::norm(c[k] - c[(k + 1) % 4]), cv::norm(c[k] - c[(k + 3) % 4]));
      const int window = std::clamp(static_cast<int>(std::floor(0.9 * edge / cells)), 2, 5);
      std::vector<cv::Point2f> one = {c[k]};
      cv::cornerSubPix(grey, one, cv::Size(window, window), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS, 50, 0.001));
      c[k] = one[0];
    }
    refineMarkerCorners(grey, cells, space, c);
    boardCorners.push_back(c);
    boardIds.push_back(ids[i]);
  }
}

}  // namespace

namespace calibration_internal {

cv::Ptr<cv::aruco::CharucoBoard> makeCharucoBoard(const BoardSpec& spec) {
  const auto* d = findDictionary(spec.dictionary);
  assert(d && spec.charuco());
  auto board = cv::aruco::CharucoBoard::create(
      spec.markersX, spec.markersY, static_cast<float>(spec.squareLengthM),
      static_cast<float>(spec.markerLengthM), cv::aruco::getPredefinedDictionary(d->id));
  for (auto& id : board->ids) id += spec.firstId;
  return board;
}

cv::Ptr<cv::aruco::GridBoard> makeBoard(const BoardSpec& spec) {
  const auto* d = findDictionary(spec.dictionary);
  assert(d && !spec.charuco());
  return cv::aruco::GridBoard::create(spec.markersX, spec.markersY, static_cast<float>(spec.markerLengthM),
                                      static_cast<float>(spec.separationM),
                                      cv::aruco::getPredefinedDictionary(d->id), spec.firstId);
}

cv::Mat toMat(const ImageView& view) {
  const int type = view.format == PixelFormat::kMono8 ? CV_8UC1 : CV_16UC1;
  cv::Mat m(view.height, view.width, type, const_cast<std::uint8_t*>(view.data), view.strideBytes);
  if (type == CV_8UC1) return m;
  double maxValue = 0;
  cv::minMaxLoc(m, nullptr, &maxValue);
  cv::Mat out;
  m.convertTo(out, CV_8UC1, maxValue > 0 ? 255.0 / maxValue : 1.0);
  return out;
}

cv::Mat cameraMatrix(const CameraIntrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
}

cv::Mat distortion(const CameraIntrinsics& k) {
  if (k.distortion.empty()) return cv::Mat::zeros(1, 5, CV_64F);
  cv::Mat d(1, static_cast<int>(k.distortion.size()), CV_64F);
  for (size_t i = 0; i < k.distortion.size(); ++i) d.at<double>(0, static_cast<int>(i)) = k.distortion[i];
  return d;
}

Eigen::Isometry3d fromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  cv::cv2eigen(R, Re);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Re;
  T.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return T;
}

}  // namespace calibration_internal

BoardSpec BoardSpec::defaultCharuco() {
  BoardSpec s;
  s.kind = BoardKind::kCharuco;
  s.markersX = 8;
  s.markersY = 6;
  s.squareLengthM = 0.025;
  s.markerLengthM = 0.018;
  s.dictionary = "DICT_4X4_50";
  return s;
}

Result<void> validateBoardSpec(const BoardSpec& s) {
  if (s.markersX < 1 || s.markersX > 50 || s.markersY < 1 || s.markersY > 50)
    return bad(s.charuco() ? "squares_x and squares_y (markers_x, markers_y) must be 1..50"
                           : "markers_x and markers_y must be 1..50");
  if (s.charuco() && (s.markersX < 3 || s.markersY < 3))
    return bad("a ChArUco board needs at least 3 x 3 squares (one inner chessboard corner needs 2 x 2)");
  if (s.markerCount() < 2) return bad("the board needs at least 2 markers");
  if (!std::isfinite(s.markerLengthM) || s.markerLengthM <= 0 || s.markerLengthM > 1)
    return bad("marker_length_m must be in (0, 1] m");
  if (s.charuco()) {
    if (!std::isfinite(s.squareLengthM) || s.squareLengthM <= 0 || s.squareLengthM > 1)
      return bad("square_length_m must be in (0, 1] m");
    if (s.markerLengthM >= s.squareLengthM)
      return bad(
          "marker_length_m must be smaller than square_length_m (the marker sits inside a white "
          "square)");
  } else if (!std::isfinite(s.separationM) || s.separationM <= 0 || s.separationM > 1) {
    return bad("separation_m must be in (0, 1] m");
  }
  const auto* d = findDictionary(s.dictionary);
  if (!d) {
    std::string names;
    for (const auto& k : kDictionaries) names += std::string(names.empty() ? "" : ", ") + k.name;
    return bad("unknown dictionary '" + s.dictionary + "' (known: " + names + ")");
  }
  if (s.firstId < 0 || s.firstId + s.markerCount() > d->size)
    return bad("first_id " + std::to_string(s.firstId) + " + " + std::to_string(s.markerCount()) +
               " markers exceed the " + std::to_string(d->size) + " ids of " + s.dictionary);
  return {};
}

Result<BoardSpec> parseBoardSpec(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
  BoardSpec s;
  const bool charuco = !parts.empty() && parts[0] == "charuco";
  if (charuco) {
    s = BoardSpec::defaultCharuco();
    parts.erase(parts.begin());
  }
  const std::string form =
      charuco ? " (expected charuco:COLSxROWS:SQUARE_M:MARKER_M[:DICTIONARY[:FIRST_ID]], e.g. "
                "charuco:8x6:0.025:0.018:DICT_4X4_50)"
              : " (expected COLSxROWS:MARKER_M:SEPARATION_M[:DICTIONARY[:FIRST_ID]], e.g. "
                "4x3:0.04:0.01:DICT_5X5_100, or charuco:COLSxROWS:SQUARE_M:MARKER_M[:...])";
  if (parts.size() < 3 || parts.size() > 5)
    return bad("'" + text + "' has " + std::to_string(parts.size() + (charuco ? 1 : 0)) + " parts" + form);
  auto toNumber = [&](const std::string& t, double& out) {
    try {
      size_t used = 0;
      out = std::stod(t, &used);
      return used == t.size();
    } catch (const std::exception&) {
      return false;
    }
  };
  const auto x = parts[0].find('x');
  double mx = 0, my = 0;
  if (x == std::string::npos || !toNumber(parts[0].substr(0, x), mx) ||
      !toNumber(parts[0].substr(x + 1), my) || mx != std::floor(mx) || my != std::floor(my))
    return bad("grid '" + parts[0] + "' is not COLSxROWS" + form);
  s.markersX = static_cast<int>(mx);
  s.markersY = static_cast<int>(my);
  if (charuco) {
    if (!toNumber(parts[1], s.squareLengthM))
      return bad("square length '" + parts[1] + "' is not a number" + form);
    if (!toNumber(parts[2], s.markerLengthM))
      return bad("marker length '" + parts[2] + "' is not a number" + form);
  } else {
    if (!toNumber(parts[1], s.markerLengthM))
      return bad("marker length '" + parts[1] + "' is not a number" + form);
    if (!toNumber(parts[2], s.separationM))
      return bad("separation '" + parts[2] + "' is not a number" + form);
  }
  if (parts.size() > 3) s.dictionary = parts[3];
  if (parts.size() > 4) {
    double id = 0;
    if (!toNumber(parts[4], id) || id != std::floor(id))
      return bad("first id '" + parts[4] + "' is not a whole number");
    s.firstId = static_cast<int>(id);
  }
  if (auto v = validateBoardSpec(s); !v) return v.error();
  return s;
}

std::string boardSpecToString(const BoardSpec& s) {
  std::ostringstream o;
  o.precision(17);
  if (s.charuco()) {
    o << "charuco:" << s.markersX << 'x' << s.markersY << ':' << s.squareLengthM << ':' << s.markerLengthM
      << ':' << s.dictionary << ':' << s.firstId;
    return o.str();
  }
  o << s.markersX << 'x' << s.markersY << ':' << s.markerLengthM << ':' << s.separationM << ':'
    << s.dictionary << ':' << s.firstId;
  return o.str();
}

std::string boardSpecToJson(const BoardSpec& s) {
  nlohmann::json j = {
      {"markers_x", s.markersX},       {"markers_y", s.markersY},    {"marker_length_m", s.markerLengthM},
      {"separation_m", s.separationM}, {"dictionary", s.dictionary}, {"first_id", s.firstId}};
  if (s.charuco()) {
    j.erase("separation_m");
    j["type"] = "charuco";
    j["square_length_m"] = s.squareLengthM;
  }
  return j.dump(2) + "\n";
}

Result<BoardSpec> boardSpecFromJson(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error(ErrorCode::kCorruptData, "board: not a JSON object");
  BoardSpec s;
  auto missing = [](const char* key, const char* type) {
    return Error(ErrorCode::kCorruptData, std::string("board: ") + key + " must be " + type);
  };
  if (j.contains("type")) {
    if (!j["type"].is_string() || (j["type"] != "grid" && j["type"] != "charuco"))
      return missing("type", "\"grid\" or \"charuco\"");
    if (j["type"] == "charuco") s.kind = BoardKind::kCharuco;
  }
  for (auto [key, out] : {std::pair<const char*, int*>{"markers_x", &s.markersX},
                          {"markers_y", &s.markersY},
                          {"first_id", &s.firstId}}) {
    if (!j.contains(key) || !j[key].is_number_integer()) return missing(key, "a whole number");
    *out = j[key].get<int>();
  }
  for (auto [key, out] : {std::pair<const char*, double*>{"marker_length_m", &s.markerLengthM},
                          {s.charuco() ? "square_length_m" : "separation_m",
                           s.charuco() ? &s.squareLengthM : &s.separationM}}) {
    if (!j.contains(key) || !j[key].is_number()) return missing(key, "a number");
    *out = j[key].get<double>();
  }
  if (!j.contains("dictionary") || !j["dictionary"].is_string()) return missing("dictionary", "a string");
  s.dictionary = j["dictionary"].get<std::string>();
  if (auto v = validateBoardSpec(s); !v) return v.error();
  return s;
}

Result<Image> drawBoardForPrinting(const BoardSpec& spec, double pixelsPerMetre, double marginM) {
  if (auto v = validateBoardSpec(spec); !v) return v.error();
  if (!std::isfinite(pixelsPerMetre) || pixelsPerMetre < 100 || !std::isfinite(marginM) || marginM < 0)
    return bad("print resolution must be >= 100 px/m and the margin >= 0");
  const int margin = static_cast<int>(std::lround(marginM * pixelsPerMetre));
  const int w = static_cast<int>(std::lround(spec.widthM() * pixelsPerMetre)) + 2 * margin;
  const int h = static_cast<int>(std::lround(spec.heightM() * pixelsPerMetre)) + 2 * margin;
  if (static_cast<double>(w) * h > 4e8) return bad("the print image would be larger than 400 Mpx");
  cv::Mat img;
  try {
    if (spec.charuco())
      calibration_internal::makeCharucoBoard(spec)->draw(cv::Size(w, h), img, margin, 1);
    else
      cv::aruco::drawPlanarBoard(calibration_internal::makeBoard(spec), cv::Size(w, h), img, margin, 1);
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kInternal, std::string("drawing the board failed: ") + e.what());
  }
  Image out(img.cols, img.rows);
  for (int y = 0; y < img.rows; ++y) std::copy_n(img.ptr<std::uint8_t>(y), img.cols, out.row(y));
  return out;
}

Result<std::vector<MarkerObservation>> detectBoardMarkers(const ImageView& image, const BoardSpec& spec,
                                                          const CameraIntrinsics* intrinsics) {
  using namespace calibration_internal;
  if (auto v = validateBoardSpec(spec); !v) return v.error();
  if (intrinsics)
    if (auto v = validateCameraIntrinsics(*intrinsics); !v) return v.error();
  if (image.empty()) return Error(ErrorCode::kInvalidArgument, "the image is empty");
  try {
    const cv::Mat K = intrinsics ? cameraMatrix(*intrinsics) : cv::Mat::eye(3, 3, CV_64F);
    const cv::Mat D = intrinsics ? distortion(*intrinsics) : cv::Mat::zeros(1, 5, CV_64F);
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    const auto* d = findDictionary(spec.dictionary);
    detectRefined(toMat(image), spec, cv::aruco::getPredefinedDictionary(d->id), K, D, corners, ids);
    std::vector<MarkerObservation> out(ids.size());
    for (size_t i = 0; i < ids.size(); ++i) {
      out[i].id = ids[i];
      for (int k = 0; k < 4; ++k) out[i].corners_px[k] = Eigen::Vector2d(corners[i][k].x, corners[i][k].y);
    }
    return out;
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kInternal, std::string("marker detection failed in OpenCV: ") + e.what());
  }
}

namespace {

// ChArUco markers and interpolated, sub-pixel chessboard corners (OpenCV's own pipeline).
void detectCharuco(const cv::Mat& grey, const BoardSpec& spec, const cv::Ptr<cv::aruco::CharucoBoard>& board,
                   const cv::Mat& K, const cv::Mat& D, int& markers, std::vector<cv::Point2f>& corners,
                   std::vector<int>& cornerIds) {
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
  std::vector<std::vector<cv::Point2f>> all, rejected, mc;
  std::vector<int> ids, mids;
  cv::aruco::detectMarkers(grey, board->dictionary, all, ids, params, rejected);
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] >= spec.firstId && ids[i] < spec.firstId + spec.markerCount()) {
      mc.push_back(all[i]);
      mids.push_back(ids[i]);
    }
  markers = static_cast<int>(mids.size());
  corners.clear();
  cornerIds.clear();
  if (markers < 1) return;
  cv::aruco::interpolateCornersCharuco(mc, mids, grey, board, corners, cornerIds, K, D, 1);
  if (corners.empty()) return;
  // Saddle-point refinement to convergence: OpenCV's own pass above stops at 0.1 px steps (its default
  // detector parameters). The window stays inside the white margin between the corner and the markers
  // around it: half the margin's width in px, from the markers' mean size.
  double edge = 0;
  int edges = 0;
  for (const auto& c : mc)
    for (int k = 0; k < 4; ++k, ++edges)
      edge += cv::norm(c[static_cast<size_t>(k)] - c[static_cast<size_t>((k + 1) % 4)]);
  const double markerPx = edge / std::max(1, edges);
  const double marginPx = 0.5 * markerPx * (spec.squareLengthM - spec.markerLengthM) / spec.markerLengthM;
  const int half = std::clamp(static_cast<int>(std::floor(0.9 * marginPx)), 2, 10);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS, 100, 1e-4));
}

constexpr int kMinCharucoCorners = 6;

Result<BoardObservation> detectCharucoBoard(const ImageView& image, const CameraIntrinsics& intrinsics,
                                            const BoardSpec& spec, int minMarkers) {
  using namespace calibration_internal;
  try {
    const cv::Mat mat = toMat(image);
    const auto board = makeCharucoBoard(spec);
    const cv::Mat K = cameraMatrix(intrinsics), D = distortion(intrinsics);
    int markers = 0;
    std::vector<cv::Point2f> corners;
    std::vector<int> ids;
    detectCharuco(mat, spec, board, K, D, markers, corners, ids);
    if (markers < std::max(1, minMarkers))
      return Error(ErrorCode::kNotFound, "board not found: " + std::to_string(markers) +
                                             " of its markers detected, at least " +
                                             std::to_string(std::max(1, minMarkers)) + " needed");
    if (static_cast<int>(ids.size()) < kMinCharucoCorners)
      return Error(ErrorCode::kNotFound, "board not found: " + std::to_string(ids.size()) +
                                             " chessboard corners detected, at least " +
                                             std::to_string(kMinCharucoCorners) + " needed");
    cv::Mat rvec, tvec;
    if (!cv::aruco::estimatePoseCharucoBoard(corners, ids, board, K, D, rvec, tvec))
      return Error(ErrorCode::kNotFound, "board not found: no pose from " + std::to_string(ids.size()) +
                                             " chessboard corners (collinear?)");
    rvec.convertTo(rvec, CV_64F);
    tvec.convertTo(tvec, CV_64F);
    std::vector<cv::Point3f> obj;
    for (int id : ids) obj.push_back(board->chessboardCorners[static_cast<size_t>(id)]);
    std::vector<cv::Point2f> projected;
    cv::projectPoints(obj, rvec, tvec, K, D, projected);
    double sum = 0;
    for (size_t i = 0; i < corners.size(); ++i) {
      const cv::Point2f d = corners[i] - projected[i];
      sum += d.dot(d);
    }
    BoardObservation o;
    o.T_camera_board = fromRvecTvec(rvec, tvec);
    o.markersFound = markers;
    o.cornersFound = static_cast<int>(ids.size());
    o.reprojectionRmsPx = std::sqrt(sum / static_cast<double>(corners.size()));
    if (!o.T_camera_board.matrix().allFinite() || o.T_camera_board.translation().z() <= 0)
      return Error(ErrorCode::kNotFound, "board not found: the pose estimate is behind the camera");
    return o;
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kInternal, std::string("ChArUco board detection failed in OpenCV: ") + e.what());
  }
}

}  // namespace

Result<std::vector<CharucoCornerObservation>> detectCharucoCorners(const ImageView& image,
                                                                   const CameraIntrinsics& intrinsics,
                                                                   const BoardSpec& spec) {
  using namespace calibration_internal;
  if (auto v = validateBoardSpec(spec); !v) return v.error();
  if (!spec.charuco()) return bad("detectCharucoCorners needs a ChArUco board spec");
  if (auto v = validateCameraIntrinsics(intrinsics); !v) return v.error();
  if (image.empty()) return Error(ErrorCode::kInvalidArgument, "the image is empty");
  try {
    const auto board = makeCharucoBoard(spec);
    int markers = 0;
    std::vector<cv::Point2f> corners;
    std::vector<int> ids;
    detectCharuco(toMat(image), spec, board, cameraMatrix(intrinsics), distortion(intrinsics), markers,
                  corners, ids);
    std::vector<CharucoCornerObservation> out;
    if (markers < 2) return out;
    for (size_t i = 0; i < ids.size(); ++i) {
      const cv::Point3f& p = board->chessboardCorners[static_cast<size_t>(ids[i])];
      out.push_back({ids[i], Eigen::Vector2d(corners[i].x, corners[i].y), Eigen::Vector3d(p.x, p.y, p.z)});
    }
    return out;
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kInternal, std::string("ChArUco corner detection failed in OpenCV: ") + e.what());
  }
}

Result<BoardObservation> detectBoard(const ImageView& image, const CameraIntrinsics& intrinsics,
                                     const BoardSpec& spec, int minMarkers) {
  using namespace calibration_internal;
  if (auto v = validateBoardSpec(spec); !v) return v.error();
  if (auto v = validateCameraIntrinsics(intrinsics); !v) return v.error();
  if (image.empty()) return Error(ErrorCode::kInvalidArgument, "the image is empty");
  if (spec.charuco()) return detectCharucoBoard(image, intrinsics, spec, minMarkers);
  try {
    const cv::Mat mat = toMat(image);
    const auto board = makeBoard(spec);
    const cv::Mat K = cameraMatrix(intrinsics), D = distortion(intrinsics);
    std::vector<std::vector<cv::Point2f>> boardCorners;
    std::vector<int> boardIds;
    detectRefined(mat, spec, board->dictionary, K, D, boardCorners, boardIds);
    if (static_cast<int>(boardIds.size()) < std::max(1, minMarkers))
      return Error(ErrorCode::kNotFound, "board not found: " + std::to_string(boardIds.size()) +
                                             " of its markers detected, at least " +
                                             std::to_string(std::max(1, minMarkers)) + " needed");
    cv::Mat rvec, tvec;
    const int used = cv::aruco::estimatePoseBoard(boardCorners, boardIds, board, K, D, rvec, tvec);
    if (used < std::max(1, minMarkers))
      return Error(ErrorCode::kNotFound,
                   "board not found: no pose from " + std::to_string(used) + " markers");
    rvec.convertTo(rvec, CV_64F);
    tvec.convertTo(tvec, CV_64F);
    std::vector<cv::Point3f> obj;
    std::vector<cv::Point2f> img;
    cv::aruco::getBoardObjectAndImagePoints(board, boardCorners, boardIds, obj, img);
    std::vector<cv::Point2f> projected;
    cv::projectPoints(obj, rvec, tvec, K, D, projected);
    double sum = 0;
    for (size_t i = 0; i < img.size(); ++i) {
      const cv::Point2f d = img[i] - projected[i];
      sum += d.dot(d);
    }
    BoardObservation o;
    o.T_camera_board = fromRvecTvec(rvec, tvec);
    o.markersFound = used;
    o.reprojectionRmsPx = img.empty() ? 0 : std::sqrt(sum / img.size());
    if (!o.T_camera_board.matrix().allFinite() || o.T_camera_board.translation().z() <= 0)
      return Error(ErrorCode::kNotFound, "board not found: the pose estimate is behind the camera");
    return o;
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kInternal, std::string("board detection failed in OpenCV: ") + e.what());
  }
}

}  // namespace specscan::core
