// Gardasoft RT-series LED strobe controller driver (devices.md section 4) over a line transport (TCP now).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "devices/strobe.h"
#include "devices/strobe/gardasoft_protocol.h"

namespace specscan::devices {

/// Byte pipe to one controller. The driver serialises all calls (one thread at a time); implementations need
/// not be thread-safe. A serial (RS-232) transport implements the same four calls.
class GardasoftTransport {
 public:
  virtual ~GardasoftTransport() = default;
  /// Opens within `timeoutS` (s); kTimeout / kDeviceError otherwise.
  virtual core::Result<void> open(double timeoutS) = 0;
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  /// Drops stale input, sends `line` + CR and returns everything up to and including the `>` prompt within
  /// `timeoutS` (s). kTimeout when no prompt comes, kDeviceError when the link drops, kLimitExceeded when
  /// more than gardasoft::kMaxReplyBytes arrive without a prompt.
  virtual core::Result<std::string> transact(const std::string& line, double timeoutS) = 0;
  /// "tcp 10.0.0.5:30313", for messages.
  virtual std::string describe() const = 0;
  /// What the operator should check when the link fails ("check the controller's network cable and power,
  /// and its IP address in the cell file"), for the next step of a fault.
  virtual std::string checkHint() const = 0;
};

/// TCP transport (port 30313 on Ethernet models). Not thread-safe (see GardasoftTransport).
std::unique_ptr<GardasoftTransport> makeGardasoftTcpTransport(const std::string& host,
                                                              int port = gardasoft::kTcpPort);

/// Driver settings (from the cell file). Units: s.
struct GardasoftOptions {
  std::string name = "line light";
  std::string host;  ///< IP or name (TCP)
  int port = gardasoft::kTcpPort;
  int channel = 1;  ///< output channel 1-8
  double connectTimeoutS = 2.0;
  double replyTimeoutS = 1.0;    ///< per command; a silent controller fails after this
  double pulseDelayS = 20.0e-6;  ///< trigger -> pulse delay in pulse mode (controller minimum 0.02 ms)
  int cameraTriggerInput = 1;    ///< trigger input wired to the camera's exposure-active output
  int externalTriggerInput = 2;  ///< trigger input for StrobeTriggerSource::kExternal
  bool enableEvents = true;      ///< send GT1 so faults arrive as `Evt` messages
};

/// GardasoftStrobe: Strobe over the RT protocol. connect() queries `VR` to pick the dialect (RT only; a
/// PP600-family reply is refused with a clear error), enables events, reads latched errors (`GR`) and leaves
/// the light off (`RSc,0`). setEnabled(true) sends `RTc,p,d,s` (pulse, with `RPc,i` for camera/external
/// triggers) or `RSc,s`; setEnabled(false) sends `RSc,0`; trigger() sends `TRc`.
///
/// Reply handling: `Err 5` and EEPROM/Ethernet codes become health warnings and the call succeeds; `Err 1-4`
/// fail the call (kDeviceError) and leave the connection healthy; no-rating/sensing and fatal codes
/// (40/41/44/45/46/47) fail the call, add a health error and put the state in kFault with the reason and the
/// next step. A controller that does not answer within replyTimeoutS gives kTimeout and kFault ("check the
/// controller's network cable and power"); a dropped link or garbled reply gives kDeviceError / kCorruptData
/// and kFault. In every fault case the link is closed and connect() starts afresh.
///
/// Thread-safe: commands are serialised on one mutex (a call waits at most for the one in flight, i.e.
/// replyTimeoutS); status(), health(), config() and lightFraction() only take a short state lock and never
/// wait for I/O.
class GardasoftStrobe : public Strobe {
 public:
  /// TCP to options.host:options.port.
  explicit GardasoftStrobe(GardasoftOptions options);
  /// Any transport (serial later, fakes in tests); `transport` must not be null.
  GardasoftStrobe(GardasoftOptions options, std::unique_ptr<GardasoftTransport> transport);
  ~GardasoftStrobe() override;

  std::string name() const override { return options_.name; }
  std::string driver() const override { return "gardasoft"; }
  bool isSimulated() const override { return false; }
  core::Result<void> connect() override;
  /// Best-effort light off (short timeout), then closes.
  void disconnect() override;
  DeviceStatus status() const override;

  /// Validates; stores; when connected and enabled, sends the new settings at once. Clears earlier warnings.
  core::Result<void> configure(const StrobeConfig& config) override;
  StrobeConfig config() const override;
  core::Result<void> setEnabled(bool on) override;
  core::Result<void> trigger(double timeS) override;
  StrobeHealth health() const override;
  double lightFraction(double startS, double exposureS) const override;

  /// Polls `STc` and `GR` (call every few seconds: it also keeps TCP alive on variants that close after 10 s
  /// idle). Returns the channel status; errors as for any command.
  core::Result<gardasoft::ChannelStatus> pollStatus();
  /// Reads `GR`; when no error is latched, clears the health errors and returns to kConnected.
  core::Result<void> clearFaults();
  /// The `VR` reply of the last successful connect() (empty before).
  gardasoft::VersionInfo version() const;
  /// Events received since the last call (bounded to the newest 64).
  std::vector<gardasoft::Event> takeEvents();

 private:
  core::Result<gardasoft::Reply> commandLocked(const std::string& command);
  core::Result<void> applyLocked(const StrobeConfig& config, bool enabled);
  void handleEvent(const gardasoft::Event& event);
  void faultLocked(const std::string& reason, const std::string& nextStep);  // needs stateMutex_ held

  const GardasoftOptions options_;
  std::mutex ioMutex_;  // serialises commands; taken before stateMutex_, never the other way
  std::unique_ptr<GardasoftTransport> transport_;

  mutable std::mutex stateMutex_;
  DeviceStatus status_;
  StrobeConfig config_;
  bool enabled_ = false;
  std::vector<std::string> errors_;
  std::vector<std::string> warnings_;
  std::vector<gardasoft::Event> events_;
  std::vector<double> softwareTriggers_;  // sorted pulse start times, bounded
  gardasoft::VersionInfo version_;
};

}  // namespace specscan::devices
