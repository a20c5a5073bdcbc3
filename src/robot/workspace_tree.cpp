#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/octree_file.hpp>
#include <fvp/core/quiet_stderr.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <sstream>
#include <thread>
#include <unordered_set>
#include <vector>

namespace fvp {
namespace {

// Samples are drawn in fixed chunks, chunk k from Rng(seed).fork(k): which
// thread draws a chunk does not change the samples, and the tree is the union
// of the marked voxels, so the result is the same for any thread count.
constexpr std::uint64_t kChunk = WorkspaceTree::kChunkSamples;

using KeySet = std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash>;

bool keyLess(const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) {
  return std::lexicographical_compare(&a.k[0], &a.k[0] + 3, &b.k[0], &b.k[0] + 3);
}

}  // namespace

WorkspaceTree::WorkspaceTree(double resolution) {
  if (!(resolution > 0.0)) throw Error("workspace resolution must be positive");
  tree_ = std::make_shared<octomap::OcTree>(resolution);
}

WorkspaceTree::WorkspaceTree(const WorkspaceTree& other)
    : tree_(std::make_shared<octomap::OcTree>(*other.tree_)), base_pose_(other.base_pose_) {}

WorkspaceTree& WorkspaceTree::operator=(const WorkspaceTree& other) {
  if (this != &other) {
    tree_ = std::make_shared<octomap::OcTree>(*other.tree_);
    base_pose_ = other.base_pose_;
  }
  return *this;
}

WorkspaceTree WorkspaceTree::build(const RobotModel& robot, const WorkspaceOptions& options,
                                   WorkspaceStats* stats) {
  options.validate();
  const auto began = std::chrono::steady_clock::now();
  WorkspaceTree workspace(options.resolution);
  RobotModel model = robot;  // camera positions in the base frame
  model.setBasePose(Pose::Identity());
  CollisionChecker prototype(model);
  prototype.setGroundPlane(std::nullopt);  // self-collision only: the ground depends on placement

  const std::uint64_t chunks = (options.samples + kChunk - 1) / kChunk;
  unsigned threads = options.threads > 0 ? options.threads : std::thread::hardware_concurrency();
  threads = std::max(
      1u, std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::uint64_t>(chunks, 1))));
  const Rng root(options.seed);
  const octomap::OcTree& keys = *workspace.tree_;  // coordToKey only: read-only, shared

  std::atomic<std::uint64_t> next_chunk{0}, done{0}, kept{0};
  std::vector<KeySet> found(threads);
  const auto work = [&](unsigned t) {
    CollisionChecker checker(prototype);
    const int camera = model.cameraLink();
    std::uint64_t chunk;
    while ((chunk = next_chunk++) < chunks) {
      Rng rng = root.fork(chunk);
      const std::uint64_t begin = chunk * kChunk;
      const std::uint64_t end = std::min(options.samples, begin + kChunk);
      std::uint64_t free = 0;
      for (std::uint64_t i = begin; i < end; ++i) {
        const JointVector q = model.randomConfiguration(rng);
        if (checker.selfCollision(q)) continue;
        ++free;
        const Eigen::Vector3d p = model.linkPoseInBase(q, camera).translation();
        octomap::OcTreeKey key;
        if (keys.coordToKeyChecked(p.x(), p.y(), p.z(), key)) found[t].insert(key);
      }
      kept += free;
      done += end - begin;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work, t);
  while (done.load() < options.samples) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    if (options.progress) options.progress(done.load(), options.samples);
  }
  for (auto& thread : pool) thread.join();
  if (options.progress) options.progress(done.load(), options.samples);

  std::vector<octomap::OcTreeKey> all;
  for (const KeySet& set : found) all.insert(all.end(), set.begin(), set.end());
  std::sort(all.begin(), all.end(), keyLess);
  all.erase(std::unique(all.begin(), all.end()), all.end());
  const float occupied = workspace.tree_->getClampingThresMaxLog();
  for (const auto& key : all) workspace.tree_->setNodeValue(key, occupied, /*lazy_eval=*/true);
  workspace.tree_->updateInnerOccupancy();
  workspace.tree_->prune();

  if (stats) {
    stats->samples = options.samples;
    stats->collision_free = kept.load();
    stats->voxels = all.size();
    stats->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  }
  return workspace;
}

WorkspaceTree WorkspaceTree::load(const std::filesystem::path& path) {
  const std::string bytes = readText(path);
  const OctreeFileHeader header = checkBinaryOctree(bytes, path);  // before OctoMap parses it
  if (!workspaceResolutionRange().contains(header.resolution))
    throw Error(path, "workspace resolution " + numberText(header.resolution) + " m is not " +
                          workspaceResolutionRange().describe());
  std::istringstream in(bytes);
  auto tree = std::make_shared<octomap::OcTree>(header.resolution);
  QuietStderr quiet;  // OctoMap's "Reading binary octree ..." lines
  if (!tree->readBinary(in)) throw Error(path, "not an OctoMap binary (.bt) tree");
  WorkspaceTree workspace(tree->getResolution());
  workspace.tree_ = tree;
  return workspace;
}

void WorkspaceTree::save(const std::filesystem::path& path) const {
  writeAtomic(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    if (!out || !tree_->writeBinaryConst(out) || !out.flush())
      throw Error(path, "cannot write the workspace tree");
  });
}

bool WorkspaceTree::containsInBase(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* node = tree_->search(p.x(), p.y(), p.z());
  return node != nullptr && tree_->isNodeOccupied(node);
}

bool WorkspaceTree::contains(const Eigen::Vector3d& world_point) const {
  return containsInBase(base_pose_.inverse() * world_point);
}

void WorkspaceTree::insert(const Eigen::Vector3d& p) {
  octomap::OcTreeKey key;
  if (!tree_->coordToKeyChecked(p.x(), p.y(), p.z(), key))
    throw Error("workspace point outside the octree's range");
  tree_->setNodeValue(key, tree_->getClampingThresMaxLog());
}

double WorkspaceTree::resolution() const { return tree_->getResolution(); }

std::size_t WorkspaceTree::voxelCount() const {
  std::size_t count = 0;
  const unsigned depth = tree_->getTreeDepth();
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it)
    if (tree_->isNodeOccupied(*it)) count += std::size_t{1} << (3 * (depth - it.getDepth()));
  return count;
}

}  // namespace fvp
