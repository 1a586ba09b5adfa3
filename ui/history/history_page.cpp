#include "ui/history/history_page.h"

#include <QAbstractTableModel>
#include <QAction>
#include <QBrush>
#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QDateEdit>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFont>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <utility>

#include "core/planning/plan_export.h"
#include "core/records/export.h"
#include "ui/common/post_channel.h"
#include "ui/main/error_text.h"
#include "ui/reports/report_writer.h"

namespace specscan {
namespace ui {

namespace {

constexpr const char* kIsoFormat = "yyyy-MM-ddTHH:mm:ss.zzz";

enum Column {
  kColCreated,
  kColSerial,
  kColLot,
  kColPart,
  kColRecipe,
  kColState,
  kColVerdict,
  kColDefects,
  kColCycle,
  kColSimulated,
  kColumnCount
};

QString fromStd(const std::string& s) {
  return QString::fromStdString(s);
}

QString verdictText(core::Verdict v) {
  switch (v) {
    case core::Verdict::kPass:
      return HistoryPage::tr("Pass");
    case core::Verdict::kFail:
      return HistoryPage::tr("FAIL");
    case core::Verdict::kUndecided:
      break;
  }
  return HistoryPage::tr("Undecided");
}

QString stateText(const core::RunSummary& run) {
  if (run.interrupted) return HistoryPage::tr("Interrupted");
  switch (run.state) {
    case core::RunState::kProcessing:
      return HistoryPage::tr("Processing");
    case core::RunState::kCompleted:
      return HistoryPage::tr("Completed");
    case core::RunState::kAborted:
      return HistoryPage::tr("Aborted");
    case core::RunState::kFailed:
      return HistoryPage::tr("Failed");
  }
  return fromStd(run.displayState());
}

/// The error of a worker as one line for the message area: translated kind, then the technical details.
QString describe(const QString& what, const core::Error& error) {
  return HistoryPage::tr("%1: %2 (%3)").arg(what, errorCodeText(error.code), errorDetails(error));
}

}  // namespace

// ---- the table model ----

/// Runs as table rows; the run list is replaced as a whole on every refresh. GUI thread only.
class RunTableModel : public QAbstractTableModel {
 public:
  explicit RunTableModel(QObject* parent) : QAbstractTableModel(parent) {}

  void setRuns(std::vector<core::RunSummary> runs) {
    beginResetModel();
    runs_ = std::move(runs);
    endResetModel();
  }
  const std::vector<core::RunSummary>& runs() const { return runs_; }
  void retranslate() {
    if (!runs_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
    emit headerDataChanged(Qt::Horizontal, 0, kColumnCount - 1);
  }

  int rowCount(const QModelIndex& parent = {}) const override {
    return parent.isValid() ? 0 : static_cast<int>(runs_.size());
  }
  int columnCount(const QModelIndex& parent = {}) const override {
    return parent.isValid() ? 0 : kColumnCount;
  }

  QVariant headerData(int section, Qt::Orientation orientation, int role) const override {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
      case kColCreated:
        return HistoryPage::tr("Created");
      case kColSerial:
        return HistoryPage::tr("Serial");
      case kColLot:
        return HistoryPage::tr("Lot");
      case kColPart:
        return HistoryPage::tr("Part number");
      case kColRecipe:
        return HistoryPage::tr("Recipe");
      case kColState:
        return HistoryPage::tr("State");
      case kColVerdict:
        return HistoryPage::tr("Verdict");
      case kColDefects:
        return HistoryPage::tr("Defects");
      case kColCycle:
        return HistoryPage::tr("Cycle time");
      case kColSimulated:
        return HistoryPage::tr("Cell");
      default:
        return {};
    }
  }

