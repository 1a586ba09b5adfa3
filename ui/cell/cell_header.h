// The permanent header of the main window: the cell's state at a glance, never hidden.
#pragma once

#include <QFrame>

class QLabel;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class CellStatus;

/// Shows, from a CellStatus: the cell state, robot safety mode, the protective / emergency stop indicator,
/// remote / local control, the speed slider %, one status light per device, the active recipe and version,
/// and whether the cell is SIMULATED or REAL. Calm grey when normal; colour only for abnormal states
/// (amber: connecting / reduced; red: stop, fault). GUI thread only.
class CellHeader : public QFrame {
  Q_OBJECT

 public:
  explicit CellHeader(CellStatus* status, QWidget* parent = nullptr);

  /// Texts as shown (for tests): the cell state and the stop indicator.
  QString cellStateText() const;
  QString stopText() const;
  QString safetyText() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void refresh();

  CellStatus* status_ = nullptr;
  QLabel* cellKind_ = nullptr;
  QLabel* cellState_ = nullptr;
  QLabel* safety_ = nullptr;
  QLabel* stop_ = nullptr;
  QLabel* control_ = nullptr;
  QLabel* speed_ = nullptr;
  QLabel* lights_[4] = {};
  QLabel* recipe_ = nullptr;
};

/// Translated texts shared by the header and the devices dock.
QString connectionStateText(int state);
QString safetyModeText(int mode);
QString robotModeText(int mode);

}  // namespace ui
}  // namespace specscan
