#include "devices/ur/rtde_client.h"

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "core/common/log.h"

namespace specscan::devices::ur {

namespace {

using core::Error;
using core::ErrorCode;

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int remainingMs(double deadline) {
  const double left = deadline - nowS();
  if (left <= 0.0) return 0;
  return static_cast<int>(std::ceil(left * 1000.0));
}

int pollFd(int fd, short events, int timeoutMs) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int rc = ::poll(&p, 1, timeoutMs);
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) return rc;
    return p.revents;
  }
}

std::string fmtHz(double hz) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g Hz", hz);
  return buf;
}

/// Opens a non-blocking TCP connection within the deadline; the fd or an error.
core::Result<int> openSocket(const std::string& host, int port, double timeoutS) {
  const std::string peer = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* list = nullptr;
  const int gai = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &list);
  if (gai != 0) return Error(ErrorCode::kDeviceError, "cannot resolve " + host + ": " + ::gai_strerror(gai));
  const double deadline = nowS() + timeoutS;
  Error last(ErrorCode::kDeviceError, "no address for " + host);
  int result = -1;
  for (addrinfo* ai = list; ai != nullptr && result < 0; ai = ai->ai_next) {
    const int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, ai->ai_protocol);
    if (fd < 0) {
      last = Error(ErrorCode::kDeviceError, std::string("socket(): ") + std::strerror(errno));
      continue;
    }
    int rc = ::connect(fd, ai->ai_addr, ai->ai_addrlen);
    int err = rc < 0 ? errno : 0;
    if (rc < 0 && err == EINPROGRESS) {
      const int ev = pollFd(fd, POLLOUT, remainingMs(deadline));
      if (ev == 0) {
        ::close(fd);
        last = Error(ErrorCode::kTimeout, "RTDE connect to " + peer + " timed out");
        break;
      }
      socklen_t len = sizeof(err);
      if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) < 0) err = errno;
    }
    if (err != 0) {
      last = Error(ErrorCode::kDeviceError, "RTDE connect to " + peer + " failed: " + std::strerror(err));
      ::close(fd);
      continue;
    }
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    result = fd;
  }
  ::freeaddrinfo(list);
  if (result < 0) return last;
  return result;
}

}  // namespace

RtdeClient::RtdeClient(RtdeClientOptions options) : options_(std::move(options)) {}

RtdeClient::~RtdeClient() {
  disconnect();
}

void RtdeClient::setCallbacks(DataCallback onData, MessageCallback onMessage, FailureCallback onFailure) {
  onData_ = std::move(onData);
  onMessage_ = std::move(onMessage);
  onFailure_ = std::move(onFailure);
}

std::string RtdeClient::peer() const {
  return options_.host + ":" + std::to_string(options_.port);
}

int RtdeClient::protocolVersion() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return version_;
}
UrControlVersion RtdeClient::controllerVersion() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return controllerVersion_;
}
double RtdeClient::frequencyHz() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frequency_;
}
RtdeRecipe RtdeClient::outputRecipe() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outputs_;
}
RtdeRecipe RtdeClient::inputRecipe(std::size_t index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return index < inputs_.size() ? inputs_[index] : RtdeRecipe();
}

void RtdeClient::closeSocket() {
  const int fd = fd_.exchange(-1);
  if (fd >= 0) ::close(fd);
}

core::Result<void> RtdeClient::connect() {
  disconnect();
  if (options_.host.empty() || options_.port < 1 || options_.port > 65535) {
    return Error(ErrorCode::kInvalidArgument, "invalid RTDE address " + peer());
  }
  if (!(options_.connectTimeoutS > 0) || !(options_.replyTimeoutS > 0) || !(options_.dataTimeoutS > 0)) {
    return Error(ErrorCode::kInvalidArgument, "RTDE timeouts must be > 0 s");
  }
  if (options_.outputs.empty()) return Error(ErrorCode::kInvalidArgument, "RTDE output recipe is empty");
  auto fd = openSocket(options_.host, options_.port, options_.connectTimeoutS);
  if (!fd) return std::move(fd.error()).withContext("connecting to RTDE at " + peer());
  fd_.store(*fd);
  parser_.reset();
  quit_.store(false);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = false;
    awaitedReply_ = 0;
  }
  if (auto ok = handshake(); !ok) {
    closeSocket();
    return std::move(ok.error()).withContext("RTDE handshake with " + peer());
  }
  streaming_.store(true);
  reader_ = std::thread([this] { readerLoop(); });
  return {};
}