  QString text(int row, int column) const {
    if (row < 0 || row >= rowCount()) return {};
    const core::RunSummary& run = runs_[static_cast<size_t>(row)];
    const QLocale locale;
    switch (column) {
      case kColCreated: {
        const QDateTime t = localFromUtcIso(run.creationTimeUtc);
        return t.isValid() ? locale.toString(t, QLocale::ShortFormat) : fromStd(run.creationTimeUtc);
      }
      case kColSerial:
        return fromStd(run.part.serialNumber);
      case kColLot:
        return fromStd(run.part.lotNumber);
      case kColPart:
        return fromStd(run.part.productId);
      case kColRecipe:
        return HistoryPage::tr("%1@%2").arg(fromStd(run.recipeId)).arg(locale.toString(run.recipeVersion));
      case kColState:
        return stateText(run);
      case kColVerdict:
        return run.reviewedVerdict ? HistoryPage::tr("%1 (reviewed)").arg(verdictText(run.finalVerdict()))
                                   : verdictText(run.finalVerdict());
      case kColDefects:
        return locale.toString(run.defectCount);
      case kColCycle:
        if (run.state != core::RunState::kCompleted && run.cycleTimeS <= 0.0) return HistoryPage::tr("–");
        return HistoryPage::tr("%1 s").arg(locale.toString(run.cycleTimeS, 'f', 1));
      case kColSimulated:
        return run.simulated ? HistoryPage::tr("SIMULATED") : HistoryPage::tr("Real");
      default:
        return {};
    }
  }

  QVariant data(const QModelIndex& index, int role) const override {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const core::RunSummary& run = runs_[static_cast<size_t>(index.row())];
    const int column = index.column();
    switch (role) {
      case Qt::DisplayRole:
        return text(index.row(), column);
      case Qt::TextAlignmentRole:
        if (column == kColDefects || column == kColCycle)
          return QVariant(static_cast<int>(Qt::AlignRight | Qt::AlignVCenter));
        return {};
      case Qt::ForegroundRole:
        if (column == kColVerdict && run.finalVerdict() == core::Verdict::kFail)
          return QBrush(QColor(160, 0, 0));
        if (column == kColState && (run.interrupted || run.state == core::RunState::kFailed ||
                                    run.state == core::RunState::kAborted))
          return QBrush(QColor(150, 80, 0));
        if (column == kColSimulated && run.simulated) return QBrush(QColor(0, 70, 150));
        return {};
      case Qt::BackgroundRole:
        if (column == kColVerdict && run.finalVerdict() == core::Verdict::kFail)
          return QBrush(QColor(255, 220, 220));
        return {};
      case Qt::FontRole:
        if ((column == kColVerdict && run.finalVerdict() == core::Verdict::kFail) ||
            (column == kColSimulated && run.simulated)) {
          QFont f;
          f.setBold(true);
          return f;
        }
        return {};
      case Qt::ToolTipRole: {
        QString tip = HistoryPage::tr("Result id: %1").arg(fromStd(run.resultId));
        if (run.reviewedVerdict)
          tip += QLatin1Char('\n') +
                 HistoryPage::tr("Reviewed by %1 at %2; automatic verdict: %3")
                     .arg(fromStd(run.reviewUser),
                          QLocale().toString(localFromUtcIso(run.reviewTimeUtc), QLocale::ShortFormat),
                          verdictText(run.verdict));
        if (run.partial) tip += QLatin1Char('\n') + HistoryPage::tr("Partial: not every patch was scanned");
        if (run.simulated) tip += QLatin1Char('\n') + HistoryPage::tr("Recorded on the simulated cell");
        return tip;
      }
      case Qt::UserRole:
        return fromStd(run.resultId);
      default:
        return {};
    }
  }

