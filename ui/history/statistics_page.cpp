#include "ui/history/statistics_page.h"

#include <QCheckBox>
#include <QDateTimeEdit>
#include <QEvent>
#include <QFont>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <utility>

#include "ui/common/post_channel.h"
#include "ui/history/history_page.h"
#include "ui/main/error_text.h"

QT_CHARTS_USE_NAMESPACE

namespace specscan {
namespace ui {

namespace {

const char* const kKpiKeys[] = {"runs",       "inspected", "yield", "defects", "false_alarm_rate",
                                "cycle_mean", "cycle_p95"};
constexpr int kKpiCount = 7;

/// The yield buckets of a period: local days, or weeks when there are more than kMaxYieldBuckets days; only
/// the newest kMaxYieldBuckets are kept.
std::vector<YieldBucket> bucketsOf(const QDateTime& fromLocal, const QDateTime& toLocal) {
  std::vector<YieldBucket> out;
  if (!fromLocal.isValid() || !toLocal.isValid() || fromLocal > toLocal) return out;
  const QDate first = fromLocal.date();
  const QDate last = toLocal.date();
  const qint64 days = first.daysTo(last) + 1;
  const int step = days > StatisticsPage::kMaxYieldBuckets ? 7 : 1;
  for (QDate d = first; d <= last; d = d.addDays(step)) {
    YieldBucket b;
    b.fromLocal = std::max(QDateTime(d, QTime(0, 0), Qt::LocalTime), fromLocal);
    QDateTime end(d.addDays(step - 1), QTime(23, 59, 59, 999), Qt::LocalTime);
    b.toLocal = std::min(end, toLocal);
    out.push_back(b);
  }
  if (out.size() > static_cast<size_t>(StatisticsPage::kMaxYieldBuckets))
    out.erase(out.begin(), out.end() - StatisticsPage::kMaxYieldBuckets);
  return out;
}

/// The work of one refresh. Runs on a worker: the store serialises the calls.
core::Result<StatisticsSnapshot> compute(core::RecordStore& store, const core::RunFilter& filter) {
  StatisticsSnapshot snap;
  snap.filter = filter;
  auto stats = core::computeStatistics(store, filter);
  if (!stats) return stats.error();
  snap.stats = std::move(*stats);
  core::RunFilter all = filter;
  all.limit = 0;
  auto runs = store.listRuns(all);
  if (!runs) return runs.error();
  for (const core::RunSummary& r : *runs)
    if (r.state == core::RunState::kCompleted) snap.cycleTimesS.push_back(r.cycleTimeS);

  // The period of the yield chart: the filter's bounds, else the span of the selected runs.
  QDateTime from = localFromUtcIso(filter.fromUtc);
  QDateTime to = localFromUtcIso(filter.toUtc);
  if (!runs->empty()) {
    if (!from.isValid()) from = localFromUtcIso(runs->back().creationTimeUtc);
    if (!to.isValid()) to = localFromUtcIso(runs->front().creationTimeUtc);
  }
  snap.yieldBuckets = bucketsOf(from, to);
  for (YieldBucket& b : snap.yieldBuckets) {
    core::RunFilter f = all;
    f.fromUtc = utcIsoFromLocal(b.fromLocal).toStdString();
    f.toUtc = utcIsoFromLocal(b.toLocal).toStdString();
    auto s = core::computeStatistics(store, f);
    if (!s) return s.error();
    b.inspected = s->inspected;
    b.passed = s->passed;
    b.yield = s->yield;
  }
  return snap;
}

QString classLabel(const std::string& key) {
  if (key == "scratch") return StatisticsPage::tr("Scratch");
  if (key == "pit") return StatisticsPage::tr("Pit / dent");
  if (key == "dust") return StatisticsPage::tr("Dust");
  if (key == "other") return StatisticsPage::tr("Other");
  return QString::fromStdString(key);
}

QString regionLabel(const std::string& key) {
  // computeStatistics names regions "patch N" (the tour patch that scans the region).
  const QString k = QString::fromStdString(key);
  if (k.startsWith(QLatin1String("patch "))) {
    bool ok = false;
    const int n = k.mid(6).toInt(&ok);
    if (ok) return StatisticsPage::tr("Patch %1").arg(QLocale().toString(n));
  }
  return k;
}

QChartView* makeView(QWidget* parent) {
  auto* chart = new QChart;
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->legend()->setVisible(true);
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->setMargins(QMargins(4, 4, 4, 4));
  auto* view = new QChartView(chart, parent);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumSize(240, 250);
  return view;
}

/// An integer count axis from 0 with headroom above `maxCount` and whole-number ticks (at most 6).
void setCountRange(QValueAxis* axis, int maxCount) {
  const int wanted = std::max(1, maxCount + 1);
  int step = 1;
  while (wanted / step > 5) step = step == 1 ? 2 : step == 2 ? 5 : step * 2;
  const int top = step * ((wanted + step - 1) / step);
  axis->setRange(0, top);
  axis->setTickCount(top / step + 1);
  axis->setLabelFormat(QStringLiteral("%d"));
}

/// Empties a chart: series and axes.
void clearChart(QChart* chart) {
  chart->removeAllSeries();
  const auto axes = chart->axes();
  for (QAbstractAxis* a : axes) {
    chart->removeAxis(a);
    delete a;
  }
}

}  // namespace

struct StatisticsPage::Impl {
  std::shared_ptr<core::RecordStore> store;
  std::shared_ptr<PostChannel<StatisticsPage>> channel;
  StatisticsSnapshot snapshot;
  quint64 generation = 0;
  bool settingFilter = false;

