#include "core/records/review.h"

#include <algorithm>

namespace specscan::core {

const std::vector<std::string>& reviewReasonCodes() {
  static const std::vector<std::string> codes{"scratch", "dent", "dust", "reflection", "edge", "other"};
  return codes;
}

double defectClassWeight(const std::string& defectClass) {
  if (defectClass == "scratch" || defectClass == "pit") return 1.0;
  if (defectClass == "dust") return 0.2;
  return 0.5;
}

double defectSeverity(const DefectRecord& defect) {
  return defectClassWeight(defect.defectClass) * std::max(defect.sizeMm, 0.01) *
         std::clamp(defect.score, 0.0, 1.0);
}

Result<ReviewSession> ReviewSession::open(RecordStore& store, const std::string& resultId,
                                          const std::string& user, ReviewMode mode,
                                          const ReviewOptions& options) {
  if (mode == ReviewMode::kEdit) {
    if (user.empty()) return makeError(ErrorCode::kInvalidArgument, "review: no user is logged in");
    if (store.mode() == OpenMode::kReadOnly)
      return makeError(ErrorCode::kInvalidArgument,
                       "review: " + store.path() + " is opened read-only; open the review read-only");
  }
  ReviewSession s;
  s.store_ = &store;
  s.resultId_ = resultId;
  s.user_ = user;
  s.mode_ = mode;
  s.options_ = options;
  auto l = s.load();
  if (!l) return l.error();
  if (mode == ReviewMode::kEdit && s.detail_.summary.state == RunState::kProcessing)
    return makeError(ErrorCode::kInvalidArgument,
                     "review: run " + resultId + " is still processing; review it once it has ended");
  return s;
}

Result<void> ReviewSession::load() {
  auto d = store_->loadRun(resultId_);
  if (!d) return d.error();
  detail_ = std::move(*d);
  if (options_.rule) {
    rule_ = *options_.rule;
  } else {
    rule_ = VerdictRule{};
    if (!detail_.recipeBody.empty()) {
      auto r = parseRecipe(detail_.recipeBody, "recipe of run " + resultId_);
      if (r) rule_ = r->recipe.verdict;
    }
  }
  items_.clear();
  tolerated_.clear();
  for (const DefectRow& row : detail_.defects) {
    if (options_.onlyFlagged && row.defect.autoVerdict == Verdict::kPass) {
      tolerated_.push_back({row.defect.defectClass, row.defect.sizeMm, row.defect.score});
      continue;
    }
    ReviewItem item;
    item.defect = row;
    item.severity = defectSeverity(row.defect);
    for (const ImageRow& img : detail_.images)
      if (img.id == row.imageId) item.image = img;
    auto h = store_->reviewsOf(row.id);
    if (!h) return h.error();
    item.history = std::move(*h);
    if (!item.history.empty()) {
      item.reasonCode = item.history.back().review.reasonCode;
      item.comment = item.history.back().review.comment;
    }
    items_.push_back(std::move(item));
  }
  std::stable_sort(items_.begin(), items_.end(), [](const ReviewItem& a, const ReviewItem& b) {
    if (a.severity != b.severity) return a.severity > b.severity;
    if (a.defect.defect.score != b.defect.defect.score) return a.defect.defect.score > b.defect.defect.score;
    return a.defect.id < b.defect.id;
  });
  setCurrent(current_);
  return {};
}

Result<void> ReviewSession::reload() {
  const long long at = items_.empty() ? 0 : items_[static_cast<size_t>(current_)].defect.id;
  auto l = load();
  if (!l) return l;
  const int i = indexOf(at);
  if (i >= 0) current_ = i;
  return {};
}

int ReviewSession::indexOf(long long defectId) const {
  for (size_t i = 0; i < items_.size(); ++i)
    if (items_[i].defect.id == defectId) return static_cast<int>(i);
  return -1;
}

void ReviewSession::setCurrent(int index) {
  const int last = static_cast<int>(items_.size()) - 1;
  current_ = last < 0 ? 0 : std::clamp(index, 0, last);
}
int ReviewSession::next() {
  setCurrent(current_ + 1);
  return current_;
}
int ReviewSession::previous() {
  setCurrent(current_ - 1);
  return current_;
}

int ReviewSession::nextOpen() const {
  const int n = static_cast<int>(items_.size());
  for (int k = 1; k <= n; ++k) {
    const int i = (current_ + k) % n;
    if (!items_[static_cast<size_t>(i)].decided()) return i;
  }
  return -1;
}

Result<void> ReviewSession::decide(int index, ReviewDecision decision, const std::string& reasonCode,
                                   const std::string& comment) {
  if (readOnly())
    return makeError(
        ErrorCode::kInvalidArgument,
        "review: run " + resultId_ + " is open read-only; reopen it for review to change decisions");
  if (index < 0 || index >= static_cast<int>(items_.size()))
    return makeError(ErrorCode::kInvalidArgument, "review: no defect at position " + std::to_string(index) +
                                                      " (the run lists " + std::to_string(items_.size()) +
                                                      ")");
  const auto& codes = reviewReasonCodes();
  if (!reasonCode.empty() && std::find(codes.begin(), codes.end(), reasonCode) == codes.end())
    return makeError(ErrorCode::kInvalidArgument,
                     "review: unknown reason code '" + reasonCode +
                         "' (accepted: scratch, dent, dust, reflection, edge, other)");
  if (decision == ReviewDecision::kReject && reasonCode.empty())
    return makeError(
        ErrorCode::kInvalidArgument,
        "review: rejecting a defect as a false alarm needs a reason code (e.g. reflection, dust)");
  ReviewItem& item = items_[static_cast<size_t>(index)];
  auto id = store_->appendReview({item.defect.id, user_, decision, reasonCode, comment});
  if (!id) return id.error();
  auto h = store_->reviewsOf(item.defect.id);
  if (!h) return h.error();
  item.history = std::move(*h);
  item.defect.reviewDecision = decision;
  item.defect.reviewUser = user_;
  item.defect.reviewTimeUtc = item.history.empty() ? utcNowIso() : item.history.back().timeUtc;
  item.reasonCode = reasonCode;
  item.comment = comment;
  return {};
}

ReviewProgress ReviewSession::progress() const {
  ReviewProgress p;
  p.total = static_cast<int>(items_.size());
  for (const ReviewItem& it : items_) {
    if (!it.defect.reviewDecision)
      ++p.open;
    else if (*it.defect.reviewDecision == ReviewDecision::kAccept)
      ++p.accepted;
    else if (*it.defect.reviewDecision == ReviewDecision::kReject)
      ++p.rejected;
    else
      ++p.unsure;
  }
  return p;
}

bool ReviewSession::complete() const {
  return std::all_of(items_.begin(), items_.end(), [](const ReviewItem& i) { return i.decided(); });
}

Verdict ReviewSession::verdict() const {
  if (!complete()) return Verdict::kUndecided;
  std::vector<VerdictDefect> real = tolerated_;
  for (const ReviewItem& it : items_)
    if (*it.defect.reviewDecision == ReviewDecision::kAccept)
      real.push_back({it.defect.defect.defectClass, it.defect.defect.sizeMm, it.defect.defect.score});
  return partPasses(rule_, real) ? Verdict::kPass : Verdict::kFail;
}

Result<Verdict> ReviewSession::close(const std::string& comment) {
  if (readOnly())
    return makeError(ErrorCode::kInvalidArgument, "review: run " + resultId_ + " is open read-only");
  if (!complete()) {
    const ReviewProgress p = progress();
    return makeError(ErrorCode::kInvalidArgument, "review: " + std::to_string(p.open + p.unsure) + " of " +
                                                      std::to_string(p.total) + " defects of run " +
                                                      resultId_ + " have no final decision (open or unsure)");
  }
  const Verdict v = verdict();
  const Verdict before = detail_.summary.finalVerdict();
  auto r = store_->appendRunVerdict(resultId_, user_, v, comment);
  if (!r) return r.error();
  const ReviewProgress p = progress();
  auto e = store_->appendEvent(resultId_, EventLevel::kInfo, "review",
                               std::string("review closed by ") + user_ + ": " + verdictName(v) + " (" +
                                   std::to_string(p.accepted) + " accepted, " + std::to_string(p.rejected) +
                                   " rejected)");
  if (!e) return e.error();
  auto a = store_->appendAudit({user_, "run.review", resultId_, verdictName(before), verdictName(v)});
  if (!a) return a.error();
  auto l = reload();
  if (!l) return l.error();
  return v;
}

}  // namespace specscan::core
