#!/usr/bin/env python3
"""The error-budget table of docs/probes.md: for each budget, the method `specula render` chose
for the scene's probe, as its --json reports it. Every number printed is read from that output.

    budget_figures.py SPECULA SCENE OUT_DIR BUDGET... [--width W --height H --sizes LIST]

Writes OUT_DIR/SCENE-B.json (the scene with every probe given "quality": {"psnr_db": B} and
"mapping"/"size": "auto", asset paths made absolute) and calibrates into OUT_DIR/cache, emptied
first so that the first budget measures and the others reuse its measurements.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys


def budgeted_copy(scene, budget, out_dir):
    with open(scene) as f:
        s = json.load(f)
    base = os.path.dirname(os.path.abspath(scene))
    for kind in s.get("assets", {}).values():
        for name, path in kind.items():
            kind[name] = os.path.normpath(os.path.join(base, path))
    for e in s["entities"]:
        if "probe" in e:
            e["probe"].update({"mapping": "auto", "size": "auto", "quality": {"psnr_db": budget}})
    path = os.path.join(out_dir, f"{os.path.splitext(os.path.basename(scene))[0]}-{budget:g}.json")
    with open(path, "w") as f:
        json.dump(s, f, indent=2)
    return path


def number(v, digits, unit):
    # null is how the JSON says "not finite": an exact frame's PSNR, a time not measured.
    return f"{v:.{digits}f} {unit}" if v is not None else f"— {unit}"


def describe(r):
    if r is None:
        return "—"
    return f"{r['method']} {r['size']}{' parallax' if r['parallax'] else ''}: {number(r['psnr_db'], 1, 'dB')}, {number(r['update_ms'], 2, 'ms')}"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("specula")
    p.add_argument("scene")
    p.add_argument("out_dir")
    p.add_argument("budgets", nargs="+", type=float)
    p.add_argument("--width", default="320")
    p.add_argument("--height", default="180")
    p.add_argument("--sizes", default="32,64,128,256,512")
    a = p.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    # A fresh cache: the first budget measures, the others read its measurements.
    shutil.rmtree(os.path.join(a.out_dir, "cache"), ignore_errors=True)
    with open("/proc/loadavg") as f:
        print(f"Load average {' '.join(f.read().split()[:3])} when generated (update times are lavapipe's on the CPU).")
    print()
    print("| budget | chosen | met | runner-up | methods measured | source |")
    print("|---|---|---|---|---|---|")
    for budget in a.budgets:
        scene = budgeted_copy(a.scene, budget, a.out_dir)
        out = subprocess.run([a.specula, "render", scene, "-o", os.path.join(a.out_dir, f"frame-{budget:g}.png"),
                              "--width", a.width, "--height", a.height, "--calibration-sizes", a.sizes,
                              "--calibration-cache", os.path.join(a.out_dir, "cache"), "--json"],
                             check=True, stdout=subprocess.PIPE, text=True).stdout
        for c in json.loads(out)["probe_choices"]:
            print(f"| {c['budget_db']:g} dB | {describe(c['chosen'])} | {'yes' if c['met'] else 'no'} | "
                  f"{describe(c['runner_up'])} | {c['candidates']} | {c['source']} |")


if __name__ == "__main__":
    sys.exit(main())