  QCheckBox* fromCheck = nullptr;
  QCheckBox* toCheck = nullptr;
  QDateTimeEdit* fromEdit = nullptr;
  QDateTimeEdit* toEdit = nullptr;
  QPushButton* last24h = nullptr;
  QPushButton* last7d = nullptr;
  QPushButton* last30d = nullptr;
  QLabel* serialLabel = nullptr;
  QLabel* lotLabel = nullptr;
  QLabel* partLabel = nullptr;
  QLabel* recipeLabel = nullptr;
  QLineEdit* serialEdit = nullptr;
  QLineEdit* lotEdit = nullptr;
  QLineEdit* partEdit = nullptr;
  QLineEdit* recipeEdit = nullptr;
  QPushButton* refreshButton = nullptr;
  QProgressBar* busy = nullptr;
  QLabel* kpiTitle[kKpiCount] = {};
  QLabel* kpiValue[kKpiCount] = {};
  QChartView* paretoClass = nullptr;
  QChartView* paretoRegion = nullptr;
  QChartView* cycle = nullptr;
  QChartView* yield = nullptr;
  QLabel* message = nullptr;
};

StatisticsPage::StatisticsPage(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>()) {
  d_->channel = std::make_shared<PostChannel<StatisticsPage>>(this);
  Impl& d = *d_;
  d.fromCheck = new QCheckBox(this);
  d.toCheck = new QCheckBox(this);
  const QDateTime now = QDateTime::currentDateTime();
  d.fromEdit = new QDateTimeEdit(now.addDays(-7), this);
  d.toEdit = new QDateTimeEdit(now, this);
  QString format = QLocale().dateTimeFormat(QLocale::ShortFormat);
  if (!format.contains(QLatin1String("yyyy"))) format.replace(QLatin1String("yy"), QLatin1String("yyyy"));
  for (QDateTimeEdit* e : {d.fromEdit, d.toEdit}) {
    e->setCalendarPopup(true);
    e->setDisplayFormat(format);  // four-digit years
  }
  d.fromCheck->setChecked(true);
  // Open-ended by default: the statistics run up to now, including runs recorded after the page was built.
  d.toCheck->setChecked(false);
  d.toEdit->setEnabled(false);
  d.last24h = new QPushButton(this);
  d.last7d = new QPushButton(this);
  d.last30d = new QPushButton(this);
  d.serialLabel = new QLabel(this);
  d.lotLabel = new QLabel(this);
  d.partLabel = new QLabel(this);
  d.recipeLabel = new QLabel(this);
  d.serialEdit = new QLineEdit(this);
  d.lotEdit = new QLineEdit(this);
  d.partEdit = new QLineEdit(this);
  d.recipeEdit = new QLineEdit(this);
  d.serialLabel->setBuddy(d.serialEdit);
  d.lotLabel->setBuddy(d.lotEdit);
  d.partLabel->setBuddy(d.partEdit);
  d.recipeLabel->setBuddy(d.recipeEdit);
  for (QLineEdit* e : {d.serialEdit, d.lotEdit, d.partEdit, d.recipeEdit}) e->setClearButtonEnabled(true);
  d.refreshButton = new QPushButton(this);
  d.busy = new QProgressBar(this);
  d.busy->setRange(0, 0);
  d.busy->setMaximumWidth(140);
  d.busy->setVisible(false);

  auto* period = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{d.fromCheck, d.fromEdit, d.toCheck, d.toEdit, d.last24h,
                                                    d.last7d, d.last30d, d.refreshButton, d.busy})
    period->addWidget(w);
  period->addStretch(1);
  auto* parts = new QHBoxLayout;
  const std::pair<QLabel*, QLineEdit*> fields[] = {{d.serialLabel, d.serialEdit},
                                                   {d.lotLabel, d.lotEdit},
                                                   {d.partLabel, d.partEdit},
                                                   {d.recipeLabel, d.recipeEdit}};
  for (const auto& [label, edit] : fields) {
    parts->addWidget(label);
    parts->addWidget(edit, 1);
  }