core::Result<void> RtdeClient::handshake() {
  const double t = options_.replyTimeoutS;
  // 1. protocol version: 2, else 1.
  int version = 0;
  for (int v = kRtdeMaxProtocolVersion; v >= 1 && version == 0; --v) {
    auto reply = request(encodeRequestProtocolVersion(static_cast<std::uint16_t>(v)),
                         static_cast<std::uint8_t>(RtdePackageType::kRequestProtocolVersion), t);
    if (!reply)
      return std::move(reply.error()).withContext("requesting protocol version " + std::to_string(v));
    auto accepted = decodeProtocolVersionReply(reply->payload);
    if (!accepted) return accepted.error();
    if (*accepted) version = v;
  }
  if (version == 0) {
    return Error(ErrorCode::kDeviceError, "the controller accepts neither RTDE protocol version 2 nor 1");
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    version_ = version;
  }
  // 2. controller version.
  auto vreply = request(encodeGetUrControlVersion(),
                        static_cast<std::uint8_t>(RtdePackageType::kGetUrControlVersion), t);
  if (!vreply) return std::move(vreply.error()).withContext("reading the controller version");
  auto cv = decodeUrControlVersionReply(vreply->payload);
  if (!cv) return cv.error();
  // 3. output recipe at the controller's rate.
  const double maxHz = cv->isESeries() ? kRtdeESeriesMaxFrequency : kRtdeCb3MaxFrequency;
  double hz = options_.frequencyHz > 0 ? options_.frequencyHz : maxHz;
  if (hz > maxHz) {
    return Error(ErrorCode::kInvalidArgument, "RTDE output frequency " + fmtHz(hz) + " exceeds the " +
                                                  fmtHz(maxHz) + " of controller " + cv->toString());
  }
  if (version == 1) hz = kRtdeCb3MaxFrequency;  // v1 has no frequency field: the controller's fixed rate
  auto setup = encodeSetupOutputs(version, hz, options_.outputs);
  if (!setup) return setup.error();
  auto oreply = request(*setup, static_cast<std::uint8_t>(RtdePackageType::kControlPackageSetupOutputs), t);
  if (!oreply) return std::move(oreply.error()).withContext("setting up the output recipe");
  auto outputs = decodeSetupOutputsReply(version, oreply->payload, options_.outputs);
  if (!outputs) return outputs.error();
  // 4. input recipes.
  std::vector<RtdeRecipe> inputs;
  for (const auto& names : options_.inputs) {
    auto isetup = encodeSetupInputs(names);
    if (!isetup) return isetup.error();
    auto ireply = request(*isetup, static_cast<std::uint8_t>(RtdePackageType::kControlPackageSetupInputs), t);
    if (!ireply) return std::move(ireply.error()).withContext("setting up an input recipe");
    auto recipe = decodeSetupInputsReply(ireply->payload, names);
    if (!recipe) return recipe.error();
    inputs.push_back(std::move(*recipe));
  }
  // 5. start.
  auto sreply = request(encodeControlPackageStart(),
                        static_cast<std::uint8_t>(RtdePackageType::kControlPackageStart), t);
  if (!sreply) return std::move(sreply.error()).withContext("starting the data stream");
  auto started = decodeAcceptedReply(sreply->payload);
  if (!started) return started.error();
  if (!*started) return Error(ErrorCode::kDeviceError, "the controller refused CONTROL_PACKAGE_START");

  std::lock_guard<std::mutex> lock(mutex_);
  controllerVersion_ = *cv;
  frequency_ = hz;
  outputs_ = std::move(*outputs);
  inputs_ = std::move(inputs);
  core::logInfo("RTDE " + peer() + ": protocol v" + std::to_string(version) + ", controller " +
                cv->toString() + ", " + std::to_string(outputs_.names.size()) + " outputs at " + fmtHz(hz));
  return {};
}

