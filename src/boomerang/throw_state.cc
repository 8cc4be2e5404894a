#include "boomerang/throw_state.h"

namespace boomerang {

ThrowVector<double> ToThrowVector(const ThrowParameters& t) {
  return {t.release_height, t.speed,     t.elevation,  t.azimuth,
          t.layover,        t.spin_rate, t.spin_phase, t.pitch};
}

void SetFromThrowVector(const ThrowVector<double>& v, ThrowParameters* t) {
  t->release_height = v[0];
  t->speed = v[1];
  t->elevation = v[2];
  t->azimuth = v[3];
  t->layover = v[4];
  t->spin_rate = v[5];
  t->spin_phase = v[6];
  t->pitch = v[7];
}

std::string_view ThrowParameterKey(ThrowParameter parameter) {
  switch (parameter) {
    case ThrowParameter::kReleaseHeight:
      return "release_height";
    case ThrowParameter::kSpeed:
      return "speed";
    case ThrowParameter::kElevation:
      return "elevation_deg";
    case ThrowParameter::kAzimuth:
      return "azimuth_deg";
    case ThrowParameter::kLayover:
      return "layover_deg";
    case ThrowParameter::kSpinRate:
      return "spin_rev_per_s";
    case ThrowParameter::kSpinPhase:
      return "spin_phase_deg";
    case ThrowParameter::kPitch:
      return "pitch_deg";
  }
  return "";
}

}  // namespace boomerang
