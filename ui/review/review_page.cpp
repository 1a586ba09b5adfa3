#include "ui/review/review_page.h"

#include <QAbstractListModel>
#include <QComboBox>
#include <QDateTime>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QLocale>
#include <QPainter>
#include <QPushButton>
#include <QSplitter>
#include <QStyledItemDelegate>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/common/local_time.h"
#include "ui/review/defect_image_view.h"

namespace specscan {
namespace ui {

QString reviewReasonText(const std::string& code) {
  if (code == "scratch") return ReviewPage::tr("Scratch");
  if (code == "dent") return ReviewPage::tr("Dent");
  if (code == "dust") return ReviewPage::tr("Dust");
  if (code == "reflection") return ReviewPage::tr("Reflection");
  if (code == "edge") return ReviewPage::tr("Edge");
  if (code == "other") return ReviewPage::tr("Other");
  return QString::fromStdString(code);
}

QString reviewDecisionText(core::ReviewDecision decision) {
  switch (decision) {
    case core::ReviewDecision::kAccept:
      return ReviewPage::tr("Accepted (real defect)");
    case core::ReviewDecision::kReject:
      return ReviewPage::tr("Rejected (false alarm)");
    case core::ReviewDecision::kUnsure:
      return ReviewPage::tr("Unsure");
  }
  return {};
}

QString reviewVerdictText(core::Verdict verdict) {
  switch (verdict) {
    case core::Verdict::kPass:
      return ReviewPage::tr("PASS");
    case core::Verdict::kFail:
      return ReviewPage::tr("FAIL");
    case core::Verdict::kUndecided:
      return ReviewPage::tr("undecided");
  }
  return {};
}

QString defectClassText(const std::string& defectClass) {
  if (defectClass == "scratch") return ReviewPage::tr("scratch");
  if (defectClass == "pit") return ReviewPage::tr("pit");
  if (defectClass == "dust") return ReviewPage::tr("dust");
  if (defectClass == "other") return ReviewPage::tr("other");
  return QString::fromStdString(defectClass);
}

namespace {

/// Short badge text and colour of a decision (core::ReviewDecision as int, -1 = open); colour marks the
/// state, the text says it.
QString badgeText(int decision) {
  if (decision == static_cast<int>(core::ReviewDecision::kAccept)) return ReviewPage::tr("Accepted");
  if (decision == static_cast<int>(core::ReviewDecision::kReject)) return ReviewPage::tr("Rejected");
  if (decision == static_cast<int>(core::ReviewDecision::kUnsure)) return ReviewPage::tr("Unsure");
  return ReviewPage::tr("Open");
}

QColor badgeColour(int decision) {
  if (decision == static_cast<int>(core::ReviewDecision::kAccept)) return QColor(30, 140, 60);
  if (decision == static_cast<int>(core::ReviewDecision::kReject)) return QColor(120, 120, 120);
  if (decision == static_cast<int>(core::ReviewDecision::kUnsure)) return QColor(230, 150, 0);
  return QColor(200, 40, 40);
}

QRect boxOf(const core::DefectRecord& d) {
  return QRect(d.boxX, d.boxY, d.boxWidth, d.boxHeight);
}

}  // namespace

/// The gallery's items (severity order) and their crops.
class ReviewGalleryModel : public QAbstractListModel {
 public:
  enum Role { kCropRole = Qt::UserRole + 1, kProblemRole, kDecisionRole, kLineRole, kCropDoneRole };

  explicit ReviewGalleryModel(QObject* parent) : QAbstractListModel(parent) {}

  void setItems(const std::vector<core::ReviewItem>& items, bool keepCrops) {
    beginResetModel();
    items_ = items;
    if (!keepCrops) crops_.clear();
    endResetModel();
  }
  void updateItems(const std::vector<core::ReviewItem>& items) {
    if (items.size() != items_.size()) return setItems(items, true);
    items_ = items;
    if (!items_.empty()) emit dataChanged(index(0), index(static_cast<int>(items_.size()) - 1));
  }
  void addCrops(const std::vector<DefectCrop>& crops) {
    for (const DefectCrop& c : crops) crops_[c.defectId] = c;
    if (!items_.empty()) emit dataChanged(index(0), index(static_cast<int>(items_.size()) - 1));
  }
  const core::ReviewItem* item(int row) const {
    return row >= 0 && row < static_cast<int>(items_.size()) ? &items_[static_cast<size_t>(row)] : nullptr;
  }
  int cropCount() const { return static_cast<int>(crops_.size()); }

