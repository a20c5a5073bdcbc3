#include <algorithm>
#include <fvp/map/roi_octree.hpp>
#include <istream>
#include <limits>
#include <ostream>

namespace fvp {

float RoiOcTreeNode::getMaxChildRoiLogOdds() const {
  float max = -std::numeric_limits<float>::max();
  if (children == nullptr) return max;
  for (unsigned i = 0; i < 8; ++i) {
    if (children[i] != nullptr) {
      max = std::max(max, static_cast<const RoiOcTreeNode*>(children[i])->roi_log_odds_);
    }
  }
  return max;
}

void RoiOcTreeNode::updateOccupancyChildren() {
  setLogOdds(getMaxChildLogOdds());
  roi_log_odds_ = getMaxChildRoiLogOdds();
}

std::istream& RoiOcTreeNode::readData(std::istream& s) {
  s.read(reinterpret_cast<char*>(&value), sizeof(value));
  s.read(reinterpret_cast<char*>(&roi_log_odds_), sizeof(roi_log_odds_));
  return s;
}

std::ostream& RoiOcTreeNode::writeData(std::ostream& s) const {
  s.write(reinterpret_cast<const char*>(&value), sizeof(value));
  s.write(reinterpret_cast<const char*>(&roi_log_odds_), sizeof(roi_log_odds_));
  return s;
}

RoiOcTree::RoiOcTree(double resolution)
    : OccupancyOcTreeBase<RoiOcTreeNode>(resolution),
      roi_hit_log_(octomap::logodds(0.7)),
      roi_miss_log_(octomap::logodds(0.4)) {
  roi_octree_member_init_.ensureLinking();
}

RoiOcTree::StaticMemberInitializer::StaticMemberInitializer() {
  auto* tree = new RoiOcTree(0.1);
  tree->clearKeyRays();
  octomap::AbstractOcTree::registerTreeType(tree);
}

RoiOcTree::StaticMemberInitializer RoiOcTree::roi_octree_member_init_;

float RoiOcTree::clampLogOdds(float l) const {
  return std::min(std::max(l, clamping_thres_min), clamping_thres_max);
}

RoiOcTreeNode* RoiOcTree::integrateEndpoint(const octomap::OcTreeKey& key, bool roi) {
  bool created_root = false;
  if (root == nullptr) {
    root = new RoiOcTreeNode();
    ++tree_size;
    created_root = true;
  }
  return integrateEndpointRecurs(root, created_root, key, 0, roi);
}

// Mirrors OccupancyOcTreeBase::updateNodeRecurs (non-lazy), updating ROI at
// the leaf along with occupancy.
RoiOcTreeNode* RoiOcTree::integrateEndpointRecurs(RoiOcTreeNode* node, bool node_just_created,
                                                  const octomap::OcTreeKey& key, unsigned depth,
                                                  bool roi) {
  if (depth < tree_depth) {
    const unsigned pos = octomap::computeChildIdx(key, tree_depth - 1 - depth);
    bool created = false;
    if (!nodeChildExists(node, pos)) {
      if (!nodeHasChildren(node) && !node_just_created) {
        expandNode(node);  // a pruned node: give it its 8 children back
      } else {
        createNodeChild(node, pos);
        created = true;
      }
    }
    RoiOcTreeNode* leaf =
        integrateEndpointRecurs(getNodeChild(node, pos), created, key, depth + 1, roi);
    if (pruneNode(node)) return node;
    node->updateOccupancyChildren();
    return leaf;
  }
  updateNodeLogOdds(node, prob_hit_log);
  node->setRoiLogOdds(clampLogOdds(node->getRoiLogOdds() + (roi ? roi_hit_log_ : roi_miss_log_)));
  return node;
}

bool RoiOcTree::isRoi(const octomap::OcTreeKey& key) const {
  const RoiOcTreeNode* node = search(key);
  return node != nullptr && node->isRoi();
}

}  // namespace fvp
