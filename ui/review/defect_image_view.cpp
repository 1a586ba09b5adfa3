#include "ui/review/defect_image_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace specscan {
namespace ui {

DefectImageView::DefectImageView(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(240, 180);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setCursor(Qt::OpenHandCursor);
}

void DefectImageView::setImage(std::shared_ptr<const QImage> image, const std::vector<QRect>& boxes,
                               int current) {
  const bool sameSize = image_ && image && image_->size() == image->size();
  image_ = std::move(image);
  boxes_ = boxes;
  current_ = current >= 0 && current < static_cast<int>(boxes_.size()) ? current : -1;
  message_.clear();
  if (!image_) {
    update();
    return;
  }
  if (!sameSize || fitted_) fitImage();
  if (current_ >= 0 && (!sameSize || !fitted_)) centreCurrent();
  update();
}

void DefectImageView::setMessage(const QString& message) {
  image_.reset();
  boxes_.clear();
  current_ = -1;
  message_ = message;
  update();
}

double DefectImageView::fitZoom() const {
  if (!image_ || image_->isNull()) return 1.0;
  return std::min(static_cast<double>(width()) / image_->width(),
                  static_cast<double>(height()) / image_->height());
}

void DefectImageView::zoomAbout(double zoom, const QPointF& widgetPos) {
  if (!image_) return;
  const double lo = fitZoom() / 4.0, hi = 32.0;
  zoom = std::clamp(zoom, std::min(lo, hi), hi);
  const QPointF imagePos = toImage(widgetPos);
  zoom_ = zoom;
  offset_ = widgetPos - imagePos * zoom_;
  fitted_ = false;
  update();
}

void DefectImageView::setZoom(double zoom) {
  zoomAbout(zoom, QPointF(width() / 2.0, height() / 2.0));
}
void DefectImageView::zoomIn() {
  setZoom(zoom_ * 1.25);
}
void DefectImageView::zoomOut() {
  setZoom(zoom_ / 1.25);
}

void DefectImageView::fitImage() {
  if (!image_) return;
  zoom_ = fitZoom();
  offset_ = QPointF((width() - image_->width() * zoom_) / 2.0, (height() - image_->height() * zoom_) / 2.0);
  fitted_ = true;
  update();
}

void DefectImageView::centreCurrent() {
  if (!image_ || current_ < 0) return;
  const QRect box = boxes_[static_cast<size_t>(current_)];
  // Show the box with about six times its size around it, at most 4 screen px per image px.
  const double extent = std::max(64.0, 6.0 * std::max(box.width(), box.height()));
  zoom_ = std::clamp(std::min(width(), height()) / extent, std::min(fitZoom(), 4.0), 4.0);
  const QPointF centre = QRectF(box).center();
  offset_ = QPointF(width() / 2.0, height() / 2.0) - centre * zoom_;
  fitted_ = false;
  update();
}

void DefectImageView::setOverlayVisible(bool visible) {
  overlay_ = visible;
  update();
}

QPointF DefectImageView::toImage(const QPointF& widgetPos) const {
  return (widgetPos - offset_) / zoom_;
}

void DefectImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(40, 40, 44));
  if (!image_) {
    p.setPen(QColor(220, 220, 220));
    p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, message_);
    return;
  }
  // Only the visible part of the image is drawn, so a 2048 x 8000 px image pans as fast as a small one.
  const QRectF visible =
      QRectF(toImage(QPointF(0, 0)), toImage(QPointF(width(), height()))).intersected(QRectF(image_->rect()));
  if (!visible.isEmpty()) {
    const QRect source = visible.toAlignedRect().intersected(image_->rect());
    const QRectF target(offset_ + QPointF(source.topLeft()) * zoom_, QSizeF(source.size()) * zoom_);
    p.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 1.0);
    p.drawImage(target, *image_, source);
  }
  if (!overlay_) return;
  p.setRenderHint(QPainter::Antialiasing);
  for (size_t i = 0; i < boxes_.size(); ++i) {
    if (static_cast<int>(i) == current_) continue;
    const QRectF r(offset_ + QPointF(boxes_[i].topLeft()) * zoom_, QSizeF(boxes_[i].size()) * zoom_);
    p.setPen(QPen(QColor(255, 200, 0), 1.0, Qt::DashLine));
    p.drawRect(r.adjusted(-2, -2, 2, 2));
  }
  if (current_ >= 0) {
    const QRect b = boxes_[static_cast<size_t>(current_)];
    const QRectF r(offset_ + QPointF(b.topLeft()) * zoom_, QSizeF(b.size()) * zoom_);
    p.setPen(QPen(QColor(255, 60, 60), 2.0));
    p.drawRect(r.adjusted(-3, -3, 3, 3));
  }
}

void DefectImageView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  zoomAbout(zoom_ * std::pow(1.25, steps), event->position());
  event->accept();
}

void DefectImageView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    dragging_ = true;
    dragStart_ = event->localPos();
    offsetAtDrag_ = offset_;
    setCursor(Qt::ClosedHandCursor);
  }
  QWidget::mousePressEvent(event);
}

void DefectImageView::mouseMoveEvent(QMouseEvent* event) {
  if (dragging_) {
    offset_ = offsetAtDrag_ + (event->localPos() - dragStart_);
    fitted_ = false;
    update();
  }
}

void DefectImageView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    dragging_ = false;
    setCursor(Qt::OpenHandCursor);
  }
}

void DefectImageView::mouseDoubleClickEvent(QMouseEvent*) {
  fitImage();
}

void DefectImageView::resizeEvent(QResizeEvent*) {
  if (fitted_) fitImage();
}

}  // namespace ui
}  // namespace specscan
