// The Review stage page on a run written straight into a scratch records database: gallery in severity
// order, the keyboard flow (A, R with its reason prompt, U, N / P), append-only decisions with user and UTC
// time, the verdict and Close review, read-only runs, the 3D selection link, a missing image file, and a
// reviewer who is not logged in. Needs an X display (run under xvfb-run).
#include <QBuffer>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QLineEdit>
#include <QListView>
#include <QPainter>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>
#include <memory>

#include "core/inspection/image.h"
#include "core/records/record_store.h"
#include "core/records/review.h"
#include "core/users/user_store.h"
#include "ui/review/defect_image_view.h"
#include "ui/review/review_page.h"
#include "ui_test_support.h"

using specscan::core::DefectRecord;
using specscan::core::ReviewDecision;
using specscan::core::Verdict;
using specscan::ui::ReviewPage;

namespace {

using specscan::uitest::outputDir;

constexpr int kTimeoutMs = 20000;

bool waitFor(const std::function<bool()>& condition, int timeoutMs = kTimeoutMs) {
  return specscan::uitest::waitFor(condition, timeoutMs);
}

/// A dark 8-bit PNG with bright marks where the defects are.
specscan::core::ImageBlob pngBlob(int w, int h, const std::vector<QRect>& marks) {
  QImage img(w, h, QImage::Format_Grayscale8);
  img.fill(18);
  QPainter p(&img);
  for (const QRect& r : marks) p.fillRect(r, QColor(230, 230, 230));
  p.end();
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  img.save(&buffer, "PNG");
  specscan::core::ImageBlob blob;
  blob.format = "png";
  blob.bytes.assign(bytes.begin(), bytes.end());
  blob.width = w;
  blob.height = h;
  return blob;
}

/// A 12-bit-in-16 PNG (as the camera's Mono12 mode is stored), written through core's encoder.
specscan::core::ImageBlob png16Blob(const QString& scratch, int w, int h, const QRect& mark) {
  specscan::core::Image img(w, h, specscan::core::PixelFormat::kMono16);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at16(x, y) = mark.contains(x, y) ? 4000 : 200 + (x * 7 + y * 3) % 50;
  const std::string path = (scratch + QStringLiteral("/mono16.png")).toStdString();
  auto saved = specscan::core::saveImage(img.view(), path);
  if (!saved) qFatal("%s", saved.error().toString().c_str());
  QFile f(QString::fromStdString(path));
  f.open(QIODevice::ReadOnly);
  const QByteArray bytes = f.readAll();
  specscan::core::ImageBlob blob;
  blob.bytes.assign(bytes.begin(), bytes.end());
  blob.width = w;
  blob.height = h;
  return blob;
}

DefectRecord defect(int image, QRect box, const char* cls, double sizeMm, double score,
                    Verdict autoVerdict = Verdict::kFail) {
  DefectRecord d;
  d.imageIndex = image;
  d.boxX = box.x();
  d.boxY = box.y();
  d.boxWidth = box.width();
  d.boxHeight = box.height();
  d.defectClass = cls;
  d.sizeMm = sizeMm;
  d.score = score;
  d.autoVerdict = autoVerdict;
  return d;
}

}  // namespace

class TestReviewPage : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void galleryIsSortedBySeverity();
  void missingImageSaysNotAvailable();
  void keyboardFlow();
  void changedDecisionAppends();
  void closeOnlyWhenComplete();
  void selectDefectMovesTheCursor();
  void imageViewKeys();
  void screenshot();
  void readOnlyRefusesDecisions();
  void noSessionIsRefused();
  void permissionIsCheckedWhereDecided();
  void badRunsFailClearly();
  void cleanupTestCase();

 private:
  int indexOfDefect(long long id) const {
    for (int i = 0; i < page_->itemCount(); ++i)
      if (page_->defectIdAt(i) == id) return i;
    return -1;
  }
  bool openRun(bool readOnly) {
    QSignalSpy opened(page_.get(), &ReviewPage::runOpened);
    QSignalSpy failed(page_.get(), &ReviewPage::openFailed);
    page_->openRun(resultId_, readOnly);
    if (!waitFor([&] { return !opened.isEmpty() || !failed.isEmpty(); })) return false;
    if (!failed.isEmpty()) qWarning("open failed: %s", qPrintable(failed.first().first().toString()));
    return failed.isEmpty();
  }
  /// Sends a key to the gallery and waits for the decision to be stored (or refused).
  bool keyAndWait(Qt::Key key) {
    QSignalSpy stored(page_.get(), &ReviewPage::decisionStored);
    QSignalSpy failed(page_.get(), &ReviewPage::decisionFailed);
    QTest::keyClick(page_->gallery(), key);
    return waitFor([&] { return !stored.isEmpty() || !failed.isEmpty(); }) && failed.isEmpty();
  }
  void setReason(const char* code) {
    page_->reasonCombo()->setCurrentIndex(page_->reasonCombo()->findData(QString::fromLatin1(code)));
  }

  QTemporaryDir tmp_;
  std::shared_ptr<specscan::core::RecordStore> store_;
  std::unique_ptr<ReviewPage> page_;
  QString resultId_;
  long long idScratch_ = 0, idOther_ = 0, idPit_ = 0, idMissing_ = 0, idDust_ = 0;
  specscan::core::Session session_;
};

