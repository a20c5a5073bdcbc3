// fvp-info: validate a capture folder and summarise it.
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/csv.hpp>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli.hpp"

namespace {

struct Summary {
  std::size_t frames = 0;
  fvp::StereoCamera camera;
  std::vector<std::pair<std::string, std::size_t>> streams;
  bool attention = false, ground_truth = false;
};

Summary summarise(const fvp::CaptureFolder& folder) {
  folder.validate();
  Summary s;
  s.frames = folder.frames().size();
  s.camera = folder.camera();
  for (fvp::Stream stream : fvp::kAllStreams)
    s.streams.emplace_back(fvp::streamName(stream), folder.frames(stream).size());
  s.attention = folder.hasAttention();
  s.ground_truth = folder.hasGroundTruth();
  if (s.attention) folder.attention();  // must parse too
  if (s.ground_truth) folder.groundTruth();
  return s;
}

std::string json(const Summary& s) {
  std::ostringstream out;
  using fvp::formatNumber;
  out << "{\"frames\": " << s.frames << ", \"width\": " << s.camera.width()
      << ", \"height\": " << s.camera.height() << ", \"fx\": " << formatNumber(s.camera.fx())
      << ", \"fy\": " << formatNumber(s.camera.fy()) << ", \"cx\": " << formatNumber(s.camera.cx())
      << ", \"cy\": " << formatNumber(s.camera.cy())
      << ", \"baseline\": " << formatNumber(s.camera.baseline()) << ", \"streams\": {";
  for (std::size_t i = 0; i < s.streams.size(); ++i)
    out << (i ? ", " : "") << "\"" << s.streams[i].first << "\": " << s.streams[i].second;
  out << "}, \"attention\": " << (s.attention ? "true" : "false")
      << ", \"ground_truth\": " << (s.ground_truth ? "true" : "false") << "}";
  return out.str();
}

std::string text(const fvp::CaptureFolder& folder, const Summary& s) {
  std::ostringstream out;
  out << folder.root().string() << ": valid capture folder\n"
      << "  frames       " << s.frames << "\n"
      << "  image        " << s.camera.width() << " x " << s.camera.height() << "\n"
      << "  fx fy        " << s.camera.fx() << " " << s.camera.fy() << "\n"
      << "  cx cy        " << s.camera.cx() << " " << s.camera.cy() << "\n"
      << "  baseline     " << s.camera.baseline() << " m\n";
  for (const auto& [name, count] : s.streams)
    out << "  " << std::left << std::setw(13) << name << (count ? std::to_string(count) : "-")
        << "\n";
  out << "  attention    " << (s.attention ? "yes" : "no") << "\n"
      << "  ground truth " << (s.ground_truth ? "yes" : "no") << "\n";
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-info", [&] {
    fvp::cli::Args args(
        "fvp-info", "CAPTURE... [--json]",
        "Validates capture folders (docs/design.md#capture-folder) and prints a summary:\n"
        "frames, image size, intrinsics, baseline, streams with their frame\n"
        "counts, and whether attention.yaml / ground_truth.yaml exist.");
    args.positionals("CAPTURE", 1, -1, "capture folders")
        .flag("json", "print one JSON object per folder instead of text");
    args.parse(argc, argv);
    return fvp::cli::forEachFolder("fvp-info", args.positional(), [&](const auto& root) {
      const auto folder = fvp::CaptureFolder::open(root);
      const Summary s = summarise(folder);
      std::cout << (args.has("json") ? json(s) + "\n" : text(folder, s));
    });
  });
}
