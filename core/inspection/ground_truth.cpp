#include "core/inspection/ground_truth.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <utility>

namespace specscan::core {

// ---- regions ----------------------------------------------------------------------------------------------

TruthRegion TruthRegion::fromBox(const BoxF& box, std::string label) {
  TruthRegion r;
  r.shape = Shape::kBox;
  r.box = box;
  r.label = std::move(label);
  return r;
}

TruthRegion TruthRegion::fromPolygon(std::vector<PointF> polygon, std::string label) {
  assert(polygon.size() >= 3);
  TruthRegion r;
  r.shape = Shape::kPolygon;
  r.box = BoxF{polygon[0].x, polygon[0].y, polygon[0].x, polygon[0].y};
  for (const auto& p : polygon) {
    r.box.x0 = std::min(r.box.x0, p.x);
    r.box.y0 = std::min(r.box.y0, p.y);
    r.box.x1 = std::max(r.box.x1, p.x);
    r.box.y1 = std::max(r.box.y1, p.y);
  }
  r.polygon = std::move(polygon);
  r.label = std::move(label);
  return r;
}

TruthRegion TruthRegion::fromMask(Image mask, int x0, int y0, std::string label) {
  TruthRegion r;
  r.shape = Shape::kMask;
  r.box = BoxF{static_cast<double>(x0), static_cast<double>(y0), static_cast<double>(x0 + mask.width()),
               static_cast<double>(y0 + mask.height())};
  r.mask = std::move(mask);
  r.label = std::move(label);
  return r;
}

bool TruthRegion::contains(const PointF& p) const {
  if (p.x < box.x0 || p.y < box.y0 || p.x > box.x1 || p.y > box.y1) return false;
  switch (shape) {
    case Shape::kBox:
      return true;
    case Shape::kMask: {
      const int x = static_cast<int>(std::floor(p.x - box.x0)),
                y = static_cast<int>(std::floor(p.y - box.y0));
      if (x < 0 || y < 0 || x >= mask.width() || y >= mask.height()) return false;
      return mask.at8(x, y) != 0;
    }
    case Shape::kPolygon: {
      // Even-odd rule.
      bool inside = false;
      const size_t n = polygon.size();
      for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const PointF& a = polygon[i];
        const PointF& b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
          inside = !inside;
      }
      return inside;
    }
  }
  return false;
}

const char* truthFormatName(TruthFormat f) {
  switch (f) {
    case TruthFormat::kMask:
      return "mask";
    case TruthFormat::kVoc:
      return "voc";
    case TruthFormat::kLabelme:
      return "labelme";
    case TruthFormat::kYolo:
      return "yolo";
  }
  return "mask";
}

Result<TruthFormat> parseTruthFormat(const std::string& name) {
  if (name == "mask") return TruthFormat::kMask;
  if (name == "voc") return TruthFormat::kVoc;
  if (name == "labelme") return TruthFormat::kLabelme;
  if (name == "yolo") return TruthFormat::kYolo;
  return Error(ErrorCode::kInvalidArgument,
               "unknown truth format '" + name + "' (expected mask, voc, labelme or yolo)");
}

const char* truthFileExtension(TruthFormat f) {
  switch (f) {
    case TruthFormat::kMask:
      return ".png";
    case TruthFormat::kVoc:
      return ".xml";
    case TruthFormat::kLabelme:
      return ".json";
    case TruthFormat::kYolo:
      return ".txt";
  }
  return ".png";
}

namespace {

bool wanted(const TruthReadOptions& o, const std::string& label) {
  return o.labels.empty() || std::find(o.labels.begin(), o.labels.end(), label) != o.labels.end();
}

// Locale-independent number parsing (Qt applications switch the C locale to the user's).
bool parseDouble(const std::string& s, double& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(*b))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(e[-1]))) --e;
  if (b < e && *b == '+') ++b;
  if (b == e) return false;
  const auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
}

Result<std::string> readText(const std::string& path, bool* missing = nullptr) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (missing) *missing = true;
    return Error(ErrorCode::kNotFound, "no such truth file: " + path);
  }
  if (!S_ISREG(st.st_mode)) return Error(ErrorCode::kUnreadable, "not a regular file: " + path);
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error(ErrorCode::kUnreadable, "cannot open truth file (permissions?): " + path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Error(ErrorCode::kIoError, "read error on truth file: " + path);
  return text;
}

