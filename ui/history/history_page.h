// The History page of the operator GUI: browse recorded runs by date, serial, lot, part number, recipe,
// verdict and state; reopen a run read-only; write the PDF report of a run; export the shown runs or their
// defects as CSV or JSON. Built on core::RecordStore::listRuns(), core/records/export.h and
// ui::ReportWriter; every database read and file write runs on a worker thread (QtConcurrent).
#pragma once

#include <QDate>
#include <QDateTime>
#include <QImage>
#include <QString>
#include <QWidget>
#include <functional>
#include <memory>
#include <vector>

#include "core/records/record_store.h"
#include "ui/common/local_time.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableView;
class QToolButton;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

template <typename Receiver>
class PostChannel;
class RunTableModel;

/// A local date-time as the UTC ISO 8601 text the records store uses ("2026-12-13T03:30:57.123Z").
QString utcIsoFromLocal(const QDateTime& local);
/// Inclusive UTC bounds of whole local days: `from` at 00:00:00.000 and `to` at 23:59:59.999 local time.
/// A null date gives an empty (open) bound.
QString utcIsoDayStart(const QDate& from);
QString utcIsoDayEnd(const QDate& to);

/// What an export writes.
enum class ExportKind { kRuns, kDefects };
/// The file format of an export.
enum class ExportFormat { kCsv, kJson };

/// The History page. The table shows the runs of the current filter, newest first: creation time (local),
/// serial, lot, part number, recipe id@version, state, verdict (the final one; "reviewed" marks a reviewed
/// verdict, fail is also coloured), defects, cycle time and whether the cell was simulated.
/// Double-click or Open emits runOpenRequested(id, true). GUI thread only; the store is used on workers
/// (RecordStore serialises calls, so it may be shared with a scan in progress).
class HistoryPage : public QWidget {
  Q_OBJECT

 public:
  explicit HistoryPage(QWidget* parent = nullptr);
  ~HistoryPage() override;

  /// The records database to browse (null: none; the table empties). Does not refresh by itself.
  void setStore(std::shared_ptr<core::RecordStore> store);
  std::shared_ptr<core::RecordStore> store() const { return store_; }

  /// Reads the runs of currentFilter() on a worker; ends in refreshed(rows) or refreshFailed(message).
  /// A refresh started while one is running supersedes it (the older result is dropped).
  void refresh();
  /// Sets the filter widgets from `filter` (exact fromUtc / toUtc bounds are kept until the user edits the
  /// dates; `limit` is kept) and refreshes.
  void setFilter(const core::RunFilter& filter);
  /// Whole local days as bounds (null date = open), as the date fields do; refreshes.
  void setDateRange(const QDate& from, const QDate& to);
  /// The filter the widgets describe now.
  core::RunFilter currentFilter() const;
  /// The filter of the rows shown (the last successful refresh).
  const core::RunFilter& shownFilter() const { return shownFilter_; }

  /// Rows shown and their runs (newest first).
  int rowCount() const;
  const core::RunSummary* runAt(int row) const;
  /// The display text of a cell (row, column), as the table shows it.
  QString cellText(int row, int column) const;
  QTableView* table() const { return table_; }
  /// The selected run's result id; empty when none.
  QString selectedResultId() const;
  /// Selects the run with that id (no-op when it is not shown). Returns whether it was found.
  bool selectResultId(const QString& resultId);

  /// Emits runOpenRequested(selected id, true) when a run is selected.
  void openSelected();

  /// Writes the PDF report of `resultId` to `pdfPath` on a worker (ReportWriter::write, with the snapshot
  /// provider's image when set); ends in reportFinished(path) or reportFailed(message). Returns false (and
  /// emits reportFailed) when there is no store or no id.
  bool writeReport(const QString& resultId, const QString& pdfPath);
  /// When set, the report button writes there instead of asking with a file dialog (tests, scripts).
  void setReportPath(const QString& pdfPath) { reportPath_ = pdfPath; }
  /// Optional: called on the GUI thread before a report is written; the image is the report's 3D snapshot.
  void setReportSnapshotProvider(std::function<QImage()> provider) {
    snapshotProvider_ = std::move(provider);
  }

  /// Exports the runs (or their defects) of shownFilter() to `path` on a worker, written atomically
  /// (QSaveFile: a failure leaves no partial file); ends in exportFinished(path) or exportFailed(message).
  bool exportTo(const QString& path, ExportKind kind, ExportFormat format);
  /// When set, the export actions write there instead of asking with a file dialog.
  void setExportPath(const QString& path) { exportPath_ = path; }

  /// Workers still running (refresh, report, export).
  int jobsRunning() const { return jobsRunning_; }
  /// The text of the message line under the table (last outcome).
  QString messageText() const;

 signals:
  void runOpenRequested(const QString& resultId, bool readOnly = true);
  void refreshed(int rows);
  /// message: translated sentence plus the technical details.
  void refreshFailed(const QString& message);
  void exportFinished(const QString& path);
  void exportFailed(const QString& message);
  void reportFinished(const QString& path);
  void reportFailed(const QString& message);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void buildUi();
  void retranslateUi();
  void updateButtons();
  void onReportClicked();
  void onExportRequested(ExportKind kind, ExportFormat format);
  void jobStarted();
  void jobEnded();
  void showMessage(const QString& text, bool error);
  void applyRuns(const core::RunFilter& filter, std::vector<core::RunSummary> runs);

  std::shared_ptr<core::RecordStore> store_;
  std::shared_ptr<PostChannel<HistoryPage>> channel_;
  RunTableModel* model_ = nullptr;
  core::RunFilter shownFilter_;
  QString fromUtcOverride_, toUtcOverride_;
  int limit_ = 0;
  quint64 generation_ = 0;
  int jobsRunning_ = 0;
  bool settingFilter_ = false;
  QString reportPath_, exportPath_;
  std::function<QImage()> snapshotProvider_;

  QCheckBox* fromCheck_ = nullptr;
  QCheckBox* toCheck_ = nullptr;
  QDateEdit* fromEdit_ = nullptr;
  QDateEdit* toEdit_ = nullptr;
  QLabel* serialLabel_ = nullptr;
  QLabel* lotLabel_ = nullptr;
  QLabel* partLabel_ = nullptr;
  QLabel* recipeLabel_ = nullptr;
  QLabel* verdictLabel_ = nullptr;
  QLabel* stateLabel_ = nullptr;
  QLineEdit* serialEdit_ = nullptr;
  QLineEdit* lotEdit_ = nullptr;
  QLineEdit* partEdit_ = nullptr;
  QLineEdit* recipeEdit_ = nullptr;
  QComboBox* verdictCombo_ = nullptr;
  QComboBox* stateCombo_ = nullptr;
  QCheckBox* interruptedCheck_ = nullptr;
  QPushButton* refreshButton_ = nullptr;
  QTableView* table_ = nullptr;
  QPushButton* openButton_ = nullptr;
  QPushButton* reportButton_ = nullptr;
  QToolButton* exportButton_ = nullptr;
  QAction* exportRunsCsv_ = nullptr;
  QAction* exportRunsJson_ = nullptr;
  QAction* exportDefectsCsv_ = nullptr;
  QAction* exportDefectsJson_ = nullptr;
  QProgressBar* busy_ = nullptr;
  QLabel* countLabel_ = nullptr;
  QLabel* message_ = nullptr;
};

}  // namespace ui
}  // namespace specscan