  auto* kpis = new QHBoxLayout;
  QFont big = font();
  big.setPointSizeF(big.pointSizeF() * 2.0);
  big.setBold(true);
  for (int i = 0; i < kKpiCount; ++i) {
    auto* frame = new QFrame(this);
    frame->setFrameShape(QFrame::StyledPanel);
    auto* box = new QVBoxLayout(frame);
    d.kpiTitle[i] = new QLabel(frame);
    d.kpiValue[i] = new QLabel(frame);
    d.kpiValue[i]->setFont(big);
    d.kpiValue[i]->setObjectName(QLatin1String(kKpiKeys[i]));
    d.kpiValue[i]->setText(QStringLiteral("–"));
    box->addWidget(d.kpiTitle[i]);
    box->addWidget(d.kpiValue[i]);
    kpis->addWidget(frame, 1);
  }

  d.paretoClass = makeView(this);
  d.paretoRegion = makeView(this);
  d.cycle = makeView(this);
  d.yield = makeView(this);
  auto* charts = new QGridLayout;
  charts->addWidget(d.paretoClass, 0, 0);
  charts->addWidget(d.paretoRegion, 0, 1);
  charts->addWidget(d.cycle, 1, 0);
  charts->addWidget(d.yield, 1, 1);

  d.message = new QLabel(this);
  d.message->setWordWrap(true);
  d.message->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(period);
  layout->addLayout(parts);
  layout->addLayout(kpis);
  layout->addLayout(charts, 1);
  layout->addWidget(d.message);

  auto edited = [this] {
    if (d_->settingFilter) return;
    d_->fromEdit->setEnabled(d_->fromCheck->isChecked());
    d_->toEdit->setEnabled(d_->toCheck->isChecked());
    refresh();
  };
  connect(d.fromCheck, &QCheckBox::toggled, this, edited);
  connect(d.toCheck, &QCheckBox::toggled, this, edited);
  connect(d.fromEdit, &QDateTimeEdit::editingFinished, this, edited);
  connect(d.toEdit, &QDateTimeEdit::editingFinished, this, edited);
  for (QLineEdit* e : {d.serialEdit, d.lotEdit, d.partEdit, d.recipeEdit})
    connect(e, &QLineEdit::editingFinished, this, edited);
  connect(d.last24h, &QPushButton::clicked, this, [this] { setLastHours(24); });
  connect(d.last7d, &QPushButton::clicked, this, [this] { setLastHours(7 * 24); });
  connect(d.last30d, &QPushButton::clicked, this, [this] { setLastHours(30 * 24); });
  connect(d.refreshButton, &QPushButton::clicked, this, &StatisticsPage::refresh);

