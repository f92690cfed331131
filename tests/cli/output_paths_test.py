#!/usr/bin/env python3
"""Every `morgana` command that plots, run with output paths that a shell would split or execute.

output_paths_test.py --build-morgana EXE --installed-morgana EXE --work-dir DIR

Each command writes under one folder whose name holds spaces, both quotes, `;`, `$(...)`, backticks and a leading
`-`, given relative to the working directory as `--out=NAME/...`. Passes when every command exits 0, every file
lands where asked (CSV with its header, PNG), and the working directory holds nothing else: a command injected
through a shell would create a canary file there. The installed executable runs the reports (it finds its plot
script in the install prefix); the build tree's runs `refraction plot`, and a bad interpreter gives a clear error.
"""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys

HOSTILE = "-out dir 'single' \"double\" ;touch canary_semicolon; $(touch canary_subst) `touch canary_backtick`"

REPORT_FILES = {
    "sky": {"sky_texture_resolution.csv": "setting,error,ms", "sky_texture_resolution.png": None},
    "refraction": {
        "refraction_error_vs_time.csv": "profile,tolerance,fine_step_arcmin,samples_per_band,build_ms,"
                                        "max_sample_error_arcmin,max_lookup_error_arcmin,lookup_tolerance_arcmin,"
                                        "bennett_switch_deg",
        "refraction_error_vs_time.png": None},
    "ocean": {
        "ocean_fft_size.csv": "setting,error,ms,hs_m,hs_error,mean_square_slope,mss_error",
        "ocean_cascades.csv": "setting,error,ms,hs_m,hs_error,mean_square_slope,mss_error",
        "ocean_fft_size.png": None, "ocean_cascades.png": None, "ocean_error_vs_ms.png": None},
    "frame": {
        "frame_resolution.csv": "setting,error,ms", "frame_resolution.png": None,
        "ocean_grid_resolution.csv": "setting,error,ms", "ocean_grid_resolution.png": None},
    "quality": {
        "quality.csv": "preset,error,ms", "quality.png": None, "quality_scenes.csv": "scene,preset,error,ms",
        "quality_flicker.csv": "preset,band,flicker,flicker_over_reference"},
}
REPORT_FILES["all"] = {k: v for files in REPORT_FILES.values() for k, v in files.items()}
PLOT_NAME = "curve 'x' $(touch canary_plot);"
PLOT_FILES = {PLOT_NAME + ".png": None, PLOT_NAME + ".csv": "apparent_deg,true_deg,refraction_arcmin,status,airmass",
              PLOT_NAME + ".marks.csv": "x,y,label"}

failures = []


def check(ok, message):
    if not ok:
        failures.append(message)
        print("FAIL:", message, flush=True)


def run(cwd, argv, env=None):
    print("run:", argv, flush=True)
    return subprocess.run(argv, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def check_files(folder, expected):
    for name, header in expected.items():
        path = folder / name
        if not path.is_file():
            check(False, f"{path} was not written")
        elif header is None:
            check(path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 1000, f"{path}: not a PNG")
        else:
            lines = path.read_text().splitlines()
            check(len(lines) >= 2 and lines[0] == header, f"{path}: header {lines[:1]} (expected {header}) or no rows")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-morgana", required=True)
    p.add_argument("--installed-morgana", required=True)
    p.add_argument("--work-dir", required=True, type=pathlib.Path)
    a = p.parse_args()
    cwd = a.work_dir / "run"
    shutil.rmtree(cwd, ignore_errors=True)
    cwd.mkdir(parents=True)
    root = pathlib.Path(HOSTILE)  # relative to cwd: a leading '-'
    expected = set()

    for report, files in REPORT_FILES.items():
        result = run(cwd, [a.installed_morgana, "report", report, "--quick", f"--out={root / report}"])
        check(result.returncode == 0, f"report {report}: exit {result.returncode}\n{result.stdout}")
        check_files(cwd / root / report, files)
        expected |= {root / report / name for name in files}

    plot_dir = root / "plot"
    (cwd / plot_dir).mkdir(parents=True)
    result = run(cwd, [a.build_morgana, "refraction", "plot", "--profile", "thesis-inferior",
                       f"--out={plot_dir / (PLOT_NAME + '.png')}"])
    check(result.returncode == 0, f"refraction plot: exit {result.returncode}\n{result.stdout}")
    check_files(cwd / plot_dir, PLOT_FILES)
    expected |= {plot_dir / name for name in PLOT_FILES}

    # What the working directory holds: exactly the files asked for (no canary, nothing written elsewhere).
    found = {f.relative_to(cwd) for f in cwd.rglob("*") if not f.is_dir()}
    check(found == expected, f"unexpected files: {sorted(map(str, found - expected))}, "
                             f"missing: {sorted(map(str, expected - found))}")

    # A bad interpreter: exit code 1 and a message naming it and what happened.
    for python, says in (("/nonexistent/python3", "cannot start /nonexistent/python3"), ("false", "exit status 1")):
        env = dict(os.environ, MORGANA_PYTHON=python)
        result = run(cwd, [a.build_morgana, "refraction", "plot", f"--out={plot_dir / 'bad.png'}"], env)
        check(result.returncode == 1 and says in result.stdout and "bad.png" in result.stdout,
              f"MORGANA_PYTHON={python}: exit {result.returncode}, expected 1 and '{says}':\n{result.stdout}")

    print("\n".join(failures) if failures else "all output paths held", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