// ---- minimal XML reader (elements and text; attributes, comments, prolog and CDATA are understood)
// -----------

struct XmlNode {
  std::string name;
  std::string text;
  std::vector<XmlNode> children;

  const XmlNode* child(const std::string& n) const {
    for (const auto& c : children)
      if (c.name == n) return &c;
    return nullptr;
  }
};

class XmlParser {
 public:
  explicit XmlParser(const std::string& text) : s_(text) {}

  Result<XmlNode> parse() {
    skipMisc();
    if (pos_ >= s_.size() || s_[pos_] != '<') {
      err_ = "no root element";
      return fail();
    }
    XmlNode root;
    if (!element(root, 0)) return fail();
    skipMisc();
    if (pos_ != s_.size()) {
      err_ = "text after the root element";
      return fail();
    }
    return root;
  }

 private:
  Error fail() const {
    int line = 1;
    for (size_t i = 0; i < std::min(pos_, s_.size()); ++i)
      if (s_[i] == '\n') ++line;
    return Error(ErrorCode::kCorruptData, "invalid XML at line " + std::to_string(line) + ": " + err_);
  }
  void skipWs() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool skipUntil(const char* end) {
    const size_t e = s_.find(end, pos_);
    if (e == std::string::npos) {
      err_ = std::string("missing '") + end + "'";
      pos_ = s_.size();
      return false;
    }
    pos_ = e + std::strlen(end);
    return true;
  }
  // Prolog, comments, doctype and whitespace between elements.
  bool skipMisc() {
    for (;;) {
      skipWs();
      if (s_.compare(pos_, 2, "<?") == 0) {
        if (!skipUntil("?>")) return false;
      } else if (s_.compare(pos_, 4, "<!--") == 0) {
        if (!skipUntil("-->")) return false;
      } else if (s_.compare(pos_, 2, "<!") == 0 && s_.compare(pos_, 9, "<![CDATA[") != 0) {
        if (!skipUntil(">")) return false;
      } else {
        return true;
      }
    }
  }
  static bool nameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':';
  }
  bool name(std::string& out) {
    const size_t start = pos_;
    while (pos_ < s_.size() && nameChar(s_[pos_])) ++pos_;
    out = s_.substr(start, pos_ - start);
    if (out.empty()) {
      err_ = "expected an element name";
      return false;
    }
    return true;
  }
  bool decodeEntities(const std::string& raw, std::string& out) {
    for (size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const size_t semi = raw.find(';', i);
      if (semi == std::string::npos) {
        err_ = "unterminated entity";
        return false;
      }
      const std::string ent = raw.substr(i + 1, semi - i - 1);
      if (ent == "lt")
        out += '<';
      else if (ent == "gt")
        out += '>';
      else if (ent == "amp")
        out += '&';
      else if (ent == "quot")
        out += '"';
      else if (ent == "apos")
        out += '\'';
      else if (!ent.empty() && ent[0] == '#') {
        long cp = std::strtol(ent.c_str() + (ent.size() > 1 && ent[1] == 'x' ? 2 : 1), nullptr,
                              ent.size() > 1 && ent[1] == 'x' ? 16 : 10);
        out += cp > 0 && cp < 128 ? static_cast<char>(cp) : '?';
      } else {
        err_ = "unknown entity &" + ent + ";";
        return false;
      }
      i = semi;
    }
    return true;
  }
  bool element(XmlNode& node, int depth) {
    if (depth > 200) {
      err_ = "nesting too deep";
      return false;
    }
    ++pos_;  // '<'
    if (!name(node.name)) return false;
    // Attributes: name="value" or name='value' (values are not needed by any reader here).
    for (;;) {
      skipWs();
      if (pos_ >= s_.size()) {
        err_ = "unterminated start tag <" + node.name + ">";
        return false;
      }
      if (s_.compare(pos_, 2, "/>") == 0) {
        pos_ += 2;
        return true;
      }
      if (s_[pos_] == '>') {
        ++pos_;
        break;
      }
      std::string attr;
      if (!name(attr)) return false;
      skipWs();
      if (pos_ >= s_.size() || s_[pos_] != '=') {
        err_ = "attribute " + attr + " without a value";
        return false;
      }
      ++pos_;
      skipWs();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\'')) {
        err_ = "unquoted attribute value";
        return false;
      }
      const char q = s_[pos_++];
      const size_t end = s_.find(q, pos_);
      if (end == std::string::npos) {
        err_ = "unterminated attribute value";
        return false;
      }
      pos_ = end + 1;
    }
    for (;;) {
      const size_t lt = s_.find('<', pos_);
      if (lt == std::string::npos) {
        pos_ = s_.size();
        err_ = "element <" + node.name + "> is not closed";
        return false;
      }
      if (!decodeEntities(s_.substr(pos_, lt - pos_), node.text)) return false;
      pos_ = lt;
      if (s_.compare(pos_, 2, "</") == 0) {
        pos_ += 2;
        std::string closing;
        if (!name(closing)) return false;
        if (closing != node.name) {
          err_ = "</" + closing + "> closes <" + node.name + ">";
          return false;
        }
        skipWs();
        if (pos_ >= s_.size() || s_[pos_] != '>') {
          err_ = "malformed end tag </" + closing;
          return false;
        }
        ++pos_;
        return true;
      }
      if (s_.compare(pos_, 4, "<!--") == 0) {
        if (!skipUntil("-->")) return false;
        continue;
      }
      if (s_.compare(pos_, 9, "<![CDATA[") == 0) {
        const size_t e = s_.find("]]>", pos_);
        if (e == std::string::npos) {
          err_ = "unterminated CDATA";
          return false;
        }
        node.text.append(s_, pos_ + 9, e - pos_ - 9);
        pos_ = e + 3;
        continue;
      }
      if (s_.compare(pos_, 2, "<?") == 0) {
        if (!skipUntil("?>")) return false;
        continue;
      }
      node.children.emplace_back();
      if (!element(node.children.back(), depth + 1)) return false;
    }
  }

  const std::string& s_;
  size_t pos_ = 0;
  std::string err_;
};

