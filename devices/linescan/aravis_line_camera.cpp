#include "devices/linescan/aravis_line_camera.h"

#include <arv.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

namespace specscan::devices {

namespace {

using core::Error;
using core::ErrorCode;

// Aravis' device list and camera creation use process-wide state: one caller at a time.
std::mutex& arvSystemMutex() {
  static std::mutex m;
  return m;
}

std::string str(const char* s) {
  return s ? std::string(s) : std::string();
}

std::string takeMessage(GError*& error) {
  std::string m = error && error->message ? error->message : "unknown Aravis error";
  g_clear_error(&error);
  return m;
}

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

std::vector<std::string> enumEntries(ArvCamera* camera, const char* feature) {
  std::vector<std::string> out;
  GError* error = nullptr;
  guint n = 0;
  const char** entries = arv_camera_dup_available_enumerations_as_strings(camera, feature, &n, &error);
  if (error) g_clear_error(&error);
  if (entries) {
    for (guint i = 0; i < n; ++i) out.push_back(str(entries[i]));
    g_free(entries);
  }
  return out;
}

bool available(ArvCamera* camera, const char* feature) {
  GError* error = nullptr;
  const bool ok = arv_camera_is_feature_available(camera, feature, &error);
  if (error) g_clear_error(&error);
  return ok;
}

size_t bytesForPixels(ArvPixelFormat format, size_t pixels) {
  if (format == ARV_PIXEL_FORMAT_MONO_8) return pixels;
  if (format == ARV_PIXEL_FORMAT_MONO_12_PACKED) return (pixels * 3 + 1) / 2;
  return pixels * 2;
}

}  // namespace

std::vector<GigeCameraInfo> discoverGigeCameras() {
  std::lock_guard<std::mutex> lock(arvSystemMutex());
  arv_update_device_list();
  std::vector<GigeCameraInfo> out;
  const unsigned n = arv_get_n_devices();
  for (unsigned i = 0; i < n; ++i) {
    GigeCameraInfo info;
    info.id = str(arv_get_device_id(i));
    info.vendor = str(arv_get_device_vendor(i));
    info.model = str(arv_get_device_model(i));
    info.serial = str(arv_get_device_serial_nbr(i));
    info.address = str(arv_get_device_address(i));
    info.protocol = str(arv_get_device_protocol(i));
    out.push_back(std::move(info));
  }
  return out;
}

bool unpackMono12Packed(const uint8_t* packed, size_t packedBytes, uint16_t* out, size_t pixels) {
  if (packedBytes < (pixels * 3 + 1) / 2) return false;
  size_t i = 0;
  const uint8_t* p = packed;
  for (; i + 1 < pixels; i += 2, p += 3) {
    out[i] = static_cast<uint16_t>((p[0] << 4) | (p[1] & 0x0F));
    out[i + 1] = static_cast<uint16_t>((p[2] << 4) | (p[1] >> 4));
  }
  if (i < pixels) out[i] = static_cast<uint16_t>((p[0] << 4) | (p[1] & 0x0F));
  return true;
}

bool unpackMono16Le(const uint8_t* data, size_t bytes, uint16_t* out, size_t pixels, int bits) {
  if (bytes < 2 * pixels) return false;
  const uint16_t mask = bits >= 16 ? 0xFFFF : static_cast<uint16_t>((1u << bits) - 1u);
  for (size_t i = 0; i < pixels; ++i) {
    out[i] = static_cast<uint16_t>((data[2 * i] | (data[2 * i + 1] << 8)) & mask);
  }
  return true;
}

struct AravisLineCamera::Impl {
  AravisLineCamera* owner = nullptr;
  ArvCamera* camera = nullptr;
  ArvStream* stream = nullptr;
  gulong controlLostHandler = 0;
  std::string pixelFormatName;  ///< PixelFormat entry written by configure
  double effectiveLineRateHz = 0.0;

