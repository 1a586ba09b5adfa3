// RtdeClient: one RTDE connection to a UR controller (TCP 30004, devices.md 1.1). connect() does the whole
// client flow of the guide (protocol version 2, falling back to 1; controller version; output recipe at the
// controller's rate; input recipes; start) and then reads the stream on its own thread, because the
// controller drops clients that do not keep up. Decoded data packages go to a callback. Qt-free, POSIX
// sockets.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "devices/ur/rtde_protocol.h"

namespace specscan::devices::ur {

/// Where the RTDE server is, what to subscribe to and how long to wait. Times in seconds.
struct RtdeClientOptions {
  std::string host;              ///< controller address; required
  int port = kRtdePort;          ///< 1-65535
  double connectTimeoutS = 3.0;  ///< TCP connect, > 0
  double replyTimeoutS = 2.0;    ///< one setup request / reply, > 0
  /// Output rate (Hz, v2 only). 0 = the controller's maximum: 125 Hz for CB3 (software < 5), 500 Hz for
  /// e-Series. A value above that maximum is refused with kInvalidArgument.
  double frequencyHz = 0;
  /// No data package for this long while streaming -> the connection counts as dead (kTimeout), > 0.
  double dataTimeoutS = 0.5;
  std::vector<std::string> outputs;              ///< the output recipe's variables; non-empty
  std::vector<std::vector<std::string>> inputs;  ///< input recipes (each non-empty); may be empty
};

/// A connection to one RTDE server.
///
/// Threads: connect() runs the handshake on the caller's thread, then a reader thread owns the receiving
/// side: it calls the data callback for every package (keep it short: the next package is not read until it
/// returns), the message callback for text messages, and the failure callback ONCE when the stream dies
/// (closed, reset, silent for dataTimeoutS, malformed package); the socket is closed then and isStreaming()
/// turns false. Callbacks must not call connect() / disconnect(). send(), pause(), start() may be called from
/// any thread (a mutex serialises writers).
///
/// Errors of connect(): kInvalidArgument for bad options; kDeviceError for refused connections, a controller
/// that accepts neither protocol version, a refused recipe or start; kNotFound for a variable the controller
/// does not know (NOT_FOUND; the message names it); kDeviceError for a variable in use by another client
/// (IN_USE; names it); kTimeout when a reply does not come; kCorruptData / kUnsupportedFormat for traffic
/// that is not RTDE. Every error leaves the client disconnected.
class RtdeClient {
 public:
  using DataCallback = std::function<void(const RtdeDataPackage&)>;
  using MessageCallback = std::function<void(const RtdeTextMessage&)>;
  using FailureCallback = std::function<void(const core::Error&)>;

  explicit RtdeClient(RtdeClientOptions options);
  ~RtdeClient();
  RtdeClient(const RtdeClient&) = delete;
  RtdeClient& operator=(const RtdeClient&) = delete;

  /// Sets the callbacks; only while disconnected (they are read by the reader thread).
  void setCallbacks(DataCallback onData, MessageCallback onMessage, FailureCallback onFailure);

  /// Connects and runs the client flow up to the running stream (closing any previous connection first).
  core::Result<void> connect();
  /// Sends PAUSE (best effort, short wait), stops the reader thread and closes. Never fails; idempotent. Must
  /// not be called from a callback.
  void disconnect();
  /// True from a successful connect() until disconnect() or a stream failure.
  bool isStreaming() const { return streaming_.load(); }

  /// Sends one input data package for input recipe `index` (0-based, in options.inputs order) with values
  /// in recipe order. kInvalidArgument for a bad index or values that do not fit the recipe; kDeviceError
  /// when not streaming or the send fails; kTimeout when the socket does not take the bytes within
  /// replyTimeoutS.
  core::Result<void> send(std::size_t index, const std::vector<RtdeValue>& values);
  /// CONTROL_PACKAGE_PAUSE / START while connected; waits for the controller's reply (replyTimeoutS).
  core::Result<void> pause();
  core::Result<void> start();

  // Negotiated facts; valid after a successful connect().
  int protocolVersion() const;
  UrControlVersion controllerVersion() const;
  double frequencyHz() const;
  RtdeRecipe outputRecipe() const;
  RtdeRecipe inputRecipe(std::size_t index) const;
  /// "host:port" for messages.
  std::string peer() const;

 private:
  core::Result<void> handshake();
  core::Result<RtdePackage> request(const std::string& frame, std::uint8_t replyType, double timeoutS);
  core::Result<RtdePackage> readPackage(double deadline);
  core::Result<void> sendRaw(const std::string& bytes, double timeoutS);
  core::Result<void> startOrPause(bool start);
  void readerLoop();
  void fail(const core::Error& error);
  void closeSocket();

  const RtdeClientOptions options_;
  DataCallback onData_;
  MessageCallback onMessage_;
  FailureCallback onFailure_;

  std::atomic<int> fd_{-1};
  std::mutex sendMutex_;
  RtdeStreamParser parser_;  // handshake: caller thread; afterwards: the reader thread only

  mutable std::mutex mutex_;  // guards the negotiated facts and the reply handshake below
  std::condition_variable replyArrived_;
  int version_ = 0;
  UrControlVersion controllerVersion_;
  double frequency_ = 0;
  RtdeRecipe outputs_;
  std::vector<RtdeRecipe> inputs_;
  std::uint8_t awaitedReply_ = 0;  // S or P while start()/pause() waits for the reader thread
  int replyValue_ = -1;            // -1 none yet, else 0 / 1
  bool paused_ = false;            // the controller accepted PAUSE: no data is expected

  std::atomic<bool> streaming_{false};
  std::atomic<bool> quit_{false};
  std::thread reader_;
};

}  // namespace specscan::devices::ur
