#include "ui/cell/cell_status.h"

#include <QMetaObject>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <mutex>

#include "core/common/log.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {
constexpr int kPollIntervalMs = 250;
}

// The robot's thread writes the newest state here; at most one delivery is queued at a time. The receiver is
// detached (under the lock) before the model goes, and unsubscribe() waits for a callback in progress.
struct CellStatus::Channel {
  std::mutex mutex;
  CellStatus* receiver = nullptr;
  devices::RobotState latest;
  bool fresh = false;
  bool queued = false;
};

CellStatus::CellStatus(QObject* parent) : QObject(parent), channel_(std::make_shared<Channel>()) {
  qRegisterMetaType<specscan::ui::DeviceKind>("specscan::ui::DeviceKind");
  channel_->receiver = this;
  auto* timer = new QTimer(this);
  timer->setInterval(kPollIntervalMs);
  connect(timer, &QTimer::timeout, this, &CellStatus::poll);
  timer->start();
}

CellStatus::~CellStatus() {
  if (devices_.robot && subscription_ != 0) devices_.robot->unsubscribe(subscription_);
  std::lock_guard<std::mutex> lock(channel_->mutex);
  channel_->receiver = nullptr;
}

void CellStatus::setDevices(CellDevices devices) {
  if (devices_.robot && subscription_ != 0) devices_.robot->unsubscribe(subscription_);
  subscription_ = 0;
  devices_ = std::move(devices);
  robotState_.reset();
  statesReceived_ = 0;
  if (devices_.robot) {
    std::shared_ptr<Channel> channel = channel_;
    subscription_ = devices_.robot->subscribe([channel](const devices::RobotState& state) {
      std::lock_guard<std::mutex> lock(channel->mutex);
      channel->latest = state;
      channel->fresh = true;
      if (channel->queued || !channel->receiver) return;
      channel->queued = true;
      CellStatus* target = channel->receiver;
      QMetaObject::invokeMethod(
          target, [target] { target->deliverRobotState(); }, Qt::QueuedConnection);
    });
  }
  poll();
}

void CellStatus::deliverRobotState() {
  {
    std::lock_guard<std::mutex> lock(channel_->mutex);
    channel_->queued = false;
    if (!channel_->fresh) return;
    channel_->fresh = false;
    robotState_ = channel_->latest;
  }
  ++statesReceived_;
  emit changed();
}

bool CellStatus::hasDevices() const {
  for (int k = 0; k < kDeviceKindCount; ++k) {
    if (device(static_cast<DeviceKind>(k))) return true;
  }
  return false;
}

bool CellStatus::isSimulated() const {
  bool any = false;
  for (int k = 0; k < kDeviceKindCount; ++k) {
    const devices::Device* d = device(static_cast<DeviceKind>(k));
    if (!d) continue;
    any = true;
    if (!d->isSimulated()) return false;
  }
  return any;
}

devices::Device* CellStatus::device(DeviceKind kind) const {
  switch (kind) {
    case DeviceKind::kRobot:
      return devices_.robot.get();
    case DeviceKind::kLineCamera:
      return devices_.lineCamera.get();
    case DeviceKind::kStrobe:
      return devices_.strobe.get();
    case DeviceKind::kDepthCamera:
      return devices_.depthCamera.get();
  }
  return nullptr;
}

devices::DeviceStatus CellStatus::deviceStatus(DeviceKind kind) const {
  return statuses_[static_cast<int>(kind)];
}

void CellStatus::poll() {
  bool different = false;
  for (int k = 0; k < kDeviceKindCount; ++k) {
    devices::DeviceStatus s;
    if (const devices::Device* d = device(static_cast<DeviceKind>(k))) {
      s = d->status();
    } else {
      s.reason = "not configured";
    }
    devices::DeviceStatus& old = statuses_[k];
    if (s.state != old.state || s.reason != old.reason || s.nextStep != old.nextStep) different = true;
    old = s;
  }
  if (devices_.robot && statuses_[0].state != devices::ConnectionState::kConnected) robotState_.reset();
  if (different) emit changed();
}

CellState CellStatus::cellState() const {
  if (!hasDevices()) return CellState::kNoDevices;
  if (robotState_) {
    switch (robotState_->safetyMode) {
      case devices::SafetyMode::kSystemEmergencyStop:
      case devices::SafetyMode::kRobotEmergencyStop:
        return CellState::kEmergencyStop;
      case devices::SafetyMode::kNormal:
      case devices::SafetyMode::kReduced:
      case devices::SafetyMode::kRecovery:
        break;
      default:
        return CellState::kProtectiveStop;
    }
  }
  bool connecting = false;
  for (int k = 0; k < kDeviceKindCount; ++k) {
    if (!device(static_cast<DeviceKind>(k))) continue;
    switch (statuses_[k].state) {
      case devices::ConnectionState::kFault:
      case devices::ConnectionState::kDisconnected:
        return CellState::kFault;
      case devices::ConnectionState::kConnecting:
      case devices::ConnectionState::kReconnecting:
        connecting = true;
        break;
      case devices::ConnectionState::kConnected:
        break;
    }
  }
  if (connecting) return CellState::kConnecting;
  if (robotState_ && robotState_->moving) return CellState::kMoving;
  return CellState::kReady;
}

void CellStatus::setRecipe(const QString& name, const QString& version) {
  recipeName_ = name;
  recipeVersion_ = version;
  emit changed();
}

void CellStatus::connectAll() {
  for (int k = 0; k < kDeviceKindCount; ++k) {
    const auto kind = static_cast<DeviceKind>(k);
    devices::Device* d = device(kind);
    if (!d || d->status().state == devices::ConnectionState::kConnected) continue;
    reconnect(kind);
  }
}

void CellStatus::reconnect(DeviceKind kind) {
  // Keep the device alive while the worker uses it, even if setDevices() replaces it meanwhile.
  std::shared_ptr<devices::Device> d;
  switch (kind) {
    case DeviceKind::kRobot:
      d = devices_.robot;
      break;
    case DeviceKind::kLineCamera:
      d = devices_.lineCamera;
      break;
    case DeviceKind::kStrobe:
      d = devices_.strobe;
      break;
    case DeviceKind::kDepthCamera:
      d = devices_.depthCamera;
      break;
  }
  if (!d) return;
  core::logInfo("connecting " + d->name() + " (" + d->driver() + ")");
  std::shared_ptr<Channel> channel = channel_;
  QtConcurrent::run([d, kind, channel] {
    if (d->status().state == devices::ConnectionState::kConnected) d->disconnect();
    const core::Result<void> r = d->connect();
    const QString message = r ? QString() : QString::fromStdString(r.error().toString());
    if (r) {
      core::logInfo(d->name() + " connected");
    } else {
      core::logWarning("cannot connect " + d->name() + ": " + r.error().toString());
    }
    std::lock_guard<std::mutex> lock(channel->mutex);
    if (!channel->receiver) return;
    CellStatus* target = channel->receiver;
    QMetaObject::invokeMethod(
        target,
        [target, kind, message] {
          target->poll();
          emit target->connectFinished(kind, message);
        },
        Qt::QueuedConnection);
  });
}

}  // namespace ui
}  // namespace specscan
