// The events of a flight (model.md §8, docs/physics.md §7): what is watched, how a crossing is
// found inside a step and located on its dense output, when a closest approach counts as the
// return, and how an event's time moves with the parameters when the state carries derivatives.
// FlightIntegrator (flight_integrator.h) decides what each event does to the flight.
#ifndef BOOMERANG_FLIGHT_FLIGHT_EVENTS_H_
#define BOOMERANG_FLIGHT_FLIGHT_EVENTS_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <utility>

#include "boomerang/core/root_finding.h"
#include "boomerang/core/scalar.h"
#include "boomerang/model/attitude.h"
#include "boomerang/model/state.h"
#include "boomerang/ode/dense_segment.h"

namespace boomerang {
namespace internal {

template <typename T, int N>
Eigen::Matrix<double, N, 1> ScalarParts(const Eigen::Matrix<T, N, 1>& x) {
  Eigen::Matrix<double, N, 1> d;
  for (int i = 0; i < N; ++i) d(i) = ScalarPart(x(i));
  return d;
}

template <typename T, int N>
DenseSegment<double, N> ScalarParts(const DenseSegment<T, N>& s) {
  DenseSegment<double, N> d;
  d.t0 = s.t0;
  d.h = s.h;
  d.r1 = ScalarParts(s.r1);
  d.r2 = ScalarParts(s.r2);
  d.r3 = ScalarParts(s.r3);
  d.r4 = ScalarParts(s.r4);
  d.r5 = ScalarParts(s.r5);
  return d;
}

// The event functions, as functions of a (double) state.
enum class EventKind { kApex, kRangePeak, kDistanceRate, kGround };
inline constexpr int kEventCount = 4;

// A closest approach is the return only once the distance to C has fallen by this fraction of
// the largest peak so far. The blade-element loads pulse twice a turn, so near a turning point
// of |P - C| the distance ripples by micrometres; a ripple's dip is a closest approach in form,
// 20 m from the hand, and whether a step resolves it depends on the tolerance (docs/physics.md
// §7.2). A real return falls by most of the distance.
inline constexpr double kReturnDistanceDrop = 0.01;

inline bool CountsAsReturn(double distance_m, double largest_peak_m) {
  return distance_m <= (1.0 - kReturnDistanceDrop) * largest_peak_m;
}

// x is a model's whole state (N components); the events read its built-in blocks, which every
// layout begins with (model/state.h).
template <int N>
double EventValue(EventKind kind, const Eigen::Matrix<double, N, 1>& x, const Eigen::Vector3d& c) {
  static_assert(N >= kStateSize);
  switch (kind) {
    case EventKind::kApex:
      return x(5);  // V_Z
    case EventKind::kRangePeak:
      return x(0) * x(3) + x(1) * x(4);  // ½ d/dt (X² + Y²)
    case EventKind::kDistanceRate:       // ½ d/dt |P - C|²
      return (x.template segment<3>(0) - c).dot(x.template segment<3>(3));
    case EventKind::kGround:
      return x(2);  // Z
  }
  return 0.0;
}

// d/dt of an event function, from the state x and its derivative f.
template <int N>
double EventRate(EventKind kind, const Eigen::Matrix<double, N, 1>& x,
                 const Eigen::Matrix<double, N, 1>& f, const Eigen::Vector3d& c) {
  const Eigen::Vector3d p = x.template segment<3>(0), v = x.template segment<3>(3),
                        a = f.template segment<3>(3);
  switch (kind) {
    case EventKind::kApex:
      return a(2);
    case EventKind::kRangePeak:
      return v.head<2>().squaredNorm() + p.head<2>().dot(a.head<2>());
    case EventKind::kDistanceRate:
      return v.squaredNorm() + (p - c).dot(a);
    case EventKind::kGround:
      return v(2);
  }
  return 0.0;
}

// The width to which an event time is located inside a step of h [s]: a part in 10^13 of the
// step, above rounding of the step's times.
inline double EventTimeWidth(double h) { return 1e-13 * h + 1e-15; }

// A located sign change: which function, when, and its sign before.
struct LocatedEvent {
  EventKind kind;
  double time;
  double sign_before;
};

// Watches the four event functions at step ends. An exact zero at a step's end keeps the
// previous sign, so touching zero is not a crossing and a crossing through zero counts once.
class EventWatcher {
 public:
  // At release. derivative() gives x' there, asked for only when a function starts at exactly
  // zero (the distance rate when C is the release point: its slope is |V0|² > 0), whose sign is
  // then its slope's.
  template <int N, typename Derivative>
  void Start(const Eigen::Matrix<double, N, 1>& x, const Eigen::Vector3d& catch_point,
             const Derivative& derivative) {
    catch_point_ = catch_point;
    for (int k = 0; k < kEventCount; ++k) {
      const auto kind = static_cast<EventKind>(k);
      const double value = EventValue(kind, x, catch_point_);
      value_[k] = value;
      double sign = value > 0.0 ? 1.0 : (value < 0.0 ? -1.0 : 0.0);
      if (sign == 0.0) sign = EventRate(kind, x, derivative(), catch_point_) >= 0.0 ? 1.0 : -1.0;
      sign_[k] = sign;
    }
  }

