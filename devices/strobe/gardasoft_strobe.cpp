#include "devices/strobe/gardasoft_strobe.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>

#include "devices/net/tcp_socket.h"

namespace specscan::devices {

namespace gs = gardasoft;
using core::Error;
using core::ErrorCode;

namespace {

constexpr std::size_t kMaxEvents = 64;
constexpr std::size_t kMaxTriggers = 4096;

class TcpTransport : public GardasoftTransport {
 public:
  TcpTransport(std::string host, int port) : host_(std::move(host)), port_(port) {}
  core::Result<void> open(double timeoutS) override { return socket_.connect(host_, port_, timeoutS); }
  void close() override { socket_.close(); }
  bool isOpen() const override { return socket_.isOpen(); }
  core::Result<std::string> transact(const std::string& line, double timeoutS) override {
    // Bytes left from before (async Evt messages) are kept: parseReply() picks events out of any block.
    const auto start = std::chrono::steady_clock::now();
    auto sent = socket_.sendAll(line + gs::kLineEnd, timeoutS);
    if (!sent) return sent.error();
    const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return socket_.readUntil(std::string(1, gs::kPrompt), std::max(0.0, timeoutS - used), gs::kMaxReplyBytes);
  }
  std::string describe() const override { return "tcp " + host_ + ":" + std::to_string(port_); }
  std::string checkHint() const override {
    return "check the controller's network cable and power, and its IP address in the cell file";
  }

