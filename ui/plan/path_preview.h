// The path preview: the arm animated along the plan's camera poses before anything moves.
#pragma once

#include <QElapsedTimer>
#include <QWidget>
#include <memory>

class QComboBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class PartView;
struct PreviewPoses;

/// Play / pause, a scrub slider over the poses (first and last line of every pass, in tour order), step
/// back / forward and the playback speed. Joints between two poses are interpolated linearly for the
/// animation only; unreachable poses are counted and shown in red. GUI thread only.
class PathPreview : public QWidget {
  Q_OBJECT

 public:
  PathPreview(PartView* view, QWidget* parent = nullptr);

  /// Shows these poses (null clears the preview).
  void setPoses(std::shared_ptr<const PreviewPoses> poses);
  int poseCount() const;
  int currentPose() const;
  void setCurrentPose(int index);
  bool isPlaying() const;
  void play();
  void pause();
  QString statusText() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void tick();
  void showPosition(double position);

  PartView* view_ = nullptr;
  std::shared_ptr<const PreviewPoses> plan_;
  QToolButton* playButton_ = nullptr;
  QToolButton* backButton_ = nullptr;
  QToolButton* forwardButton_ = nullptr;
  QSlider* slider_ = nullptr;
  QComboBox* speed_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* reach_ = nullptr;
  QTimer* timer_ = nullptr;
  double position_ = 0.0;
  QElapsedTimer clock_;
};

}  // namespace ui
}  // namespace specscan
