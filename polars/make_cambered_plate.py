#!/usr/bin/env python3
"""Writes polars/cambered_plate.csv, the shipped cambered-section polar (docs/validation.md §2).

The table is constructed, not measured; its provenance:
- attached flow, -6 deg < alpha < 10 deg: the linear fit of the Azuma-based boomerang codes,
  C_L = 0.35 + 5.9 alpha [rad], with a quadratic drag polar C_D = 0.02 + 0.06 (C_L - 0.35)^2
  (cambered plates at Reynolds numbers near 1e5: C_D,min about 0.02, C_D about 0.08 at C_L 1);
- separated flow and reversed flow: a flat plate's normal force C_N = 1.98 sin(alpha)
  (Hoerner's flat-plate figures), resolved into C_L = C_N cos(alpha), C_D = 0.02 + C_N sin(alpha);
  in reversed flow the camber works the wrong way round, which lowers C_L by 0.1 near 180 deg;
- the two are blended by a cubic smoothstep over 8 deg past stall (10 deg and -6 deg), so the
  table is continuous with continuous slopes;
- C_M about the quarter chord: -0.08 while attached (a cambered section's nose-down moment),
  going to the flat plate's -0.5 C_N (centre of pressure at mid-chord) when separated.
Run it again after changing a figure: python3 polars/make_cambered_plate.py
"""
import math
import pathlib

def smoothstep(t):
    t = min(max(t, 0.0), 1.0)
    return t * t * (3 - 2 * t)

def row(alpha_deg):
    a = math.radians(alpha_deg)
    cn = 1.98 * math.sin(a)
    plate_cl = cn * math.cos(a)
    plate_cd = 0.02 + cn * math.sin(a)
    plate_cm = -0.5 * cn * 0.5  # lever of a quarter chord from the quarter chord to mid-chord
    # camber reversed: less lift near +-180 deg, fading out by +-120 deg
    reversed_weight = smoothstep((abs(alpha_deg) - 120.0) / 60.0)
    plate_cl -= 0.1 * reversed_weight
    att_cl = 0.35 + 5.9 * a
    att_cd = 0.02 + 0.06 * (att_cl - 0.35) ** 2
    att_cm = -0.08
    if alpha_deg >= 0:
        w = 1.0 - smoothstep((alpha_deg - 10.0) / 8.0)
    else:
        w = 1.0 - smoothstep((-alpha_deg - 6.0) / 8.0)
    cl = w * att_cl + (1 - w) * plate_cl
    cd = w * att_cd + (1 - w) * plate_cd
    cm = w * att_cm + (1 - w) * plate_cm
    return cl, cd, cm

def main():
    out = pathlib.Path(__file__).with_name("cambered_plate.csv")
    lines = [
        "# Cambered-plate boomerang section over +-180 deg: constructed, see",
        "# polars/make_cambered_plate.py and docs/validation.md for the provenance.",
        "# C_L(0) 0.35, dC_L/dalpha 5.9 per rad, C_D 0.02 near zero lift (the Azuma-based codes'",
        "# figures); flat-plate normal force past stall and in reversed flow.",
        "alpha_deg, cl, cd, cm",
    ]
    for alpha_deg in range(-180, 181, 2):
        cl, cd, cm = row(float(alpha_deg))
        if abs(alpha_deg) == 180:  # the same angle: make the two rows agree exactly
            cl, cd, cm = row(180.0)
        lines.append(f"{alpha_deg}, {cl:.5f}, {cd:.5f}, {cm:.5f}")
    out.write_text("\n".join(lines) + "\n")

if __name__ == "__main__":
    main()