std::string trimmed(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

}  // namespace

// ---- masks ------------------------------------------------------------------------------------------------

Result<GroundTruth> truthFromMask(const ImageView& mask, const TruthReadOptions& o) {
  if (!(o.maskThreshold > 0.0 && o.maskThreshold <= 1.0))
    return Error(ErrorCode::kInvalidArgument, "mask threshold must be in (0, 1]");
  if (mask.empty()) return Error(ErrorCode::kEmpty, "the truth mask is empty");
  try {
    const int type = mask.format == PixelFormat::kMono8 ? CV_8UC1 : CV_16UC1;
    const cv::Mat m(mask.height, mask.width, type, const_cast<std::uint8_t*>(mask.data), mask.strideBytes);
    double maxV = 0.0;
    cv::minMaxLoc(m, nullptr, &maxV);
    const double full = mask.format == PixelFormat::kMono8 ? 255.0 : 65535.0;
    // A label image with values 0/1 (common for binary masks) is read as such, not as "all below threshold".
    const double thr = maxV <= 1.0 ? 0.5 : o.maskThreshold * full;
    cv::Mat binary;
    cv::compare(m, cv::Scalar(thr - 1e-9), binary, cv::CMP_GE);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
    GroundTruth gt;
    gt.width = mask.width;
    gt.height = mask.height;
    for (int i = 1; i < n; ++i) {
      if (stats.at<int>(i, cv::CC_STAT_AREA) < o.maskMinAreaPx) continue;
      const cv::Rect r(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
      cv::Mat region = labels(r) == i;
      Image img(r.width, r.height, PixelFormat::kMono8);
      for (int y = 0; y < r.height; ++y) std::memcpy(img.row(y), region.ptr(y), static_cast<size_t>(r.width));
      gt.regions.push_back(TruthRegion::fromMask(std::move(img), r.x, r.y));
    }
    return gt;
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kInternal, std::string("OpenCV failed on the truth mask: ") + e.what());
  }
}

