#include "ui/plan/plan_dock.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/common/figure_text.h"
#include "ui/plan/plan_job.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kProgressSteps = 1000;
constexpr int kResultRows = 16;  ///< rows of the results table (Table I, patches, coverage, ..., timings)

struct FieldSpec {
  double min, max, step, defaultValue;
  int decimals;
};
// Ranges follow PlanParams::validate() and the lens (f/1.8 .. f/16 for the Cinegon; wider for other lenses).
constexpr FieldSpec kSpecs[kPlanParamCount] = {
    {1.0, 89.0, 1.0, 20.0, 1},         // gamma
    {1.0, 89.0, 1.0, 10.0, 1},         // beta
    {0.0, 2000000.0, 1000.0, 0.0, 0},  // samples
    {0.0, 999999999.0, 1.0, 1.0, 0},   // seed
    {0.0, 1.0, 1.0, 0.0, 0},           // strategy (combo box)
    {1.0, 200.0, 0.5, 16.0, 1},        // focal length, mm
    {1.0, 32.0, 0.1, 16.0, 1},         // f-number
    {1.0, 1000.0, 0.1, 15.7, 1},       // working distance, mm
    {1.0, 1000.0, 1.0, 50.0, 1},       // speed, mm/s
};

}  // namespace

/// One parameter edit. Consecutive edits of the same field merge into one step.
class PlanParamCommand : public QUndoCommand {
 public:
  PlanParamCommand(PlanDock* dock, PlanParam p, double before, double after, const QString& text)
      : QUndoCommand(text), dock_(dock), param_(p), before_(before), after_(after) {}
  void undo() override { dock_->applyValue(param_, before_); }
  void redo() override { dock_->applyValue(param_, after_); }
  int id() const override { return 1000 + static_cast<int>(param_); }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const PlanParamCommand*>(other);
    if (o->param_ != param_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  PlanDock* dock_;
  PlanParam param_;
  double before_, after_;
};

PlanDock::PlanDock(QUndoStack* undoStack, QWidget* parent) : QDockWidget(parent), undo_(undoStack) {
  setObjectName(QStringLiteral("planDock"));
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  auto* content = new QWidget(scroll);
  auto* column = new QVBoxLayout(content);

  auto* form = new QFormLayout;
  const char* names[kPlanParamCount] = {
      "gammaField",       "betaField",    "samplesField",         "seedField", "strategyField",
      "focalLengthField", "fNumberField", "workingDistanceField", "speedField"};
  for (int k = 0; k < kPlanParamCount; ++k) {
    const auto p = static_cast<PlanParam>(k);
    labels_[k] = new QLabel(content);
    values_[k] = kSpecs[k].defaultValue;
    if (p == PlanParam::kStrategy) {
      strategy_ = new QComboBox(content);
      strategy_->setObjectName(QLatin1String(names[k]));
      strategy_->addItem(QString());
      strategy_->addItem(QString());
      connect(strategy_, qOverload<int>(&QComboBox::currentIndexChanged), this,
              [this, p](int index) { onFieldEdited(p, index); });
      form->addRow(labels_[k], strategy_);
      continue;
    }
    auto* f = new QDoubleSpinBox(content);
    f->setObjectName(QLatin1String(names[k]));
    f->setRange(kSpecs[k].min, kSpecs[k].max);
    f->setDecimals(kSpecs[k].decimals);
    f->setSingleStep(kSpecs[k].step);
    f->setValue(kSpecs[k].defaultValue);
    f->setAccelerated(true);
    f->setKeyboardTracking(false);
    connect(f, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this, p](double v) { onFieldEdited(p, v); });
    fields_[k] = f;
    labels_[k]->setBuddy(f);
    form->addRow(labels_[k], f);
  }
  column->addLayout(form);
  optics_ = new QLabel(content);
  optics_->setObjectName(QStringLiteral("opticsLabel"));
  optics_->setWordWrap(true);
  lineRate_ = new QLabel(content);
  lineRate_->setObjectName(QStringLiteral("lineRateLabel"));
  lineRate_->setWordWrap(true);
  column->addWidget(optics_);
  column->addWidget(lineRate_);