 private:
  std::vector<core::RunSummary> runs_;
};

// ---- time helpers ----

QString utcIsoFromLocal(const QDateTime& local) {
  if (!local.isValid()) return {};
  return local.toUTC().toString(QLatin1String(kIsoFormat)) + QLatin1Char('Z');
}

QString utcIsoDayStart(const QDate& from) {
  return from.isNull() ? QString() : utcIsoFromLocal(QDateTime(from, QTime(0, 0, 0, 0), Qt::LocalTime));
}

QString utcIsoDayEnd(const QDate& to) {
  return to.isNull() ? QString() : utcIsoFromLocal(QDateTime(to, QTime(23, 59, 59, 999), Qt::LocalTime));
}

// ---- the page ----

HistoryPage::HistoryPage(QWidget* parent)
    : QWidget(parent), channel_(std::make_shared<PostChannel<HistoryPage>>(this)) {
  buildUi();
  retranslateUi();
  updateButtons();
}

HistoryPage::~HistoryPage() {
  channel_->detach();
}

void HistoryPage::buildUi() {
  fromCheck_ = new QCheckBox(this);
  toCheck_ = new QCheckBox(this);
  fromEdit_ = new QDateEdit(QDate::currentDate().addDays(-30), this);
  toEdit_ = new QDateEdit(QDate::currentDate(), this);
  for (QDateEdit* e : {fromEdit_, toEdit_}) {
    e->setCalendarPopup(true);
    e->setEnabled(false);
    // Four-digit years: "12/13/26" is ambiguous on a print-out of the filter.
    QString format = QLocale().dateFormat(QLocale::ShortFormat);
    if (!format.contains(QLatin1String("yyyy"))) format.replace(QLatin1String("yy"), QLatin1String("yyyy"));
    e->setDisplayFormat(format);
  }
  serialLabel_ = new QLabel(this);
  lotLabel_ = new QLabel(this);
  partLabel_ = new QLabel(this);
  recipeLabel_ = new QLabel(this);
  verdictLabel_ = new QLabel(this);
  stateLabel_ = new QLabel(this);
  serialEdit_ = new QLineEdit(this);
  lotEdit_ = new QLineEdit(this);
  partEdit_ = new QLineEdit(this);
  recipeEdit_ = new QLineEdit(this);
  for (QLineEdit* e : {serialEdit_, lotEdit_, partEdit_, recipeEdit_}) e->setClearButtonEnabled(true);
  verdictCombo_ = new QComboBox(this);
  stateCombo_ = new QComboBox(this);
  for (int i = 0; i < 4; ++i) verdictCombo_->addItem(QString());
  for (int i = 0; i < 5; ++i) stateCombo_->addItem(QString());
  interruptedCheck_ = new QCheckBox(this);
  refreshButton_ = new QPushButton(this);
  serialLabel_->setBuddy(serialEdit_);
  lotLabel_->setBuddy(lotEdit_);
  partLabel_->setBuddy(partEdit_);
  recipeLabel_->setBuddy(recipeEdit_);
  verdictLabel_->setBuddy(verdictCombo_);
  stateLabel_->setBuddy(stateCombo_);

  auto* filters = new QGridLayout;
  filters->addWidget(fromCheck_, 0, 0);
  filters->addWidget(fromEdit_, 0, 1);
  filters->addWidget(serialLabel_, 0, 2);
  filters->addWidget(serialEdit_, 0, 3);
  filters->addWidget(lotLabel_, 0, 4);
  filters->addWidget(lotEdit_, 0, 5);
  filters->addWidget(verdictLabel_, 0, 6);
  filters->addWidget(verdictCombo_, 0, 7);
  filters->addWidget(refreshButton_, 0, 8);
  filters->addWidget(toCheck_, 1, 0);
  filters->addWidget(toEdit_, 1, 1);
  filters->addWidget(partLabel_, 1, 2);
  filters->addWidget(partEdit_, 1, 3);
  filters->addWidget(recipeLabel_, 1, 4);
  filters->addWidget(recipeEdit_, 1, 5);
  filters->addWidget(stateLabel_, 1, 6);
  filters->addWidget(stateCombo_, 1, 7);
  filters->addWidget(interruptedCheck_, 1, 8);
  filters->setColumnStretch(3, 1);
  filters->setColumnStretch(5, 1);

  model_ = new RunTableModel(this);
  table_ = new QTableView(this);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->setSortingEnabled(false);  // the store's order: newest first
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);

  openButton_ = new QPushButton(this);
  reportButton_ = new QPushButton(this);
  exportButton_ = new QToolButton(this);
  exportButton_->setPopupMode(QToolButton::InstantPopup);
  auto* menu = new QMenu(exportButton_);
  exportRunsCsv_ = menu->addAction(QString());
  exportRunsJson_ = menu->addAction(QString());
  menu->addSeparator();
  exportDefectsCsv_ = menu->addAction(QString());
  exportDefectsJson_ = menu->addAction(QString());
  exportButton_->setMenu(menu);
  busy_ = new QProgressBar(this);
  busy_->setRange(0, 0);
  busy_->setMaximumWidth(160);
  busy_->setVisible(false);
  countLabel_ = new QLabel(this);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* actions = new QHBoxLayout;
  actions->addWidget(openButton_);
  actions->addWidget(reportButton_);
  actions->addWidget(exportButton_);
  actions->addWidget(busy_);
  actions->addStretch(1);
  actions->addWidget(countLabel_);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(filters);
  layout->addWidget(table_, 1);
  layout->addLayout(actions);
  layout->addWidget(message_);