  int rowCount(const QModelIndex& parent = {}) const override {
    return parent.isValid() ? 0 : static_cast<int>(items_.size());
  }

  QVariant data(const QModelIndex& index, int role) const override {
    const core::ReviewItem* it = item(index.row());
    if (!it) return {};
    const core::DefectRecord& d = it->defect.defect;
    const auto crop = crops_.find(it->defect.id);
    switch (role) {
      case Qt::DisplayRole:
      case kLineRole:
        return ReviewPage::tr("%1  %2 mm  %3")
            .arg(defectClassText(d.defectClass), QLocale().toString(d.sizeMm, 'f', 2),
                 QLocale().toString(d.score, 'f', 2));
      case Qt::ToolTipRole:
        return ReviewPage::tr("Defect %1, patch %2: %3, %4 mm, score %5 (severity %6)")
            .arg(it->defect.id)
            .arg(it->defect.patchIndex)
            .arg(defectClassText(d.defectClass), QLocale().toString(d.sizeMm, 'f', 2),
                 QLocale().toString(d.score, 'f', 2), QLocale().toString(it->severity, 'g', 3));
      case kCropRole:
        return crop == crops_.end() ? QVariant() : QVariant(crop->second.image);
      case kCropDoneRole:
        return crop != crops_.end();
      case kProblemRole:
        return crop == crops_.end() ? QString() : crop->second.problem;
      case kDecisionRole:
        return it->defect.reviewDecision ? static_cast<int>(*it->defect.reviewDecision) : -1;
      default:
        return {};
    }
  }

 private:
  std::vector<core::ReviewItem> items_;
  std::map<long long, DefectCrop> crops_;
};

namespace {

/// Paints one gallery cell: the crop (or why there is none), one text line and the decision badge.
class ReviewGalleryDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex&) const override {
    const int line = option.fontMetrics.height();
    return {ReviewJob::kCropSize + 44, ReviewJob::kCropSize + 2 * line + 18};
  }

  void paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const override {
    p->save();
    const QRect r = option.rect.adjusted(2, 2, -2, -2);
    const bool selected = option.state & QStyle::State_Selected;
    p->fillRect(r, selected ? option.palette.highlight() : option.palette.base());
    const int decision = index.data(ReviewGalleryModel::kDecisionRole).toInt();
    const QRect cropRect(r.x() + (r.width() - ReviewJob::kCropSize) / 2, r.y() + 4, ReviewJob::kCropSize,
                         ReviewJob::kCropSize);
    p->fillRect(cropRect, QColor(30, 30, 34));
    const QImage crop = index.data(ReviewGalleryModel::kCropRole).value<QImage>();
    p->setPen(QColor(220, 220, 220));
    if (!crop.isNull()) {
      const QPoint at(cropRect.x() + (cropRect.width() - crop.width()) / 2,
                      cropRect.y() + (cropRect.height() - crop.height()) / 2);
      p->drawImage(at, crop);
    } else if (index.data(ReviewGalleryModel::kCropDoneRole).toBool()) {
      p->drawText(cropRect.adjusted(6, 6, -6, -6), Qt::AlignCenter | Qt::TextWordWrap,
                  ReviewPage::tr("image not available"));
    } else {
      p->drawText(cropRect, Qt::AlignCenter, ReviewPage::tr("loading…"));
    }
    // Open defects get a red outline around the crop as well as the "Open" badge.
    if (decision < 0) {
      p->setPen(QPen(badgeColour(decision), 2));
      p->drawRect(cropRect.adjusted(-1, -1, 0, 0));
    }
    const int line = option.fontMetrics.height();
    p->setPen(selected ? option.palette.highlightedText().color() : option.palette.text().color());
    const QRect textRect(r.x() + 4, cropRect.bottom() + 4, r.width() - 8, line);
    p->drawText(textRect, Qt::AlignLeft | Qt::AlignVCenter,
                option.fontMetrics.elidedText(index.data(ReviewGalleryModel::kLineRole).toString(),
                                              Qt::ElideRight, textRect.width()));
    const QString badge = badgeText(decision);
    const int bw = option.fontMetrics.horizontalAdvance(badge) + 12;
    const QRect badgeRect(r.x() + 4, textRect.bottom() + 3, bw, line + 2);
    p->setRenderHint(QPainter::Antialiasing);
    p->setPen(Qt::NoPen);
    p->setBrush(badgeColour(decision));
    p->drawRoundedRect(badgeRect, 4, 4);
    p->setPen(Qt::white);
    p->drawText(badgeRect, Qt::AlignCenter, badge);
    p->setPen(selected ? option.palette.highlightedText().color() : option.palette.text().color());
    p->drawText(QRect(badgeRect.right() + 6, badgeRect.y(), r.right() - badgeRect.right() - 8, line + 2),
                Qt::AlignRight | Qt::AlignVCenter, QStringLiteral("#%1").arg(index.row() + 1));
    p->restore();
  }
};

}  // namespace

