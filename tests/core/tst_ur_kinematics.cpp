// UR3 / UR3e kinematics: DH forward kinematics against hand-derived poses and an independent geometric
// construction, closed-form IK round trips on random configurations, unreachable poses, singularity flags,
// nearest-solution choice, moveJ timing and the linear-move check.
//
// Hand derivation of the known poses (standard DH, T_{i-1,i} = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
// alpha = (pi/2, 0, 0, pi/2, -pi/2, 0), a2 < 0, a3 < 0; base = the controller's base frame = DH frame 0):
//
// q = 0:
//   frame 1: origin (0, 0, d1); Rx(pi/2) gives x1 = x0, y1 = z0, z1 = -y0.
//   frame 2: Tx(a2) -> origin (a2, 0, d1); frame 3: Tx(a3) -> (a2 + a3, 0, d1); axes as frame 1.
//   frame 4: Tz(d4) along z3 = -y0 -> (a2 + a3, -d4, d1); Rx(pi/2): x4 = x0, y4 = -y0, z4 = -z0.
//   frame 5: Tz(d5) along z4 = -z0 -> (a2 + a3, -d4, d1 - d5); Rx(-pi/2): x5 = x0, y5 = z0, z5 = -y0.
//   frame 6: Tz(d6) along z5 = -y0 -> flange (a2 + a3, -(d4 + d6), d1 - d5), axes x6 = x0, y6 = z0, z6 = -y0,
//            i.e. R = Rx(+pi/2): URScript pose p[a2 + a3, -(d4 + d6), d1 - d5, 1.5708, 0, 0].
//   UR3:  (-0.24365 - 0.21325, -(0.11235 + 0.0819), 0.1519 - 0.08535)  = (-0.45690, -0.19425, 0.06655) m
//   UR3e: (-0.24355 - 0.2132,  -(0.13105 + 0.0921), 0.15185 - 0.08535) = (-0.45675, -0.22315, 0.06650) m
//   (The arm lies along base -x because a2, a3 < 0; ROS's base_link, turned 180 deg, sees it along +x.)
//
// q = (0, -pi/2, 0, -pi/2, 0, 0), "home", arm upright:
//   q2 = -pi/2 about z1 = -y0: x2 = cos(q2) x1 + sin(q2) y1 = -z0, y2 = x0; frame 2 origin (0, 0, d1) + a2 x2
//   = (0, 0, d1 - a2), frame 3 origin (0, 0, d1 - a2 - a3). q4 = -pi/2 about z3 = -y0: x4' = -x0, y4' = -z0;
//   Tz(d4) -> (0, -d4, d1 - a2 - a3); Rx(pi/2): x4 = -x0, y4 = -y0, z4 = z0. Tz(d5) along z0 ->
//   (0, -d4, d1 - a2 - a3 + d5); Rx(-pi/2): x5 = -x0, y5 = -z0, z5 = -y0. Tz(d6) along -y0:
//   flange (0, -(d4 + d6), d1 - a2 - a3 + d5), R = [[-1, 0, 0], [0, 0, -1], [0, -1, 0]] (columns x6 y6 z6).
//   UR3:  (0, -0.19425, 0.1519 + 0.24365 + 0.21325 + 0.08535)  = (0, -0.19425, 0.69415) m
//   UR3e: (0, -0.22315, 0.15185 + 0.24355 + 0.2132 + 0.08535)  = (0, -0.22315, 0.69395) m
//
// q = (0, -pi/2, 0, 0, 0, 0), upper arm and forearm up, wrist not bent:
//   frame 3 as above, x3 = -z0, y3 = x0, z3 = -y0. q4 = 0: Tz(d4) -> (0, -d4, d1 - a2 - a3); Rx(pi/2): x4 =
//   -z0, y4 = -y0, z4 = -x0. Tz(d5) along -x0 -> (-d5, -d4, d1 - a2 - a3); Rx(-pi/2): z5 = y4 = -y0. Tz(d6):
//   flange (-d5, -(d4 + d6), d1 - a2 - a3). UR3: (-0.08535, -0.19425, 0.1519 + 0.24365 + 0.21325 = 0.60880)
//   m.
//
// q = (pi/2, 0, 0, 0, 0, 0): the q = 0 pose turned 90 deg about z0: (d4 + d6, a2 + a3, d1 - d5)
//   UR3: (0.19425, -0.45690, 0.06655) m.
//
// q = (0, 0, 0, 0, pi/2, 0): from q = 0, frame 5's origin (a2 + a3, -d4, d1 - d5) stays; z5 = -y0 turns by
// +90 deg
//   about z4 = -z0, i.e. by -90 deg about z0: -y0 -> -x0. Flange (a2 + a3 - d6, -d4, d1 - d5).
//   UR3: (-0.53880, -0.11235, 0.06655) m.
#include <QtTest>

#include <chrono>
#include <cmath>
#include <random>

#include "core/kinematics/ur_kinematics.h"

using namespace specscan::core;

