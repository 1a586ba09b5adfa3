#include "ui/main/part_info_dock.h"

#include <QEvent>
#include <QHeaderView>
#include <QLocale>
#include <QTreeWidget>

#include "ui/main/mesh_load_job.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {
constexpr double kMmPerMetre = 1000.0;
const QColor kWarningColour(0xa8, 0x64, 0x00);
}  // namespace

PartInfoDock::PartInfoDock(QWidget* parent) : QDockWidget(parent) {
  setObjectName(QStringLiteral("partDock"));
  tree_ = new QTreeWidget(this);
  tree_->setObjectName(QStringLiteral("partInfoTree"));
  tree_->setColumnCount(2);
  tree_->setRootIsDecorated(false);
  tree_->setAlternatingRowColors(true);
  tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  tree_->header()->setStretchLastSection(true);
  setWidget(tree_);
  rebuild();
}

void PartInfoDock::setPart(std::shared_ptr<const LoadedPart> part) {
  part_ = std::move(part);
  rebuild();
}

QString PartInfoDock::valueOf(const QString& label) const {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    const QTreeWidgetItem* item = tree_->topLevelItem(i);
    if (item->text(0) == label) return item->text(1);
  }
  return {};
}

void PartInfoDock::rebuild() {
  setWindowTitle(tr("Part"));
  tree_->setHeaderLabels({tr("Property"), tr("Value")});
  tree_->clear();
  auto addRow = [this](const QString& label, const QString& value, bool warn = false) {
    auto* item = new QTreeWidgetItem(tree_, {label, value});
    item->setToolTip(1, value);
    if (warn) item->setForeground(1, kWarningColour);
    return item;
  };
  if (!part_) {
    addRow(tr("Part"), tr("none loaded"));
    return;
  }
  const QLocale locale;
  const core::MeshImportReport& report = part_->loaded.report;
  const core::MeshStats& stats = part_->stats;
  const auto count = [&locale](size_t n) { return locale.toString(static_cast<qulonglong>(n)); };
  const auto mm = [&locale](double metres) { return locale.toString(metres * kMmPerMetre, 'f', 1); };

  addRow(tr("Source"), part_->source);
  addRow(tr("Format"), QString::fromStdString(report.format));
  const QString unit = QString::fromLatin1(core::lengthUnitName(report.units));
  QTreeWidgetItem* units = addRow(
      tr("Units"), report.unitsFromFile ? tr("%1 (from the file)").arg(unit) : tr("%1 (assumed)").arg(unit),
      !report.unitsFromFile);
  if (!report.unitsFromFile) {
    units->setToolTip(1, tr("The file does not declare its unit; check the size below."));
  }
  addRow(tr("Triangles"), count(stats.triangles));
  addRow(tr("Vertices"), count(stats.vertices));
  if (!stats.bounds.isEmpty()) {
    const Eigen::Vector3d size = stats.bounds.sizes();
    addRow(tr("Size"), tr("%1 × %2 × %3 mm").arg(mm(size.x()), mm(size.y()), mm(size.z())));
    const Eigen::Vector3d lo = stats.bounds.min();
    const Eigen::Vector3d hi = stats.bounds.max();
    addRow(tr("Box minimum"), tr("(%1, %2, %3) mm").arg(mm(lo.x()), mm(lo.y()), mm(lo.z())));
    addRow(tr("Box maximum"), tr("(%1, %2, %3) mm").arg(mm(hi.x()), mm(hi.y()), mm(hi.z())));
  }
  addRow(tr("Area"), tr("%1 cm²").arg(locale.toString(stats.areaM2 * 1.0e4, 'f', 1)));
  addRow(tr("Watertight"), stats.watertight ? tr("yes") : tr("no"), !stats.watertight);
  addRow(tr("Open boundary edges"), count(stats.boundaryEdges), stats.boundaryEdges > 0);
  addRow(tr("Non-manifold edges"), count(stats.nonManifoldEdges), stats.nonManifoldEdges > 0);
  addRow(tr("Inconsistently oriented edges"), count(stats.inconsistentEdges), stats.inconsistentEdges > 0);
  addRow(tr("Dropped degenerate triangles"), count(report.droppedDegenerate), report.droppedDegenerate > 0);
  addRow(tr("Merged vertices"), count(report.mergedVertices));
  if (report.warnings.empty()) {
    addRow(tr("Import warnings"), tr("none"));
  } else {
    QTreeWidgetItem* head = addRow(tr("Import warnings"), count(report.warnings.size()), true);
    Q_UNUSED(head)
    for (const std::string& w : report.warnings) addRow(QString(), QString::fromStdString(w), true);
  }
}

void PartInfoDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) rebuild();
  QDockWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