core::Result<RtdePackage> RtdeClient::request(const std::string& frame, std::uint8_t replyType,
                                              double timeoutS) {
  if (auto ok = sendRaw(frame, timeoutS); !ok) return ok.error();
  const double deadline = nowS() + timeoutS;
  for (;;) {
    auto p = readPackage(deadline);
    if (!p) return p.error();
    if (p->type == replyType) return p;
    if (p->type == static_cast<std::uint8_t>(RtdePackageType::kTextMessage)) {
      auto m = decodeTextMessage(version_ == 0 ? 1 : version_, p->payload);
      if (m) {
        core::logInfo("RTDE " + peer() + " message (" + rtdeMessageLevelName(m->level) + "): " + m->message);
        if (onMessage_) onMessage_(*m);
      }
      continue;
    }
    return Error(ErrorCode::kCorruptData, std::string("expected a ") + rtdePackageTypeName(replyType) +
                                              " reply, got " + rtdePackageTypeName(p->type));
  }
}

core::Result<RtdePackage> RtdeClient::readPackage(double deadline) {
  for (;;) {
    auto next = parser_.next();
    if (!next) return next.error();
    if (next->has_value()) return std::move(**next);
    const int fd = fd_.load();
    if (fd < 0) return Error(ErrorCode::kDeviceError, "RTDE connection to " + peer() + " is closed");
    const int ms = remainingMs(deadline);
    if (ms <= 0) return Error(ErrorCode::kTimeout, "no reply from the RTDE server " + peer() + " in time");
    const int ev = pollFd(fd, POLLIN, ms);
    if (ev == 0) continue;
    if (ev < 0) return Error(ErrorCode::kDeviceError, std::string("poll: ") + std::strerror(errno));
    char buf[8192];
    const ssize_t n = ::recv(fd, buf, sizeof(buf), 0);
    if (n > 0) {
      parser_.feed(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
    if (n == 0) {
      auto end = parser_.finish();
      std::string what = "RTDE connection closed by the controller " + peer();
      if (!end) what += " (" + end.error().message + ")";
      return Error(ErrorCode::kDeviceError, what);
    }
    return Error(ErrorCode::kDeviceError,
                 "RTDE connection to " + peer() + " failed: " + std::strerror(errno));
  }
}

core::Result<void> RtdeClient::sendRaw(const std::string& bytes, double timeoutS) {
  std::lock_guard<std::mutex> lock(sendMutex_);
  const int fd = fd_.load();
  if (fd < 0) return Error(ErrorCode::kDeviceError, "RTDE connection to " + peer() + " is not open");
  const double deadline = nowS() + timeoutS;
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const int ms = remainingMs(deadline);
      if (ms <= 0 || pollFd(fd, POLLOUT, ms) == 0)
        return Error(ErrorCode::kTimeout, "RTDE send to " + peer() + " timed out");
      continue;
    }
    return Error(ErrorCode::kDeviceError, "RTDE send to " + peer() + " failed: " + std::strerror(errno));
  }
  return {};
}

core::Result<void> RtdeClient::send(std::size_t index, const std::vector<RtdeValue>& values) {
  RtdeRecipe recipe;
  int version = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (index >= inputs_.size()) {
      return Error(ErrorCode::kInvalidArgument, "no RTDE input recipe #" + std::to_string(index));
    }
    recipe = inputs_[index];
    version = version_;
  }
  if (!streaming_.load()) return Error(ErrorCode::kDeviceError, "RTDE connection to " + peer() + " is down");
  auto frame = encodeDataPackage(version, recipe, values);
  if (!frame) return frame.error();
  return sendRaw(*frame, options_.replyTimeoutS);
}

core::Result<void> RtdeClient::pause() {
  return startOrPause(false);
}
core::Result<void> RtdeClient::start() {
  return startOrPause(true);
}

