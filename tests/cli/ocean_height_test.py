#!/usr/bin/env python3
"""`morgana ocean height`: its JSON keys, the CPU query against the scene's GPU field, and bad input.

ocean_height_test.py --morgana EXE

Passes when `ocean height --scene storm --x .. --y .. --t .. --compare-gpu` prints height_m, normal (unit),
velocity, gpu_height_m, abs_diff_m < 1e-3 and query_us, the height is that of a stormy sea (not 0), and a time out
of range exits with code 2 naming the parameter.
"""
import argparse
import json
import math
import subprocess
import sys

parser = argparse.ArgumentParser()
parser.add_argument("--morgana", required=True)
args = parser.parse_args()
failures = []


def check(ok, message):
    if not ok:
        failures.append(message)
        print("FAIL:", message, flush=True)


def run(*argv):
    print("run:", [args.morgana, *argv], flush=True)
    return subprocess.run([args.morgana, *argv], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


result = run("ocean", "height", "--scene", "storm", "--x", "-123.4", "--y", "56.7", "--t", "1000.5", "--compare-gpu")
check(result.returncode == 0, f"exit code {result.returncode}: {result.stderr}")
if result.returncode == 0:
    out = json.loads(result.stdout)
    print(json.dumps(out, indent=2))
    for key in ("height_m", "normal", "velocity", "gpu_height_m", "abs_diff_m", "query_us"):
        check(key in out, f"key {key} missing")
    check(len(out["normal"]) == 3 and abs(math.sqrt(sum(v * v for v in out["normal"])) - 1) < 1e-9,
          f"normal {out['normal']} is not a unit vector")
    check(out["normal"][2] > 0, "the normal points up")
    check(len(out["velocity"]) == 3 and all(math.isfinite(v) for v in out["velocity"]), "velocity is 3 numbers")
    check(abs(out["height_m"]) > 1e-3, f"a storm's sea is not flat: height {out['height_m']}")
    check(out["abs_diff_m"] < 1e-3, f"abs_diff_m {out['abs_diff_m']} >= 1 mm")
    check(abs(abs(out["gpu_height_m"] - out["height_m"]) - out["abs_diff_m"]) < 1e-12, "abs_diff_m is |cpu - gpu|")
    check(out["query_us"] > 0, "query_us is a time")

bad = run("ocean", "height", "--x", "0", "--y", "0", "--t", "5e9")
check(bad.returncode == 2, f"t = 5e9 s: exit code {bad.returncode}, want 2")
check("t (s)" in bad.stderr, f"t = 5e9 s: the error names t: {bad.stderr.strip()}")

if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("ok")
