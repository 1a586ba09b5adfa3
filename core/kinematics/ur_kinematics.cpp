#include "core/kinematics/ur_kinematics.h"

#include "core/common/motion_profile.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

namespace specscan::core {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Below this |sin q5| the wrist is treated as exactly singular and q6 comes from the caller's hint: the q6
// that atan2 would produce is then rounding noise.
constexpr double kWristExact = 1e-12;
// Rounding can push a boundary pose's cosines a hair past +/-1; beyond this it is genuinely out of reach.
constexpr double kCosSlack = 1e-10;
// Solutions closer than this (every joint, mod 2 pi) are one solution seen twice at a singular configuration.
constexpr double kDuplicateRad = 1e-9;

double wrapPi(double x) {
  // Into (-pi, pi]. The IK's raw angles are within a few turns, where subtracting is faster than remainder().
  if (std::abs(x) > 4 * kTwoPi) x = std::remainder(x, kTwoPi);
  while (x > kPi) x -= kTwoPi;
  while (x <= -kPi) x += kTwoPi;
  return x;
}

// Same angle within tol, for two angles already in (-pi, pi].
bool sameWrapped(double a, double b, double tol) {
  const double d = std::abs(a - b);
  return d < tol || d > kTwoPi - tol;
}

double clampUnit(double c) {
  return std::max(-1.0, std::min(1.0, c));
}

// sqrt(a^2 + b^2) for values of order 1: std::hypot's overflow care costs a tenth of the IK here.
double norm2(double a, double b) {
  return std::sqrt(a * a + b * b);
}

// T = Rz(theta) Tz(d) Tx(a) Rx(alpha) from cos/sin of theta and alpha.
Eigen::Isometry3d dhTransform(double ct, double st, double d, double a, double sinAlpha, double cosAlpha) {
  Eigen::Isometry3d T;
  T.linear() << ct, -st * cosAlpha, st * sinAlpha,  //
      st, ct * cosAlpha, -ct * sinAlpha,            //
      0, sinAlpha, cosAlpha;
  T.translation() << a * ct, a * st, d;
  T.makeAffine();
  return T;
}

Eigen::Isometry3d dhTransform(double theta, double d, double a, double sinAlpha, double cosAlpha) {
  return dhTransform(std::cos(theta), std::sin(theta), d, a, sinAlpha, cosAlpha);
}

std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

bool isRotation(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         R.determinant() > 0;
}

}  // namespace

const char* urModelName(UrModel model) {
  return model == UrModel::kUr3 ? "UR3" : "UR3e";
}

UrDh UrDh::forModel(UrModel model) {
  UrDh dh;
  dh.alpha = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  if (model == UrModel::kUr3) {
    dh.d = {0.1519, 0, 0, 0.11235, 0.08535, 0.0819};
    dh.a = {0, -0.24365, -0.21325, 0, 0, 0};
  } else {
    dh.d = {0.15185, 0, 0, 0.13105, 0.08535, 0.0921};
    dh.a = {0, -0.24355, -0.2132, 0, 0, 0};
  }
  return dh;
}