  auto* buttons = new QHBoxLayout;
  planButton_ = new QPushButton(content);
  planButton_->setObjectName(QStringLiteral("planButton"));
  planButton_->setDefault(true);
  cancelButton_ = new QPushButton(content);
  cancelButton_->setObjectName(QStringLiteral("planCancelButton"));
  buttons->addWidget(planButton_);
  buttons->addWidget(cancelButton_);
  column->addLayout(buttons);
  connect(planButton_, &QPushButton::clicked, this, &PlanDock::planRequested);
  connect(cancelButton_, &QPushButton::clicked, this, &PlanDock::cancelRequested);
  planHint_ = new QLabel(content);
  planHint_->setWordWrap(true);
  column->addWidget(planHint_);
  progress_ = new QProgressBar(content);
  progress_->setObjectName(QStringLiteral("planProgress"));
  progress_->setRange(0, kProgressSteps);
  column->addWidget(progress_);
  staleLabel_ = new QLabel(content);
  staleLabel_->setObjectName(QStringLiteral("planStaleLabel"));
  staleLabel_->setWordWrap(true);
  staleLabel_->setStyleSheet(QStringLiteral("color: #9a6a00; font-weight: bold;"));
  staleLabel_->setVisible(false);
  column->addWidget(staleLabel_);

  results_ = new QTableWidget(kResultRows, 2, content);
  results_->setObjectName(QStringLiteral("planResultsTable"));
  results_->verticalHeader()->setVisible(false);
  results_->horizontalHeader()->setStretchLastSection(true);
  results_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  results_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  results_->setSelectionMode(QAbstractItemView::ContiguousSelection);
  results_->setMinimumHeight(kResultRows * results_->verticalHeader()->defaultSectionSize() + 30);
  for (int r = 0; r < results_->rowCount(); ++r) {
    results_->setItem(r, 0, new QTableWidgetItem);
    auto* v = new QTableWidgetItem(QStringLiteral("—"));
    v->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    results_->setItem(r, 1, v);
  }
  column->addWidget(results_);
  pickInfo_ = new QLabel(content);
  pickInfo_->setObjectName(QStringLiteral("pickInfo"));
  pickInfo_->setWordWrap(true);
  pickInfo_->setTextFormat(Qt::RichText);
  pickInfo_->setFrameStyle(QFrame::StyledPanel | QFrame::Sunken);
  pickInfo_->setMinimumHeight(60);
  pickInfo_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  column->addWidget(pickInfo_);
  column->addStretch(1);
  scroll->setWidget(content);
  scroll->setMinimumWidth(260);  // narrow screens: the panel scrolls
  setWidget(scroll);
  retranslateUi();
  setRunning(false);
}

void PlanDock::retranslateUi() {
  setWindowTitle(tr("Plan"));
  const QString texts[kPlanParamCount] = {tr("Region similarity γ:"),
                                          tr("Patch similarity β:"),
                                          tr("Samples N<sub>M</sub>:"),
                                          tr("Seed:"),
                                          tr("Segmentation:"),
                                          tr("Focal length f:"),
                                          tr("f-number:"),
                                          tr("Working distance w:"),
                                          tr("Scan speed v:")};
  const QString tips[kPlanParamCount] = {
      tr("Largest angle between a point's normal and its region's mean normal (paper eq. 5), 1–89°."),
      tr("Largest angle between a point's normal and its patch's camera axis (paper eq. 7), 1–89°."),
      tr("Points sampled on the surface; 0 = automatic (about six across the widest in-focus pass), up to "
         "2,000,000."),
      tr("Seed of the sampling and the segmentation: the same seed gives the same plan."),
      tr("Fast: same guarantee as the paper's Algorithm 1 with far fewer passes. Paper: Algorithm 1 as "
         "written."),
      tr("Lens focal length in mm (Cinegon 1.8/16: 16 mm)."),
      tr("Aperture f-number; larger gives more depth of view V<sub>D</sub> (Cinegon: f/1.8 to f/16)."),
      tr("Distance from the camera to the surface along the optical axis, in mm."),
      tr("Travel speed of the camera during a pass, in mm/s; sets the line rate (eq. 17).")};
  const QString suffixes[kPlanParamCount] = {tr(" °"),  tr(" °"),  QString(), QString(),  QString(),
                                             tr(" mm"), QString(), tr(" mm"), tr(" mm/s")};
  for (int k = 0; k < kPlanParamCount; ++k) {
    labels_[k]->setText(texts[k]);
    labels_[k]->setToolTip(tips[k]);
    if (fields_[k]) {
      fields_[k]->setToolTip(tips[k]);
      fields_[k]->setSuffix(suffixes[k]);
    }
  }
  fields_[static_cast<int>(PlanParam::kSamples)]->setSpecialValueText(tr("Automatic"));
  strategy_->setItemText(0, tr("Fast"));
  strategy_->setItemText(1, tr("Paper (Algorithm 1)"));
  strategy_->setToolTip(tips[static_cast<int>(PlanParam::kStrategy)]);
  planButton_->setText(tr("Plan"));
  planButton_->setToolTip(tr("Plan the scan of the loaded part (F5)"));
  cancelButton_->setText(tr("Cancel"));
  cancelButton_->setToolTip(tr("Cancel planning (Esc)"));
  results_->setHorizontalHeaderLabels({tr("Quantity"), tr("Value")});
  const QString rows[kResultRows] = {tr("N_M: sampled points"),
                                     tr("N_E: exterior points"),
                                     tr("N_R: regions"),
                                     tr("Patches (passes)"),
                                     tr("Coverage"),
                                     tr("Path length"),
                                     tr("Scan time"),
                                     tr("Reachable passes"),
                                     tr("Sampling"),
                                     tr("Exterior filter"),
                                     tr("Normals"),
                                     tr("Segmentation"),
                                     tr("Patch planning"),
                                     tr("Tour"),
                                     tr("Coverage check"),
                                     tr("Planning time")};
  for (int r = 0; r < kResultRows; ++r) results_->item(r, 0)->setText(rows[r]);
  staleLabel_->setText(tr("Parameters changed since this plan was made: plan again before scanning."));
  if (!hasResult_)
    pickInfo_->setText(tr("Click a patch or a region point in the 3D view to see its numbers."));
  updateOptics();
}

