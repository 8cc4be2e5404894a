// The two picture formats the plots are drawn in, chosen by the output file's extension.
#ifndef BOOMERANG_PLOT_PICTURE_FORMAT_H_
#define BOOMERANG_PLOT_PICTURE_FORMAT_H_

#include <filesystem>
#include <optional>
#include <string_view>

namespace boomerang::plot {

enum class PictureFormat {
  kSvg,  // gnuplot's svg terminal: vector, small, inlined into the HTML report.
  kPng,  // gnuplot's pngcairo terminal (both are in Debian's gnuplot-nox).
};
std::string_view ToString(PictureFormat format);  // "svg" or "png"

// .svg or .png (in any letter case); nullopt for any other extension or none.
std::optional<PictureFormat> PictureFormatFromPath(const std::filesystem::path& path);

}  // namespace boomerang::plot

#endif  // BOOMERANG_PLOT_PICTURE_FORMAT_H_
