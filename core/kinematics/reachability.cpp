#include "core/kinematics/reachability.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/planning/tour_planner.h"

namespace specscan::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

std::string poseText(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  return "(" + fmt("%.4f", p.x()) + ", " + fmt("%.4f", p.y()) + ", " + fmt("%.4f", p.z()) + ") m";
}

// Squared distance between segments [p1, q1] and [p2, q2] (closest points with clamping, degenerate
// segments included).
double segmentDistanceSq(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                         const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-18;
  double s = 0, t = 0;
  if (a <= kEps && e <= kEps) return r.squaredNorm();
  if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p1 + s * d1 - (p2 + t * d2)).squaredNorm();
}

// Non-adjacent link pairs checked for self-collision: links at least three apart along the chain. Links one
// or two apart share a joint housing (base-shoulder-upper arm, ..., wrist 2-wrist 3-camera) and touch by
// design; the folds those pairs could produce are stopped by the elbow singularity and the joint limits.
constexpr int kMinChainGap = 3;

struct CapsuleSet {
  std::array<Capsule, kArmLinkCount> links;
};

void computeCapsules(const UrKinematics& kin, const JointVector& q, const ArmVolumes& v, CapsuleSet& out) {
  const std::array<Eigen::Isometry3d, 7> F = kin.forwardFrames(q);
  auto o = [&](int i) -> Eigen::Vector3d { return F[static_cast<size_t>(i)].translation(); };
  auto z = [&](int i) -> Eigen::Vector3d { return F[static_cast<size_t>(i)].linear().col(2); };
  const double s = v.shoulderOffsetM, f = v.shoulderOffsetM - v.elbowOffsetM;
  auto& L = out.links;
  L[0] = {o(0), o(1), v.baseRadiusM};
  L[1] = {o(1), o(1) + s * z(1), v.shoulderRadiusM};
  L[2] = {o(1) + s * z(1), o(2) + s * z(2), v.upperArmRadiusM};
  L[3] = {o(2) + s * z(2), o(2) + f * z(2), v.elbowRadiusM};
  L[4] = {o(2) + f * z(2), o(3) + f * z(3), v.forearmRadiusM};
  L[5] = {o(3) + f * z(3), o(4), v.wristRadiusM};
  L[6] = {o(4), o(5), v.wristRadiusM};
  L[7] = {o(5), o(6), v.wristRadiusM};
  // The camera holder: from the flange face to the camera's optical origin, its rounded end just reaching
  // that origin (the lens front), plus any extra length the caller declares.
  const Eigen::Isometry3d T_base_camera = F[6] * kin.T_flange_tool();
  const Eigen::Vector3d flangeZ = z(6);
  const Eigen::Vector3d camEnd = T_base_camera.translation() + v.cameraExtraLengthM * flangeZ;
  const Eigen::Vector3d axis = camEnd - o(6);
  const double len = axis.norm();
  const Eigen::Vector3d b =
      len > v.cameraRadiusM ? Eigen::Vector3d(camEnd - axis / len * v.cameraRadiusM) : Eigen::Vector3d(o(6));
  L[8] = {o(6), b, v.cameraRadiusM};
}

struct Collision {
  ReachFault fault = ReachFault::kNone;
  int linkA = -1, linkB = -1;
  double distanceM = 0;
};

