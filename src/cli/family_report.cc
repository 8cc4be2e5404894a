#include "cli/family_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "boomerang/core/units.h"
#include "boomerang/family/family_choice.h"
#include "boomerang/family/return_family.h"
#include "boomerang/model/throw_parameter_units.h"
#include "boomerang/model/throw_state.h"
#include "cli/flight_json.h"
#include "plot/flight_plot_data.h"

namespace boomerang::cli {
namespace {

bool InWind(const Problem& p) { return p.environment.wind_speed > 0.0; }

bool IsFree(const ReturnFamilySummary& f, ThrowParameter p) {
  return std::find(f.free_parameters.begin(), f.free_parameters.end(), p) !=
         f.free_parameters.end();
}

double InFileUnits(ThrowParameter p, double si) { return si / FileUnitOf(p).si_per_unit; }

double ValueOf(const ThrowParameters& t, ThrowParameter p) {
  return InFileUnits(p, ToThrowVector(t)[static_cast<int>(p)]);
}

// A parameter's name in the table's header and the picture's axes.
std::string_view ShortName(ThrowParameter p) {
  switch (p) {
    case ThrowParameter::kReleaseHeight:
      return "release";
    case ThrowParameter::kSpeed:
      return "speed";
    case ThrowParameter::kElevation:
      return "elevation";
    case ThrowParameter::kAzimuth:
      return "azimuth";
    case ThrowParameter::kLayover:
      return "layover";
    case ThrowParameter::kSpinRate:
      return "spin";
    case ThrowParameter::kSpinPhase:
      return "spin phase";
    case ThrowParameter::kPitch:
      return "pitch";
  }
  return "";
}

// The side of the wind the boomerang's rule points to: right for a right-handed one.
std::string_view ThrowersSide(const Problem& p) {
  return p.boomerang.handedness == Handedness::kRight ? "right" : "left";
}

// The direction of a throw in words for the table: "56.2 R" (from the wind) or the azimuth.
std::string Direction(const Problem& p, const ThrowParameters& t) {
  if (!InWind(p)) return fmt::format("{:.1f}", RadiansToDegrees(t.azimuth));
  const double side = DegreesToTheThrowersSideOfTheWind(p, t.azimuth);
  const bool right = (side >= 0) == (p.boomerang.handedness == Handedness::kRight);
  return fmt::format("{:.1f} {}", std::abs(side), right ? 'R' : 'L');
}

// The first member whose catch probability is known, or null: the family was scattered (some
// members may still be unknown, their throws cut by a time limit or an interrupt).
const ProportionEstimate* FirstCatchProbability(const ReturnFamilySummary& f) {
  for (const ReturnFamilyMember& m : f.members) {
    if (m.forgiveness.catch_probability) return &*m.forgiveness.catch_probability;
  }
  return nullptr;
}

bool HasCatchProbabilities(const ReturnFamilySummary& f) {
  return FirstCatchProbability(f) != nullptr;
}

// The forgiveness column: the catch probability when the family was scattered, else the
// linearised miss; "unknown" where a limit or Ctrl-C cut what it needs short.
std::string Forgiveness(const ReturnFamilyMember& m, bool scattered) {
  if (scattered) {
    const auto& p = m.forgiveness.catch_probability;
    return p ? fmt::format("{:.1f} %", 100.0 * p->estimate) : "unknown";
  }
  if (std::isnan(m.forgiveness.linearized_miss)) return "unknown";
  return fmt::format("{:.3g} m", m.forgiveness.linearized_miss);
}

// Contiguous runs of member indices, "19-21, 40".
std::string Runs(const std::vector<int>& members) {
  std::string s;
  for (size_t i = 0; i < members.size();) {
    size_t j = i;
    while (j + 1 < members.size() && members[j + 1] == members[j] + 1) ++j;
    s += (s.empty() ? "" : ", ") +
         (i == j ? fmt::format("#{}", members[i]) : fmt::format("#{}-#{}", members[i], members[j]));
    i = j + 1;
  }
  return s;
}

// The throwers' 30-70 deg from the wind, on the family.
std::string ThrowersBandLine(const ReturnFamilySummary& f) {
  const Problem& p = f.problem;
  if (!InWind(p) || !IsFree(f, ThrowParameter::kAzimuth) || f.members.empty()) return "";
  std::vector<int> inside;
  int nearest = 0;
  double nearest_distance = 1e300;
  for (int k = 0; k < static_cast<int>(f.members.size()); ++k) {
    const double side = DegreesToTheThrowersSideOfTheWind(p, f.members[k].throw_parameters.azimuth);
    if (side >= 30.0 && side <= 70.0) inside.push_back(k);
    const double distance = side < 30.0 ? 30.0 - side : side > 70.0 ? side - 70.0 : 0.0;
    if (distance < nearest_distance) {
      nearest_distance = distance;
      nearest = k;
    }
  }
  if (inside.empty()) {
    return fmt::format(
        "The throwers' 30-70 deg to the {} of the wind: no member; the nearest is #{} ({}).\n",
        ThrowersSide(p), nearest, Direction(p, f.members[nearest].throw_parameters));
  }
  // The ranges over every member inside the band: along a curve the layover and the elevation
  // need not be monotone, and the band may hold members of several curves.
  double layover_min = 1e300, layover_max = -1e300, elevation_min = 1e300, elevation_max = -1e300;
  for (int k : inside) {
    const ThrowParameters& t = f.members[k].throw_parameters;
    layover_min = std::min(layover_min, RadiansToDegrees(t.layover));
    layover_max = std::max(layover_max, RadiansToDegrees(t.layover));
    elevation_min = std::min(elevation_min, RadiansToDegrees(t.elevation));
    elevation_max = std::max(elevation_max, RadiansToDegrees(t.elevation));
  }
  return fmt::format(
      "The throwers' 30-70 deg to the {} of the wind: {} (layover {:.1f}-{:.1f} deg, elevation "
      "{:.1f}-{:.1f} deg).\n",
      ThrowersSide(p), Runs(inside), layover_min, layover_max, elevation_min, elevation_max);
}

// The columns of the free parameters, direction first.
std::vector<ThrowParameter> Columns(const ReturnFamilySummary& f) {
  std::vector<ThrowParameter> columns;
  for (ThrowParameter p :
       {ThrowParameter::kAzimuth, ThrowParameter::kLayover, ThrowParameter::kElevation,
        ThrowParameter::kSpeed, ThrowParameter::kSpinRate, ThrowParameter::kReleaseHeight,
        ThrowParameter::kPitch, ThrowParameter::kSpinPhase}) {
    if (IsFree(f, p)) columns.push_back(p);
  }
  return columns;
}

std::string HeldLine(const ReturnFamilySummary& f) {
  const ThrowParameters& t = f.problem.throw_parameters;
  std::string s;
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const auto p = static_cast<ThrowParameter>(i);
    if (IsFree(f, p)) continue;
    if (t.attitude_zxz && (p == ThrowParameter::kLayover || p == ThrowParameter::kSpinPhase ||
                           p == ThrowParameter::kPitch)) {
      continue;
    }
    s += fmt::format("{}{} {:.4g} {}", s.empty() ? "" : ", ", ShortName(p), ValueOf(t, p),
                     FileUnitOf(p).name);
  }
  return s;
}

std::string EndsLine(const ReturnFamilySummary& f, int c) {
  const FamilyCurve& curve = f.curves[c];
  if (curve.member_count == 0) return "";
  const int first = curve.first_member;
  const int last = curve.first_member + curve.member_count - 1;
  if (curve.ends[0].kind == FamilyEndKind::kClosedLoop) {
    return fmt::format("Curve {}: #{}-#{}, a closed loop.\n", c, first, last);
  }
  return fmt::format("Curve {}: #{}-#{}; at #{} {}; at #{} {}.\n", c, first, last, first,
                     curve.ends[0].description, last, curve.ends[1].description);
}

}  // namespace