  static void onControlLost(ArvDevice* /*device*/, gpointer user) {
    auto* self = static_cast<AravisLineCamera*>(user);
    self->controlLost_ = true;
    self->setFault("the camera stopped answering (GigE control connection lost)",
                   "check the camera's power and network cable, then connect again");
  }
};

AravisLineCamera::AravisLineCamera(AravisCameraOptions options)
    : options_(std::move(options)), impl_(std::make_unique<Impl>()) {
  impl_->owner = this;
  options_.bufferCount = std::max(2, options_.bufferCount);
  options_.queueCapacity = std::max<size_t>(1, options_.queueCapacity);
}

AravisLineCamera::~AravisLineCamera() {
  disconnect();
}

void AravisLineCamera::setFault(const std::string& reason, const std::string& nextStep) {
  std::lock_guard<std::mutex> lock(statusMutex_);
  status_.state = ConnectionState::kFault;
  status_.reason = reason;
  status_.nextStep = nextStep;
  queueCv_.notify_all();
}

DeviceStatus AravisLineCamera::status() const {
  std::lock_guard<std::mutex> lock(statusMutex_);
  return status_;
}

LineCameraLimits AravisLineCamera::limits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return limits_;
}

LineCameraConfig AravisLineCamera::config() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return config_;
}

AravisFeatureMap AravisLineCamera::features() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return features_;
}

GigeCameraInfo AravisLineCamera::cameraInfo() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return info_;
}

core::Result<void> AravisLineCamera::connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (impl_->camera && !controlLost_ && status().state == ConnectionState::kConnected) return {};
  return connectLocked();
}

