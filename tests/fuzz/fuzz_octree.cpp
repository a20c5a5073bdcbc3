// The OctoMap files: fine.ot through readMapFiles (a fixed single_fine
// map.yaml beside it), coarse.ot in a dual map, and a workspace .bt. The
// first byte picks which.
#include <fvp/map/map_files.hpp>
#include <fvp/robot/workspace_tree.hpp>

#include "fuzz_input.hpp"

namespace {

void writeMapYaml(const char* mode) {
  const std::string yaml = std::string("mode: ") + mode +
                           "\ncoarse_resolution: 0.01\nfine_resolution: 0.003\n"
                           "attention: {center: {x: 0, y: 0, z: 0}, radius: 0.06}\n";
  fvp::fuzz::writeInput("map/map.yaml", reinterpret_cast<const std::uint8_t*>(yaml.data()),
                        yaml.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  using fvp::fuzz::expectCleanRefusal;
  using fvp::fuzz::writeInput;
  const auto folder = fvp::fuzz::scratch() / "map";
  switch (data[0] % 3) {
    case 0:
      writeMapYaml("single_fine");
      writeInput("map/fine.ot", data + 1, size - 1);
      expectCleanRefusal([&] { fvp::readMapFiles(folder); });
      break;
    case 1: {
      writeMapYaml("dual");
      writeInput("map/coarse.ot", data + 1, size - 1);
      // An empty fine tree of the right type, so the coarse one is what is read.
      const std::string fine = "# Octomap OcTree file\nid RoiOcTree\nsize 0\nres 0.003\ndata\n";
      writeInput("map/fine.ot", reinterpret_cast<const std::uint8_t*>(fine.data()), fine.size());
      expectCleanRefusal([&] { fvp::readMapFiles(folder); });
      break;
    }
    default:
      expectCleanRefusal([&] { fvp::WorkspaceTree::load(writeInput("w.bt", data + 1, size - 1)); });
  }
  return 0;
}