bool UrDh::hasUrStructure() const {
  const std::array<double, 6> expected{kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  for (int i = 0; i < 6; ++i)
    if (std::abs(alpha[i] - expected[i]) > 1e-12) return false;
  return a[0] == 0 && a[3] == 0 && a[4] == 0 && a[5] == 0 && d[1] == 0 && d[2] == 0 && a[1] != 0 &&
         a[2] != 0 && d[5] != 0;
}

UrJointLimits UrJointLimits::forModel(UrModel model) {
  UrJointLimits l;
  l.minPosition = JointVector::Constant(-kTwoPi);
  l.maxPosition = JointVector::Constant(kTwoPi);
  if (model == UrModel::kUr3) {
    // CB3 UR3: wrist 3 turns without end (devices.md 1.5). The UR3e's yaml says +/- 360 deg.
    l.minPosition[5] = -kInf;
    l.maxPosition[5] = kInf;
  }
  l.maxVelocity << kPi, kPi, kPi, kTwoPi, kTwoPi, kTwoPi;
  return l;
}

bool UrJointLimits::isUnlimited(int joint) const {
  return std::isinf(minPosition[joint]) && std::isinf(maxPosition[joint]);
}

bool UrJointLimits::contains(const JointVector& q) const {
  for (int i = 0; i < 6; ++i)
    if (!(q[i] >= minPosition[i] - 1e-12 && q[i] <= maxPosition[i] + 1e-12)) return false;
  return true;
}

JointMotionLimits JointMotionLimits::uniform(double v, double a) {
  return {JointVector::Constant(v), JointVector::Constant(a)};
}

double MoveJProfile::progressAt(double tS) const {
  if (durationS <= 0) return 1;
  const double t = std::max(0.0, std::min(durationS, tS));
  if (t < accelTimeS) return 0.5 * accelRate * t * t;
  const double tDecel = durationS - accelTimeS;
  if (t <= tDecel) return 0.5 * accelRate * accelTimeS * accelTimeS + peakRate * (t - accelTimeS);
  const double rest = durationS - t;
  return 1 - 0.5 * accelRate * rest * rest;
}

JointVector MoveJProfile::positionAt(double tS) const {
  return from + progressAt(tS) * (to - from);
}

JointVector MoveJProfile::velocityAt(double tS) const {
  if (durationS <= 0 || tS <= 0 || tS >= durationS) return JointVector::Zero();
  double rate = peakRate;
  if (tS < accelTimeS)
    rate = accelRate * tS;
  else if (tS > durationS - accelTimeS)
    rate = accelRate * (durationS - tS);
  return rate * (to - from);
}

MoveJProfile planMoveJ(const JointVector& from, const JointVector& to, const JointMotionLimits& limits) {
  MoveJProfile p;
  p.from = from;
  p.to = to;
  // One normalised profile s(t) for all joints: joint i moves |dq_i| s(t), so its speed and acceleration
  // limits bound ds/dt by v_i / |dq_i| and d2s/dt2 by a_i / |dq_i|. The tightest joint bound wins. (Taking
  // the slowest joint's own profile and stretching the others to it can overload a joint that is fast but
  // weakly accelerating.)
  double rateMax = kInf, accelMax = kInf;
  for (int i = 0; i < 6; ++i) {
    assert(limits.maxVelocity[i] > 0 && limits.maxAcceleration[i] > 0);
    assert(std::isfinite(limits.maxVelocity[i]) && std::isfinite(limits.maxAcceleration[i]));
    const double dq = std::abs(to[i] - from[i]);
    if (dq <= 0) continue;
    rateMax = std::min(rateMax, limits.maxVelocity[i] / dq);
    accelMax = std::min(accelMax, limits.maxAcceleration[i] / dq);
  }
  if (!std::isfinite(rateMax)) return p;  // nothing moves
  p.accelRate = accelMax;
  if (1.0 >= rateMax * rateMax / accelMax) {
    p.peakRate = rateMax;
    p.accelTimeS = rateMax / accelMax;
    p.durationS = 1.0 / rateMax + rateMax / accelMax;
  } else {
    p.accelTimeS = std::sqrt(1.0 / accelMax);
    p.peakRate = accelMax * p.accelTimeS;
    p.durationS = 2 * p.accelTimeS;
  }
  return p;
}

double moveJDurationS(const JointVector& from, const JointVector& to, const JointMotionLimits& limits) {
  return planMoveJ(from, to, limits).durationS;
}

double moveLDurationS(const Eigen::Isometry3d& T_base_from, const Eigen::Isometry3d& T_base_to, double v,
                      double a) {
  assert(v > 0 && a > 0);
  return trapezoidTime((T_base_to.translation() - T_base_from.translation()).norm(), v, a);
}

const char* linearMoveFaultName(LinearMoveFault fault) {
  switch (fault) {
    case LinearMoveFault::kUnreachable:
      return "unreachable";
    case LinearMoveFault::kJointLimit:
      return "joint_limit";
    case LinearMoveFault::kSingularity:
      return "singularity";
    case LinearMoveFault::kJointJump:
      return "joint_jump";
  }
  return "unknown";
}

Eigen::Isometry3d T_rosBaseLink_base() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  return T;
}

