#!/usr/bin/env python3
"""`morgana sky lighting`: its JSON keys and shapes, the haze keys with a point, and its errors."""
import json
import subprocess
import sys


def run(morgana, *args):
    return subprocess.run([morgana, "sky", "lighting", *args], capture_output=True, text=True, timeout=240)


def main():
    morgana = sys.argv[1]
    failures = []

    def check(condition, what):
        if not condition:
            failures.append(what)

    plain = run(morgana, "--scene", "default")
    check(plain.returncode == 0, f"plain run failed: {plain.stderr}")
    out = json.loads(plain.stdout)
    for key in ("sun_direction", "sun_radiance", "sun_irradiance", "sky_irradiance_up"):
        check(len(out[key]) == 3 and all(isinstance(v, float) for v in out[key]), f"{key} is not 3 numbers")
    check(out["sun_visible"] is True, "the default scene's sun is visible")
    check(len(out["sky_sh9"]) == 9 and all(len(c) == 3 for c in out["sky_sh9"]), "sky_sh9 is not 9 x 3")
    check(abs(sum(v * v for v in out["sun_direction"]) - 1.0) < 1e-9, "sun_direction is not a unit vector")
    check("transmittance" not in out, "transmittance without --distance-m")

    point = run(morgana, "--scene", "default", "--distance-m", "2000", "--azimuth-deg", "270", "--elevation-deg", "0")
    check(point.returncode == 0, f"point run failed: {point.stderr}")
    haze = json.loads(point.stdout)
    check(all(0.0 < t < 1.0 for t in haze["transmittance"]), "transmittance outside (0, 1) at 2 km")
    check(all(v > 0.0 for v in haze["inscatter"][:2]), "no in-scatter at 2 km")

    bad = run(morgana, "--scene", "default", "--distance-m", "-5")
    check(bad.returncode != 0 and "--distance-m" in bad.stderr, f"negative distance: {bad.stderr}")
    lonely = run(morgana, "--scene", "default", "--azimuth-deg", "10")
    check(lonely.returncode != 0, "--azimuth-deg without --distance-m accepted")

    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
