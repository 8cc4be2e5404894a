// Integrates one flight from its initial state with a DenseOutputStepper (RK4 or dopri5,
// ode/dense_output_stepper.h) and acts on the events of model.md §8 (flight_events.h) found in
// each step: ground contact ends the flight, the outbound peak and then the return point (roots
// of (P - C)·V), the apex (V_Z = 0) and the peaks of horizontal range update what the flight
// reports; output samples are read off the dense output. Templated on the scalar: with
// ceres::Jet the same steps are taken (step control and event location use scalar parts) and
// the event quantities carry exact derivatives, including those of the event times.
#ifndef BOOMERANG_FLIGHT_FLIGHT_INTEGRATOR_H_
#define BOOMERANG_FLIGHT_FLIGHT_INTEGRATOR_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "boomerang/core/scalar.h"
#include "boomerang/core/stop_condition.h"
#include "boomerang/flight/boomerang_dynamics.h"
#include "boomerang/flight/flight_events.h"
#include "boomerang/flight/flight_result.h"
#include "boomerang/flight/flight_run_options.h"
#include "boomerang/model/problem.h"
#include "boomerang/model/state.h"
#include "boomerang/ode/dense_output_stepper.h"
#include "boomerang/ode/dense_segment.h"
#include "boomerang/ode/dormand_prince5.h"
#include "boomerang/ode/runge_kutta4.h"

namespace boomerang {

// The result, plus the quantities an optimizer differentiates, in the scalar type T, for a
// model whose state has N components (kStateSize for the built-in models).
template <typename T, int N = kStateSize>
struct FlightRun {
  FlightResult result;
  T return_time = T(0);
  Vector3<T> return_position = Vector3<T>::Zero();
  Vector3<T> return_velocity = Vector3<T>::Zero();
  T outbound_range = T(0);
  T max_height = T(0);
  // The whole state at each of FlightRunOptions::state_times that the flight reached, in order,
  // read off the steps' dense output (what a fit compares with observed positions): at a fixed
  // time, so a Jet's derivatives are those of the state at that time. The quaternion is as
  // integrated, of unit norm to the integrator's tolerance.
  std::vector<double> state_times;
  std::vector<Eigen::Matrix<T, N, 1>> states;
};

namespace internal {

template <int N>
double HorizontalRange(const Eigen::Matrix<double, N, 1>& x) {
  return std::sqrt(x(0) * x(0) + x(1) * x(1));  // no overflow at field scales; hypot is slow
}

// The built-in blocks of a model's state (the first kStateSize components): the state itself for
// a built-in model, without a copy.
template <int N>
decltype(auto) BuiltInPart(const Eigen::Matrix<double, N, 1>& x) {
  if constexpr (N == kStateSize) {
    return (x);
  } else {
    return StateVector<double>(x.template head<kStateSize>());
  }
}

}  // namespace internal

// Dynamics is the model: BoomerangDynamics, or any type that declares its state's blocks as
// `static constexpr std::array<StateBlock, K> kStateBlocks` (beginning with
// kBuiltInStateBlocks, model/state.h), gives dx/dt through a templated
// `operator()(const Eigen::Matrix<T, N, 1>&, Eigen::Matrix<T, N, 1>*)`, and answers
// `MechanicalEnergy(const StateVector<double>&)` and `WindAt(double)` for the built-in blocks.
template <typename T, typename Dynamics = BoomerangDynamics>
class FlightIntegrator {
 public:
  static constexpr int N = StateSizeOf(Dynamics::kStateBlocks);
  static_assert(IsValidStateLayout(Dynamics::kStateBlocks),
                "a model's state begins with the rigid body's and the inflow's blocks");
  using State = Eigen::Matrix<T, N, 1>;
  using ScalarState = Eigen::Matrix<double, N, 1>;
  using Segment = DenseSegment<T, N>;