core::Result<void> AravisLineCamera::connectLocked() {
  closeLocked();
  {
    std::lock_guard<std::mutex> lock(statusMutex_);
    status_ = {ConnectionState::kConnecting, {}, {}};
  }
  controlLost_ = false;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<GigeCameraInfo> found = discoverGigeCameras();
  const std::string& want = options_.address;
  const GigeCameraInfo* match = nullptr;
  for (const GigeCameraInfo& c : found) {
    if (want.empty() || c.id == want || c.serial == want || c.address == want || c.model == want ||
        c.vendor + "-" + c.serial == want) {
      match = &c;
      break;
    }
  }
  auto fail = [&](ErrorCode code, const std::string& reason, const std::string& next) {
    {
      std::lock_guard<std::mutex> lock(statusMutex_);
      status_ = {code == ErrorCode::kNotFound ? ConnectionState::kDisconnected : ConnectionState::kFault,
                 reason, next};
    }
    return Error(code, options_.name + ": " + reason).withContext("connecting the line camera");
  };
  std::string foundText;
  for (const GigeCameraInfo& c : found) {
    foundText += (foundText.empty() ? "" : ", ") + c.id + " (" + c.address + ")";
  }
  if (foundText.empty()) foundText = "none";
  if (!match && want.empty()) {
    return fail(ErrorCode::kNotFound, "no GigE Vision camera found on the network",
                "check the camera's power and network cable and that it is on this PC's subnet");
  }
  GError* error = nullptr;
  {
    std::lock_guard<std::mutex> sys(arvSystemMutex());
    impl_->camera = arv_camera_new(match ? match->id.c_str() : want.c_str(), &error);
  }
  if (!impl_->camera) {
    const std::string why = takeMessage(error);
    if (!match) {
      return fail(ErrorCode::kNotFound,
                  "no camera matches '" + want + "' (found: " + foundText + "; " + why + ")",
                  "check devices.line_camera.address in the cell file and the camera's network link");
    }
    return fail(ErrorCode::kDeviceError, "cannot open camera " + match->id + ": " + why,
                "close other programs using the camera (only one may control it) and retry");
  }
  if (error) g_clear_error(&error);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (elapsed > options_.connectTimeoutS + 1.0) {
    closeLocked();
    return fail(ErrorCode::kTimeout,
                "opening the camera took " + std::to_string(elapsed) + " s (limit " +
                    std::to_string(options_.connectTimeoutS) + " s)",
                "check the network link to the camera");
  }
  ArvCamera* cam = impl_->camera;
  if (ArvDevice* device = arv_camera_get_device(cam)) {
    impl_->controlLostHandler =
        g_signal_connect(device, "control-lost", G_CALLBACK(&Impl::onControlLost), this);
  }
  if (match) {
    info_ = *match;
  } else {
    info_ = {};
    info_.id = str(arv_camera_get_device_id(cam, &error));
    if (error) g_clear_error(&error);
    info_.address = want;
  }
  if (info_.vendor.empty()) {
    info_.vendor = str(arv_camera_get_vendor_name(cam, &error));
    if (error) g_clear_error(&error);
    info_.model = str(arv_camera_get_model_name(cam, &error));
    if (error) g_clear_error(&error);
    info_.serial = str(arv_camera_get_device_serial_number(cam, &error));
    if (error) g_clear_error(&error);
  }
  for (const char* f : {"Width", "Height", "PixelFormat"}) {
    if (!available(cam, f)) {
      closeLocked();
      return fail(ErrorCode::kDeviceError,
                  std::string("camera ") + info_.id + " has no GenICam feature " + f +
                      " (not a supported line-scan camera)",
                  "use a GenICam camera with Width, Height and PixelFormat");
    }
  }

  // Features.
  AravisFeatureMap fm;
  if (available(cam, "AcquisitionLineRate"))
    fm.lineRateFeature = "AcquisitionLineRate";
  else if (available(cam, "AcquisitionLineRateAbs"))
    fm.lineRateFeature = "AcquisitionLineRateAbs";
  if (available(cam, "AcquisitionLineRateEnable")) fm.lineRateEnableFeature = "AcquisitionLineRateEnable";
  if (available(cam, "ExposureTime"))
    fm.exposureFeature = "ExposureTime";
  else if (available(cam, "ExposureTimeAbs"))
    fm.exposureFeature = "ExposureTimeAbs";
  fm.hasOffsetX = available(cam, "OffsetX");
  fm.pixelFormats = enumEntries(cam, "PixelFormat");
  if (available(cam, "TriggerSelector"))
    fm.lineStartTrigger = contains(enumEntries(cam, "TriggerSelector"), "LineStart");
  if (available(cam, "TriggerSource")) fm.triggerSources = enumEntries(cam, "TriggerSource");
  features_ = fm;

  // Limits from the feature ranges.
  LineCameraLimits lim;
  gint64 mn = 0, mx = 0;
  if (available(cam, "SensorWidth")) {
    lim.sensorWidthPx = static_cast<int>(arv_camera_get_integer(cam, "SensorWidth", &error));
    if (error) g_clear_error(&error);
  } else {
    arv_camera_get_integer_bounds(cam, "Width", &mn, &mx, &error);
    if (error) g_clear_error(&error);
    lim.sensorWidthPx = static_cast<int>(mx);
  }
  arv_camera_get_integer_bounds(cam, "Width", &mn, &mx, &error);
  if (error) g_clear_error(&error);
  lim.minWidthPx = static_cast<int>(std::max<gint64>(1, mn));
  gint64 inc = arv_camera_get_integer_increment(cam, "Width", &error);
  if (error) g_clear_error(&error);
  if (fm.hasOffsetX) {
    const gint64 incX = arv_camera_get_integer_increment(cam, "OffsetX", &error);
    if (error) g_clear_error(&error);
    inc = std::max(inc, incX);
  }
  lim.widthIncrementPx = static_cast<int>(std::max<gint64>(1, inc));
  arv_camera_get_integer_bounds(cam, "Height", &mn, &mx, &error);
  if (error) g_clear_error(&error);
  lim.maxLinesPerFrame = static_cast<int>(std::max<gint64>(1, mx));
  double fmin = 0, fmax = 0;
  if (!fm.lineRateFeature.empty()) {
    arv_camera_get_float_bounds(cam, fm.lineRateFeature.c_str(), &fmin, &fmax, &error);
    if (error) g_clear_error(&error);
    if (fmax > 0) lim.maxLineRateHz = fmax;
  }
  if (!fm.exposureFeature.empty()) {
    arv_camera_get_float_bounds(cam, fm.exposureFeature.c_str(), &fmin, &fmax, &error);
    if (error) g_clear_error(&error);
    if (fmax > 0) {
      lim.minExposureS = fmin * 1e-6;
      lim.maxExposureS = fmax * 1e-6;
    }
  }
  limits_ = lim;

  if (configured_) {
    if (auto ok = applyLocked(config_); !ok) {
      closeLocked();
      return fail(ErrorCode::kDeviceError, ok.error().message, "check devices.line_camera in the cell file");
    }
  } else {
    // Adopt what the camera is set to.
    config_.widthPx = static_cast<int>(arv_camera_get_integer(cam, "Width", &error));
    if (error) g_clear_error(&error);
    config_.offsetXPx = fm.hasOffsetX ? static_cast<int>(arv_camera_get_integer(cam, "OffsetX", &error)) : 0;
    if (error) g_clear_error(&error);
    config_.linesPerFrame = static_cast<int>(arv_camera_get_integer(cam, "Height", &error));
    if (error) g_clear_error(&error);
    impl_->pixelFormatName = str(arv_camera_get_string(cam, "PixelFormat", &error));
    if (error) g_clear_error(&error);
    config_.pixelFormat =
        impl_->pixelFormatName == "Mono8" ? LinePixelFormat::kMono8 : LinePixelFormat::kMono12;
    if (!fm.exposureFeature.empty()) {
      config_.exposureS = arv_camera_get_float(cam, fm.exposureFeature.c_str(), &error) * 1e-6;
      if (error) g_clear_error(&error);
    }
    if (!fm.lineRateFeature.empty()) {
      config_.lineRateHz = arv_camera_get_float(cam, fm.lineRateFeature.c_str(), &error);
      if (error) g_clear_error(&error);
    }
    impl_->effectiveLineRateHz = config_.lineRateHz;
  }
  std::lock_guard<std::mutex> slock(statusMutex_);
  status_ = {ConnectionState::kConnected, {}, {}};
  return {};
}