Eigen::Isometry3d T_flange_rosEeLink() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  return T;
}

double rotationDistanceRad(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  // atan2 of (sin, cos) instead of acos of the trace: acos loses everything below ~1e-8 rad.
  const Eigen::Matrix3d R = R_a.transpose() * R_b;
  const Eigen::Vector3d v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * v.norm(), 0.5 * (R.trace() - 1));
}

// ------------------------------------------------------------------------------------------------------

UrKinematics::UrKinematics(UrModel model, const Eigen::Isometry3d& T_flange_tool)
    : UrKinematics(UrDh::forModel(model), UrJointLimits::forModel(model), T_flange_tool) {}

UrKinematics::UrKinematics(const UrDh& dh, const UrJointLimits& limits,
                           const Eigen::Isometry3d& T_flange_tool)
    : dh_(dh), limits_(limits) {
  assert(dh_.hasUrStructure());
  setToolTransform(T_flange_tool);
  for (int i = 0; i < 6; ++i) {
    // Exact 0 / +-1 for the right angles, so the zero pose comes out without 6e-17 residue.
    const double s = std::sin(dh_.alpha[i]), c = std::cos(dh_.alpha[i]);
    sinAlpha_[i] =
        std::abs(s) < 1e-15 ? 0.0 : (std::abs(std::abs(s) - 1) < 1e-15 ? std::copysign(1.0, s) : s);
    cosAlpha_[i] =
        std::abs(c) < 1e-15 ? 0.0 : (std::abs(std::abs(c) - 1) < 1e-15 ? std::copysign(1.0, c) : c);
  }
}

void UrKinematics::setToolTransform(const Eigen::Isometry3d& T_flange_tool) {
  T_flange_tool_ = T_flange_tool;
  T_tool_flange_ = T_flange_tool.inverse();
}

double UrKinematics::elbowReachM() const {
  return std::abs(dh_.a[1]) + std::abs(dh_.a[2]);
}

Eigen::Isometry3d UrKinematics::forward(const JointVector& q) const {
  Eigen::Isometry3d T = dhTransform(q[0], dh_.d[0], dh_.a[0], sinAlpha_[0], cosAlpha_[0]);
  for (int i = 1; i < 6; ++i) T = T * dhTransform(q[i], dh_.d[i], dh_.a[i], sinAlpha_[i], cosAlpha_[i]);
  return T;
}

Eigen::Isometry3d UrKinematics::forwardTool(const JointVector& q) const {
  return forward(q) * T_flange_tool_;
}

std::array<Eigen::Isometry3d, 7> UrKinematics::forwardFrames(const JointVector& q) const {
  std::array<Eigen::Isometry3d, 7> frames;
  frames[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i)
    frames[i + 1] = frames[i] * dhTransform(q[i], dh_.d[i], dh_.a[i], sinAlpha_[i], cosAlpha_[i]);
  return frames;
}

