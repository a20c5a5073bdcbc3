#pragma once
// The fine ROI octree: an OctoMap occupancy octree whose nodes also carry ROI
// log-odds (after Zaenker et al.'s ROI octree). ROI log-odds are updated only at
// scan endpoints (+hit for an ROI point, +miss for a non-ROI point) and clamped
// to the same bounds as occupancy. Inner nodes hold the maximum of their
// children, for occupancy (as OctoMap does) and for ROI. Serialises as `.ot`
// with tree type "RoiOcTree", readable through octomap::AbstractOcTree::read.

#include <octomap/OcTreeNode.h>
#include <octomap/OccupancyOcTreeBase.h>

#include <iosfwd>
#include <string>

namespace fvp {

class RoiOcTree;

class RoiOcTreeNode : public octomap::OcTreeNode {
 public:
  friend class RoiOcTree;

  RoiOcTreeNode() = default;
  RoiOcTreeNode(const RoiOcTreeNode& rhs) : OcTreeNode(rhs), roi_log_odds_(rhs.roi_log_odds_) {}

  bool operator==(const RoiOcTreeNode& rhs) const {
    return rhs.value == value && rhs.roi_log_odds_ == roi_log_odds_;
  }
  void copyData(const RoiOcTreeNode& from) {
    OcTreeNode::copyData(from);
    roi_log_odds_ = from.roi_log_odds_;
  }

  float getRoiLogOdds() const { return roi_log_odds_; }
  void setRoiLogOdds(float l) { roi_log_odds_ = l; }
  double getRoiProbability() const { return octomap::probability(roi_log_odds_); }
  /// ROI when ROI evidence outweighs non-ROI evidence (p_roi > 0.5).
  bool isRoi() const { return roi_log_odds_ > 0.0f; }

  float getMaxChildRoiLogOdds() const;
  /// Hides OcTreeNode's: OctoMap's update recursion calls it on inner nodes,
  /// so ROI is propagated upward with occupancy.
  void updateOccupancyChildren();

  std::istream& readData(std::istream& s);
  std::ostream& writeData(std::ostream& s) const;

 protected:
  float roi_log_odds_ = 0.0f;  // 0 = no ROI evidence
};

class RoiOcTree : public octomap::OccupancyOcTreeBase<RoiOcTreeNode> {
 public:
  explicit RoiOcTree(double resolution);

  RoiOcTree* create() const override { return new RoiOcTree(resolution); }
  std::string getTreeType() const override { return "RoiOcTree"; }

  /// ROI sensor model (probabilities of an ROI hit and of a non-ROI hit).
  void setRoiProbHit(double p) { roi_hit_log_ = octomap::logodds(p); }
  void setRoiProbMiss(double p) { roi_miss_log_ = octomap::logodds(p); }
  float roiHitLogOdds() const { return roi_hit_log_; }
  float roiMissLogOdds() const { return roi_miss_log_; }

  /// One scan endpoint at `key`: occupancy +hit, ROI +hit when `roi` else
  /// +miss, both clamped to the occupancy clamping bounds. Creates (or expands)
  /// the leaf as needed and keeps inner nodes and pruning consistent.
  RoiOcTreeNode* integrateEndpoint(const octomap::OcTreeKey& key, bool roi);

  /// ROI of the leaf-resolution voxel at `key` (false when no node).
  bool isRoi(const octomap::OcTreeKey& key) const;

 private:
  RoiOcTreeNode* integrateEndpointRecurs(RoiOcTreeNode* node, bool node_just_created,
                                         const octomap::OcTreeKey& key, unsigned depth, bool roi);
  float clampLogOdds(float l) const;

  float roi_hit_log_;
  float roi_miss_log_;

  /// Registers the tree type with OctoMap's AbstractOcTree factory once, so
  /// that AbstractOcTree::read can load "RoiOcTree" .ot files.
  class StaticMemberInitializer {
   public:
    StaticMemberInitializer();
    void ensureLinking() {}
  };
  static StaticMemberInitializer roi_octree_member_init_;
};

}  // namespace fvp