void TestReviewPage::initTestCase() {
  QVERIFY(tmp_.isValid());
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  auto store = specscan::core::RecordStore::open((tmp_.path() + QStringLiteral("/records.db")).toStdString());
  QVERIFY2(store, store ? "" : store.error().toString().c_str());
  store_ = std::shared_ptr<specscan::core::RecordStore>(std::move(*store));

  specscan::core::RunInfo info;
  info.part = {"SN-0042", "LOT-7", "4711-22"};
  info.recipe = {"4711-22", 3, std::string(64, 'a'), ""};
  info.softwareVersion = "test";
  info.patchCount = 2;
  auto id = store_->beginRun(info);
  QVERIFY2(id, id ? "" : id.error().toString().c_str());
  resultId_ = QString::fromStdString(*id);

  // Patch 0: one 8-bit image with a scratch, a pit, dust and one defect the recipe tolerates.
  const QRect scratch(60, 40, 40, 6), pit(200, 120, 8, 8), dust(300, 220, 5, 5), tolerated(20, 250, 4, 4);
  specscan::core::PatchRecord p0;
  p0.resultId = *id;
  p0.index = 0;
  auto r0 = store_->recordPatch(
      p0, {pngBlob(400, 300, {scratch, pit, dust, tolerated})},
      {defect(0, scratch, "scratch", 2.0, 0.9), defect(0, pit, "pit", 0.5, 0.8),
       defect(0, dust, "dust", 1.0, 0.5), defect(0, tolerated, "dust", 0.05, 0.3, Verdict::kPass)});
  QVERIFY2(r0, r0 ? "" : r0.error().toString().c_str());
  // Patch 1: a 16-bit image with a mapped defect, and an image whose file goes missing afterwards.
  const QRect other(100, 60, 20, 14), lost(30, 30, 10, 4);
  DefectRecord mapped = defect(0, other, "other", 3.0, 0.6);
  mapped.hasPosition = true;
  mapped.position = Eigen::Vector3d(0.012, -0.004, 0.031);
  specscan::core::PatchRecord p1;
  p1.resultId = *id;
  p1.index = 1;
  auto r1 = store_->recordPatch(p1, {png16Blob(tmp_.path(), 320, 200, other), pngBlob(120, 80, {lost})},
                                {mapped, defect(1, lost, "scratch", 0.3, 0.7)});
  QVERIFY2(r1, r1 ? "" : r1.error().toString().c_str());
  QVERIFY(store_->finishRun(*id, specscan::core::RunState::kCompleted, Verdict::kFail, 12.5));

  auto detail = store_->loadRun(*id);
  QVERIFY(detail);
  QCOMPARE(detail->defects.size(), size_t(6));
  for (const auto& d : detail->defects) {
    if (d.defect.defectClass == "scratch" && d.patchIndex == 0) idScratch_ = d.id;
    if (d.defect.defectClass == "pit") idPit_ = d.id;
    if (d.defect.defectClass == "dust" && d.defect.autoVerdict == Verdict::kFail) idDust_ = d.id;
    if (d.defect.defectClass == "other") idOther_ = d.id;
    if (d.defect.defectClass == "scratch" && d.patchIndex == 1) idMissing_ = d.id;
  }
  for (const auto& img : detail->images)
    if (img.patchIndex == 1 && img.width == 120)
      QVERIFY(QFile::remove(QString::fromStdString(store_->imagePath(img))));

  session_.user = "olga";
  session_.role = specscan::core::Role::kEngineer;
  session_.loginTimeUtc = specscan::core::utcNowIso();
  page_ = std::make_unique<ReviewPage>();
  page_->resize(1400, 900);
  page_->setStore(store_, nullptr);
  page_->setSession(session_);
  page_->show();
  QVERIFY(QTest::qWaitForWindowExposed(page_.get()));
  QVERIFY(openRun(false));
  page_->gallery()->setFocus();
}

