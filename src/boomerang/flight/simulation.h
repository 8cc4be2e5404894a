// The simulator's entry points for double precision: a problem in, a flight out.
#ifndef BOOMERANG_FLIGHT_SIMULATION_H_
#define BOOMERANG_FLIGHT_SIMULATION_H_

#include <string>

#include "boomerang/flight/flight_result.h"
#include "boomerang/flight/flight_run_options.h"
#include "boomerang/model/problem.h"

namespace boomerang {

// A principal moment of inertia below mass * (this * tip radius)^2 is no body of that size (a
// thin stick's smallest is about its width / sqrt(12), some 5 % of its half-length).
inline constexpr double kMinGyrationFraction = 1e-3;

// Whether a valid shape (Planform::IsValid) is a body that can fly at all: its mass over its
// area at least kMinArealDensity (problem.h), and its smallest principal moment of inertia at least
// mass * (kMinGyrationFraction * tip radius)^2. Values in range but absurd together (a boomerang
// of 1e-300 kg) would otherwise diverge at t = 0. false with why, naming the keys.
bool CanFly(const BoomerangShape& shape, std::string* error);

// Why a problem cannot be simulated (non-finite or out-of-domain values, a shape that is not a
// boomerang or cannot fly (CanFly), integrator settings that cannot run). The problem-file reader
// checks the files' stricter ranges; this is the library's own precondition.
bool IsValid(const Problem& problem, std::string* error);

// The most samples one flight may record (FlightRunOptions::record_samples): 144 bytes each, so
// about 150 MB, and a CSV of about 300 MB. A flight that records nothing has no such bound.
inline constexpr double kMaxRecordedSamples = 1e6;

// The samples a flight of these settings records at most with record_samples:
// max_time / output_interval + 2 (the release, every output_interval, the last state).
double RecordedSampleBound(const SimulationOptions& settings);

// Whether a flight of these settings may record its samples; false with why (naming
// simulation.max_time and simulation.output_interval) when it would keep more than
// kMaxRecordedSamples.
bool CanRecordSamples(const SimulationOptions& settings, std::string* error);

// Flies problem.throw_parameters. Precondition: IsValid(problem), and CanRecordSamples when
// run_options.record_samples; throws std::invalid_argument with the reason otherwise. Every flight
// that starts ends with a FlightEndReason: a throw that does not come back, hits the ground at once
// or cannot be integrated is a result, not an error.
FlightResult Simulate(const Problem& problem, const FlightRunOptions& run_options = {});

}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_SIMULATION_H_
