// The live line-scan image: the newest frame with zoom (wheel) and pan (drag), a small histogram and the
// acquisition figures (exposure, line rate, frames, dropped frames).
#pragma once

#include <QDockWidget>
#include <QGraphicsView>
#include <QWidget>
#include <array>
#include <memory>

#include "ui/scan/scan_controller.h"

class QGraphicsPixmapItem;
class QLabel;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// A zoomable, pannable view of one grey image. Wheel zooms about the cursor, drag pans, double-click fits.
/// GUI thread only.
class LineImageView : public QGraphicsView {
  Q_OBJECT

 public:
  explicit LineImageView(QWidget* parent = nullptr);
  /// Shows `image`; the first image (and one of another size) is fitted to the view, later ones keep the
  /// zoom.
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  double zoom() const;
  void fitImage();

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

 private:
  QGraphicsPixmapItem* item_ = nullptr;
  QImage image_;
};

/// A small histogram of 8-bit grey values (64 bins), log-scaled counts. GUI thread only.
class HistogramWidget : public QWidget {
  Q_OBJECT

 public:
  explicit HistogramWidget(QWidget* parent = nullptr);
  void setHistogram(const std::array<quint32, 64>& bins);
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::array<quint32, 64> bins_{};
};

/// The Scan stage's live image dock. GUI thread only.
class LiveImageDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit LiveImageDock(QWidget* parent = nullptr);
  void showFrame(std::shared_ptr<const LiveFrame> frame);
  LineImageView* imageView() const { return view_; }
  /// Frames shown since construction.
  int framesShown() const { return shown_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  void updateFigures();

  LineImageView* view_ = nullptr;
  HistogramWidget* histogram_ = nullptr;
  QLabel* figures_ = nullptr;
  std::shared_ptr<const LiveFrame> frame_;
  int shown_ = 0;
};

}  // namespace ui
}  // namespace specscan
