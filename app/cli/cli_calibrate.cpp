#include "app/cli/cli_calibrate.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <cmath>
#include <cstdio>

#include "app/cli/cli_common.h"
#include "core/calibration/calibration_board.h"
#include "core/calibration/calibration_dataset.h"
#include "core/calibration/camera_calibration.h"
#include "core/calibration/hand_eye.h"
#include "core/calibration/synthetic_calibration.h"
#include "core/cell/cell_description.h"

namespace specscan::app {
namespace {

constexpr double kDeg = M_PI / 180.0;

constexpr const char* kUsage =
    "usage: specscan-cli calibrate <what> ...\n"
    "  hand-eye DIR [--cell FILE] [--out CELL] [--method park] [--board-spec SPEC] [--json]\n"
    "                 depth camera to robot base from a recorded data set (poses.json, intrinsics.json, "
    "images)\n"
    "  synth DIR [--poses N] [--seed S] [--noise-px X] [--robot-noise-mm X] [--board-spec SPEC]\n"
    "                 write a synthetic data set (the board on the flange seen by the nominal depth camera)\n"
    "  intrinsics DIR [--board-spec SPEC] [--json]\n"
    "                 area-camera intrinsics from the data set's images\n"
    "  board OUT.png [--board-spec SPEC] [--dpi 300]\n"
    "                 the board to print\n"
    "SPEC: COLSxROWS:MARKER_M:SEPARATION_M[:DICTIONARY[:FIRST_ID]], default 4x3:0.04:0.01:DICT_5X5_100:0\n"
    "      (ArUco grid), or charuco:COLSxROWS:SQUARE_M:MARKER_M[:DICTIONARY[:FIRST_ID]], e.g.\n"
    "      charuco:8x6:0.025:0.018:DICT_4X4_50:0 (ChArUco board, squares)\n";

core::Error invalid(const std::string& m) {
  return core::Error(core::ErrorCode::kInvalidArgument, m);
}

core::Result<double> number(const QCommandLineParser& p, const QString& name, double min, double max) {
  bool ok = false;
  const double v = p.value(name).toDouble(&ok);
  if (!ok || !std::isfinite(v) || v < min || v > max)
    return invalid("--" + name.toStdString() + " must be a number in [" + QString::number(min).toStdString() +
                   ", " + QString::number(max).toStdString() + "], not '" + p.value(name).toStdString() +
                   "'");
  return v;
}

core::Result<core::BoardSpec> boardOption(const QCommandLineParser& p, const core::BoardSpec& fallback) {
  if (!p.isSet("board-spec")) return fallback;
  return std::move(core::parseBoardSpec(p.value("board-spec").toStdString())).withContext("--board-spec");
}

// Parses the sub-command's arguments: nullopt-like false with the exit code set when it should stop.
bool parse(QCommandLineParser& parser, const QString& name, const QStringList& args, int& exitCode) {
  parser.addHelpOption();
  if (!parser.parse(QStringList{"specscan-cli calibrate " + name} + args)) {
    exitCode = reportUsageError(parser.errorText());
    return false;
  }
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    exitCode = kExitOk;
    return false;
  }
  if (parser.positionalArguments().size() != 1) {
    exitCode = reportUsageError("calibrate " + name + " takes exactly one argument (see --help)");
    return false;
  }
  return true;
}

QJsonArray matrixJson(const Eigen::Isometry3d& T) {
  QJsonArray rows;
  for (int r = 0; r < 4; ++r) {
    QJsonArray row;
    for (int c = 0; c < 4; ++c) row.append(T.matrix()(r, c));
    rows.append(row);
  }
  return rows;
}

QString poseText(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(T.linear());
  const Eigen::Vector3d rv = aa.axis() * aa.angle();
  const Eigen::Vector3d p = T.translation();
  const QLocale c = QLocale::c();
  return QString("position [%1, %2, %3] m, rotation vector [%4, %5, %6] rad")
      .arg(c.toString(p.x(), 'f', 5), c.toString(p.y(), 'f', 5), c.toString(p.z(), 'f', 5),
           c.toString(rv.x(), 'f', 5), c.toString(rv.y(), 'f', 5), c.toString(rv.z(), 'f', 5));
}

int handEye(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Calibrate the depth camera against the robot base (eye-to-hand).");
  parser.addPositionalArgument("DIR", "Data set folder: poses.json, intrinsics.json, [board.json], images.");
  parser.addOption({"cell", "Cell file to start from (default: the nominal cell).", "FILE"});
  parser.addOption({"out", "Write the calibrated cell file here (atomically).", "CELL"});
  parser.addOption(
      {"method", "tsai, park (default), horaud, andreff, daniilidis, shah or li.", "name", "park"});
  parser.addOption({"board-spec", "The board (overrides the data set's board.json).", "SPEC"});
  parser.addOption({"json", "Print one JSON object instead of the report."});
  int code = kExitOk;
  if (!parse(parser, "hand-eye", args, code)) return code;
  auto method = core::handEyeMethodFromName(parser.value("method").toStdString());
  if (!method) return reportError(std::move(method.error().withContext("--method")));
  auto data = core::readCalibrationDataset(parser.positionalArguments().front().toStdString());
  if (!data) return reportError(data.error());
  auto board = boardOption(parser, data->board.value_or(core::BoardSpec{}));
  if (!board) return reportError(board.error());
  core::CellDescription cell;
  std::vector<std::string> warnings;
  if (parser.isSet("cell")) {
    auto c = core::loadCellDescription(parser.value("cell").toStdString(), &warnings);
    if (!c) return reportError(c.error());
    cell = std::move(*c);
  }
  core::HandEyeOptions options;
  options.method = *method;
  auto result = core::calibrateEyeToHand(*data, &*board, options);
  if (!result) return reportError(result.error());
  const auto& r = *result;
  core::applyHandEyeToCell(r, core::utcTimestampNow(), cell);
  if (parser.isSet("out"))
    if (auto s = core::saveCellDescription(cell, parser.value("out").toStdString()); !s)
      return reportError(s.error());
  for (const auto& w : r.warnings) warnings.push_back(w);
  if (parser.isSet("json")) {
    QJsonObject o;
    o["T_base_depth"] = matrixJson(r.T_base_camera);
    o["T_flange_board"] = matrixJson(r.T_flange_board);
    o["rms_mm"] = r.rmsPositionM * 1e3;
    o["rms_deg"] = r.rmsRotationRad / kDeg;
    o["max_mm"] = r.maxPositionM * 1e3;
    o["max_deg"] = r.maxRotationRad / kDeg;
    o["poses_used"] = r.posesUsed;
    o["poses_skipped"] = static_cast<int>(r.skipped.size());
    o["method"] = core::handEyeMethodName(r.method);
    QJsonArray residuals, skipped, warn;
    for (const auto& res : r.residuals)
      residuals.append(QJsonObject{{"image", QString::fromStdString(res.label)},
                                   {"position_mm", res.positionM * 1e3},
                                   {"rotation_deg", res.rotationRad / kDeg}});
    for (const auto& s : r.skipped) skipped.append(QString::fromStdString(s));
    for (const auto& w : warnings) warn.append(QString::fromStdString(w));
    o["residuals"] = residuals;
    o["skipped"] = skipped;
    o["warnings"] = warn;
    o["cell_written"] = parser.isSet("out") ? parser.value("out") : QJsonValue();
    std::fputs(QJsonDocument(o).toJson(QJsonDocument::Indented).constData(), stdout);
    return kExitOk;
  }
  const QLocale c = QLocale::c();
  QString out;
  out += QString("hand-eye calibration (%1), %2 poses used, %3 skipped\n")
             .arg(core::handEyeMethodName(r.method))
             .arg(r.posesUsed)
             .arg(r.skipped.size());
  out += "  T_base_depth   " + poseText(r.T_base_camera) + "\n";
  out += "  T_flange_board " + poseText(r.T_flange_board) + "\n";
  out += QString("  residuals      RMS %1 mm / %2 deg, max %3 mm / %4 deg\n")
             .arg(c.toString(r.rmsPositionM * 1e3, 'f', 3), c.toString(r.rmsRotationRad / kDeg, 'f', 3),
                  c.toString(r.maxPositionM * 1e3, 'f', 3), c.toString(r.maxRotationRad / kDeg, 'f', 3));
  for (const auto& res : r.residuals)
    out += QString("    %1  %2 mm  %3 deg\n")
               .arg(QString::fromStdString(res.label), -12)
               .arg(c.toString(res.positionM * 1e3, 'f', 3), 8)
               .arg(c.toString(res.rotationRad / kDeg, 'f', 3), 7);
  for (const auto& s : r.skipped) out += "  skipped: " + QString::fromStdString(s) + "\n";
  for (const auto& w : warnings) out += "  warning: " + QString::fromStdString(w) + "\n";
  if (parser.isSet("out")) out += "  cell file written: " + parser.value("out") + "\n";
  std::fputs(out.toLocal8Bit().constData(), stdout);
  return kExitOk;
}

int synth(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Write a synthetic hand-eye data set (ground truth: the nominal cell).");
  parser.addPositionalArgument("DIR", "Folder to write (created).");
  parser.addOption({"poses", "Number of poses (default 12).", "N", "12"});
  parser.addOption({"seed", "Random seed (default 1).", "S", "1"});
  parser.addOption({"noise-px", "Corner noise, px (default 0).", "X", "0"});
  parser.addOption({"robot-noise-mm", "Reported flange position noise, mm (default 0).", "X", "0"});
  parser.addOption({"without-board", "Comma-separated pose indices whose image shows no board.", "LIST"});
  parser.addOption({"board-spec", "The board.", "SPEC"});
  int code = kExitOk;
  if (!parse(parser, "synth", args, code)) return code;
  core::SyntheticCalibrationParams p;
  auto poses = number(parser, "poses", 1, 1000);
  if (!poses || *poses != std::floor(*poses))
    return reportError(invalid("--poses must be a whole number 1..1000"));
  p.poses = static_cast<int>(*poses);
  bool ok = false;
  p.seed = parser.value("seed").toULongLong(&ok);
  if (!ok) return reportError(invalid("--seed must be a non-negative whole number"));
  auto noise = number(parser, "noise-px", 0, 10);
  if (!noise) return reportError(noise.error());
  p.pixelNoise = *noise;
  auto robot = number(parser, "robot-noise-mm", 0, 10);
  if (!robot) return reportError(robot.error());
  p.robotNoisePositionM = *robot * 1e-3;
  if (parser.isSet("without-board"))
    for (const QString& s : parser.value("without-board").split(',')) {
      const int i = s.toInt(&ok);
      if (!ok || i < 0) return reportError(invalid("--without-board takes pose indices like 0,3"));
      p.posesWithoutBoard.push_back(i);
    }
  auto board = boardOption(parser, core::BoardSpec{});
  if (!board) return reportError(board.error());
  p.board = *board;
  p.T_flange_board = core::SyntheticCalibrationParams::defaultFlangeBoard(p.board);
  auto set = core::generateSyntheticCalibration(p);
  if (!set) return reportError(set.error());
  const QString dir = parser.positionalArguments().front();
  if (auto w = core::writeSyntheticCalibration(*set, dir.toStdString()); !w) return reportError(w.error());
  std::printf("wrote %d poses to %s (true T_base_depth: %s)\n", p.poses, dir.toLocal8Bit().constData(),
              poseText(p.T_base_camera).toLocal8Bit().constData());
  return kExitOk;
}

int intrinsics(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Calibrate the area camera's intrinsics from a data set's board images.");
  parser.addPositionalArgument("DIR", "Data set folder.");
  parser.addOption({"board-spec", "The board (overrides board.json).", "SPEC"});
  parser.addOption({"json", "Print one JSON object."});
  int code = kExitOk;
  if (!parse(parser, "intrinsics", args, code)) return code;
  auto data = core::readCalibrationDataset(parser.positionalArguments().front().toStdString());
  if (!data) return reportError(data.error());
  auto board = boardOption(parser, data->board.value_or(core::BoardSpec{}));
  if (!board) return reportError(board.error());
  std::vector<core::Image> images;
  std::vector<core::ImageView> views;
  std::vector<std::string> labels;
  for (size_t i = 0; i < data->poses.size(); ++i) {
    auto img = core::loadImage(data->imagePath(i));
    if (!img) return reportError(img.error());
    images.push_back(std::move(*img));
    labels.push_back(data->poses[i].image);
  }
  for (const auto& img : images) views.push_back(img.view());
  core::CameraCalibrationOptions o;
  o.distortionTerms = 2;
  auto r = core::calibrateCamera(views, labels, *board, data->intrinsics, o);
  if (!r) return reportError(r.error());
  const auto& k = r->intrinsics;
  if (parser.isSet("json")) {
    QJsonObject j{
        {"fx", k.fx},       {"fy", k.fy},         {"cx", k.cx},         {"cy", k.cy},
        {"width", k.width}, {"height", k.height}, {"rms_px", r->rmsPx}, {"images_used", r->imagesUsed}};
    QJsonArray d;
    for (double v : k.distortion) d.append(v);
    j["distortion"] = d;
    std::fputs(QJsonDocument(j).toJson(QJsonDocument::Indented).constData(), stdout);
    return kExitOk;
  }
  std::printf("intrinsics from %d images: fx %.2f fy %.2f cx %.2f cy %.2f, reprojection RMS %.3f px\n",
              r->imagesUsed, k.fx, k.fy, k.cx, k.cy, r->rmsPx);
  std::fputs(core::cameraIntrinsicsToJson(k).c_str(), stdout);
  return kExitOk;
}

int board(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Write the calibration board as an image to print at 100 % scale.");
  parser.addPositionalArgument("OUT", "Image file (.png).");
  parser.addOption({"board-spec", "The board.", "SPEC"});
  parser.addOption({"dpi", "Print resolution (default 300).", "N", "300"});
  int code = kExitOk;
  if (!parse(parser, "board", args, code)) return code;
  auto spec = boardOption(parser, core::BoardSpec{});
  if (!spec) return reportError(spec.error());
  auto dpi = number(parser, "dpi", 50, 2400);
  if (!dpi) return reportError(dpi.error());
  auto img = core::drawBoardForPrinting(*spec, *dpi / 0.0254, 0.01);
  if (!img) return reportError(img.error());
  const QString out = parser.positionalArguments().front();
  if (auto s = core::saveImage(img->view(), out.toStdString()); !s) return reportError(s.error());
  std::printf("wrote %s: %s, %.1f x %.1f mm %s (print at %.0f dpi, no scaling; then measure a %s)\n",
              out.toLocal8Bit().constData(), core::boardSpecToString(*spec).c_str(), spec->widthM() * 1e3,
              spec->heightM() * 1e3, spec->charuco() ? "ChArUco board" : "grid", *dpi,
              spec->charuco() ? "square and a marker" : "marker");
  return kExitOk;
}

}  // namespace

int runCalibrate(const QStringList& arguments) {
  if (arguments.isEmpty()) {
    std::fputs(kUsage, stderr);
    return kExitError;
  }
  const QString what = arguments.front();
  const QStringList rest = arguments.mid(1);
  if (what == "-h" || what == "--help") {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  if (what == "hand-eye") return handEye(rest);
  if (what == "synth") return synth(rest);
  if (what == "intrinsics") return intrinsics(rest);
  if (what == "board") return board(rest);
  return reportUsageError("calibrate: unknown '" + what + "' (use hand-eye, synth, intrinsics or board)");
}

}  // namespace specscan::app
