// The Devices dock: one panel per device of the cell, read from the device interfaces.
#pragma once

#include <QDockWidget>

#include "ui/common/access_check.h"

class QLabel;
class QPushButton;
class QSlider;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class CellStatus;

/// Robot (connection, robot / safety mode, joints, TCP pose, speed slider), line camera (model, limits,
/// statistics), light (mode, brightness, health) and depth camera (intrinsics), each with its driver
/// (simulated or real) and a Connect / Reconnect button. Values refresh with the CellStatus (robot) and
/// every 500 ms (statistics). GUI thread only.
class DevicesDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit DevicesDock(CellStatus* status, QWidget* parent = nullptr);

  /// The text of a device's state line (for tests), index as DeviceKind.
  QString stateText(int kind) const;
  /// The permission check of the protective-stop unlock (kRecoverProtectiveStop: engineers); empty =
  /// allowed. Connect / Reconnect stays open to operators: bringing a dropped device back is routine.
  void setAccessCheck(AccessCheck check) { access_ = std::move(check); }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void buildUi();
  void refresh();
  void refreshStatic();

  CellStatus* status_ = nullptr;
  AccessCheck access_;
  QLabel* titles_[4] = {};
  QLabel* states_[4] = {};
  QLabel* details_[4] = {};
  QPushButton* connectButtons_[4] = {};
  QLabel* robotLive_ = nullptr;
  QLabel* cameraStats_ = nullptr;
  QLabel* strobeHealth_ = nullptr;
  QSlider* speedSlider_ = nullptr;
  QLabel* speedValue_ = nullptr;
  QPushButton* unlockButton_ = nullptr;
};

}  // namespace ui
}  // namespace specscan