std::vector<FamilyPick> FamilyPicks(const ReturnFamilySummary& family) {
  std::vector<FamilyPick> picks = {{FamilyPreference::kFirstFound, 'F', -1},
                                   {FamilyPreference::kMostForgiving, 'M', -1},
                                   {FamilyPreference::kGentlestCatch, 'G', -1},
                                   {FamilyPreference::kTypicalThrow, 'T', -1}};
  for (FamilyPick& p : picks) p.member = PreferredMember(family, p.preference);
  return picks;
}

std::string FamilyText(const ReturnFamilySummary& f) {
  const Problem& p = f.problem;
  const std::string name = p.name.empty() ? "problem" : p.name;
  std::string s;
  const size_t n = f.members.size();
  s += fmt::format("{}: {} returning throw{} on {} curve{} ({})\n", name, n, n == 1 ? "" : "s",
                   f.curves.size(), f.curves.size() == 1 ? "" : "s", ToString(f.termination_type));
  if (f.termination_type != FamilyTermination::kTraced) s += "  " + f.message + "\n";
  if (InWind(p)) {
    s += fmt::format(
        "  wind {:.1f} m/s from azimuth {:.1f} deg; direction from the wind, R to the right, L "
        "to the left\n",
        p.environment.wind_speed, RadiansToDegrees(p.environment.wind_from));
  } else {
    s += "  calm air: direction is the azimuth (every direction works the same)\n";
  }
  if (const std::string held = HeldLine(f); !held.empty()) s += "  fixed: " + held + "\n";
  const ProportionEstimate* scattered = FirstCatchProbability(f);
  s += scattered != nullptr
           ? fmt::format(
                 "  forgiving: catch probability under [dispersion] ({} throws each, "
                 "within {:.2g} m)\n",
                 scattered->trials, f.dispersion.catch_radius)
           : "  forgiving: horizontal miss of a 1-unit error in each free parameter, to first "
             "order (smaller is more forgiving)\n";
  if (n == 0) return s;
  const std::vector<FamilyPick> picks = FamilyPicks(f);
  const std::vector<ThrowParameter> columns = Columns(f);
  std::string header = "     #";
  std::string units = "      ";
  for (ThrowParameter c : columns) {
    header += fmt::format(" {:>10}", c == ThrowParameter::kAzimuth ? "direction" : ShortName(c));
    units += fmt::format(" {:>10}", FileUnitOf(c).name);
  }
  header += " |    out     up   back  aloft  catch   energy  forgiving  pick";
  units += " |      m      m      s      s    m/s        J";
  s += "\n" + header + "\n" + units + "\n";
  for (size_t k = 0; k < n; ++k) {
    const ReturnFamilyMember& m = f.members[k];
    const ThrowParameters& t = m.throw_parameters;
    std::string row =
        fmt::format("  {:>3}{}", k, static_cast<int>(k) == f.start_member ? '*' : ' ');
    for (ThrowParameter c : columns) {
      row += fmt::format(" {:>10}", c == ThrowParameter::kAzimuth
                                        ? Direction(p, t)
                                        : fmt::format("{:.1f}", ValueOf(t, c)));
    }
    const FlightResult& fl = m.flight;
    std::string marks;
    for (const FamilyPick& pick : picks) {
      if (pick.member == static_cast<int>(k)) marks += pick.mark;
    }
    if (fl.WasStopped()) {
      // Cut by the time limit or Ctrl-C before it ended: its figures are not the throw's.
      row += fmt::format(" | {:^43} {:>10}  {}", "flight cut short: unknown",
                         Forgiveness(m, scattered != nullptr), marks);
    } else {
      row += fmt::format(" | {:>6.1f} {:>6.1f} {:>6.2f} {:>6.2f} {:>6.1f} {:>8.3g} {:>10}  {}",
                         fl.outbound_range, fl.max_height, fl.return_point.time, fl.flight_time,
                         fl.return_point.ground_speed, fl.energy.initial,
                         Forgiveness(m, scattered != nullptr), marks);
    }
    while (!row.empty() && row.back() == ' ') row.pop_back();
    s += row + "\n";
  }
  s += "  (* the start; picks: F first_found, M most_forgiving, G gentlest_catch, T "
       "typical_throw)\n\n";
  for (size_t c = 0; c < f.curves.size(); ++c) {
    const FamilyCurve& curve = f.curves[c];
    if (f.curves.size() > 1 && !curve.held.empty()) {
      std::string held;
      for (const auto& [parameter, value] : curve.held) {
        held += fmt::format("{}{} {:.4g} {}", held.empty() ? "" : ", ", ShortName(parameter),
                            InFileUnits(parameter, value), FileUnitOf(parameter).name);
      }
      s += fmt::format("Curve {} holds {}.\n", c, held);
    }
    s += EndsLine(f, static_cast<int>(c));
  }
  if (f.turning_points.empty()) {
    s += "Turning points: none (no traced parameter reaches an extreme inside a curve).\n";
  } else {
    s += "Turning points:";
    for (size_t i = 0; i < f.turning_points.size(); ++i) {
      const FamilyTurningPoint& t = f.turning_points[i];
      s += fmt::format("{} {} {} {:.1f} {} between #{} and #{}", i == 0 ? "" : ";",
                       ShortName(t.parameter), t.maximum ? "maximum" : "minimum",
                       ValueOf(t.throw_parameters, t.parameter), FileUnitOf(t.parameter).name,
                       t.after_member, t.after_member + 1);
    }
    s += ".\n";
  }
  if (f.branch_points.empty()) {
    s += "Branch points: none detected.\n";
  } else {
    for (const FamilyBranchPoint& b : f.branch_points) {
      s += fmt::format(
          "Branch point between #{} and #{}: another branch of returns crosses here (smallest "
          "singular value {:.3g} m per box unit).\n",
          b.after_member, b.after_member + 1, b.smallest_singular_value);
    }
  }
  s += ThrowersBandLine(f);
  s += "objective.prefer would pick:";
  for (size_t i = 0; i < picks.size(); ++i) {
    const FamilyPick& pick = picks[i];
    if (pick.member < 0) continue;
    s += fmt::format("{} {} #{} ({})", i == 0 ? "" : ";", ToString(pick.preference), pick.member,
                     PreferenceFigure(p, pick.preference, f.members[pick.member]));
  }
  s += ".\n";
  for (const std::string& note : f.notes) s += "Note: " + note + ".\n";
  s += fmt::format(
      "Cost: {} flights, {} with their Jacobian, {} for the members' figures, {} for their "
      "sensitivities; {:.2f} s.\n",
      f.flights, f.jacobian_flights, f.member_flights, f.sensitivity_flights, f.wall_time_s);
  if (f.threads_refused > 0) {
    s += fmt::format(
        "Note: the system would not start {} of the threads asked for (a memory or process "
        "limit): the members were flown on the others, with the same figures.\n",
        f.threads_refused);
  }
  return s;
}

