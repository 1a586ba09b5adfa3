#include "tests/devices/fake_dashboard.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

namespace specscan::tests {

using devices::RobotMode;
using devices::SafetyMode;
namespace ur = devices::ur;

FakeDashboard::FakeDashboard() = default;

FakeDashboard::~FakeDashboard() {
  stop();
}

bool FakeDashboard::start() {
  listenFd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listenFd_ < 0) {
    lastError_ = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  int one = 1;
  ::setsockopt(listenFd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  if (::bind(listenFd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listenFd_, 4) != 0) {
    lastError_ = std::string("bind/listen: ") + std::strerror(errno);
    ::close(listenFd_);
    listenFd_ = -1;
    return false;
  }
  socklen_t len = sizeof addr;
  ::getsockname(listenFd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
  return true;
}

void FakeDashboard::stop() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
  if (listenFd_ >= 0) ::close(listenFd_);
  listenFd_ = -1;
}

std::string FakeDashboard::lastError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lastError_;
}

void FakeDashboard::setFault(Fault fault) {
  std::lock_guard<std::mutex> lock(mutex_);
  fault_ = fault;
}

void FakeDashboard::dropClient() {
  dropClient_ = true;
}

void FakeDashboard::setRobotMode(RobotMode mode) {
  std::lock_guard<std::mutex> lock(mutex_);
  mode_ = mode;
  brakesReleasing_ = false;
  pollsLeft_ = 0;
}

RobotMode FakeDashboard::robotMode() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return mode_;
}

void FakeDashboard::setSafetyMode(SafetyMode mode) {
  std::lock_guard<std::mutex> lock(mutex_);
  safety_ = mode;
}

SafetyMode FakeDashboard::safetyMode() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return safety_;
}

void FakeDashboard::setRemoteControl(bool on) {
  std::lock_guard<std::mutex> lock(mutex_);
  remote_ = on;
}

void FakeDashboard::setTransitionPolls(int powerOnPolls, int brakeReleasePolls) {
  std::lock_guard<std::mutex> lock(mutex_);
  powerOnPolls_ = powerOnPolls;
  brakePolls_ = brakeReleasePolls;
}

void FakeDashboard::setStuckInPowerOn(bool stuck) {
  std::lock_guard<std::mutex> lock(mutex_);
  stuck_ = stuck;
}

void FakeDashboard::addProgram(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  programs_.insert(name);
}

void FakeDashboard::setVersion(const std::string& versionReply, bool eSeries) {
  std::lock_guard<std::mutex> lock(mutex_);
  version_ = versionReply;
  eSeries_ = eSeries;
}

std::vector<std::string> FakeDashboard::requests() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return requests_;
}

void FakeDashboard::clearRequests() {
  std::lock_guard<std::mutex> lock(mutex_);
  requests_.clear();
}

bool FakeDashboard::sendRaw(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::send(fd, data.data() + done, data.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void FakeDashboard::run() {
  while (!stopping_) {
    pollfd p{listenFd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const int fd = ::accept(listenFd_, nullptr, nullptr);
    if (fd < 0) continue;
    ++connections_;
    dropClient_ = false;
    serveClient(fd);
    ::close(fd);
  }
}

void FakeDashboard::serveClient(int fd) {
  Fault fault;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    fault = fault_;
  }
  if (fault == Fault::kWrongBanner) {
    sendRaw(fd, "Welcome to the Gardasoft RT controller\n");
  } else if (fault != Fault::kSilence) {
    sendRaw(fd, std::string(ur::kDashboardBanner) + "\n");
  }
  std::string buffer;
  while (!stopping_ && !dropClient_) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    char chunk[4096];
    const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
    if (n == 0) return;  // client closed
    if (n < 0) {
      if (errno == EINTR) continue;
      return;
    }
    buffer.append(chunk, static_cast<std::size_t>(n));
    std::size_t nl;
    while ((nl = buffer.find('\n')) != std::string::npos) {
      const std::string line = buffer.substr(0, nl);
      buffer.erase(0, nl + 1);
      std::string reply;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        requests_.push_back(line);
        fault = fault_;
        if (fault == Fault::kNone || fault == Fault::kDisconnectMidReply || fault == Fault::kWrongBanner)
          reply = replyTo(line);
      }
      switch (fault) {
        case Fault::kSilence:
          continue;
        case Fault::kDisconnectMidReply:
          sendRaw(fd, reply.substr(0, reply.size() / 2));
          return;
        case Fault::kGarbage: {
          std::mt19937 rng(garbageSeed_++);
          std::string junk;
          for (int i = 0; i < 40; ++i) {
            char c = static_cast<char>(rng() & 0xff);
            if (c == '\n') c = '\x01';
            junk += c;
          }
          junk[0] = '\0';
          sendRaw(fd, junk + "\n");
          continue;
        }
        case Fault::kOverlongReply:
          sendRaw(fd, std::string(64 * 1024, 'A'));
          continue;
        case Fault::kNone:
        case Fault::kWrongBanner:
          break;
      }
      if (!sendRaw(fd, reply + "\n")) return;
      if (line == "quit") return;
    }
  }
}