ReviewPage::ReviewPage(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("reviewPage"));
  job_ = new ReviewJob(this);

  banner_ = new QLabel(this);
  banner_->setObjectName(QStringLiteral("reviewBanner"));
  banner_->setWordWrap(true);
  banner_->setStyleSheet(QStringLiteral("QLabel { background: #fff3cd; color: #5c4400; padding: 6px; }"));
  banner_->hide();
  title_ = new QLabel(this);
  title_->setObjectName(QStringLiteral("reviewTitle"));
  title_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  model_ = new ReviewGalleryModel(this);
  gallery_ = new QListView(this);
  gallery_->setObjectName(QStringLiteral("reviewGallery"));
  gallery_->setViewMode(QListView::IconMode);
  gallery_->setFlow(QListView::LeftToRight);
  gallery_->setWrapping(true);
  gallery_->setResizeMode(QListView::Adjust);
  gallery_->setMovement(QListView::Static);
  gallery_->setUniformItemSizes(true);
  gallery_->setSelectionMode(QAbstractItemView::SingleSelection);
  gallery_->setSpacing(4);
  gallery_->setModel(model_);
  gallery_->setItemDelegate(new ReviewGalleryDelegate(gallery_));
  gallery_->setMinimumWidth(ReviewJob::kCropSize + 52 + 24);  // one column; wider windows get more
  gallery_->installEventFilter(this);

  detail_ = new DefectImageView(this);
  detail_->setObjectName(QStringLiteral("reviewDetail"));
  detail_->installEventFilter(this);
  info_ = new QLabel(this);
  info_->setObjectName(QStringLiteral("reviewDefectInfo"));
  info_->setWordWrap(true);

  acceptButton_ = new QPushButton(this);
  acceptButton_->setObjectName(QStringLiteral("acceptButton"));
  rejectButton_ = new QPushButton(this);
  rejectButton_->setObjectName(QStringLiteral("rejectButton"));
  unsureButton_ = new QPushButton(this);
  unsureButton_->setObjectName(QStringLiteral("unsureButton"));
  for (QPushButton* b : {acceptButton_, rejectButton_, unsureButton_}) {
    b->setFocusPolicy(Qt::NoFocus);  // keys stay with the gallery
    b->installEventFilter(this);
  }
  reasonLabel_ = new QLabel(this);
  reason_ = new QComboBox(this);
  reason_->setObjectName(QStringLiteral("reasonCombo"));
  commentLabel_ = new QLabel(this);
  comment_ = new QLineEdit(this);
  comment_->setObjectName(QStringLiteral("commentEdit"));
  comment_->installEventFilter(this);
  hint_ = new QLabel(this);
  hint_->setObjectName(QStringLiteral("reviewHint"));
  hint_->setWordWrap(true);
  historyLabel_ = new QLabel(this);
  history_ = new QTreeWidget(this);
  history_->setObjectName(QStringLiteral("reviewHistory"));
  history_->setRootIsDecorated(false);
  history_->setColumnCount(5);
  history_->setFocusPolicy(Qt::NoFocus);
  history_->setMaximumHeight(120);
  history_->header()->setStretchLastSection(true);
  for (int c = 0; c < 4; ++c) history_->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  progress_ = new QLabel(this);
  progress_->setObjectName(QStringLiteral("reviewProgress"));
  verdict_ = new QLabel(this);
  verdict_->setObjectName(QStringLiteral("reviewVerdict"));
  QFont bold = verdict_->font();
  bold.setBold(true);
  verdict_->setFont(bold);
  closeButton_ = new QPushButton(this);
  closeButton_->setObjectName(QStringLiteral("closeReviewButton"));
  closeButton_->setFocusPolicy(Qt::NoFocus);
  keysHelp_ = new QLabel(this);
  keysHelp_->setWordWrap(true);
  keysHelp_->setStyleSheet(QStringLiteral("QLabel { color: palette(mid); }"));

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(acceptButton_);
  buttons->addWidget(rejectButton_);
  buttons->addWidget(unsureButton_);
  auto* form = new QFormLayout;
  form->addRow(reasonLabel_, reason_);
  form->addRow(commentLabel_, comment_);
  auto* summary = new QHBoxLayout;
  summary->addWidget(progress_);
  summary->addStretch();
  summary->addWidget(verdict_);
  summary->addWidget(closeButton_);

  auto* right = new QWidget(this);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(detail_, 1);
  rightLayout->addWidget(info_);
  rightLayout->addLayout(buttons);
  rightLayout->addLayout(form);
  rightLayout->addWidget(hint_);
  rightLayout->addWidget(historyLabel_);
  rightLayout->addWidget(history_);
  rightLayout->addLayout(summary);
  rightLayout->addWidget(keysHelp_);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(gallery_);
  splitter->addWidget(right);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 3);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(banner_);
  layout->addWidget(title_);
  layout->addWidget(splitter, 1);

  connect(gallery_->selectionModel(), &QItemSelectionModel::currentChanged, this,
          [this](const QModelIndex& index) {
            if (index.isValid() && index.row() != current_) moveTo(index.row());
          });
  connect(acceptButton_, &QPushButton::clicked, this,
          [this] { decideCurrent(core::ReviewDecision::kAccept); });
  connect(rejectButton_, &QPushButton::clicked, this,
          [this] { decideCurrent(core::ReviewDecision::kReject); });
  connect(unsureButton_, &QPushButton::clicked, this,
          [this] { decideCurrent(core::ReviewDecision::kUnsure); });
  connect(closeButton_, &QPushButton::clicked, this, &ReviewPage::closeReview);
  // A reason picked after "R needs a reason" completes the rejection.
  connect(reason_, QOverload<int>::of(&QComboBox::activated), this, [this](int index) {
    if (rejectNeedsReason_ && index > 0) {
      rejectNeedsReason_ = false;
      gallery_->setFocus();
      decideCurrent(core::ReviewDecision::kReject);
    }
  });
  connect(comment_, &QLineEdit::returnPressed, this, [this] { gallery_->setFocus(); });

  connect(job_, &ReviewJob::opened, this, [this](const ReviewSnapshot& s) {
    const bool sameRun = snapshot_ && snapshot_->resultId == s.resultId;
    const long long keep = sameRun ? defectIdAt(current_) : 0;
    snapshot_ = std::make_unique<ReviewSnapshot>(s);
    model_->setItems(s.items, false);
    job_->requestCrops(s);
    imageShownFor_ = 0;
    busy_ = false;
    rejectNeedsReason_ = false;
    int at = 0;
    for (size_t i = 0; i < s.items.size(); ++i)
      if (s.items[i].defect.id == keep) at = static_cast<int>(i);
    current_ = -1;
    setHint({}, false);
    updateControls();
    moveTo(at);
    updatePanel();
    updateControls();
    emit runOpened(QString::fromStdString(s.resultId));
    emit defectsChanged();
  });
  connect(job_, &ReviewJob::openFailed, this, [this](const QString& message) {
    snapshot_.reset();
    model_->setItems({}, false);
    detail_->setMessage(tr("The run could not be opened for review."));
    banner_->setText(tr("The run could not be opened for review: %1").arg(message));
    banner_->show();
    updatePanel();
    updateControls();
    emit openFailed(message);
  });
  connect(job_, &ReviewJob::decided, this, &ReviewPage::onDecided);
  connect(job_, &ReviewJob::decisionFailed, this, [this](long long, const QString& message) {
    busy_ = false;
    setHint(tr("The decision was not stored: %1").arg(message), true);
    updateControls();
    emit decisionFailed(message);
  });
  connect(job_, &ReviewJob::closed, this, [this](int verdict, const ReviewSnapshot& s) {
    busy_ = false;
    applySnapshot(s);
    setHint(tr("Review closed: the part verdict %1 is stored.")
                .arg(reviewVerdictText(static_cast<core::Verdict>(verdict))),
            false);
    emit reviewClosed(QString::fromStdString(s.resultId), verdict);
  });
  connect(job_, &ReviewJob::closeFailed, this, [this](const QString& message) {
    busy_ = false;
    setHint(tr("The review was not closed: %1").arg(message), true);
    updateControls();
    emit decisionFailed(message);
  });
  connect(job_, &ReviewJob::permissionRefused, this, &ReviewPage::permissionDenied);
  connect(job_, &ReviewJob::cropsReady, this,
          [this](const std::vector<DefectCrop>& crops) { model_->addCrops(crops); });
  connect(job_, &ReviewJob::imageReady, this,
          [this](long long defectId, std::shared_ptr<const QImage> image, const QString& problem) {
            const core::ReviewItem* it = currentItem();
            if (!it || it->defect.id != defectId) return;  // the cursor moved on meanwhile
            if (!image) {
              detail_->setMessage(tr("image not available\n%1").arg(problem));
              return;
            }
            // Every defect box of the same image, so the overlay shows neighbours too.
            std::vector<QRect> boxes;
            int current = -1;
            for (const core::ReviewItem& other : snapshot_->items) {
              if (!other.image || other.image->id != it->image->id) continue;
              if (other.defect.id == defectId) current = static_cast<int>(boxes.size());
              boxes.push_back(boxOf(other.defect.defect));
            }
            detail_->setImage(std::move(image), boxes, current);
          });

  retranslateUi();
  updatePanel();
  updateControls();
  detail_->setMessage(tr("Open a finished run to review its defects."));
}

