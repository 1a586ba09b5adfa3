#include "devices/net/tcp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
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

namespace specscan::devices::net {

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

std::string errnoText(int err) {
  return std::strerror(err);
}

// Waits for `events` on fd until the deadline; retries on EINTR. Returns revents, 0 on timeout, -1 on error.
int pollUntil(int fd, short events, double deadline) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int rc = ::poll(&p, 1, remainingMs(deadline));
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) return rc;
    return p.revents;
  }
}

}  // namespace

TcpSocket::~TcpSocket() {
  close();
}

TcpSocket::TcpSocket(TcpSocket&& other) noexcept
    : fd_(other.fd_), rxBuffer_(std::move(other.rxBuffer_)), peer_(std::move(other.peer_)) {
  other.fd_ = -1;
}

TcpSocket& TcpSocket::operator=(TcpSocket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    rxBuffer_ = std::move(other.rxBuffer_);
    peer_ = std::move(other.peer_);
    other.fd_ = -1;
  }
  return *this;
}

void TcpSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  rxBuffer_.clear();
}

core::Result<void> TcpSocket::connect(const std::string& host, int port, double timeoutS) {
  close();
  peer_ = host + ":" + std::to_string(port);
  if (host.empty() || port < 1 || port > 65535)
    return Error(ErrorCode::kInvalidArgument, "invalid TCP address " + peer_);
  if (!(timeoutS > 0.0)) return Error(ErrorCode::kInvalidArgument, "connect timeout must be > 0 s");
  const double deadline = nowS() + timeoutS;

  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* list = nullptr;
  // getaddrinfo has no timeout; literals resolve at once, names depend on the resolver (documented caveat).
  const int gai = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &list);
  if (gai != 0)
    return Error(ErrorCode::kDeviceError, "cannot resolve " + host + ": " + ::gai_strerror(gai))
        .withContext("connecting to " + peer_);

  Error last(ErrorCode::kDeviceError, "no address for " + host);
  for (addrinfo* ai = list; ai != nullptr; ai = ai->ai_next) {
    const int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, ai->ai_protocol);
    if (fd < 0) {
      last = Error(ErrorCode::kDeviceError, "socket(): " + errnoText(errno));
      continue;
    }
    int rc = ::connect(fd, ai->ai_addr, ai->ai_addrlen);
    if (rc < 0 && errno == EINPROGRESS) {
      const int ev = pollUntil(fd, POLLOUT, deadline);
      if (ev == 0) {
        ::close(fd);
        last = Error(ErrorCode::kTimeout, "connect timed out after " + std::to_string(timeoutS) + " s");
        break;  // the budget is spent; do not try further addresses
      }
      int soErr = 0;
      socklen_t len = sizeof(soErr);
      if (ev < 0)
        soErr = errno;
      else if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &soErr, &len) < 0)
        soErr = errno;
      rc = soErr == 0 ? 0 : -1;
      errno = soErr;
    }
    if (rc < 0) {
      last = Error(ErrorCode::kDeviceError, "connect failed: " + errnoText(errno));
      ::close(fd);
      continue;
    }
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    fd_ = fd;
    break;
  }
  ::freeaddrinfo(list);
  if (fd_ < 0) return std::move(last.withContext("connecting to " + peer_));
  return {};
}

core::Result<void> TcpSocket::sendAll(const std::string& data, double timeoutS) {
  if (fd_ < 0) return Error(ErrorCode::kInvalidArgument, "send on a closed socket (" + peer_ + ")");
  const double deadline = nowS() + timeoutS;
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const int ev = pollUntil(fd_, POLLOUT, deadline);
      if (ev == 0) return Error(ErrorCode::kTimeout, "send timed out (" + peer_ + ")");
      if (ev < 0) {
        const int err = errno;
        close();
        return Error(ErrorCode::kDeviceError, "send failed (" + peer_ + "): " + errnoText(err));
      }
      continue;
    }
    const int err = errno;
    close();
    return Error(ErrorCode::kDeviceError, "send failed (" + peer_ + "): " + errnoText(err));
  }
  return {};
}

core::Result<void> TcpSocket::fillBuffer(double deadline) {
  for (;;) {
    char buf[1024];
    const ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
    if (n > 0) {
      rxBuffer_.append(buf, static_cast<std::size_t>(n));
      return {};
    }
    if (n == 0) {
      close();
      return Error(ErrorCode::kDeviceError, "connection closed by peer (" + peer_ + ")");
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      const int ev = pollUntil(fd_, POLLIN, deadline);
      if (ev == 0) return Error(ErrorCode::kTimeout, "no reply within the timeout (" + peer_ + ")");
      if (ev < 0) {
        const int err = errno;
        close();
        return Error(ErrorCode::kDeviceError, "receive failed (" + peer_ + "): " + errnoText(err));
      }
      continue;  // readable, hung up or error: recv() tells which
    }
    const int err = errno;
    close();
    return Error(ErrorCode::kDeviceError, "receive failed (" + peer_ + "): " + errnoText(err));
  }
}

core::Result<std::string> TcpSocket::readUntil(const std::string& pattern, double timeoutS,
                                               std::size_t maxLength) {
  if (fd_ < 0) return Error(ErrorCode::kInvalidArgument, "read on a closed socket (" + peer_ + ")");
  if (pattern.empty()) return Error(ErrorCode::kInvalidArgument, "empty read pattern");
  const double deadline = nowS() + timeoutS;
  std::size_t searchFrom = 0;
  for (;;) {
    const std::size_t pos = rxBuffer_.find(pattern, searchFrom);
    if (pos != std::string::npos) {
      if (pos > maxLength) break;
      const std::size_t end = pos + pattern.size();
      std::string out = rxBuffer_.substr(0, end);
      rxBuffer_.erase(0, end);
      return out;
    }
    if (rxBuffer_.size() >= maxLength + pattern.size()) break;
    searchFrom = rxBuffer_.size() >= pattern.size() ? rxBuffer_.size() - pattern.size() + 1 : 0;
    auto r = fillBuffer(deadline);
    if (!r) return r.error();
  }
  rxBuffer_.clear();
  return Error(ErrorCode::kLimitExceeded, "reply longer than " + std::to_string(maxLength) +
                                              " bytes without terminator (" + peer_ + ")");
}

core::Result<std::string> TcpSocket::readLine(double timeoutS, std::size_t maxLength, char terminator) {
  auto r = readUntil(std::string(1, terminator), timeoutS, maxLength);
  if (!r) return r.error();
  std::string line = std::move(r.value());
  line.pop_back();
  return line;
}

void TcpSocket::discardInput() {
  rxBuffer_.clear();
  if (fd_ < 0) return;
  char buf[1024];
  for (;;) {
    const ssize_t n = ::recv(fd_, buf, sizeof(buf), MSG_DONTWAIT);
    if (n > 0) continue;
    if (n < 0 && errno == EINTR) continue;
    break;  // empty (EAGAIN), closed or failed: the next real call reports it
  }
}

}  // namespace specscan::devices::net