Result<IkResult> UrKinematics::inverse(const Eigen::Isometry3d& T_base_flange, double q6Hint) const {
  const Eigen::Matrix3d R = T_base_flange.linear();
  const Eigen::Vector3d p = T_base_flange.translation();
  if (!R.allFinite() || !p.allFinite() || !std::isfinite(q6Hint))
    return makeError(ErrorCode::kInvalidArgument, "IK pose is not finite");
  if (!isRotation(R)) return makeError(ErrorCode::kInvalidArgument, "IK pose rotation is not orthonormal");

  const double d1 = dh_.d[0], a2 = dh_.a[1], a3 = dh_.a[2], d4 = dh_.d[3], d5 = dh_.d[4], d6 = dh_.d[5];
  const Eigen::Vector3d x6 = R.col(0), y6 = R.col(1), z6 = R.col(2);

  // Shoulder (q1). The frame-5 origin p5 = p - d6 z6 depends on the pose only. Joints 2-4 keep it in the
  // plane z1 . x = d4 with z1 = (sin q1, -cos q1, 0): r sin(q1 - phi) = d4.
  const Eigen::Vector3d p5 = p - d6 * z6;
  const double r2 = p5.x() * p5.x() + p5.y() * p5.y();
  if (r2 < d4 * d4 * (1 - kCosSlack)) {
    return makeError(ErrorCode::kNotFound,
                     "pose out of reach: the wrist centre (where the wrist 2 and 3 axes cross) is " +
                         fmt("%.4f", std::sqrt(r2)) +
                         " m from the base axis, closer than the shoulder offset d4 = " + fmt("%.4f", d4) +
                         " m");
  }
  const double shoulderMargin = std::sqrt(std::max(0.0, r2 - d4 * d4));
  const double phi = std::atan2(p5.y(), p5.x());
  const double q1Candidates[2] = {phi + std::atan2(d4, shoulderMargin),
                                  phi + std::atan2(d4, -shoulderMargin)};
  const int q1Count = shoulderMargin > 0 ? 2 : 1;

  IkResult result;
  result.solutions.reserve(8);
  double nearestMiss = kInf, nearestDist = 0;  // the out-of-reach branch that came closest, for the message
  const double reachMax = std::abs(a2) + std::abs(a3), reachMin = std::abs(std::abs(a2) - std::abs(a3));

  for (int i1 = 0; i1 < q1Count; ++i1) {
    const double q1 = q1Candidates[i1];
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    const Eigen::Vector3d z1(s1, -c1, 0);

    // Wrist 2 (q5): cos q5 = z6 . z1; |sin q5| from the parts of z6 along the other two axes of the
    // orthonormal basis {(c1, s1, 0), z1, z0}, which keeps precision near q5 = 0 where acos would not.
    double c5 = clampUnit(z6.dot(z1));
    double s5Abs = norm2(z6.x() * c1 + z6.y() * s1, z6.z());
    {
      // Renormalise: the input rotation is only checked to 1e-6, and T_4_5 below is built from (c5, s5).
      const double n = norm2(c5, s5Abs);
      c5 /= n;
      s5Abs /= n;
    }
    const int q5Count = s5Abs > kWristExact ? 2 : 1;
    // atan2 dominates the cost; the mirrored branches reuse it: atan2(-y, x) = -atan2(y, x), and negating
    // both arguments adds pi.
    const double q5Pos = std::atan2(s5Abs, c5);
    double c6Pos = std::cos(q6Hint), s6Pos = std::sin(q6Hint), q6Pos = q6Hint;
    if (s5Abs > kWristExact) {
      // Wrist 3 (q6): z1 seen from the flange is (cos q6 sin q5, -sin q6 sin q5, cos q5).
      c6Pos = x6.dot(z1);
      s6Pos = -y6.dot(z1);
      const double n = norm2(c6Pos, s6Pos);
      c6Pos /= n;
      s6Pos /= n;
      q6Pos = std::atan2(s6Pos, c6Pos);
    }
    const Eigen::Isometry3d T_1_0 = dhTransform(c1, s1, d1, 0, sinAlpha_[0], cosAlpha_[0]).inverse();
    for (int i5 = 0; i5 < q5Count; ++i5) {
      const double sign5 = i5 == 0 ? 1.0 : -1.0;
      const double s5 = sign5 * s5Abs;
      const double q5 = sign5 * q5Pos;
      const double c6 = sign5 * c6Pos, s6 = sign5 * s6Pos, q6 = i5 == 0 ? q6Pos : q6Pos + kPi;

      // The planar shoulder-elbow-wrist1 chain: T_1_4 = T_0_1^-1 T_0_6 (T_4_5 T_5_6)^-1.
      const Eigen::Isometry3d T_4_6 = dhTransform(c5, s5, d5, 0, sinAlpha_[4], cosAlpha_[4]) *
                                      dhTransform(c6, s6, d6, 0, sinAlpha_[5], cosAlpha_[5]);
      const Eigen::Isometry3d T_1_4 = T_1_0 * T_base_flange * T_4_6.inverse();
      const double px = T_1_4.translation().x(), py = T_1_4.translation().y();
      const double dist2 = px * px + py * py;
      const double c3Raw = (dist2 - a2 * a2 - a3 * a3) / (2 * a2 * a3);
      if (std::abs(c3Raw) > 1 + kCosSlack) {
        const double dist = std::sqrt(dist2);
        const double miss = dist > reachMax ? dist - reachMax : reachMin - dist;
        if (miss < nearestMiss) {
          nearestMiss = miss;
          nearestDist = dist;
        }
        continue;
      }
      const double c3 = clampUnit(c3Raw);
      const double s3Abs = std::sqrt(std::max(0.0, 1 - c3 * c3));
      const double q234 = std::atan2(T_1_4.linear()(1, 0), T_1_4.linear()(0, 0));
      const int q3Count = s3Abs > 0 ? 2 : 1;
      const double q3Pos = std::atan2(s3Abs, c3);
      const double towardsWrist = std::atan2(py, px), elbowOffsetPos = std::atan2(a3 * s3Abs, a2 + a3 * c3);
      for (int i3 = 0; i3 < q3Count; ++i3) {
        const double sign3 = i3 == 0 ? 1.0 : -1.0;
        const double s3 = sign3 * s3Abs;
        const double q3 = sign3 * q3Pos;
        const double q2 = towardsWrist - sign3 * elbowOffsetPos;
        const double q4 = q234 - q2 - q3;

        IkSolution sol;
        sol.q << wrapPi(q1), wrapPi(q2), wrapPi(q3), wrapPi(q4), wrapPi(q5), wrapPi(q6);
        bool duplicate = false;
        for (const IkSolution& other : result.solutions) {
          bool same = true;
          for (int j = 0; j < 6 && same; ++j) same = sameWrapped(other.q[j], sol.q[j], kDuplicateRad);
          if (same) {
            duplicate = true;
            break;
          }
        }
        if (duplicate) continue;
        sol.margins.wrist = std::abs(s5);
        sol.margins.elbow = std::abs(s3);
        sol.margins.shoulderM = shoulderMargin;
        sol.nearSingular = flagSingularities(sol.margins);
        result.solutions.push_back(sol);
      }
    }
  }

  if (result.solutions.empty()) {
    // Report the branch that came closest, in terms of the shoulder-to-wrist-1 distance the elbow must span.
    std::string msg = "pose out of reach: ";
    if (std::isfinite(nearestMiss)) {
      msg += "the wrist 1 axis would be " + fmt("%.4f", nearestDist) +
             " m from the shoulder axis; the elbow spans " + fmt("%.4f", reachMin) + " m to " +
             fmt("%.4f", reachMax) + " m";
    } else {
      msg += "no IK branch exists";
    }
    return makeError(ErrorCode::kNotFound, msg);
  }
  return result;
}

