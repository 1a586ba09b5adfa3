// File > Open Recipe / Save Recipe / Save Recipe As: a core::Recipe built from the Plan panel and the part
// shown, saved only when the user's role may edit recipes (checked when saving, audited).
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>

#include "core/records/recipe.h"

class QWidget;
template <typename T>
class QFutureWatcher;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class AccessControl;
class PlanDock;

/// Open / Save / Save As of a recipe.
///
/// - The recipe in memory is the last one opened or saved (or a default one); saving overlays the Plan
///   panel's fields (PlanDock::params(): gamma, beta, samples, seed, strategy, optics, speed) and the current
///   part source (cad.reference; cad.sha256 = cadContentHash(), computed on a worker), keeping everything the
///   panel does not show (camera, strobe, detection, verdict, the other plan fields).
/// - Opening parses and validates the file (errors name the field), shows its warnings (unknown keys, values
///   outside the Plan panel's range), applies the plan fields to the panel (one undo step each) and asks for
///   the recipe's part (partSourceRequested()); the CAD hash is checked on a worker and a mismatch is a
///   warning. Opening needs a logged-in user (kRunScan).
/// - Every save first calls AccessControl::require(kEditRecipe, "save recipe <part number>"): a refusal is
///   shown, written to the audit log by the store (`permission.denied`) and nothing is written. A permitted
///   save writes with core::saveRecipe() (atomic, version = max(memory, file) + 1) and then audits
///   `recipe.save`, object "recipe:<part>@<version>", old value = the JSON of the file it replaced (empty
///   for a new file), new value = the JSON written.
///
/// The dialogs (file choosers, message boxes) are used by open() / save() / saveAs(); the path-taking methods
/// are what they call and what tests use. GUI thread only; the store behind AccessControl must outlive it.
class RecipeActions : public QObject {
  Q_OBJECT

 public:
  RecipeActions(AccessControl* access, PlanDock* planDock, QWidget* dialogParent = nullptr);
  ~RecipeActions() override;

  /// Message boxes for refusals, errors and warnings; off in tests (and when SPECSCAN_NO_MODAL_DIALOGS=1).
  void setModalDialogsEnabled(bool enabled) { modal_ = enabled; }

  /// The part shown (a file path or "demo:NAME"), becomes cad.reference on save. Connect to
  /// MainWindow::partLoaded.
  void setPartSource(const QString& source) { partSource_ = source; }
  QString partSource() const { return partSource_; }

  const core::Recipe& recipe() const { return recipe_; }
  /// File of the recipe in memory; empty before the first open / save.
  QString recipePath() const { return path_; }
  bool isBusy() const;
  /// Warnings of the last open (translated where SpecScan adds them; the core's as is).
  QStringList lastWarnings() const { return warnings_; }

  /// The recipe a save would write (without the CAD hash, which the save computes): the recipe in memory
  /// with the Plan panel's fields, the part source relative to `recipeFile`'s folder when below it, and
  /// `partNumber` when not empty.
  core::Recipe buildRecipe(const QString& recipeFile, const QString& partNumber = {}) const;

  /// File dialogs.
  void open();
  void save();
  void saveAs();

  /// Opens `path`; returns false (and emits openFailed() or actionRefused()) on error.
  bool openPath(const QString& path);
  /// Saves to `path` (partNumber empty = the one in memory). Returns false when refused or invalid at once;
  /// otherwise the save continues on a worker and ends in recipeSaved() or saveFailed().
  bool saveTo(const QString& path, const QString& partNumber = {});

 signals:
  void recipeLoaded(const QString& partNumber, int version);
  void recipeSaved(const QString& path, int version);
  /// The action was refused at the permission check; message is translated.
  void actionRefused(const QString& message);
  void openFailed(const QString& message);
  void saveFailed(const QString& message);
  /// Warnings of an open (unknown keys, newer values, clamped fields, CAD changed).
  void warningsShown(const QStringList& warnings);
  /// The recipe names this part (resolved against the recipe's folder): MainWindow::openSource() it.
  void partSourceRequested(const QString& source);

 private:
  struct SaveOutcome;
  void applyToPlanDock(const core::Recipe& recipe);
  void showMessage(bool warning, const QString& title, const QString& text);
  void onSaveFinished();
  QString resolvedCad(const core::Recipe& recipe, const QString& recipeFile) const;

  AccessControl* access_ = nullptr;
  PlanDock* dock_ = nullptr;
  QWidget* dialogParent_ = nullptr;
  core::Recipe recipe_;
  QString path_;
  QString partSource_;
  QStringList warnings_;
  bool modal_ = true;
  QString pendingPath_;
  std::unique_ptr<QFutureWatcher<std::shared_ptr<SaveOutcome>>> saveWatcher_;
  std::unique_ptr<QFutureWatcher<QString>> cadCheckWatcher_;
};

}  // namespace ui
}  // namespace specscan
