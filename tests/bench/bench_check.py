#!/usr/bin/env python3
"""make bench-check: runs genu-bench, computes each ratio of tests/bench/targets.json from its JSON
output (a figure over a baseline of the same run, or over a budget) and prints it against its target.

Exit status: 0 every target met; 1 a target MISSED (named); 2 a benchmark or counter missing or
failed, an unknown benchmark in the targets, a bad targets file, or genu-bench failing (named).
Not part of `make test`: the machines are noisy. docs/performance.md says what each ratio means.

  tests/bench/bench_check.py [--bench PATH] [--targets FILE] [--filter REGEX] [--repetitions N]
                             [--json FILE | --save FILE] [-- genu-bench options...]
"""

import argparse
import datetime
import json
import os
import platform
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TIME_FIELDS = ("real_time", "cpu_time")
SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
TARGET = re.compile(r"^\s*(<=|>=|<|>)\s*([-+0-9.eE]+)\s*$")


class Missing(Exception):
    """A benchmark or counter that the targets need and the run did not give."""


def fail(message):
    print("bench-check: " + message, file=sys.stderr)
    sys.exit(2)


def load_targets(path):
    try:
        with open(path, encoding="utf-8") as f:
            ratios = json.load(f)["ratios"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(f"cannot read the targets {path}: {e}")
    names = set()
    for i, r in enumerate(ratios):
        where = f"{path}: ratio {i + 1} ({r.get('name', 'no name')})"
        for key in ("name", "figure", "baseline", "target", "why"):
            if key not in r:
                fail(f"{where}: no '{key}'")
        if r["name"] in names:
            fail(f"{where}: the name is used twice")
        names.add(r["name"])
        for side in ("figure", "baseline"):
            spec = r[side]
            if not (("benchmark" in spec and "value" in spec) or "constant" in spec):
                fail(f"{where}: {side} needs 'benchmark' and 'value', or 'constant'")
        if r["target"] is not None and not TARGET.match(r["target"]):
            fail(f"{where}: target '{r['target']}' is not '<= x' or '>= x'")
    return ratios


def needed_benchmarks(ratios):
    return sorted({r[s]["benchmark"] for r in ratios for s in ("figure", "baseline")
                   if "benchmark" in r[s]})


def list_benchmarks(bench, extra):
    try:
        out = subprocess.run([bench, "--benchmark_list_tests=true", *extra], check=True,
                             capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        fail(f"cannot list the benchmarks of {bench}: {e}")
    return set(out.split())


def run_benchmarks(bench, filter_args, repetitions, passthrough, save):
    out = save or tempfile.NamedTemporaryFile(prefix="genu-bench-", suffix=".json",
                                              delete=False).name
    command = [bench, f"--benchmark_out={out}", "--benchmark_out_format=json", *filter_args]
    if repetitions > 1:
        command += [f"--benchmark_repetitions={repetitions}",
                    "--benchmark_report_aggregates_only=true"]
    command += passthrough
    print("bench-check: " + " ".join(command), flush=True)
    status = subprocess.run(command).returncode  # the console table streams as it runs
    try:
        with open(out, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"genu-bench exited with status {status} and left no JSON output in {out}: {e}")
    finally:
        if not save:
            os.unlink(out)
    return data, status


def index_runs(data):
    """Benchmark name -> its run: the median when repeated, else the (only) iteration run."""
    runs = {}
    for b in data.get("benchmarks", []):
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                runs[name] = b
        else:
            runs.setdefault(name, b)
    return runs


def failed(run):
    """Skipped with an error (SkipWithError). ('skipped' is a counter of BareSleepLoop's.)"""
    return bool(run.get("error_occurred"))


def value_of(spec, runs):
    """(value, unit) of a figure or baseline; times in seconds."""
    if "constant" in spec:
        return float(spec["constant"]), spec.get("unit", "")
    run = runs.get(spec["benchmark"])
    if run is None:
        raise Missing(f"benchmark {spec['benchmark']} did not run")
    if failed(run):
        raise Missing(f"benchmark {spec['benchmark']} failed: "
                      + run.get("error_message", ""))
    field = spec["value"]
    if field in TIME_FIELDS:
        return float(run[field]) * SECONDS[run.get("time_unit", "ns")], "s"
    if field not in run:
        raise Missing(f"benchmark {spec['benchmark']} has no counter {field}")
    unit = spec.get("unit", "")
    if unit in SECONDS:  # a counter of time: shown as the times are
        return float(run[field]) * SECONDS[unit], "s"
    return float(run[field]), unit


def show(value, unit):
    if unit == "s":
        for name, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
            if abs(value) >= scale:
                return f"{value / scale:.3g} {name}"
        return f"{value / 1e-9:.3g} ns"
    for suffix, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if abs(value) >= scale:
            text = f"{value / scale:.4g}{suffix}"
            break
    else:
        text = f"{value:.4g}"
    return f"{text} {unit}" if unit else text


def meets(ratio, target):
    op, bound = TARGET.match(target).groups()
    bound = float(bound)
    return {"<=": ratio <= bound, ">=": ratio >= bound, "<": ratio < bound, ">": ratio > bound}[op]


def machine():
    model, memory = "unknown CPU", "unknown memory"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            model = next((line.split(":", 1)[1].strip() for line in f
                          if line.startswith("model name")), model)
        with open("/proc/meminfo", encoding="utf-8") as f:
            kib = next(int(line.split()[1]) for line in f if line.startswith("MemTotal"))
            memory = f"{kib / 1024 / 1024:.1f} GiB"
    except (OSError, StopIteration, ValueError):
        pass
    load = "/".join(f"{x:.2f}" for x in os.getloadavg())
    return (f"{platform.node()}: {os.cpu_count()} CPUs ({model}), {memory}, "
            f"kernel {platform.release()}, load average {load}")


def table(rows):
    header = ("name", "figure", "baseline", "ratio", "target", "ok/MISSED")
    widths = [max(len(str(r[i])) for r in (header, *rows)) for i in range(len(header))]
    line = lambda r: "| " + " | ".join(str(c).ljust(w) for c, w in zip(r, widths)) + " |"
    print(line(header))
    print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
    for r in rows:
        print(line(r))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bench", default=os.path.join(ROOT, "build/tests/bench/genu-bench"))
    parser.add_argument("--targets", default=os.path.join(HERE, "targets.json"))
    parser.add_argument("--filter", help="only these benchmarks (--benchmark_filter); ratios "
                        "whose benchmarks are left out are counted as not run")
    parser.add_argument("--repetitions", type=int, default=1,
                        help="repeat each benchmark and use the medians")
    parser.add_argument("--json", help="check this genu-bench JSON output instead of running")
    parser.add_argument("--save", help="keep genu-bench's JSON output in this file")
    parser.add_argument("passthrough", nargs="*", help="after --: more genu-bench options")
    args = parser.parse_args()

    ratios = load_targets(args.targets)
    needed = needed_benchmarks(ratios)
    print(f"bench-check: {datetime.datetime.now().astimezone():%Y-%m-%d %H:%M:%S %Z} on {machine()}")
    status = 0
    selected = set(needed)
    if args.json:
        try:
            with open(args.json, encoding="utf-8") as f:
                data = json.load(f)
        except (OSError, ValueError) as e:
            fail(f"cannot read genu-bench's JSON output {args.json}: {e}")
        if args.filter:
            selected = {b for b in needed if re.search(args.filter, b)}
    else:
        unknown = [b for b in needed if b not in list_benchmarks(args.bench, [])]
        if unknown:
            fail(f"{args.targets} names benchmarks that {args.bench} does not have: "
                 + ", ".join(unknown))
        filter_args = [f"--benchmark_filter={args.filter}"] if args.filter else []
        if args.filter:
            selected = list_benchmarks(args.bench, filter_args)
        data, status = run_benchmarks(args.bench, filter_args, args.repetitions,
                                      args.passthrough, args.save)
    runs = index_runs(data)

    rows, missed, missing, skipped, unrun = [], [], [], [], []
    for r in ratios:
        benches = [r[s]["benchmark"] for s in ("figure", "baseline") if "benchmark" in r[s]]
        target = r["target"] if r["target"] is not None else "-"
        if any(b not in selected for b in benches):
            unrun.append(r["name"])  # left out by --filter: counted, not shown
            continue
        try:
            figure, figure_unit = value_of(r["figure"], runs)
            baseline, baseline_unit = value_of(r["baseline"], runs)
        except Missing as e:
            if r.get("optional") and any(b in runs and failed(runs[b]) for b in benches):
                skipped.append(r["name"])
                rows.append((r["name"], "", "", "", target, f"skipped: {e}"))
            else:
                missing.append(f"{r['name']}: {e}")
                rows.append((r["name"], "", "", "", target, f"MISSING: {e}"))
            continue
        if baseline == 0.0:
            missing.append(f"{r['name']}: the baseline is 0")
            rows.append((r["name"], show(figure, figure_unit), show(baseline, baseline_unit), "",
                         target, "MISSING: the baseline is 0"))
            continue
        ratio = figure / baseline
        if r["target"] is None:
            verdict = "info"
        elif meets(ratio, r["target"]):
            verdict = "ok"
        else:
            verdict = "MISSED"
            missed.append(f"{r['name']} ({ratio:.3g}, target {r['target']})")
        rows.append((r["name"], show(figure, figure_unit), show(baseline, baseline_unit),
                     f"{ratio:.3g}", target, verdict))

    print()
    table(rows)
    print()
    targeted = sum(1 for r in ratios if r["target"] is not None)
    met = sum(1 for row in rows if row[5] == "ok")
    print(f"bench-check: {len(ratios)} ratios, {targeted} with a target: {met} met, "
          f"{len(missed)} missed, {len(missing)} missing, {len(skipped)} skipped, "
          f"{len(unrun)} not run; {machine()}")
    for m in missed:
        print(f"bench-check: MISSED {m}")
    for m in missing:
        print(f"bench-check: MISSING {m}")
    if status != 0:
        print(f"bench-check: genu-bench exited with status {status}")
    if missing or status != 0:
        return 2
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