void TestReviewPage::galleryIsSortedBySeverity() {
  // severity = class weight x size x score: scratch 1.8, other 0.9, pit 0.4, scratch 0.21, dust 0.1; the
  // tolerated dust is not listed.
  QCOMPARE(page_->itemCount(), 5);
  const std::vector<long long> expected{idScratch_, idOther_, idPit_, idMissing_, idDust_};
  for (int i = 0; i < 5; ++i) QCOMPARE(page_->defectIdAt(i), expected[static_cast<size_t>(i)]);
  QCOMPARE(page_->currentIndex(), 0);
  QVERIFY(!page_->isReadOnly());
  QVERIFY(page_->verdictText().contains(QLatin1String("undecided")));
  QVERIFY(page_->progressText().startsWith(QLatin1String("0 of 5 decided")));
  QVERIFY(waitFor([&] { return page_->detailView()->hasImage(); }));
  QCOMPARE(page_->detailView()->image()->size(), QSize(400, 300));
}

void TestReviewPage::missingImageSaysNotAvailable() {
  auto* model = page_->gallery()->model();
  const int row = indexOfDefect(idMissing_);
  QVERIFY(waitFor([&] {
    for (int i = 0; i < model->rowCount(); ++i)
      if (!model->index(i, 0).data(Qt::UserRole + 5).toBool()) return false;
    return true;
  }));
  QVERIFY(model->index(row, 0).data(Qt::UserRole + 1).value<QImage>().isNull());
  QVERIFY(!model->index(row, 0).data(Qt::UserRole + 2).toString().isEmpty());
  // The 16-bit image decodes and crops too.
  QVERIFY(!model->index(indexOfDefect(idOther_), 0).data(Qt::UserRole + 1).value<QImage>().isNull());
  page_->moveTo(row);
  QVERIFY(waitFor([&] { return page_->detailView()->message().contains(QLatin1String("not available")); }));
  page_->moveTo(0);
}

void TestReviewPage::keyboardFlow() {
  page_->gallery()->setFocus();
  QCOMPARE(page_->currentIndex(), 0);
  const std::string before = specscan::core::utcNowIso();
  QVERIFY(keyAndWait(Qt::Key_A));
  auto rows = store_->reviewsOf(idScratch_);
  QVERIFY(rows);
  QCOMPARE(rows->size(), size_t(1));
  QCOMPARE(rows->back().review.user, std::string("olga"));
  QCOMPARE(rows->back().review.decision, ReviewDecision::kAccept);
  QVERIFY(rows->back().timeUtc.back() == 'Z');
  QVERIFY(rows->back().timeUtc >= before);
  QCOMPARE(page_->currentIndex(), 1);  // next open defect

  // R without a reason: a prompt, nothing stored; with a reason: stored.
  QSignalSpy stored(page_.get(), &ReviewPage::decisionStored);
  QTest::keyClick(page_->gallery(), Qt::Key_R);
  QTest::qWait(200);
  QVERIFY(stored.isEmpty());
  QVERIFY(page_->hintText().contains(QLatin1String("reason")));
  QCOMPARE(page_->focusWidget(), static_cast<QWidget*>(page_->reasonCombo()));
  QCOMPARE(store_->reviewsOf(idOther_)->size(), size_t(0));
  setReason("reflection");
  page_->gallery()->setFocus();
  QVERIFY(keyAndWait(Qt::Key_R));
  rows = store_->reviewsOf(idOther_);
  QCOMPARE(rows->size(), size_t(1));
  QCOMPARE(rows->back().review.decision, ReviewDecision::kReject);
  QCOMPARE(rows->back().review.reasonCode, std::string("reflection"));
  QCOMPARE(page_->currentIndex(), 2);

  // U: unsure, with a comment typed after Enter.
  QTest::keyClick(page_->gallery(), Qt::Key_Return);
  QTest::keyClicks(page_->commentEdit(), QStringLiteral("ask Ben"));
  QTest::keyClick(page_->commentEdit(), Qt::Key_Return);
  QVERIFY(keyAndWait(Qt::Key_U));
  rows = store_->reviewsOf(idPit_);
  QCOMPARE(rows->size(), size_t(1));
  QCOMPARE(rows->back().review.decision, ReviewDecision::kUnsure);
  QCOMPARE(rows->back().review.comment, std::string("ask Ben"));
  QCOMPARE(page_->currentIndex(), 3);

  // N / P and the arrows move without deciding.
  QTest::keyClick(page_->gallery(), Qt::Key_N);
  QCOMPARE(page_->currentIndex(), 4);
  QTest::keyClick(page_->gallery(), Qt::Key_N);
  QCOMPARE(page_->currentIndex(), 4);  // clamped at the end
  QTest::keyClick(page_->gallery(), Qt::Key_P);
  QCOMPARE(page_->currentIndex(), 3);
  QTest::keyClick(page_->gallery(), Qt::Key_Left);
  QCOMPARE(page_->currentIndex(), 2);
  QTest::keyClick(page_->gallery(), Qt::Key_End);
  QCOMPARE(page_->currentIndex(), 4);
  QTest::keyClick(page_->gallery(), Qt::Key_Home);
  QCOMPARE(page_->currentIndex(), 0);
  QVERIFY(page_->progressText().startsWith(QLatin1String("2 of 5 decided")));
  QVERIFY(page_->verdictText().contains(QLatin1String("undecided")));
  QVERIFY(!page_->closeButton()->isEnabled());
}