  // catch_point is in T because it may depend on the parameters being differentiated (by default
  // it is the release point, whose height the optimizer may vary); events use its scalar part.
  // Precondition: run_options.state_times ascending (std::invalid_argument otherwise).
  FlightIntegrator(const Dynamics& dynamics, const Vector3<T>& catch_point,
                   const SimulationOptions& options, const FlightRunOptions& run_options)
      : dynamics_(dynamics),
        catch_point_(ScalarPart(catch_point(0)), ScalarPart(catch_point(1)),
                     ScalarPart(catch_point(2))),
        catch_point_t_(catch_point),
        options_(options),
        run_options_(run_options) {
    if (!std::is_sorted(run_options_.state_times.begin(), run_options_.state_times.end())) {
      throw std::invalid_argument("FlightIntegrator: state_times must be ascending");
    }
  }

  FlightRun<T, N> Run(const State& x0) {
    if (options_.integrator == IntegratorType::kRk4) {
      return RunWith(RungeKutta4<T, N>(options_.time_step), x0);
    }
    return RunWith(DormandPrince5<T, N>(options_.integrator_tolerance,
                                        ErrorScalesOf<N>(Dynamics::kStateBlocks)),
                   x0);
  }

 private:
  template <DenseOutputStepper Stepper>
  FlightRun<T, N> RunWith(Stepper stepper, const State& x0) {
    run_ = FlightRun<T, N>();
    next_state_time_ = 0;
    return_found_ = false;
    peak_distance_ = 0.0;
    event_time_ = -1.0;
    next_sample_ = 1;
    FlightResult& result = run_.result;
    const auto sys = [this](const State& x, State* dxdt) {
      dynamics_.template operator()<T>(x, dxdt);
      ++run_.result.rhs_evaluations;
    };

    State x = x0;
    Normalize(&x);
    const ScalarState xd0 = internal::ScalarParts(x);
    InitialiseTracking(x, xd0);
    if (!IsSane(xd0)) return Finish(0.0, x, FlightEndReason::kNonFiniteState);
    if (xd0(2) <= 0.0) return Finish(0.0, x, FlightEndReason::kReleasedBelowGround);
    if (run_options_.record_samples) {
      const double expected = options_.max_time / options_.output_interval + 2.0;
      result.samples.reserve(static_cast<size_t>(std::min(expected, 1e5)));
      result.samples.push_back({0.0, internal::BuiltInPart(xd0),
                                dynamics_.MechanicalEnergy(internal::BuiltInPart(xd0))});
    }
    RecordStatesUpTo(0.0, [&](double) { return x; });

    State f;
    sys(x, &f);
    double t = 0.0;
    const double max_time = options_.max_time;
    // The first trial size; an adaptive stepper proposes every later one.
    double h = std::min(options_.time_step, max_time);
    Segment segment;
    State x_new, f_new;
    while (true) {
      const long trials = result.steps + result.rejected_steps;
      if (trials >= options_.max_steps) {
        return Finish(t, x, FlightEndReason::kStepBudgetExhausted);
      }
      if (trials > 0 && trials % FlightRunOptions::kStopCheckInterval == 0) {
        if (run_options_.progress) run_options_.progress(FlightProgress{t, trials});
        switch (run_options_.stop.Check()) {
          case StopReason::kNone:
            break;
          case StopReason::kDeadline:
            return Finish(t, x, FlightEndReason::kDeadlinePassed);
          case StopReason::kInterrupt:
            return Finish(t, x, FlightEndReason::kInterrupted);
        }
      }
      // Steps are capped at kMaxStepSize so that the event functions, watched at step ends, cannot
      // change sign twice within one step even when nothing else limits the step (no spin, no air).
      double step = std::min({h, kMaxStepSize, max_time - t});
      // Do not leave a sliver of a step before max_time.
      if (max_time - (t + step) < 1e-9 * step) step = max_time - t;
      const StepTrial trial = stepper.TryStep(sys, step, x, f, &x_new, &f_new);
      h = trial.next_step;
      if (!trial.accepted) {
        ++result.rejected_steps;
        if (h < kMinStepSize * std::max(1.0, t)) {
          // Rejections for a non-finite error mean the right-hand side itself broke down.
          return Finish(t, x,
                        std::isfinite(trial.error_norm) ? FlightEndReason::kStepSizeTooSmall
                                                        : FlightEndReason::kNonFiniteState);
        }
        continue;
      }
      ++result.steps;
      const double t_new = (step == max_time - t) ? max_time : t + step;
      // The dense output describes the step as integrated, before the renormalisation below, and
      // is only built for steps that hold an event or a sample.
      const State x_end = x_new;
      const auto dense = [&]() -> const Segment& {
        stepper.DenseOutput(t, t_new - t, x, x_end, f, f_new, &segment);
        return segment;
      };
      Normalize(&x_new);
      const ScalarState xd_new = internal::ScalarParts(x_new);
      if (!IsSane(xd_new)) return Finish(t, x, FlightEndReason::kNonFiniteState);

      if (ProcessStep(t, t_new, xd_new, x_new, dense)) return run_;
      UpdateEnergy(t_new, xd_new);
      t = t_new;
      x = x_new;
      f = f_new;
      if (t >= max_time) return Finish(t, x, FlightEndReason::kReachedMaxTime);
    }
  }