namespace {

constexpr double kPi = 3.14159265358979323846;

JointVector jv(double a, double b, double c, double d, double e, double f) {
  JointVector q;
  q << a, b, c, d, e, f;
  return q;
}

double wrapPi(double x) {
  return std::remainder(x, 2 * kPi);
}

// Largest |q_a - q_b| over the joints, modulo 2 pi.
double jointDistanceMod2Pi(const JointVector& a, const JointVector& b) {
  double m = 0;
  for (int i = 0; i < 6; ++i) m = std::max(m, std::abs(wrapPi(a[i] - b[i])));
  return m;
}

double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}
double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return rotationDistanceRad(a.linear(), b.linear());
}

// Second, independent forward kinematics: rotate the q = 0 flange pose about each joint axis, taken at q = 0
// (product of exponentials). Axes at q = 0 from the derivation in the file header: joint i turns about
// z_{i-1}.
//   joint 1: +z0 through (0, 0, 0)            joint 2: -y0 through (0, 0, d1)
//   joint 3: -y0 through (a2, 0, d1)          joint 4: -y0 through (a2 + a3, 0, d1)
//   joint 5: -z0 through (a2 + a3, -d4, d1)   joint 6: -y0 through (a2 + a3, -d4, d1 - d5)
//   M = flange at q = 0: Rx(pi/2) at (a2 + a3, -(d4 + d6), d1 - d5).
Eigen::Isometry3d geometricForward(const UrDh& dh, const JointVector& q) {
  const double d1 = dh.d[0], a2 = dh.a[1], a3 = dh.a[2], d4 = dh.d[3], d5 = dh.d[4], d6 = dh.d[5];
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitY(),
                                   -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                   -Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()};
  const Eigen::Vector3d points[6] = {{0, 0, 0},        {0, 0, d1},         {a2, 0, d1},
                                     {a2 + a3, 0, d1}, {a2 + a3, -d4, d1}, {a2 + a3, -d4, d1 - d5}};
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  M.translation() << a2 + a3, -(d4 + d6), d1 - d5;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    Eigen::Isometry3d screw = Eigen::Isometry3d::Identity();
    screw.translate(points[i]);
    screw.rotate(Eigen::AngleAxisd(q[i], axes[i]));
    screw.translate(-points[i]);
    T = T * screw;
  }
  return T * M;
}

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

// A typical scanning pose of the UR3: arm in front, flange pointing down-ish.
const JointVector kWorkPose = jv(0.3, -1.2, 1.5, -1.87, -1.57, 0.2);

}  // namespace

class TestUrKinematics : public QObject {
  Q_OBJECT
 private slots:
  void dhTables() {
    // devices.md 1.5.
    const UrDh ur3 = UrDh::forModel(UrModel::kUr3);
    QCOMPARE(ur3.d[0], 0.1519);
    QCOMPARE(ur3.a[1], -0.24365);
    QCOMPARE(ur3.a[2], -0.21325);
    QCOMPARE(ur3.d[3], 0.11235);
    QCOMPARE(ur3.d[4], 0.08535);
    QCOMPARE(ur3.d[5], 0.0819);
    const UrDh ur3e = UrDh::forModel(UrModel::kUr3e);
    QCOMPARE(ur3e.d[0], 0.15185);
    QCOMPARE(ur3e.a[1], -0.24355);
    QCOMPARE(ur3e.a[2], -0.2132);
    QCOMPARE(ur3e.d[3], 0.13105);
    QCOMPARE(ur3e.d[4], 0.08535);
    QCOMPARE(ur3e.d[5], 0.0921);
    QVERIFY(ur3.hasUrStructure() && ur3e.hasUrStructure());
    QVERIFY(std::abs(UrKinematics(UrModel::kUr3).elbowReachM() - 0.4569) < 1e-12);

    const UrJointLimits l3 = UrJointLimits::forModel(UrModel::kUr3),
                        l3e = UrJointLimits::forModel(UrModel::kUr3e);
    QVERIFY(l3.isUnlimited(5) && !l3.isUnlimited(4) && !l3e.isUnlimited(5));
    QCOMPARE(l3.maxPosition[0], 2 * kPi);
    QCOMPARE(l3.maxVelocity[0], kPi);               // 180 deg/s
    QCOMPARE(l3e.maxVelocity[5], 2 * kPi);          // 360 deg/s
    QVERIFY(l3.contains(jv(0, 0, 0, 0, 0, 10.0)));  // CB3 wrist 3 turns without end
    QVERIFY(!l3e.contains(jv(0, 0, 0, 0, 0, 10.0)));
    QVERIFY(!l3.contains(jv(6.3, 0, 0, 0, 0, 0)));
  }

