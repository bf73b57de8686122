#!/usr/bin/env python3
"""Runs d3d8-bench and the OpenGL reference (glref, on Mesa's llvmpipe) in
alternation and prints the markdown tables of docs/PERFORMANCE.md.

The issue's rule: compare only within one run, alternating the two programs,
three rounds, medians, at 1024x768 and 640x480, with 1 and 2 threads. Each
round runs, per size and thread count, glref then d3d8-bench, so that a change
in the machine's load hits both alike. The table gives, per scene, the median
of the per-round medians and the ratio llvmpipe / d3d8cpu (above 1: d3d8cpu is
faster).

    bench/compare_with_glref.py --d3d8 build/bench/d3d8-bench/d3d8-bench \\
        --glref build-glref/glref [--rounds 3] [--sizes 1024x768,640x480] \\
        [--threads 1,2] [--scenes fill,blend,...] [--json runs.jsonl]
        [--frames N --min-time S]   (quick trial runs only)
"""
import argparse
import json
import statistics
import subprocess
import sys


def run(program, scene, width, height, threads, timing):
    command = [program, "--scene", scene, "--width", str(width),
               "--height", str(height), "--threads", str(threads)] + timing
    output = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    results = {}
    for line in output.splitlines():
        line = line.strip()
        if line.startswith("{"):
            record = json.loads(line)
            results[record["scene"]] = record
    return results


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--d3d8", required=True, help="path of d3d8-bench")
    parser.add_argument("--glref", required=True, help="path of glref")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--sizes", default="1024x768,640x480")
    parser.add_argument("--threads", default="1,2")
    parser.add_argument("--scenes", default="all",
                        help="comma-separated scene names, or all")
    parser.add_argument("--json", help="also write every record to this file")
    parser.add_argument("--frames", help="passed on (default: the programs' own)")
    parser.add_argument("--min-time", help="passed on, seconds (default: the programs' own)")
    args = parser.parse_args()

    sizes = [tuple(int(v) for v in s.split("x")) for s in args.sizes.split(",")]
    thread_counts = [int(t) for t in args.threads.split(",")]
    scene_args = args.scenes.split(",")
    timing = []
    if args.frames:
        timing += ["--frames", args.frames]
    if args.min_time:
        timing += ["--min-time", args.min_time]

    # samples[(renderer, width, height, threads, scene)] = [median_ms per round]
    samples = {}
    records = []
    order = []
    for round_index in range(args.rounds):
        for width, height in sizes:
            for threads in thread_counts:
                for renderer, program in (("llvmpipe", args.glref), ("d3d8cpu", args.d3d8)):
                    for scene in scene_args:
                        results = run(program, scene, width, height, threads, timing)
                        for name, record in results.items():
                            record["renderer_name"] = renderer
                            record["round"] = round_index
                            records.append(record)
                            if name not in order:
                                order.append(name)
                            if "median_ms" in record and "skipped" not in record:
                                key = (renderer, width, height, threads, name)
                                samples.setdefault(key, []).append(record)
                print(f"round {round_index + 1}: {width}x{height}, {threads} thread(s) done",
                      file=sys.stderr)

    if args.json:
        with open(args.json, "w") as out:
            for record in records:
                out.write(json.dumps(record) + "\n")

    def median_of(key, field="median_ms"):
        values = [r[field] for r in samples.get(key, []) if field in r]
        return statistics.median(values) if values else None

    for width, height in sizes:
        print(f"\n{width}x{height}, median frame time in ms (ratio = llvmpipe / d3d8cpu):\n")
        header = "| scene |"
        rule = "|---|"
        for threads in thread_counts:
            header += f" d3d8cpu {threads}T | llvmpipe {threads}T | ratio {threads}T |"
            rule += "---:|---:|---:|"
        print(header)
        print(rule)
        for scene in order:
            row = f"| `{scene}` |"
            for threads in thread_counts:
                ours = median_of(("d3d8cpu", width, height, threads, scene))
                theirs = median_of(("llvmpipe", width, height, threads, scene))
                row += f" {ours:.2f} |" if ours is not None else " skipped |"
                row += f" {theirs:.2f} |" if theirs is not None else " – |"
                row += f" {theirs / ours:.2f} |" if ours and theirs else " – |"
            print(row)
        extras = [(scene, threads, median_of(("d3d8cpu", width, height, threads, scene), "api_us_per_draw"))
                  for scene in order for threads in thread_counts]
        extras = [e for e in extras if e[2] is not None]
        if extras:
            print("\nAPI-thread time per draw call (d3d8cpu, median of rounds, µs): " +
                  ", ".join(f"`{s}` {t}T {v:.2f}" for s, t, v in extras))


if __name__ == "__main__":
    main()