Result<GroundTruth> loadMaskTruth(const std::string& path, const TruthReadOptions& options) {
  auto img = loadImage(path);
  if (!img) return std::move(img).withContext("reading truth mask " + path).error();
  return std::move(truthFromMask(img->view(), options)).withContext("reading truth mask " + path);
}

// ---- Pascal VOC -------------------------------------------------------------------------------------------

Result<GroundTruth> parseVocTruth(const std::string& xml, const TruthReadOptions& o) {
  auto root = XmlParser(xml).parse();
  if (!root) return root.error();
  if (root->name != "annotation")
    return Error(ErrorCode::kCorruptData, "not a Pascal VOC file: root element is <" + root->name + ">");
  GroundTruth gt;
  auto number = [](const XmlNode* parent, const char* tag, double& out) -> Result<void> {
    const XmlNode* n = parent ? parent->child(tag) : nullptr;
    if (!n) return Error(ErrorCode::kCorruptData, std::string("missing <") + tag + ">");
    if (!parseDouble(trimmed(n->text), out))
      return Error(ErrorCode::kCorruptData,
                   std::string("<") + tag + "> is not a number: '" + trimmed(n->text) + "'");
    return {};
  };
  if (const XmlNode* size = root->child("size")) {
    double w = 0, h = 0;
    if (number(size, "width", w) && number(size, "height", h)) {
      gt.width = static_cast<int>(w);
      gt.height = static_cast<int>(h);
    }
  }
  int index = 0;
  for (const auto& obj : root->children) {
    if (obj.name != "object") continue;
    ++index;
    const std::string where = "object " + std::to_string(index);
    const XmlNode* nameNode = obj.child("name");
    const std::string label = nameNode ? trimmed(nameNode->text) : std::string();
    const XmlNode* bb = obj.child("bndbox");
    if (!bb) return Error(ErrorCode::kCorruptData, where + " has no <bndbox>");
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    for (auto [tag, out] :
         {std::pair<const char*, double*>{"xmin", &x0}, {"ymin", &y0}, {"xmax", &x1}, {"ymax", &y1}}) {
      if (auto r = number(bb, tag, *out); !r) return std::move(r).withContext(where).error();
    }
    if (x1 < x0 || y1 < y0) return Error(ErrorCode::kCorruptData, where + " has xmax < xmin or ymax < ymin");
    if (!wanted(o, label)) continue;
    gt.regions.push_back(TruthRegion::fromBox(BoxF{x0 - 1.0, y0 - 1.0, x1, y1}, label));
  }
  return gt;
}

Result<GroundTruth> loadVocTruth(const std::string& path, const TruthReadOptions& options) {
  auto text = readText(path);
  if (!text) return text.error();
  return std::move(parseVocTruth(*text, options)).withContext("reading Pascal VOC truth " + path);
}

// ---- labelme ----------------------------------------------------------------------------------------------