void TestReviewPage::changedDecisionAppends() {
  page_->moveTo(0);
  setReason("dust");
  QVERIFY(keyAndWait(Qt::Key_R));
  auto rows = store_->reviewsOf(idScratch_);
  QCOMPARE(rows->size(), size_t(2));
  QCOMPARE(rows->at(0).review.decision, ReviewDecision::kAccept);
  QCOMPARE(rows->at(1).review.decision, ReviewDecision::kReject);
  QCOMPARE(rows->at(1).review.user, std::string("olga"));
  QVERIFY(rows->at(1).timeUtc >= rows->at(0).timeUtc);
  // Back to accept: a third row, the newest counts.
  page_->moveTo(0);
  QVERIFY(keyAndWait(Qt::Key_A));
  rows = store_->reviewsOf(idScratch_);
  QCOMPARE(rows->size(), size_t(3));
  QCOMPARE(page_->snapshot()->items[0].history.size(), size_t(3));
  QCOMPARE(*page_->snapshot()->items[0].defect.reviewDecision, ReviewDecision::kAccept);
}

void TestReviewPage::closeOnlyWhenComplete() {
  // Pit: accept (was unsure); the missing-image scratch: reject; dust: reject.
  page_->moveTo(indexOfDefect(idPit_));
  QVERIFY(keyAndWait(Qt::Key_A));
  page_->moveTo(indexOfDefect(idMissing_));
  setReason("edge");
  QVERIFY(keyAndWait(Qt::Key_R));
  QVERIFY(!page_->closeButton()->isEnabled());
  page_->moveTo(indexOfDefect(idDust_));
  setReason("dust");
  QVERIFY(keyAndWait(Qt::Key_R));
  QVERIFY(page_->progressText().startsWith(QLatin1String("5 of 5 decided")));
  // Accepted real defects (a scratch and a pit) fail the part under the default rule.
  QVERIFY2(page_->verdictText().contains(QLatin1String("FAIL")), qPrintable(page_->verdictText()));
  QVERIFY(page_->closeButton()->isEnabled());
  const auto markers = page_->markers();
  QCOMPARE(markers.size(), size_t(5));
  for (const auto& m : markers) QVERIFY(m.decision.has_value());

  QSignalSpy closed(page_.get(), &ReviewPage::reviewClosed);
  QTest::mouseClick(page_->closeButton(), Qt::LeftButton);
  QVERIFY(waitFor([&] { return !closed.isEmpty(); }));
  QCOMPARE(closed.first().at(0).toString(), resultId_);
  QCOMPARE(closed.first().at(1).toInt(), static_cast<int>(Verdict::kFail));
  auto runs = store_->listRuns();
  QVERIFY(runs && runs->size() == 1);
  QVERIFY(runs->front().reviewedVerdict.has_value());
  QCOMPARE(*runs->front().reviewedVerdict, Verdict::kFail);
  QCOMPARE(runs->front().reviewUser, std::string("olga"));
}

