// The full-resolution image of the defect under review: zoom (wheel about the cursor, +/-), pan (drag), fit,
// and an overlay of every defect box found in the image with the current one highlighted.
#pragma once

#include <QImage>
#include <QPointF>
#include <QRect>
#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Paints one grey image under a zoom (screen pixels per image pixel) and pan. The first image, and an image
/// of another size, is fitted; showing another defect of the same image centres its box and keeps the zoom.
/// GUI thread only.
class DefectImageView : public QWidget {
  Q_OBJECT

 public:
  explicit DefectImageView(QWidget* parent = nullptr);

  /// Shows `image` (shared with the decoded-image cache, never copied) with the defect boxes in image pixels;
  /// `current` indexes `boxes` (-1 = none) and is centred in the view.
  void setImage(std::shared_ptr<const QImage> image, const std::vector<QRect>& boxes, int current);
  /// Shows no image but a message (loading, image not available and why).
  void setMessage(const QString& message);
  bool hasImage() const { return image_ != nullptr; }
  const QImage* image() const { return image_.get(); }
  QString message() const { return message_; }

  double zoom() const { return zoom_; }
  void setZoom(double zoom);  ///< about the view centre, clamped to [fit / 4, 32]
  void zoomIn();
  void zoomOut();
  /// The whole image in the view.
  void fitImage();
  /// The current box in the view centre at a zoom that shows it with its surroundings.
  void centreCurrent();

  bool overlayVisible() const { return overlay_; }
  void setOverlayVisible(bool visible);
  /// Image pixel under a widget position.
  QPointF toImage(const QPointF& widgetPos) const;

  QSize sizeHint() const override { return {640, 480}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  double fitZoom() const;
  void zoomAbout(double zoom, const QPointF& widgetPos);

  std::shared_ptr<const QImage> image_;
  std::vector<QRect> boxes_;
  int current_ = -1;
  QString message_;
  double zoom_ = 1.0;
  QPointF offset_;  ///< widget position of image pixel (0, 0)
  bool overlay_ = true;
  bool fitted_ = true;  ///< follow resizes while the user has not zoomed
  bool dragging_ = false;
  QPointF dragStart_, offsetAtDrag_;
};

}  // namespace ui
}  // namespace specscan
