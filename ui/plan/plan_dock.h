// The Plan dock: the planner's parameters (with units, ranges, tooltips and undo), live optics figures, the
// Plan / Cancel controls and the results in the layout of the paper's Table I.
#pragma once

#include <QDockWidget>
#include <QString>

#include "core/planning/scan_plan.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QUndoStack;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

struct PlannedPart;

/// The editable planning parameters, in the units shown (deg, mm, mm/s).
enum class PlanParam {
  kGammaDeg = 0,       ///< region normal similarity gamma
  kBetaDeg,            ///< patch normal similarity beta
  kSamples,            ///< N_M, 0 = automatic
  kSeed,               ///< sampling and segmentation seed
  kStrategy,           ///< 0 = fast, 1 = the paper's Algorithm 1
  kFocalLengthMm,      ///< f
  kFNumber,            ///< f'
  kWorkingDistanceMm,  ///< w
  kSpeedMmPerS,        ///< v
};
constexpr int kPlanParamCount = 9;

/// Every edit of a parameter is one QUndoCommand on the given stack (consecutive edits of the same field
/// merge). GUI thread only.
class PlanDock : public QDockWidget {
  Q_OBJECT

 public:
  PlanDock(QUndoStack* undoStack, QWidget* parent = nullptr);

  double value(PlanParam p) const;
  /// Sets a parameter as the user would (one undo step). Clamped to the field's range.
  void setValue(PlanParam p, double v);
  /// The planner's parameters from the fields.
  core::PlanParams params() const;
  /// The camera's maximum line rate (Hz) the speed is checked against (raL2048-48gm: 48 kHz).
  void setMaxLineRateHz(double hz);
  /// Line rate at the current speed and optics, and whether it exceeds the maximum.
  double lineRateHz() const;
  bool lineRateExceeded() const;

  void setPlanEnabled(bool enabled, const QString& reason);
  void setRunning(bool running);
  void setProgress(double fraction, const QString& stage);
  void showResult(const PlannedPart& result);
  void clearResult();
  /// Text of the pick info panel.
  void showPickInfo(const QString& html);
  /// True once a parameter changed after the shown result was planned.
  bool isStale() const { return stale_; }

  QTableWidget* resultsTable() const { return results_; }
  QProgressBar* progressBar() const { return progress_; }

 signals:
  void planRequested();
  void cancelRequested();
  void paramsChanged();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  friend class PlanParamCommand;
  void applyValue(PlanParam p, double v);  // from the undo command: no new command
  void onFieldEdited(PlanParam p, double v);
  void retranslateUi();
  void updateOptics();

  QUndoStack* undo_ = nullptr;
  QDoubleSpinBox* fields_[kPlanParamCount] = {};
  QComboBox* strategy_ = nullptr;
  QLabel* labels_[kPlanParamCount] = {};
  double values_[kPlanParamCount] = {};
  bool applying_ = false;
  QLabel* optics_ = nullptr;
  QLabel* lineRate_ = nullptr;
  QLabel* staleLabel_ = nullptr;
  QLabel* pickInfo_ = nullptr;
  QLabel* planHint_ = nullptr;
  QPushButton* planButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTableWidget* results_ = nullptr;
  double maxLineRateHz_ = 48000.0;
  bool stale_ = false;
  bool hasResult_ = false;
};

}  // namespace ui
}  // namespace specscan
