#include "boomerang/family/family_choice.h"

#include <fmt/format.h>

#include <cmath>

#include "boomerang/core/units.h"

namespace boomerang {

double DegreesToTheThrowersSideOfTheWind(const Problem& problem, double azimuth) {
  // Azimuths grow to the left: to the right of the wind is a negative difference.
  double left = std::remainder(RadiansToDegrees(azimuth - problem.environment.wind_from), 360.0);
  if (left <= -180.0) left += 360.0;
  const double right = left == 180.0 ? 180.0 : -left;
  return problem.boomerang.handedness == Handedness::kRight ? right : left;
}

double TypicalThrowDistance(const Problem& problem, const ThrowParameters& t) {
  using R = ThrowersRules;
  const auto term = [](double value, double rule, double scale) {
    const double z = (value - rule) / scale;
    return z * z;
  };
  double sum = term(RadiansToDegrees(t.elevation), R::kElevationDeg, R::kElevationScaleDeg) +
               term(RadPerSecondToRevPerSecond(t.spin_rate), R::kSpinRevPerS, R::kSpinScaleRevPerS);
  if (!t.attitude_zxz) {
    sum += term(RadiansToDegrees(t.layover), R::kLayoverDeg, R::kLayoverScaleDeg);
  }
  if (problem.environment.wind_speed > 0.0) {
    sum += term(DegreesToTheThrowersSideOfTheWind(problem, t.azimuth), R::kDirectionDeg,
                R::kDirectionScaleDeg);
  }
  return std::sqrt(sum);
}

bool IsPreferred(const Problem& problem, FamilyPreference preference, const ReturnFamilyMember& a,
                 const ReturnFamilyMember& b) {
  if (preference == FamilyPreference::kFirstFound) return false;
  // A member whose own flight a time limit or an interrupt cut short has no figures to judge it
  // by: every member with its whole flight comes first.
  if (a.flight.WasStopped() != b.flight.WasStopped()) return b.flight.WasStopped();
  switch (preference) {
    case FamilyPreference::kFirstFound:
      return false;
    case FamilyPreference::kMostForgiving: {
      const auto& pa = a.forgiveness.catch_probability;
      const auto& pb = b.forgiveness.catch_probability;
      // A known catch probability beats an unknown one (its scattered throws were never flown).
      if (pa.has_value() != pb.has_value()) return pa.has_value();
      if (pa && pb && pa->estimate != pb->estimate) return pa->estimate > pb->estimate;
      // An unknown (NaN) linearised miss loses to every known one.
      const double ma = a.forgiveness.linearized_miss, mb = b.forgiveness.linearized_miss;
      if (std::isnan(mb)) return !std::isnan(ma);
      return ma < mb;
    }
    case FamilyPreference::kGentlestCatch:
      return a.flight.return_point.ground_speed < b.flight.return_point.ground_speed;
    case FamilyPreference::kTypicalThrow:
      return TypicalThrowDistance(problem, a.throw_parameters) <
             TypicalThrowDistance(problem, b.throw_parameters);
  }
  return false;
}

int PreferredMember(const ReturnFamilySummary& family, FamilyPreference preference) {
  if (family.members.empty()) return -1;
  if (preference == FamilyPreference::kFirstFound) {
    return family.start_member >= 0 ? family.start_member : 0;
  }
  int best = 0;
  for (int k = 1; k < static_cast<int>(family.members.size()); ++k) {
    if (IsPreferred(family.problem, preference, family.members[k], family.members[best])) best = k;
  }
  return best;
}

std::string PreferenceFigure(const Problem& problem, FamilyPreference preference,
                             const ReturnFamilyMember& m) {
  switch (preference) {
    case FamilyPreference::kFirstFound:
      return "the search's own answer";
    case FamilyPreference::kMostForgiving:
      if (const auto& p = m.forgiveness.catch_probability) {
        return fmt::format(
            "catch probability {:.1f} % ({} of {} scattered throws), {:.3g} m "
            "linearised miss per unit error",
            100.0 * p->estimate, p->successes, p->trials, m.forgiveness.linearized_miss);
      }
      return fmt::format("{:.3g} m linearised miss per unit error of the free parameters",
                         m.forgiveness.linearized_miss);
    case FamilyPreference::kGentlestCatch:
      return fmt::format("catch speed {:.2f} m/s", m.flight.return_point.ground_speed);
    case FamilyPreference::kTypicalThrow:
      return fmt::format("{:.2f} from the throwers' rules",
                         TypicalThrowDistance(problem, m.throw_parameters));
  }
  return "";
}

}  // namespace boomerang
