#include "ui/users/recipe_actions.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QInputDialog>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QSettings>
#include <QtConcurrent>
#include <cmath>

#include "core/common/log.h"
#include "ui/main/error_text.h"
#include "ui/plan/plan_dock.h"
#include "ui/users/access_control.h"
#include "ui/users/user_settings_keys.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool noModalFromEnvironment() {
  return qEnvironmentVariable("SPECSCAN_NO_MODAL_DIALOGS") == QLatin1String("1");
}

QString recipeDir() {
  const QString saved = QSettings().value(QString::fromLatin1(user_settings_keys::kLastRecipeDir)).toString();
  return saved.isEmpty() ? QDir::homePath() : saved;
}

void rememberDir(const QString& file) {
  QSettings().setValue(QString::fromLatin1(user_settings_keys::kLastRecipeDir),
                       QFileInfo(file).absolutePath());
}

QString fileFilter() {
  return RecipeActions::tr("SpecScan recipes (*.json);;All files (*)");
}

}  // namespace

struct RecipeActions::SaveOutcome {
  core::Recipe recipe;
  std::string oldJson;
  core::Result<int> version = core::makeError(core::ErrorCode::kInternal, "not saved");
};

RecipeActions::RecipeActions(AccessControl* access, PlanDock* planDock, QWidget* dialogParent)
    : QObject(dialogParent),
      access_(access),
      dock_(planDock),
      dialogParent_(dialogParent),
      modal_(!noModalFromEnvironment()),
      saveWatcher_(std::make_unique<QFutureWatcher<std::shared_ptr<SaveOutcome>>>()),
      cadCheckWatcher_(std::make_unique<QFutureWatcher<QString>>()) {
  recipe_.plan = dock_->params();
  connect(saveWatcher_.get(), &QFutureWatcherBase::finished, this, &RecipeActions::onSaveFinished);
  connect(cadCheckWatcher_.get(), &QFutureWatcherBase::finished, this, [this] {
    const QString warning = cadCheckWatcher_->result();
    if (warning.isEmpty()) return;
    warnings_ << warning;
    emit warningsShown({warning});
    showMessage(true, tr("Recipe Warning"), warning);
  });
}

RecipeActions::~RecipeActions() {
  // The workers only touch their own copies; wait so they do not outlive the watchers.
  saveWatcher_->waitForFinished();
  cadCheckWatcher_->waitForFinished();
}

bool RecipeActions::isBusy() const {
  return saveWatcher_->isRunning();
}

void RecipeActions::showMessage(bool warning, const QString& title, const QString& text) {
  if (!modal_) return;
  if (warning) {
    QMessageBox::warning(dialogParent_, title, text);
  } else {
    QMessageBox::information(dialogParent_, title, text);
  }
}

core::Recipe RecipeActions::buildRecipe(const QString& recipeFile, const QString& partNumber) const {
  core::Recipe r = recipe_;
  if (!partNumber.trimmed().isEmpty()) r.partNumber = partNumber.trimmed().toStdString();
  const core::PlanParams d = dock_->params();
  r.plan.segmentation.gammaRad = d.segmentation.gammaRad;
  r.plan.patches.betaRad = d.patches.betaRad;
  r.plan.sampling.count = d.sampling.count;
  r.plan.sampling.seed = d.sampling.seed;
  r.plan.segmentation.seed = d.sampling.seed;
  r.plan.exterior.seed = d.sampling.seed;
  r.plan.segmentation.strategy = d.segmentation.strategy;
  r.plan.patches.optics.focalLengthM = d.patches.optics.focalLengthM;
  r.plan.patches.optics.fNumber = d.patches.optics.fNumber;
  r.plan.patches.optics.workingDistanceM = d.patches.optics.workingDistanceM;
  r.plan.patches.optics.maxLineRateHz = d.patches.optics.maxLineRateHz;
  r.plan.patches.speedMps = d.patches.speedMps;
  if (!partSource_.isEmpty()) {
    QString reference = partSource_;
    if (!partSource_.startsWith(QLatin1String("demo:")) && !recipeFile.isEmpty()) {
      const QDir dir = QFileInfo(recipeFile).absoluteDir();
      const QString relative = dir.relativeFilePath(QFileInfo(partSource_).absoluteFilePath());
      if (!relative.startsWith(QLatin1String(".."))) reference = relative;
    }
    if (reference.toStdString() != r.cad.reference) r.cad.sha256.clear();
    r.cad.reference = reference.toStdString();
  }
  return r;
}

QString RecipeActions::resolvedCad(const core::Recipe& recipe, const QString& recipeFile) const {
  const QString ref = QString::fromStdString(recipe.cad.reference);
  if (ref.isEmpty() || ref.startsWith(QLatin1String("demo:")) || QFileInfo(ref).isAbsolute()) return ref;
  return QDir::cleanPath(QFileInfo(recipeFile).absoluteDir().filePath(ref));
}