double PlanDock::value(PlanParam p) const {
  return values_[static_cast<int>(p)];
}

void PlanDock::setValue(PlanParam p, double v) {
  const int k = static_cast<int>(p);
  v = std::clamp(v, kSpecs[k].min, kSpecs[k].max);
  if (p == PlanParam::kStrategy) {
    strategy_->setCurrentIndex(static_cast<int>(std::lround(v)));
  } else {
    fields_[k]->setValue(v);
  }
}

void PlanDock::onFieldEdited(PlanParam p, double v) {
  if (applying_) return;
  const int k = static_cast<int>(p);
  if (v == values_[k]) return;
  const QString text = tr("Change %1")
                           .arg(labels_[k]
                                    ->text()
                                    .remove(QLatin1Char(':'))
                                    .remove(QStringLiteral("<sub>"))
                                    .remove(QStringLiteral("</sub>")));
  undo_->push(new PlanParamCommand(this, p, values_[k], v, text));
}

void PlanDock::applyValue(PlanParam p, double v) {
  const int k = static_cast<int>(p);
  values_[k] = v;
  applying_ = true;
  if (p == PlanParam::kStrategy) {
    strategy_->setCurrentIndex(static_cast<int>(std::lround(v)));
  } else {
    fields_[k]->setValue(v);
  }
  applying_ = false;
  if (hasResult_) {
    stale_ = true;
    staleLabel_->setVisible(true);
  }
  updateOptics();
  emit paramsChanged();
}

core::PlanParams PlanDock::params() const {
  core::PlanParams params;
  params.segmentation.gammaRad = value(PlanParam::kGammaDeg) * kPi / 180.0;
  params.patches.betaRad = value(PlanParam::kBetaDeg) * kPi / 180.0;
  params.sampling.count = static_cast<size_t>(std::llround(value(PlanParam::kSamples)));
  const auto seed = static_cast<uint64_t>(std::llround(value(PlanParam::kSeed)));
  params.sampling.seed = seed;
  params.segmentation.seed = seed;
  params.segmentation.strategy = value(PlanParam::kStrategy) > 0.5 ? core::SegmentationStrategy::kPaper
                                                                   : core::SegmentationStrategy::kFast;
  params.patches.optics.focalLengthM = value(PlanParam::kFocalLengthMm) / 1000.0;
  params.patches.optics.fNumber = value(PlanParam::kFNumber);
  params.patches.optics.workingDistanceM = value(PlanParam::kWorkingDistanceMm) / 1000.0;
  params.patches.optics.maxLineRateHz = maxLineRateHz_;
  params.patches.speedMps = value(PlanParam::kSpeedMmPerS) / 1000.0;
  return params;
}

