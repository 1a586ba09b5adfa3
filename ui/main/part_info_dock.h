// Dock that shows what the import did: source, format, units, size, topology and warnings.
#pragma once

#include <QDockWidget>
#include <memory>

class QTreeWidget;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

struct LoadedPart;

/// objectName "partDock". Shows the last loaded part; shows "no part" until setPart() is called.
/// GUI thread only.
class PartInfoDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit PartInfoDock(QWidget* parent = nullptr);

  void setPart(std::shared_ptr<const LoadedPart> part);
  /// Value text of the row whose label is `label` (as shown, translated); empty when none. For tests.
  QString valueOf(const QString& label) const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuild();

  QTreeWidget* tree_ = nullptr;
  std::shared_ptr<const LoadedPart> part_;
};

}  // namespace ui
}  // namespace specscan
