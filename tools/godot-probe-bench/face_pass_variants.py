#!/usr/bin/env python3
"""Where Specula's probe face pass spends its time (docs/probes.md, "Against Godot"): the 512
cube of scenes/probe-spheres.json, its reader made a mirror (roughness 0: no prefiltered level,
the pyramid only), rendered by `specula profile` with one thing varied at a time. Shader edits
are copies of shaders/ with one edit to forward/lit.frag's probe pass (LINEAR_OUTPUT), read
through $SPECULA_SHADER_DIR; the others are profile options. Prints a Markdown table of the
median face pass (GPU timestamps, frames 1..N) and the other probe passes, with the load average.

    SPECULA=build/release/specula python3 tools/godot-probe-bench/face_pass_variants.py [--frames 3]
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# (label, edits of lit.frag as (old, new) pairs, extra profile options)
PROBE_ONLY = "void main() {\n#ifdef LINEAR_OUTPUT\n"
VARIANTS = [
    ("the lit shader as it is (RGBA16F colour, D32 depth, clear, per-face culling, full detail, shader variants)", [], []),
    ("shader variants off (`--shader-variants off`: one uber-shader reading the material's features and the light count)",
     [], ["--shader-variants", "off"]),
    ("without the lights' loop (2 point lights)",
     [("for (int i = 0; i < light_count; ++i) direct +=", "for (int i = 0; i < 0; ++i) direct +=")], []),
    ("without the base-colour texture",
     [("  if (has_feature(FEATURE_BASE_TEXTURE, material.flags.x != 0.0)) {\n#ifdef BATCHED", "  if (false) {\n#ifdef BATCHED")],
     []),
    ("a trivial shader: the material's base colour, nothing else (same targets, depth, clears, draws)",
     [("void main() {\n", PROBE_ONLY + "  color = vec4(material.base_color.rgb, 1.0);\n  return;\n#endif\n")], []),
    ("per-face culling off (every item in range to every face)", [], ["--probe-culling", "off"]),
    ("levels of detail on (`--probe-lod on`)", [], ["--probe-lod", "on"]),
]


def run(specula, scene, shaders, options, frames):
    env = dict(os.environ)
    if shaders:
        env["SPECULA_SHADER_DIR"] = shaders
    detail = [] if "--probe-lod" in options else ["--probe-lod", "off"]  # full detail unless varied
    out = subprocess.run([specula, "profile", scene, "--frames", str(frames + 1), "--width", "64", "--height", "36",
                          *detail, *options, "--json"], env=env, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"error: specula profile failed: {out.stderr.strip().splitlines()[-1:]}")
    d = json.loads(out.stdout)
    faces, other = [], {}
    for f in d["frames"][1:]:
        for p in f["passes"]:
            if " face " in p["label"]:
                faces.append(p["gpu_time_ms"])
            elif p["label"] != "forward main":
                key = p["label"].split(" probe")[0]
                other[key] = other.get(key, 0.0) + p["gpu_time_ms"] / (len(d["frames"]) - 1)
    return statistics.median(faces), other


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--frames", type=int, default=3)
    a = p.parse_args()
    specula = os.environ.get("SPECULA", os.path.join(ROOT, "build", "release", "specula"))
    with tempfile.TemporaryDirectory() as work:
        with open(os.path.join(ROOT, "scenes", "probe-spheres.json")) as f:
            text = f.read().replace('"roughness": 0.5', '"roughness": 0').replace('"assets/', f'"{ROOT}/scenes/assets/')
        scene = os.path.join(work, "mirror.json")
        with open(scene, "w") as f:
            f.write(text)
        rows = []
        for n, (label, edits, options) in enumerate(VARIANTS):
            shaders = None
            if edits:
                shaders = os.path.join(work, f"shaders{n}")
                shutil.copytree(os.path.join(ROOT, "shaders"), shaders)
                path = os.path.join(shaders, "forward", "lit.frag")
                with open(path) as f:
                    source = f.read()
                for old, new in edits:
                    if old not in source:
                        sys.exit(f"error: {path}: the variant '{label}' finds no '{old.splitlines()[0]}' to edit")
                    source = source.replace(old, new, 1)
                with open(path, "w") as f:
                    f.write(source)
            print(f"face_pass_variants: {label}", file=sys.stderr)
            rows.append((label, *run(specula, scene, shaders, options, a.frames)))
    full = rows[0][1]
    print(f"Load average {os.getloadavg()[0]:.2f} after the runs; {a.frames} frames each, medians.")
    print()
    print("| face pass | ms per face | of the lit shader's |")
    print("|---|---|---|")
    for label, face, _ in rows:
        print(f"| {label} | {face:.1f} | {face / full:.2f} |")
    print()
    other = rows[0][2]
    print("Its other passes per update (the lit shader's run): " +
          ", ".join(f"{k} {v:.1f} ms" for k, v in sorted(other.items())) + ".")


if __name__ == "__main__":
    main()
