// Runs gnuplot on a script and returns the picture it drew. The script and gnuplot's output go
// to a private temporary directory (mkdtemp) that is removed afterwards; gnuplot is started
// directly (posix_spawn, found on PATH, no shell), in that directory, so the script names its
// files relatively and no path or name from the user ever reaches gnuplot's command line.
#ifndef BOOMERANG_PLOT_GNUPLOT_PROCESS_H_
#define BOOMERANG_PLOT_GNUPLOT_PROCESS_H_

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "plot/picture_format.h"
#include "plot/rendered_picture.h"

namespace boomerang::plot {

// The first executable regular file called `name` in the directories of $PATH (an empty entry
// means the current directory, as for execvp); nullopt when there is none.
std::optional<std::filesystem::path> FindExecutableOnPath(std::string_view name);

// The first lines of every script: the terminal (svg or pngcairo, at width x height pixels,
// without enhanced text so that names like paper_standard print as they are) and the output
// file, picture.svg or picture.png in gnuplot's working directory.
std::string GnuplotTerminalLines(PictureFormat format, int width_px, int height_px);

// Runs `gnuplot -d plot.gp` (-d: no user init file, so the picture does not depend on ~/.gnuplot)
// on GnuplotTerminalLines + script_body. kOk with the picture's bytes when gnuplot exits 0 and
// drew a non-empty picture; otherwise the status and a message (with gnuplot's stderr when it
// failed). Precondition: width_px and height_px in [100, 10000] (else std::invalid_argument).
RenderedPicture RenderWithGnuplot(std::string_view script_body, PictureFormat format, int width_px,
                                  int height_px);

// The message for a missing gnuplot: names the program and the Debian package.
std::string GnuplotMissingMessage();

}  // namespace boomerang::plot

#endif  // BOOMERANG_PLOT_GNUPLOT_PROCESS_H_
