// The arms' tip losses as a lifting-line correction (docs/physics.md §11.1). Strip theory gives
// every section the lift of an infinite wing; a wing of finite span sheds tip vortices whose
// downwash lowers its angle of attack. Prandtl's lifting-line theory gives, for the elliptic
// loading that tapered arms approach, a downwash that is the same all along the span, so every
// section keeps the share
//   kappa = 1 / (1 + a0 / (pi A)) = A / (A + 2)   (section slope a0 = 2 pi)
// of its strip-theory lift. A is the arm's aspect ratio as half of a wing of span 2 L, the other
// arm(s) continuing it through the elbow, where the arms are joined and shed no vortex: there is
// no root loss. The factor multiplies the section lift at every angle of attack, so that the
// loads stay continuous.
#ifndef BOOMERANG_AERO_TIP_LOSS_H_
#define BOOMERANG_AERO_TIP_LOSS_H_

namespace boomerang {

// Lifting-line theory's share of the strip-theory lift for a wing of aspect ratio A > 0:
// A / (A + 2); 0 as A -> 0, 1 as A -> infinity.
double LiftingLineLiftFraction(double aspect_ratio);

// kappa for an arm of length L and mean chord c: LiftingLineLiftFraction(2 L / c).
// Preconditions: both positive and finite (throws std::invalid_argument otherwise).
double ArmLiftFraction(double arm_length, double mean_chord);

}  // namespace boomerang

#endif  // BOOMERANG_AERO_TIP_LOSS_H_
