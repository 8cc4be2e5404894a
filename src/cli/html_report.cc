#include "cli/html_report.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "cli/dispersion_report.h"
#include "cli/flight_json.h"
#include "cli/flight_summary_text.h"
#include "cli/throw_advice_text.h"

namespace boomerang::cli {
namespace {

constexpr std::string_view kStyle = R"(body{font-family:sans-serif;max-width:1250px;margin:1em auto;
padding:0 1em;color:#111;line-height:1.4}
h1{font-size:1.6em}h2{font-size:1.25em;margin-top:1.6em;border-bottom:1px solid #ccc}
pre{background:#f6f6f6;border:1px solid #ddd;padding:.6em;overflow-x:auto;font-size:.9em}
table{border-collapse:collapse;margin:.6em 0}td,th{border:1px solid #ccc;padding:.25em .6em;
text-align:left}th{background:#eee}td.n{text-align:right;font-variant-numeric:tabular-nums}
figure{margin:1em 0}figure svg{max-width:100%;height:auto}
)";

std::string Number(double value, int precision = 4) {
  return fmt::format("{:.{}g}", value, precision);
}

std::string Point(const Eigen::Vector3d& p) {
  return fmt::format("({:.2f}, {:.2f}, {:.2f})", p(0), p(1), p(2));
}

std::string Head(std::string_view title) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>{}</title>\n<style>\n{}</style>\n</head>\n<body>\n<h1>{}</h1>\n",
      HtmlEscaped(title), kStyle, HtmlEscaped(title));
}

std::string Table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows) {
  std::string s = "<table>\n<tr>";
  for (const std::string& h : header) s += "<th>" + HtmlEscaped(h) + "</th>";
  s += "</tr>\n";
  for (const std::vector<std::string>& row : rows) {
    s += "<tr>";
    for (size_t i = 0; i < row.size(); ++i) {
      s += (i == 0 ? "<td>" : "<td class=\"n\">") + HtmlEscaped(row[i]) + "</td>";
    }
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

std::string Figure(std::string_view svg, std::string_view caption) {
  return fmt::format("<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>\n", InlineSvg(svg),
                     HtmlEscaped(caption));
}

std::string JsonValueText(const nlohmann::ordered_json& value) {
  if (value.is_number()) return Number(value.get<double>(), 6);
  if (value.is_array()) {
    std::string s = "(";
    for (size_t i = 0; i < value.size(); ++i) s += (i ? ", " : "") + JsonValueText(value[i]);
    return s + ")";
  }
  return value.dump();
}

// The throw with the problem file's keys and units (ThrowJson).
std::string ThrowTable(const ThrowParameters& t) {
  std::vector<std::vector<std::string>> rows;
  const nlohmann::ordered_json keys = ThrowJson(t);
  for (const auto& [key, value] : keys.items()) rows.push_back({key, JsonValueText(value)});
  return Table({"[throw] key", "value"}, rows);
}

std::vector<std::string> FlightHeader() {
  return {"flight",
          "flight time [s]",
          "max height [m]",
          "max range [m]",
          "outbound [m]",
          "return",
          "return time [s]",
          "return point (X, Y, Z) [m]",
          "miss [m]",
          "speed there [m/s]",
          "landing point (X, Y) [m]",
          "ended",
          "energy at release / most / end [J]"};
}

std::vector<std::string> FlightRow(std::string_view label, const FlightResult& f) {
  const ReturnPoint& r = f.return_point;
  return {std::string(label),
          Number(f.flight_time),
          Number(f.max_height),
          Number(f.max_range),
          Number(f.outbound_range),
          std::string(ToString(r.kind)),
          Number(r.time),
          Point(r.position),
          Number(r.miss_distance, 3),
          Number(r.ground_speed, 3),
          f.landing_point
              ? fmt::format("({:.2f}, {:.2f})", (*f.landing_point)(0), (*f.landing_point)(1))
              : std::string("did not land"),
          std::string(ToString(f.end_reason)),
          fmt::format("{:.3g} / {:.3g} / {:.3g}", f.energy.initial, f.energy.max, f.energy.final)};
}

std::string ProblemSection(const ReportedProblem& p) {
  std::string s = fmt::format("<h2>The problem: {}</h2>\n", HtmlEscaped(p.contents.problem.name));
  if (!p.contents.problem.description.empty()) {
    s += "<p>" + HtmlEscaped(p.contents.problem.description) + "</p>\n";
  }
  s += "<p>File <code>" + HtmlEscaped(p.file) + "</code>";
  if (!p.overrides.empty()) {
    s += ", with";
    for (const std::string& o : p.overrides) s += " <code>--set " + HtmlEscaped(o) + "</code>";
  }
  s += ":</p>\n<pre>" + HtmlEscaped(p.contents.text) + "</pre>\n";
  return s;
}

}  // namespace

std::string HtmlEscaped(std::string_view text) {
  std::string s;
  s.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        s += "&amp;";
        break;
      case '<':
        s += "&lt;";
        break;
      case '>':
        s += "&gt;";
        break;
      case '"':
        s += "&quot;";
        break;
      case '\'':
        s += "&#39;";
        break;
      default:
        s += c;
    }
  }
  return s;
}