ReviewPage::~ReviewPage() = default;

void ReviewPage::retranslateUi() {
  acceptButton_->setText(tr("&Accept (A)"));
  acceptButton_->setToolTip(tr("A real defect"));
  rejectButton_->setText(tr("&Reject (R)"));
  rejectButton_->setToolTip(tr("A false alarm; needs a reason"));
  unsureButton_->setText(tr("&Unsure (U)"));
  unsureButton_->setToolTip(tr("Ask someone else; does not complete the review"));
  reasonLabel_->setText(tr("Reason:"));
  commentLabel_->setText(tr("Comment:"));
  comment_->setPlaceholderText(tr("Optional comment (Enter to edit, Enter again to return)"));
  const int keep = std::max(0, reason_->currentIndex());
  reason_->clear();
  reason_->addItem(tr("(no reason)"), QString());
  for (const std::string& code : core::reviewReasonCodes())
    reason_->addItem(reviewReasonText(code), QString::fromStdString(code));
  reason_->setCurrentIndex(std::min(keep, reason_->count() - 1));
  historyLabel_->setText(tr("Decisions on this defect:"));
  history_->setHeaderLabels({tr("Time"), tr("User"), tr("Decision"), tr("Reason"), tr("Comment")});
  closeButton_->setText(tr("Close review"));
  keysHelp_->setText(
      tr("Keys: A accept, R reject, U unsure, N / P or arrows next / previous, Home / End, "
         "O overlay, F fit, +/- zoom, Enter comment"));
  updatePanel();
  updateControls();
}

void ReviewPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void ReviewPage::setStore(std::shared_ptr<core::RecordStore> store, std::shared_ptr<core::UserStore> users) {
  if (store != store_) job_->release();
  if (store != store_ && snapshot_) {
    snapshot_.reset();
    model_->setItems({}, false);
    detail_->setMessage(tr("Open a finished run to review its defects."));
    updatePanel();
    updateControls();
  }
  store_ = std::move(store);
  users_ = std::move(users);
}

void ReviewPage::setSession(const core::Session& session) {
  const bool changed = session.user != session_.user || session.valid() != session_.valid();
  session_ = session;
  // The review records who decided: another user gets the run reopened under their name.
  if (changed && snapshot_ && !requestedReadOnly_)
    openRun(QString::fromStdString(snapshot_->resultId), false);
  updateControls();
}

void ReviewPage::openRun(const QString& resultId, bool readOnly) {
  pendingResultId_ = resultId;
  requestedReadOnly_ = readOnly;
  busy_ = false;
  detail_->setMessage(tr("Opening run %1…").arg(resultId));
  job_->open(store_, resultId.toStdString(), session_.valid() ? session_.user : std::string(), readOnly);
}

QString ReviewPage::resultId() const {
  return snapshot_ ? QString::fromStdString(snapshot_->resultId) : QString();
}
bool ReviewPage::isReadOnly() const {
  return !snapshot_ || snapshot_->readOnly;
}
int ReviewPage::itemCount() const {
  return snapshot_ ? static_cast<int>(snapshot_->items.size()) : 0;
}
long long ReviewPage::defectIdAt(int index) const {
  if (!snapshot_ || index < 0 || index >= static_cast<int>(snapshot_->items.size())) return 0;
  return snapshot_->items[static_cast<size_t>(index)].defect.id;
}
QString ReviewPage::verdictText() const {
  return verdict_->text();
}
QString ReviewPage::progressText() const {
  return progress_->text();
}
QString ReviewPage::hintText() const {
  return hint_->text();
}
QString ReviewPage::bannerText() const {
  return banner_->isVisibleTo(this) ? banner_->text() : QString();
}