 private:
  std::string host_;
  int port_;
  net::TcpSocket socket_;
};

void addUnique(std::vector<std::string>& list, const std::string& text) {
  if (std::find(list.begin(), list.end(), text) == list.end()) list.push_back(text);
}

}  // namespace

std::unique_ptr<GardasoftTransport> makeGardasoftTcpTransport(const std::string& host, int port) {
  return std::make_unique<TcpTransport>(host, port);
}

GardasoftStrobe::GardasoftStrobe(GardasoftOptions options)
    : GardasoftStrobe(options, makeGardasoftTcpTransport(options.host, options.port)) {}

GardasoftStrobe::GardasoftStrobe(GardasoftOptions options, std::unique_ptr<GardasoftTransport> transport)
    : options_(std::move(options)), transport_(std::move(transport)) {
  assert(transport_);
  assert(options_.channel >= 1 && options_.channel <= 8);
}

GardasoftStrobe::~GardasoftStrobe() {
  disconnect();
}

void GardasoftStrobe::faultLocked(const std::string& reason, const std::string& nextStep) {
  status_.state = ConnectionState::kFault;
  status_.reason = reason;
  status_.nextStep = nextStep;
}

void GardasoftStrobe::handleEvent(const gs::Event& event) {
  events_.push_back(event);
  if (events_.size() > kMaxEvents) events_.erase(events_.begin());
  if (event.channel != options_.channel && event.channel != 0) return;
  const std::string text = "event " + std::to_string(event.code) + ": " + gs::eventMeaning(event.code);
  if (event.code >= 1 && event.code <= 127) {
    const gs::ErrorInfo info = gs::errorInfo(event.code);
    if (info.severity == gs::ErrorSeverity::kError || info.severity == gs::ErrorSeverity::kFatal) {
      addUnique(errors_, "Err " + std::to_string(info.code) + ": " + info.meaning);
      faultLocked(info.meaning, info.nextStep);
    } else {
      addUnique(warnings_, "Err " + std::to_string(info.code) + ": " + info.meaning);
    }
    return;
  }
  switch (event.code) {
    case 129:
      addUnique(errors_, text);
      faultLocked(gs::eventMeaning(event.code), gs::errorInfo(19).nextStep);
      break;
    case 130:
      addUnique(errors_, text);
      faultLocked(gs::eventMeaning(event.code), gs::errorInfo(44).nextStep);
      break;
    case 131:
      addUnique(errors_, text);
      faultLocked(gs::eventMeaning(event.code), gs::errorInfo(40).nextStep);
      break;
    case 132:
    case 139:
      addUnique(errors_, text);
      faultLocked(gs::eventMeaning(event.code), gs::errorInfo(21).nextStep);
      break;
    case 140:
      addUnique(warnings_, text);
      break;
    default:
      break;  // 128 / 138: good news; unknown codes are kept in events_ only
  }
}

core::Result<gs::Reply> GardasoftStrobe::commandLocked(const std::string& command) {
  const std::string where = "sending '" + command + "' to " + transport_->describe();
  if (!transport_->isOpen())
    return Error(ErrorCode::kDeviceError, "strobe controller not connected").withContext(where);

  auto raw = transport_->transact(command, options_.replyTimeoutS);
  if (!raw) {
    // The stream may hold half a reply: only a fresh connection is in a known state.
    transport_->close();
    std::lock_guard<std::mutex> lock(stateMutex_);
    const Error& e = raw.error();
    if (e.code == ErrorCode::kTimeout) {
      faultLocked("controller stopped answering (no reply to '" + command + "' within " +
                      gs::formatNumber(options_.replyTimeoutS) + " s)",
                  transport_->checkHint());
      return Error(ErrorCode::kTimeout, "strobe controller stopped answering").withContext(where);
    }
    if (e.code == ErrorCode::kLimitExceeded) {
      faultLocked("garbled reply from the controller: " + e.message,
                  "reconnect; if it repeats, check that " + options_.host + " is a Gardasoft RT controller");
      return Error(ErrorCode::kCorruptData, e.message).withContext(where);
    }
    faultLocked("connection lost: " + e.message, transport_->checkHint() + ", then reconnect");
    return Error(ErrorCode::kDeviceError, "connection to the strobe controller lost: " + e.message)
        .withContext(where);
  }

  auto reply = gs::parseReply(raw.value(), command);
  std::lock_guard<std::mutex> lock(stateMutex_);
  if (!reply) {
    transport_->close();
    faultLocked("garbled reply from the controller: " + reply.error().message,
                "reconnect; if it repeats, check that " + options_.host + " is a Gardasoft RT controller");
    return Error(ErrorCode::kCorruptData, reply.error().message).withContext(where);
  }
  const std::size_t errorsBefore = errors_.size();
  for (const gs::Event& ev : reply->events) handleEvent(ev);

  const bool staleErrors = command == gs::formatGetError();  // GR reports earlier commands' errors too
  std::optional<Error> failure;
  if (errors_.size() > errorsBefore)  // an event reported a fault (it arrived before or with this reply)
    failure = Error(ErrorCode::kDeviceError, "strobe controller fault: " + errors_.back()).withContext(where);
  for (int code : reply->errors) {
    const gs::ErrorInfo info = gs::errorInfo(code);
    const std::string text = "Err " + std::to_string(code) + ": " + info.meaning;
    switch (info.severity) {
      case gs::ErrorSeverity::kWarning:
        addUnique(warnings_, text);
        break;
      case gs::ErrorSeverity::kRejected:
        if (!staleErrors && !failure)
          failure =
              Error(ErrorCode::kDeviceError, "controller rejected the command: " + text).withContext(where);
        break;
      case gs::ErrorSeverity::kError:
      case gs::ErrorSeverity::kFatal:
        addUnique(errors_, text);
        faultLocked(info.meaning, info.nextStep);
        failure = Error(ErrorCode::kDeviceError, "strobe controller fault: " + text).withContext(where);
        break;
    }
  }
  if (failure) return *failure;
  return std::move(reply.value());
}

core::Result<void> GardasoftStrobe::connect() {
  std::lock_guard<std::mutex> io(ioMutex_);
  {
    std::lock_guard<std::mutex> lock(stateMutex_);
    status_ = {ConnectionState::kConnecting, "", ""};
    errors_.clear();
    warnings_.clear();
    enabled_ = false;
    version_ = {};
  }
  transport_->close();
  auto opened = transport_->open(options_.connectTimeoutS);
  if (!opened) {
    std::lock_guard<std::mutex> lock(stateMutex_);
    faultLocked("cannot connect to the strobe controller: " + opened.error().message,
                transport_->checkHint());
    return std::move(opened).withContext("connecting to strobe controller " + transport_->describe());
  }
  const std::string stage = "connecting to strobe controller " + transport_->describe();

  auto vr = commandLocked(gs::formatVersionQuery());
  if (!vr) return Error(vr.error()).withContext(stage);
  auto version = gs::parseVersion(vr->lines.empty() ? std::string() : vr->lines.front());
  if (!version || version->dialect != gs::Dialect::kRt) {
    transport_->close();
    const std::string what =
        version ? "'" + version->raw + "' (dialect " + gs::dialectName(version->dialect) + ")"
                : version.error().message;
    std::lock_guard<std::mutex> lock(stateMutex_);
    faultLocked("unsupported strobe controller " + what,
                "use an RT-series controller (RT220/RT420/RT820F) or check the address");
    return Error(ErrorCode::kDeviceError, "unsupported strobe controller " + what).withContext(stage);
  }
  {
    std::lock_guard<std::mutex> lock(stateMutex_);
    version_ = version.value();
  }
  if (options_.enableEvents) {
    auto r = commandLocked(gs::formatEvents(true));
    if (!r) return Error(r.error()).withContext(stage);
  }
  auto gr = commandLocked(gs::formatGetError());
  if (!gr) return Error(gr.error()).withContext(stage);
  // The light stays off until setEnabled(true).
  auto off = commandLocked(gs::formatContinuous(options_.channel, 0.0));
  if (!off) return Error(off.error()).withContext(stage);

  std::lock_guard<std::mutex> lock(stateMutex_);
  if (!errors_.empty())
    return Error(ErrorCode::kDeviceError, "strobe controller fault: " + status_.reason).withContext(stage);
  status_ = {ConnectionState::kConnected, "", ""};
  return {};
}

void GardasoftStrobe::disconnect() {
  std::lock_guard<std::mutex> io(ioMutex_);
  if (transport_->isOpen()) {
    // Best effort: leave the light off; short timeout so disconnect() stays well under 1 s.
    (void)transport_->transact(gs::formatContinuous(options_.channel, 0.0), 0.2);
  }
  transport_->close();
  std::lock_guard<std::mutex> lock(stateMutex_);
  status_ = {ConnectionState::kDisconnected, "", ""};
  enabled_ = false;
}

DeviceStatus GardasoftStrobe::status() const {
  std::lock_guard<std::mutex> lock(stateMutex_);
  return status_;
}

core::Result<void> GardasoftStrobe::applyLocked(const StrobeConfig& c, bool enabled) {
  const int ch = options_.channel;
  if (!enabled) {
    auto r = commandLocked(gs::formatContinuous(ch, 0.0));
    if (!r) return r.error();
    return {};
  }
  if (c.mode == StrobeMode::kContinuous) {
    auto r = commandLocked(gs::formatContinuous(ch, c.brightnessPercent));
    if (!r) return r.error();
    return {};
  }
  if (c.triggerSource != StrobeTriggerSource::kSoftware) {
    const int input = c.triggerSource == StrobeTriggerSource::kCameraLine ? options_.cameraTriggerInput
                                                                          : options_.externalTriggerInput;
    auto r = commandLocked(gs::formatTriggerInput(ch, input));
    if (!r) return r.error();
  }
  auto r = commandLocked(gs::formatPulse(ch, c.pulseWidthS, options_.pulseDelayS, c.brightnessPercent));
  if (!r) return r.error();
  return {};
}

core::Result<void> GardasoftStrobe::configure(const StrobeConfig& c) {
  auto valid = validateConfig(c);
  if (!valid) return valid;
  std::lock_guard<std::mutex> io(ioMutex_);
  bool apply = false;
  {
    std::lock_guard<std::mutex> lock(stateMutex_);
    config_ = c;
    warnings_.clear();
    apply = enabled_ && status_.state == ConnectionState::kConnected;
  }
  if (!apply) return {};  // stored; sent by setEnabled(true)
  return applyLocked(c, true).withContext("configuring the strobe");
}

StrobeConfig GardasoftStrobe::config() const {
  std::lock_guard<std::mutex> lock(stateMutex_);
  return config_;
}

core::Result<void> GardasoftStrobe::setEnabled(bool on) {
  std::lock_guard<std::mutex> io(ioMutex_);
  StrobeConfig c;
  {
    std::lock_guard<std::mutex> lock(stateMutex_);
    if (!transport_->isOpen()) return Error(ErrorCode::kDeviceError, "strobe controller not connected");
    // Switching off is always allowed: it is the safe direction.
    if (on && status_.state == ConnectionState::kFault)
      return Error(ErrorCode::kDeviceError, "strobe fault active: " + status_.reason);
    c = config_;
  }
  auto r = applyLocked(c, on);
  if (!r) return std::move(r).withContext(on ? "switching the strobe on" : "switching the strobe off");
  std::lock_guard<std::mutex> lock(stateMutex_);
  enabled_ = on;
  return {};
}

core::Result<void> GardasoftStrobe::trigger(double timeS) {
  std::lock_guard<std::mutex> io(ioMutex_);
  {
    std::lock_guard<std::mutex> lock(stateMutex_);
    if (!transport_->isOpen()) return Error(ErrorCode::kDeviceError, "strobe controller not connected");
    if (config_.mode != StrobeMode::kPulse || config_.triggerSource != StrobeTriggerSource::kSoftware)
      return {};
  }
  auto r = commandLocked(gs::formatTrigger(options_.channel));
  if (!r) return Error(r.error()).withContext("software trigger");
  std::lock_guard<std::mutex> lock(stateMutex_);
  softwareTriggers_.insert(std::upper_bound(softwareTriggers_.begin(), softwareTriggers_.end(), timeS),
                           timeS);
  if (softwareTriggers_.size() > kMaxTriggers) softwareTriggers_.erase(softwareTriggers_.begin());
  return {};
}

StrobeHealth GardasoftStrobe::health() const {
  std::lock_guard<std::mutex> lock(stateMutex_);
  StrobeHealth h;
  h.enabled = enabled_;
  h.lit = enabled_ && errors_.empty() && status_.state == ConnectionState::kConnected;
  h.errors = errors_;
  h.warnings = warnings_;
  return h;
}

double GardasoftStrobe::lightFraction(double startS, double exposureS) const {
  std::lock_guard<std::mutex> lock(stateMutex_);
  if (status_.state != ConnectionState::kConnected || !enabled_ || !errors_.empty() || !(exposureS > 0.0))
    return 0.0;
  return strobeLightFraction(config_, softwareTriggers_, startS, exposureS);
}

core::Result<gs::ChannelStatus> GardasoftStrobe::pollStatus() {
  std::lock_guard<std::mutex> io(ioMutex_);
  auto gr = commandLocked(gs::formatGetError());
  if (!gr) return Error(gr.error()).withContext("polling strobe status");
  auto st = commandLocked(gs::formatStatus(options_.channel));
  if (!st) return Error(st.error()).withContext("polling strobe status");
  auto parsed = gs::findChannelStatus(st->lines, options_.channel);
  if (!parsed) return Error(parsed.error()).withContext("polling strobe status");
  return parsed;
}

core::Result<void> GardasoftStrobe::clearFaults() {
  std::lock_guard<std::mutex> io(ioMutex_);
  auto gr = commandLocked(gs::formatGetError());
  if (!gr) return Error(gr.error()).withContext("clearing strobe faults");
  std::lock_guard<std::mutex> lock(stateMutex_);
  errors_.clear();
  status_ = {ConnectionState::kConnected, "", ""};
  return {};
}

gs::VersionInfo GardasoftStrobe::version() const {
  std::lock_guard<std::mutex> lock(stateMutex_);
  return version_;
}

std::vector<gs::Event> GardasoftStrobe::takeEvents() {
  std::lock_guard<std::mutex> lock(stateMutex_);
  std::vector<gs::Event> out;
  out.swap(events_);
  return out;
}

}  // namespace specscan::devices
