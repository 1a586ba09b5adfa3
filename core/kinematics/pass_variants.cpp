#include "core/kinematics/pass_variants.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/planning/tour_planner.h"

namespace specscan::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

Error withStage(Error e, const char* stage) {
  e.withContext(stage);
  return e;
}

bool finitePose(const Eigen::Isometry3d& T) {
  return T.matrix().allFinite();
}

bool rotationOk(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0;
}

bool isIdentity(const Eigen::Isometry3d& T) {
  return T.matrix() == Eigen::Matrix4d::Identity();
}

// The largest theta in [0, limit] with A cos(theta) + B sin(theta) <= C on all of [0, theta] (A, B >= 0):
// the function rises from A to its maximum sqrt(A^2 + B^2) at atan2(B, A), so the bound is the first
// crossing.
double firstCrossing(double A, double B, double C, double limit) {
  if (A > C) return 0.0;
  const double R = std::hypot(A, B);
  if (R <= C) return limit;
  const double theta = std::atan2(B, A) - std::acos(std::clamp(C / R, -1.0, 1.0));
  return std::clamp(theta, 0.0, limit);
}

// Rotates a pose of the part frame by theta about the line through `origin` along `axis`.
Eigen::Isometry3d rotatedAbout(const Eigen::Isometry3d& T, const Eigen::Vector3d& origin,
                               const Eigen::Vector3d& axis, double theta) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
  Eigen::Isometry3d out = T;
  out.linear() = R * T.linear();
  out.translation() = origin + R * (T.translation() - origin);
  return out;
}

// The patch tilted by theta about its travel direction through its centre line (see the header): poses, the
// new camera axis as its normal and the largest point angle to it.
Patch tiltedPatch(const Patch& p, double theta, double maxAngleRad) {
  Patch out = p;
  const Eigen::Vector3d origin = p.T_part_patch.translation();
  const Eigen::Vector3d axis = p.T_part_patch.linear().col(0);
  out.T_part_patch = rotatedAbout(p.T_part_patch, origin, axis, theta);
  out.T_part_cameraStart = rotatedAbout(p.T_part_cameraStart, origin, axis, theta);
  out.T_part_cameraEnd = rotatedAbout(p.T_part_cameraEnd, origin, axis, theta);
  out.normal = out.T_part_patch.linear().col(2);
  out.maxAngleRad = maxAngleRad;
  return out;
}

struct TiltCheck {
  bool ok = false;
  double maxAngleRad = 0.0;
};

// Eq. 7 and the focus / ROI bounds for every point of the patch under the tilted frame.
TiltCheck checkTiltPoints(const Patch& p, double theta, const ScanPlan& plan, double betaRad,
                          double halfDepth, double halfWidth) {
  TiltCheck c;
  const Eigen::Isometry3d T_patch_part = p.T_part_patch.inverse();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Rt = R.transpose();  // patch -> tilted patch coordinates
  const Eigen::Vector3d axis = p.T_part_patch.linear() * R.col(2);
  const double cosBeta = std::cos(betaRad);
  double minCos = 1.0;
  for (int i : p.points) {
    const Eigen::Vector3d q = Rt * (T_patch_part * plan.points[static_cast<size_t>(i)]);
    if (std::abs(q.z()) > halfDepth || std::abs(q.y()) > halfWidth) return c;
    const double cosA = std::clamp(plan.normals[static_cast<size_t>(i)].dot(axis), -1.0, 1.0);
    if (!(cosA > cosBeta)) return c;
    minCos = std::min(minCos, cosA);
  }
  c.ok = true;
  c.maxAngleRad = std::acos(minCos);
  return c;
}

struct Candidate {
  bool toggleReversed = false;
  double theta = 0.0;
  bool towardsBase = true;
};

struct SinglePassChecker {
  const CellDescription& cell;
  const ReachabilityParams& base;
  ScanPlan sub;
  JobContext subJob;
  size_t checks = 0;

  SinglePassChecker(const ScanPlan& plan, const CellDescription& c, const ReachabilityParams& p,
                    const JobContext& job)
      : cell(c), base(p), subJob(JobContext::ProgressFn{}, job.token()) {
    sub.partName = plan.partName;
    sub.params.patches = plan.params.patches;
    sub.patches.resize(1);
    sub.tour.order = {0};
    sub.tour.reversed = {0};
  }

  // The pass from joints qFrom, as checkReachability() judges it at that tour position.
  Result<PatchReachability> check(const Patch& p, char reversed, const JointVector& qFrom) {
    Patch& s = sub.patches.front();
    s.T_part_cameraStart = p.T_part_cameraStart;
    s.T_part_cameraEnd = p.T_part_cameraEnd;
    s.lengthM = p.lengthM;
    sub.tour.reversed.front() = reversed;
    ReachabilityParams rp = base;
    rp.home = qFrom;
    rp.keepJointPaths = true;
    ++checks;
    auto r = checkReachability(sub, cell, rp, subJob);
    if (!r) return r.error();
    return std::move(r->patches.front());
  }
};

