#!/usr/bin/env python3
"""Formats the bench-trace table docs/baking.md quotes, from `specula bench-trace --json` outputs.
Used by a generated block (tools/docs-figures.sh); every number it prints is read from its input
files, none is typed here.

    bench_trace_figures.py throughput LABEL=JSON ...   the throughput table of "Performance"
    bench_trace_figures.py costs LABEL=JSON ...        the BVH build, rebuild and update costs
    bench_trace_figures.py packets LABEL=JSON=GOAL ... packet shading against ray by ray, and bake/raw packets against GOAL
    bench_trace_figures.py profile LABEL=REPORT ...    where a bake's time goes, by stage, one column per
                                                       `perf report --no-children --stdio --sort dso,sym` output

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


def packets(runs):
    print("| scene (rays from) | raw packets 1t | bake, ray by ray 1t | bake, packets 1t | packet shading speedup "
          "| bake/raw packets: ray by ray → packets | goal | met | by CPU time: speedup, bake/raw packets | load average |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for item in runs:
        label, path, goal = item.split("=")
        j = json.load(open(path))
        ratio = j["bake_over_raw_packet_1t"]
        print(f"| {label} | {j['raw_packet_mrays_1t']:.3g} | {j['bake_ray_by_ray_mrays_1t']:.3g} | {j['bake_mrays_1t']:.3g} "
              f"| {j['packet_shading_speedup_1t']:.2f}× | {j['bake_ray_by_ray_over_raw_packet_1t']:.2f} → **{ratio:.2f}** "
              f"| ≥ {goal} | {'yes' if ratio >= float(goal) else 'no'} "
              f"| {j['packet_shading_speedup_cpu_1t']:.2f}×, {j['bake_ray_by_ray_over_raw_packet_cpu_1t']:.2f} → "
              f"{j['bake_over_raw_packet_cpu_1t']:.2f} | {j.get('load_average_1min', float('nan')):.1f} |")


# Stages of a bake, by the functions (perf symbols) that do them; the first match counts.
STAGES = [
    ("traversal (Embree, filling its packets)", ["intersect_packets", "rtcIntersect", "TraceScene::intersect"]),
    ("shading: lights and BRDF (shade_surface, or packet_shading)", ["shade_surface_packet", "shade_packet",
                                                                     "SurfacePacket::", "shade_surface",
                                                                     "light_contribution"]),
    ("resolve: texture footprint and sampling", ["plane_barycentrics", "sample_level", "raytrace::(anonymous namespace)::texel",
                                                 "sample_texture", "raytrace::(anonymous namespace)::wrap",
                                                 "sample_at", "texture_lod", "log2f", "sample_material",
                                                 "sample_block", "bilinear_", "texture_lanes", "footprint_block"]),
    ("resolve: hit geometry (position, normal, culling, triangle setup)", ["first_visible", "surface_geometry",
                                                                         "shading_normal_at", "triangle_setup",
                                                                         "make_triangle_plane", "corner_uvs",
                                                                         "TriangleCache",
                                                                         # with what its inlined texture steps do
                                                                         "resolve_lanes", "resolve_triangle_lanes"]),
    ("mirror reflections", ["Tracer::reflection", "reflect_footprint", "with_reflection", "sample_glossy"]),
    ("sky lookups", ["EnvironmentRadiance::operator()"]),
    # memmove: a sky-only tile's rows of the cached sky, copied into the map.
    ("per-packet bookkeeping (tiles, footprints, lanes)", ["bake_probe_into", "radiance_packet", "radiance_after",
                                                           "trace_from", "store_rgb", "BakeRays::", "__memmove"]),
]


def stage_shares(path):
    """Shares of a perf report's samples per stage, and the share outside the bake."""
    import re
    shares = {name: 0.0 for name, _ in STAGES}
    outside = 0.0
    for line in open(path):
        m = re.match(r"^\s+([\d.]+)%\s+(\S+)\s+\[.\]\s+(.*)$", line)
        if not m:
            continue
        share, dso, symbol = float(m.group(1)), m.group(2), m.group(3)
        stage = STAGES[0][0] if dso.startswith("libembree") else None
        if stage is None and ("specula::raytrace" in symbol or "log2f" in symbol or "__memmove" in symbol):
            stage = next((name for name, keys in STAGES if any(k in symbol for k in keys)), None)
        if stage is None:
            outside += share
        else:
            shares[stage] += share
    return shares, outside


def profile(runs):
    columns = []
    for item in runs:
        label, _, path = item.partition("=")
        columns.append((label, *stage_shares(path)))
    print("| stage | " + " | ".join(label for label, _, _ in columns) + " |")
    print("| --- |" + " --- |" * len(columns))
    for name, _ in STAGES:
        print(f"| {name} | " + " | ".join(f"{shares[name] / sum(shares.values()):.0%}" for _, shares, _ in columns) + " |")
    print()
    print("(Shares of the samples in the bake's own code and Embree; the rest of each profile, "
          + ", ".join(f"{outside:.0f}% in {label}" for label, _, outside in columns)
          + ", is start-up: loading the scene, building the BVHs and the rays.)")


if __name__ == "__main__":
    kinds = {"throughput": throughput, "costs": costs, "packets": packets, "profile": profile}
    if len(sys.argv) < 3 or sys.argv[1] not in kinds:
        sys.exit(__doc__)
    kinds[sys.argv[1]](sys.argv[2:])