  auto datesEdited = [this] {
    if (settingFilter_) return;
    fromUtcOverride_.clear();
    toUtcOverride_.clear();
    fromEdit_->setEnabled(fromCheck_->isChecked());
    toEdit_->setEnabled(toCheck_->isChecked());
    refresh();
  };
  connect(fromCheck_, &QCheckBox::toggled, this, datesEdited);
  connect(toCheck_, &QCheckBox::toggled, this, datesEdited);
  connect(fromEdit_, &QDateEdit::dateChanged, this, datesEdited);
  connect(toEdit_, &QDateEdit::dateChanged, this, datesEdited);
  auto edited = [this] {
    if (!settingFilter_) refresh();
  };
  for (QLineEdit* e : {serialEdit_, lotEdit_, partEdit_, recipeEdit_})
    connect(e, &QLineEdit::editingFinished, this, edited);
  connect(verdictCombo_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, edited);
  connect(stateCombo_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, edited);
  connect(interruptedCheck_, &QCheckBox::toggled, this, edited);
  connect(refreshButton_, &QPushButton::clicked, this, &HistoryPage::refresh);
  connect(openButton_, &QPushButton::clicked, this, &HistoryPage::openSelected);
  connect(table_, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
    const QString id = index.data(Qt::UserRole).toString();
    if (!id.isEmpty()) emit runOpenRequested(id, true);
  });
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          &HistoryPage::updateButtons);
  connect(reportButton_, &QPushButton::clicked, this, &HistoryPage::onReportClicked);
  connect(exportRunsCsv_, &QAction::triggered, this,
          [this] { onExportRequested(ExportKind::kRuns, ExportFormat::kCsv); });
  connect(exportRunsJson_, &QAction::triggered, this,
          [this] { onExportRequested(ExportKind::kRuns, ExportFormat::kJson); });
  connect(exportDefectsCsv_, &QAction::triggered, this,
          [this] { onExportRequested(ExportKind::kDefects, ExportFormat::kCsv); });
  connect(exportDefectsJson_, &QAction::triggered, this,
          [this] { onExportRequested(ExportKind::kDefects, ExportFormat::kJson); });
}

void HistoryPage::retranslateUi() {
  fromCheck_->setText(tr("From"));
  toCheck_->setText(tr("To"));
  fromCheck_->setToolTip(tr("Only runs created on or after this local date"));
  toCheck_->setToolTip(tr("Only runs created on or before this local date"));
  serialLabel_->setText(tr("&Serial"));
  lotLabel_->setText(tr("&Lot"));
  partLabel_->setText(tr("&Part number"));
  recipeLabel_->setText(tr("&Recipe"));
  verdictLabel_->setText(tr("&Verdict"));
  stateLabel_->setText(tr("S&tate"));
  for (QLineEdit* e : {serialEdit_, lotEdit_, partEdit_, recipeEdit_}) e->setPlaceholderText(tr("any"));
  serialEdit_->setToolTip(tr("Exact serial number"));
  lotEdit_->setToolTip(tr("Exact lot number"));
  partEdit_->setToolTip(tr("Exact part number (product id)"));
  recipeEdit_->setToolTip(tr("Exact recipe id (the part number the recipe is for)"));
  verdictCombo_->setItemText(0, tr("Any"));
  verdictCombo_->setItemText(1, tr("Pass"));
  verdictCombo_->setItemText(2, tr("Fail"));
  verdictCombo_->setItemText(3, tr("Undecided"));
  verdictCombo_->setToolTip(tr("The verdict that counts: the reviewed one, else the automatic one"));
  stateCombo_->setItemText(0, tr("Any"));
  stateCombo_->setItemText(1, tr("Processing"));
  stateCombo_->setItemText(2, tr("Completed"));
  stateCombo_->setItemText(3, tr("Aborted"));
  stateCombo_->setItemText(4, tr("Failed"));
  interruptedCheck_->setText(tr("Interrupted only"));
  refreshButton_->setText(tr("Refresh"));
  openButton_->setText(tr("&Open (read-only)"));
  openButton_->setToolTip(tr("Reopen the selected run for viewing; nothing can be changed"));
  reportButton_->setText(tr("PDF &report…"));
  reportButton_->setToolTip(tr("Write the inspection report of the selected run as PDF"));
  exportButton_->setText(tr("&Export"));
  exportButton_->setToolTip(tr("Export the runs shown, or their defects, for spreadsheets and MES imports"));
  exportRunsCsv_->setText(tr("Runs as CSV…"));
  exportRunsJson_->setText(tr("Runs as JSON…"));
  exportDefectsCsv_->setText(tr("Defects as CSV…"));
  exportDefectsJson_->setText(tr("Defects as JSON…"));
  countLabel_->setText(tr("%n run(s)", nullptr, model_->rowCount()));
  model_->retranslate();
}

void HistoryPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void HistoryPage::setStore(std::shared_ptr<core::RecordStore> store) {
  store_ = std::move(store);
  ++generation_;  // results of the previous store are dropped
  model_->setRuns({});
  countLabel_->setText(tr("%n run(s)", nullptr, 0));
  updateButtons();
}

core::RunFilter HistoryPage::currentFilter() const {
  core::RunFilter f;
  f.serialNumber = serialEdit_->text().trimmed().toStdString();
  f.lotNumber = lotEdit_->text().trimmed().toStdString();
  f.productId = partEdit_->text().trimmed().toStdString();
  f.recipeId = recipeEdit_->text().trimmed().toStdString();
  if (fromCheck_->isChecked())
    f.fromUtc =
        (fromUtcOverride_.isEmpty() ? utcIsoDayStart(fromEdit_->date()) : fromUtcOverride_).toStdString();
  if (toCheck_->isChecked())
    f.toUtc = (toUtcOverride_.isEmpty() ? utcIsoDayEnd(toEdit_->date()) : toUtcOverride_).toStdString();
  switch (verdictCombo_->currentIndex()) {
    case 1:
      f.verdict = core::Verdict::kPass;
      break;
    case 2:
      f.verdict = core::Verdict::kFail;
      break;
    case 3:
      f.verdict = core::Verdict::kUndecided;
      break;
    default:
      break;
  }
  switch (stateCombo_->currentIndex()) {
    case 1:
      f.state = core::RunState::kProcessing;
      break;
    case 2:
      f.state = core::RunState::kCompleted;
      break;
    case 3:
      f.state = core::RunState::kAborted;
      break;
    case 4:
      f.state = core::RunState::kFailed;
      break;
    default:
      break;
  }
  f.onlyInterrupted = interruptedCheck_->isChecked();
  f.limit = limit_;
  return f;
}

void HistoryPage::setFilter(const core::RunFilter& filter) {
  settingFilter_ = true;
  serialEdit_->setText(fromStd(filter.serialNumber));
  lotEdit_->setText(fromStd(filter.lotNumber));
  partEdit_->setText(fromStd(filter.productId));
  recipeEdit_->setText(fromStd(filter.recipeId));
  int v = 0;
  if (filter.verdict)
    v = *filter.verdict == core::Verdict::kPass ? 1 : *filter.verdict == core::Verdict::kFail ? 2 : 3;
  verdictCombo_->setCurrentIndex(v);
  int s = 0;
  if (filter.state) {
    switch (*filter.state) {
      case core::RunState::kProcessing:
        s = 1;
        break;
      case core::RunState::kCompleted:
        s = 2;
        break;
      case core::RunState::kAborted:
        s = 3;
        break;
      case core::RunState::kFailed:
        s = 4;
        break;
    }
  }
  stateCombo_->setCurrentIndex(s);
  interruptedCheck_->setChecked(filter.onlyInterrupted);
  fromUtcOverride_ = fromStd(filter.fromUtc);
  toUtcOverride_ = fromStd(filter.toUtc);
  fromCheck_->setChecked(!filter.fromUtc.empty());
  toCheck_->setChecked(!filter.toUtc.empty());
  fromEdit_->setEnabled(fromCheck_->isChecked());
  toEdit_->setEnabled(toCheck_->isChecked());
  if (const QDateTime t = localFromUtcIso(filter.fromUtc); t.isValid()) fromEdit_->setDate(t.date());
  if (const QDateTime t = localFromUtcIso(filter.toUtc); t.isValid()) toEdit_->setDate(t.date());
  limit_ = filter.limit;
  settingFilter_ = false;
  refresh();
}