Result<void> validatePlan(const ScanPlan& plan) {
  if (plan.patches.empty())
    return Error(ErrorCode::kEmpty, "pass variants: the plan has no passes (plan the part first)");
  const Tour& tour = plan.tour;
  if (tour.order.empty())
    return Error(ErrorCode::kEmpty, "pass variants: the plan has " + std::to_string(plan.patches.size()) +
                                        " passes but no tour (tour.order is empty)");
  if (tour.reversed.size() != tour.order.size())
    return Error(ErrorCode::kInvalidArgument,
                 "pass variants: tour.reversed has " + std::to_string(tour.reversed.size()) +
                     " entries, tour.order " + std::to_string(tour.order.size()));
  for (size_t k = 0; k < tour.order.size(); ++k)
    if (tour.order[k] < 0 || static_cast<size_t>(tour.order[k]) >= plan.patches.size())
      return Error(ErrorCode::kInvalidArgument, "pass variants: tour position " + std::to_string(k) +
                                                    " names patch " + std::to_string(tour.order[k]) +
                                                    ", but the plan has " +
                                                    std::to_string(plan.patches.size()) + " patches");
  for (size_t i = 0; i < plan.patches.size(); ++i) {
    const Patch& p = plan.patches[i];
    const std::string name = "pass variants: patch " + std::to_string(i);
    if (isIdentity(p.T_part_cameraStart) && isIdentity(p.T_part_cameraEnd))
      return Error(ErrorCode::kInvalidArgument,
                   name + " has no camera poses (T_part_cameraStart and T_part_cameraEnd are unset)");
    if (!finitePose(p.T_part_cameraStart) || !finitePose(p.T_part_cameraEnd) || !finitePose(p.T_part_patch))
      return Error(ErrorCode::kInvalidArgument, name + " has a non-finite pose");
    if (!rotationOk(p.T_part_cameraStart) || !rotationOk(p.T_part_cameraEnd))
      return Error(ErrorCode::kInvalidArgument,
                   name + " has a camera pose whose rotation is not orthonormal");
  }
  return {};
}

void updateTourFigures(ScanPlan& plan) {
  double transfer = 0.0;
  plan.stats.scanTimeS = tourScanTime(plan.patches, plan.tour, plan.params, &transfer);
  plan.tour.transferM = transfer;
  plan.stats.pathLengthM = transfer + plan.tour.scanM;
}

}  // namespace

const char* passVariantName(PassVariant variant) {
  switch (variant) {
    case PassVariant::kAsPlanned:
      return "as_planned";
    case PassVariant::kReversed:
      return "reversed";
    case PassVariant::kTilted:
      return "tilted";
    case PassVariant::kTiltedReversed:
      return "tilted_reversed";
  }
  return "unknown";
}

Result<void> PassVariantParams::validate() const {
  if (auto ok = reachability.validate(); !ok) return ok.error();
  if (tiltSteps < 1 || tiltSteps > 16)
    return Error(ErrorCode::kInvalidArgument,
                 "pass variants: tiltSteps must be 1 to 16, not " + std::to_string(tiltSteps));
  return {};
}

