#include "core/calibration/camera_intrinsics.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace specscan::core {

Result<void> validateCameraIntrinsics(const CameraIntrinsics& k) {
  auto bad = [](const std::string& what) {
    return Error(ErrorCode::kInvalidArgument, "intrinsics: " + what);
  };
  if (!std::isfinite(k.fx) || k.fx <= 0) return bad("fx must be positive");
  if (!std::isfinite(k.fy) || k.fy <= 0) return bad("fy must be positive");
  if (k.width <= 0 || k.height <= 0 || k.width > 100000 || k.height > 100000)
    return bad("width and height must be 1..100000 px");
  if (!std::isfinite(k.cx) || k.cx < 0 || k.cx > k.width) return bad("cx must lie inside the image");
  if (!std::isfinite(k.cy) || k.cy < 0 || k.cy > k.height) return bad("cy must lie inside the image");
  const size_t n = k.distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8) return bad("distortion must have 0, 4, 5 or 8 coefficients");
  for (double d : k.distortion)
    if (!std::isfinite(d)) return bad("distortion coefficients must be finite");
  return {};
}

std::string cameraIntrinsicsToJson(const CameraIntrinsics& k) {
  nlohmann::json j = {{"fx", k.fx},
                      {"fy", k.fy},
                      {"cx", k.cx},
                      {"cy", k.cy},
                      {"width", k.width},
                      {"height", k.height},
                      {"distortion", k.distortion}};
  return j.dump(2) + "\n";
}

Result<CameraIntrinsics> cameraIntrinsicsFromJson(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return Error(ErrorCode::kCorruptData, "intrinsics: not a JSON object");
  CameraIntrinsics k;
  auto num = [&](const char* key, double& out) -> Result<void> {
    if (!j.contains(key) || !j[key].is_number())
      return Error(ErrorCode::kCorruptData, std::string("intrinsics: ") + key + " must be a number");
    out = j[key].get<double>();
    return {};
  };
  auto integer = [&](const char* key, int& out) -> Result<void> {
    if (!j.contains(key) || !j[key].is_number_integer())
      return Error(ErrorCode::kCorruptData, std::string("intrinsics: ") + key + " must be a whole number");
    out = j[key].get<int>();
    return {};
  };
  for (auto r : {num("fx", k.fx), num("fy", k.fy), num("cx", k.cx), num("cy", k.cy),
                 integer("width", k.width), integer("height", k.height)})
    if (!r) return r.error();
  if (j.contains("distortion")) {
    if (!j["distortion"].is_array())
      return Error(ErrorCode::kCorruptData, "intrinsics: distortion must be a list of numbers");
    for (const auto& d : j["distortion"]) {
      if (!d.is_number())
        return Error(ErrorCode::kCorruptData, "intrinsics: distortion must be a list of numbers");
      k.distortion.push_back(d.get<double>());
    }
  }
  if (auto v = validateCameraIntrinsics(k); !v) return v.error();
  return k;
}

}  // namespace specscan::core
