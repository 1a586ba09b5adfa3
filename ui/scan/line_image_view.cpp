#include "ui/scan/line_image_view.h"

#include <QEvent>
#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

LineImageView::LineImageView(QWidget* parent) : QGraphicsView(parent) {
  setObjectName(QStringLiteral("liveImageView"));
  setScene(new QGraphicsScene(this));
  item_ = scene()->addPixmap(QPixmap());
  item_->setTransformationMode(Qt::FastTransformation);  // pixels stay pixels when zoomed in
  setDragMode(QGraphicsView::ScrollHandDrag);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setBackgroundBrush(QColor(38, 40, 44));
  setMinimumSize(240, 160);
}

void LineImageView::setImage(const QImage& image) {
  const bool refit = image.size() != image_.size();
  image_ = image;
  item_->setPixmap(QPixmap::fromImage(image));
  scene()->setSceneRect(item_->boundingRect());
  if (refit) fitImage();
}

double LineImageView::zoom() const {
  return transform().m11();
}

void LineImageView::fitImage() {
  if (image_.isNull()) return;
  fitInView(item_, Qt::KeepAspectRatio);
}

void LineImageView::wheelEvent(QWheelEvent* event) {
  const double factor = std::pow(1.0015, event->angleDelta().y());
  const double next = std::clamp(zoom() * factor, 0.02, 40.0);
  scale(next / zoom(), next / zoom());
  event->accept();
}

void LineImageView::mouseDoubleClickEvent(QMouseEvent* event) {
  fitImage();
  QGraphicsView::mouseDoubleClickEvent(event);
}

HistogramWidget::HistogramWidget(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("liveHistogram"));
  setMinimumSize(160, 60);
}

void HistogramWidget::setHistogram(const std::array<quint32, 64>& bins) {
  bins_ = bins;
  update();
}

QSize HistogramWidget::sizeHint() const {
  return {200, 70};
}

void HistogramWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(38, 40, 44));
  const quint32 top = *std::max_element(bins_.begin(), bins_.end());
  if (top == 0) return;
  const double logTop = std::log1p(static_cast<double>(top));
  const double w = static_cast<double>(width()) / bins_.size();
  for (size_t i = 0; i < bins_.size(); ++i) {
    const double h = (height() - 4) * std::log1p(static_cast<double>(bins_[i])) / logTop;
    const int grey = static_cast<int>(60 + 3 * i);
    p.fillRect(QRectF(i * w, height() - h, std::max(1.0, w - 1.0), h),
               QColor(grey, grey, std::min(255, grey + 30)));
  }
  // The last bin holds saturated pixels: mark it when anything is there.
  if (bins_.back() > 0) p.fillRect(QRectF(width() - w, 0, w, 4), QColor(229, 57, 53));
}

LiveImageDock::LiveImageDock(QWidget* parent) : QDockWidget(parent) {
  setObjectName(QStringLiteral("liveImageDock"));
  auto* body = new QWidget(this);
  auto* layout = new QHBoxLayout(body);
  view_ = new LineImageView(body);
  layout->addWidget(view_, 1);
  auto* side = new QVBoxLayout();
  histogram_ = new HistogramWidget(body);
  side->addWidget(histogram_);
  figures_ = new QLabel(body);
  figures_->setObjectName(QStringLiteral("liveFigures"));
  figures_->setTextFormat(Qt::RichText);
  figures_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  side->addWidget(figures_, 1);
  layout->addLayout(side);
  setWidget(body);
  retranslateUi();
}

void LiveImageDock::showFrame(std::shared_ptr<const LiveFrame> frame) {
  if (!frame) return;
  frame_ = std::move(frame);
  if (!frame_->image.isNull()) {
    view_->setImage(frame_->image);
    ++shown_;
  }
  histogram_->setHistogram(frame_->histogram);
  updateFigures();
}

void LiveImageDock::updateFigures() {
  if (!frame_) {
    figures_->setText(tr("No frame yet. The newest frame of the line camera appears here during a scan."));
    figures_->setWordWrap(true);
    return;
  }
  const QLocale l;
  const LiveFrame& f = *frame_;
  figures_->setWordWrap(false);
  figures_->setText(
      QStringLiteral("<table cellspacing='2'>"
                     "<tr><td>%1</td><td align='right'>%2</td></tr>"
                     "<tr><td>%3</td><td align='right'>%4</td></tr>"
                     "<tr><td>%5</td><td align='right'>%6</td></tr>"
                     "<tr><td>%7</td><td align='right'>%8</td></tr>"
                     "<tr><td>%9</td><td align='right'>%10</td></tr>"
                     "<tr><td>%11</td><td align='right'>%12</td></tr>"
                     "<tr><td>%13</td><td align='right'>%14</td></tr></table>")
          .arg(tr("Frame"), tr("%1 × %2 px, %3 bit").arg(f.width).arg(f.lines).arg(f.bitDepth),
               tr("Exposure"), tr("%1 µs").arg(l.toString(f.exposureS * 1e6, 'f', 0)), tr("Line rate"),
               tr("%1 Hz").arg(l.toString(f.lineRateHz, 'f', 0)), tr("Frames"),
               l.toString(static_cast<qulonglong>(f.frames)), tr("Dropped frames"),
               l.toString(static_cast<qulonglong>(f.dropped)), tr("Missing lines"))
          .arg(f.missingLines)
          .arg(tr("Display"), tr("values %1 to %2 stretched").arg(f.displayLow).arg(f.displayHigh)));
}

void LiveImageDock::retranslateUi() {
  setWindowTitle(tr("Live Image"));
  view_->setToolTip(tr("Wheel: zoom, drag: pan, double-click: fit"));
  updateFigures();
}

void LiveImageDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDockWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
