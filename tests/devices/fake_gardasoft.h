// Protocol-level fake Gardasoft RT controller on 127.0.0.1 (ephemeral port) for driver tests.
#pragma once

#include <atomic>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace specscan::tests {

/// Serves one client at a time on its own thread: echoes each CR-terminated command, answers `VR`, `RS`,
/// `RT`, `RP`, `TR`, `ST`, `GR`, `GT` like an RT420 (reply lines end LF CR, block ends `>`), clamps an RT
/// delay below 0.02 ms with `Err 5`. Scripted one-shot actions replace the reply of the next matching
/// command. Thread-safe.
class FakeGardasoft {
 public:
  enum class Action {
    kErr,                 ///< echo, then `Err n`, then `>` (the command has no effect)
    kSilent,              ///< read the command, never answer
    kDisconnectMidReply,  ///< send half of the echo, then close the connection
    kRaw,                 ///< send `raw` bytes instead of the reply
  };
  FakeGardasoft();
  ~FakeGardasoft();
  int port() const { return port_; }
  /// The next command starting with `prefix` gets `action` instead of its normal reply (FIFO, one-shot).
  void script(const std::string& prefix, Action action, int err = 0, const std::string& raw = "");
  void setVersion(const std::string& version);
  /// GR returns `Err code` once (latched error).
  void latchError(int code);
  /// Sends `Evtc,code` asynchronously (if GT1 is on) on the current connection.
  void sendEvent(int channel, int code);
  /// Command lines received (without CR), across connections.
  std::vector<std::string> received() const;
  void clearReceived();
  int connections() const { return connections_; }
  int triggers() const { return triggers_; }

 private:
  struct Scripted {
    std::string prefix;
    Action action;
    int err;
    std::string raw;
  };
  void run();
  void serve(int fd);
  std::string handle(const std::string& cmd);  // normal reply lines (without echo), each ending "\n\r"

  int listenFd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<int> connections_{0};
  std::atomic<int> triggers_{0};
  mutable std::mutex mutex_;
  std::deque<Scripted> scripts_;
  std::deque<std::string> outbound_;
  std::vector<std::string> received_;
  std::string version_ = "RT420-20 (HW02) V031";
  int latched_ = 0;
  bool events_ = false;
  int mode_ = 0;
  double brightness_ = 50.0, pulseMs_ = 1.0, delayMs_ = 1.0;
  int input_ = 1;
  std::thread thread_;
};

}  // namespace specscan::tests