const core::ReviewItem* ReviewPage::currentItem() const {
  if (!snapshot_ || current_ < 0 || current_ >= static_cast<int>(snapshot_->items.size())) return nullptr;
  return &snapshot_->items[static_cast<size_t>(current_)];
}

std::vector<ReviewMarker> ReviewPage::markers() const {
  std::vector<ReviewMarker> out;
  if (!snapshot_) return out;
  for (const core::ReviewItem& it : snapshot_->items) {
    ReviewMarker m;
    m.defectId = it.defect.id;
    m.hasPosition = it.defect.defect.hasPosition;
    m.xM = it.defect.defect.position.x();
    m.yM = it.defect.defect.position.y();
    m.zM = it.defect.defect.position.z();
    m.hasAxis = it.defect.defect.hasAxis;
    m.axisA = it.defect.defect.axisA;
    m.axisB = it.defect.defect.axisB;
    m.decision = it.defect.reviewDecision;
    m.defectClass = QString::fromStdString(it.defect.defect.defectClass);
    out.push_back(m);
  }
  return out;
}

void ReviewPage::selectDefect(long long defectId) {
  if (!snapshot_) return;
  for (size_t i = 0; i < snapshot_->items.size(); ++i)
    if (snapshot_->items[i].defect.id == defectId) return moveTo(static_cast<int>(i));
}

void ReviewPage::moveTo(int index) {
  const int n = itemCount();
  if (n == 0) return;
  index = std::clamp(index, 0, n - 1);
  if (index == current_) return;
  current_ = index;
  rejectNeedsReason_ = false;
  const QModelIndex mi = model_->index(current_);
  if (gallery_->currentIndex() != mi) gallery_->setCurrentIndex(mi);
  gallery_->scrollTo(mi);
  showCurrent();
  const core::ReviewItem* it = currentItem();
  emit currentDefectChanged(it->defect.id, it->defect.defect.hasPosition, it->defect.defect.position.x(),
                            it->defect.defect.position.y(), it->defect.defect.position.z());
}

void ReviewPage::showCurrent() {
  const core::ReviewItem* it = currentItem();
  if (!it) return;
  // The stored reason and comment of the newest decision, so a change starts from them.
  const int reasonIndex = reason_->findData(QString::fromStdString(it->reasonCode));
  reason_->setCurrentIndex(std::max(0, reasonIndex));
  comment_->setText(QString::fromStdString(it->comment));
  setHint({}, false);
  requestDetailImage();
  updatePanel();
}

void ReviewPage::requestDetailImage() {
  const core::ReviewItem* it = currentItem();
  if (!it) return;
  if (imageShownFor_ == it->defect.id) return;
  imageShownFor_ = it->defect.id;
  if (!it->image) {
    detail_->setMessage(tr("image not available\nthe defect has no stored image"));
    return;
  }
  // Another image than the one shown: say so until the job delivers it (the same one stays shown).
  const bool sameImage = detail_->hasImage() && detail_->image()->width() == it->image->width &&
                         detail_->image()->height() == it->image->height;
  if (!sameImage) detail_->setMessage(tr("Loading image…"));
  job_->requestImage(it->defect.id, snapshot_->imageRoot + "/" + it->image->relativePath);
}