void RecipeActions::applyToPlanDock(const core::Recipe& recipe) {
  const core::PlanParams& p = recipe.plan;
  struct Field {
    PlanParam param;
    double value;
    const char* key;
  };
  const Field fields[] = {
      {PlanParam::kGammaDeg, p.segmentation.gammaRad * 180.0 / kPi, "plan.gamma_deg"},
      {PlanParam::kBetaDeg, p.patches.betaRad * 180.0 / kPi, "plan.beta_deg"},
      {PlanParam::kSamples, static_cast<double>(p.sampling.count), "plan.samples"},
      {PlanParam::kSeed, static_cast<double>(p.sampling.seed), "plan.seed"},
      {PlanParam::kStrategy, p.segmentation.strategy == core::SegmentationStrategy::kPaper ? 1.0 : 0.0,
       "plan.strategy"},
      {PlanParam::kFocalLengthMm, p.patches.optics.focalLengthM * 1000.0, "plan.optics.focal_length_m"},
      {PlanParam::kFNumber, p.patches.optics.fNumber, "plan.optics.f_number"},
      {PlanParam::kWorkingDistanceMm, p.patches.optics.workingDistanceM * 1000.0,
       "plan.optics.working_distance_m"},
      {PlanParam::kSpeedMmPerS, p.patches.speedMps * 1000.0, "plan.speed_mps"},
  };
  for (const Field& f : fields) {
    dock_->setValue(f.param, f.value);
    const double shown = dock_->value(f.param);
    if (std::abs(shown - f.value) > 1e-6 * std::max(1.0, std::abs(f.value))) {
      warnings_ << tr("%1 = %2 is outside the Plan panel's range; the panel shows %3 and a save writes that.")
                       .arg(QString::fromLatin1(f.key), QLocale().toString(f.value, 'g', 6),
                            QLocale().toString(shown, 'g', 6));
    }
  }
  dock_->setMaxLineRateHz(p.patches.optics.maxLineRateHz);
}

bool RecipeActions::openPath(const QString& path) {
  auto allowed = access_->require(core::Permission::kRunScan, tr("open recipe %1").arg(path));
  if (!allowed) {
    const QString message = tr("Opening the recipe was refused: %1").arg(errorDetails(allowed.error()));
    emit actionRefused(message);
    showMessage(true, tr("Open Recipe"), message);
    return false;
  }
  auto loaded = core::loadRecipe(QFile::encodeName(path).toStdString());
  if (!loaded) {
    const QString message = tr("%1 The recipe in use is unchanged.\n\n%2")
                                .arg(errorCodeText(loaded.error().code), errorDetails(loaded.error()));
    core::logWarning(loaded.error().toString());
    emit openFailed(message);
    showMessage(true, tr("Open Recipe"), message);
    return false;
  }
  warnings_.clear();
  for (const std::string& w : loaded->warnings) warnings_ << QString::fromStdString(w);
  recipe_ = loaded->recipe;
  path_ = QFileInfo(path).absoluteFilePath();
  rememberDir(path_);
  applyToPlanDock(recipe_);
  core::logInfo("recipe opened: " + recipe_.partNumber + " version " + std::to_string(recipe_.version) +
                " from " + path_.toStdString());

  const QString cad = resolvedCad(recipe_, path_);
  if (!recipe_.cad.sha256.empty() && !cad.isEmpty()) {
    const std::string expected = recipe_.cad.sha256;
    const std::string ref = cad.toStdString();
    cadCheckWatcher_->setFuture(QtConcurrent::run([ref, expected]() -> QString {
      const auto hash = core::cadContentHash(ref);
      if (!hash) {
        return RecipeActions::tr("The recipe's CAD %1 cannot be checked: %2")
            .arg(QString::fromStdString(ref), errorDetails(hash.error()));
      }
      if (hash.value() != expected) {
        return RecipeActions::tr(
                   "The CAD %1 changed since the recipe was saved (SHA-256 differs); check the "
                   "plan before scanning.")
            .arg(QString::fromStdString(ref));
      }
      return {};
    }));
  }
  if (!warnings_.isEmpty()) {
    emit warningsShown(warnings_);
    showMessage(true, tr("Recipe Warnings"), warnings_.join(QLatin1Char('\n')));
  }
  emit recipeLoaded(QString::fromStdString(recipe_.partNumber), recipe_.version);
  if (!cad.isEmpty()) emit partSourceRequested(cad);
  return true;
}

