// A small blocking POSIX TCP client with per-call timeouts, shared by the line-oriented device drivers
// (Gardasoft strobe, UR dashboard, ...). Qt-free.
#pragma once

#include <cstddef>
#include <string>

#include "core/common/result.h"

namespace specscan::devices::net {

/// A blocking TCP client connection. Every call that waits takes its own timeout (s) and never blocks longer
/// than that (plus scheduling jitter).
///
/// Errors: kTimeout when a deadline passes; kDeviceError for refused/reset/closed connections, resolve
/// failures and other OS errors (the message carries the errno text, e.g. "Connection refused");
/// kLimitExceeded when a line is longer than the caller's limit; kInvalidArgument for a bad host/port or use
/// while not connected. After kDeviceError from sendAll()/readLine() the socket is closed (isOpen() is
/// false); after kTimeout or kLimitExceeded it stays open and the caller decides (a half-read reply usually
/// means: close and reconnect).
///
/// Thread-safety: none. One thread uses one TcpSocket at a time (drivers hold their own mutex). close() must
/// not race with another call on the same object. Movable, not copyable. SIGPIPE is never raised
/// (MSG_NOSIGNAL).
class TcpSocket {
 public:
  TcpSocket() = default;
  ~TcpSocket();
  TcpSocket(TcpSocket&& other) noexcept;
  TcpSocket& operator=(TcpSocket&& other) noexcept;
  TcpSocket(const TcpSocket&) = delete;
  TcpSocket& operator=(const TcpSocket&) = delete;

  /// Connects to `host` (IPv4/IPv6 literal or name) and `port` (1-65535) within `timeoutS` (> 0, s).
  /// Closes any previous connection first. Sets TCP_NODELAY. Clears the receive buffer.
  core::Result<void> connect(const std::string& host, int port, double timeoutS);

  /// Sends every byte of `data` within `timeoutS` (s) in total.
  core::Result<void> sendAll(const std::string& data, double timeoutS);

  /// Reads up to and including the first `terminator` byte (default LF) within `timeoutS` (s) in total and
  /// returns the line WITHOUT the terminator (other bytes, e.g. CR, are left in). Bytes after the terminator
  /// stay buffered for the next call. More than `maxLength` bytes without a terminator -> kLimitExceeded (the
  /// buffered bytes are dropped). Peer closed before a terminator -> kDeviceError ("connection closed by
  /// peer"); the partial line is discarded.
  core::Result<std::string> readLine(double timeoutS, std::size_t maxLength = 4096, char terminator = '\n');

  /// Reads until `pattern` (non-empty) has arrived, within `timeoutS` (s) in total, and returns everything up
  /// to and including it. Same limit/close rules as readLine(). Useful for prompt-terminated protocols.
  core::Result<std::string> readUntil(const std::string& pattern, double timeoutS,
                                      std::size_t maxLength = 4096);

  /// Drops buffered bytes and anything the peer has already sent (non-blocking). Never fails.
  void discardInput();

  /// Closes the connection (idempotent, never blocks).
  void close();

  bool isOpen() const { return fd_ >= 0; }
  /// "host:port" of the last connect() call, for error context.
  const std::string& peer() const { return peer_; }

 private:
  core::Result<void> fillBuffer(double deadline);  // waits for and appends more bytes to rxBuffer_
  int fd_ = -1;
  std::string rxBuffer_;
  std::string peer_;
};

}  // namespace specscan::devices::net