Result<GroundTruth> parseLabelmeTruth(const std::string& json, const TruthReadOptions& o) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json);
  } catch (const nlohmann::json::parse_error& e) {
    // The library's message names the line and column ("parse error at line 3, column 3: ...").
    return Error(ErrorCode::kCorruptData, std::string("labelme file is not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) return Error(ErrorCode::kCorruptData, "labelme file is not a JSON object");
  GroundTruth gt;
  if (const auto w = doc.find("imageWidth"); w != doc.end() && w->is_number()) gt.width = w->get<int>();
  if (const auto h = doc.find("imageHeight"); h != doc.end() && h->is_number()) gt.height = h->get<int>();
  const auto shapes = doc.find("shapes");
  if (shapes == doc.end() || !shapes->is_array())
    return Error(ErrorCode::kCorruptData, "labelme file has no \"shapes\" array");
  int index = 0;
  for (const auto& s : *shapes) {
    ++index;
    const std::string where = "shape " + std::to_string(index);
    if (!s.is_object()) return Error(ErrorCode::kCorruptData, where + " is not an object");
    const auto label = s.find("label");
    const std::string name =
        label != s.end() && label->is_string() ? label->get<std::string>() : std::string();
    const auto type = s.find("shape_type");
    const std::string shapeType = type != s.end() && type->is_string() ? type->get<std::string>() : "polygon";
    const auto points = s.find("points");
    if (points == s.end() || !points->is_array())
      return Error(ErrorCode::kCorruptData, where + " has no \"points\" array");
    std::vector<PointF> pts;
    for (const auto& p : *points) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        return Error(ErrorCode::kCorruptData, where + ": a point is not [x, y]");
      pts.push_back(PointF{p[0].get<double>(), p[1].get<double>()});
    }
    if (shapeType == "line" || shapeType == "linestrip" || shapeType == "point" || shapeType == "points")
      continue;
    if (!wanted(o, name)) continue;
    if (shapeType == "polygon") {
      if (pts.size() < 3)
        return Error(ErrorCode::kCorruptData, where + ": a polygon needs at least 3 points");
      gt.regions.push_back(TruthRegion::fromPolygon(std::move(pts), name));
    } else if (shapeType == "rectangle") {
      if (pts.size() != 2) return Error(ErrorCode::kCorruptData, where + ": a rectangle needs 2 points");
      gt.regions.push_back(
          TruthRegion::fromBox(BoxF{std::min(pts[0].x, pts[1].x), std::min(pts[0].y, pts[1].y),
                                    std::max(pts[0].x, pts[1].x), std::max(pts[0].y, pts[1].y)},
                               name));
    } else if (shapeType == "circle") {
      if (pts.size() != 2) return Error(ErrorCode::kCorruptData, where + ": a circle needs 2 points");
      const double r = std::hypot(pts[1].x - pts[0].x, pts[1].y - pts[0].y);
      if (!(r > 0.0)) return Error(ErrorCode::kCorruptData, where + ": a circle of radius 0");
      std::vector<PointF> poly;
      for (int i = 0; i < 32; ++i) {
        const double a = 2.0 * M_PI * i / 32.0;
        poly.push_back(PointF{pts[0].x + r * std::cos(a), pts[0].y + r * std::sin(a)});
      }
      gt.regions.push_back(TruthRegion::fromPolygon(std::move(poly), name));
    } else {
      return Error(ErrorCode::kUnsupportedFormat, where + ": unknown shape_type '" + shapeType + "'");
    }
  }
  return gt;
}

Result<GroundTruth> loadLabelmeTruth(const std::string& path, const TruthReadOptions& options) {
  auto text = readText(path);
  if (!text) return text.error();
  return std::move(parseLabelmeTruth(*text, options)).withContext("reading labelme truth " + path);
}

// ---- YOLO -------------------------------------------------------------------------------------------------

Result<GroundTruth> parseYoloTruth(const std::string& text, const TruthReadOptions& o) {
  if (o.imageWidth <= 0 || o.imageHeight <= 0)
    return Error(ErrorCode::kInvalidArgument, "YOLO truth needs the image size to denormalise coordinates");
  GroundTruth gt;
  gt.width = o.imageWidth;
  gt.height = o.imageHeight;
  size_t pos = 0;
  int lineNo = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    std::vector<std::string> tokens;
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const size_t b = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i > b) tokens.push_back(line.substr(b, i - b));
    }
    if (tokens.empty()) continue;
    const std::string where = "line " + std::to_string(lineNo);
    std::vector<double> v(tokens.size());
    for (size_t k = 0; k < tokens.size(); ++k)
      if (!parseDouble(tokens[k], v[k]))
        return Error(ErrorCode::kCorruptData, where + ": '" + tokens[k] + "' is not a number");
    const std::string label = tokens[0];
    for (size_t k = 1; k < v.size(); ++k)
      if (v[k] < -1e-3 || v[k] > 1.0 + 1e-3)
        return Error(ErrorCode::kCorruptData, where + ": coordinate " + tokens[k] + " is outside [0, 1]");
    if (!wanted(o, label)) continue;
    if (v.size() == 5) {
      const double cx = v[1] * o.imageWidth, cy = v[2] * o.imageHeight;
      const double w = v[3] * o.imageWidth, h = v[4] * o.imageHeight;
      gt.regions.push_back(TruthRegion::fromBox(BoxF{cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2}, label));
      continue;
    }
    if ((v.size() - 1) % 2 != 0)
      return Error(ErrorCode::kCorruptData, where + ": odd number of polygon coordinates");
    if (v.size() < 7) return Error(ErrorCode::kCorruptData, where + ": a polygon needs at least 3 points");
    std::vector<PointF> poly;
    for (size_t k = 1; k + 1 < v.size(); k += 2)
      poly.push_back(PointF{v[k] * o.imageWidth, v[k + 1] * o.imageHeight});
    gt.regions.push_back(TruthRegion::fromPolygon(std::move(poly), label));
  }
  return gt;
}