bool RecipeActions::saveTo(const QString& path, const QString& partNumber) {
  if (isBusy()) {
    emit saveFailed(tr("A recipe save is still running."));
    return false;
  }
  core::Recipe r = buildRecipe(path, partNumber);
  const QString part = QString::fromStdString(r.partNumber);
  auto allowed =
      access_->require(core::Permission::kEditRecipe,
                       tr("save recipe %1").arg(part.isEmpty() ? QFileInfo(path).fileName() : part));
  if (!allowed) {
    const QString message =
        tr("Saving the recipe was refused; nothing was written.\n\n%1").arg(errorDetails(allowed.error()));
    emit actionRefused(message);
    showMessage(true, tr("Save Recipe"), message);
    return false;
  }
  if (auto valid = core::validateRecipe(r); !valid) {
    const QString message = tr("The recipe was not saved: %1").arg(errorDetails(valid.error()));
    emit saveFailed(message);
    showMessage(true, tr("Save Recipe"), message);
    return false;
  }
  pendingPath_ = QFileInfo(path).absoluteFilePath();
  const std::string file = QFile::encodeName(pendingPath_).toStdString();
  const std::string baseDir = QFile::encodeName(QFileInfo(pendingPath_).absolutePath()).toStdString();
  saveWatcher_->setFuture(QtConcurrent::run([r, file, baseDir]() mutable {
    auto outcome = std::make_shared<SaveOutcome>();
    auto hash = core::cadContentHash(r.cad.reference, baseDir);
    if (!hash) {
      outcome->version = hash.error().withContext("hashing the CAD of the recipe");
      return outcome;
    }
    r.cad.sha256 = hash.value();
    if (QFileInfo::exists(QString::fromStdString(file))) {
      auto old = core::loadRecipe(file);
      if (old) outcome->oldJson = core::recipeToJson(old->recipe);
    }
    outcome->version = core::saveRecipe(r, file);
    outcome->recipe = std::move(r);
    return outcome;
  }));
  return true;
}

void RecipeActions::onSaveFinished() {
  const std::shared_ptr<SaveOutcome> outcome = saveWatcher_->result();
  if (!outcome->version) {
    const QString message = tr("The recipe was not saved: %1").arg(errorDetails(outcome->version.error()));
    core::logWarning(outcome->version.error().toString());
    emit saveFailed(message);
    showMessage(true, tr("Save Recipe"), message);
    return;
  }
  recipe_ = outcome->recipe;
  path_ = pendingPath_;
  rememberDir(path_);
  const int version = outcome->version.value();
  const QString object =
      QStringLiteral("recipe:%1@%2").arg(QString::fromStdString(recipe_.partNumber)).arg(version);
  auto audited =
      access_->auditChange(QStringLiteral("recipe.save"), object, QString::fromStdString(outcome->oldJson),
                           QString::fromStdString(core::recipeToJson(recipe_)));
  if (!audited) {
    // The file is written; a missing audit row must not go unnoticed.
    core::logError("recipe saved but not audited: " + audited.error().toString());
    const QString message = tr("The recipe was saved, but the audit log could not be written: %1")
                                .arg(errorDetails(audited.error()));
    showMessage(true, tr("Save Recipe"), message);
  }
  core::logInfo("recipe saved: " + object.toStdString() + " to " + path_.toStdString());
  emit recipeSaved(path_, version);
}

void RecipeActions::open() {
  const QString path =
      QFileDialog::getOpenFileName(dialogParent_, tr("Open Recipe"), recipeDir(), fileFilter());
  if (!path.isEmpty()) openPath(path);
}

void RecipeActions::save() {
  if (path_.isEmpty()) {
    saveAs();
    return;
  }
  saveTo(path_);
}

void RecipeActions::saveAs() {
  // Refuse before asking for a file name, so an operator is not led through a dialog for nothing. saveTo()
  // checks again where the file is written.
  if (!access_->can(core::Permission::kEditRecipe)) {
    auto refused = access_->require(core::Permission::kEditRecipe,
                                    tr("save recipe %1").arg(QString::fromStdString(recipe_.partNumber)));
    if (!refused) {
      const QString message =
          tr("Saving the recipe was refused; nothing was written.\n\n%1").arg(errorDetails(refused.error()));
      emit actionRefused(message);
      showMessage(true, tr("Save Recipe"), message);
      return;
    }
  }
  QString part = QString::fromStdString(recipe_.partNumber);
  if (part.isEmpty()) {
    bool ok = false;
    part = QInputDialog::getText(dialogParent_, tr("Save Recipe As"),
                                 tr("Part number (the product id runs are filed under):"), QLineEdit::Normal,
                                 {}, &ok)
               .trimmed();
    if (!ok || part.isEmpty()) return;
  }
  const QString suggested = QDir(recipeDir()).filePath(part + QStringLiteral(".json"));
  const QString path =
      QFileDialog::getSaveFileName(dialogParent_, tr("Save Recipe As"), suggested, fileFilter());
  if (!path.isEmpty()) saveTo(path, part);
}

}  // namespace ui
}  // namespace specscan
