#include "ui/plan/path_preview.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/plan/plan_job.h"
#include "ui/views/part_view.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {
constexpr int kTickMs = 40;
constexpr double kPosesPerSecondAt1x = 4.0;
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 16.0};
}  // namespace

PathPreview::PathPreview(PartView* view, QWidget* parent) : QWidget(parent), view_(view) {
  setObjectName(QStringLiteral("pathPreview"));
  auto* column = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  backButton_ = new QToolButton(this);
  backButton_->setObjectName(QStringLiteral("previewBack"));
  backButton_->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
  playButton_ = new QToolButton(this);
  playButton_->setObjectName(QStringLiteral("previewPlay"));
  playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  forwardButton_ = new QToolButton(this);
  forwardButton_->setObjectName(QStringLiteral("previewForward"));
  forwardButton_->setIcon(style()->standardIcon(QStyle::SP_MediaSkipForward));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("previewSlider"));
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("previewSpeed"));
  for (double s : kSpeeds) speed_->addItem(QString(), s);
  speed_->setCurrentIndex(2);
  row->addWidget(backButton_);
  row->addWidget(playButton_);
  row->addWidget(forwardButton_);
  row->addWidget(slider_, 1);
  row->addWidget(speed_);
  column->addLayout(row);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("previewStatus"));
  status_->setWordWrap(true);
  reach_ = new QLabel(this);
  reach_->setObjectName(QStringLiteral("previewReach"));
  reach_->setWordWrap(true);
  column->addWidget(status_);
  column->addWidget(reach_);
  column->addStretch(1);
  timer_ = new QTimer(this);
  timer_->setInterval(kTickMs);
  connect(timer_, &QTimer::timeout, this, &PathPreview::tick);
  connect(playButton_, &QToolButton::clicked, this, [this] { isPlaying() ? pause() : play(); });
  connect(backButton_, &QToolButton::clicked, this, [this] {
    pause();
    setCurrentPose(currentPose() - 1);
  });
  connect(forwardButton_, &QToolButton::clicked, this, [this] {
    pause();
    setCurrentPose(currentPose() + 1);
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (static_cast<int>(std::floor(position_)) != v) showPosition(v);
  });
  connect(slider_, &QSlider::sliderPressed, this, &PathPreview::pause);
  retranslateUi();
  setPoses(nullptr);
}

void PathPreview::retranslateUi() {
  backButton_->setToolTip(tr("Previous pose"));
  forwardButton_->setToolTip(tr("Next pose"));
  playButton_->setToolTip(isPlaying() ? tr("Pause") : tr("Play"));
  slider_->setToolTip(tr("Scrub through the camera poses of the tour"));
  speed_->setToolTip(tr("Playback speed"));
  const QLocale l;
  for (int i = 0; i < speed_->count(); ++i) {
    speed_->setItemText(i, tr("%1×").arg(l.toString(speed_->itemData(i).toDouble())));
  }
  showPosition(position_);
}

void PathPreview::setPoses(std::shared_ptr<const PreviewPoses> poses) {
  pause();
  plan_ = std::move(poses);
  const int n = poseCount();
  const bool any = n > 0;
  for (QWidget* w : {static_cast<QWidget*>(playButton_), static_cast<QWidget*>(backButton_),
                     static_cast<QWidget*>(forwardButton_), static_cast<QWidget*>(slider_)}) {
    w->setEnabled(any);
  }
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, std::max(0, n - 1));
    slider_->setValue(0);
  }
  position_ = 0.0;
  if (plan_ && plan_->unreachable > 0) {
    reach_->setText(tr("%1 of %2 poses cannot be reached by the arm in this cell: the plan cannot be "
                       "executed as it is.")
                        .arg(plan_->unreachable)
                        .arg(n));
    reach_->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
  } else if (plan_) {
    reach_->setText(tr("All %1 poses are reachable (inverse kinematics within the joint limits).").arg(n));
    reach_->setStyleSheet(QString());
  } else {
    reach_->setText(QString());
  }
  showPosition(0.0);
}

int PathPreview::poseCount() const {
  return plan_ ? static_cast<int>(plan_->poses.size()) : 0;
}

int PathPreview::currentPose() const {
  return static_cast<int>(std::floor(position_));
}

void PathPreview::setCurrentPose(int index) {
  if (poseCount() == 0) return;
  showPosition(std::clamp(index, 0, poseCount() - 1));
}

bool PathPreview::isPlaying() const {
  return timer_->isActive();
}

void PathPreview::play() {
  if (poseCount() == 0) return;
  if (currentPose() >= poseCount() - 1) showPosition(0.0);
  clock_.start();
  timer_->start();
  playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
  playButton_->setToolTip(tr("Pause"));
}

void PathPreview::pause() {
  timer_->stop();
  playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  playButton_->setToolTip(tr("Play"));
}

QString PathPreview::statusText() const {
  return status_->text();
}

void PathPreview::tick() {
  // Advance by the wall time since the last tick, so playback keeps its speed when frames are slow.
  const double elapsedS =
      clock_.isValid() ? static_cast<double>(clock_.restart()) / 1000.0 : kTickMs / 1000.0;
  const double speed = speed_->currentData().toDouble();
  const double next = position_ + speed * kPosesPerSecondAt1x * elapsedS;
  if (next >= poseCount() - 1) {
    showPosition(poseCount() - 1);
    pause();
    return;
  }
  showPosition(next);
}

void PathPreview::showPosition(double position) {
  const int n = poseCount();
  if (n == 0) {
    status_->setText(tr("Plan the part to preview the robot's path."));
    if (view_) view_->setPreviewCamera(nullptr);
    return;
  }
  position_ = std::clamp(position, 0.0, static_cast<double>(n - 1));
  const int i = static_cast<int>(std::floor(position_));
  const int j = std::min(i + 1, n - 1);
  const double t = position_ - i;
  const PreviewPose& a = plan_->poses[static_cast<size_t>(i)];
  const PreviewPose& b = plan_->poses[static_cast<size_t>(j)];
  const core::JointVector q = a.q + t * (b.q - a.q);
  if (view_) {
    view_->setRobotJoints(q);
    view_->setPreviewCamera(&a.T_part_camera);
  }
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(i);
  }
  QString text = tr("Pose %1 of %2: pass %3 of %4 (patch %5), %6")
                     .arg(i + 1)
                     .arg(n)
                     .arg(a.tourStep + 1)
                     .arg(n / 2)
                     .arg(a.patch)
                     .arg(a.passEnd ? tr("last line") : tr("first line"));
  if (!a.reachable) text += QStringLiteral("\n") + tr("Unreachable: %1").arg(a.problem);
  status_->setText(text);
  status_->setStyleSheet(a.reachable ? QString() : QStringLiteral("color: #c62828; font-weight: bold;"));
}

void PathPreview::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