std::string InlineSvg(std::string_view svg_file) {
  const size_t start = svg_file.find("<svg");
  return std::string(start == std::string_view::npos ? svg_file : svg_file.substr(start));
}

std::string SimulationReportHtml(const std::vector<ReportedProblem>& problems,
                                 const std::vector<FlightResult>& flights, std::string_view svg) {
  std::string names;
  for (const ReportedProblem& p : problems)
    names += (names.empty() ? "" : ", ") + p.contents.problem.name;
  std::string s = Head("boomerang simulate: " + names);
  s += "<h2>The answer</h2>\n";
  for (size_t k = 0; k < problems.size() && k < flights.size(); ++k) {
    s += "<pre>" + HtmlEscaped(FlightSummaryText(problems[k].contents.problem, flights[k])) +
         "</pre>\n";
  }
  s += "<h2>The picture</h2>\n";
  s += Figure(svg,
              "From above, in 3-D, from the side, and height, speed, spin and layover against "
              "time; one colour per flight, in the order of the tables.");
  s += "<h2>The numbers</h2>\n";
  std::vector<std::vector<std::string>> rows;
  for (size_t k = 0; k < problems.size() && k < flights.size(); ++k) {
    rows.push_back(FlightRow(problems[k].contents.problem.name, flights[k]));
  }
  s += Table(FlightHeader(), rows);
  for (const ReportedProblem& p : problems) {
    s += "<p>The throw of " + HtmlEscaped(p.contents.problem.name) + ":</p>\n";
    s += ThrowTable(p.contents.problem.throw_parameters);
  }
  for (const ReportedProblem& p : problems) s += ProblemSection(p);
  return s + "</body>\n</html>\n";
}

std::string OptimizationReportHtml(const ReportedProblem& problem,
                                   const OptimizationSummary& summary, std::string_view svg) {
  std::string s = Head("boomerang optimize: " + problem.contents.problem.name);
  // The words the command prints, the robust comparison included.
  s += "<h2>The answer</h2>\n<pre>" +
       HtmlEscaped(ThrowAdviceText(summary) + RobustComparisonText(summary)) + "</pre>\n";
  s += "<h2>The picture</h2>\n";
  s += Figure(svg,
              "The best throw's flight from above, in 3-D, from the side, against time, and the "
              "optimizer's best miss against the simulations it ran.");
  if (summary.robust) {
    // objective.robust asked for the most forgiving throw: it comes first.
    s += "<h2>The throw (the most forgiving, objective.robust)</h2>\n" +
         ThrowTable(summary.robust->robust_throw);
    s += "<h2>The nominal throw (returns when thrown exactly)</h2>\n" +
         ThrowTable(summary.best_throw);
    s += "<h2>Their flights, thrown exactly</h2>\n" +
         Table(FlightHeader(), {FlightRow("robust throw", summary.robust->flight),
                                FlightRow("nominal throw", summary.flight)});
  } else {
    s += "<h2>The throw</h2>\n" + ThrowTable(summary.best_throw);
    s += "<h2>Its flight</h2>\n" +
         Table(FlightHeader(), {FlightRow(summary.problem.name, summary.flight)});
  }
  s += "<h2>The search</h2>\n";
  s += Table(
      {"", ""},
      {{"result", std::string(ToString(summary.termination_type))},
       {"why", summary.message},
       {"constraints", summary.constraint_violations.empty() ? std::string("all met")
                                                             : summary.constraint_violations},
       {"global stage",
        fmt::format("{} simulations, {}", summary.global_evaluations, summary.global_termination)},
       {"local stage",
        fmt::format("{} evaluations, {}", summary.local_evaluations, summary.local_termination)},
       {"wall time [s]", Number(summary.wall_time_s, 3)},
       {"time limit",
        summary.time_limit_reached ? summary.TimeLimitNote() : std::string("not reached")}});
  std::vector<std::vector<std::string>> history;
  for (const MissHistoryEntry& h : summary.history) {
    history.push_back(
        {std::string(ToString(h.stage)), std::to_string(h.evaluation), Number(h.best_miss, 4)});
  }
  s += "<p>Each time the best miss improved:</p>\n" +
       Table({"stage", "evaluation (of the stage)", "best miss [m]"}, history);
  s += ProblemSection(problem);
  return s + "</body>\n</html>\n";
}

}  // namespace boomerang::cli