// Smallest table clearance of links 1.. (the base stands on the table) and the first collision, if any.
Collision checkCollisions(const CapsuleSet& caps, const Eigen::Vector3d& tablePoint,
                          const Eigen::Vector3d& tableNormal, const ReachabilityParams& params,
                          double& minTableClearance) {
  Collision c;
  for (int i = 1; i < kArmLinkCount; ++i) {
    const Capsule& k = caps.links[static_cast<size_t>(i)];
    const double d =
        std::min(tableNormal.dot(k.a - tablePoint), tableNormal.dot(k.b - tablePoint)) - k.radiusM;
    minTableClearance = std::min(minTableClearance, d);
    // Report the link that goes deepest (the camera under a low pass rather than the wrist above it).
    if (d < params.tableClearanceM && (c.fault == ReachFault::kNone || d < c.distanceM)) {
      c = {ReachFault::kTableCollision, i, -1, d};
    }
  }
  if (c.fault != ReachFault::kNone) return c;
  for (int i = 0; i < kArmLinkCount; ++i) {
    for (int j = i + kMinChainGap; j < kArmLinkCount; ++j) {
      const Capsule& A = caps.links[static_cast<size_t>(i)];
      const Capsule& B = caps.links[static_cast<size_t>(j)];
      const double reach = A.radiusM + B.radiusM + params.selfClearanceM;
      const double d2 = segmentDistanceSq(A.a, A.b, B.a, B.b);
      if (d2 < reach * reach)
        return {ReachFault::kSelfCollision, i, j, std::sqrt(d2) - A.radiusM - B.radiusM};
    }
  }
  return c;
}

void setFault(PatchReachability& r, ReachFault fault, int sample, int sampleCount,
              const Eigen::Isometry3d& T_base_camera, std::string message) {
  r.reachable = false;
  r.fault = fault;
  r.sample = sample;
  r.fraction = sampleCount > 1 ? static_cast<double>(sample) / (sampleCount - 1) : 0.0;
  r.T_base_camera = T_base_camera;
  r.message = std::move(message);
  r.joints.clear();
}

std::string singularityName(const SingularityFlags& f) {
  return f.wrist ? "wrist" : f.elbow ? "elbow" : "shoulder";
}

struct Checker {
  const UrKinematics& kin;
  const UrKinematics& tracker;  // same model without position limits (follows joints continuously)
  const ReachabilityParams& params;
  Eigen::Vector3d tablePoint, tableNormal;
  LinearMoveOptions moveOptions;

