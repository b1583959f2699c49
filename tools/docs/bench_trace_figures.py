#!/usr/bin/env python3
"""Formats the bench-trace table docs/baking.md quotes, from `specula bench-trace --json` outputs.
Used by a generated block (tools/docs-figures.sh); every number it prints is read from its input
files, none is typed here.

    bench_trace_figures.py throughput LABEL=JSON ...   the throughput table of "Performance"
    bench_trace_figures.py costs LABEL=JSON ...        the BVH build, rebuild and update costs

throughput: one row per run: Mrays/s raw, raw packets, bake and one-shot bake on 1 / 2 threads, bake against
raw, bake against raw packets, the wall-clock 2-thread / 1-thread scaling of raw, bake and one-shot
(which falls short where the code or the machine does not scale), the goals as bench-trace judged
them, and the load average it measured under.
"""
import json
import sys


def pair(j, key, digits=3):
    def f(x):
        return f"{x:.{digits}g}"
    return f"{f(j[key + '_1t'])} / {f(j[key + '_2t'])}"


def costs(runs):
    print("| scene | triangles / instances | first build (with textures, environment) | rebuild | update |")
    print("| --- | --- | --- | --- | --- |")
    for item in runs:
        label, _, path = item.partition("=")
        j = json.load(open(path))
        moved = j["update_moved_instances"]
        what = "nothing moved" if moved == 0 else f"{moved} object{'s' if moved != 1 else ''} moved"
        if j["update_rebuilt"]:
            what += ", rebuilt"
        print(f"| {label} | {j['triangles']:,} / {j['instances']} | {j['build_ms']:.3g} ms | {j['rebuild_ms']:.2g} ms "
              f"| {j['update_ms']:.2g} ms ({what}) |")


def throughput(runs):
    print("| scene (rays from) | raw 1t / 2t | raw packets 1t / 2t | bake 1t / 2t | one-shot bake 1t / 2t "
          "| **bake/raw** 1t / 2t | bake/raw packets 1t | scaling 1 → 2 threads: raw, bake, one-shot "
          "| goals met: bake ≥ 0.8 raw, bake scaling ≥ 1.7 | load average |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for item in runs:
        label, _, path = item.partition("=")
        j = json.load(open(path))
        yes = {True: "yes", False: "no"}
        hit = f"{j['hit_fraction_1t']:.0%} hit"
        # "scene (rays from)" gets the hit fraction inside its parentheses.
        label = f"{label[:-1]}, {hit})" if label.endswith(")") else f"{label} ({hit})"
        print(f"| {label} | {pair(j, 'raw_mrays')} | {pair(j, 'raw_packet_mrays')} "
              f"| {pair(j, 'bake_mrays')} | {pair(j, 'bake_oneshot_mrays')} | **{pair(j, 'bake_over_raw', 2)}** "
              f"| {j['bake_over_raw_packet_1t']:.2f} "
              f"| {j['raw_scaling_1_to_2t']:.2f}, {j['bake_scaling_1_to_2t']:.2f}, {j['bake_oneshot_scaling_1_to_2t']:.2f} "
              f"| {yes[j['goal_bake_ge_80pct_raw']]}, {yes[j['goal_scaling_ge_1_7']]} "
              f"| {j.get('load_average_1min', float('nan')):.1f} |")
    print()
    print("trace_cube_ms (one shaded 6×128² cube, all threads) against raster_cube_ms (six culled face passes on lavapipe):")
    print()
    for item in runs:
        label, _, path = item.partition("=")
        j = json.load(open(path))
        print(f"- {label}: traced {j['trace_cube_ms']:.1f} ms, rasterized {j['raster_cube_ms']:.1f} ms")


if __name__ == "__main__":
    kinds = {"throughput": throughput, "costs": costs}
    if len(sys.argv) < 3 or sys.argv[1] not in kinds:
        sys.exit(__doc__)
    kinds[sys.argv[1]](sys.argv[2:])
