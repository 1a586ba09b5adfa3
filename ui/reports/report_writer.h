// The PDF inspection report of one part (one run): identity of part, recipe (id, version, content hash) and
// software, device serials, the 3D snapshot with numbered defect markers, and a table of every defect with
// its crop from the stored image, its class / size / score, the automatic verdict and the review decisions
// with reviewer and time. Rendered with QTextDocument into a QPdfWriter (A4, 300 dpi), so it works headless
// (QGuiApplication with QT_QPA_PLATFORM=offscreen); no widgets.
#pragma once

#include <QCoreApplication>
#include <QHash>
#include <QImage>
#include <QPointF>
#include <QString>

#include <string>

#include "core/common/result.h"
#include "core/records/record_store.h"

namespace specscan {
namespace ui {

/// What the caller adds to the records.
struct ReportOptions {
  /// The 3D view of the part as the GUI renders it (any size; scaled to the page width). Null = no snapshot
  /// section.
  QImage snapshot;
  /// Defect markers: DefectRow::id -> pixel position in `snapshot` (the GUI projects the defect positions
  /// with its camera). Defects without an entry get no marker; markers are numbered like the table rows.
  QHash<qlonglong, QPointF> markers;
  int cropMarginPx = 12;  ///< image pixels added around a defect's box for its crop
  int cropSizePx = 110;   ///< crops are scaled to fit this square (report pixels at 300 dpi: ~9 mm)
  int maxDefects = 500;   ///< table rows at most (the rest are counted in a note)
};

/// Writes reports. Stateless; may be used from any thread that has a QGuiApplication (fonts).
class ReportWriter {
  Q_DECLARE_TR_FUNCTIONS(specscan::ui::ReportWriter)

 public:
  /// Reads the run (loadRun, reviewsOf) and writes `pdfPath` atomically (QSaveFile). Errors: those of the
  /// store (kNotFound for an unknown run), kIoError naming the path when the file cannot be written,
  /// kInvalidArgument for an empty path. A stored image that is missing or unreadable does not fail the
  /// report: its crops say "image not available".
  static core::Result<void> write(core::RecordStore& store, const std::string& resultId,
                                  const QString& pdfPath, const ReportOptions& options = {});
};

}  // namespace ui
}  // namespace specscan
