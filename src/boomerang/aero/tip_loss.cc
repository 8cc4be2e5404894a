#include "boomerang/aero/tip_loss.h"

#include <cmath>
#include <stdexcept>

namespace boomerang {

double LiftingLineLiftFraction(double aspect_ratio) { return aspect_ratio / (aspect_ratio + 2.0); }

double ArmLiftFraction(double arm_length, double mean_chord) {
  if (!(arm_length > 0.0) || !(mean_chord > 0.0) || !std::isfinite(arm_length) ||
      !std::isfinite(mean_chord)) {
    throw std::invalid_argument("ArmLiftFraction: the arm's length and chord must be positive");
  }
  return LiftingLineLiftFraction(2.0 * arm_length / mean_chord);
}

}  // namespace boomerang