void PlanDock::setMaxLineRateHz(double hz) {
  if (hz > 0) maxLineRateHz_ = hz;
  updateOptics();
}

double PlanDock::lineRateHz() const {
  return params().patches.optics.lineRateHz(params().patches.speedMps);
}

bool PlanDock::lineRateExceeded() const {
  return lineRateHz() > maxLineRateHz_;
}

void PlanDock::updateOptics() {
  const QLocale l;
  const core::CameraOptics o = params().patches.optics;
  optics_->setText(tr("Field of view V<sub>F</sub> = %1 mm, depth of view V<sub>D</sub> = %2 mm, pixel "
                      "footprint %3 µm")
                       .arg(l.toString(o.fieldOfViewM() * 1000.0, 'f', 2),
                            l.toString(o.depthOfViewM() * 1000.0, 'f', 3),
                            l.toString(o.pixelFootprintM() * 1e6, 'f', 2)));
  const double rate = lineRateHz();
  const bool over = rate > maxLineRateHz_;
  lineRate_->setText(tr("Line rate %1 kHz of at most %2 kHz%3")
                         .arg(l.toString(rate / 1000.0, 'f', 2), l.toString(maxLineRateHz_ / 1000.0, 'f', 1),
                              over ? tr(" — too fast for the camera: lower the speed") : QString()));
  lineRate_->setStyleSheet(over ? QStringLiteral("color: #c62828; font-weight: bold;") : QString());
}

void PlanDock::setPlanEnabled(bool enabled, const QString& reason) {
  planButton_->setEnabled(enabled);
  planHint_->setText(reason);
  planHint_->setVisible(!reason.isEmpty());
}

void PlanDock::setRunning(bool running) {
  cancelButton_->setEnabled(running);
  progress_->setVisible(running);
  if (running) {
    progress_->setValue(0);
    progress_->setFormat(tr("Planning: %p%"));
  }
}

void PlanDock::setProgress(double fraction, const QString& stage) {
  progress_->setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * kProgressSteps));
  progress_->setFormat(stage.isEmpty() ? tr("Planning: %p%") : tr("%1: %p%").arg(stage));
}

void PlanDock::showResult(const PlannedPart& result) {
  const QLocale l;
  const core::PlanStats& s = result.plan.stats;
  auto seconds = [&l](double v) { return tr("%1 s").arg(l.toString(v, 'f', 3)); };
  QString reachable = tr("not checked");
  if (const core::ReachabilityReport* reach = result.reachability.get())
    reachable = tr("%1 of %2 (%3 %)")
                    .arg(l.toString(static_cast<qulonglong>(reach->reachable)))
                    .arg(l.toString(static_cast<qulonglong>(reach->patches.size())))
                    .arg(l.toString(reach->reachableFraction() * 100.0, 'f', 1));
  const QString values[kResultRows] = {l.toString(static_cast<qulonglong>(s.sampled)),
                                       l.toString(static_cast<qulonglong>(s.exterior)),
                                       l.toString(static_cast<qulonglong>(s.regions)),
                                       l.toString(static_cast<qulonglong>(s.patches)),
                                       tr("%1 %").arg(percentRoundedDown(s.coverage, 2, l)),
                                       tr("%1 m").arg(l.toString(s.pathLengthM, 'f', 2)),
                                       tr("%1 min").arg(l.toString(s.scanTimeS / 60.0, 'f', 1)),
                                       reachable,
                                       seconds(s.samplingS),
                                       seconds(s.exteriorS),
                                       seconds(s.normalsS),
                                       seconds(s.segmentationS),
                                       seconds(s.patchesS),
                                       seconds(s.tourS),
                                       seconds(s.coverageS),
                                       seconds(s.totalS)};
  for (int r = 0; r < kResultRows; ++r) results_->item(r, 1)->setText(values[r]);
  hasResult_ = true;
  stale_ = false;
  staleLabel_->setVisible(false);
  pickInfo_->setText(tr("Click a patch or a region point in the 3D view to see its numbers."));
}

void PlanDock::clearResult() {
  for (int r = 0; r < results_->rowCount(); ++r) results_->item(r, 1)->setText(QStringLiteral("—"));
  hasResult_ = false;
  stale_ = false;
  staleLabel_->setVisible(false);
}

void PlanDock::showPickInfo(const QString& html) {
  pickInfo_->setText(html);
}

void PlanDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QDockWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
