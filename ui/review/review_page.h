// The Review stage page: the engineer accepts or rejects each flagged defect of a run by hand.
// Left a gallery of crops (detection outline, class, size, score, decision badge) in severity order; right
// the full-resolution image (zoom, pan, overlay of every box) and the decision panel (accept / reject /
// unsure, reason code, comment, history, progress, part verdict, Close review). Keyboard first: A R U decide,
// N / P and the arrow keys move, Home / End, O overlay, F fit, Enter comment. The work is core::ReviewSession
// on ReviewJob's worker thread; this page only shows snapshots and sends requests.
#pragma once

#include <QString>
#include <QWidget>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/records/record_store.h"
#include "core/records/review.h"
#include "core/users/user_store.h"
#include "ui/review/review_job.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QListView;
class QPushButton;
class QTreeWidget;
class QKeyEvent;

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class DefectImageView;
class ReviewGalleryModel;

/// One defect for the 3D view's markers.
struct ReviewMarker {
  long long defectId = 0;
  bool hasPosition = false;
  double xM = 0.0, yM = 0.0, zM = 0.0;              ///< part frame, m
  bool hasAxis = false;                             ///< a scratch's long axis is known (axisA / axisB)
  Eigen::Vector3d axisA = Eigen::Vector3d::Zero();  ///< the axis' ends, part frame, m
  Eigen::Vector3d axisB = Eigen::Vector3d::Zero();
  std::optional<core::ReviewDecision> decision;  ///< newest decision; none = open
  QString defectClass;                           ///< "scratch", "pit", "dust", "other"
};

/// The Review stage page. GUI thread only.
class ReviewPage : public QWidget {
  Q_OBJECT

 public:
  explicit ReviewPage(QWidget* parent = nullptr);
  ~ReviewPage() override;

  /// The records database to review from, and the accounts for the permission check (null: no check, e.g.
  /// tests). Closes a run shown from another store. Does not wait for the worker, which shares ownership.
  void setStore(std::shared_ptr<core::RecordStore> store, std::shared_ptr<core::UserStore> users);
  /// The logged-in user. Decisions need a valid session; a changed user reopens the open run for them.
  void setSession(const core::Session& session);
  /// Opens a run for review (or only for reading). Asynchronous: ends in runOpened() or openFailed().
  void openRun(const QString& resultId, bool readOnly);
  /// Moves the gallery cursor to a defect (from the 3D view); unknown ids are ignored.
  void selectDefect(long long defectId);

  // ---- state, for the window and tests ----
  QString resultId() const;
  bool isOpen() const { return snapshot_ != nullptr; }
  bool isReadOnly() const;
  int currentIndex() const { return current_; }
  int itemCount() const;
  /// The defect id at a gallery position, or 0.
  long long defectIdAt(int index) const;
  QListView* gallery() const { return gallery_; }
  DefectImageView* detailView() const { return detail_; }
  QComboBox* reasonCombo() const { return reason_; }
  QLineEdit* commentEdit() const { return comment_; }
  QPushButton* closeButton() const { return closeButton_; }
  QString verdictText() const;
  QString progressText() const;
  /// The last hint or refusal shown under the decision buttons.
  QString hintText() const;
  QString bannerText() const;
  /// Every listed defect with its position and decision (for the 3D markers).
  std::vector<ReviewMarker> markers() const;
  /// The open review's snapshot (null when none).
  const ReviewSnapshot* snapshot() const { return snapshot_.get(); }
  /// Whether a decision or close is being stored.
  bool isBusy() const { return busy_; }

  /// Same as the keys A / R / U: decides on the current defect with the reason and comment shown.
  void decideCurrent(core::ReviewDecision decision);
  void moveTo(int index);
  void closeReview();

 signals:
  void runOpened(const QString& resultId);
  void openFailed(const QString& message);
  /// The gallery cursor moved; the position (part frame, m) is for the 3D marker highlight.
  void currentDefectChanged(long long defectId, bool hasPosition, double xM, double yM, double zM);
  /// A decision row is stored (`decision` is core::ReviewDecision as int).
  void decisionStored(long long defectId, int decision);
  void decisionFailed(const QString& message);
  /// The accounts refused a decision or the close (the window reports it as AccessControl does).
  void permissionDenied(const QString& message);
  /// The review was closed; `verdict` is core::Verdict as int.
  void reviewClosed(const QString& resultId, int verdict);
  /// Decisions changed (marker colours).
  void defectsChanged();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  bool handleKey(QKeyEvent* event);
  void retranslateUi();
  void applySnapshot(const ReviewSnapshot& snapshot);
  void showCurrent();
  void updatePanel();
  void updateControls();
  void setHint(const QString& text, bool problem);
  void requestDetailImage();
  const core::ReviewItem* currentItem() const;
  bool canDecide(QString* why) const;
  void onDecided(long long defectId, int decision, int nextOpen, const ReviewSnapshot& snapshot);

  ReviewJob* job_ = nullptr;
  std::shared_ptr<core::RecordStore> store_;
  std::shared_ptr<core::UserStore> users_;
  core::Session session_;
  std::unique_ptr<ReviewSnapshot> snapshot_;
  QString pendingResultId_;
  bool requestedReadOnly_ = false;
  int current_ = 0;
  bool busy_ = false;
  bool rejectNeedsReason_ = false;
  long long imageShownFor_ = 0;  ///< defect whose image the detail view holds / waits for

  QLabel* banner_ = nullptr;
  QLabel* title_ = nullptr;
  QListView* gallery_ = nullptr;
  ReviewGalleryModel* model_ = nullptr;
  DefectImageView* detail_ = nullptr;
  QLabel* info_ = nullptr;
  QPushButton* acceptButton_ = nullptr;
  QPushButton* rejectButton_ = nullptr;
  QPushButton* unsureButton_ = nullptr;
  QLabel* reasonLabel_ = nullptr;
  QComboBox* reason_ = nullptr;
  QLabel* commentLabel_ = nullptr;
  QLineEdit* comment_ = nullptr;
  QLabel* hint_ = nullptr;
  QLabel* historyLabel_ = nullptr;
  QTreeWidget* history_ = nullptr;
  QLabel* progress_ = nullptr;
  QLabel* verdict_ = nullptr;
  QPushButton* closeButton_ = nullptr;
  QLabel* keysHelp_ = nullptr;
};

/// Translated names for display: a reason code ("reflection" -> "Reflection"), a decision, a verdict, a
/// defect class. Unknown codes come back as given.
QString reviewReasonText(const std::string& code);
QString reviewDecisionText(core::ReviewDecision decision);
QString reviewVerdictText(core::Verdict verdict);
QString defectClassText(const std::string& defectClass);

}  // namespace ui
}  // namespace specscan
