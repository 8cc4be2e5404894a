// Choosing one member of the family on purpose (objective.prefer, docs/optimizer.md): what each
// preference measures, and the member it picks.
#ifndef BOOMERANG_FAMILY_FAMILY_CHOICE_H_
#define BOOMERANG_FAMILY_FAMILY_CHOICE_H_

#include <string>
#include <string_view>

#include "boomerang/family/family_summary.h"
#include "boomerang/model/problem.h"
#include "boomerang/options/family_options.h"

namespace boomerang {

// The throwers' rules for a returning boomerang: a layover of about 20 deg from vertical, an
// elevation of about 10 deg, a spin of about 10 rev/s and, in wind, about 45 deg to the right of
// the wind for a right-handed boomerang (to the left for a left-handed one). Each term's scale is
// the half-width of the range throwers quote around it (layover 10-30 deg, elevation 0-20 deg,
// spin 7-13 rev/s, direction 25-65 deg from the wind).
struct ThrowersRules {
  static constexpr double kLayoverDeg = 20.0, kLayoverScaleDeg = 10.0;
  static constexpr double kElevationDeg = 10.0, kElevationScaleDeg = 10.0;
  static constexpr double kSpinRevPerS = 10.0, kSpinScaleRevPerS = 3.0;
  static constexpr double kDirectionDeg = 45.0, kDirectionScaleDeg = 20.0;
};

// The direction of a throw from the wind towards the boomerang's own side [deg], in (-180, 180]:
// positive to the right of the wind for a right-handed boomerang, to the left for a left-handed
// one (the mirror image). Meaningless in calm air.
double DegreesToTheThrowersSideOfTheWind(const Problem& problem, double azimuth);

// sqrt of the sum of ((value - rule) / scale)^2 over layover (not with attitude_zxz), elevation,
// spin and, in wind, the direction (DegreesToTheThrowersSideOfTheWind): 0 is the rules' throw,
// 1 is one half-width away from it in one term.
double TypicalThrowDistance(const Problem& problem, const ThrowParameters& throw_parameters);

// True when member a is preferred to member b (strictly):
//   most_forgiving: the higher catch probability when both have one, ties (and no scatter) broken
//                   by the smaller linearised miss;
//   gentlest_catch: the lower ground speed at the return point;
//   typical_throw:  the smaller TypicalThrowDistance;
//   first_found:    never (the start member is the choice).
bool IsPreferred(const Problem& problem, FamilyPreference preference, const ReturnFamilyMember& a,
                 const ReturnFamilyMember& b);

// The member `preference` picks (its index in family.members): the start member for
// first_found, the first of the best otherwise; -1 when the family has no members.
int PreferredMember(const ReturnFamilySummary& family, FamilyPreference preference);

// What the preference measures at a member, in words ("catch probability 93.5 %", "catch speed
// 12.1 m/s", "1.32 from the throwers' rules").
std::string PreferenceFigure(const Problem& problem, FamilyPreference preference,
                             const ReturnFamilyMember& member);

}  // namespace boomerang

#endif  // BOOMERANG_FAMILY_FAMILY_CHOICE_H_