Result<IkResult> UrKinematics::inverseTool(const Eigen::Isometry3d& T_base_tool, double q6Hint) const {
  return inverse(T_base_tool * T_tool_flange_, q6Hint);
}

std::optional<JointVector> UrKinematics::wrapNearest(const JointVector& q,
                                                     const JointVector& reference) const {
  JointVector out;
  for (int i = 0; i < 6; ++i) {
    const double k = std::round((reference[i] - q[i]) / kTwoPi);
    double best = kInf, bestValue = 0;
    // The nearest congruent value may lie outside the limits; then one of its neighbours is the nearest
    // inside.
    for (double dk = -1; dk <= 1; dk += 1) {
      const double v = q[i] + (k + dk) * kTwoPi;
      if (v < limits_.minPosition[i] - 1e-12 || v > limits_.maxPosition[i] + 1e-12) continue;
      const double dist = std::abs(v - reference[i]);
      if (dist < best) {
        best = dist;
        bestValue = v;
      }
    }
    if (!std::isfinite(best)) {
      // Reference far outside the limits: scan the whole window (at most a few values when finite).
      const double lo = std::max(limits_.minPosition[i], -2 * kTwoPi),
                   hi = std::min(limits_.maxPosition[i], 2 * kTwoPi);
      for (double v = q[i] + std::ceil((lo - q[i]) / kTwoPi - 1e-12) * kTwoPi; v <= hi + 1e-12; v += kTwoPi) {
        const double dist = std::abs(v - reference[i]);
        if (dist < best) {
          best = dist;
          bestValue = v;
        }
      }
      if (!std::isfinite(best)) return std::nullopt;
    }
    out[i] = bestValue;
  }
  return out;
}