core::Result<void> RtdeClient::startOrPause(bool start) {
  if (!streaming_.load()) return Error(ErrorCode::kDeviceError, "RTDE connection to " + peer() + " is down");
  const auto type = static_cast<std::uint8_t>(start ? RtdePackageType::kControlPackageStart
                                                    : RtdePackageType::kControlPackagePause);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    awaitedReply_ = type;
    replyValue_ = -1;
  }
  if (auto ok =
          sendRaw(start ? encodeControlPackageStart() : encodeControlPackagePause(), options_.replyTimeoutS);
      !ok)
    return ok;
  std::unique_lock<std::mutex> lock(mutex_);
  const bool got = replyArrived_.wait_for(lock, std::chrono::duration<double>(options_.replyTimeoutS),
                                          [&] { return replyValue_ >= 0 || !streaming_.load(); });
  awaitedReply_ = 0;
  if (!got || replyValue_ < 0) {
    return Error(ErrorCode::kTimeout,
                 std::string("no reply to ") + rtdePackageTypeName(type) + " from " + peer() + " in time");
  }
  if (replyValue_ == 0)
    return Error(ErrorCode::kDeviceError, std::string("the controller refused ") + rtdePackageTypeName(type));
  return {};
}

void RtdeClient::readerLoop() {
  double lastData = nowS();
  const int version = protocolVersion();
  const RtdeRecipe recipe = outputRecipe();
  while (!quit_.load()) {
    auto p = readPackage(nowS() + 0.05);
    if (quit_.load()) break;
    if (!p) {
      if (p.error().code == ErrorCode::kTimeout) {
        bool paused = false;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          paused =
              paused_ || awaitedReply_ == static_cast<std::uint8_t>(RtdePackageType::kControlPackagePause);
        }
        if (!paused && nowS() - lastData > options_.dataTimeoutS) {
          char buf[64];
          std::snprintf(buf, sizeof(buf), "%.3f s", options_.dataTimeoutS);
          fail(Error(ErrorCode::kTimeout,
                     "no RTDE data from " + peer() + " for " + buf + "; the controller stopped answering"));
          return;
        }
        continue;
      }
      fail(p.error());
      return;
    }
    switch (static_cast<RtdePackageType>(p->type)) {
      case RtdePackageType::kDataPackage: {
        auto d = decodeDataPackage(version, p->payload, recipe);
        if (!d) {
          fail(std::move(d.error()).withContext("reading the RTDE stream from " + peer()));
          return;
        }
        lastData = nowS();
        if (onData_) onData_(*d);
        break;
      }
      case RtdePackageType::kTextMessage: {
        auto m = decodeTextMessage(version, p->payload);
        if (!m) {
          core::logWarning("RTDE " + peer() + ": " + m.error().message);
          break;
        }
        core::logInfo("RTDE " + peer() + " message (" + rtdeMessageLevelName(m->level) + "): " + m->message);
        if (onMessage_) onMessage_(*m);
        break;
      }
      case RtdePackageType::kControlPackageStart:
      case RtdePackageType::kControlPackagePause: {
        auto a = decodeAcceptedReply(p->payload);
        std::lock_guard<std::mutex> lock(mutex_);
        if (awaitedReply_ == p->type) replyValue_ = a && *a ? 1 : 0;
        if (a && *a) paused_ = p->type == static_cast<std::uint8_t>(RtdePackageType::kControlPackagePause);
        replyArrived_.notify_all();
        lastData = nowS();
        break;
      }
      default:
        fail(Error(ErrorCode::kCorruptData, std::string("unexpected ") + rtdePackageTypeName(p->type) +
                                                " package while streaming from " + peer()));
        return;
    }
  }
}

void RtdeClient::fail(const core::Error& error) {
  streaming_.store(false);
  closeSocket();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    replyArrived_.notify_all();
  }
  core::logWarning("RTDE " + peer() + ": " + error.toString());
  if (onFailure_) onFailure_(error);
}

void RtdeClient::disconnect() {
  if (reader_.joinable()) {
    if (streaming_.load()) {
      // Best effort: tell the controller to stop streaming before closing.
      (void)sendRaw(encodeControlPackagePause(), 0.1);
    }
    quit_.store(true);
    reader_.join();
  }
  streaming_.store(false);
  closeSocket();
}

}  // namespace specscan::devices::ur