void AravisLineCamera::closeLocked() {
  stopRequested_ = true;
  if (thread_.joinable()) thread_.join();
  running_ = false;
  if (impl_->stream) {
    if (impl_->camera && !controlLost_) {
      GError* error = nullptr;
      arv_camera_stop_acquisition(impl_->camera, &error);
      if (error) g_clear_error(&error);
    }
    g_object_unref(impl_->stream);
    impl_->stream = nullptr;
  }
  if (impl_->camera) {
    if (impl_->controlLostHandler) {
      if (ArvDevice* device = arv_camera_get_device(impl_->camera))
        g_signal_handler_disconnect(device, impl_->controlLostHandler);
      impl_->controlLostHandler = 0;
    }
    g_object_unref(impl_->camera);
    impl_->camera = nullptr;
  }
}

void AravisLineCamera::disconnect() {
  std::lock_guard<std::mutex> lock(mutex_);
  closeLocked();
  std::lock_guard<std::mutex> slock(statusMutex_);
  status_ = {ConnectionState::kDisconnected, {}, {}};
}

core::Result<void> AravisLineCamera::applyLocked(const LineCameraConfig& c) {
  ArvCamera* cam = impl_->camera;
  const AravisFeatureMap& fm = features_;
  GError* error = nullptr;
  auto refused = [&](const std::string& feature, const std::string& value) {
    const std::string why = takeMessage(error);
    return Error(ErrorCode::kDeviceError, "camera refused " + feature + " = " + value + ": " + why);
  };
  auto setInt = [&](const char* f, gint64 v) -> core::Result<void> {
    arv_camera_set_integer(cam, f, v, &error);
    if (error) return refused(f, std::to_string(v));
    return {};
  };
  auto setStr = [&](const char* f, const std::string& v) -> core::Result<void> {
    arv_camera_set_string(cam, f, v.c_str(), &error);
    if (error) return refused(f, v);
    return {};
  };
  if (fm.hasOffsetX) {
    if (auto ok = setInt("OffsetX", 0); !ok) return ok;
  } else if (c.offsetXPx != 0) {
    return Error(ErrorCode::kInvalidArgument, "line camera: offsetX must be 0 (the camera has no OffsetX)");
  }
  if (auto ok = setInt("Width", c.widthPx); !ok) return ok;
  if (fm.hasOffsetX && c.offsetXPx != 0) {
    if (auto ok = setInt("OffsetX", c.offsetXPx); !ok) return ok;
  }
  if (auto ok = setInt("Height", c.linesPerFrame); !ok) return ok;

  std::string format;
  if (c.pixelFormat == LinePixelFormat::kMono8) {
    format = "Mono8";
  } else {
    for (const char* f : {"Mono12Packed", "Mono12", "Mono16"}) {
      if (contains(fm.pixelFormats, f)) {
        format = f;
        break;
      }
    }
  }
  if (format.empty() || !contains(fm.pixelFormats, format)) {
    std::string list;
    for (const std::string& f : fm.pixelFormats) list += (list.empty() ? "" : ", ") + f;
    return Error(ErrorCode::kInvalidArgument, std::string("line camera: pixel format ") +
                                                  linePixelFormatName(c.pixelFormat) +
                                                  " not offered by the camera (it has " + list + ")");
  }
  if (auto ok = setStr("PixelFormat", format); !ok) return ok;
  impl_->pixelFormatName = format;

  if (!fm.exposureFeature.empty()) {
    arv_camera_set_float(cam, fm.exposureFeature.c_str(), c.exposureS * 1e6, &error);
    if (error) return refused(fm.exposureFeature, std::to_string(c.exposureS * 1e6) + " us");
  }

  // Trigger: frames always free run; lines free run or LineStart.
  if (available(cam, "TriggerSelector")) {
    const std::vector<std::string> selectors = enumEntries(cam, "TriggerSelector");
    if (contains(selectors, "FrameStart")) {
      if (auto ok = setStr("TriggerSelector", "FrameStart"); !ok) return ok;
      if (auto ok = setStr("TriggerMode", "Off"); !ok) return ok;
    }
    if (fm.lineStartTrigger) {
      if (auto ok = setStr("TriggerSelector", "LineStart"); !ok) return ok;
      const bool on = c.triggerMode == LineTriggerMode::kLineStart;
      if (on) {
        if (!contains(fm.triggerSources, options_.lineTriggerSource)) {
          std::string list;
          for (const std::string& s : fm.triggerSources) list += (list.empty() ? "" : ", ") + s;
          return Error(ErrorCode::kDeviceError, "line camera: trigger source '" + options_.lineTriggerSource +
                                                    "' not offered by the camera (it has " + list + ")");
        }
        if (auto ok = setStr("TriggerSource", options_.lineTriggerSource); !ok) return ok;
      }
      if (auto ok = setStr("TriggerMode", on ? "On" : "Off"); !ok) return ok;
    }
  }
  if (c.triggerMode == LineTriggerMode::kLineStart && !fm.lineStartTrigger) {
    return Error(ErrorCode::kInvalidArgument,
                 "line camera: the camera has no LineStart trigger (TriggerSelector); use free run");
  }

  // Line rate last (it may depend on Height).
  if (!fm.lineRateFeature.empty()) {
    if (!fm.lineRateEnableFeature.empty()) {
      arv_camera_set_boolean(cam, fm.lineRateEnableFeature.c_str(), TRUE, &error);
      if (error) return refused(fm.lineRateEnableFeature, "true");
    }
    double mn = 0, mx = 0;
    arv_camera_get_float_bounds(cam, fm.lineRateFeature.c_str(), &mn, &mx, &error);
    if (error) g_clear_error(&error);
    if (mx > 0 && (c.lineRateHz < mn || c.lineRateHz > mx)) {
      return Error(ErrorCode::kInvalidArgument, "line camera: line rate " + std::to_string(c.lineRateHz) +
                                                    " Hz outside the camera's range " + std::to_string(mn) +
                                                    ".." + std::to_string(mx) + " Hz at " +
                                                    std::to_string(c.linesPerFrame) + " lines per frame");
    }
    arv_camera_set_float(cam, fm.lineRateFeature.c_str(), c.lineRateHz, &error);
    if (error) return refused(fm.lineRateFeature, std::to_string(c.lineRateHz) + " Hz");
    impl_->effectiveLineRateHz = arv_camera_get_float(cam, fm.lineRateFeature.c_str(), &error);
    if (error) g_clear_error(&error);
  } else if (available(cam, "AcquisitionFrameRate")) {
    // An area camera used as a line camera: frame rate = line rate / lines.
    arv_camera_set_frame_rate(cam, c.lineRateHz / c.linesPerFrame, &error);
    if (error) return refused("AcquisitionFrameRate", std::to_string(c.lineRateHz / c.linesPerFrame));
    impl_->effectiveLineRateHz = arv_camera_get_frame_rate(cam, &error) * c.linesPerFrame;
    if (error) g_clear_error(&error);
  } else {
    impl_->effectiveLineRateHz = c.lineRateHz;
  }
  arv_camera_set_acquisition_mode(cam, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
  if (error) return refused("AcquisitionMode", "Continuous");
  return {};
}

core::Result<void> AravisLineCamera::configure(const LineCameraConfig& config) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_) return Error(ErrorCode::kDeviceError, "line camera: cannot configure while acquiring");
  if (auto ok = validateLineCameraConfig(config, limits_); !ok) return ok;
  if (impl_->camera && !controlLost_) {
    if (auto ok = applyLocked(config); !ok) {
      return std::move(ok).withContext("configuring " + options_.name);
    }
  }
  config_ = config;
  configured_ = true;
  return {};
}

