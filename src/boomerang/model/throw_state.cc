#include "boomerang/model/throw_state.h"

#include "boomerang/model/problem_key_registry.h"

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
  return ProblemKeyOf(parameter).Name();
}

}  // namespace boomerang
