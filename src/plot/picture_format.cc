#include "plot/picture_format.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace boomerang::plot {

std::string_view ToString(PictureFormat format) {
  switch (format) {
    case PictureFormat::kSvg:
      return "svg";
    case PictureFormat::kPng:
      return "png";
  }
  return "svg";
}

std::optional<PictureFormat> PictureFormatFromPath(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".svg") return PictureFormat::kSvg;
  if (extension == ".png") return PictureFormat::kPng;
  return std::nullopt;
}

}  // namespace boomerang::plot
