// The Statistics page of the operator GUI: over a period (and optionally one serial, lot, part number or
// recipe) the key figures (runs, inspected parts, yield, defects, false-alarm rate from the reviews, cycle
// time mean and P95) and four charts: Pareto of the defects by class and by region (bars plus the cumulative
// share on a second axis), a cycle-time histogram and the yield per day. The figures are
// core::computeStatistics(); the charts are Qt Charts, kept behind a pimpl so this header stays light.
#pragma once

#include <QDateTime>
#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

#include "core/records/record_store.h"
#include "core/records/statistics.h"

namespace QtCharts {
class QChart;
}

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// One bar of the yield chart: a local day (or a week when the period is long).
struct YieldBucket {
  QDateTime fromLocal, toLocal;  ///< inclusive bounds of the bucket
  int inspected = 0;
  int passed = 0;
  double yield = 0.0;  ///< passed / inspected, 0 when none inspected
};

/// What one refresh computed (on a worker).
struct StatisticsSnapshot {
  core::RunFilter filter;                 ///< the selection
  core::RunStatistics stats;              ///< computeStatistics(store, filter)
  std::vector<double> cycleTimesS;        ///< cycle time of every completed run of the selection (s)
  std::vector<YieldBucket> yieldBuckets;  ///< computeStatistics() per day (or week) of the period
};

/// The Statistics page. GUI thread only; the store is read on workers (QtConcurrent), the GUI thread only
/// shows. Quick buttons set the period to the last 24 hours, 7 days or 30 days (ending now) and refresh.
class StatisticsPage : public QWidget {
  Q_OBJECT

 public:
  explicit StatisticsPage(QWidget* parent = nullptr);
  ~StatisticsPage() override;

  /// The records database (null: none). Does not refresh by itself.
  void setStore(std::shared_ptr<core::RecordStore> store);

  /// The period as local times (an invalid time = open bound); refreshes.
  void setPeriod(const QDateTime& fromLocal, const QDateTime& toLocal);
  /// The last `hours` hours up to now; refreshes.
  void setLastHours(int hours);
  /// Part filters (empty = any); refreshes.
  void setPartFilter(const QString& serial, const QString& lot, const QString& productId,
                     const QString& recipeId);
  /// The filter the widgets describe now (fromUtc / toUtc from the period).
  core::RunFilter currentFilter() const;

  /// Computes on a worker; ends in refreshed() or refreshFailed(message). A newer refresh supersedes an
  /// older one.
  void refresh();
  bool isRefreshing() const { return running_ > 0; }

  /// The last result shown (empty statistics before the first).
  const StatisticsSnapshot& snapshot() const;
  /// The text of a key figure label: "runs", "inspected", "yield", "defects", "false_alarm_rate",
  /// "cycle_mean", "cycle_p95"; empty for another key.
  QString kpiText(const QString& key) const;
  /// The charts (owned by the page): Pareto by class, Pareto by region, cycle-time histogram, yield per day.
  QtCharts::QChart* paretoClassChart() const;
  QtCharts::QChart* paretoRegionChart() const;
  QtCharts::QChart* cycleTimeChart() const;
  QtCharts::QChart* yieldChart() const;
  /// The message line (errors, notes).
  QString messageText() const;

  /// Most bars a Pareto chart shows (the rest are counted in its title).
  static constexpr int kMaxParetoBars = 15;
  /// Most buckets of the yield chart; a longer period is shown per week, then only its newest buckets.
  static constexpr int kMaxYieldBuckets = 62;

 signals:
  void refreshed();
  void refreshFailed(const QString& message);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void showSnapshot();

  struct Impl;
  std::unique_ptr<Impl> d_;
  int running_ = 0;
};

}  // namespace ui
}  // namespace specscan
