#include "tests/devices/fake_ur_controller.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>

#include "devices/ur/ur_control_script.h"

namespace specscan::tests {

namespace ur = devices::ur;
using ur::RtdePackageType;
using ur::RtdeType;
using ur::RtdeValue;

namespace {

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int listenOn(int& port, std::string& error) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = std::strerror(errno);
    return -1;
  }
  int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) < 0 || ::listen(fd, 4) < 0) {
    error = std::strerror(errno);
    ::close(fd);
    return -1;
  }
  socklen_t len = sizeof(addr);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  port = ntohs(addr.sin_port);
  return fd;
}

void closeFd(int& fd, bool reset) {
  if (fd < 0) return;
  if (reset) {
    linger l{1, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_LINGER, &l, sizeof(l));
  }
  ::close(fd);
  fd = -1;
}

bool sendAllFd(int fd, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd, POLLOUT, 0};
      ::poll(&p, 1, 100);
      continue;
    }
    return false;
  }
  return true;
}

int registerNumber(const std::string& name, const char* prefix) {
  if (name.rfind(prefix, 0) != 0) return -1;
  return std::atoi(name.c_str() + std::strlen(prefix));
}

RtdeValue zeroOf(RtdeType t) {
  switch (t) {
    case RtdeType::kBool:
      return false;
    case RtdeType::kUint8:
      return std::uint8_t{0};
    case RtdeType::kUint32:
      return std::uint32_t{0};
    case RtdeType::kUint64:
      return std::uint64_t{0};
    case RtdeType::kInt32:
      return std::int32_t{0};
    case RtdeType::kDouble:
      return 0.0;
    case RtdeType::kVector3d:
      return std::array<double, 3>{};
    case RtdeType::kVector6d:
      return std::array<double, 6>{};
    case RtdeType::kVector6Int32:
      return std::array<std::int32_t, 6>{};
    case RtdeType::kVector6Uint32:
      return std::array<std::uint32_t, 6>{};
  }
  return false;
}

std::array<double, 6> toArray(const core::JointVector& v) {
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

}  // namespace

FakeUrController::FakeUrController() {
  q_ << 1.94, -1.4, 1.6, -1.77, -1.57, 0;
}

FakeUrController::~FakeUrController() {
  stop();
}

bool FakeUrController::start() {
  std::string error;
  rtdeListen_ = listenOn(rtdePort_, error);
  if (rtdeListen_ >= 0) secondaryListen_ = listenOn(secondaryPort_, error);
  if (rtdeListen_ < 0 || secondaryListen_ < 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    lastError_ = error;
    closeFd(rtdeListen_, false);
    return false;
  }
  stopping_.store(false);
  thread_ = std::thread([this] { run(); });
  return true;
}

void FakeUrController::stop() {
  stopping_.store(true);
  if (thread_.joinable()) thread_.join();
  closeFd(rtdeClient_, false);
  closeFd(secondaryClient_, false);
  closeFd(rtdeListen_, false);
  closeFd(secondaryListen_, false);
}

std::string FakeUrController::lastError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lastError_;
}

void FakeUrController::setControllerVersion(std::uint32_t major, std::uint32_t minor, std::uint32_t bugfix,
                                            std::uint32_t build) {
  std::lock_guard<std::mutex> lock(mutex_);
  version_ = {major, minor, bugfix, build};
}
void FakeUrController::setV1Only(bool v1Only) {
  std::lock_guard<std::mutex> lock(mutex_);
  v1Only_ = v1Only;
}
void FakeUrController::setInUse(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  inUse_.insert(name);
}
void FakeUrController::setJoints(const core::JointVector& q) {
  std::lock_guard<std::mutex> lock(mutex_);
  q_ = q;
}
void FakeUrController::injectProtectiveStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  safety_ = 3;
  moving_ = false;
  qd_.setZero();
  program_ = false;
}
void FakeUrController::clearProtectiveStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  safety_ = 1;
}
void FakeUrController::setSilent(bool silent) {
  std::lock_guard<std::mutex> lock(mutex_);
  silent_ = silent;
}
void FakeUrController::resetConnection() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (streaming_) {
    const std::string package = dataPackage();
    outbox_ += package.substr(0, package.size() / 2);
  }
  resetPending_ = true;
}
void FakeUrController::sendRaw(const std::string& bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  outbox_ += bytes;
}
void FakeUrController::sendTextMessage(const std::string& message, ur::RtdeMessageLevel level) {
  std::lock_guard<std::mutex> lock(mutex_);
  ur::RtdeTextMessage m;
  m.message = message;
  m.source = "fake";
  m.level = level;
  outbox_ += ur::encodeTextMessage(protocol_ == 0 ? 2 : protocol_, m);
}
std::string FakeUrController::lastScript() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lastScript_;
}
int FakeUrController::negotiatedVersion() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return protocol_;
}
double FakeUrController::requestedFrequencyHz() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frequency_;
}
std::vector<std::string> FakeUrController::outputNames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outputs_.names;
}
core::JointVector FakeUrController::joints() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return q_;
}
bool FakeUrController::programRunning() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return program_;
}
double FakeUrController::speedSlider() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return slider_;
}

