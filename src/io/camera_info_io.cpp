#include <cmath>
#include <fvp/core/yaml.hpp>
#include <fvp/io/camera_info_io.hpp>
#include <fvp/io/image_io.hpp>

namespace fvp {
namespace {

template <std::size_t N>
std::array<double, N> readMatrix(const YAML::Node& node, const std::string& key,
                                 const std::filesystem::path& file) {
  const YAML::Node matrix = requireKey(node, key, file);
  const YAML::Node data = requireKey(matrix, "data", file);
  if (!data.IsSequence() || data.size() != N)
    throw Error(file, "'" + key + "' must hold " + std::to_string(N) + " numbers");
  std::array<double, N> values{};
  for (std::size_t i = 0; i < N; ++i) {
    try {
      values[i] = data[i].as<double>();
    } catch (const YAML::Exception&) {
      throw Error(file, "'" + key + "' holds a value that is not a number");
    }
    if (!std::isfinite(values[i]))
      throw Error(file,
                  "'" + key + "' holds a value that is not finite: '" + scalarText(data[i]) + "'");
  }
  return values;
}

template <std::size_t N>
YAML::Node matrixToYaml(const std::array<double, N>& values, int rows, int cols) {
  YAML::Node node;
  node["rows"] = rows;
  node["cols"] = cols;
  YAML::Node data;
  for (double v : values) data.push_back(v);
  data.SetStyle(YAML::EmitterStyle::Flow);
  node["data"] = data;
  return node;
}

}  // namespace

CameraInfo readCameraInfo(const std::filesystem::path& file) {
  const YAML::Node root = loadYamlFile(file);
  CameraInfo info;
  info.width = required<int>(root, "image_width", file);
  info.height = required<int>(root, "image_height", file);
  if (info.width <= 0 || info.height <= 0 || info.width > kMaxImageSide ||
      info.height > kMaxImageSide || double(info.width) * info.height > kMaxImagePixels)
    throw Error(file, "image size " + std::to_string(info.width) + "x" +
                          std::to_string(info.height) + " is not in 1.." +
                          std::to_string(kMaxImageSide) + " a side, at most " +
                          numberText(kMaxImagePixels) + " pixels");
  info.camera_name = optional<std::string>(root, "camera_name", "camera", file);
  info.camera_matrix = readMatrix<9>(root, "camera_matrix", file);
  info.distortion_model = optional<std::string>(root, "distortion_model", "plumb_bob", file);
  if (root["distortion_coefficients"]) {
    const YAML::Node data = requireKey(root["distortion_coefficients"], "data", file);
    for (std::size_t i = 0; i < data.size() && i < info.distortion.size(); ++i) {
      info.distortion[i] = withFile(file, [&] { return data[i].as<double>(); });
      if (!std::isfinite(info.distortion[i]))
        throw Error(file, "'distortion_coefficients' holds a value that is not finite");
    }
  }
  if (root["rectification_matrix"])
    info.rectification = readMatrix<9>(root, "rectification_matrix", file);
  info.projection = readMatrix<12>(root, "projection_matrix", file);
  // fx, fy > 0 (checked here, so the message names this file and not its pair).
  if (!(info.projection[0] > 0) || !(info.projection[5] > 0))
    throw Error(file, "projection_matrix: fx and fy must be positive");
  return info;
}

void writeCameraInfo(const std::filesystem::path& file, const CameraInfo& info) {
  YAML::Node root;
  root["image_width"] = info.width;
  root["image_height"] = info.height;
  root["camera_name"] = info.camera_name;
  root["camera_matrix"] = matrixToYaml(info.camera_matrix, 3, 3);
  root["distortion_model"] = info.distortion_model;
  root["distortion_coefficients"] = matrixToYaml(info.distortion, 1, 5);
  root["rectification_matrix"] = matrixToYaml(info.rectification, 3, 3);
  root["projection_matrix"] = matrixToYaml(info.projection, 3, 4);
  writeYamlFile(file, root);
}

}  // namespace fvp
