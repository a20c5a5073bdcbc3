#include <algorithm>
#include <array>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/robot/robot_model.hpp>
#include <fvp/robot/ur5_ik.hpp>
#include <sstream>

namespace fvp {
namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
// acos/asin arguments this far outside [-1, 1] are rounding, not unreachability.
constexpr double kDomainSlack = 1e-10;

double wrapAngle(double angle) {
  double wrapped = std::remainder(angle, 2.0 * kPi);  // [-pi, pi]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

// One standard DH step: Rz(theta) Tz(d) Tx(a) Rx(alpha).
Pose dhStep(double theta, double d, double a, double alpha) {
  Pose step = Pose::Identity();
  step.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  step.translate(Eigen::Vector3d(a, 0.0, d));
  step.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return step;
}

struct DhRow {
  double d, a, alpha;
};

std::array<DhRow, 6> dhTable(const Ur5Geometry& g) {
  return {{{g.d1, 0.0, kPi / 2},
           {0.0, g.a2, 0.0},
           {0.0, g.a3, 0.0},
           {g.d4, 0.0, kPi / 2},
           {g.d5, 0.0, -kPi / 2},
           {g.d6, 0.0, 0.0}}};
}

bool clampDomain(double& value) {
  if (std::abs(value) > 1.0 + kDomainSlack) return false;
  value = std::clamp(value, -1.0, 1.0);
  return true;
}

// Joints 2-4 once q1, q5, q6 are known: a planar two-link problem for q2, q3
// in DH frame 1, and q4 from the remaining rotation. Appends up to two solutions.
void solvePlanar(const Pose& target, double q1, double q5, double q6, const Ur5Geometry& g,
                 std::vector<ArmJoints>& solutions) {
  const auto dh = dhTable(g);
  const Pose t01 = dhStep(q1, dh[0].d, dh[0].a, dh[0].alpha);
  const Pose t45 = dhStep(q5, dh[4].d, dh[4].a, dh[4].alpha);
  const Pose t56 = dhStep(q6, dh[5].d, dh[5].a, dh[5].alpha);
  const Pose t14 = t01.inverse() * target * t56.inverse() * t45.inverse();
  const double x = t14.translation().x(), y = t14.translation().y();
  double c3 = (x * x + y * y - g.a2 * g.a2 - g.a3 * g.a3) / (2.0 * g.a2 * g.a3);
  if (!clampDomain(c3)) return;
  const double q234 = std::atan2(t14.linear()(1, 0), t14.linear()(0, 0));
  for (const double sign : {1.0, -1.0}) {
    const double q3 = sign * std::acos(c3);
    const double q2 =
        std::atan2(y, x) - std::atan2(g.a3 * std::sin(q3), g.a2 + g.a3 * std::cos(q3));
    const double q4 = q234 - q2 - q3;
    ArmJoints q;
    q << q1, q2, q3, q4, q5, q6;
    solutions.push_back(q.unaryExpr(&wrapAngle));
    if (c3 == 1.0 || c3 == -1.0) break;  // elbow straight or folded: one solution
  }
}

}  // namespace

Pose ur5ForwardKinematics(const ArmJoints& q, const Ur5Geometry& geometry) {
  const auto dh = dhTable(geometry);
  Pose pose = Pose::Identity();
  for (int i = 0; i < 6; ++i) pose = pose * dhStep(q[i], dh[i].d, dh[i].a, dh[i].alpha);
  return pose;
}

std::vector<ArmJoints> ur5InverseKinematics(const Pose& target, const Ur5Geometry& g,
                                            double q6_hint) {
  std::vector<ArmJoints> solutions;
  const Eigen::Vector3d p06 = target.translation();
  const Eigen::Vector3d p05 = p06 - g.d6 * target.linear().col(2);
  // q1: the wrist centre lies d4 off the plane of joints 2-4 (along z1).
  const double r = std::hypot(p05.x(), p05.y());
  if (r < 1e-12) return solutions;  // wrist centre on the pan axis: q1 undetermined
  double s = g.d4 / r;
  if (!clampDomain(s)) return solutions;
  const double phi = std::atan2(p05.y(), p05.x());
  for (const double q1 : {phi + std::asin(s), phi + kPi - std::asin(s)}) {
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    // q5: the flange's offset along z1 is d4 + d6 cos(q5).
    double c5 = (p06.x() * s1 - p06.y() * c1 - g.d4) / g.d6;
    if (!clampDomain(c5)) continue;
    // z1 seen from the flange frame is (sin q5 cos q6, -sin q5 sin q6, cos q5).
    const Eigen::Vector3d z1 = target.linear().transpose() * Eigen::Vector3d(s1, -c1, 0.0);
    for (const double sign : {1.0, -1.0}) {
      const double q5 = sign * std::acos(c5);
      const double s5 = std::sin(q5);
      const double q6 = std::abs(s5) < 1e-12 ? q6_hint : std::atan2(-z1.y() / s5, z1.x() / s5);
      solvePlanar(target, q1, q5, q6, g, solutions);
      if (c5 == 1.0 || c5 == -1.0) break;  // q5 = 0 or pi: the two signs coincide
    }
  }
  return solutions;
}

void Ur5Geometry::verify(const RobotModel& model) const {
  const std::filesystem::path& where = model.source();
  const auto fail = [&](const std::string& what) {
    throw Error(where, "does not match the UR5 geometry of the analytic IK: " + what);
  };
  // The arm base may move only with the slider (joint 0); the flange hangs
  // below it through the six revolute joints, in order.
  for (int link = model.armBaseLink(); link >= 0; link = model.links()[link].parent)
    if (model.links()[link].joint > 0) fail("arm base link moves with an arm joint");
  std::vector<int> arm_joints;
  int link = model.flangeLink();
  for (; link >= 0 && link != model.armBaseLink(); link = model.links()[link].parent)
    if (model.links()[link].joint >= 0)
      arm_joints.insert(arm_joints.begin(), model.links()[link].joint);
  if (link != model.armBaseLink()) fail("flange link is not below the arm base link");
  if (arm_joints != std::vector<int>{1, 2, 3, 4, 5, 6})
    fail("the flange must be moved by the six revolute joints after the slider");
  // The chain itself: equal to the DH chain at test configurations.
  Rng rng(20240607);
  for (int trial = 0; trial < 32; ++trial) {
    JointVector q = JointVector::Zero();
    if (trial > 0) q = model.randomConfiguration(rng);
    const Pose urdf = model.linkPoseInBase(q, model.armBaseLink()).inverse() *
                      model.linkPoseInBase(q, model.flangeLink());
    const Pose dh = ur5ForwardKinematics(q.tail<6>(), *this);
    const double position_error = (urdf.translation() - dh.translation()).norm();
    const double rotation_error = rotationDistance(urdf, dh);
    if (position_error > 1e-9 || rotation_error > 1e-9) {
      std::ostringstream what;
      what << "flange pose differs from the DH chain by " << position_error << " m and "
           << rotation_error << " rad";
      fail(what.str());
    }
  }
}

}  // namespace fvp