// ---- the thread
// ---------------------------------------------------------------------------------------------

void FakeUrController::run() {
  double nextTick = nowS();
  double lastTick = nextTick;
  while (!stopping_.load()) {
    pollfd fds[4];
    int n = 0;
    fds[n++] = {rtdeListen_, POLLIN, 0};
    fds[n++] = {secondaryListen_, POLLIN, 0};
    bool silent = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      silent = silent_;
    }
    const int rtdeIndex = rtdeClient_ >= 0 && !silent ? n : -1;
    if (rtdeIndex >= 0) fds[n++] = {rtdeClient_, POLLIN, 0};
    const int secIndex = secondaryClient_ >= 0 ? n : -1;
    if (secIndex >= 0) fds[n++] = {secondaryClient_, POLLIN, 0};
    const int waitMs = std::max(0, static_cast<int>((nextTick - nowS()) * 1000.0));
    ::poll(fds, static_cast<nfds_t>(n), std::min(waitMs, 20));
    if (fds[0].revents & POLLIN) acceptRtde();
    if (fds[1].revents & POLLIN) acceptSecondary();
    if (rtdeIndex >= 0 && (fds[rtdeIndex].revents & (POLLIN | POLLHUP | POLLERR))) readRtde();
    if (secIndex >= 0 && (fds[secIndex].revents & (POLLIN | POLLHUP | POLLERR))) readSecondary();

    const double now = nowS();
    if (now >= nextTick) {
      std::lock_guard<std::mutex> lock(mutex_);
      tick(now - lastTick);
      lastTick = now;
      nextTick += 1.0 / frequency_;
      if (nextTick < now) nextTick = now + 1.0 / frequency_;
      if (streaming_ && !silent_ && rtdeClient_ >= 0) outbox_ += dataPackage();
    }
    flush();
  }
}

