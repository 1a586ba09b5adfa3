#include "app/cli/cli_detect.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cstdio>

#include "app/cli/cli_common.h"
#include "core/inspection/defect_detector.h"
#include "core/inspection/evaluation.h"
#include "core/inspection/ground_truth.h"

namespace specscan::app {
namespace {

using Clock = std::chrono::steady_clock;

const QStringList kImageSuffixes = {"png", "jpg", "jpeg", "bmp", "tif", "tiff", "pgm", "pnm"};

// Files named on the command line, and the images inside named folders (sorted, not recursive).
core::Result<QStringList> collectImages(const QStringList& args) {
  QStringList out;
  for (const QString& a : args) {
    const QFileInfo fi(a);
    if (!fi.exists())
      return core::Error(core::ErrorCode::kNotFound, "no such image or folder: " + a.toStdString());
    if (fi.isDir()) {
      QStringList filters;
      for (const QString& s : kImageSuffixes) filters << "*." + s << "*." + s.toUpper();
      for (const QString& f : QDir(a).entryList(filters, QDir::Files, QDir::Name)) out << QDir(a).filePath(f);
    } else {
      out << a;
    }
  }
  if (out.isEmpty()) return core::Error(core::ErrorCode::kEmpty, "no images found in the given folders");
  return out;
}

core::Result<double> number(const QCommandLineParser& p, const QString& name, double lo, double hi) {
  bool ok = false;
  const double v = p.value(name).toDouble(&ok);
  if (!ok || !(v >= lo && v <= hi))
    return core::Error(core::ErrorCode::kInvalidArgument, "--" + name.toStdString() +
                                                              " must be a number in [" + std::to_string(lo) +
                                                              ", " + std::to_string(hi) + "]");
  return v;
}

QJsonValue metric(double v, bool have) {
  return have ? QJsonValue(v) : QJsonValue();
}

}  // namespace

int runDetect(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Detects defects on images and scores them against ground truth.");
  parser.addHelpOption();
  parser.addPositionalArgument("IMAGE|DIR", "Images, or folders of images (png, jpg, bmp, tif, pgm).",
                               "IMAGE|DIR...");
  parser.addOption({"truth",
                    "Ground truth: a folder holding NAME.png / NAME.xml / NAME.json / NAME.txt for image "
                    "NAME.ext, or one file when a single image is given.",
                    "PATH"});
  parser.addOption({"truth-format",
                    "Truth format: mask, voc, labelme or yolo (default: by the file found, in the "
                    "order json, xml, txt, png).",
                    "FORMAT"});
  parser.addOption(
      {"mask-threshold", "Masks: defect where value >= this fraction of full scale; default 0.5.", "T"});
  parser.addOption({"label", "Score only truth regions with this label (repeatable).", "NAME"});
  parser.addOption({"skip-unlabelled",
                    "Skip images without a truth file instead of failing (YOLO: a missing file "
                    "always means defect-free)."});
  parser.addOption(
      {"strategy", "Detection: paper (Gaussian, Canny, contours, area >= s) or default.", "paper|default"});
  parser.addOption({"preset",
                    "Parameters: darkfield (SpecScan's line-scan cell, default) or pitting (bright-field "
                    "photographs with dark pits, e.g. BSData).",
                    "NAME"});
  parser.addOption(
      {"polarity", "Default strategy: bright, dark or both defects (overrides the preset).", "P"});
  parser.addOption({"min-area", "Area threshold s in px (overrides the preset).", "PX"});
  parser.addOption({"min-iou", "Matching: box IoU that counts as a hit; default 0.1.", "IOU"});
  parser.addOption(
      {"no-centre-match", "Matching: do not count a detection whose centre lies in a region as a hit."});
  parser.addOption({"json", "Print one JSON object instead of the table."});
  if (!parser.parse(QStringList{"specscan-cli detect"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  if (parser.positionalArguments().isEmpty())
    return reportUsageError("detect needs at least one IMAGE or DIR (see --help)");

  // --- parameters ---
  core::DetectorStrategy strategy = core::DetectorStrategy::kDefault;
  if (parser.isSet("strategy")) {
    auto s = core::parseStrategy(parser.value("strategy").toStdString());
    if (!s) return reportError(s.error());
    strategy = *s;
  }
  core::DetectorPreset preset = core::DetectorPreset::kDarkField;
  if (parser.isSet("preset")) {
    const QString v = parser.value("preset");
    if (v == "pitting")
      preset = core::DetectorPreset::kBrightFieldPitting;
    else if (v != "darkfield")
      return reportUsageError("--preset must be darkfield or pitting, not '" + v + "'");
  }
  core::DetectorParams params = core::detectorPreset(preset, strategy);
  if (parser.isSet("polarity")) {
    auto p = core::parsePolarity(parser.value("polarity").toStdString());
    if (!p) return reportError(p.error());
    params.polarity = *p;
  }
  if (parser.isSet("min-area")) {
    auto v = number(parser, "min-area", 0.0, 1e9);
    if (!v) return reportError(v.error());
    params.minAreaPx = *v;
  }
  core::MatchOptions match;
  if (parser.isSet("min-iou")) {
    auto v = number(parser, "min-iou", 0.0, 1.0);
    if (!v) return reportError(v.error());
    match.minIou = *v;
  }
  match.centreInside = !parser.isSet("no-centre-match");
  core::TruthReadOptions truthOptions;
  if (parser.isSet("mask-threshold")) {
    auto v = number(parser, "mask-threshold", 1e-6, 1.0);
    if (!v) return reportError(v.error());
    truthOptions.maskThreshold = *v;
  }
  for (const QString& l : parser.values("label")) truthOptions.labels.push_back(l.toStdString());
  bool formatGiven = false;
  core::TruthFormat format = core::TruthFormat::kLabelme;
  if (parser.isSet("truth-format")) {
    auto f = core::parseTruthFormat(parser.value("truth-format").toStdString());
    if (!f) return reportError(f.error());
    format = *f;
    formatGiven = true;
  }
  const bool haveTruth = parser.isSet("truth");
  const QString truthPath = parser.value("truth");
  if (haveTruth && !QFileInfo::exists(truthPath))
    return reportError(
        core::Error(core::ErrorCode::kNotFound, "no such truth file or folder: " + truthPath.toStdString()));
  if (auto v = core::validateParams(params); !v) return reportError(v.error());

  auto images = collectImages(parser.positionalArguments());
  if (!images) return reportError(images.error());
  if (haveTruth && !QFileInfo(truthPath).isDir() && images->size() != 1)
    return reportUsageError("--truth names a file; with several images it must be a folder");

  // --- run ---
  const bool json = parser.isSet("json");
  core::EvaluationTable table;
  QJsonArray perImage;
  double megapixels = 0.0, seconds = 0.0;
  int scored = 0, totalDetections = 0;
  const auto wall0 = Clock::now();
  if (!json) {
    if (haveTruth)
      std::printf("%-40s %10s %5s %5s %5s %5s %9s %9s %9s %8s\n", "image", "size", "dets", "TP", "FP", "FN",
                  "Precision", "Recall", "F-meas", "ms");
    else
      std::printf("%-40s %10s %5s %8s  classes\n", "image", "size", "dets", "ms");
  }
  for (const QString& path : *images) {
    const QFileInfo fi(path);
    auto img = core::loadImage(path.toStdString());
    if (!img) return reportError(img.error());
    const auto t0 = Clock::now();
    auto dets = core::detectDefects(img->view(), params);
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!dets) return reportError(std::move(dets).withContext("detecting on " + path.toStdString()).error());
    seconds += dt;
    megapixels += static_cast<double>(img->width()) * img->height() / 1e6;
    totalDetections += static_cast<int>(dets->size());
    QJsonObject row{{"image", fi.fileName()},
                    {"width", img->width()},
                    {"height", img->height()},
                    {"detections", static_cast<int>(dets->size())},
                    {"seconds", dt}};
    QJsonArray detArray;
    for (const auto& d : *dets)
      detArray.append(QJsonObject{{"x", d.box.x},
                                  {"y", d.box.y},
                                  {"width", d.box.width},
                                  {"height", d.box.height},
                                  {"area_px", d.areaPx},
                                  {"class", core::defectClassName(d.defectClass)},
                                  {"score", d.score},
                                  {"mean_intensity", d.meanIntensity},
                                  {"max_intensity", d.maxIntensity}});
    row["defects"] = detArray;
    const QString size = QString("%1x%2").arg(img->width()).arg(img->height());
    if (!haveTruth) {
      if (!json) {
        int counts[4] = {0, 0, 0, 0};
        for (const auto& d : *dets) counts[static_cast<int>(d.defectClass)]++;
        std::printf("%-40s %10s %5d %8.1f  scratch %d, pit %d, dust %d, other %d\n",
                    qPrintable(fi.fileName()), qPrintable(size), static_cast<int>(dets->size()), dt * 1e3,
                    counts[0], counts[1], counts[2], counts[3]);
      }
      perImage.append(row);
      continue;
    }
    // Truth for NAME.ext: TRUTH_DIR/NAME.<format's extension>, or the file itself for a single image.
    QString truthFile;
    core::TruthFormat fmt = format;
    if (QFileInfo(truthPath).isDir()) {
      const QDir dir(truthPath);
      if (formatGiven) {
        truthFile = dir.filePath(fi.completeBaseName() + core::truthFileExtension(format));
      } else {
        for (auto f : {core::TruthFormat::kLabelme, core::TruthFormat::kVoc, core::TruthFormat::kYolo,
                       core::TruthFormat::kMask}) {
          const QString c = dir.filePath(fi.completeBaseName() + core::truthFileExtension(f));
          if (QFileInfo::exists(c)) {
            truthFile = c;
            fmt = f;
            break;
          }
        }
      }
    } else {
      truthFile = truthPath;
      if (!formatGiven) {
        const QString suffix = "." + QFileInfo(truthPath).suffix().toLower();
        for (auto f : {core::TruthFormat::kLabelme, core::TruthFormat::kVoc, core::TruthFormat::kYolo,
                       core::TruthFormat::kMask})
          if (suffix == core::truthFileExtension(f)) fmt = f;
      }
    }
    const bool missing = truthFile.isEmpty() || !QFileInfo::exists(truthFile);
    if (missing && fmt != core::TruthFormat::kYolo) {
      if (parser.isSet("skip-unlabelled")) continue;
      return reportError(
          core::Error(core::ErrorCode::kNotFound, "no truth file for " + fi.fileName().toStdString() +
                                                      " in " + truthPath.toStdString() +
                                                      " (use --skip-unlabelled to skip such images)"));
    }
    core::TruthReadOptions o = truthOptions;
    o.imageWidth = img->width();
    o.imageHeight = img->height();
    auto gt = core::loadTruth(truthFile.toStdString(), fmt, o);
    if (!gt) return reportError(gt.error());
    const core::ImageEvaluation ev = core::evaluateImage(*dets, *gt, match);
    table.add(fi.fileName().toStdString(), ev.counts);
    ++scored;
    row["tp"] = ev.counts.tp;
    row["fp"] = ev.counts.fp;
    row["fn"] = ev.counts.fn;
    row["precision"] = ev.counts.precision();
    row["recall"] = ev.counts.recall();
    row["f1"] = ev.counts.f1();
    perImage.append(row);
    if (!json)
      std::printf("%-40s %10s %5d %5d %5d %5d %9.3f %9.3f %9.3f %8.1f\n", qPrintable(fi.fileName()),
                  qPrintable(size), static_cast<int>(dets->size()), ev.counts.tp, ev.counts.fp, ev.counts.fn,
                  ev.counts.precision(), ev.counts.recall(), ev.counts.f1(), dt * 1e3);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  const core::DetectionCounts total = table.total();
  if (json) {
    QJsonObject o{{"strategy", core::strategyName(strategy)},
                  {"preset", preset == core::DetectorPreset::kDarkField ? "darkfield" : "pitting"},
                  {"images", static_cast<int>(perImage.size())},
                  {"scored_images", scored},
                  {"detections", totalDetections},
                  {"megapixels", megapixels},
                  {"seconds", seconds},
                  {"wall_seconds", wall},
                  {"tp", haveTruth ? QJsonValue(total.tp) : QJsonValue()},
                  {"fp", haveTruth ? QJsonValue(total.fp) : QJsonValue()},
                  {"fn", haveTruth ? QJsonValue(total.fn) : QJsonValue()},
                  {"precision", metric(total.precision(), haveTruth)},
                  {"recall", metric(total.recall(), haveTruth)},
                  {"f1", metric(total.f1(), haveTruth)},
                  {"per_image", perImage}};
    std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
  } else {
    if (haveTruth)
      std::printf("%-40s %10s %5d %5d %5d %5d %9.3f %9.3f %9.3f %8.1f\n", "total", "", totalDetections,
                  total.tp, total.fp, total.fn, total.precision(), total.recall(), total.f1(), seconds * 1e3);
    std::printf("%d images, %.2f Mpx, %.3f s detecting (%.1f Mpx/s), strategy %s\n",
                static_cast<int>(perImage.size()), megapixels, seconds,
                seconds > 0 ? megapixels / seconds : 0.0, core::strategyName(strategy));
  }
  return kExitOk;
}

}  // namespace specscan::app