Result<GroundTruth> loadYoloTruth(const std::string& path, const TruthReadOptions& options) {
  bool missing = false;
  auto text = readText(path, &missing);
  if (!text) {
    if (!missing) return text.error();
    // A missing label file is how YOLO data sets mark a defect-free image.
    return parseYoloTruth(std::string(), options);
  }
  return std::move(parseYoloTruth(*text, options)).withContext("reading YOLO truth " + path);
}

Result<GroundTruth> loadTruth(const std::string& path, TruthFormat format, const TruthReadOptions& options) {
  switch (format) {
    case TruthFormat::kMask:
      return loadMaskTruth(path, options);
    case TruthFormat::kVoc:
      return loadVocTruth(path, options);
    case TruthFormat::kLabelme:
      return loadLabelmeTruth(path, options);
    case TruthFormat::kYolo:
      return loadYoloTruth(path, options);
  }
  return Error(ErrorCode::kInvalidArgument, "unknown truth format");
}

// ---- synthetic scenes -------------------------------------------------------------------------------------

namespace {

// Fast noise: xorshift + the sum of four uniforms (Irwin-Hall), close enough to Gaussian for a sensor model.
struct FastNoise {
  std::uint64_t s;
  explicit FastNoise(std::uint64_t seed) : s(seed * 0x9E3779B97F4A7C15ull + 1) {}
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  double gauss() {
    const std::uint64_t r = next();
    const double sum =
        static_cast<double>((r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48));
    return (sum / 65536.0 - 2.0) * 1.7320508;  // var of the sum = 4/12
  }
};

bool overlapsAny(const BoxF& b, const std::vector<BoxF>& taken, double gap) {
  for (const auto& t : taken)
    if (b.x0 - gap < t.x1 && t.x0 < b.x1 + gap && b.y0 - gap < t.y1 && t.y0 < b.y1 + gap) return true;
  return false;
}

// Adds `amp * profile(distance)` over a box, where the caller gives the distance of a pixel centre to the
// shape.
template <typename Dist>
void paint(Image& img, const BoxF& box, double amp, double halfWidth, Dist dist) {
  const int x0 = std::max(0, static_cast<int>(std::floor(box.x0)) - 2);
  const int y0 = std::max(0, static_cast<int>(std::floor(box.y0)) - 2);
  const int x1 = std::min(img.width(), static_cast<int>(std::ceil(box.x1)) + 2);
  const int y1 = std::min(img.height(), static_cast<int>(std::ceil(box.y1)) + 2);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const double d = dist(x + 0.5, y + 0.5);
      const double cover = std::clamp(halfWidth + 0.5 - d, 0.0, 1.0);  // 1 px soft edge
      if (cover <= 0.0) continue;
      std::uint8_t& v = img.at8(x, y);
      v = static_cast<std::uint8_t>(std::clamp(v + amp * cover, 0.0, 255.0));
    }
}

}  // namespace

