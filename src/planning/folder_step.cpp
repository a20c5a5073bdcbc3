#include <algorithm>
#include <cmath>
#include <fstream>
#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/planning/folder_step.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/inverse_kinematics.hpp>
#include <iterator>
#include <sstream>

namespace fvp {
namespace {

namespace fs = std::filesystem;

// A frame taken this far from the pose asked for is reported.
constexpr double kOffPoseMetres = 1e-3;
constexpr double kOffPoseRadians = 0.2 * M_PI / 180;
// The trajectory in next.yaml is sampled this often (and at every waypoint).
constexpr double kTrajectoryStep = 0.1;

/// FNV-1a of a file's bytes: cheap, and enough to see that a frame changed.
std::uint64_t fileHash(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file, "cannot be read");
  std::uint64_t hash = 1469598103934665603ULL;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it)
    hash = (hash ^ static_cast<unsigned char>(*it)) * 1099511628211ULL;
  return hash;
}

/// What each integrated frame's files were: name -> hash, per frame.
using Fingerprint = std::map<std::string, std::uint64_t>;

Fingerprint fingerprint(const CaptureFolder& capture, FrameId id) {
  Fingerprint print;
  for (const Stream stream : kAllStreams)
    if (capture.has(stream, id)) {
      const fs::path file = capture.path(stream, id);
      print[fs::relative(file, capture.root()).string()] = fileHash(file);
    }
  return print;
}

std::vector<Fingerprint> readFingerprints(const fs::path& file) {
  std::vector<Fingerprint> prints;
  for (const YAML::Node& frame : requireKey(loadYamlFile(file), "frames", file)) {
    Fingerprint print;
    for (const auto& entry : frame)
      print[entry.first.as<std::string>()] = std::stoull(entry.second.as<std::string>());
    prints.push_back(print);
  }
  return prints;
}

void writeFingerprints(const fs::path& file, const std::vector<Fingerprint>& prints) {
  YAML::Node node;
  node["frames"] = YAML::Node(YAML::NodeType::Sequence);
  for (const Fingerprint& print : prints) {
    YAML::Node frame;
    for (const auto& [name, hash] : print) frame[name] = std::to_string(hash);
    node["frames"].push_back(frame);
  }
  writeYamlFile(file, node);
}

/// Integrated frames must be as they were: nothing vanished, nothing changed.
void checkIntegratedFrames(const CaptureFolder& capture, const std::vector<Fingerprint>& prints) {
  for (std::size_t id = 0; id < prints.size(); ++id)
    for (const auto& [name, hash] : prints[id]) {
      const fs::path file = capture.root() / name;
      if (!fs::exists(file))
        throw Error(file, "vanished after frame " + frameName(static_cast<FrameId>(id)) +
                              " was integrated");
      if (fileHash(file) != hash)
        throw Error(file, "changed after frame " + frameName(static_cast<FrameId>(id)) +
                              " was integrated; start a new capture folder");
    }
}

CameraFrame loadFrame(const CaptureFolder& capture, FrameId id) {
  if (!capture.has(Stream::Pose, id))
    throw Error(capture.path(Stream::Pose, id), "frame " + frameName(id) + " has no pose");
  CameraFrame frame;
  frame.pose = capture.pose(id);
  frame.left = capture.leftImage(id);
  if (capture.has(Stream::RightImage, id)) frame.right = capture.rightImage(id);
  if (capture.has(Stream::Disparity, id)) frame.disparity = capture.disparity(id);
  if (capture.has(Stream::Mask, id)) frame.mask = capture.mask(id);
  if (frame.right.empty() && frame.disparity.empty())
    throw Error(capture.path(Stream::RightImage, id),
                "frame " + frameName(id) + " has neither a right image nor a disparity");
  return frame;
}

/// The new frame, if any: at most one, the one after the integrated ones.
std::optional<FrameId> newFrame(const CaptureFolder& capture, int integrated) {
  std::vector<FrameId> fresh;
  for (const FrameId id : capture.frames())
    if (id >= integrated) fresh.push_back(id);
  if (fresh.empty()) return std::nullopt;
  if (fresh.size() > 1) {
    std::string names;
    for (const FrameId id : fresh) names += (names.empty() ? "" : ", ") + frameName(id);
    throw Error(capture.root(), "frames " + names + " are new; one call integrates one frame");
  }
  if (fresh.front() != integrated)
    throw Error(capture.path(Stream::Pose, fresh.front()),
                "expected frame " + frameName(integrated) + " next");
  return fresh.front();
}

JointVector reach(const RobotModel& model, const Pose& pose, const JointVector& near,
                  const fs::path& file) {
  CollisionChecker checker(model);
  checker.setGroundPlane(0.0);
  const IkResult r = InverseKinematics(model).solve(pose, near, &checker);
  if (!r.ok()) throw Error(file, "the robot cannot reach this camera pose");
  return r.joints;
}

YAML::Node jointsYaml(const JointVector& q) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (int i = 0; i < kRobotDof; ++i) node.push_back(q[i]);
  return node;
}