  // Follows the pass from qStart; fills r (reachable or the first failure) and returns the samples solved.
  size_t follow(const Eigen::Isometry3d& T_from, const Eigen::Isometry3d& T_to, const JointVector& qStart,
                PatchReachability& r) const {
    const LinearMoveCheck check = kin.checkLinearMove(T_from, T_to, qStart, moveOptions);
    const int n = check.sampleCount;
    r.minMargins = {kInf, kInf, kInf};
    r.minTableClearanceM = kInf;
    // Margin and collision checks on the samples the move check accepted, in order, so the earliest failure
    // is the one reported.
    CapsuleSet caps;
    for (size_t i = 0; i < check.joints.size(); ++i) {
      const JointVector& q = check.joints[i];
      const int sample = static_cast<int>(i);
      for (int j = 0; j < 6; ++j) {
        const double lo = kin.limits().minPosition[j], hi = kin.limits().maxPosition[j];
        const double m = params.jointLimitMarginRad;
        if ((std::isfinite(lo) && q[j] < lo + m) || (std::isfinite(hi) && q[j] > hi - m)) {
          const double bound = q[j] < lo + m ? lo : hi;
          setFault(r, ReachFault::kJointLimit, sample, n, kin.forwardTool(q),
                   "joint " + std::to_string(j + 1) + " at " + fmt("%.4f", q[j]) + " rad is within " +
                       fmt("%.4f", params.jointLimitMarginRad) + " rad of its limit " + fmt("%.4f", bound) +
                       " rad");
          r.joint = j;
          return check.joints.size();
        }
      }
      if (params.checkCollisions) {
        computeCapsules(kin, q, params.volumes, caps);
        const Collision c = checkCollisions(caps, tablePoint, tableNormal, params, r.minTableClearanceM);
        if (c.fault == ReachFault::kTableCollision) {
          setFault(r, c.fault, sample, n, kin.forwardTool(q),
                   std::string("the ") + armLinkName(c.linkA) + " comes within " + fmt("%.4f", c.distanceM) +
                       " m of the table (clearance " + fmt("%.4f", params.tableClearanceM) + " m)");
          r.linkA = c.linkA;
          return check.joints.size();
        }
        if (c.fault == ReachFault::kSelfCollision) {
          setFault(r, c.fault, sample, n, kin.forwardTool(q),
                   std::string("the ") + armLinkName(c.linkA) + " and the " + armLinkName(c.linkB) +
                       " overlap by " + fmt("%.4f", -c.distanceM) + " m");
          r.linkA = c.linkA;
          r.linkB = c.linkB;
          return check.joints.size();
        }
      }
    }
    if (check.failure) {
      const LinearMoveFailure& f = *check.failure;
      const JointVector previous = check.joints.empty() ? qStart : check.joints.back();
      switch (f.fault) {
        case LinearMoveFault::kUnreachable:
          setFault(r, ReachFault::kNoIk, f.sample, n, f.T_base_tool, f.message);
          break;
        case LinearMoveFault::kSingularity: {
          setFault(r, ReachFault::kSingularity, f.sample, n, f.T_base_tool, f.message);
          auto sol = tracker.nearestInverseTool(f.T_base_tool, previous);
          r.singularity = sol ? singularityName(sol->nearSingular) : "wrist";
          break;
        }
        case LinearMoveFault::kJointJump: {
          setFault(r, ReachFault::kJointFlip, f.sample, n, f.T_base_tool, "mid-pass: " + f.message);
          auto sol = tracker.nearestInverseTool(f.T_base_tool, previous);
          if (sol) (sol->q - previous).cwiseAbs().maxCoeff(&r.joint);
          break;
        }
        case LinearMoveFault::kJointLimit: {
          setFault(r, ReachFault::kJointLimit, f.sample, n, f.T_base_tool, f.message);
          auto sol = tracker.nearestInverseTool(f.T_base_tool, previous);
          if (sol)
            for (int j = 0; j < 6; ++j)
              if (sol->q[j] < kin.limits().minPosition[j] || sol->q[j] > kin.limits().maxPosition[j]) {
                r.joint = j;
                break;
              }
          break;
        }
      }
      return check.joints.size() + 1;
    }
    for (const JointVector& q : check.joints) {
      const SingularityMargins m = kin.singularityMargins(q);
      r.minMargins.wrist = std::min(r.minMargins.wrist, m.wrist);
      r.minMargins.elbow = std::min(r.minMargins.elbow, m.elbow);
      r.minMargins.shoulderM = std::min(r.minMargins.shoulderM, m.shoulderM);
    }
    r.reachable = true;
    r.fault = ReachFault::kNone;
    r.message.clear();
    r.sample = -1;
    r.joints = check.joints;
    return check.joints.size();
  }
};

}  // namespace

const char* reachFaultName(ReachFault fault) {
  switch (fault) {
    case ReachFault::kNone:
      return "reachable";
    case ReachFault::kNoIk:
      return "no_ik";
    case ReachFault::kJointLimit:
      return "joint_limit";
    case ReachFault::kSingularity:
      return "singularity";
    case ReachFault::kTableCollision:
      return "table_collision";
    case ReachFault::kSelfCollision:
      return "self_collision";
    case ReachFault::kJointFlip:
      return "joint_flip";
  }
  return "unknown";
}

const char* armLinkName(int link) {
  static const char* const kNames[kArmLinkCount] = {"base",   "shoulder", "upper_arm", "elbow", "forearm",
                                                    "wrist1", "wrist2",   "wrist3",    "camera"};
  return link >= 0 && link < kArmLinkCount ? kNames[link] : "";
}

