// The review workflow on one run: the run's defects sorted by severity, one decision per defect (accept = a
// real defect, reject = a false alarm, unsure) with a reason code and a comment, stored append-only in the
// records database (table reviews: the newest row per defect wins), and the part verdict that follows from
// the decisions and the recipe's verdict rule. The GUI review gallery and `specscan-cli` drive this class;
// see docs/review-and-users.md for the keys and the rules.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/records/recipe.h"
#include "core/records/record_store.h"

namespace specscan::core {

/// The reason codes a decision may carry ("scratch", "dent", "dust", "reflection", "edge", "other").
const std::vector<std::string>& reviewReasonCodes();

/// Severity weight of a defect class: scratch 1.0, pit 1.0 (dents and pits can leak or crack), other 0.5,
/// dust 0.2 (usually wiped off); unknown classes 0.5.
double defectClassWeight(const std::string& defectClass);
/// Severity used to order the gallery: classWeight x max(sizeMm, 0.01) x score (score in [0, 1]); larger
/// is worse. The 0.01 mm floor keeps an unmapped defect (size 0) ordered by class and score.
double defectSeverity(const DefectRecord& defect);

/// How a session is opened.
enum class ReviewMode {
  kEdit,      ///< decisions may be added (the run must have ended)
  kReadOnly,  ///< reopening an old run: everything readable, every write refused (kInvalidArgument)
};

/// Which defects are listed.
struct ReviewOptions {
  /// true: only defects the recipe's rule flagged (autoVerdict kFail); tolerated defects (kPass) are listed
  /// neither for review nor changed, but still count as found defects in the verdict. false: every defect.
  bool onlyFlagged = true;
  /// The rule for the part verdict; empty = the rule of the recipe the run used (RunDetail::recipeBody).
  /// A run without a readable recipe and no rule here uses VerdictRule{} (any real defect fails the part).
  std::optional<VerdictRule> rule;
};

/// One defect of the gallery.
struct ReviewItem {
  DefectRow defect;                 ///< with its newest review (reviewDecision, reviewUser, reviewTimeUtc)
  double severity = 0.0;            ///< defectSeverity()
  std::optional<ImageRow> image;    ///< the image the defect was found in (crops)
  std::vector<ReviewRow> history;   ///< every decision on it, oldest first
  std::string reasonCode, comment;  ///< of the newest review
  bool decided() const { return defect.reviewDecision && *defect.reviewDecision != ReviewDecision::kUnsure; }
};

/// Counts over the items.
struct ReviewProgress {
  int total = 0;
  int accepted = 0;
  int rejected = 0;
  int unsure = 0;
  int open = 0;  ///< no decision yet
};

/// A review of one run by one user. Not thread-safe (one GUI thread); the RecordStore it uses is, and must
/// outlive the session. Several reviewers may review the same run: reload() picks up their rows.
class ReviewSession {
 public:
  /// Loads the run and its defects; kNotFound for an unknown run; kInvalidArgument for kEdit without a user
  /// or on a run that is still processing or on a store opened read-only.
  static Result<ReviewSession> open(RecordStore& store, const std::string& resultId, const std::string& user,
                                    ReviewMode mode = ReviewMode::kEdit, const ReviewOptions& options = {});

  const RunSummary& run() const { return detail_.summary; }
  const RunDetail& detail() const { return detail_; }
  const VerdictRule& rule() const { return rule_; }
  bool readOnly() const { return mode_ == ReviewMode::kReadOnly; }
  const std::string& user() const { return user_; }

  /// Items by severity, worst first (ties: higher score, then lower defect id).
  const std::vector<ReviewItem>& items() const { return items_; }
  /// Index of a defect id in items(), or -1.
  int indexOf(long long defectId) const;

  /// The gallery cursor (keys N / P): clamped to [0, items().size() - 1]; 0 for an empty list.
  int current() const { return current_; }
  void setCurrent(int index);
  int next();
  int previous();
  /// The next item after the cursor without a final decision (none or unsure), wrapping; -1 when none.
  int nextOpen() const;

  /// Records a decision on items()[index] (keys A / R / U): appends a review row (user, UTC time now) and
  /// updates the item. reasonCode must be one of reviewReasonCodes() or empty; reject (a false alarm) needs
  /// a reason. kInvalidArgument for a bad index / reason or in read-only mode; the stored row is the record.
  Result<void> decide(int index, ReviewDecision decision, const std::string& reasonCode = {},
                      const std::string& comment = {});

  ReviewProgress progress() const;
  /// True when every listed defect has a decision that is not unsure (an empty list is complete).
  bool complete() const;
  /// The part verdict from the decisions: kUndecided while !complete(); otherwise the rule applied to the
  /// defects held real (accepted, plus the tolerated ones not listed): partPasses() ? kPass : kFail.
  Verdict verdict() const;

  /// Closes the review: requires complete(); appends the reviewed verdict (RecordStore::appendRunVerdict),
  /// an event "review" and an audit row "run.review" (old = previous final verdict, new = this one).
  Result<Verdict> close(const std::string& comment = {});

  /// Re-reads the run (other reviewers' decisions).
  Result<void> reload();

 private:
  ReviewSession() = default;
  Result<void> load();

  RecordStore* store_ = nullptr;
  std::string resultId_, user_;
  ReviewMode mode_ = ReviewMode::kReadOnly;
  ReviewOptions options_;
  RunDetail detail_;
  VerdictRule rule_;
  std::vector<ReviewItem> items_;
  std::vector<VerdictDefect> tolerated_;
  int current_ = 0;
};

}  // namespace specscan::core