void ReviewPage::updatePanel() {
  const core::ReviewItem* it = currentItem();
  if (!snapshot_) {
    title_->setText(tr("No run open for review."));
    progress_->setText(QString());
    verdict_->setText(QString());
    info_->setText(QString());
    history_->clear();
    return;
  }
  const core::RunSummary& run = snapshot_->run;
  title_->setText(
      tr("Run %1 — serial %2, part %3, %4")
          .arg(QString::fromStdString(run.resultId),
               run.part.serialNumber.empty() ? tr("(none)") : QString::fromStdString(run.part.serialNumber),
               QString::fromStdString(run.part.productId), localTimeText(run.creationTimeUtc)));
  const core::ReviewProgress& p = snapshot_->progress;
  progress_->setText(tr("%1 of %2 decided (%3 accepted, %4 rejected, %5 unsure, %6 open)")
                         .arg(p.accepted + p.rejected)
                         .arg(p.total)
                         .arg(p.accepted)
                         .arg(p.rejected)
                         .arg(p.unsure)
                         .arg(p.open));
  QString verdict = tr("Part verdict: %1").arg(reviewVerdictText(snapshot_->verdict));
  if (run.reviewedVerdict)
    verdict += tr(" (reviewed %1 by %2)")
                   .arg(reviewVerdictText(*run.reviewedVerdict), QString::fromStdString(run.reviewUser));
  verdict_->setText(verdict);
  verdict_->setStyleSheet(
      snapshot_->verdict == core::Verdict::kFail ? QStringLiteral("QLabel { color: #b00020; }") : QString());
  history_->clear();
  if (!it) {
    info_->setText(snapshot_->items.empty() ? tr("This run has no flagged defects to review.") : QString());
    return;
  }
  const core::DefectRecord& d = it->defect.defect;
  QString where = d.hasPosition ? tr("at x %1, y %2, z %3 mm on the part")
                                      .arg(QLocale().toString(d.position.x() * 1000.0, 'f', 1),
                                           QLocale().toString(d.position.y() * 1000.0, 'f', 1),
                                           QLocale().toString(d.position.z() * 1000.0, 'f', 1))
                                : tr("position on the part not mapped");
  info_->setText(
      tr("Defect %1 of %2 (id %3, patch %4): %5, %6 mm, score %7, %8. Decision: %9")
          .arg(current_ + 1)
          .arg(snapshot_->items.size())
          .arg(it->defect.id)
          .arg(it->defect.patchIndex)
          .arg(defectClassText(d.defectClass), QLocale().toString(d.sizeMm, 'f', 2),
               QLocale().toString(d.score, 'f', 2), where,
               it->defect.reviewDecision ? reviewDecisionText(*it->defect.reviewDecision) : tr("open")));
  for (auto h = it->history.rbegin(); h != it->history.rend(); ++h) {
    auto* row = new QTreeWidgetItem(history_);
    row->setText(0, localTimeText(h->timeUtc));
    row->setToolTip(0, QString::fromStdString(h->timeUtc));
    row->setText(1, QString::fromStdString(h->review.user));
    row->setText(2, reviewDecisionText(h->review.decision));
    row->setText(3, h->review.reasonCode.empty() ? QString() : reviewReasonText(h->review.reasonCode));
    row->setText(4, QString::fromStdString(h->review.comment));
  }
}

bool ReviewPage::canDecide(QString* why) const {
  if (!snapshot_) {
    *why = tr("No run is open for review.");
    return false;
  }
  if (snapshot_->readOnly && (requestedReadOnly_ || session_.valid())) {
    *why = tr("This run is open read-only: decisions cannot be changed here.");
    return false;
  }
  if (!session_.valid() || snapshot_->readOnly) {
    *why = tr("No user is logged in: log in to record review decisions.");
    return false;
  }
  return true;
}

void ReviewPage::updateControls() {
  QString why;
  const bool can = canDecide(&why);
  const bool haveItem = currentItem() != nullptr;
  for (QWidget* w :
       std::initializer_list<QWidget*>{acceptButton_, rejectButton_, unsureButton_, reason_, comment_})
    w->setEnabled(can && haveItem && !busy_);
  closeButton_->setEnabled(can && !busy_ && snapshot_ && snapshot_->complete);
  if (snapshot_ && !can) {
    banner_->setText(why);
    banner_->show();
  } else if (snapshot_) {
    banner_->hide();
  }
}

void ReviewPage::setHint(const QString& text, bool problem) {
  hint_->setText(text);
  hint_->setStyleSheet(problem ? QStringLiteral("QLabel { color: #b00020; }") : QString());
}

