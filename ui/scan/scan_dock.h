// The Scan stage's dock: preflight, Scan / Pause / Resume / Stop / Abort, progress per patch, faults with
// their cause and next step, and the run's result. The run itself is a ScanController (its own thread).
#pragma once

#include <Eigen/Geometry>
#include <QDockWidget>
#include <QString>
#include <memory>
#include <optional>

#include "core/cell/cell_description.h"
#include "core/mesh/mesh.h"
#include "core/planning/scan_plan.h"
#include "core/records/recipe.h"
#include "ui/cell/cell_status.h"
#include "ui/common/access_check.h"
#include "ui/scan/scan_controller.h"

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QGroupBox;
class QTreeWidget;
class QFormLayout;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class PartView;
class LiveImageDock;

/// The records database the GUI and `specscan-cli scan` write by default:
/// $XDG_DATA_HOME/specscan/records.db, else ~/.local/share/specscan/records.db.
QString defaultRecordsDatabase();

/// The Scan dock. Scan is enabled when a current plan, an accepted pose and the cell's devices are there;
/// otherwise the dock says what is missing. GUI thread only.
class ScanDock : public QDockWidget {
  Q_OBJECT

 public:
  ScanDock(PartView* view, LiveImageDock* live, QWidget* parent = nullptr);
  ~ScanDock() override;

  void setCell(const core::CellDescription& cell);
  /// The devices; on a simulated cell the passes to scan default to 20 (all on a real cell).
  void setDevices(const CellDevices& devices);
  void setPart(std::shared_ptr<const core::Mesh> mesh, const QString& source);
  /// The plan to scan (null: none), the parameters it was made with and whether it is out of date.
  void setPlan(std::shared_ptr<const core::ScanPlan> plan, const core::PlanParams& params, bool stale);
  void setAcceptedPose(const std::optional<devices::PartPose>& pose);
  void setStorePath(const QString& path);
  QString storePath() const { return storePath_; }

  /// Passes to scan (0 = all) and, on a simulated cell, random defects and seed.
  void setPassesToScan(int passes);
  int passesToScan() const;
  void setRandomDefects(int count, int seed);
  /// The part's serial and lot number the record is filed under. On a real cell a serial is required; on
  /// the simulated cell an empty serial becomes "SIM-<UTC time>".
  void setSerial(const QString& serial, const QString& lot = QString());
  QString serial() const;
  /// Who starts scans (stored with the run); empty = unknown.
  void setOperatorName(const QString& name) { operator_ = name; }
  /// The permission check run when Scan is pressed (core::Permission::kRunScan); empty = allowed.
  void setAccessCheck(AccessCheck check) { access_ = std::move(check); }
  /// The recipe the scan uses (its detection, camera and verdict settings, filed under its part number and
  /// version); none = the window's ad-hoc settings (the part source as the part number, version 0).
  void setRecipe(const std::optional<core::Recipe>& recipe) { recipe_ = recipe; }

  void startScan();
  void pause();
  void resume();
  void stop();
  void abort();
  bool isRunning() const;
  ScanController* controller() const { return controller_; }
  /// Why Scan is disabled (translated); empty when it is enabled.
  QString unavailableReason() const;

 signals:
  void scanStarted();
  void scanFinished();
  /// A run ended with a record (completed, aborted or failed after it began): its result id.
  void runRecorded(const QString& resultId);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void updateButtons();
  void showRefusal(const QString& title, const QString& message);
  void showPreflight(const std::vector<devices::PreflightItem>& items);
  void showProgress(const devices::RunProgress& progress);
  void showEvent(const devices::RunEvent& event);
  void showOutcome(const devices::RunOutcome& outcome);

  PartView* view_ = nullptr;
  LiveImageDock* live_ = nullptr;
  ScanController* controller_ = nullptr;
  core::CellDescription cell_;
  CellDevices devices_;
  std::shared_ptr<const core::Mesh> mesh_;
  QString source_;
  std::shared_ptr<const core::ScanPlan> plan_;
  core::PlanParams planParams_;
  bool planStale_ = false;
  std::optional<devices::PartPose> pose_;
  QString storePath_;
  QString operator_;
  AccessCheck access_;
  std::optional<core::Recipe> recipe_;
  QLineEdit* serial_ = nullptr;
  QLineEdit* lot_ = nullptr;
  bool passesTouched_ = false;

  QLabel* availability_ = nullptr;
  QGroupBox* setupGroup_ = nullptr;
  QFormLayout* setupForm_ = nullptr;
  QSpinBox* passes_ = nullptr;
  QSpinBox* defects_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QLabel* dbValue_ = nullptr;
  QPushButton* scanButton_ = nullptr;
  QPushButton* pauseButton_ = nullptr;
  QPushButton* resumeButton_ = nullptr;
  QPushButton* stopButton_ = nullptr;
  QPushButton* abortButton_ = nullptr;
  QGroupBox* preflightGroup_ = nullptr;
  QTreeWidget* preflight_ = nullptr;
  QGroupBox* progressGroup_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* stageValue_ = nullptr;
  QLabel* timesValue_ = nullptr;
  QLabel* fault_ = nullptr;
  QLabel* result_ = nullptr;
};

}  // namespace ui
}  // namespace specscan
