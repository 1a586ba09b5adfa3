#include "core/calibration/calibration_dataset.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/planning/plan_export.h"

namespace specscan::core {
namespace {

namespace fs = std::filesystem;

nlohmann::json poseJson(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(T.linear());
  const Eigen::Vector3d rv = aa.axis() * aa.angle();
  const Eigen::Vector3d p = T.translation();
  return {{"position", {p.x(), p.y(), p.z()}}, {"rotation_vector", {rv.x(), rv.y(), rv.z()}}};
}

Result<Eigen::Vector3d> vector3(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) return Error(ErrorCode::kCorruptData, what + " must have 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number()) return Error(ErrorCode::kCorruptData, what + " must have 3 numbers");
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i])) return Error(ErrorCode::kCorruptData, what + " must be finite");
  }
  return v;
}

Result<Eigen::Isometry3d> poseFrom(const nlohmann::json& j, const std::string& what) {
  if (!j.is_object())
    return Error(ErrorCode::kCorruptData, what + " must be an object {position, rotation_vector}");
  if (!j.contains("position")) return Error(ErrorCode::kCorruptData, what + ".position is missing");
  if (!j.contains("rotation_vector"))
    return Error(ErrorCode::kCorruptData, what + ".rotation_vector is missing");
  auto p = vector3(j["position"], what + ".position");
  if (!p) return p.error();
  auto r = vector3(j["rotation_vector"], what + ".rotation_vector");
  if (!r) return r.error();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double angle = r->norm();
  if (angle > 1e-15) T.linear() = Eigen::AngleAxisd(angle, *r / angle).toRotationMatrix();
  T.translation() = *p;
  return T;
}

Result<std::string> readText(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error(ErrorCode::kNotFound, path.string() + " not found");
  if (!fs::is_regular_file(path, ec)) return Error(ErrorCode::kUnreadable, path.string() + " is not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error(ErrorCode::kUnreadable, path.string() + " cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string CalibrationDataset::imagePath(size_t i) const {
  return (fs::path(folder) / poses.at(i).image).string();
}

std::string poseToJson(const Eigen::Isometry3d& T) {
  return poseJson(T).dump();
}

Result<Eigen::Isometry3d> poseFromJson(const std::string& text, const std::string& what) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return Error(ErrorCode::kCorruptData, what + " is not JSON");
  return poseFrom(j, what);
}

Result<CalibrationDataset> readCalibrationDataset(const std::string& folder) {
  const std::string ctx = "reading calibration data set " + folder;
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return std::move(Error(ErrorCode::kNotFound, "folder " + folder + " not found").withContext(ctx));
  CalibrationDataset d;
  d.folder = folder;

  auto intrText = readText(fs::path(folder) / "intrinsics.json");
  if (!intrText) return std::move(intrText.error().withContext(ctx));
  auto intr = cameraIntrinsicsFromJson(*intrText);
  if (!intr) return std::move(intr.error().withContext("reading intrinsics.json").withContext(ctx));
  d.intrinsics = *intr;

  const fs::path boardPath = fs::path(folder) / "board.json";
  if (fs::exists(boardPath, ec)) {
    auto text = readText(boardPath);
    if (!text) return std::move(text.error().withContext(ctx));
    auto board = boardSpecFromJson(*text);
    if (!board) return std::move(board.error().withContext("reading board.json").withContext(ctx));
    d.board = *board;
  }

  auto posesText = readText(fs::path(folder) / "poses.json");
  if (!posesText) return std::move(posesText.error().withContext(ctx));
  const auto j = nlohmann::json::parse(*posesText, nullptr, false);
  if (j.is_discarded())
    return std::move(Error(ErrorCode::kCorruptData, "poses.json is not valid JSON").withContext(ctx));
  const nlohmann::json* list = &j;
  if (j.is_object() && j.contains("poses")) list = &j["poses"];
  if (!list->is_array())
    return std::move(Error(ErrorCode::kCorruptData, "poses.json must hold a list of {image, T_base_flange}")
                         .withContext(ctx));
  if (list->empty()) return std::move(Error(ErrorCode::kEmpty, "poses.json lists no poses").withContext(ctx));
  for (size_t i = 0; i < list->size(); ++i) {
    const auto& e = (*list)[i];
    const std::string what = "poses.json: pose " + std::to_string(i);
    if (!e.is_object() || !e.contains("image") || !e["image"].is_string())
      return std::move(Error(ErrorCode::kCorruptData, what + ": image must be a file name").withContext(ctx));
    if (!e.contains("T_base_flange"))
      return std::move(Error(ErrorCode::kCorruptData, what + ": T_base_flange is missing").withContext(ctx));
    auto T = poseFrom(e["T_base_flange"], what + ": T_base_flange");
    if (!T) return std::move(T.error().withContext(ctx));
    CalibrationPose p;
    p.image = e["image"].get<std::string>();
    p.T_base_flange = *T;
    if (!fs::is_regular_file(fs::path(folder) / p.image, ec))
      return std::move(
          Error(ErrorCode::kNotFound, what + ": image " + p.image + " not found").withContext(ctx));
    d.poses.push_back(std::move(p));
  }
  return d;
}

Result<void> writeCalibrationDataset(const CalibrationDataset& d, const std::string& folder) {
  const std::string ctx = "writing calibration data set " + folder;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec)
    return std::move(
        Error(ErrorCode::kIoError, "cannot create " + folder + ": " + ec.message()).withContext(ctx));
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : d.poses)
    list.push_back({{"image", p.image}, {"T_base_flange", poseJson(p.T_base_flange)}});
  std::string text = list.dump(2) + "\n";
  if (auto r = writeFileAtomically((fs::path(folder) / "poses.json").string(), text); !r)
    return std::move(r).withContext(ctx);
  if (auto r = writeFileAtomically((fs::path(folder) / "intrinsics.json").string(),
                                   cameraIntrinsicsToJson(d.intrinsics));
      !r)
    return std::move(r).withContext(ctx);
  if (d.board)
    if (auto r = writeFileAtomically((fs::path(folder) / "board.json").string(), boardSpecToJson(*d.board));
        !r)
      return std::move(r).withContext(ctx);
  return {};
}

}  // namespace specscan::core