Result<void> ReachabilityParams::validate() const {
  auto bad = [](const std::string& m) { return Error(ErrorCode::kInvalidArgument, "reachability: " + m); };
  if (!home.allFinite()) return bad("home joints must be finite");
  if (!(sampleStepM > 0) || !std::isfinite(sampleStepM)) return bad("sampleStepM must be positive");
  if (!(sampleStepRad > 0) || !std::isfinite(sampleStepRad)) return bad("sampleStepRad must be positive");
  if (!(maxJointStepRad > 0) || !std::isfinite(maxJointStepRad))
    return bad("maxJointStepRad must be positive");
  if (!(jointLimitMarginRad >= 0) || !std::isfinite(jointLimitMarginRad))
    return bad("jointLimitMarginRad must be >= 0");
  if (!(singularity.wrist >= 0) || !(singularity.elbow >= 0) || !(singularity.shoulderM >= 0))
    return bad("singularity thresholds must be >= 0");
  if (!std::isfinite(tableClearanceM)) return bad("tableClearanceM must be finite");
  if (!(selfClearanceM >= 0) || !std::isfinite(selfClearanceM)) return bad("selfClearanceM must be >= 0");
  const ArmVolumes& v = volumes;
  for (double r : {v.baseRadiusM, v.shoulderRadiusM, v.upperArmRadiusM, v.elbowRadiusM, v.forearmRadiusM,
                   v.wristRadiusM, v.cameraRadiusM, v.cameraExtraLengthM})
    if (!(r >= 0) || !std::isfinite(r)) return bad("link radii and the camera length must be >= 0");
  if (!std::isfinite(v.shoulderOffsetM) || !std::isfinite(v.elbowOffsetM))
    return bad("link offsets must be finite");
  if (!(transferJointSpeedRadS > 0) || !std::isfinite(transferJointSpeedRadS))
    return bad("transferJointSpeedRadS must be positive");
  if (!(transferJointAccelRadS2 > 0) || !std::isfinite(transferJointAccelRadS2))
    return bad("transferJointAccelRadS2 must be positive");
  return {};
}

std::vector<Capsule> armCapsules(const UrKinematics& kinematics, const JointVector& q,
                                 const ArmVolumes& volumes) {
  CapsuleSet caps;
  computeCapsules(kinematics, q, volumes, caps);
  return {caps.links.begin(), caps.links.end()};
}