std::vector<JointVector> UrKinematics::equivalentsWithinLimits(const JointVector& q) const {
  std::array<std::vector<double>, 6> values;
  for (int i = 0; i < 6; ++i) {
    const double lo = std::isinf(limits_.minPosition[i]) ? -kTwoPi : limits_.minPosition[i];
    const double hi = std::isinf(limits_.maxPosition[i]) ? kTwoPi : limits_.maxPosition[i];
    for (double v = q[i] + std::ceil((lo - q[i]) / kTwoPi - 1e-12) * kTwoPi; v <= hi + 1e-12; v += kTwoPi)
      if (v >= lo - 1e-12) values[i].push_back(v);
    if (values[i].empty()) return {};
  }
  std::vector<JointVector> out;
  std::array<size_t, 6> idx{};
  while (true) {
    JointVector v;
    for (int i = 0; i < 6; ++i) v[i] = values[i][idx[i]];
    out.push_back(v);
    int j = 0;
    while (j < 6 && ++idx[j] == values[j].size()) idx[j++] = 0;
    if (j == 6) break;
  }
  return out;
}

Result<IkSolution> UrKinematics::nearestInverse(const Eigen::Isometry3d& T_base_flange,
                                                const JointVector& qCurrent,
                                                const JointVector& weights) const {
  Result<IkResult> ik = inverse(T_base_flange, qCurrent[5]);
  if (!ik) return ik.error();
  double bestDist = kInf;
  IkSolution best;
  for (const IkSolution& sol : ik->solutions) {
    const std::optional<JointVector> wrapped = wrapNearest(sol.q, qCurrent);
    if (!wrapped) continue;
    const double dist = std::sqrt((weights.array() * (*wrapped - qCurrent).array().square()).sum());
    if (dist < bestDist) {
      bestDist = dist;
      best = sol;
      best.q = *wrapped;
    }
  }
  if (!std::isfinite(bestDist))
    return makeError(ErrorCode::kNotFound, "no IK solution lies within the joint limits");
  return best;
}

Result<IkSolution> UrKinematics::nearestInverseTool(const Eigen::Isometry3d& T_base_tool,
                                                    const JointVector& qCurrent,
                                                    const JointVector& weights) const {
  return nearestInverse(T_base_tool * T_tool_flange_, qCurrent, weights);
}

SingularityMargins UrKinematics::singularityMargins(const JointVector& q) const {
  SingularityMargins m;
  m.wrist = std::abs(std::sin(q[4]));
  m.elbow = std::abs(std::sin(q[2]));
  // Frame-5 origin p5 = flange origin - d6 z6. Its horizontal distance r from the joint-1 axis splits into d4
  // along z1 and the margin along (cos q1, sin q1, 0); reading the margin off directly avoids the
  // cancellation in sqrt(r^2 - d4^2) near the singularity.
  const Eigen::Isometry3d T = forward(q);
  const Eigen::Vector3d p5 = T.translation() - dh_.d[5] * T.linear().col(2);
  m.shoulderM = std::abs(p5.x() * std::cos(q[0]) + p5.y() * std::sin(q[0]));
  return m;
}

SingularityFlags UrKinematics::flagSingularities(const SingularityMargins& margins) const {
  SingularityFlags f;
  f.wrist = margins.wrist < thresholds_.wrist;
  f.elbow = margins.elbow < thresholds_.elbow;
  f.shoulder = margins.shoulderM < thresholds_.shoulderM;
  return f;
}

