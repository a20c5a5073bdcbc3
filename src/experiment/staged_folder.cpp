#include <fvp/experiment/staged_folder.hpp>

namespace fvp::experiment {
namespace fs = std::filesystem;

fs::path partialOf(const fs::path& folder) {
  return folder.parent_path() / ("." + folder.filename().string() + ".partial");
}

void buildStaged(const fs::path& folder, const std::function<void(const fs::path&)>& build) {
  const fs::path partial = partialOf(folder);
  fs::remove_all(partial);  // an interrupted build starts again from nothing
  fs::create_directories(partial);
  build(partial);
  // rename(2) replaces only an empty folder: clear the old one first. A
  // reader in between sees no folder, as before the build.
  fs::remove_all(folder);
  fs::rename(partial, folder);
}

}  // namespace fvp::experiment