  void knownPoses() {
    struct Case {
      UrModel model;
      JointVector q;
      Eigen::Vector3d p;
    };
    // Positions derived by hand in the file header.
    const Case cases[] = {
        {UrModel::kUr3, JointVector::Zero(), {-0.45690, -0.19425, 0.06655}},
        {UrModel::kUr3e, JointVector::Zero(), {-0.45675, -0.22315, 0.06650}},
        {UrModel::kUr3, jv(0, -kPi / 2, 0, -kPi / 2, 0, 0), {0, -0.19425, 0.69415}},
        {UrModel::kUr3e, jv(0, -kPi / 2, 0, -kPi / 2, 0, 0), {0, -0.22315, 0.69395}},
        {UrModel::kUr3, jv(0, -kPi / 2, 0, 0, 0, 0), {-0.08535, -0.19425, 0.60880}},
        {UrModel::kUr3, jv(kPi / 2, 0, 0, 0, 0, 0), {0.19425, -0.45690, 0.06655}},
        {UrModel::kUr3, jv(0, 0, 0, 0, kPi / 2, 0), {-0.53880, -0.11235, 0.06655}},
    };
    for (const Case& c : cases) {
      const UrKinematics kin(c.model);
      const Eigen::Isometry3d T = kin.forward(c.q);
      QVERIFY2((T.translation() - c.p).norm() < 1e-12,
               qPrintable(QString("%1 q = %2 %3 %4 %5 %6 %7: got %8 %9 %10")
                              .arg(urModelName(c.model))
                              .arg(c.q[0])
                              .arg(c.q[1])
                              .arg(c.q[2])
                              .arg(c.q[3])
                              .arg(c.q[4])
                              .arg(c.q[5])
                              .arg(T.translation().x(), 0, 'f', 6)
                              .arg(T.translation().y(), 0, 'f', 6)
                              .arg(T.translation().z(), 0, 'f', 6)));
    }
    const UrKinematics ur3(UrModel::kUr3);
    Eigen::Matrix3d R0;  // q = 0: Rx(+90 deg)
    R0 << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    QVERIFY((ur3.forward(JointVector::Zero()).linear() - R0).norm() < 1e-15);
    Eigen::Matrix3d Rhome;  // home: columns x6 = -x0, y6 = -z0, z6 = -y0
    Rhome << -1, 0, 0, 0, 0, -1, 0, -1, 0;
    QVERIFY((ur3.forward(jv(0, -kPi / 2, 0, -kPi / 2, 0, 0)).linear() - Rhome).norm() < 1e-15);
    // URScript's rotation vector of the zero pose: (pi/2, 0, 0).
    const Eigen::AngleAxisd aa(R0);
    QVERIFY((aa.angle() * aa.axis() - Eigen::Vector3d(kPi / 2, 0, 0)).norm() < 1e-12);
  }

  void rosFrames() {
    // ROS base_link is the controller base turned 180 deg about z; ee_link has x along the flange normal. At
    // q = 0 that gives what ur_kinematics' forward() (base_link -> ee_link) returns, worked out by hand from
    // its formulas: p = (-a2 - a3, d4 + d6, d1 - d5), R = [[0, 1, 0], [1, 0, 0], [0, 0, -1]].
    const UrKinematics ur3(UrModel::kUr3);
    const Eigen::Isometry3d T =
        T_rosBaseLink_base() * ur3.forward(JointVector::Zero()) * T_flange_rosEeLink();
    QVERIFY((T.translation() - Eigen::Vector3d(0.45690, 0.19425, 0.06655)).norm() < 1e-12);
    Eigen::Matrix3d R;
    R << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    QVERIFY((T.linear() - R).norm() < 1e-15);
    // ee_link x = flange z, for any q.
    const JointVector q = jv(0.4, -1.0, 0.7, 0.2, 1.1, -0.3);
    const Eigen::Isometry3d Tf = ur3.forward(q);
    QVERIFY(((Tf * T_flange_rosEeLink()).linear().col(0) - Tf.linear().col(2)).norm() < 1e-15);
  }

  void forwardTwoMethods() {
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> angle(-2 * kPi, 2 * kPi);
    for (UrModel model : {UrModel::kUr3, UrModel::kUr3e}) {
      const UrKinematics kin(model);
      double worstP = 0, worstR = 0;
      for (int n = 0; n < 2000; ++n) {
        JointVector q;
        for (int i = 0; i < 6; ++i) q[i] = angle(rng);
        const Eigen::Isometry3d a = kin.forward(q), b = geometricForward(kin.dh(), q);
        worstP = std::max(worstP, positionError(a, b));
        worstR = std::max(worstR, rotationError(a, b));
        const auto frames = kin.forwardFrames(q);
        QVERIFY(positionError(frames[6], a) < 1e-15 && rotationError(frames[6], a) < 1e-15);
      }
      qInfo("%s: DH product vs geometric construction: max %.2e m, %.2e rad", urModelName(model), worstP,
            worstR);
      QVERIFY(worstP < 1e-12);
      QVERIFY(worstR < 1e-12);
    }
  }