void TestReviewPage::selectDefectMovesTheCursor() {
  QSignalSpy changed(page_.get(), &ReviewPage::currentDefectChanged);
  page_->selectDefect(idOther_);
  QCOMPARE(page_->currentIndex(), indexOfDefect(idOther_));
  QCOMPARE(changed.size(), 1);
  QCOMPARE(changed.first().at(0).toLongLong(), idOther_);
  QCOMPARE(changed.first().at(1).toBool(), true);
  QCOMPARE(changed.first().at(2).toDouble(), 0.012);
  QCOMPARE(changed.first().at(4).toDouble(), 0.031);
  page_->selectDefect(999999);  // unknown: ignored
  QCOMPARE(page_->currentIndex(), indexOfDefect(idOther_));
  QCOMPARE(page_->gallery()->currentIndex().row(), indexOfDefect(idOther_));
}

void TestReviewPage::imageViewKeys() {
  page_->moveTo(0);
  auto* view = page_->detailView();
  QVERIFY(waitFor([&] { return view->hasImage() && view->image()->width() == 400; }));
  QVERIFY(view->overlayVisible());
  QTest::keyClick(page_->gallery(), Qt::Key_O);
  QVERIFY(!view->overlayVisible());
  QTest::keyClick(page_->gallery(), Qt::Key_O);
  QVERIFY(view->overlayVisible());
  QTest::keyClick(page_->gallery(), Qt::Key_F);
  const double fit = view->zoom();
  QTest::keyClick(page_->gallery(), Qt::Key_Plus);
  QVERIFY(view->zoom() > fit * 1.2);
  QTest::keyClick(page_->gallery(), Qt::Key_Minus);
  QVERIFY(qAbs(view->zoom() - fit) < 1e-9);
  // Drag pans: the pixel under the cursor follows it.
  const QPoint from(view->width() / 2, view->height() / 2);
  const QPointF under = view->toImage(from);
  QTest::mousePress(view, Qt::LeftButton, {}, from);
  QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(30, 10)), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  QTest::mouseRelease(view, Qt::LeftButton, {}, from + QPoint(30, 10));
  const QPointF after = view->toImage(from + QPoint(30, 10));
  QVERIFY(qAbs(after.x() - under.x()) < 1e-6 && qAbs(after.y() - under.y()) < 1e-6);
}

void TestReviewPage::screenshot() {
  page_->moveTo(indexOfDefect(idPit_));
  QVERIFY(waitFor([&] { return page_->detailView()->hasImage(); }));
  QTest::qWait(200);
  QVERIFY(page_->grab().save(outputDir() + QStringLiteral("/review_page.png")));
}

void TestReviewPage::readOnlyRefusesDecisions() {
  QVERIFY(openRun(true));
  QVERIFY(page_->isReadOnly());
  QCOMPARE(page_->itemCount(), 5);
  QVERIFY(page_->bannerText().contains(QLatin1String("read-only")));
  QVERIFY(!page_->findChild<QPushButton*>(QStringLiteral("acceptButton"))->isEnabled());
  QVERIFY(!page_->closeButton()->isEnabled());
  const size_t rowsBefore = store_->reviewsOf(page_->defectIdAt(page_->currentIndex()))->size();
  QSignalSpy failed(page_.get(), &ReviewPage::decisionFailed);
  QTest::keyClick(page_->gallery(), Qt::Key_A);
  QCOMPARE(failed.size(), 1);
  QVERIFY(failed.first().first().toString().contains(QLatin1String("read-only")));
  QCOMPARE(store_->reviewsOf(page_->defectIdAt(page_->currentIndex()))->size(), rowsBefore);
  QTest::qWait(100);
  QVERIFY(page_->grab().save(outputDir() + QStringLiteral("/review_page_read_only.png")));
}