Result<PassVariantReport> improveReachability(ScanPlan& plan, const CellDescription& cell,
                                              const PassVariantParams& params, JobContext& job) {
  const auto t0 = std::chrono::steady_clock::now();
  if (auto ok = params.validate(); !ok) return ok.error();
  if (auto ok = validatePlan(plan); !ok) return ok.error();

  PassVariantReport report;
  {
    auto before = checkReachability(plan, cell, params.reachability, job);
    if (!before) return withStage(before.error(), "checking the plan before pass variants");
    report.before = std::move(*before);
  }

  const PatchPlanParams& pp = plan.params.patches;
  const double halfDepthOfView = 0.5 * pp.optics.depthOfViewM();
  const double halfFov = 0.5 * pp.optics.fieldOfViewM();
  const double kappa = pp.optics.pixelFootprintM();
  const bool havePoints = !plan.points.empty() && plan.points.size() == plan.normals.size();
  // The shoulder (DH frame 1): "towards the base" is towards this point.
  const Eigen::Vector3d shoulder =
      UrKinematics(cell.robotModel).forwardFrames(JointVector::Zero())[1].translation();

  std::vector<Patch> patches = plan.patches;  // the working copy; the plan changes only on success
  std::vector<char> reversed = plan.tour.reversed;
  SinglePassChecker checker(plan, cell, params.reachability, job);
  bool diverged = false;  // a pass before has changed, so the arm may arrive from other joints
  JointVector qPrev = params.reachability.home;
  const size_t n = plan.tour.order.size();
  report.passes.resize(n);
  std::vector<char> predicted(n, 0);  // reachable as decided pass by pass

  for (size_t k = 0; k < n; ++k) {
    if (job.cancelled()) return JobContext::cancelledError("trying pass variants");
    if ((k & 15) == 0) job.progress(static_cast<double>(k) / static_cast<double>(n), "pass variants");
    const int pi = plan.tour.order[k];
    const size_t idx = static_cast<size_t>(pi);
    PassVariantChoice& choice = report.passes[k];
    choice.tourIndex = static_cast<int>(k);
    choice.patch = pi;
    choice.reachableBefore = report.before.patches[k].reachable;

    PatchReachability asPlanned;
    if (!diverged) {
      asPlanned = report.before.patches[k];
    } else {
      auto r = checker.check(patches[idx], reversed[k], qPrev);
      if (!r) return withStage(r.error(), "trying pass variants");
      asPlanned = std::move(*r);
    }
    if (asPlanned.reachable) {
      predicted[k] = 1;
      qPrev = asPlanned.joints.back();
      continue;
    }

    // The candidates, least change first.
    const Patch& p = patches[idx];
    std::vector<Candidate> candidates;
    if (params.tryReversed) candidates.push_back({true, 0.0, true});
    double thetaMax = 0.0;
    const double halfRoi = std::min(halfFov, 0.5 * p.roiWidthPx * kappa);
    if (params.tryTilt && havePoints && !p.points.empty()) {
      double limit = std::max(0.0, (pp.betaRad - p.maxAngleRad) * (1.0 - 1e-6));
      limit = std::min(limit, 0.5 * kPi - 1e-3);
      limit = firstCrossing(0.5 * p.depthM, 0.5 * p.widthM, halfDepthOfView, limit);
      limit = firstCrossing(0.5 * p.widthM, 0.5 * p.depthM, halfRoi, limit);
      thetaMax = limit;
    }
    if (thetaMax > 1e-6) {
      // Which sign moves the camera towards the base: compare the pass middle for a small tilt both ways.
      const Eigen::Vector3d origin = p.T_part_patch.translation(), axis = p.T_part_patch.linear().col(0);
      const Eigen::Vector3d mid =
          0.5 * (p.T_part_cameraStart.translation() + p.T_part_cameraEnd.translation());
      auto distance = [&](double theta) {
        const Eigen::Vector3d m = origin + Eigen::AngleAxisd(theta, axis) * (mid - origin);
        return (cell.T_base_part * m - shoulder).norm();
      };
      const double towards = distance(thetaMax) <= distance(-thetaMax) ? 1.0 : -1.0;
      const int signs = params.tiltBothWays ? 2 : 1;
      for (int s = 0; s < signs; ++s)
        for (int step = 1; step <= params.tiltSteps; ++step) {
          const double theta = (s == 0 ? towards : -towards) * thetaMax * step / params.tiltSteps;
          candidates.push_back({false, theta, s == 0});
          if (params.tryReversed) candidates.push_back({true, theta, s == 0});
        }
    } else if (params.tryTilt) {
      ++report.tiltUnavailable;
    }

    for (const Candidate& c : candidates) {
      Patch variant;
      if (c.theta != 0.0) {
        const TiltCheck tc = checkTiltPoints(p, c.theta, plan, pp.betaRad, halfDepthOfView, halfRoi);
        if (!tc.ok) continue;
        variant = tiltedPatch(p, c.theta, tc.maxAngleRad);
      }
      const Patch& tried = c.theta != 0.0 ? variant : p;
      const char rev = static_cast<char>(c.toggleReversed ? !reversed[k] : reversed[k]);
      ++choice.variantsTried;
      auto r = checker.check(tried, rev, qPrev);
      if (!r) return withStage(r.error(), "trying pass variants");
      if (!r->reachable) continue;
      if (c.theta != 0.0) patches[idx] = std::move(variant);
      reversed[k] = rev;
      predicted[k] = 1;
      choice.tiltRad = c.theta;
      choice.towardsBase = c.theta == 0.0 || c.towardsBase;
      choice.variant = c.theta == 0.0     ? PassVariant::kReversed
                       : c.toggleReversed ? PassVariant::kTiltedReversed
                                          : PassVariant::kTilted;
      qPrev = r->joints.back();
      diverged = true;
      break;
    }
  }
  report.checks = checker.checks;

  // Commit, then the authoritative check of the plan as changed.
  ScanPlan changed = plan;
  changed.patches = std::move(patches);
  changed.tour.reversed = std::move(reversed);
  updateTourFigures(changed);
  auto after = checkReachability(changed, cell, params.reachability, job);
  if (!after) return withStage(after.error(), "checking the plan after pass variants");
  report.after = std::move(*after);
  for (size_t k = 0; k < n; ++k) {
    PassVariantChoice& c = report.passes[k];
    c.reachableAfter = report.after.patches[k].reachable;
    switch (c.variant) {
      case PassVariant::kReversed:
        ++report.reversed;
        break;
      case PassVariant::kTilted:
        ++report.tilted;
        break;
      case PassVariant::kTiltedReversed:
        ++report.tiltedReversed;
        break;
      case PassVariant::kAsPlanned:
        break;
    }
    if (!c.reachableBefore && c.reachableAfter) ++report.fixed;
    if (c.reachableBefore && !c.reachableAfter) ++report.lost;
    if ((predicted[k] != 0) != c.reachableAfter) ++report.disagreements;
  }
  plan = std::move(changed);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  job.progress(1.0, "pass variants");
  return report;
}

}  // namespace specscan::core