  static constexpr double kMinStepSize = 1e-12;  // [s], relative to max(1, t)
  static constexpr double kMaxStepSize = 0.02;   // [s]: a tenth of the shortest event spacing

  // Finite, and below a bound no flight reaches (10^9 m, m/s, rad/s): an unstable integration
  // (RK4 with too large a step on a stiff, heavily damped body) grows without limit long before it
  // overflows, and derived figures such as |V| would overflow first.
  static bool IsSane(const ScalarState& x) {
    return x.allFinite() && x.cwiseAbs().maxCoeff() < 1e9;
  }

  static void Normalize(State* x) {
    auto q = AttitudeQuaternion(*x);
    q /= q.norm();
  }

  void InitialiseTracking(const State& x, const ScalarState& xd) {
    FlightResult& r = run_.result;
    const double e = dynamics_.MechanicalEnergy(internal::BuiltInPart(xd));
    r.energy = {e, e, e, 0.0};
    r.max_height = xd(2);
    run_.max_height = x(2);
    r.max_range = internal::HorizontalRange(xd);
    r.outbound_range = r.max_range;
    run_.outbound_range = HorizontalRangeT(x);
    events_.Start(xd, catch_point_, [&] {
      ScalarState f;
      dynamics_.template operator()<double>(xd, &f);
      return f;
    });
  }

  static T HorizontalRangeT(const State& x) {
    using std::sqrt;
    const T r2 = x(0) * x(0) + x(1) * x(1);
    // sqrt has an infinite derivative at 0; the range is 0 there whatever the direction.
    return ScalarPart(r2) > 0.0 ? T(sqrt(r2)) : T(0);
  }

  const DenseSegment<double, N>& ScalarSegment(const Segment& segment) {
    if constexpr (std::is_same_v<T, double>) {
      return segment;
    } else {
      scalar_segment_ = internal::ScalarParts(segment);
      return scalar_segment_;
    }
  }

