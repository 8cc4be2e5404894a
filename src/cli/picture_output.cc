#include "cli/picture_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "cli/atomic_file.h"

namespace boomerang::cli {

bool PictureFormatForOption(std::string_view option, const std::filesystem::path& path,
                            plot::PictureFormat* format, std::string* error) {
  const std::optional<plot::PictureFormat> f = plot::PictureFormatFromPath(path);
  if (!f) {
    *error = fmt::format("{} {}: the picture's file name must end in .svg or .png", option,
                         path.string());
    return false;
  }
  *format = *f;
  return true;
}

bool IsReportPath(const std::filesystem::path& path, std::string* error) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".html" || extension == ".htm") return true;
  *error = fmt::format("--report {}: the report's file name must end in .html", path.string());
  return false;
}

bool CheckOutputOptions(const std::filesystem::path& csv_path,
                        const std::filesystem::path& plot_path,
                        const std::filesystem::path& report_path, double plot_interval_s,
                        std::string* error) {
  if (!std::isfinite(plot_interval_s) || plot_interval_s < 0.0) {
    *error = fmt::format("--plot-interval {}: must be a number of seconds >= 0", plot_interval_s);
    return false;
  }
  plot::PictureFormat format;
  if (!plot_path.empty() && !PictureFormatForOption("--plot", plot_path, &format, error)) {
    return false;
  }
  if (!report_path.empty() && !IsReportPath(report_path, error)) return false;
  return CheckOutputPath("--csv", csv_path, error) && CheckOutputPath("--plot", plot_path, error) &&
         CheckOutputPath("--report", report_path, error);
}

bool WriteRenderedPicture(const std::filesystem::path& path, const plot::RenderedPicture& picture,
                          std::string* error) {
  if (!picture.ok()) {
    *error = fmt::format("{} not written: {}", path.string(), picture.message);
    return false;
  }
  return WriteFileAtomically(
      path, [&](std::ostream& out) { out.write(picture.bytes.data(), picture.bytes.size()); },
      error);
}

int WriteDispersionPicture(const std::filesystem::path& path, const plot::DispersionFigure& figure,
                           std::string* error) {
  plot::PictureFormat format;
  if (!PictureFormatForOption("--plot", path, &format, error)) return 2;
  if (!WriteRenderedPicture(path, plot::RenderDispersionFigure(figure, format), error)) return 2;
  return 0;
}

bool WriteFlightPictures(const std::filesystem::path& plot_path,
                         const std::filesystem::path& report_path, const plot::FlightFigure& figure,
                         const std::function<std::string(std::string_view svg)>& make_report,
                         std::string* error) {
  plot::PictureFormat plot_format = plot::PictureFormat::kSvg;
  if (!plot_path.empty() && !PictureFormatForOption("--plot", plot_path, &plot_format, error)) {
    return false;
  }
  const bool want_svg =
      !report_path.empty() || (!plot_path.empty() && plot_format == plot::PictureFormat::kSvg);
  const bool want_png = !plot_path.empty() && plot_format == plot::PictureFormat::kPng;
  std::string not_written;
  for (const std::filesystem::path& p : {plot_path, report_path}) {
    if (!p.empty()) not_written += (not_written.empty() ? "" : " and ") + p.string();
  }
  plot::RenderedPicture svg, png;
  if (want_svg) {
    svg = plot::RenderFlightFigure(figure, plot::PictureFormat::kSvg);
    if (!svg.ok()) {
      *error = fmt::format("{} not written: {}", not_written, svg.message);
      return false;
    }
  }
  if (want_png) {
    png = plot::RenderFlightFigure(figure, plot::PictureFormat::kPng);
    if (!png.ok()) {
      *error = fmt::format("{} not written: {}", not_written, png.message);
      return false;
    }
  }
  if (!plot_path.empty() && !WriteRenderedPicture(plot_path, want_png ? png : svg, error)) {
    return false;
  }
  if (!report_path.empty()) {
    const std::string page = make_report(svg.bytes);
    if (!WriteFileAtomically(
            report_path, [&](std::ostream& out) { out << page; }, error)) {
      return false;
    }
  }
  return true;
}

}  // namespace boomerang::cli