core::Result<void> AravisLineCamera::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_) return Error(ErrorCode::kDeviceError, options_.name + ": already acquiring");
  const DeviceStatus st = status();
  if (st.state == ConnectionState::kFault || controlLost_) {
    // Reconnect from scratch after a fault.
    if (auto ok = connectLocked(); !ok) return ok;
  } else if (!impl_->camera) {
    return Error(ErrorCode::kDeviceError, options_.name + ": not connected (connect first)");
  }
  closeLocked();  // never leaves the camera (only a previous stream)
  if (!impl_->camera) {
    if (auto ok = connectLocked(); !ok) return ok;
  }
  ArvCamera* cam = impl_->camera;
  GError* error = nullptr;
  if (arv_camera_is_gv_device(cam)) {
    if (options_.packetSizeBytes > 0) {
      arv_camera_gv_set_packet_size(cam, options_.packetSizeBytes, &error);
    } else {
      arv_camera_gv_auto_packet_size(cam, &error);
    }
    if (error) g_clear_error(&error);  // keep the camera's packet size
  }
  const guint payload = arv_camera_get_payload(cam, &error);
  if (error || payload == 0) {
    const std::string why = error ? takeMessage(error) : "payload size 0";
    setFault("cannot read the camera's payload size: " + why, "check the network link to the camera");
    return Error(ErrorCode::kDeviceError, options_.name + ": cannot read the payload size: " + why);
  }
  impl_->stream = arv_camera_create_stream(cam, nullptr, nullptr, &error);
  if (!impl_->stream) {
    const std::string why = takeMessage(error);
    return Error(ErrorCode::kDeviceError, options_.name + ": cannot open the image stream: " + why);
  }
  if (error) g_clear_error(&error);
  for (int i = 0; i < options_.bufferCount; ++i) {
    ArvBuffer* b = arv_buffer_new(payload, nullptr);
    size_t size = 0;
    std::memset(const_cast<void*>(arv_buffer_get_data(b, &size)), 0, size);
    arv_stream_push_buffer(impl_->stream, b);
  }
  {
    std::lock_guard<std::mutex> q(queueMutex_);
    queue_.clear();
    stats_ = {};
  }
  arv_camera_start_acquisition(cam, &error);
  if (error) {
    const std::string why = takeMessage(error);
    g_object_unref(impl_->stream);
    impl_->stream = nullptr;
    return Error(ErrorCode::kDeviceError, options_.name + ": camera refused AcquisitionStart: " + why);
  }
  stopRequested_ = false;
  running_ = true;
  thread_ =
      std::thread([this, cfg = config_, rate = impl_->effectiveLineRateHz] { acquisitionLoop(cfg, rate); });
  return {};
}

