// The Localise stage's dock: capture a depth frame, localise the part on the table, read the verdict and the
// pose, and accept the pose for the scan. On a simulated cell the part can be placed at a random offset.
#pragma once

#include <Eigen/Geometry>
#include <QDockWidget>
#include <QString>
#include <memory>
#include <optional>

#include "core/cell/cell_description.h"
#include "core/mesh/mesh.h"
#include "ui/cell/cell_status.h"
#include "ui/common/post_channel.h"
#include "ui/localise/localise_job.h"

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QGroupBox;
class QFormLayout;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class PartView;

/// The Localise dock. Capture and Localise run on a LocaliseJob (Esc cancels); the result shows the verdict
/// in words with the next step, the pose (x, y, z mm, yaw deg), RMS, boundary mean / std and the plane, and
/// the view's overlays. Accept is enabled for verdict ok, or ambiguous after the operator confirmed that the
/// part is symmetric; it stores T_base_part for the scan. GUI thread only.
class LocaliseDock : public QDockWidget {
  Q_OBJECT

 public:
  LocaliseDock(PartView* view, QWidget* parent = nullptr);
  ~LocaliseDock() override;

  /// The cell (nominal part pose, depth camera pose, table plane).
  void setCell(const core::CellDescription& cell);
  /// The devices (depth camera; simulation controls for Place part).
  void setDevices(const CellDevices& devices);
  /// The part to localise (null: none); a new part drops the result and the accepted pose.
  void setPart(std::shared_ptr<const core::Mesh> mesh, const QString& source);

  void capture();
  void localise();
  void cancel();
  /// Simulated cell: places the part at a seeded random offset (see SimulationControls::placePart).
  void placePart(quint64 seed);
  /// Accepts the current result (no-op when Accept is disabled).
  void accept();
  bool isRunning() const;
  /// Shows the dock's overlays in the view (the Localise stage) or hides them (other stages).
  void setOverlaysShown(bool shown);

  /// The latest outcome (capture or localisation); null before the first.
  std::shared_ptr<const LocaliseOutcome> outcome() const { return outcome_; }
  /// The accepted T_base_part (m); empty until Accept.
  const std::optional<Eigen::Isometry3d>& acceptedPose() const { return accepted_; }
  /// The accepted pose with its quality, as the scan run records it; empty until Accept.
  std::optional<devices::PartPose> acceptedPartPose() const;
  /// The pose Place part put the simulated part at; empty otherwise.
  const std::optional<Eigen::Isometry3d>& placedPose() const { return placed_; }
  /// The verdict in words ("OK", "No table plane", ...), translated; empty before a localisation.
  QString verdictText() const;

 signals:
  /// Accept pressed (pose set) or the accepted pose dropped (empty).
  void acceptedPoseChanged();
  void localiseFinished();
  void localiseFailed(const QString& message);
  void partPlaced();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void updateButtons();
  void showOutcome();
  void onFinished(std::shared_ptr<const LocaliseOutcome> outcome);
  void dropAccepted();
  void applyOverlayVisibility();

  PartView* view_ = nullptr;
  LocaliseJob* job_ = nullptr;
  std::shared_ptr<PostChannel<LocaliseDock>> channel_;
  core::CellDescription cell_;
  CellDevices devices_;
  std::shared_ptr<const core::Mesh> mesh_;
  QString source_;
  std::shared_ptr<const LocaliseOutcome> outcome_;
  std::optional<Eigen::Isometry3d> accepted_;
  std::optional<Eigen::Isometry3d> placed_;
  bool placing_ = false;
  bool overlaysShown_ = true;
  bool lastWasLocalise_ = false;

  QGroupBox* simGroup_ = nullptr;
  QLabel* seedLabel_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QPushButton* placeButton_ = nullptr;
  QLabel* placedLabel_ = nullptr;
  QPushButton* captureButton_ = nullptr;
  QPushButton* localiseButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* verdict_ = nullptr;
  QLabel* nextStep_ = nullptr;
  QGroupBox* resultGroup_ = nullptr;
  QFormLayout* resultForm_ = nullptr;
  QLabel* poseValue_ = nullptr;
  QLabel* offsetValue_ = nullptr;
  QLabel* rmsValue_ = nullptr;
  QLabel* boundaryValue_ = nullptr;
  QLabel* fitValue_ = nullptr;
  QLabel* planeValue_ = nullptr;
  QLabel* cloudValue_ = nullptr;
  QGroupBox* layersGroup_ = nullptr;
  QCheckBox* layerBoxes_[4] = {};
  QCheckBox* confirmSymmetric_ = nullptr;
  QPushButton* acceptButton_ = nullptr;
  QLabel* acceptedLabel_ = nullptr;
};

}  // namespace ui
}  // namespace specscan