nlohmann::ordered_json FamilyJson(const ReturnFamilySummary& f) {
  nlohmann::ordered_json j;
  const Problem& p = f.problem;
  j["problem"] = p.name;
  nlohmann::ordered_json free = nlohmann::ordered_json::array();
  for (ThrowParameter q : f.free_parameters) free.push_back(std::string(ThrowParameterKey(q)));
  j["free_parameters"] = free;
  j["termination"] = {{"type", std::string(ToString(f.termination_type))}, {"message", f.message}};
  j["start_member"] = f.start_member;
  nlohmann::ordered_json members = nlohmann::ordered_json::array();
  for (const ReturnFamilyMember& m : f.members) {
    nlohmann::ordered_json jm;
    jm["curve"] = m.curve;
    jm["arclength"] = m.arclength;
    jm["throw"] = ThrowJson(m.throw_parameters);
    jm["direction_from_wind_deg"] = InWind(p)
                                        ? nlohmann::ordered_json(DegreesToTheThrowersSideOfTheWind(
                                              p, m.throw_parameters.azimuth))
                                        : nlohmann::ordered_json(nullptr);
    const FlightResult& fl = m.flight;
    if (fl.WasStopped()) {
      // Cut by the time limit or Ctrl-C: no figure of it is the throw's.
      jm["flight"] = {{"cut_short", true}, {"message", fl.Message()}};
    } else {
      jm["flight"] = {{"cut_short", false},
                      {"outbound_range", fl.outbound_range},
                      {"max_height", fl.max_height},
                      {"return_time", fl.return_point.time},
                      {"flight_time", fl.flight_time},
                      {"catch_speed", fl.return_point.ground_speed},
                      {"miss_distance", fl.return_point.miss_distance},
                      {"return_kind", std::string(ToString(fl.return_point.kind))},
                      {"energy",
                       {{"initial_j", fl.energy.initial},
                        {"final_j", fl.energy.final},
                        {"max_j", fl.energy.max}}}};
    }
    nlohmann::ordered_json sensitivity = nlohmann::ordered_json::array();
    for (const MissSensitivity& s : m.forgiveness.sensitivities) {
      sensitivity.push_back(
          {{"parameter", std::string(ThrowParameterKey(s.parameter))},
           {"unit", std::string(FileUnitOf(s.parameter).name)},
           {"miss_per_unit", {s.miss_per_unit(0), s.miss_per_unit(1), s.miss_per_unit(2)}},
           {"horizontal_miss_per_unit", s.horizontal_miss_per_unit}});
    }
    nlohmann::ordered_json catch_probability = nullptr;
    if (const auto& c = m.forgiveness.catch_probability) {
      catch_probability = {{"estimate", c->estimate}, {"lower", c->lower},
                           {"upper", c->upper},       {"confidence", c->confidence},
                           {"caught", c->successes},  {"samples", c->trials}};
    }
    jm["forgiveness"] = {
        {"linearized_miss", m.forgiveness.linearized_miss},
        {"catch_probability", catch_probability},
        {"rms_miss", m.forgiveness.rms_miss ? nlohmann::ordered_json(*m.forgiveness.rms_miss)
                                            : nlohmann::ordered_json(nullptr)},
        {"sensitivity", sensitivity}};
    jm["smallest_singular_value"] = m.smallest_singular_value;
    jm["typical_throw_distance"] = TypicalThrowDistance(p, m.throw_parameters);
    members.push_back(jm);
  }
  j["members"] = members;
  nlohmann::ordered_json curves = nlohmann::ordered_json::array();
  for (const FamilyCurve& c : f.curves) {
    nlohmann::ordered_json traced = nlohmann::ordered_json::array();
    for (ThrowParameter q : c.traced) traced.push_back(std::string(ThrowParameterKey(q)));
    nlohmann::ordered_json held = nlohmann::ordered_json::object();
    for (const auto& [parameter, value] : c.held) {
      held[std::string(ThrowParameterKey(parameter))] = InFileUnits(parameter, value);
    }
    nlohmann::ordered_json ends = nlohmann::ordered_json::array();
    for (const FamilyCurveEnd& e : c.ends) {
      nlohmann::ordered_json je = {{"kind", std::string(ToString(e.kind))},
                                   {"description", e.description}};
      je["parameter"] = e.kind == FamilyEndKind::kBound
                            ? nlohmann::ordered_json(std::string(ThrowParameterKey(e.parameter)))
                            : nlohmann::ordered_json(nullptr);
      je["bound"] = e.kind == FamilyEndKind::kBound
                        ? nlohmann::ordered_json(e.upper ? "upper" : "lower")
                        : nlohmann::ordered_json(nullptr);
      je["constraint"] = e.kind == FamilyEndKind::kConstraint ? nlohmann::ordered_json(e.constraint)
                                                              : nlohmann::ordered_json(nullptr);
      ends.push_back(je);
    }
    curves.push_back({{"traced", traced},
                      {"held", held},
                      {"first_member", c.first_member},
                      {"members", c.member_count},
                      {"ends", ends}});
  }
  j["curves"] = curves;
  nlohmann::ordered_json turning = nlohmann::ordered_json::array();
  for (const FamilyTurningPoint& t : f.turning_points) {
    turning.push_back({{"curve", t.curve},
                       {"after_member", t.after_member},
                       {"parameter", std::string(ThrowParameterKey(t.parameter))},
                       {"extreme", t.maximum ? "maximum" : "minimum"},
                       {"value", ValueOf(t.throw_parameters, t.parameter)}});
  }
  j["turning_points"] = turning;
  nlohmann::ordered_json branch = nlohmann::ordered_json::array();
  for (const FamilyBranchPoint& b : f.branch_points) {
    branch.push_back({{"curve", b.curve},
                      {"after_member", b.after_member},
                      {"throw", ThrowJson(b.throw_parameters)},
                      {"smallest_singular_value", b.smallest_singular_value}});
  }
  j["branch_points"] = branch;
  nlohmann::ordered_json preferred = nlohmann::ordered_json::object();
  for (const FamilyPick& pick : FamilyPicks(f)) {
    preferred[std::string(ToString(pick.preference))] =
        pick.member >= 0 ? nlohmann::ordered_json(pick.member) : nlohmann::ordered_json(nullptr);
  }
  j["preferred"] = preferred;
  j["notes"] = f.notes;
  j["evaluations"] = {{"flights", f.flights},
                      {"jacobian_flights", f.jacobian_flights},
                      {"member_flights", f.member_flights},
                      {"sensitivity_flights", f.sensitivity_flights}};
  j["wall_time_s"] = f.wall_time_s;
  j["time_limit_reached"] = f.time_limit_reached;
  j["threads_refused"] = f.threads_refused;
  return j;
}