void HistoryPage::setDateRange(const QDate& from, const QDate& to) {
  settingFilter_ = true;
  fromUtcOverride_.clear();
  toUtcOverride_.clear();
  fromCheck_->setChecked(from.isValid());
  toCheck_->setChecked(to.isValid());
  if (from.isValid()) fromEdit_->setDate(from);
  if (to.isValid()) toEdit_->setDate(to);
  fromEdit_->setEnabled(from.isValid());
  toEdit_->setEnabled(to.isValid());
  settingFilter_ = false;
  refresh();
}

void HistoryPage::refresh() {
  const quint64 generation = ++generation_;
  if (!store_) {
    model_->setRuns({});
    countLabel_->setText(tr("%n run(s)", nullptr, 0));
    showMessage(tr("No records database is open."), true);
    updateButtons();
    emit refreshFailed(message_->text());
    return;
  }
  const core::RunFilter filter = currentFilter();
  auto store = store_;
  auto channel = channel_;
  jobStarted();
  (void)QtConcurrent::run([store, channel, filter, generation] {
    auto runs = store->listRuns(filter);
    channel->post([generation, filter, runs = std::move(runs)](HistoryPage* page) mutable {
      page->jobEnded();
      if (generation != page->generation_) return;  // superseded by a newer refresh or another store
      if (!runs) {
        const QString text = describe(tr("Could not read the runs"), runs.error());
        page->showMessage(text, true);
        emit page->refreshFailed(text);
        return;
      }
      page->applyRuns(filter, std::move(*runs));
    });
  });
}

void HistoryPage::applyRuns(const core::RunFilter& filter, std::vector<core::RunSummary> runs) {
  const QString selected = selectedResultId();
  shownFilter_ = filter;
  model_->setRuns(std::move(runs));
  const int rows = model_->rowCount();
  countLabel_->setText(tr("%n run(s)", nullptr, rows));
  table_->resizeColumnsToContents();
  if (!selected.isEmpty()) selectResultId(selected);
  updateButtons();
  emit refreshed(rows);
}

int HistoryPage::rowCount() const {
  return model_->rowCount();
}

const core::RunSummary* HistoryPage::runAt(int row) const {
  if (row < 0 || row >= model_->rowCount()) return nullptr;
  return &model_->runs()[static_cast<size_t>(row)];
}

QString HistoryPage::cellText(int row, int column) const {
  return model_->text(row, column);
}

QString HistoryPage::selectedResultId() const {
  const QModelIndexList rows = table_->selectionModel()->selectedRows();
  if (rows.isEmpty()) return {};
  return rows.first().data(Qt::UserRole).toString();
}

bool HistoryPage::selectResultId(const QString& resultId) {
  const auto& runs = model_->runs();
  for (size_t i = 0; i < runs.size(); ++i) {
    if (fromStd(runs[i].resultId) == resultId) {
      table_->selectRow(static_cast<int>(i));
      return true;
    }
  }
  return false;
}

void HistoryPage::openSelected() {
  const QString id = selectedResultId();
  if (!id.isEmpty()) emit runOpenRequested(id, true);
}

void HistoryPage::updateButtons() {
  const bool selected = !selectedResultId().isEmpty();
  openButton_->setEnabled(selected);
  reportButton_->setEnabled(selected && store_);
  exportButton_->setEnabled(store_ != nullptr);
  refreshButton_->setEnabled(store_ != nullptr);
}

void HistoryPage::jobStarted() {
  ++jobsRunning_;
  busy_->setVisible(true);
}

void HistoryPage::jobEnded() {
  jobsRunning_ = std::max(0, jobsRunning_ - 1);
  busy_->setVisible(jobsRunning_ > 0);
}

void HistoryPage::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #a00000;") : QString());
}

QString HistoryPage::messageText() const {
  return message_->text();
}

