#include <unistd.h>

#include <atomic>
#include <fstream>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <sstream>

namespace fvp {
namespace fs = std::filesystem;

void writeAtomic(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  // The rename would replace a device node, FIFO, socket or folder with a
  // regular file; an output that exists must already be one (or a link to one).
  const fs::file_status existing = fs::status(path, ec);
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    throw Error(path, "exists and is not a regular file; refusing to replace it");
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw Error(path.parent_path(), "cannot create folder: " + ec.message());
  }
  // Keep the extension last: writers such as cv::imwrite choose the format by it.
  const fs::path tmp =
      path.parent_path() / ("." + path.stem().string() + ".tmp" + std::to_string(::getpid()) + "_" +
                            std::to_string(counter++) + path.extension().string());
  try {
    write(tmp);
    if (!fs::exists(tmp)) throw Error(path, "writer produced no file");
    fs::rename(tmp, path, ec);
    if (ec) throw Error(path, "cannot replace file: " + ec.message());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

void writeTextAtomic(const fs::path& path, const std::string& contents) {
  writeAtomic(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << contents;
    out.close();
    if (!out) throw Error(path, "cannot write file");
  });
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, fs::exists(path) ? "cannot read file" : "no such file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace fvp