LinearMoveCheck UrKinematics::checkLinearMove(const Eigen::Isometry3d& T_base_from,
                                              const Eigen::Isometry3d& T_base_to, const JointVector& qStart,
                                              const LinearMoveOptions& options) const {
  assert(options.maxStepM > 0 && options.maxStepRad > 0 && options.maxJointStepRad > 0);
  LinearMoveCheck check;
  check.minMargins = {kInf, kInf, kInf};

  const Eigen::Vector3d p0 = T_base_from.translation(), p1 = T_base_to.translation();
  const Eigen::Quaterniond r0(T_base_from.linear()), r1(T_base_to.linear());
  const double length = (p1 - p0).norm();
  const double angle = rotationDistanceRad(T_base_from.linear(), T_base_to.linear());
  // The 1e-9 keeps an exact multiple of the step (0.05 m / 2 mm) from gaining a sample through rounding.
  const int steps = std::max(
      1, static_cast<int>(std::ceil(std::max(length / options.maxStepM, angle / options.maxStepRad) - 1e-9)));
  check.sampleCount = steps + 1;
  check.joints.reserve(static_cast<size_t>(check.sampleCount));

  // Track joints continuously from qStart (no wrapping into the limits): the controller moves continuously
  // too, so running past a limit is a real fault, not something a 2 pi jump could fix.
  const JointVector unlimitedMin = JointVector::Constant(-kInf), unlimitedMax = JointVector::Constant(kInf);
  UrKinematics tracker(dh_, UrJointLimits{unlimitedMin, unlimitedMax, limits_.maxVelocity}, T_flange_tool_);
  tracker.thresholds_ = thresholds_;

  JointVector previous = qStart;
  for (int k = 0; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = r0.slerp(s, r1).normalized().toRotationMatrix();
    T.translation() = p0 + s * (p1 - p0);

    auto fail = [&](LinearMoveFault fault, std::string message) {
      check.failure = LinearMoveFailure{k, s, fault, T, std::move(message)};
      return check;
    };

    Result<IkSolution> sol = tracker.nearestInverseTool(T, previous, options.weights);
    if (!sol) return fail(LinearMoveFault::kUnreachable, sol.error().message);
    const JointVector& q = sol->q;

    if (sol->nearSingular.any()) {
      const SingularityMargins& m = sol->margins;
      std::string which = sol->nearSingular.wrist   ? "wrist (|sin q5| = " + fmt("%.4f", m.wrist) + ")"
                          : sol->nearSingular.elbow ? "elbow (|sin q3| = " + fmt("%.4f", m.elbow) + ")"
                                                    : "shoulder (margin " + fmt("%.4f", m.shoulderM) + " m)";
      return fail(LinearMoveFault::kSingularity, "near the " + which + " singularity");
    }

    const double step = (q - previous).cwiseAbs().maxCoeff();
    if (step > options.maxJointStepRad) {
      int j = 0;
      (q - previous).cwiseAbs().maxCoeff(&j);
      return fail(LinearMoveFault::kJointJump, "joint " + std::to_string(j + 1) + " changes by " +
                                                   fmt("%.3f", step) + " rad in one step (allowed " +
                                                   fmt("%.3f", options.maxJointStepRad) + " rad)");
    }
    for (int j = 0; j < 6; ++j) {
      if (q[j] < limits_.minPosition[j] - 1e-12 || q[j] > limits_.maxPosition[j] + 1e-12) {
        const double bound = q[j] < limits_.minPosition[j] ? limits_.minPosition[j] : limits_.maxPosition[j];
        return fail(LinearMoveFault::kJointLimit, "joint " + std::to_string(j + 1) + " at " +
                                                      fmt("%.4f", q[j]) + " rad is beyond its limit " +
                                                      fmt("%.4f", bound) + " rad");
      }
    }
    check.joints.push_back(q);
    if (k > 0) check.maxJointStepRad = std::max(check.maxJointStepRad, step);
    check.minMargins.wrist = std::min(check.minMargins.wrist, sol->margins.wrist);
    check.minMargins.elbow = std::min(check.minMargins.elbow, sol->margins.elbow);
    check.minMargins.shoulderM = std::min(check.minMargins.shoulderM, sol->margins.shoulderM);
    previous = q;
  }
  return check;
}

}  // namespace specscan::core
