#include "tests/devices/fake_gardasoft.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <optional>

namespace specscan::tests {

namespace {

bool sendStr(int fd, const std::string& s) {
  return ::send(fd, s.data(), s.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(s.size());
}

std::vector<std::string> splitParams(const std::string& s) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t c = s.find(',', pos);
    out.push_back(s.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  return out;
}

bool toNum(const std::string& s, double& v) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

}  // namespace

FakeGardasoft::FakeGardasoft() {
  listenFd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  int one = 1;
  ::setsockopt(listenFd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  ::bind(listenFd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
  ::listen(listenFd_, 4);
  socklen_t len = sizeof(addr);
  ::getsockname(listenFd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { run(); });
}

FakeGardasoft::~FakeGardasoft() {
  stop_ = true;
  thread_.join();
  ::close(listenFd_);
}

void FakeGardasoft::script(const std::string& prefix, Action action, int err, const std::string& raw) {
  std::lock_guard<std::mutex> lock(mutex_);
  scripts_.push_back({prefix, action, err, raw});
}

void FakeGardasoft::setVersion(const std::string& version) {
  std::lock_guard<std::mutex> lock(mutex_);
  version_ = version;
}

void FakeGardasoft::latchError(int code) {
  std::lock_guard<std::mutex> lock(mutex_);
  latched_ = code;
}

void FakeGardasoft::sendEvent(int channel, int code) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (events_) outbound_.push_back("Evt" + std::to_string(channel) + "," + std::to_string(code) + "\n\r");
}

std::vector<std::string> FakeGardasoft::received() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return received_;
}

void FakeGardasoft::clearReceived() {
  std::lock_guard<std::mutex> lock(mutex_);
  received_.clear();
}

void FakeGardasoft::run() {
  while (!stop_) {
    pollfd p{listenFd_, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    const int fd = ::accept4(listenFd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    ++connections_;
    serve(fd);
    ::close(fd);
  }
}

void FakeGardasoft::serve(int fd) {
  std::string buf;
  while (!stop_) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      while (!outbound_.empty()) {
        sendStr(fd, outbound_.front());
        outbound_.pop_front();
      }
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 10) <= 0) continue;
    char chunk[512];
    const ssize_t n = ::recv(fd, chunk, sizeof(chunk), 0);
    if (n <= 0) return;  // client closed
    buf.append(chunk, static_cast<std::size_t>(n));
    std::size_t cr;
    while ((cr = buf.find('\r')) != std::string::npos) {
      std::string cmd = buf.substr(0, cr);
      buf.erase(0, cr + 1);
      std::optional<Scripted> act;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        received_.push_back(cmd);
        for (auto it = scripts_.begin(); it != scripts_.end(); ++it) {
          if (cmd.compare(0, it->prefix.size(), it->prefix) == 0) {
            act = *it;
            scripts_.erase(it);
            break;
          }
        }
      }
      if (!act) {
        sendStr(fd, cmd + "\n\r" + handle(cmd) + ">");
        continue;
      }
      switch (act->action) {
        case Action::kErr:
          sendStr(fd, cmd + "\n\rErr " + std::to_string(act->err) + "\n\r>");
          break;
        case Action::kSilent:
          break;
        case Action::kDisconnectMidReply:
          sendStr(fd, cmd.substr(0, cmd.size() / 2));
          return;
        case Action::kRaw:
          sendStr(fd, act->raw);
          break;
      }
    }
  }
}

std::string FakeGardasoft::handle(const std::string& cmd) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (cmd.size() < 2) return "Err 2\n\r";
  const std::string op = cmd.substr(0, 2);
  const std::vector<std::string> args =
      cmd.size() > 2 ? splitParams(cmd.substr(2)) : std::vector<std::string>{};
  std::vector<double> v;
  for (const std::string& a : args) {
    double d = 0.0;
    if (!toNum(a, d)) return "Err 3\n\r";
    v.push_back(d);
  }
  if (op == "VR") return version_ + "\n\r";
  if (op == "GT") {
    if (v.size() != 1) return "Err 4\n\r";
    events_ = v[0] != 0.0;
    return "";
  }
  if (op == "GR") {
    const int code = latched_;
    latched_ = 0;
    return code ? "Err " + std::to_string(code) + "\n\r" : "";
  }
  if (op == "RS") {
    if (v.size() != 2) return "Err 4\n\r";
    if (v[1] < 0 || v[1] > 100) return "Err 1\n\r";
    mode_ = 0;
    brightness_ = v[1];
    return "";
  }
  if (op == "RP") {
    if (v.size() != 2) return "Err 4\n\r";
    input_ = static_cast<int>(v[1]);
    return "";
  }
  if (op == "RT") {
    if (v.size() < 4 || v.size() > 5) return "Err 4\n\r";
    if (v[1] < 0.02 || v[1] > 999 || v[3] < 0 || v[3] > 999) return "Err 1\n\r";
    mode_ = 1;
    pulseMs_ = v[1];
    brightness_ = v[3];
    if (v[2] < 0.02) {
      delayMs_ = 0.02;
      return "Err 5\n\r";
    }
    delayMs_ = v[2];
    return "";
  }
  if (op == "TR") {
    if (v.size() != 1) return "Err 4\n\r";
    if (mode_ == 1) ++triggers_;
    return "";
  }
  if (op == "ST") {
    return "CH1,MD" + std::to_string(mode_) + ",S" + fmt("%5.1f", brightness_) + ", 0.0,DL" +
           fmt("%.3f", delayMs_) + "ms,PU" + fmt("%.3f", pulseMs_) + "ms,RT 0.0us,IP" +
           std::to_string(input_) + ",FL0,CS0.000A,RA1.000A\n\r";
  }
  return "Err 2\n\r";
}

}  // namespace specscan::tests