void AravisLineCamera::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stopRequested_ = true;
  if (thread_.joinable()) thread_.join();
  running_ = false;
  if (impl_->stream) {
    if (impl_->camera && !controlLost_) {
      GError* error = nullptr;
      arv_camera_stop_acquisition(impl_->camera, &error);
      if (error) g_clear_error(&error);
    }
    g_object_unref(impl_->stream);
    impl_->stream = nullptr;
  }
}

void AravisLineCamera::deliver(LineFrame&& frame) {
  std::lock_guard<std::mutex> lock(queueMutex_);
  if (queue_.size() >= options_.queueCapacity) {
    ++stats_.droppedFrames;
    return;
  }
  ++stats_.frames;
  stats_.lines += static_cast<uint64_t>(frame.lines);
  if (frame.incomplete) ++stats_.incompleteFrames;
  queue_.push_back(std::move(frame));
  queueCv_.notify_one();
}

void AravisLineCamera::acquisitionLoop(const LineCameraConfig& cfg, double lineRate) {
  // The stream and camera outlive this thread: stop(), start() and disconnect() join it before releasing
  // them.
  ArvStream* stream = impl_->stream;
  ArvCamera* cam = impl_->camera;
  uint64_t frameCounter = 0;
  auto lastBuffer = std::chrono::steady_clock::now();
  auto refreshPackets = [&] {
    if (ARV_IS_GV_STREAM(stream)) {
      guint64 resent = 0, missing = 0;
      arv_gv_stream_get_statistics(ARV_GV_STREAM(stream), &resent, &missing);
      std::lock_guard<std::mutex> q(queueMutex_);
      stats_.resentPackets = resent;
      stats_.missingPackets = missing;
    }
  };
  while (!stopRequested_) {
    ArvBuffer* b = arv_stream_timeout_pop_buffer(stream, 100000);
    if (!b) {
      if (controlLost_) break;
      const double silent =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - lastBuffer).count();
      if (silent > options_.frameTimeoutS) {
        GError* error = nullptr;
        (void)arv_camera_get_integer(cam, "Width", &error);
        if (error) {
          const std::string why = takeMessage(error);
          controlLost_ = true;
          setFault("the camera stopped answering while acquiring (" + why + ")",
                   "check the camera's power and network cable, then start again");
          break;
        }
        lastBuffer = std::chrono::steady_clock::now();  // alive, just no lines (triggered, slow)
      }
      continue;
    }
    lastBuffer = std::chrono::steady_clock::now();
    const ArvBufferStatus bs = arv_buffer_get_status(b);
    if (bs == ARV_BUFFER_STATUS_SUCCESS || bs == ARV_BUFFER_STATUS_MISSING_PACKETS ||
        bs == ARV_BUFFER_STATUS_TIMEOUT) {
      size_t size = 0;
      const auto* data = static_cast<const uint8_t*>(arv_buffer_get_data(b, &size));
      LineFrame f;
      f.id = frameCounter;
      const bool incomplete = bs != ARV_BUFFER_STATUS_SUCCESS;
      // Geometry from the image header of complete frames; an incomplete frame may lack its leader (and
      // Aravis' image getters then refuse it), so it takes the configured geometry.
      const bool haveLeader = !incomplete;
      int w = haveLeader ? arv_buffer_get_image_width(b) : 0;
      int h = haveLeader ? arv_buffer_get_image_height(b) : 0;
      ArvPixelFormat pf = haveLeader ? arv_buffer_get_image_pixel_format(b) : 0;
      if (w <= 0 || h <= 0 || pf == 0) {
        w = cfg.widthPx;
        h = cfg.linesPerFrame;
        pf = cfg.pixelFormat == LinePixelFormat::kMono8
                 ? ARV_PIXEL_FORMAT_MONO_8
                 : (impl_->pixelFormatName == "Mono12Packed"
                        ? ARV_PIXEL_FORMAT_MONO_12_PACKED
                        : (impl_->pixelFormatName == "Mono12" ? ARV_PIXEL_FORMAT_MONO_12
                                                              : ARV_PIXEL_FORMAT_MONO_16));
      }
      f.width = w;
      f.lines = h;
      f.offsetX = cfg.offsetXPx;
      f.lineRateHz = lineRate;
      const guint64 ts = arv_buffer_get_timestamp(b);
      f.startTime = static_cast<double>(ts ? ts : arv_buffer_get_system_timestamp(b)) * 1e-9;
      const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
      f.data.assign(pixels, 0);
      bool converted = false;
      if (pf == ARV_PIXEL_FORMAT_MONO_8) {
        f.pixelFormat = LinePixelFormat::kMono8;
        if (size >= pixels) {
          std::copy(data, data + pixels, f.data.begin());
          converted = true;
        }
      } else if (pf == ARV_PIXEL_FORMAT_MONO_12_PACKED) {
        f.pixelFormat = LinePixelFormat::kMono12;
        converted = unpackMono12Packed(data, size, f.data.data(), pixels);
      } else if (pf == ARV_PIXEL_FORMAT_MONO_12) {
        f.pixelFormat = LinePixelFormat::kMono12;
        converted = unpackMono16Le(data, size, f.data.data(), pixels, 12);
      } else if (pf == ARV_PIXEL_FORMAT_MONO_16) {
        f.pixelFormat = LinePixelFormat::kMono12;
        converted = unpackMono16Le(data, size, f.data.data(), pixels, 16);
        for (uint16_t& v : f.data) v = static_cast<uint16_t>(v >> 4);
      }
      if (!converted) {
        std::lock_guard<std::mutex> q(queueMutex_);
        ++stats_.droppedFrames;  // a format or size this driver cannot read
      } else {
        if (incomplete) {
          const size_t lineBytes = bytesForPixels(pf, static_cast<size_t>(w));
          int missing = 0;
          for (int y = 0; y < h; ++y) {
            const uint8_t* p = data + static_cast<size_t>(y) * lineBytes;
            if (static_cast<size_t>(y + 1) * lineBytes > size ||
                std::all_of(p, p + lineBytes, [](uint8_t v) { return v == 0; })) {
              ++missing;
            }
          }
          f.missingLines = missing;
          f.incomplete = true;
        }
        deliver(std::move(f));
      }
      ++frameCounter;
    }
    size_t size = 0;
    std::memset(const_cast<void*>(arv_buffer_get_data(b, &size)), 0, size);
    arv_stream_push_buffer(stream, b);
    refreshPackets();
  }
  refreshPackets();
  running_ = false;
  queueCv_.notify_all();
}

core::Result<LineFrame> AravisLineCamera::popFrame(double timeoutS) {
  std::unique_lock<std::mutex> lock(queueMutex_);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(0.0, timeoutS));
  queueCv_.wait_until(lock, deadline, [&] {
    return !queue_.empty() || (controlLost_ && !running_) || status().state == ConnectionState::kFault;
  });
  if (!queue_.empty()) {
    LineFrame f = std::move(queue_.front());
    queue_.pop_front();
    return f;
  }
  const DeviceStatus st = status();
  if (st.state == ConnectionState::kFault) {
    return Error(ErrorCode::kDeviceError, options_.name + ": " + st.reason + "; " + st.nextStep);
  }
  return Error(ErrorCode::kTimeout, options_.name + ": no frame within " + std::to_string(timeoutS) + " s" +
                                        (running_ ? "" : " (not acquiring)"));
}

LineCameraStats AravisLineCamera::stats() const {
  std::lock_guard<std::mutex> lock(queueMutex_);
  return stats_;
}

}  // namespace specscan::devices