void HistoryPage::onReportClicked() {
  const QString id = selectedResultId();
  if (id.isEmpty()) return;
  QString path = reportPath_;
  if (path.isEmpty()) {
    const core::RunSummary* run = nullptr;
    for (const auto& r : model_->runs())
      if (fromStd(r.resultId) == id) run = &r;
    const QString base = run && !run->part.serialNumber.empty() ? fromStd(run->part.serialNumber) : id;
    path = QFileDialog::getSaveFileName(this, tr("Save the PDF report"), base + QStringLiteral(".pdf"),
                                        tr("PDF documents (*.pdf)"));
    if (path.isEmpty()) return;
  }
  writeReport(id, path);
}

bool HistoryPage::writeReport(const QString& resultId, const QString& pdfPath) {
  if (!store_ || resultId.isEmpty() || pdfPath.isEmpty()) {
    const QString text = !store_              ? tr("No records database is open.")
                         : resultId.isEmpty() ? tr("Select a run first.")
                                              : tr("No file name given.");
    showMessage(text, true);
    emit reportFailed(text);
    return false;
  }
  ReportOptions options;
  if (snapshotProvider_) options.snapshot = snapshotProvider_();
  auto store = store_;
  auto channel = channel_;
  const std::string id = resultId.toStdString();
  showMessage(tr("Writing the report of %1…").arg(resultId), false);
  jobStarted();
  (void)QtConcurrent::run([store, channel, id, pdfPath, options] {
    auto result = ReportWriter::write(*store, id, pdfPath, options);
    channel->post([result = std::move(result), pdfPath](HistoryPage* page) {
      page->jobEnded();
      if (!result) {
        const QString text = describe(tr("The report was not written"), result.error());
        page->showMessage(text, true);
        emit page->reportFailed(text);
        return;
      }
      page->showMessage(tr("Report written: %1").arg(QDir::toNativeSeparators(pdfPath)), false);
      emit page->reportFinished(pdfPath);
    });
  });
  return true;
}

void HistoryPage::onExportRequested(ExportKind kind, ExportFormat format) {
  QString path = exportPath_;
  if (path.isEmpty()) {
    const bool csv = format == ExportFormat::kCsv;
    const QString name = (kind == ExportKind::kRuns ? QStringLiteral("runs") : QStringLiteral("defects")) +
                         (csv ? QStringLiteral(".csv") : QStringLiteral(".json"));
    path = QFileDialog::getSaveFileName(
        this, kind == ExportKind::kRuns ? tr("Export the runs") : tr("Export the defects"), name,
        csv ? tr("CSV files (*.csv)") : tr("JSON files (*.json)"));
    if (path.isEmpty()) return;
  }
  exportTo(path, kind, format);
}

bool HistoryPage::exportTo(const QString& path, ExportKind kind, ExportFormat format) {
  if (!store_ || path.isEmpty()) {
    const QString text = !store_ ? tr("No records database is open.") : tr("No file name given.");
    showMessage(text, true);
    emit exportFailed(text);
    return false;
  }
  auto store = store_;
  auto channel = channel_;
  const core::RunFilter filter = shownFilter_;
  showMessage(tr("Exporting to %1…").arg(QDir::toNativeSeparators(path)), false);
  jobStarted();
  (void)QtConcurrent::run([store, channel, filter, path, kind, format] {
    core::Result<void> result;
    if (kind == ExportKind::kRuns) {
      auto runs = store->listRuns(filter);
      if (!runs) {
        result = runs.error();
      } else {
        const std::string text =
            format == ExportFormat::kCsv ? core::runsToCsv(*runs) : core::runsToJson(*runs);
        result = core::writeFileAtomically(path.toStdString(), text);
      }
    } else {
      auto defects = core::collectDefects(*store, filter);
      if (!defects) {
        result = defects.error();
      } else {
        const std::string text =
            format == ExportFormat::kCsv ? core::defectsToCsv(*defects) : core::defectsToJson(*defects);
        result = core::writeFileAtomically(path.toStdString(), text);
      }
    }
    channel->post([result = std::move(result), path](HistoryPage* page) {
      page->jobEnded();
      if (!result) {
        const QString text = describe(tr("The export was not written"), result.error());
        page->showMessage(text, true);
        emit page->exportFailed(text);
        return;
      }
      page->showMessage(tr("Exported: %1").arg(QDir::toNativeSeparators(path)), false);
      emit page->exportFinished(path);
    });
  });
  return true;
}

}  // namespace ui
}  // namespace specscan