plot::FamilyFigure FamilyFigureOf(const ReturnFamilySummary& f,
                                  const std::vector<std::pair<std::string, FlightResult>>& tracks) {
  const Problem& p = f.problem;
  plot::FamilyFigure figure;
  // The axes: the azimuth first when it is traced, then the layover and the elevation.
  std::vector<ThrowParameter> traced = f.curves.empty() ? f.free_parameters : f.curves[0].traced;
  std::vector<ThrowParameter> order;
  for (ThrowParameter q :
       {ThrowParameter::kAzimuth, ThrowParameter::kSpeed, ThrowParameter::kSpinRate,
        ThrowParameter::kLayover, ThrowParameter::kElevation, ThrowParameter::kReleaseHeight,
        ThrowParameter::kPitch, ThrowParameter::kSpinPhase}) {
    if (std::find(traced.begin(), traced.end(), q) != traced.end()) order.push_back(q);
  }
  while (order.size() < 3) order.push_back(order.empty() ? ThrowParameter::kAzimuth : order[0]);
  // The two vertical axes: the layover before the elevation, whichever comes first in `order`.
  std::vector<ThrowParameter> vertical(order.begin() + 1, order.end());
  std::stable_sort(vertical.begin(), vertical.end(), [](ThrowParameter a, ThrowParameter b) {
    const auto rank = [](ThrowParameter q) {
      return q == ThrowParameter::kLayover ? 0 : q == ThrowParameter::kElevation ? 1 : 2;
    };
    return rank(a) < rank(b);
  });
  const ThrowParameter x = order[0], y1 = vertical[0], y2 = vertical[1];
  const bool direction = x == ThrowParameter::kAzimuth && InWind(p);
  const auto axis = [](ThrowParameter q) {
    return fmt::format("{} [{}]", ShortName(q), FileUnitOf(q).name);
  };
  figure.x_label =
      direction ? fmt::format("direction from the wind [deg to the {}]", ThrowersSide(p)) : axis(x);
  figure.y1_label = axis(y1);
  figure.y2_label = axis(y2);
  const bool probability = HasCatchProbabilities(f);
  figure.colour_label =
      probability ? "catch probability [%]" : "linearised miss per unit error [m]";
  figure.larger_is_more_forgiving = probability;
  figure.title = fmt::format("{}: {} returning throws ({})", p.name, f.members.size(),
                             probability ? "colour: catch probability"
                                         : "colour: linearised miss, smaller is more forgiving");
  for (const ReturnFamilyMember& m : f.members) {
    plot::FamilyFigurePoint point;
    point.curve = m.curve;
    point.x = direction ? DegreesToTheThrowersSideOfTheWind(p, m.throw_parameters.azimuth)
                        : ValueOf(m.throw_parameters, x);
    point.y1 = ValueOf(m.throw_parameters, y1);
    point.y2 = ValueOf(m.throw_parameters, y2);
    // An unknown forgiveness is drawn without a colour (NaN).
    const auto& caught = m.forgiveness.catch_probability;
    point.colour =
        probability ? (caught ? 100.0 * caught->estimate : std::numeric_limits<double>::quiet_NaN())
                    : m.forgiveness.linearized_miss;
    figure.points.push_back(point);
  }
  if (direction) {
    figure.x_band = Eigen::Vector2d(30.0, 70.0);
    figure.x_band_label = "throwers' 30-70 deg";
  }
  for (const auto& [label, flight] : tracks) {
    plot::FamilyTrack track;
    track.label = label;
    for (const plot::FlightPlotRow& r : plot::ThinnedPlotRows(flight, 0.02)) {
      track.xy_m.push_back(Eigen::Vector2d(r.x_m, r.y_m));
    }
    figure.tracks.push_back(std::move(track));
  }
  figure.catch_point_m = p.CatchPoint().head<2>();
  figure.wind_velocity_mps = p.environment.WindVelocityInertial().head<2>();
  return figure;
}