  // Handles everything that happens inside one accepted step; true when the flight ended.
  // `dense` builds the step's DenseSegment<T> on demand: sign changes are found from the end
  // values alone, and only a step with an event or an output sample needs the interpolant.
  template <typename DenseOutput>
  bool ProcessStep(double t0, double t1, const ScalarState& xd_new, const State& x_new,
                   const DenseOutput& dense) {
    FlightResult& result = run_.result;
    const bool any_crossed = events_.Crossed(xd_new);
    const bool sample_due = run_options_.record_samples && NextSampleTime() <= t1;
    const bool state_due = next_state_time_ < run_options_.state_times.size() &&
                           run_options_.state_times[next_state_time_] <= t1;
    if (!any_crossed && !sample_due && !state_due) {
      events_.Advance();
      UpdateMaxHeight(xd_new, x_new);
      UpdateRange(xd_new, x_new);
      return false;
    }

    const Segment& segment = dense();
    // The double interpolant for root finding: the segment itself when T is double.
    const DenseSegment<double, N>& sd = ScalarSegment(segment);
    internal::LocatedEvent events[internal::kEventCount];
    const int count = events_.Locate(sd, t0, t1, events);

    double end_time = t1;
    bool ended = false;
    FlightEndReason reason = FlightEndReason::kReachedMaxTime;
    for (int i = 0; i < count && !ended; ++i) {
      const internal::LocatedEvent& e = events[i];
      switch (e.kind) {
        case internal::EventKind::kApex:
          if (e.sign_before > 0.0) {
            const State xt = segment.At(e.time);
            UpdateMaxHeight(internal::ScalarParts(xt), xt);
          }
          break;
        case internal::EventKind::kRangePeak:
          if (e.sign_before > 0.0) {
            const State xt = segment.At(e.time);
            UpdateRange(internal::ScalarParts(xt), xt);
          }
          break;
        case internal::EventKind::kDistanceRate:
          if (e.sign_before > 0.0) {
            result.reached_outbound_peak = true;
            peak_distance_ = std::max(peak_distance_, DistanceToCatchPoint(sd, e.time));
          } else if (result.reached_outbound_peak && !return_found_ &&
                     internal::CountsAsReturn(DistanceToCatchPoint(sd, e.time), peak_distance_)) {
            SetReturnPoint(ReturnKind::kClosestApproach, e.time, sd, segment);
            if (run_options_.stop_at_return) {
              ended = true;
              end_time = e.time;
              reason = FlightEndReason::kStoppedAtReturn;
            }
          }
          break;
        case internal::EventKind::kGround:
          if (e.sign_before > 0.0) {
            ended = true;
            end_time = e.time;
            reason = FlightEndReason::kLanded;
            result.landing_point = sd.At(e.time).template segment<3>(0);
            if (!return_found_) SetReturnPoint(ReturnKind::kLandedFirst, e.time, sd, segment);
          }
          break;
      }
    }

    RecordSamples(sd, end_time, ended);
    RecordStatesUpTo(end_time, [&](double t) { return segment.At(t); });
    if (ended) {
      // A landing or a stop at the return ends at a moving event time: use the corrected state.
      const State x_end = event_time_ == end_time ? event_state_ : segment.At(end_time);
      const ScalarState xe = internal::ScalarParts(x_end);
      UpdateMaxHeight(xe, x_end);
      UpdateRange(xe, x_end);
      FinishAt(end_time, x_end, xe, reason);
      return true;
    }
    UpdateMaxHeight(xd_new, x_new);
    UpdateRange(xd_new, x_new);
    return false;
  }

  // The energy at an accepted step's end (and at the last state).
  void UpdateEnergy(double t, const ScalarState& xd) {
    MechanicalEnergy& e = run_.result.energy;
    e.final = dynamics_.MechanicalEnergy(internal::BuiltInPart(xd));
    if (e.final > e.max) {
      e.max = e.final;
      e.max_time = t;
    }
  }

  void UpdateMaxHeight(const ScalarState& xd, const State& x) {
    if (xd(2) > run_.result.max_height) {
      run_.result.max_height = xd(2);
      run_.max_height = x(2);
    }
  }

  void UpdateRange(const ScalarState& xd, const State& x) {
    const double range = internal::HorizontalRange(xd);
    run_.result.max_range = std::max(run_.result.max_range, range);
    if (!return_found_ && range > run_.result.outbound_range) {
      run_.result.outbound_range = range;
      run_.outbound_range = HorizontalRangeT(x);
    }
  }

  // The return point (a closest approach or a landing) at a located event time t_e; in T it
  // moves with the parameters (internal::StateAtMovingEventTime).
  void SetReturnPoint(ReturnKind kind, double te, const DenseSegment<double, N>& sd,
                      const Segment& segment) {
    const State xt = segment.At(te);
    const ScalarState xd = internal::ScalarParts(xt);
    const internal::EventKind event = kind == ReturnKind::kClosestApproach
                                          ? internal::EventKind::kDistanceRate
                                          : internal::EventKind::kGround;
    T delta(0);
    const State corrected =
        internal::StateAtMovingEventTime(event, xt, sd.SlopeAt(te), catch_point_t_, &delta);
    event_state_ = corrected;
    event_time_ = te;
    // The outbound leg ends here: its range includes the return point itself.
    UpdateRange(xd, corrected);
    run_.return_time = T(te) + delta;
    run_.return_position = corrected.template segment<3>(0);
    run_.return_velocity = corrected.template segment<3>(3);
    FillReturnSummary(kind, te, xd);
    return_found_ = true;
  }