YAML::Node trajectoryYaml(const Trajectory& trajectory) {
  std::vector<double> times = trajectory.times();
  for (double t = kTrajectoryStep; t < trajectory.duration(); t += kTrajectoryStep)
    times.push_back(t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(),
                          [](double a, double b) { return std::abs(a - b) < 1e-6; }),
              times.end());
  YAML::Node points(YAML::NodeType::Sequence);
  for (const double t : times) {
    YAML::Node point;
    point["positions"] = jointsYaml(trajectory.position(t));
    point["velocities"] = jointsYaml(trajectory.velocity(t));
    point["time_from_start"] = t;
    points.push_back(point);
  }
  return points;
}

void writeNext(const fs::path& file, const Session& session, const std::optional<Move>& move) {
  YAML::Node node;
  if (move) {
    node["status"] = "move";
    node["frame"] = session.frames();
    node["pose"] = poseToYaml(session.robot().cameraPose(move->goal));
    for (const RobotJoint& joint : session.robot().joints())
      node["joints"]["names"].push_back(joint.name);
    node["trajectory"] = trajectoryYaml(move->trajectory);
  } else {
    node["status"] = "done";
    node["reason"] = toString(session.stopReason());
  }
  node["budget"]["used_s"] = session.budget().used();
  node["budget"]["total_s"] = session.budget().total();
  writeYamlFile(file, node);
}

/// Replaces the state folder whole: written beside it, then swapped in.
void saveState(const Session& session, const std::vector<Fingerprint>& prints,
               const fs::path& state) {
  const fs::path fresh = fs::path(state).concat(".new"), old = fs::path(state).concat(".old");
  fs::remove_all(fresh);
  session.save(fresh);
  writeFingerprints(fresh / "frames.yaml", prints);
  fs::remove_all(old);
  if (fs::exists(state)) fs::rename(state, old);
  fs::rename(fresh, state);
  fs::remove_all(old);
}

/// A call killed during the swap leaves the state beside its folder.
void recoverState(const fs::path& state) {
  const fs::path old = fs::path(state).concat(".old");
  if (!fs::exists(state) && fs::exists(old / "state.yaml")) fs::rename(old, state);
  fs::remove_all(fs::path(state).concat(".new"));
}

std::string offPose(const Pose& asked, const Pose& taken) {
  const double metres = (asked.translation() - taken.translation()).norm();
  const double radians = Eigen::AngleAxisd(asked.linear().transpose() * taken.linear()).angle();
  if (metres <= kOffPoseMetres && radians <= kOffPoseRadians) return "";
  std::ostringstream text;
  text.precision(3);
  text << metres * 1000 << " mm and " << radians * 180 / M_PI << " deg";
  return text.str();
}

}  // namespace

fs::path stepStateFolder(const fs::path& capture) { return capture / "fvp-step"; }

FolderStep stepFolder(const SessionConfig& given, const Pose& base) {
  SessionConfig config = given;
  config.frames_in_folder = true;
  const CaptureFolder capture = CaptureFolder::open(config.output);
  config.camera = capture.camera();
  const fs::path state = stepStateFolder(config.output);
  recoverState(state);
  RobotModel model = loadSessionRobot(config);
  model.setBasePose(base);

  std::vector<Fingerprint> prints;
  std::unique_ptr<Session> session;
  if (fs::exists(state / "state.yaml")) {
    prints = readFingerprints(state / "frames.yaml");
    checkIntegratedFrames(capture, prints);
    session = Session::resume(config, model, state);
  }
  FolderStep out;
  const std::optional<FrameId> id = newFrame(capture, static_cast<int>(prints.size()));
  if (!id) {
    if (!session) throw Error(config.output, "no frame yet: frame 000000 must show the tag");
    return out;  // nothing new: next.yaml stands
  }
  CameraFrame frame = loadFrame(capture, *id);
  const fs::path pose_file = capture.path(Stream::Pose, *id);
  if (!session) {
    session = std::make_unique<Session>(config, model);
    session->begin(frame, reach(model, frame.pose, JointVector::Zero(), pose_file));
  } else {
    const std::optional<Move>& move = session->pendingMove();
    if (!move) throw Error(pose_file, "the session is over (next.yaml says done)");
    JointVector joints = move->goal;
    const std::string off = offPose(model.cameraPose(move->goal), frame.pose);
    if (!off.empty()) {
      out.warnings.push_back(pose_file.string() + ": taken " + off +
                             " from the pose next.yaml asked for; integrated at its own pose");
      joints = reach(model, frame.pose, move->goal, pose_file);
    }
    session->integrate(*move, move->trajectory.duration(), std::move(frame), joints);
  }
  out.integrated = *id;
  const std::optional<Move> move = session->plan();
  prints.push_back(fingerprint(capture, *id));
  saveState(*session, prints, state);
  if (!move) {
    session->finish();
    out.done = true;
    out.reason = toString(session->stopReason());
  }
  writeNext(config.output / "next.yaml", *session, move);
  return out;
}

}  // namespace fvp
