// The command line's picture and report files: checking the paths an option names, drawing, and
// writing the result whole (atomic_file.h) or not at all. Shared by simulate, optimize and
// dispersion.
#ifndef BOOMERANG_CLI_PICTURE_OUTPUT_H_
#define BOOMERANG_CLI_PICTURE_OUTPUT_H_

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "plot/dispersion_figure.h"
#include "plot/flight_figure.h"
#include "plot/picture_format.h"
#include "plot/rendered_picture.h"

namespace boomerang::cli {

// The format --plot's PATH asks for by its extension; false with a message naming the option,
// the path and the valid extensions otherwise.
bool PictureFormatForOption(std::string_view option, const std::filesystem::path& path,
                            plot::PictureFormat* format, std::string* error);

// --csv PATH, --plot PATH (.svg or .png) and --report PATH (.html) as given (empty: not asked
// for), and --plot-interval (finite, >= 0 s); false with a message for a wrong extension or
// interval, or a path that cannot be written (CheckOutputPath). Checked before any work, so a
// typo costs nothing.
bool CheckOutputOptions(const std::filesystem::path& csv_path,
                        const std::filesystem::path& plot_path,
                        const std::filesystem::path& report_path, double plot_interval_s,
                        std::string* error);

// True when --report's PATH ends in .html or .htm; otherwise false with a message.
bool IsReportPath(const std::filesystem::path& path, std::string* error);

// Writes a drawn picture to path whole; false with a message when it was not drawn (the
// drawing's message, e.g. that gnuplot is missing and which package has it) or cannot be
// written (nothing is then left at path, and an existing file stays as it was).
bool WriteRenderedPicture(const std::filesystem::path& path, const plot::RenderedPicture& picture,
                          std::string* error);

// `dispersion --plot PATH` in one call: the format from PATH's extension, the drawing, the
// atomic write. Returns the exit status: 0 written, 2 with *error set (bad extension, gnuplot
// missing or failing, unwritable path).
int WriteDispersionPicture(const std::filesystem::path& path, const plot::DispersionFigure& figure,
                           std::string* error);

// --plot PATH and --report PATH of simulate and optimize (either may be empty: not asked for).
// Draws the figure (once as SVG for the report and an SVG plot, once more for a PNG plot), and
// only when every drawing succeeded writes the plot and then the report, make_report(svg)
// giving the page. Returns false with a message when a drawing or a write failed; no drawing is
// written unless all succeeded, and each file is written whole or not at all.
bool WriteFlightPictures(const std::filesystem::path& plot_path,
                         const std::filesystem::path& report_path, const plot::FlightFigure& figure,
                         const std::function<std::string(std::string_view svg)>& make_report,
                         std::string* error);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_PICTURE_OUTPUT_H_