SyntheticScene makeSyntheticScene(const SyntheticSceneOptions& o) {
  SyntheticScene scene;
  scene.image = Image(o.width, o.height, PixelFormat::kMono8);
  scene.truth.width = o.width;
  scene.truth.height = o.height;
  FastNoise noise(o.seed);
  const double cx = o.width / 2.0;
  // Vignetting across the sensor (x) and, more weakly, uneven strobe along the scan (y).
  const double rx = std::max(1.0, cx), ry = std::max(1.0, static_cast<double>(o.height));
  for (int y = 0; y < o.height; ++y) {
    std::uint8_t* row = scene.image.row(y);
    const double strobe = 1.0 + 0.15 * std::sin(2.0 * M_PI * y / ry * 1.5);
    for (int x = 0; x < o.width; ++x) {
      const double u = (x + 0.5 - cx) / rx;
      const double b = o.background * strobe * (1.0 - o.vignetting * u * u);
      row[x] = static_cast<std::uint8_t>(std::clamp(b + o.noiseSigma * noise.gauss() + 0.5, 0.0, 255.0));
    }
  }
  std::mt19937 rng(o.seed);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  std::vector<BoxF> taken;
  const double m = o.margin;
  auto place = [&](double halfExtent, double& px, double& py) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      px = uni(m + halfExtent, o.width - m - halfExtent);
      py = uni(m + halfExtent, o.height - m - halfExtent);
      const BoxF b{px - halfExtent, py - halfExtent, px + halfExtent, py + halfExtent};
      if (!overlapsAny(b, taken, 16.0)) {
        taken.push_back(b);
        return true;
      }
    }
    return false;
  };
  for (int i = 0; i < o.scratches; ++i) {
    const double len = uni(60.0, std::min(360.0, 0.8 * std::min(o.width, o.height) - 2 * m));
    const double ang = uni(0.0, M_PI);
    const double hw = uni(0.5, 1.5);
    double px = 0, py = 0;
    if (!place(len / 2 + 3, px, py)) continue;
    const double dx = std::cos(ang) * len / 2, dy = std::sin(ang) * len / 2;
    const PointF a{px - dx, py - dy}, b{px + dx, py + dy};
    const double amp = o.defectContrast * uni(0.6, 1.0);
    const BoxF bb{std::min(a.x, b.x) - hw - 1, std::min(a.y, b.y) - hw - 1, std::max(a.x, b.x) + hw + 1,
                  std::max(a.y, b.y) + hw + 1};
    paint(scene.image, bb, amp, hw, [&](double x, double y) {
      const double vx = b.x - a.x, vy = b.y - a.y;
      const double t = std::clamp(((x - a.x) * vx + (y - a.y) * vy) / (vx * vx + vy * vy), 0.0, 1.0);
      return std::hypot(x - (a.x + t * vx), y - (a.y + t * vy));
    });
    // Truth: the scratch's rectangle, half a pixel wider than its painted core.
    const double nx = -std::sin(ang) * (hw + 0.5), ny = std::cos(ang) * (hw + 0.5);
    scene.truth.regions.push_back(TruthRegion::fromPolygon(
        {{a.x + nx, a.y + ny}, {b.x + nx, b.y + ny}, {b.x - nx, b.y - ny}, {a.x - nx, a.y - ny}}, "scratch"));
  }
  for (int i = 0; i < o.pits; ++i) {
    const double r = uni(4.0, 12.0);
    double px = 0, py = 0;
    if (!place(r + 2, px, py)) continue;
    const double amp = o.defectContrast * uni(0.8, 1.0);
    paint(scene.image, BoxF{px - r - 1, py - r - 1, px + r + 1, py + r + 1}, amp, r,
          [&](double x, double y) { return std::hypot(x - px, y - py); });
    std::vector<PointF> poly;
    for (int k = 0; k < 24; ++k) {
      const double t = 2.0 * M_PI * k / 24.0;
      poly.push_back(PointF{px + (r + 0.5) * std::cos(t), py + (r + 0.5) * std::sin(t)});
    }
    scene.truth.regions.push_back(TruthRegion::fromPolygon(std::move(poly), "pit"));
  }
  for (int i = 0; i < o.dust; ++i) {
    const double r = uni(0.5, 1.3);
    double px = 0, py = 0;
    if (!place(r + 2, px, py)) continue;
    paint(scene.image, BoxF{px - r - 1, py - r - 1, px + r + 1, py + r + 1}, o.defectContrast * uni(0.8, 1.2),
          r, [&](double x, double y) { return std::hypot(x - px, y - py); });
    scene.dust.push_back(BoxF{px - r - 0.5, py - r - 0.5, px + r + 0.5, py + r + 0.5});
  }
  return scene;
}

}  // namespace specscan::core
