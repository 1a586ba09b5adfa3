#include "devices/strobe/gardasoft_serial_transport.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "devices/strobe/gardasoft_protocol.h"

namespace specscan::devices {

namespace gs = gardasoft;
using core::Error;
using core::ErrorCode;

namespace {

using Clock = std::chrono::steady_clock;

std::string osReason(int err) {
  return std::strerror(err);
}

// Milliseconds left until `deadline`, for poll(); 0 when passed.
int msLeft(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left, 1000 * 60 * 60));
}

Clock::time_point deadlineAfter(double timeoutS) {
  const double s = std::isfinite(timeoutS) ? std::clamp(timeoutS, 0.0, 3600.0) : 0.0;
  return Clock::now() + std::chrono::microseconds(static_cast<long long>(s * 1e6));
}

class SerialTransport : public GardasoftTransport {
 public:
  explicit SerialTransport(std::string path) : path_(std::move(path)) {}
  ~SerialTransport() override { close(); }
  SerialTransport(const SerialTransport&) = delete;
  SerialTransport& operator=(const SerialTransport&) = delete;

  core::Result<void> open(double /*timeoutS: opening a local port does not wait*/) override {
    close();
    const std::string where = "opening serial port " + path_;
    if (path_.empty())
      return Error(ErrorCode::kInvalidArgument, "no serial port path given (e.g. /dev/ttyUSB0)");
    struct stat st {};
    if (::stat(path_.c_str(), &st) != 0) {
      const int err = errno;
      if (err == ENOENT || err == ENOTDIR)
        return Error(ErrorCode::kNotFound, "serial port " + path_ +
                                               " does not exist: check that the USB-serial adapter is "
                                               "plugged in and the path in the cell file")
            .withContext(where);
      return Error(ErrorCode::kDeviceError, "cannot access serial port " + path_ + ": " + osReason(err))
          .withContext(where);
    }
    if (!S_ISCHR(st.st_mode)) {
      const char* what = S_ISDIR(st.st_mode)   ? "a folder"
                         : S_ISREG(st.st_mode) ? "a regular file"
                                               : "not a "
                                                 "device";
      return Error(ErrorCode::kDeviceError, path_ + " is not a serial port (it is " + std::string(what) + ")")
          .withContext(where);
    }
    const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
      const int err = errno;
      if (err == EACCES || err == EPERM)
        return Error(ErrorCode::kDeviceError, "permission denied on serial port " + path_ +
                                                  ": add the user to the 'dialout' group and log in again")
            .withContext(where);
      if (err == EBUSY)
        return Error(ErrorCode::kDeviceError,
                     "serial port " + path_ + " is busy: another program has it open")
            .withContext(where);
      if (err == ENXIO || err == ENODEV || err == EIO)
        return Error(ErrorCode::kDeviceError,
                     "no device behind serial port " + path_ + " (" + osReason(err) + ")")
            .withContext(where);
      return Error(ErrorCode::kDeviceError, "cannot open serial port " + path_ + ": " + osReason(err))
          .withContext(where);
    }
    if (!::isatty(fd)) {
      ::close(fd);
      return Error(ErrorCode::kDeviceError, path_ + " is not a serial port (not a terminal device)")
          .withContext(where);
    }
    // Exclusive use: flock() keeps out cooperating programs (also when run as root, which TIOCEXCL does not
    // stop); TIOCEXCL makes the kernel refuse further opens by unprivileged processes.
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd);
      if (err == EWOULDBLOCK)
        return Error(ErrorCode::kDeviceError,
                     "serial port " + path_ + " is busy: another program has it open")
            .withContext(where);
      return Error(ErrorCode::kDeviceError, "cannot lock serial port " + path_ + ": " + osReason(err))
          .withContext(where);
    }
    (void)::ioctl(fd, TIOCEXCL);
    termios original{};
    if (::tcgetattr(fd, &original) != 0) {
      const int err = errno;
      releaseAndClose(fd);
      return Error(ErrorCode::kDeviceError,
                   "cannot read the line settings of " + path_ + ": " + osReason(err))
          .withContext(where);
    }
    termios t = original;
    ::cfmakeraw(&t);
    t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
    t.c_cflag |= CS8 | CLOCAL | CREAD;
    t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
    t.c_cc[VMIN] = 0;  // reads never block: poll() supplies the timeouts
    t.c_cc[VTIME] = 0;
    if (::cfsetispeed(&t, B115200) != 0 || ::cfsetospeed(&t, B115200) != 0 ||
        ::tcsetattr(fd, TCSANOW, &t) != 0) {
      const int err = errno;
      releaseAndClose(fd);
      return Error(ErrorCode::kDeviceError, "serial port " + path_ + " refused 115200 8N1: " + osReason(err))
          .withContext(where);
    }
    (void)::tcflush(fd, TCIOFLUSH);  // nothing from before this session
    fd_ = fd;
    original_ = original;
    buffer_.clear();
    return {};
  }

  void close() override {
    if (fd_ < 0) return;
    (void)::tcsetattr(fd_, TCSANOW, &original_);  // fails harmlessly on a port that is gone
    releaseAndClose(fd_);
    fd_ = -1;
    buffer_.clear();
  }

  bool isOpen() const override { return fd_ >= 0; }

  core::Result<std::string> transact(const std::string& line, double timeoutS) override {
    if (fd_ < 0) return Error(ErrorCode::kDeviceError, "serial port " + path_ + " is not open");
    const Clock::time_point deadline = deadlineAfter(timeoutS);
    // Bytes that arrived since the last reply: asynchronous `Evt` lines are kept for parseReply(); the rest
    // of a reply that came after its command timed out (up to its prompt) is stale and dropped.
    if (auto drained = readAvailable(0); !drained) return drained.error();
    if (const std::size_t p = buffer_.rfind(gs::kPrompt); p != std::string::npos) buffer_.erase(0, p + 1);

    const std::string out = line + gs::kLineEnd;
    std::size_t sent = 0;
    while (sent < out.size()) {
      pollfd p{fd_, POLLOUT, 0};
      const int n = ::poll(&p, 1, msLeft(deadline));
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return lost("poll failed: " + osReason(errno));
      if (n == 0)
        return Error(ErrorCode::kTimeout, "serial port " + path_ + " did not accept the command within " +
                                              gs::formatNumber(timeoutS) + " s");
      if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return lost("the port hung up");
      const ssize_t w = ::write(fd_, out.data() + sent, out.size() - sent);
      if (w < 0) {
        if (errno == EAGAIN || errno == EINTR) continue;
        return lost(osReason(errno));
      }
      sent += static_cast<std::size_t>(w);
    }
    for (;;) {
      if (const std::size_t p = buffer_.find(gs::kPrompt); p != std::string::npos) {
        std::string reply = buffer_.substr(0, p + 1);
        buffer_.erase(0, p + 1);
        return reply;
      }
      if (buffer_.size() > gs::kMaxReplyBytes)
        return Error(ErrorCode::kLimitExceeded, "more than " + std::to_string(gs::kMaxReplyBytes) +
                                                    " bytes from " + path_ + " without a '>' prompt");
      const int wait = msLeft(deadline);
      if (wait == 0)
        return Error(ErrorCode::kTimeout,
                     "no reply on serial port " + path_ + " within " + gs::formatNumber(timeoutS) + " s");
      if (auto r = readAvailable(wait); !r) return r.error();
    }
  }

  std::string describe() const override { return "serial " + path_ + " (115200 8N1)"; }
  std::string checkHint() const override {
    return "check the serial cable, the USB-serial adapter and the port path " + path_ + " in the cell file";
  }

 private:
  static void releaseAndClose(int fd) {
    (void)::ioctl(fd, TIOCNXCL);  // the flag belongs to the tty, not this descriptor: clear it
    (void)::flock(fd, LOCK_UN);
    ::close(fd);
  }

  core::Error lost(const std::string& why) const {
    return Error(ErrorCode::kDeviceError, "serial port " + path_ + " lost (" + why +
                                              "): check the serial cable and the USB-serial adapter");
  }

  // Waits up to `waitMs` for input and appends what is there. A hang-up (adapter unplugged, the other end of
  // a pseudo terminal closed) or a read error is kDeviceError.
  core::Result<void> readAvailable(int waitMs) {
    for (;;) {
      pollfd p{fd_, POLLIN, 0};
      const int n = ::poll(&p, 1, waitMs);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return lost("poll failed: " + osReason(errno));
      if (n == 0) return {};
      if (p.revents & POLLNVAL) return lost("the descriptor is no longer valid");
      char chunk[512];
      const ssize_t r = ::read(fd_, chunk, sizeof(chunk));
      if (r > 0) {
        buffer_.append(chunk, static_cast<std::size_t>(r));
        if (r == static_cast<ssize_t>(sizeof(chunk)) && buffer_.size() <= gs::kMaxReplyBytes) {
          waitMs = 0;  // more may be queued
          continue;
        }
        return {};
      }
      if (r < 0 && (errno == EAGAIN || errno == EINTR) && !(p.revents & (POLLHUP | POLLERR))) return {};
      // Readable but nothing to read, or an error: the line is gone.
      return lost(r < 0 ? osReason(errno) : std::string("the port hung up"));
    }
  }

  const std::string path_;
  int fd_ = -1;
  termios original_{};
  std::string buffer_;
};

}  // namespace

std::unique_ptr<GardasoftTransport> makeGardasoftSerialTransport(const std::string& path) {
  return std::make_unique<SerialTransport>(path);
}

}  // namespace specscan::devices
