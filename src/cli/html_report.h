// `--report PATH.html`: one self-contained page a person can read without the tool or a network
// (inline CSS and SVG; no scripts, fonts or links to fetch): the problem, the answer in words
// (the same text the command prints), the picture, and the numbers in tables.
#ifndef BOOMERANG_CLI_HTML_REPORT_H_
#define BOOMERANG_CLI_HTML_REPORT_H_

#include <string>
#include <string_view>
#include <vector>

#include "boomerang/flight/flight_result.h"
#include "boomerang/io/problem_file.h"
#include "boomerang/search/optimization_summary.h"

namespace boomerang::cli {

// A problem as the command read it: the report shows the file's text from that one reading
// (contents.text), so that it is the text the answer was computed from.
struct ReportedProblem {
  std::string file;                    // The path given on the command line.
  std::vector<std::string> overrides;  // --set KEY=VALUE, in order.
  ProblemFile contents;
};

// Text for HTML element content and attribute values: & < > " ' escaped.
std::string HtmlEscaped(std::string_view text);

// An SVG file made fit for inlining into HTML: the XML declaration before <svg is dropped.
std::string InlineSvg(std::string_view svg_file);

// simulate: one section per problem and flight (same order), and the picture of all of them.
std::string SimulationReportHtml(const std::vector<ReportedProblem>& problems,
                                 const std::vector<FlightResult>& flights, std::string_view svg);

// optimize: the answer, the picture (with the search's progress), the best throw, its flight and
// the search.
std::string OptimizationReportHtml(const ReportedProblem& problem,
                                   const OptimizationSummary& summary, std::string_view svg);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_HTML_REPORT_H_