// The robot's reaction to one request (mutex_ held). Replies are the documented ones of devices.md 1.4;
// the remote-control refusal text is invented (the real one is undocumented).
std::string FakeDashboard::replyTo(const std::string& request) {
  static const char* kControl[] = {"power on", "power off", "brake release",         "play",
                                   "stop",     "pause",     "unlock protective stop"};
  bool control = request.rfind("load ", 0) == 0;
  for (const char* c : kControl) control = control || request == c;
  if (control && eSeries_ && !remote_) return "Command is not allowed when not in remote control mode";

  if (request == "power on") {
    if (mode_ == RobotMode::kPowerOff) {
      mode_ = RobotMode::kPowerOn;
      pollsLeft_ = powerOnPolls_;
    }
    return "Powering on";
  }
  if (request == "power off") {
    mode_ = RobotMode::kPowerOff;
    brakesReleasing_ = false;
    playing_ = paused_ = false;
    return "Powering off";
  }
  if (request == "brake release") {
    if (safety_ != SafetyMode::kNormal && safety_ != SafetyMode::kReduced)
      return "Failed to execute: brake release";
    if (mode_ == RobotMode::kIdle) {
      brakesReleasing_ = true;
      pollsLeft_ = brakePolls_;
    }
    return "Brake releasing";
  }
  if (request == "robotmode") {
    if (mode_ == RobotMode::kPowerOn && !stuck_) {
      if (pollsLeft_ > 0)
        --pollsLeft_;
      else
        mode_ = RobotMode::kIdle;
    } else if (mode_ == RobotMode::kIdle && brakesReleasing_) {
      if (pollsLeft_ > 0) {
        --pollsLeft_;
      } else {
        mode_ = RobotMode::kRunning;
        brakesReleasing_ = false;
      }
    }
    return std::string("Robotmode: ") + ur::dashboardRobotModeName(mode_);
  }
  if (request == "safetymode") return std::string("Safetymode: ") + ur::dashboardSafetyModeName(safety_);
  if (request == "safetystatus" && eSeries_)
    return std::string("Safetystatus: ") + ur::dashboardSafetyModeName(safety_);
  if (request == "is in remote control" && eSeries_) return remote_ ? "true" : "false";
  if (request == "play") {
    if (loaded_.empty() || mode_ != RobotMode::kRunning || safety_ != SafetyMode::kNormal)
      return "Failed to execute: play";
    playing_ = true;
    paused_ = false;
    return "Starting program";
  }
  if (request == "stop") {
    if (!playing_ && !paused_) return "Failed to execute: stop";
    playing_ = paused_ = false;
    return "Stopped";
  }
  if (request == "pause") {
    if (playing_) {
      playing_ = false;
      paused_ = true;
    }
    return "Pausing program";
  }
  if (request.rfind("load ", 0) == 0) {
    const std::string name = request.substr(5);
    if (!programs_.count(name)) return "File not found: " + name;
    loaded_ = name;
    playing_ = paused_ = false;
    return "Loading program: " + name;
  }
  if (request == "programState") {
    const char* state = playing_ ? "PLAYING" : paused_ ? "PAUSED" : "STOPPED";
    return loaded_.empty() ? std::string(state) : std::string(state) + " " + loaded_;
  }
  if (request == "running") return std::string("Program running: ") + (playing_ ? "true" : "false");
  if (request == "unlock protective stop") {
    if (safety_ == SafetyMode::kProtectiveStop) safety_ = SafetyMode::kNormal;
    return "Protective stop releasing";
  }
  if (request == "PolyscopeVersion") return version_;
  if (request == "quit") return "Disconnected";
  return "could not understand: '" + request + "'";
}

}  // namespace specscan::tests