  void roundTrip() {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> angle(-2 * kPi, 2 * kPi);
    for (UrModel model : {UrModel::kUr3, UrModel::kUr3e}) {
      const UrKinematics kin(model);
      const int n = 5000;
      double worstP = 0, worstR = 0, worstOriginal = 0, worstMargin = 0;
      long solutions = 0;
      double ikSeconds = 0;
      for (int k = 0; k < n; ++k) {
        JointVector q;
        for (int i = 0; i < 6; ++i) q[i] = angle(rng);
        const Eigen::Isometry3d T = kin.forward(q);
        const auto t0 = std::chrono::steady_clock::now();
        const Result<IkResult> ik = kin.inverse(T, wrapPi(q[5]));
        ikSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        QVERIFY2(ik.ok(), ik.ok() ? "" : ik.error().toString().c_str());
        QVERIFY(!ik->solutions.empty() && ik->solutions.size() <= 8);
        solutions += static_cast<long>(ik->solutions.size());
        double best = 1e9;
        const IkSolution* match = nullptr;
        for (const IkSolution& s : ik->solutions) {
          const Eigen::Isometry3d Ts = kin.forward(s.q);
          worstP = std::max(worstP, positionError(Ts, T));
          worstR = std::max(worstR, rotationError(Ts, T));
          for (int i = 0; i < 6; ++i) QVERIFY(s.q[i] > -kPi && s.q[i] <= kPi);
          const double dq = jointDistanceMod2Pi(s.q, q);
          if (dq < best) {
            best = dq;
            match = &s;
          }
        }
        worstOriginal = std::max(worstOriginal, best);
        // The margins the IK reports are those of the configuration.
        const SingularityMargins m = kin.singularityMargins(q);
        worstMargin = std::max({worstMargin, std::abs(m.wrist - match->margins.wrist),
                                std::abs(m.elbow - match->margins.elbow),
                                std::abs(m.shoulderM - match->margins.shoulderM)});
        // The original, wrapped back into its own 2 pi branch, is exactly recovered.
        const std::optional<JointVector> back = kin.wrapNearest(match->q, q);
        QVERIFY(back && (*back - q).cwiseAbs().maxCoeff() < 1e-6);
      }
      qInfo(
          "%s: %d poses, %.2f solutions/pose, max position error %.2e m, rotation %.2e rad, original joints "
          "recovered within %.2e rad, margins within %.1e; IK %.0f ns per call",
          urModelName(model), n, static_cast<double>(solutions) / n, worstP, worstR, worstOriginal,
          worstMargin, ikSeconds / n * 1e9);
      QVERIFY(worstP < 1e-9);
      QVERIFY(worstR < 1e-9);
      QVERIFY(worstOriginal < 1e-6);
      QVERIFY(worstMargin < 1e-9);
    }
  }

  void singularInputsStillSolve() {
    // Exactly singular configurations: q = 0 (wrist and elbow), home (wrist), a folded elbow with a straight
    // wrist. Fewer solutions, all exact; the one that is the configuration is flagged (the other shoulder
    // branch is generally not singular).
    for (UrModel model : {UrModel::kUr3, UrModel::kUr3e}) {
      const UrKinematics kin(model);
      for (const JointVector& q : {JointVector(JointVector::Zero()), jv(0, -kPi / 2, 0, -kPi / 2, 0, 0),
                                   jv(0.5, -1.0, kPi, 0.3, 0.0, 0.7)}) {
        const Eigen::Isometry3d T = kin.forward(q);
        const Result<IkResult> ik = kin.inverse(T, q[5]);
        QVERIFY(ik.ok());
        QVERIFY(ik->solutions.size() < 8);
        bool found = false;
        for (const IkSolution& s : ik->solutions) {
          QVERIFY(positionError(kin.forward(s.q), T) < 1e-9);
          QVERIFY(rotationError(kin.forward(s.q), T) < 1e-9);
          if (jointDistanceMod2Pi(s.q, q) < 1e-6) {
            found = true;
            QVERIFY(s.nearSingular.wrist);
          }
        }
        QVERIFY(found);
      }
    }
  }

  void toolTransform() {
    // A camera mount: 30 deg about flange x, 50 mm sideways, 120 mm out.
    Eigen::Isometry3d T_flange_tool = Eigen::Isometry3d::Identity();
    T_flange_tool.translate(Eigen::Vector3d(0, 0.05, 0.12));
    T_flange_tool.rotate(Eigen::AngleAxisd(kPi / 6, Eigen::Vector3d::UnitX()));
    const UrKinematics kin(UrModel::kUr3e, T_flange_tool);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    for (int n = 0; n < 500; ++n) {
      JointVector q;
      for (int i = 0; i < 6; ++i) q[i] = angle(rng);
      const Eigen::Isometry3d T_base_tool = kin.forwardTool(q);
      QVERIFY(positionError(T_base_tool, kin.forward(q) * T_flange_tool) < 1e-15);
      const Result<IkResult> ik = kin.inverseTool(T_base_tool, q[5]);
      QVERIFY(ik.ok());
      for (const IkSolution& s : ik->solutions) {
        QVERIFY(positionError(kin.forwardTool(s.q), T_base_tool) < 1e-9);
        QVERIFY(rotationError(kin.forwardTool(s.q), T_base_tool) < 1e-9);
      }
      const Result<IkSolution> near = kin.nearestInverseTool(T_base_tool, q);
      QVERIFY(near.ok() && (near->q - q).cwiseAbs().maxCoeff() < 1e-6);
    }
  }