std::string FamilyChoiceText(const OptimizationSummary& s) {
  if (!s.family) return "";
  const FamilyChoice& c = *s.family;
  if (c.members == 0) {
    return fmt::format(
        "Chosen by objective.prefer = \"{}\": no family traced ({}); the search's "
        "own answer stands.\n",
        ToString(c.prefer), c.family_message);
  }
  std::string text = fmt::format(
      "Chosen by objective.prefer = \"{}\" from a family of {} returning throw{} "
      "(boomerang family): {}",
      ToString(c.prefer), c.members, c.members == 1 ? "" : "s", c.chosen_figure);
  text += c.changed ? fmt::format("; the search's own answer: {}.\n", c.first_found_figure)
                    : "; it is the search's own answer.\n";
  return text;
}

nlohmann::ordered_json FamilyChoiceJson(const FamilyChoice& c) {
  return {{"prefer", std::string(ToString(c.prefer))},
          {"members", c.members},
          {"changed", c.changed},
          {"first_found", ThrowJson(c.first_found)},
          {"first_found_figure", c.first_found_figure},
          {"chosen_figure", c.chosen_figure},
          {"termination",
           {{"type", std::string(ToString(c.family_termination))}, {"message", c.family_message}}},
          {"flights", c.flights},
          {"wall_time_s", c.wall_time_s}};
}

}  // namespace boomerang::cli