void TestReviewPage::noSessionIsRefused() {
  QVERIFY(openRun(false));
  QVERIFY(!page_->isReadOnly());
  QSignalSpy opened(page_.get(), &ReviewPage::runOpened);
  page_->setSession(specscan::core::Session{});  // logged out: the run reopens without a reviewer
  QVERIFY(waitFor([&] { return !opened.isEmpty(); }));
  const long long id = page_->defectIdAt(page_->currentIndex());
  const size_t rowsBefore = store_->reviewsOf(id)->size();
  QSignalSpy failed(page_.get(), &ReviewPage::decisionFailed);
  QTest::keyClick(page_->gallery(), Qt::Key_A);
  QCOMPARE(failed.size(), 1);
  QVERIFY2(failed.first().first().toString().contains(QLatin1String("log in")),
           qPrintable(failed.first().first().toString()));
  QVERIFY(page_->hintText().contains(QLatin1String("log in")));
  QCOMPARE(store_->reviewsOf(id)->size(), rowsBefore);
  // Logging in again makes decisions possible.
  QSignalSpy reopened(page_.get(), &ReviewPage::runOpened);
  page_->setSession(session_);
  QVERIFY(waitFor([&] { return !reopened.isEmpty(); }));
  QVERIFY(page_->findChild<QPushButton*>(QStringLiteral("acceptButton"))->isEnabled());
}

void TestReviewPage::permissionIsCheckedWhereDecided() {
  // Real accounts: an operator may review; once deactivated, the worker's authorize() refuses the decision
  // even though the page still holds the old session.
  using specscan::core::UserStore;
  auto opened_ = UserStore::open(*store_, specscan::core::PasswordCost::minimal());
  QVERIFY2(opened_, opened_ ? "" : opened_.error().toString().c_str());
  std::shared_ptr<UserStore> users(std::move(opened_).value());
  auto admin = users->createFirstAdmin("admin", "admin-password-1");
  QVERIFY(admin);
  QVERIFY(users->createUser(*admin, "ben", specscan::core::Role::kOperator, "ben-password-1"));
  auto ben = users->login("ben", "ben-password-1");
  QVERIFY(ben);
  page_->setStore(store_, users);
  QSignalSpy opened(page_.get(), &ReviewPage::runOpened);
  page_->setSession(*ben);
  QVERIFY(waitFor([&] { return !opened.isEmpty(); }));
  page_->moveTo(0);
  QVERIFY(keyAndWait(Qt::Key_A));
  auto rows = store_->reviewsOf(page_->defectIdAt(0));
  QCOMPARE(rows->back().review.user, std::string("ben"));

  QVERIFY(users->setActive(*admin, "ben", false));
  page_->moveTo(0);
  const size_t before = store_->reviewsOf(page_->defectIdAt(0))->size();
  QSignalSpy failed(page_.get(), &ReviewPage::decisionFailed);
  QSignalSpy denied(page_.get(), &ReviewPage::permissionDenied);
  QTest::keyClick(page_->gallery(), Qt::Key_A);
  QVERIFY(waitFor([&] { return !failed.isEmpty() && !denied.isEmpty(); }));
  QVERIFY(denied.first().first().toString().contains(QLatin1String("permission denied")));
  QVERIFY2(failed.first().first().toString().contains(QLatin1String("permission denied")),
           qPrintable(failed.first().first().toString()));
  QVERIFY(page_->hintText().contains(QLatin1String("not stored")));
  QCOMPARE(store_->reviewsOf(page_->defectIdAt(0))->size(), before);
  // The page lets go of the accounts without waiting for its worker; the worker keeps what it still uses.
  page_->setStore(store_, nullptr);
  users.reset();
}

void TestReviewPage::badRunsFailClearly() {
  // Unknown run: openFailed naming it, nothing open, no crash.
  QSignalSpy failed(page_.get(), &ReviewPage::openFailed);
  page_->openRun(QStringLiteral("no-such-run"), false);
  QVERIFY(waitFor([&] { return !failed.isEmpty(); }));
  QVERIFY2(failed.first().first().toString().contains(QLatin1String("no-such-run")),
           qPrintable(failed.first().first().toString()));
  QVERIFY(!page_->isOpen());
  QVERIFY(page_->bannerText().contains(QLatin1String("could not be opened")));
  // No database: a clear refusal; after setStore again the run opens.
  page_->setStore(nullptr, nullptr);
  QSignalSpy failed2(page_.get(), &ReviewPage::openFailed);
  page_->openRun(resultId_, true);
  QVERIFY(waitFor([&] { return !failed2.isEmpty(); }));
  QVERIFY(failed2.first().first().toString().contains(QLatin1String("database")));
  page_->setStore(store_, nullptr);
  QVERIFY(openRun(true));
  QCOMPARE(page_->itemCount(), 5);
}

void TestReviewPage::cleanupTestCase() {
  page_.reset();
  store_.reset();
}

QTEST_MAIN(TestReviewPage)
#include "tst_review_page.moc"