  void FillReturnSummary(ReturnKind kind, double te, const ScalarState& xd) {
    ReturnPoint& rp = run_.result.return_point;
    rp.kind = kind;
    rp.time = te;
    rp.position = xd.template segment<3>(0);
    rp.miss_vector = rp.position - catch_point_;
    rp.miss_distance = rp.miss_vector.norm();
    rp.velocity = xd.template segment<3>(3);
    rp.ground_speed = rp.velocity.norm();
    rp.airspeed = (xd.template segment<3>(3) - dynamics_.WindAt(xd(2))).norm();
  }

  // The next output time. Sample k sits at k * dt exactly (no accumulated rounding), and the
  // index carries over from step to step, so no output time falls between two steps.
  double NextSampleTime() const {
    return static_cast<double>(next_sample_) * options_.output_interval;
  }

  void RecordSamples(const DenseSegment<double, N>& sd, double t_end, bool ended) {
    if (!run_options_.record_samples) return;
    auto& samples = run_.result.samples;
    for (;; ++next_sample_) {
      const double tk = NextSampleTime();
      if (tk > t_end || (ended && tk >= t_end)) break;
      StateVector<double> xs = internal::BuiltInPart(ScalarState(sd.At(tk)));
      xs.segment<4>(6).normalize();
      samples.push_back({tk, xs, dynamics_.MechanicalEnergy(xs)});
    }
  }

  // The requested states at the times up to t (inclusive) not yet recorded, from state_at(time).
  template <typename StateAt>
  void RecordStatesUpTo(double t, const StateAt& state_at) {
    const std::vector<double>& times = run_options_.state_times;
    for (; next_state_time_ < times.size() && times[next_state_time_] <= t; ++next_state_time_) {
      run_.state_times.push_back(times[next_state_time_]);
      run_.states.push_back(state_at(times[next_state_time_]));
    }
  }

  FlightRun<T, N>& Finish(double t, const State& x, FlightEndReason reason) {
    return FinishAt(t, x, internal::ScalarParts(x), reason);
  }

  FlightRun<T, N>& FinishAt(double t, const State& x, const ScalarState& xd,
                            FlightEndReason reason) {
    FlightResult& result = run_.result;
    result.end_reason = reason;
    result.flight_time = t;
    UpdateEnergy(t, xd);
    if (!return_found_) {
      run_.return_time = T(t);
      run_.return_position = x.template segment<3>(0);
      run_.return_velocity = x.template segment<3>(3);
      FillReturnSummary(ReturnKind::kEndedFirst, t, xd);
    }
    if (run_options_.record_samples && (result.samples.empty() || result.samples.back().time < t)) {
      StateVector<double> xs = internal::BuiltInPart(xd);
      xs.segment<4>(6).normalize();
      result.samples.push_back({t, xs, dynamics_.MechanicalEnergy(xs)});
    }
    return run_;
  }

  double DistanceToCatchPoint(const DenseSegment<double, N>& sd, double t) const {
    return (sd.At(t).template segment<3>(0) - catch_point_).norm();
  }

  const Dynamics& dynamics_;
  Eigen::Vector3d catch_point_;
  Vector3<T> catch_point_t_;
  SimulationOptions options_;
  FlightRunOptions run_options_;
  FlightRun<T, N> run_;
  internal::EventWatcher events_;
  bool return_found_ = false;
  double peak_distance_ = 0.0;  // the largest local maximum of |P - C| so far [m]
  State event_state_;           // the state at the last located return or landing, corrected
  double event_time_ = -1.0;
  DenseSegment<double, N> scalar_segment_;  // scratch for T != double
  long next_sample_ = 1;                    // index k of the next output time k * output_interval
  std::size_t next_state_time_ = 0;         // index of the next of run_options_.state_times
};

}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_FLIGHT_INTEGRATOR_H_
