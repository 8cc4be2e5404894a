// Pieces of gnuplot scripts shared by the figures: quoted strings and inline data blocks.
#ifndef BOOMERANG_PLOT_GNUPLOT_SCRIPT_H_
#define BOOMERANG_PLOT_GNUPLOT_SCRIPT_H_

#include <string>
#include <string_view>
#include <vector>

namespace boomerang::plot {

// A gnuplot single-quoted string holding text as it is: a quote is doubled (the only escape in
// single quotes) and control characters become spaces, so a label taken from a file name cannot
// end the string or the command.
std::string GnuplotQuoted(std::string_view text);

// How every number in the data blocks is printed: 7 significant digits (relative rounding
// error at most 5e-7, far below what a picture resolves).
std::string GnuplotNumber(double value);

// An inline data block: "$name << EOD", one line per row (numbers separated by spaces), "EOD".
// name must be an identifier ([A-Za-z_][A-Za-z0-9_]*); the caller chooses it, never the user.
std::string GnuplotDataBlock(std::string_view name, const std::vector<std::vector<double>>& rows);

// The line colours of the curves, in order: the paper's Figure 9 (blue, green, red, cyan), then
// four more; index wraps around.
std::string_view CurveColour(size_t index);

}  // namespace boomerang::plot

#endif  // BOOMERANG_PLOT_GNUPLOT_SCRIPT_H_
