#include "ui/reports/report_writer.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>
#include <QUrl>

#include <vector>

#include "core/records/review.h"
#include "core/version.h"

namespace specscan {
namespace ui {

namespace {

QString q(const std::string& s) {
  return QString::fromStdString(s).toHtmlEscaped();
}

QString row(const QString& key, const QString& value) {
  return QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(key.toHtmlEscaped(), value);
}

/// The defect's box grown by the margin, clipped to the image; scaled to fit `size`.
QImage cropOf(const QImage& image, const core::DefectRecord& d, int margin, int size) {
  QRect box(d.boxX - margin, d.boxY - margin, d.boxWidth + 2 * margin, d.boxHeight + 2 * margin);
  box = box.intersected(image.rect());
  if (box.isEmpty()) return {};
  QImage crop = image.copy(box).convertToFormat(QImage::Format_RGB32);
  {
    QPainter p(&crop);
    p.setPen(QPen(Qt::red, 1));
    p.drawRect(
        QRect(d.boxX - box.x(), d.boxY - box.y(), std::max(1, d.boxWidth - 1), std::max(1, d.boxHeight - 1)));
  }
  return crop.scaled(size, size, Qt::KeepAspectRatio, Qt::SmoothTransformation);
}

QImage markedSnapshot(const QImage& snapshot, const QHash<qlonglong, QPointF>& markers,
                      const std::vector<qlonglong>& order) {
  QImage img = snapshot.convertToFormat(QImage::Format_RGB32);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  const double r = std::max(6.0, img.width() / 80.0);
  QFont f = p.font();
  f.setPixelSize(static_cast<int>(r * 1.4));
  f.setBold(true);
  p.setFont(f);
  for (size_t i = 0; i < order.size(); ++i) {
    auto it = markers.find(order[i]);
    if (it == markers.end()) continue;
    p.setPen(QPen(Qt::red, std::max(2.0, r / 3)));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(it.value(), r, r);
    p.drawText(it.value() + QPointF(r * 1.2, -r * 0.6), QString::number(i + 1));
  }
  return img;
}

}  // namespace

core::Result<void> ReportWriter::write(core::RecordStore& store, const std::string& resultId,
                                       const QString& pdfPath, const ReportOptions& options) {
  if (pdfPath.isEmpty())
    return core::makeError(core::ErrorCode::kInvalidArgument, "the report path is empty");
  auto loaded = store.loadRun(resultId);
  if (!loaded) return loaded.error();
  const core::RunDetail& run = *loaded;
  const core::RunSummary& s = run.summary;

  // Defects in review order (worst first), as the reviewer saw them.
  std::vector<const core::DefectRow*> defects;
  for (const auto& d : run.defects) defects.push_back(&d);
  std::stable_sort(defects.begin(), defects.end(), [](const core::DefectRow* a, const core::DefectRow* b) {
    return core::defectSeverity(a->defect) > core::defectSeverity(b->defect);
  });
  std::vector<qlonglong> order;
  for (const auto* d : defects) order.push_back(d->id);

  QTextDocument doc;
  QString h;
  h += QStringLiteral("<html><body style=\"font-family: sans-serif; font-size: 9pt;\">");
  h += QStringLiteral("<h1>%1</h1>").arg(tr("Inspection report").toHtmlEscaped());
  h += QStringLiteral("<table cellspacing=\"0\" cellpadding=\"3\">");
  h += row(tr("Serial number"), q(s.part.serialNumber.empty() ? "-" : s.part.serialNumber));
  h += row(tr("Lot"), q(s.part.lotNumber));
  h += row(tr("Part number"), q(s.part.productId));
  h += row(tr("Result id"), q(s.resultId));
  h += row(tr("Job"), q(s.jobId));
  h += row(tr("Operator"), q(s.operatorName.empty() ? "-" : s.operatorName));
  h += row(tr("Recipe"), tr("%1, version %2").arg(q(s.recipeId)).arg(s.recipeVersion));
  h += row(tr("Recipe hash (SHA-256)"), QStringLiteral("<code>%1</code>").arg(q(s.recipeHash)));
  h += row(tr("Plan hash"), QStringLiteral("<code>%1</code>").arg(q(s.planHash)));
  h += row(tr("Scanned with software"), q(s.softwareVersion));
  h += row(tr("Report written by software"), q(core::versionString()));
  h += row(tr("Started (UTC)"), q(s.creationTimeUtc));
  h += row(tr("Ended (UTC)"), q(s.endTimeUtc));
  h += row(tr("Cycle time"), tr("%1 s").arg(s.cycleTimeS, 0, 'f', 1));
  h += row(tr("State"), q(s.displayState()) + (s.partial ? tr(" (partial)") : QString()) +
                            (s.simulated ? tr(" (simulated cell)") : QString()));
  h += row(tr("Patches"), tr("%1 of %2 scanned").arg(s.patchesDone).arg(s.patchCount));
  h += row(tr("Automatic verdict"), q(core::verdictName(s.verdict)));
  if (s.reviewedVerdict)
    h += row(tr("Reviewed verdict"),
             tr("%1 (by %2, %3 UTC)")
                 .arg(q(core::verdictName(*s.reviewedVerdict)), q(s.reviewUser), q(s.reviewTimeUtc)));
  else
    h += row(tr("Reviewed verdict"), tr("not reviewed").toHtmlEscaped());
  h += QStringLiteral("</table>");

  // Device serials.
  h += QStringLiteral("<h2>%1</h2>").arg(tr("Devices").toHtmlEscaped());
  const QJsonObject serials =
      QJsonDocument::fromJson(QByteArray::fromStdString(s.deviceSerialsJson)).object();
  if (serials.isEmpty()) {
    h += QStringLiteral("<p>%1</p>").arg(tr("No device serials were recorded.").toHtmlEscaped());
  } else {
    h += QStringLiteral("<table cellspacing=\"0\" cellpadding=\"3\">");
    for (auto it = serials.begin(); it != serials.end(); ++it) {
      const QString v =
          it.value().isString()
              ? it.value().toString()
              : QString::fromUtf8(
                    QJsonDocument(QJsonObject{{"v", it.value()}}).toJson(QJsonDocument::Compact));
      h += row(it.key(), v.toHtmlEscaped());
    }
    h += QStringLiteral("</table>");
  }

  if (!options.snapshot.isNull()) {
    h += QStringLiteral("<h2>%1</h2>").arg(tr("Part").toHtmlEscaped());
    doc.addResource(QTextDocument::ImageResource, QUrl("specscan:snapshot"),
                    markedSnapshot(options.snapshot, options.markers, order));
    h += QStringLiteral("<p><img src=\"specscan:snapshot\" width=\"600\"></p>");
  }

  // Defects.
  h += QStringLiteral("<h2>%1</h2>").arg(tr("Defects (%1)").arg(defects.size()).toHtmlEscaped());
  if (defects.empty()) {
    h += QStringLiteral("<p>%1</p>").arg(tr("No defects were found.").toHtmlEscaped());
  } else {
    h += QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\" width=\"100%\"><tr>");
    for (const QString& c :
         {tr("No."), tr("Crop"), tr("Defect"), tr("Automatic"), tr("Decision"), tr("Reviewers")})
      h += QStringLiteral("<th>%1</th>").arg(c.toHtmlEscaped());
    h += QStringLiteral("</tr>");
    QHash<qlonglong, QImage> images;  // loaded once per image row
    const int n = std::min<int>(static_cast<int>(defects.size()), std::max(0, options.maxDefects));
    for (int i = 0; i < n; ++i) {
      const core::DefectRow& d = *defects[static_cast<size_t>(i)];
      QString cropCell = tr("no image").toHtmlEscaped();
      for (const auto& img : run.images) {
        if (img.id != d.imageId) continue;
        if (!images.contains(img.id))
          images.insert(img.id, QImage(QString::fromStdString(store.imagePath(img))));
        const QImage crop = cropOf(images.value(img.id), d.defect, options.cropMarginPx, options.cropSizePx);
        if (crop.isNull()) {
          cropCell = tr("image not available").toHtmlEscaped();
        } else {
          const QString url = QStringLiteral("specscan:crop%1").arg(d.id);
          doc.addResource(QTextDocument::ImageResource, QUrl(url), crop);
          cropCell = QStringLiteral("<img src=\"%1\" width=\"%2\">").arg(url).arg(crop.width());
        }
      }
      QString position = QStringLiteral("-");
      if (d.defect.hasPosition)
        position = tr("%1, %2, %3")
                       .arg(d.defect.position.x() * 1e3, 0, 'f', 1)
                       .arg(d.defect.position.y() * 1e3, 0, 'f', 1)
                       .arg(d.defect.position.z() * 1e3, 0, 'f', 1);
      QString decision = tr("open").toHtmlEscaped();
      QString reviewers;
      auto history = store.reviewsOf(d.id);
      if (!history) return history.error();
      if (!history->empty()) {
        const core::ReviewRow& last = history->back();
        decision = q(core::reviewDecisionName(last.review.decision));
        if (!last.review.reasonCode.empty())
          decision += QStringLiteral(" (%1)").arg(q(last.review.reasonCode));
        if (!last.review.comment.empty())
          decision += QStringLiteral("<br><i>%1</i>").arg(q(last.review.comment));
        for (const auto& r : *history)
          reviewers +=
              tr("%1: %2<br>%3 UTC")
                  .arg(q(r.review.user), q(core::reviewDecisionName(r.review.decision)), q(r.timeUtc)) +
              QStringLiteral("<br>");
      }
      const QString what = tr("%1, %2 mm, score %3<br>patch %4, position %5 mm")
                               .arg(q(d.defect.defectClass))
                               .arg(d.defect.sizeMm, 0, 'f', 2)
                               .arg(d.defect.score, 0, 'f', 2)
                               .arg(d.patchIndex)
                               .arg(position);
      h += QStringLiteral(
               "<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td>"
               "<td style=\"font-size: 7pt;\">%6</td></tr>")
               .arg(i + 1)
               .arg(cropCell, what, q(core::verdictName(d.defect.autoVerdict)), decision, reviewers);
    }
    h += QStringLiteral("</table>");
    if (n < static_cast<int>(defects.size()))
      h += QStringLiteral("<p>%1</p>")
               .arg(tr("%1 further defects are not listed.")
                        .arg(static_cast<int>(defects.size()) - n)
                        .toHtmlEscaped());
  }
  h += QStringLiteral("<p style=\"font-size: 7pt;\">%1</p>")
           .arg(tr("Written %1 UTC by %2.").arg(q(core::utcNowIso()), q(core::buildDescription())));
  h += QStringLiteral("</body></html>");
  doc.setHtml(h);

  QSaveFile file(pdfPath);
  if (!file.open(QIODevice::WriteOnly))
    return core::makeError(core::ErrorCode::kIoError, "cannot write the report " + pdfPath.toStdString() +
                                                          ": " + file.errorString().toStdString());
  {
    QPdfWriter pdf(&file);
    pdf.setResolution(300);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    pdf.setTitle(tr("Inspection report %1").arg(QString::fromStdString(s.part.serialNumber)));
    pdf.setCreator(QStringLiteral("SpecScan %1").arg(QString::fromLatin1(core::versionString())));
    doc.print(&pdf);
  }
  if (!file.commit())
    return core::makeError(core::ErrorCode::kIoError, "cannot write the report " + pdfPath.toStdString() +
                                                          ": " + file.errorString().toStdString());
  return {};
}

}  // namespace ui
}  // namespace specscan