  // Each function once per step, at the step's end x1; true when one of them changed sign since
  // the last step's end. Then Locate must follow, else Advance.
  template <int N>
  bool Crossed(const Eigen::Matrix<double, N, 1>& x1) {
    bool any = false;
    for (int k = 0; k < kEventCount; ++k) {
      end_value_[k] = EventValue(static_cast<EventKind>(k), x1, catch_point_);
      end_sign_[k] = end_value_[k] > 0.0 ? 1.0 : (end_value_[k] < 0.0 ? -1.0 : sign_[k]);
      any = any || end_sign_[k] != sign_[k];
    }
    return any;
  }

  // Moves on to the step's end when nothing crossed.
  void Advance() {
    std::copy(end_value_, end_value_ + kEventCount, value_);
    std::copy(end_sign_, end_sign_ + kEventCount, sign_);
  }

  // Locates every crossing of the step [t0, t1] on its dense output, by a bracketing method (a
  // root cannot escape its step), writes them into events in time order, returns their number,
  // and moves on to the step's end.
  template <int N>
  int Locate(const DenseSegment<double, N>& segment, double t0, double t1,
             LocatedEvent events[kEventCount]) {
    int count = 0;
    for (int k = 0; k < kEventCount; ++k) {
      const auto kind = static_cast<EventKind>(k);
      if (end_sign_[k] != sign_[k]) {
        const auto g = [&](double t) { return EventValue(kind, segment.At(t), catch_point_); };
        // The start value may be an exact zero carried over from the previous step's end.
        const double v0 = value_[k] == 0.0 ? sign_[k] * 1e-300 : value_[k];
        const double time =
            FindBracketedRoot(g, t0, t1, v0, end_value_[k], EventTimeWidth(t1 - t0));
        events[count++] = {kind, time, sign_[k]};
      }
    }
    Advance();
    // At most four events: insertion sort by time (std::sort trips GCC 12's -Warray-bounds).
    for (int i = 1; i < count; ++i) {
      for (int j = i; j > 0 && events[j].time < events[j - 1].time; --j) {
        std::swap(events[j], events[j - 1]);
      }
    }
    return count;
  }

 private:
  Eigen::Vector3d catch_point_ = Eigen::Vector3d::Zero();
  double value_[kEventCount] = {};  // the functions at the last step's end
  double sign_[kEventCount] = {};
  double end_value_[kEventCount] = {};  // and at the step being looked at
  double end_sign_[kEventCount] = {};
};

// The state at an event whose time t_e was located in double, when the state carries
// derivatives: g(t*, p) = 0 gives dt*/dp = -g_p / g_t, applied as one Newton step delta from the
// double root (the implicit function theorem). x_event is the dense output at t_e in T, slope_d
// its time derivative's scalar part; catch_point as in the flight. Returns the state at the
// moving time to first order (P + V delta, V + A delta) and sets *delta, so that quantities
// read off it carry the derivative of the event time too. Only the closest approach
// (kDistanceRate) and the ground (kGround) end a leg this way.
template <typename T, int N>
Eigen::Matrix<T, N, 1> StateAtMovingEventTime(EventKind kind, const Eigen::Matrix<T, N, 1>& x_event,
                                              const Eigen::Matrix<double, N, 1>& slope_d,
                                              const Vector3<T>& catch_point, T* delta) {
  const Eigen::Matrix<double, N, 1> xd = ScalarParts(x_event);
  const Eigen::Vector3d v = xd.template segment<3>(3), a = slope_d.template segment<3>(3);
  *delta = T(0);
  if (kind == EventKind::kDistanceRate) {
    const T g = (x_event.template segment<3>(0) - catch_point).dot(x_event.template segment<3>(3));
    const double g_t = EventRate(kind, xd, slope_d, ScalarParts(catch_point));
    if (g_t != 0.0) *delta = -(g - T(ScalarPart(g))) / T(g_t);
  } else if (kind == EventKind::kGround) {
    if (v(2) != 0.0) *delta = -(x_event(2) - T(xd(2))) / T(v(2));
  }
  Eigen::Matrix<T, N, 1> corrected = x_event;
  corrected.template segment<3>(0) += v.cast<T>() * *delta;
  corrected.template segment<3>(3) += a.cast<T>() * *delta;
  return corrected;
}

}  // namespace internal
}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_FLIGHT_EVENTS_H_