void ReviewPage::decideCurrent(core::ReviewDecision decision) {
  QString why;
  if (!canDecide(&why)) {
    setHint(why, true);
    emit decisionFailed(why);
    return;
  }
  const core::ReviewItem* it = currentItem();
  if (!it) return;
  if (busy_) {
    setHint(tr("Still storing the previous decision; press the key again in a moment."), false);
    return;
  }
  const QString reason = reason_->currentData().toString();
  if (decision == core::ReviewDecision::kReject && reason.isEmpty()) {
    rejectNeedsReason_ = true;
    reason_->setFocus();
    setHint(tr("A rejection (false alarm) needs a reason: choose one in the list, then press R again."),
            true);
    return;
  }
  busy_ = true;
  updateControls();
  setHint(tr("Storing…"), false);
  job_->decide(it->defect.id, current_, decision, reason.toStdString(),
               comment_->text().trimmed().toStdString(), session_, users_);
}

void ReviewPage::onDecided(long long defectId, int decision, int nextOpen, const ReviewSnapshot& snapshot) {
  busy_ = false;
  applySnapshot(snapshot);
  setHint(tr("Stored: %1.").arg(reviewDecisionText(static_cast<core::ReviewDecision>(decision))), false);
  emit decisionStored(defectId, decision);
  emit defectsChanged();
  if (nextOpen >= 0) moveTo(nextOpen);
}

void ReviewPage::applySnapshot(const ReviewSnapshot& snapshot) {
  const long long keep = defectIdAt(current_);
  snapshot_ = std::make_unique<ReviewSnapshot>(snapshot);
  model_->updateItems(snapshot_->items);
  for (size_t i = 0; i < snapshot_->items.size(); ++i)
    if (snapshot_->items[i].defect.id == keep) current_ = static_cast<int>(i);
  updatePanel();
  updateControls();
}

void ReviewPage::closeReview() {
  QString why;
  if (!canDecide(&why)) {
    setHint(why, true);
    emit decisionFailed(why);
    return;
  }
  if (busy_) return;
  if (!snapshot_->complete) {
    setHint(tr("Every defect needs a decision (accept or reject) before the review can be closed."), true);
    return;
  }
  busy_ = true;
  updateControls();
  job_->close(session_, users_);
}

bool ReviewPage::handleKey(QKeyEvent* event) {
  if (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) return false;
  switch (event->key()) {
    case Qt::Key_A:
      decideCurrent(core::ReviewDecision::kAccept);
      return true;
    case Qt::Key_R:
      decideCurrent(core::ReviewDecision::kReject);
      return true;
    case Qt::Key_U:
      decideCurrent(core::ReviewDecision::kUnsure);
      return true;
    case Qt::Key_N:
    case Qt::Key_Right:
    case Qt::Key_Down:
      moveTo(current_ + 1);
      return true;
    case Qt::Key_P:
    case Qt::Key_Left:
    case Qt::Key_Up:
      moveTo(current_ - 1);
      return true;
    case Qt::Key_Home:
      moveTo(0);
      return true;
    case Qt::Key_End:
      moveTo(itemCount() - 1);
      return true;
    case Qt::Key_O:
      detail_->setOverlayVisible(!detail_->overlayVisible());
      return true;
    case Qt::Key_F:
      detail_->fitImage();
      return true;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      detail_->zoomIn();
      return true;
    case Qt::Key_Minus:
      detail_->zoomOut();
      return true;
    case Qt::Key_Return:
    case Qt::Key_Enter:
      if (comment_->isEnabled()) comment_->setFocus();
      return true;
    default:
      return false;
  }
}

bool ReviewPage::eventFilter(QObject* watched, QEvent* event) {
  if (watched == comment_) {
    if (event->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
      gallery_->setFocus();
      return true;
    }
    return QWidget::eventFilter(watched, event);
  }
  if (event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress) {
    auto* key = static_cast<QKeyEvent*>(event);
    if (event->type() == QEvent::ShortcutOverride) {
      // Our single keys win over window shortcuts while the gallery or the image has focus.
      const int k = key->key();
      if (!(key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) &&
          (k == Qt::Key_A || k == Qt::Key_R || k == Qt::Key_U || k == Qt::Key_N || k == Qt::Key_P ||
           k == Qt::Key_O || k == Qt::Key_F)) {
        event->accept();
        return true;
      }
      return false;
    }
    if (handleKey(key)) return true;
  }
  return QWidget::eventFilter(watched, event);
}

void ReviewPage::keyPressEvent(QKeyEvent* event) {
  if (!handleKey(event)) QWidget::keyPressEvent(event);
}

}  // namespace ui
}  // namespace specscan
