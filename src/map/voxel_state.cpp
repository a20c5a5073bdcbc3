#include <fvp/map/voxel_state.hpp>

namespace fvp {

const char* voxelStateName(VoxelState state) {
  switch (state) {
    case VoxelState::Free:
      return "free";
    case VoxelState::Occupied:
      return "occupied";
    case VoxelState::Unknown:
      break;
  }
  return "unknown";
}

}  // namespace fvp