  void unreachable() {
    const UrKinematics kin(UrModel::kUr3);
    // 0.7 m out along base x at shoulder height: the wrist 1 axis would be ~0.6 m from the shoulder axis, the
    // elbow spans 0.4569 m.
    const Eigen::Isometry3d far = pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.7, 0.0, 0.15));
    const Result<IkResult> ik = kin.inverse(far);
    QVERIFY(!ik.ok());
    QCOMPARE(ik.error().code, ErrorCode::kNotFound);
    QVERIFY(ik.error().message.find("pose out of reach") != std::string::npos);
    QVERIFY(ik.error().message.find("0.4569 m") != std::string::npos);
    QVERIFY(ik.error().message.find("0.6113 m from the shoulder axis") != std::string::npos);
    qInfo("%s", ik.error().message.c_str());
    QVERIFY(!kin.nearestInverse(far, JointVector::Zero()).ok());

    // Flange pointing up on the base axis: the wrist centre is on the joint-1 axis, inside the d4 offset.
    const Eigen::Isometry3d onAxis = pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 0.4));
    const Result<IkResult> ik2 = kin.inverse(onAxis);
    QVERIFY(!ik2.ok());
    QCOMPARE(ik2.error().code, ErrorCode::kNotFound);
    QVERIFY(ik2.error().message.find("from the base axis") != std::string::npos);
    qInfo("%s", ik2.error().message.c_str());

    // Bad input.
    Eigen::Isometry3d skew = Eigen::Isometry3d::Identity();
    skew.linear()(0, 1) = 0.3;
    QCOMPARE(kin.inverse(skew).error().code, ErrorCode::kInvalidArgument);
  }

  void singularityFlags() {
    const UrKinematics kin(UrModel::kUr3);
    auto matchOf = [&](const JointVector& q) {
      const Result<IkResult> ik = kin.inverse(kin.forward(q), q[5]);
      for (const IkSolution& s : ik->solutions)
        if (jointDistanceMod2Pi(s.q, q) < 1e-6) return s;
      return IkSolution{};
    };
    // Wrist: q5 = 0.01 -> |sin q5| = 0.01 < 0.05.
    IkSolution s = matchOf(jv(0.3, -1.0, 1.2, -0.5, 0.01, 0.4));
    QVERIFY(std::abs(s.margins.wrist - std::sin(0.01)) < 1e-9);
    QVERIFY(s.nearSingular.wrist && !s.nearSingular.elbow);
    // Elbow: q3 = 0.02.
    s = matchOf(jv(0.3, -1.0, 0.02, -0.5, 1.0, 0.4));
    QVERIFY(s.nearSingular.elbow && !s.nearSingular.wrist);
    // Away from all three.
    s = matchOf(kWorkPose);
    QVERIFY(!s.nearSingular.any());
    QVERIFY(!kin.flagSingularities(kin.singularityMargins(kWorkPose)).any());

    // Shoulder: flange pointing down with the wrist 2 centre p5 at horizontal distance r from the joint-1
    // axis, r^2 = d4^2 + e^2, so the margin sqrt(r^2 - d4^2) is e. e = 0 is the singularity itself.
    const double d4 = kin.dh().d[3], d6 = kin.dh().d[5];
    const Eigen::Matrix3d down = Eigen::Vector3d(1, -1, -1).asDiagonal();
    for (double e : {0.0, 0.005, 0.05}) {
      const Eigen::Vector3d p5(e, -d4, 0.3);
      const Result<IkResult> ik = kin.inverse(pose(down, p5 - d6 * Eigen::Vector3d::UnitZ()));
      QVERIFY(ik.ok());
      for (const IkSolution& sol : ik->solutions) {
        // sqrt(r^2 - d4^2) cancels near e = 0: ~sqrt(eps) d4 absolute error there.
        QVERIFY(std::abs(sol.margins.shoulderM - e) < 1e-7);
        QCOMPARE(sol.nearSingular.shoulder, e < 0.01);
        QVERIFY(std::abs(kin.singularityMargins(sol.q).shoulderM - e) < 1e-7);
      }
      if (e == 0.0) QVERIFY(ik->solutions.size() <= 4);  // both shoulder branches coincide
    }
  }

  void nearestSolution() {
    const UrKinematics kin(UrModel::kUr3e);
    const Eigen::Isometry3d T = kin.forward(kWorkPose);
    // Slightly off the configuration: the nearest solution is the configuration.
    const JointVector current = kWorkPose + jv(0.05, -0.04, 0.03, 0.05, -0.02, 0.04);
    Result<IkSolution> s = kin.nearestInverse(T, current);
    QVERIFY(s.ok());
    QVERIFY((s->q - kWorkPose).cwiseAbs().maxCoeff() < 1e-9);

    // A base angle beyond pi stays in its 2 pi branch when the robot is there.
    JointVector wound = kWorkPose;
    wound[0] = 4.0;   // the IK reports 4 - 2 pi
    wound[5] = -5.0;  // and 2 pi - 5
    s = kin.nearestInverse(kin.forward(wound), wound);
    QVERIFY(s.ok());
    QVERIFY((s->q - wound).cwiseAbs().maxCoeff() < 1e-9);
    QCOMPARE(kin.equivalentsWithinLimits(kWorkPose).size(), size_t(64));
    for (const JointVector& e : kin.equivalentsWithinLimits(kWorkPose)) {
      QVERIFY(kin.withinLimits(e));
      QVERIFY(jointDistanceMod2Pi(e, kWorkPose) < 1e-12);
    }
    QCOMPARE(kin.equivalentsWithinLimits(JointVector::Zero()).size(), size_t(729));  // 0, +-2 pi each

    // Weights: current = solution A on joints 1-3 and solution B on joints 4-6. Heavy weights on 1-3 pick A,
    // heavy weights on 4-6 pick B.
    const Result<IkResult> all = kin.inverse(T);
    QVERIFY(all.ok() && all->solutions.size() >= 2);
    const JointVector A = all->solutions[0].q;
    JointVector B;
    bool haveB = false;
    for (const IkSolution& sol : all->solutions) {
      JointVector d;
      for (int i = 0; i < 6; ++i) d[i] = std::abs(wrapPi(sol.q[i] - A[i]));
      if (d.head<3>().minCoeff() > 0.1 && d.tail<3>().minCoeff() > 0.1) {
        B = sol.q;
        haveB = true;
        break;
      }
    }
    QVERIFY(haveB);
    JointVector mix;
    mix << A.head<3>(), B.tail<3>();
    s = kin.nearestInverse(T, mix, jv(1e3, 1e3, 1e3, 1e-3, 1e-3, 1e-3));
    QVERIFY(s.ok() && jointDistanceMod2Pi(s->q, A) < 1e-9);
    s = kin.nearestInverse(T, mix, jv(1e-3, 1e-3, 1e-3, 1e3, 1e3, 1e3));
    QVERIFY(s.ok() && jointDistanceMod2Pi(s->q, B) < 1e-9);

    // Limits narrower than the IK's raw output: a ROS-style elbow limit of +/- pi, and a base limit [0, 2
    // pi].
    UrJointLimits limits = UrJointLimits::forModel(UrModel::kUr3e);
    limits.minPosition[0] = 0;
    limits.minPosition[2] = -kPi;
    limits.maxPosition[2] = kPi;
    const UrKinematics restricted(kin.dh(), limits);
    s = restricted.nearestInverse(T, JointVector::Zero());
    QVERIFY(s.ok());
    QVERIFY(restricted.withinLimits(s->q));
    QVERIFY(positionError(restricted.forward(s->q), T) < 1e-9);
  }

  void moveJTiming() {
    // URScript defaults v = 1.05 rad/s, a = 1.4 rad/s^2 on the leading axis.
    const JointMotionLimits ur = JointMotionLimits::uniform(1.05, 1.4);
    // Base by pi/2: cruise is reached (pi/2 > v^2/a = 0.7875 rad), T = d/v + v/a = 1.495997 + 0.75 = 2.245997
    // s.
    const JointVector q0 = JointVector::Zero();
    QVERIFY(std::abs(moveJDurationS(q0, jv(kPi / 2, 0, 0, 0, 0, 0), ur) - (kPi / 2 / 1.05 + 0.75)) < 1e-12);
    QVERIFY(std::abs(moveJDurationS(q0, jv(kPi / 2, 0, 0, 0, 0, 0), ur) - 2.245997) < 1e-6);
    // 0.5 rad never reaches cruise: T = 2 sqrt(d / a) = 2 sqrt(0.357143) = 1.195229 s.
    QVERIFY(std::abs(moveJDurationS(q0, jv(0, 0.5, 0, 0, 0, 0), ur) - 1.195229) < 1e-6);
    // A smaller move on another joint changes nothing: the leading joint sets the time.
    QVERIFY(std::abs(moveJDurationS(q0, jv(kPi / 2, 0.3, -0.2, 0.1, 0, 0), ur) - 2.245997) < 1e-6);
    QCOMPARE(moveJDurationS(q0, q0, ur), 0.0);

    // Per-joint limits where the joint with the smaller move is the slow one: joint 1 moves 1 rad with v 1, a
    // 10 (alone: 1/1 + 1/10 = 1.1 s); joint 2 moves 0.5 rad with v 10, a 0.5 (alone: triangle 2 sqrt(0.5/0.5)
    // = 2 s). Together: ds/dt <= min(1/1, 10/0.5) = 1, d2s/dt2 <= min(10/1, 0.5/0.5) = 1 -> 1/1 + 1/1 = 2 s.
    JointMotionLimits mixed = JointMotionLimits::uniform(100, 100);
    mixed.maxVelocity[0] = 1;
    mixed.maxAcceleration[0] = 10;
    mixed.maxVelocity[1] = 10;
    mixed.maxAcceleration[1] = 0.5;
    const JointVector q1 = jv(1, 0.5, 0, 0, 0, 0);
    const MoveJProfile p = planMoveJ(q0, q1, mixed);
    QVERIFY(std::abs(p.durationS - 2.0) < 1e-12);
    // The profile: ends where it should, symmetric, within every joint's limits, continuous.
    QVERIFY((p.positionAt(0) - q0).norm() < 1e-15);
    QVERIFY((p.positionAt(p.durationS) - q1).norm() < 1e-12);
    QVERIFY((p.positionAt(p.durationS / 2) - (q0 + q1) / 2).norm() < 1e-12);
    const double dt = 1e-4;
    JointVector prevV = JointVector::Zero(), prevQ = q0;
    for (double t = dt; t <= p.durationS + 1e-12; t += dt) {
      const JointVector v = p.velocityAt(t), q = p.positionAt(t);
      for (int i = 0; i < 6; ++i) {
        QVERIFY(std::abs(v[i]) <= mixed.maxVelocity[i] + 1e-9);
        QVERIFY(std::abs(v[i] - prevV[i]) / dt <= mixed.maxAcceleration[i] + 1e-6);
        QVERIFY(std::abs((q[i] - prevQ[i]) / dt - 0.5 * (v[i] + prevV[i])) < 1e-4);
      }
      prevV = v;
      prevQ = q;
    }

    // The UR3's own speed limits (pi rad/s base, 2 pi rad/s wrists) with 2 rad/s^2. 1 rad on a wrist:
    // v^2/a = 19.7 rad > 1 rad, a triangle of 2 sqrt(1/2) = 1.414214 s. 4 rad on the base: v^2/a = 4.9348 >
    // 4, a triangle of 2 sqrt(4/2) = 2.828427 s. 6 rad on the base cruises: 6/pi + pi/2 = 1.909859 + 1.570796
    // = 3.480655 s.
    JointMotionLimits ur3{UrJointLimits::forModel(UrModel::kUr3).maxVelocity, JointVector::Constant(2.0)};
    QVERIFY(std::abs(moveJDurationS(q0, jv(0, 0, 0, 0, 0, 1), ur3) - 1.414214) < 1e-6);
    QVERIFY(std::abs(moveJDurationS(q0, jv(4, 0, 0, 0, 0, 0), ur3) - 2.828427) < 1e-6);
    QVERIFY(std::abs(moveJDurationS(q0, jv(6, 0, 0, 0, 0, 0), ur3) - 3.480655) < 1e-6);

    // moveL: 0.1 m at 0.05 m/s with 0.05 m/s^2 -> 0.1/0.05 + 0.05/0.05 = 3 s.
    const Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d b = a;
    b.translation() << 0.06, 0.08, 0;
    QVERIFY(std::abs(moveLDurationS(a, b, 0.05, 0.05) - 3.0) < 1e-12);
  }

  void linearMoveFeasible() {
    const UrKinematics kin(UrModel::kUr3);
    const Eigen::Isometry3d from = kin.forward(kWorkPose);
    Eigen::Isometry3d to = from;
    to.translation() += Eigen::Vector3d(0.03, -0.04, 0.0);  // 5 cm
    to.rotate(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
    const auto t0 = std::chrono::steady_clock::now();
    const LinearMoveCheck c = kin.checkLinearMove(from, to, kWorkPose);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    QVERIFY2(c.ok(), c.ok() ? "" : c.failure->message.c_str());
    QCOMPARE(c.sampleCount, 26);  // ceil(0.05 m / 2 mm) + 1; rotation 0.05 rad / 0.01 -> 5 steps is fewer
    QCOMPARE(static_cast<int>(c.joints.size()), 26);
    QVERIFY((c.joints.front() - kWorkPose).cwiseAbs().maxCoeff() < 1e-9);
    // Each sample's joints reproduce the interpolated pose; the path is straight.
    for (size_t k = 0; k < c.joints.size(); ++k) {
      const Eigen::Isometry3d Tk = kin.forward(c.joints[k]);
      const double f = static_cast<double>(k) / 25;
      QVERIFY((Tk.translation() - (from.translation() + f * (to.translation() - from.translation()))).norm() <
              1e-9);
    }
    QVERIFY(rotationError(kin.forward(c.joints.back()), to) < 1e-9);
    QVERIFY(c.maxJointStepRad < 0.05);
    QVERIFY(c.minMargins.wrist > 0.05);
    qInfo("5 cm linear move: %d samples, largest joint step %.4f rad, %.1f us", c.sampleCount,
          c.maxJointStepRad, s * 1e6);
  }

  void linearMoveUnreachable() {
    UrKinematics kin(UrModel::kUr3);
    const Eigen::Isometry3d from = kin.forward(kWorkPose);
    Eigen::Isometry3d to = from;
    // 0.5 m further out, radially from the base: the far end lies beyond the 0.4569 m the elbow spans.
    Eigen::Vector3d radial = from.translation();
    radial.z() = 0;
    to.translation() += 0.5 * radial.normalized();
    QVERIFY(!kin.inverse(to).ok());

    // With the default checks the stretching elbow stops the move before the reach runs out: the elbow joint
    // speeds up without bound there (a jump per 2 mm sample), or |sin q3| drops below the threshold.
    LinearMoveCheck c = kin.checkLinearMove(from, to, kWorkPose);
    QVERIFY(!c.ok());
    QVERIFY(c.failure->fault == LinearMoveFault::kJointJump ||
            c.failure->fault == LinearMoveFault::kSingularity);
    QVERIFY(c.failure->message.find("joint 3") != std::string::npos ||
            c.failure->message.find("elbow") != std::string::npos);
    const double elbowFraction = c.failure->fraction;
    qInfo("%s at sample %d of %d (%.3f of the way): %s", linearMoveFaultName(c.failure->fault),
          c.failure->sample, c.sampleCount, elbowFraction, c.failure->message.c_str());

    // Reachability alone: no singularity thresholds, any joint step.
    kin.setSingularityThresholds({0, 0, 0});
    LinearMoveOptions options;
    options.maxJointStepRad = 10;
    c = kin.checkLinearMove(from, to, kWorkPose, options);
    QVERIFY(!c.ok());
    QCOMPARE(c.failure->fault, LinearMoveFault::kUnreachable);
    QVERIFY(c.failure->sample > 0);
    QVERIFY(c.failure->fraction > elbowFraction && c.failure->fraction < 1);
    QCOMPARE(static_cast<int>(c.joints.size()), c.failure->sample);
    QVERIFY(c.failure->message.find("pose out of reach") != std::string::npos);
    // The failing sample is the first unreachable one: it has no IK solution, the sample before it has, and
    // that one is at most one step (2 mm) away.
    QVERIFY(!kin.inverse(c.failure->T_base_tool).ok());
    QVERIFY(positionError(kin.forward(c.joints.back()), c.failure->T_base_tool) < 0.0021);
    qInfo("unreachable at sample %d of %d (%.3f of the way): %s", c.failure->sample, c.sampleCount,
          c.failure->fraction, c.failure->message.c_str());
  }

  void linearMoveJointLimitAndSingularity() {
    // Turning the tool about its own z by +0.1 rad turns wrist 3 by +0.1 rad (joint 6 axis = flange z).
    // UR3e: wrist 3 starts at 2 pi - 0.02; samples every 0.01 rad -> 2 pi - 0.01, 2 pi, 2 pi + 0.01: sample 3
    // fails.
    JointVector q = kWorkPose;
    q[5] = 2 * kPi - 0.02;
    const UrKinematics ur3e(UrModel::kUr3e);
    const Eigen::Isometry3d from = ur3e.forward(q);
    Eigen::Isometry3d to = from;
    to.rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
    LinearMoveCheck c = ur3e.checkLinearMove(from, to, q);
    QVERIFY(!c.ok());
    QCOMPARE(c.failure->fault, LinearMoveFault::kJointLimit);
    QCOMPARE(c.failure->sample, 3);
    QVERIFY(c.failure->message.find("joint 6") != std::string::npos);
    qInfo("%s", c.failure->message.c_str());
    // The CB3 UR3's wrist 3 has no limit: the same move passes, ending at 2 pi + 0.08.
    const UrKinematics ur3(UrModel::kUr3);
    c = ur3.checkLinearMove(ur3.forward(q), ur3.forward(q) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()),
                            q);
    QVERIFY(c.ok());
    QVERIFY(std::abs(c.joints.back()[5] - (2 * kPi + 0.08)) < 1e-9);

    // Wrist singularity: from q5 = +0.2 to q5 = -0.2 with the other joints fixed, the tool turns about the
    // fixed joint-5 axis, so the straight-line move passes (almost exactly) through q5 = 0.
    JointVector qa = kWorkPose, qb = kWorkPose;
    qa[4] = 0.2;
    qb[4] = -0.2;
    c = ur3.checkLinearMove(ur3.forward(qa), ur3.forward(qb), qa);
    QVERIFY(!c.ok());
    QCOMPARE(c.failure->fault, LinearMoveFault::kSingularity);
    QVERIFY(c.failure->message.find("wrist") != std::string::npos);
    QVERIFY(c.failure->fraction > 0.3 && c.failure->fraction < 0.5);
    qInfo("singular at %.3f of the way: %s", c.failure->fraction, c.failure->message.c_str());

    // Starting joints that do not match the start pose: a jump at sample 0.
    JointVector wrong = kWorkPose;
    wrong[0] += 0.5;
    c = ur3.checkLinearMove(ur3.forward(kWorkPose), ur3.forward(kWorkPose), wrong);
    QVERIFY(!c.ok());
    QCOMPARE(c.failure->fault, LinearMoveFault::kJointJump);
    QCOMPARE(c.failure->sample, 0);
  }

  void ikTiming() {
    const UrKinematics kin(UrModel::kUr3);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::vector<Eigen::Isometry3d> poses;
    for (int n = 0; n < 20000; ++n) {
      JointVector q;
      for (int i = 0; i < 6; ++i) q[i] = angle(rng);
      poses.push_back(kin.forward(q));
    }
    size_t count = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (const Eigen::Isometry3d& T : poses) {
      const Result<IkResult> ik = kin.inverse(T);
      count += ik.ok() ? ik->solutions.size() : 0;
    }
    const double all = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    for (const Eigen::Isometry3d& T : poses) {
      const Result<IkSolution> s = kin.nearestInverse(T, kWorkPose);
      count += s.ok() ? 1 : 0;
    }
    const double nearest = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    double sink = 0;
    for (int n = 0; n < 20000; ++n) sink += kin.forward(kWorkPose).translation().x();
    const double fk = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    qInfo("IK (all solutions) %.0f ns per call, nearest-solution IK %.0f ns per call, FK %.0f ns per call",
          all / 20000 * 1e9, nearest / 20000 * 1e9, fk / 20000 * 1e9);
    QVERIFY(count > 20000 && std::isfinite(sink));
  }
};

QTEST_GUILESS_MAIN(TestUrKinematics)
#include "tst_ur_kinematics.moc"
