// The permanent header of the main window: the cell's state at a glance, never hidden.
#pragma once

#include <QFrame>

class QLabel;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class CellStatus;
class HeaderLabel;

/// Shows, from a CellStatus: the cell state, robot safety mode, the protective / emergency stop indicator,
/// remote / local control, the speed slider %, one status light per device, the active recipe and version,
/// and whether the cell is SIMULATED or REAL. Calm grey when normal; colour only for abnormal states
/// (amber: connecting / reduced; red: stop, fault).
/// Narrow windows (1024 px and up): each label has a full and a short form and shows the short form, then
/// an elided one, when its space runs out; the full text is then in its tooltip. A label in an abnormal
/// state (amber or red) never elides: the stop indicator keeps its full text ("PROTECTIVE STOP"), the cell
/// state and safety mode at least their short form, which is the whole state ("Protective stop"), so a
/// protective or emergency stop stays fully readable and takes the space of the calm labels. GUI thread only.
class CellHeader : public QFrame {
  Q_OBJECT

 public:
  explicit CellHeader(CellStatus* status, QWidget* parent = nullptr);

  /// The full texts of the cell state, the stop indicator and the safety mode (for tests). On a narrow window
  /// a calm label may show a shorter form (QLabel::text() of "headerCellState", "headerStop", ...).
  QString cellStateText() const;
  QString stopText() const;
  QString safetyText() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void refresh();

  CellStatus* status_ = nullptr;
  HeaderLabel* cellKind_ = nullptr;
  HeaderLabel* cellState_ = nullptr;
  HeaderLabel* safety_ = nullptr;
  HeaderLabel* stop_ = nullptr;
  HeaderLabel* control_ = nullptr;
  HeaderLabel* speed_ = nullptr;
  HeaderLabel* lights_[4] = {};
  HeaderLabel* recipe_ = nullptr;
};

/// Translated texts shared by the header and the devices dock.
QString connectionStateText(int state);
QString safetyModeText(int mode);
/// The header's short form of a safety mode ("Auto safeguard stop"); safetyModeText() has the full name.
QString safetyModeShortText(int mode);
QString robotModeText(int mode);

}  // namespace ui
}  // namespace specscan