  // Retranslation happens in changeEvent; the first texts are set here.
  QEvent language(QEvent::LanguageChange);
  changeEvent(&language);
  showSnapshot();  // empty charts with their titles until the first refresh
  d.message->clear();
}

StatisticsPage::~StatisticsPage() {
  d_->channel->detach();
}

void StatisticsPage::setStore(std::shared_ptr<core::RecordStore> store) {
  d_->store = std::move(store);
  ++d_->generation;
  d_->refreshButton->setEnabled(d_->store != nullptr);
}

void StatisticsPage::setPeriod(const QDateTime& fromLocal, const QDateTime& toLocal) {
  Impl& d = *d_;
  d.settingFilter = true;
  d.fromCheck->setChecked(fromLocal.isValid());
  d.toCheck->setChecked(toLocal.isValid());
  if (fromLocal.isValid()) d.fromEdit->setDateTime(fromLocal);
  if (toLocal.isValid()) d.toEdit->setDateTime(toLocal);
  d.fromEdit->setEnabled(fromLocal.isValid());
  d.toEdit->setEnabled(toLocal.isValid());
  d.settingFilter = false;
  refresh();
}

void StatisticsPage::setLastHours(int hours) {
  const QDateTime now = QDateTime::currentDateTime();
  setPeriod(now.addSecs(-3600LL * hours), QDateTime());  // open end: runs recorded later count too
}

void StatisticsPage::setPartFilter(const QString& serial, const QString& lot, const QString& productId,
                                   const QString& recipeId) {
  Impl& d = *d_;
  d.settingFilter = true;
  d.serialEdit->setText(serial);
  d.lotEdit->setText(lot);
  d.partEdit->setText(productId);
  d.recipeEdit->setText(recipeId);
  d.settingFilter = false;
  refresh();
}

core::RunFilter StatisticsPage::currentFilter() const {
  const Impl& d = *d_;
  core::RunFilter f;
  if (d.fromCheck->isChecked()) {
    // The edit shows whole seconds; the bound includes the whole first second.
    QDateTime t = d.fromEdit->dateTime();
    t.setTime(QTime(t.time().hour(), t.time().minute(), t.time().second(), 0));
    f.fromUtc = utcIsoFromLocal(t).toStdString();
  }
  if (d.toCheck->isChecked()) {
    QDateTime t = d.toEdit->dateTime();
    t.setTime(QTime(t.time().hour(), t.time().minute(), t.time().second(), 999));
    f.toUtc = utcIsoFromLocal(t).toStdString();
  }
  f.serialNumber = d.serialEdit->text().trimmed().toStdString();
  f.lotNumber = d.lotEdit->text().trimmed().toStdString();
  f.productId = d.partEdit->text().trimmed().toStdString();
  f.recipeId = d.recipeEdit->text().trimmed().toStdString();
  return f;
}

void StatisticsPage::refresh() {
  Impl& d = *d_;
  const quint64 generation = ++d.generation;
  if (!d.store) {
    d.message->setText(tr("No records database is open."));
    emit refreshFailed(d.message->text());
    return;
  }
  const core::RunFilter filter = currentFilter();
  auto store = d.store;
  auto channel = d.channel;
  ++running_;
  d.busy->setVisible(true);
  (void)QtConcurrent::run([store, channel, filter, generation] {
    auto result = compute(*store, filter);
    channel->post([generation, result = std::move(result)](StatisticsPage* page) mutable {
      page->running_ = std::max(0, page->running_ - 1);
      page->d_->busy->setVisible(page->running_ > 0);
      if (generation != page->d_->generation) return;  // superseded
      if (!result) {
        const QString text = tr("The statistics could not be computed: %1 (%2)")
                                 .arg(errorCodeText(result.error().code), errorDetails(result.error()));
        page->d_->message->setText(text);
        emit page->refreshFailed(text);
        return;
      }
      page->d_->snapshot = std::move(*result);
      page->showSnapshot();
      emit page->refreshed();
    });
  });
}

const StatisticsSnapshot& StatisticsPage::snapshot() const {
  return d_->snapshot;
}

QString StatisticsPage::kpiText(const QString& key) const {
  for (int i = 0; i < kKpiCount; ++i)
    if (key == QLatin1String(kKpiKeys[i])) return d_->kpiValue[i]->text();
  return {};
}

QChart* StatisticsPage::paretoClassChart() const {
  return d_->paretoClass->chart();
}
QChart* StatisticsPage::paretoRegionChart() const {
  return d_->paretoRegion->chart();
}
QChart* StatisticsPage::cycleTimeChart() const {
  return d_->cycle->chart();
}
QChart* StatisticsPage::yieldChart() const {
  return d_->yield->chart();
}
QString StatisticsPage::messageText() const {
  return d_->message->text();
}

namespace {

void showPareto(QChart* chart, const std::vector<core::ParetoEntry>& entries, const QString& title,
                QString (*label)(const std::string&)) {
  clearChart(chart);
  const int shown = std::min<int>(static_cast<int>(entries.size()), StatisticsPage::kMaxParetoBars);
  if (static_cast<int>(entries.size()) > shown)
    chart->setTitle(StatisticsPage::tr("%1 (the %2 largest of %3)")
                        .arg(title, QLocale().toString(shown), QLocale().toString(int(entries.size()))));
  else
    chart->setTitle(title);
  auto* set = new QBarSet(StatisticsPage::tr("Defects"));
  set->setColor(QColor(70, 110, 170));
  auto* line = new QLineSeries;
  line->setName(StatisticsPage::tr("Cumulative %"));
  line->setPointsVisible(true);
  line->setPen(QPen(QColor(200, 90, 20), 2));
  QStringList categories;
  int maxCount = 0;
  for (int i = 0; i < shown; ++i) {
    const core::ParetoEntry& e = entries[static_cast<size_t>(i)];
    *set << e.count;
    line->append(i, e.cumulativePercent);
    categories << label(e.key);
    maxCount = std::max(maxCount, e.count);
  }
  auto* bars = new QBarSeries;
  bars->append(set);
  bars->setLabelsVisible(true);
  chart->addSeries(bars);
  chart->addSeries(line);
  auto* x = new QBarCategoryAxis;
  x->append(categories.isEmpty() ? QStringList{StatisticsPage::tr("no defects")} : categories);
  auto* y = new QValueAxis;
  setCountRange(y, maxCount);
  y->setTitleText(StatisticsPage::tr("Defects"));
  auto* y2 = new QValueAxis;
  y2->setRange(0, 100);
  y2->setLabelFormat(QStringLiteral("%d %%"));
  y2->setTitleText(StatisticsPage::tr("Cumulative share"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  chart->addAxis(y2, Qt::AlignRight);
  bars->attachAxis(x);
  bars->attachAxis(y);
  line->attachAxis(x);
  line->attachAxis(y2);
}

void showCycleHistogram(QChart* chart, const std::vector<double>& samples) {
  clearChart(chart);
  chart->setTitle(StatisticsPage::tr("Cycle time of the completed runs"));
  const QLocale locale;
  QStringList categories;
  std::vector<int> counts;
  if (!samples.empty()) {
    const auto [minIt, maxIt] = std::minmax_element(samples.begin(), samples.end());
    const double lo = std::floor(*minIt);
    const double hi = std::max(lo + 1.0, std::ceil(*maxIt));
    const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(double(samples.size())))), 1, 20);
    const double width = (hi - lo) / bins;
    counts.assign(static_cast<size_t>(bins), 0);
    for (double s : samples) {
      const int b = std::clamp(static_cast<int>((s - lo) / width), 0, bins - 1);
      ++counts[static_cast<size_t>(b)];
    }
    const int decimals = width < 1.0 ? 1 : 0;
    for (int b = 0; b < bins; ++b)
      categories << StatisticsPage::tr("%1–%2 s").arg(locale.toString(lo + b * width, 'f', decimals),
                                                      locale.toString(lo + (b + 1) * width, 'f', decimals));
  }
  auto* set = new QBarSet(StatisticsPage::tr("Runs"));
  set->setColor(QColor(90, 140, 90));
  int maxCount = 0;
  for (int c : counts) {
    *set << c;
    maxCount = std::max(maxCount, c);
  }
  auto* bars = new QBarSeries;
  bars->append(set);
  bars->setLabelsVisible(true);
  chart->addSeries(bars);
  auto* x = new QBarCategoryAxis;
  x->append(categories.isEmpty() ? QStringList{StatisticsPage::tr("no completed runs")} : categories);
  x->setTitleText(StatisticsPage::tr("Cycle time"));
  auto* y = new QValueAxis;
  setCountRange(y, maxCount);
  y->setTitleText(StatisticsPage::tr("Runs"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  bars->attachAxis(x);
  bars->attachAxis(y);
}

void showYield(QChart* chart, const std::vector<YieldBucket>& buckets) {
  clearChart(chart);
  const bool weekly = !buckets.empty() && buckets.front().fromLocal.daysTo(buckets.front().toLocal) >= 1;
  chart->setTitle(weekly ? StatisticsPage::tr("Yield per week") : StatisticsPage::tr("Yield per day"));
  const QLocale locale;
  auto* set = new QBarSet(StatisticsPage::tr("Yield %"));
  set->setColor(QColor(60, 130, 160));
  QStringList categories;
  for (const YieldBucket& b : buckets) {
    *set << (b.inspected > 0 ? 100.0 * b.yield : 0.0);
    const QString day = locale.toString(b.fromLocal.date(), QStringLiteral("d MMM"));
    // The label also says how many parts were inspected, so "no parts" and "0 %" differ.
    categories << StatisticsPage::tr("%1 (%2)").arg(day, locale.toString(b.inspected));
  }
  auto* bars = new QBarSeries;
  bars->append(set);
  bars->setLabelsVisible(buckets.size() <= 14);
  bars->setLabelsFormat(QStringLiteral("@value %"));
  bars->setLabelsPrecision(3);
  chart->addSeries(bars);
  auto* x = new QBarCategoryAxis;
  x->append(categories.isEmpty() ? QStringList{StatisticsPage::tr("no runs")} : categories);
  x->setTitleText(weekly ? StatisticsPage::tr("Week from (inspected parts)")
                         : StatisticsPage::tr("Day (inspected parts)"));
  if (buckets.size() > 6) x->setLabelsAngle(-60);
  auto* y = new QValueAxis;
  y->setRange(0, 100);
  y->setLabelFormat(QStringLiteral("%d %%"));
  y->setTitleText(StatisticsPage::tr("Yield"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  bars->attachAxis(x);
  bars->attachAxis(y);
}

}  // namespace

void StatisticsPage::showSnapshot() {
  Impl& d = *d_;
  const core::RunStatistics& s = d.snapshot.stats;
  const QLocale locale;
  const QString none = tr("–");
  d.kpiValue[0]->setText(locale.toString(s.runs));
  d.kpiValue[1]->setText(locale.toString(s.inspected));
  d.kpiValue[2]->setText(s.inspected > 0 ? tr("%1 %").arg(locale.toString(100.0 * s.yield, 'f', 1)) : none);
  d.kpiValue[3]->setText(locale.toString(s.defects));
  d.kpiValue[4]->setText(s.reviewed > 0 ? tr("%1 %").arg(locale.toString(100.0 * s.falseAlarmRate, 'f', 1))
                                        : none);
  d.kpiValue[5]->setText(s.cycleTimeSamples > 0 ? tr("%1 s").arg(locale.toString(s.cycleTimeMeanS, 'f', 1))
                                                : none);
  d.kpiValue[6]->setText(s.cycleTimeSamples > 0 ? tr("%1 s").arg(locale.toString(s.cycleTimeP95S, 'f', 1))
                                                : none);
  d.kpiValue[1]->setToolTip(
      tr("%1 passed, %2 failed").arg(locale.toString(s.passed), locale.toString(s.failed)));
  d.kpiValue[4]->setToolTip(
      tr("%1 of %2 reviewed defects rejected").arg(locale.toString(s.rejected), locale.toString(s.reviewed)));
  // Yield below 100 % is abnormal: the number says it, the colour only repeats it.
  d.kpiValue[2]->setStyleSheet(s.inspected > 0 && s.failed > 0 ? QStringLiteral("color: #a00000;")
                                                               : QString());
  showPareto(d.paretoClass->chart(), s.byClass, tr("Defects by class (Pareto)"), &classLabel);
  showPareto(d.paretoRegion->chart(), s.byRegion, tr("Defects by region (Pareto)"), &regionLabel);
  showCycleHistogram(d.cycle->chart(), d.snapshot.cycleTimesS);
  showYield(d.yield->chart(), d.snapshot.yieldBuckets);
  d.message->setText(s.runs == 0
                         ? tr("No runs in this selection.")
                         : tr("%n run(s) selected; false alarms (rejected in review) are not counted as "
                              "defects.",
                              nullptr, s.runs));
}

void StatisticsPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    Impl& d = *d_;
    d.fromCheck->setText(tr("From"));
    d.toCheck->setText(tr("To"));
    d.last24h->setText(tr("Last 24 h"));
    d.last7d->setText(tr("Last 7 days"));
    d.last30d->setText(tr("Last 30 days"));
    d.serialLabel->setText(tr("&Serial"));
    d.lotLabel->setText(tr("&Lot"));
    d.partLabel->setText(tr("&Part number"));
    d.recipeLabel->setText(tr("&Recipe"));
    for (QLineEdit* e : {d.serialEdit, d.lotEdit, d.partEdit, d.recipeEdit}) e->setPlaceholderText(tr("any"));
    d.refreshButton->setText(tr("Refresh"));
    const QString titles[kKpiCount] = {tr("Runs"),
                                       tr("Inspected"),
                                       tr("Yield"),
                                       tr("Defects"),
                                       tr("False-alarm rate"),
                                       tr("Cycle time (mean)"),
                                       tr("Cycle time (P95)")};
    for (int i = 0; i < kKpiCount; ++i) d.kpiTitle[i]->setText(titles[i]);
    d.kpiTitle[1]->setToolTip(tr("Completed runs with a pass or fail verdict"));
    d.kpiTitle[4]->setToolTip(tr("Rejected / reviewed defects (unsure decisions are not counted)"));
    if (d.snapshot.stats.runs > 0 || !d.snapshot.yieldBuckets.empty()) showSnapshot();
  }
  QWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