Result<ReachabilityReport> checkReachability(const ScanPlan& plan, const CellDescription& cell,
                                             const ReachabilityParams& params, JobContext& job) {
  const auto t0 = std::chrono::steady_clock::now();
  if (auto ok = params.validate(); !ok) return ok.error();
  if (auto ok = validateCellDescription(cell); !ok) return ok.error().withContext("checking reachability");
  const Tour& tour = plan.tour;
  for (size_t k = 0; k < tour.order.size(); ++k)
    if (tour.order[k] < 0 || static_cast<size_t>(tour.order[k]) >= plan.patches.size())
      return Error(ErrorCode::kInvalidArgument, "reachability: tour position " + std::to_string(k) +
                                                    " names patch " + std::to_string(tour.order[k]) +
                                                    ", but the plan has " +
                                                    std::to_string(plan.patches.size()) + " patches");
  const double v = plan.params.patches.speedMps, a = plan.params.patches.accelerationMps2;
  if (!(v > 0) || !(a > 0) || !std::isfinite(v) || !std::isfinite(a))
    return Error(ErrorCode::kInvalidArgument,
                 "reachability: the plan's scan speed and acceleration must be "
                 "positive");

  UrKinematics kin(cell.robotModel, cell.T_flange_camera);
  kin.setSingularityThresholds(params.singularity);
  const JointVector inf = JointVector::Constant(kInf);
  UrKinematics tracker(kin.dh(), UrJointLimits{-inf, inf, kin.limits().maxVelocity}, cell.T_flange_camera);
  tracker.setSingularityThresholds(params.singularity);

  Checker checker{kin, tracker, params, cell.tablePoint_base, cell.tableNormal_base.normalized(), {}};
  checker.moveOptions.maxStepM = params.sampleStepM;
  checker.moveOptions.maxStepRad = params.sampleStepRad;
  checker.moveOptions.maxJointStepRad = params.maxJointStepRad;

  const JointMotionLimits transferLimits =
      JointMotionLimits::uniform(params.transferJointSpeedRadS, params.transferJointAccelRadS2);
  const double runUp = v * v / (2.0 * a);

  ReachabilityReport report;
  report.cartesianScanTimeS = plan.stats.scanTimeS;
  report.patches.reserve(tour.order.size());
  JointVector qPrev = params.home;
  for (size_t k = 0; k < tour.order.size(); ++k) {
    if ((k & 31) == 0) {
      if (job.cancelled()) return JobContext::cancelledError("checking reachability");
      job.progress(static_cast<double>(k) / static_cast<double>(tour.order.size()), "reachability");
    }
    PatchReachability r;
    r.tourIndex = static_cast<int>(k);
    r.patch = tour.order[k];
    Eigen::Isometry3d start = tourStartPose(plan.patches, tour, k);
    Eigen::Isometry3d end = tourEndPose(plan.patches, tour, k);
    start.translation() -= runUp * start.linear().col(0);  // +x is the travel
    end.translation() += runUp * end.linear().col(0);
    const Eigen::Isometry3d T_from = cell.T_base_part * start, T_to = cell.T_base_part * end;

    Result<IkResult> ik = kin.inverseTool(T_from, qPrev[5]);
    std::vector<std::pair<double, JointVector>> candidates;
    if (ik) {
      for (const IkSolution& sol : ik->solutions) {
        const std::optional<JointVector> w = kin.wrapNearest(sol.q, qPrev);
        if (w) candidates.emplace_back((*w - qPrev).norm(), *w);
      }
      std::stable_sort(candidates.begin(), candidates.end(),
                       [](const auto& x, const auto& y) { return x.first < y.first; });
    }
    ++report.samples;
    if (!ik || candidates.empty()) {
      setFault(r, ReachFault::kNoIk, 0, 2, T_from,
               "no IK solution at the run-up start " + poseText(T_from) + ": " +
                   (ik ? std::string("none lies within the joint limits") : ik.error().message));
    } else {
      PatchReachability first;
      bool found = false;
      for (size_t c = 0; c < candidates.size(); ++c) {
        PatchReachability attempt = r;
        report.samples += checker.follow(T_from, T_to, candidates[c].second, attempt);
        if (attempt.reachable) {
          r = std::move(attempt);
          found = true;
          break;
        }
        if (c == 0) first = std::move(attempt);
        if (!params.tryOtherSolutions) break;
      }
      if (!found) r = std::move(first);
    }
    if (r.reachable) {
      r.transferS = moveJDurationS(qPrev, r.joints.front(), transferLimits);
      report.transferTimeS += r.transferS;
      report.passTimeS += moveLDurationS(T_from, T_to, v, a);
      qPrev = r.joints.back();
      ++report.reachable;
      if (!params.keepJointPaths) {
        r.joints.clear();
        r.joints.shrink_to_fit();
      }
    } else {
      ++report.unreachable;
      switch (r.fault) {
        case ReachFault::kNoIk:
          ++report.noIk;
          break;
        case ReachFault::kJointLimit:
          ++report.jointLimit;
          break;
        case ReachFault::kSingularity:
          ++report.singularity;
          break;
        case ReachFault::kTableCollision:
          ++report.tableCollision;
          break;
        case ReachFault::kSelfCollision:
          ++report.selfCollision;
          break;
        case ReachFault::kJointFlip:
          ++report.jointFlip;
          break;
        case ReachFault::kNone:
          break;
      }
      r.message = "pass " + std::to_string(k) + " (patch " + std::to_string(r.patch) + "), sample " +
                  std::to_string(r.sample) + " at " + poseText(r.T_base_camera) + ": " + r.message;
    }
    report.patches.push_back(std::move(r));
  }
  report.jointSpaceScanTimeS = report.transferTimeS + report.passTimeS;
  report.checkS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  job.progress(1.0, "reachability");
  return report;
}

}  // namespace specscan::core