void FakeUrController::acceptRtde() {
  const int fd = ::accept4(rtdeListen_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return;
  closeRtdeClient(false);
  int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  rtdeClient_ = fd;
  rtdeConnections_.fetch_add(1);
  std::lock_guard<std::mutex> lock(mutex_);
  parser_.reset();
  protocol_ = 0;
  streaming_ = false;
  outputs_ = {};
  inputs_.clear();
  outbox_.clear();
}

void FakeUrController::acceptSecondary() {
  const int fd = ::accept4(secondaryListen_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return;
  closeSecondaryClient(false);
  secondaryClient_ = fd;
  std::lock_guard<std::mutex> lock(mutex_);
  secondaryBuffer_.clear();
}

void FakeUrController::closeRtdeClient(bool reset) {
  closeFd(rtdeClient_, reset);
  std::lock_guard<std::mutex> lock(mutex_);
  streaming_ = false;
  outbox_.clear();
}

void FakeUrController::closeSecondaryClient(bool reset) {
  closeFd(secondaryClient_, reset);
}

void FakeUrController::readRtde() {
  char buf[4096];
  const ssize_t n = ::recv(rtdeClient_, buf, sizeof(buf), 0);
  if (n <= 0) {
    closeRtdeClient(false);
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  parser_.feed(buf, static_cast<std::size_t>(n));
  for (;;) {
    auto p = parser_.next();
    if (!p) {
      // The real controller drops a client that sends garbage.
      lastError_ = p.error().message;
      closeFd(rtdeClient_, true);
      streaming_ = false;
      return;
    }
    if (!p->has_value()) return;
    handlePackage(**p);
  }
}

void FakeUrController::readSecondary() {
  char buf[4096];
  const ssize_t n = ::recv(secondaryClient_, buf, sizeof(buf), 0);
  if (n <= 0) {
    closeSecondaryClient(false);
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  secondaryBuffer_.append(buf, static_cast<std::size_t>(n));
  // A program is complete at a top-level "end" line.
  const std::size_t endPos = secondaryBuffer_.find("\nend\n");
  if (endPos == std::string::npos) return;
  const std::string script = secondaryBuffer_.substr(0, endPos + 5);
  secondaryBuffer_.erase(0, endPos + 5);
  startProgram(script);
}

void FakeUrController::startProgram(const std::string& script) {
  lastScript_ = script;
  scripts_.fetch_add(1);
  if (script.rfind(std::string("def ") + ur::kControlScriptName + "():", 0) != 0) return;
  if (safety_ != 1) return;  // the controller does not start programs in a safety stop
  const std::string marker = "write_output_integer_register(" + std::to_string(ur::kRegSessionToken) + ", ";
  const std::size_t pos = script.find(marker);
  const std::int32_t token = pos == std::string::npos ? 0 : std::atoi(script.c_str() + pos + marker.size());
  program_ = true;
  moving_ = false;
  lastId_ = inInt_[ur::kRegCommandId];
  outInt_[ur::kRegAcceptedId] = lastId_;
  outInt_[ur::kRegState] = static_cast<std::int32_t>(ur::UrScriptState::kIdle);
  outInt_[ur::kRegSessionToken] = token;
}

void FakeUrController::reply(std::uint8_t type, const std::string& payload) {
  auto frame = ur::encodeRtdeFrame(type, payload);
  if (frame) outbox_ += *frame;
}

void FakeUrController::handlePackage(const ur::RtdePackage& p) {
  switch (static_cast<RtdePackageType>(p.type)) {
    case RtdePackageType::kRequestProtocolVersion: {
      auto v = ur::decodeProtocolVersionRequest(p.payload);
      const bool ok = v && (*v == 1 || (*v == 2 && !v1Only_));
      if (ok) protocol_ = *v;
      reply(p.type, std::string(1, ok ? '\1' : '\0'));
      break;
    }
    case RtdePackageType::kGetUrControlVersion: {
      std::string payload;
      for (std::uint32_t x : {version_.major, version_.minor, version_.bugfix, version_.build}) {
        for (int s = 24; s >= 0; s -= 8) payload.push_back(static_cast<char>((x >> s) & 0xff));
      }
      reply(p.type, payload);
      break;
    }
    case RtdePackageType::kControlPackageSetupOutputs: {
      setupOutputs_.fetch_add(1);
      auto req = ur::decodeSetupOutputsRequest(protocol_ == 0 ? 1 : protocol_, p.payload);
      if (!req) {
        reply(p.type, protocol_ == 2 ? std::string(1, '\0') : std::string());
        break;
      }
      std::string csv;
      ur::RtdeRecipe recipe;
      recipe.id = 1;
      bool ok = true;
      for (std::size_t i = 0; i < req->names.size(); ++i) {
        const auto t = ur::rtdeVariableType(req->names[i], false);
        std::string name;
        if (!t) {
          name = "NOT_FOUND";
          ok = false;
        } else if (inUse_.count(req->names[i])) {
          name = "IN_USE";
          ok = false;
        } else {
          name = ur::rtdeTypeName(*t);
          recipe.names.push_back(req->names[i]);
          recipe.types.push_back(*t);
        }
        csv += (i ? "," : "") + name;
      }
      if (ok) {
        outputs_ = recipe;
        if (protocol_ == 2) frequency_ = std::min(req->frequencyHz, version_.major >= 5 ? 500.0 : 125.0);
      }
      reply(p.type, (protocol_ == 2 ? std::string(1, ok ? '\1' : '\0') : std::string()) + csv);
      break;
    }
    case RtdePackageType::kControlPackageSetupInputs: {
      setupInputs_.fetch_add(1);
      auto names = ur::decodeSetupInputsRequest(p.payload);
      if (!names) {
        reply(p.type, std::string(1, '\0'));
        break;
      }
      std::string csv;
      ur::RtdeRecipe recipe;
      recipe.id = static_cast<std::uint8_t>(2 + inputs_.size());
      bool ok = true;
      for (std::size_t i = 0; i < names->size(); ++i) {
        const auto t = ur::rtdeVariableType((*names)[i], true);
        std::string name;
        if (!t) {
          name = "NOT_FOUND";
          ok = false;
        } else if (inUse_.count((*names)[i])) {
          name = "IN_USE";
          ok = false;
        } else {
          name = ur::rtdeTypeName(*t);
          recipe.names.push_back((*names)[i]);
          recipe.types.push_back(*t);
        }
        csv += (i ? "," : "") + name;
      }
      if (ok) inputs_.push_back(recipe);
      reply(p.type, std::string(1, ok ? static_cast<char>(recipe.id) : '\0') + csv);
      break;
    }
    case RtdePackageType::kControlPackageStart:
      streaming_ = !outputs_.names.empty();
      reply(p.type, std::string(1, streaming_ ? '\1' : '\0'));
      break;
    case RtdePackageType::kControlPackagePause:
      streaming_ = false;
      reply(p.type, std::string(1, '\1'));
      break;
    case RtdePackageType::kDataPackage: {
      for (const auto& recipe : inputs_) {
        const bool match = protocol_ == 2
                               ? !p.payload.empty() && static_cast<std::uint8_t>(p.payload[0]) == recipe.id
                               : p.payload.size() == recipe.dataSize();
        if (!match) continue;
        auto d = ur::decodeDataPackage(protocol_, p.payload, recipe);
        if (d) applyInputs(*d, recipe);
        break;
      }
      break;
    }
    case RtdePackageType::kTextMessage:
      break;
  }
}

void FakeUrController::applyInputs(const ur::RtdeDataPackage& d, const ur::RtdeRecipe& recipe) {
  bool sliderMask = false;
  double slider = slider_;
  for (std::size_t i = 0; i < recipe.names.size(); ++i) {
    const std::string& name = recipe.names[i];
    if (int r = registerNumber(name, "input_int_register_"); r >= 0) {
      inInt_[r] = std::get<std::int32_t>(d.values[i]);
    } else if (int rd = registerNumber(name, "input_double_register_"); rd >= 0) {
      inDouble_[rd] = std::get<double>(d.values[i]);
    } else if (name == "speed_slider_mask") {
      sliderMask = std::get<std::uint32_t>(d.values[i]) & 1u;
    } else if (name == "speed_slider_fraction") {
      slider = std::get<double>(d.values[i]);
    }
  }
  if (sliderMask) slider_ = std::clamp(slider, 0.0, 1.0);
}

void FakeUrController::tick(double dt) {
  time_ += dt;
  if (program_ && safety_ == 1) {
    const std::int32_t id = inInt_[ur::kRegCommandId];
    if (id != lastId_) {
      lastId_ = id;
      commands_.fetch_add(1);
      const auto type = static_cast<ur::UrCommandType>(inInt_[ur::kRegCommandType]);
      core::JointVector target;
      for (int i = 0; i < 6; ++i) target[i] = inDouble_[ur::kRegTargetFirst + i];
      const double v = inDouble_[ur::kRegSpeed];
      const double a = inDouble_[ur::kRegAcceleration];
      outInt_[ur::kRegAcceptedId] = id;
      bool start = false;
      if (type == ur::UrCommandType::kStop) {
        moving_ = false;
        qd_.setZero();
        outInt_[ur::kRegState] = static_cast<std::int32_t>(ur::UrScriptState::kIdle);
      } else if (type == ur::UrCommandType::kMoveJ) {
        to_ = target;
        moveDuration_ =
            (to_ - q_).cwiseAbs().maxCoeff() / std::max(v, 1e-6) + std::max(v, 1e-6) / std::max(a, 1e-6);
        start = true;
      } else if (type == ur::UrCommandType::kMoveL) {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation() = target.head<3>();
        const Eigen::Vector3d r = target.tail<3>();
        if (r.norm() > 1e-12) T.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
        auto ik = kinematics_.nearestInverseTool(T, q_);
        if (!ik) {
          outInt_[ur::kRegState] = static_cast<std::int32_t>(ur::UrScriptState::kError);
        } else {
          to_ = ik->q;
          const double dist = (T.translation() - kinematics_.forwardTool(q_).translation()).norm();
          moveDuration_ = dist / std::max(v, 1e-6) + std::max(v, 1e-6) / std::max(a, 1e-6);
          start = true;
        }
      } else if (type == ur::UrCommandType::kSetTcp) {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation() = target.head<3>();
        const Eigen::Vector3d r = target.tail<3>();
        if (r.norm() > 1e-12) T.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
        kinematics_.setToolTransform(T);
        outInt_[ur::kRegState] = static_cast<std::int32_t>(ur::UrScriptState::kDone);
      } else {
        outInt_[ur::kRegState] = static_cast<std::int32_t>(ur::UrScriptState::kError);
      }
      if (start) {
        from_ = q_;
        moveElapsed_ = 0;
        moving_ = true;
        outInt_[ur::kRegState] = static_cast<std::int32_t>(ur::UrScriptState::kMoving);
      }
    }
  }
  if (moving_) {
    moveElapsed_ += dt * slider_;
    const double s = moveDuration_ > 0 ? std::min(1.0, moveElapsed_ / moveDuration_) : 1.0;
    const double smooth = s * s * (3 - 2 * s);
    const core::JointVector previous = q_;
    q_ = from_ + smooth * (to_ - from_);
    qd_ = dt > 0 ? core::JointVector((q_ - previous) / dt) : core::JointVector::Zero();
    if (s >= 1) {
      moving_ = false;
      qd_.setZero();
      outInt_[ur::kRegState] = static_cast<std::int32_t>(ur::UrScriptState::kDone);
    }
  }
}

std::string FakeUrController::dataPackage() {
  std::vector<RtdeValue> values;
  const Eigen::Isometry3d T = kinematics_.forwardTool(q_);
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(T.linear()));
  const Eigen::Vector3d r = aa.axis() * aa.angle();
  const std::array<double, 6> pose = {
      T.translation().x(), T.translation().y(), T.translation().z(), r.x(), r.y(), r.z()};
  for (std::size_t i = 0; i < outputs_.names.size(); ++i) {
    const std::string& name = outputs_.names[i];
    const RtdeType t = outputs_.types[i];
    if (name == "timestamp") {
      values.emplace_back(time_);
    } else if (name == "actual_q" || name == "target_q") {
      values.emplace_back(toArray(q_));
    } else if (name == "actual_qd" || name == "target_qd") {
      values.emplace_back(toArray(qd_));
    } else if (name == "actual_TCP_pose" || name == "target_TCP_pose") {
      values.emplace_back(pose);
    } else if (name == "robot_mode") {
      values.emplace_back(std::int32_t{7});
    } else if (name == "safety_mode") {
      values.emplace_back(static_cast<std::int32_t>(safety_));
    } else if (name == "runtime_state") {
      values.emplace_back(std::uint32_t{program_ ? 2u : 1u});
    } else if (name == "speed_scaling" || name == "target_speed_fraction") {
      values.emplace_back(slider_);
    } else if (name == "robot_status_bits") {
      values.emplace_back(std::uint32_t{program_ ? 3u : 1u});
    } else if (name == "safety_status_bits") {
      values.emplace_back(std::uint32_t{safety_ == 3 ? 4u : 1u});
    } else if (int reg = registerNumber(name, "output_int_register_"); reg >= 0) {
      values.emplace_back(outInt_[reg]);
    } else {
      values.push_back(zeroOf(t));
    }
  }
  auto frame = ur::encodeDataPackage(protocol_, outputs_, values);
  if (frame) packages_.fetch_add(1);
  return frame ? *frame : std::string();
}

void FakeUrController::flush() {
  std::string out;
  bool reset = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (silent_) return;
    out.swap(outbox_);
    reset = resetPending_;
    resetPending_ = false;
  }
  if (rtdeClient_ >= 0 && !out.empty()) {
    if (!sendAllFd(rtdeClient_, out)) closeRtdeClient(false);
  }
  if (reset) {
    closeRtdeClient(true);
    closeSecondaryClient(true);
  }
}

}  // namespace specscan::tests
