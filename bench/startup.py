#!/usr/bin/env python3
"""Start-up of the eclat process: wall and CPU (user + sys) time of whole runs, medians.

  bench/startup.py build/apps/eclat/eclat                    # this build's verbs
  bench/startup.py NEW --baseline OLD --runs 21               # two binaries, runs alternating
  bench/startup.py NEW --render path/to/DamagedHelmet.glb     # adds a cold render to PNG

Each case runs once untimed (page cache, Mesa's shader cache), then `--runs` times; with
--baseline the two binaries alternate run by run, so a neighbour's load slows both alike. Wall
is from posix_spawn to wait4; CPU is the child's rusage (user + sys over all its threads),
which other processes on the machine disturb far less than wall. Output: one row per case and
binary with median and range. No shell is involved.
"""
import argparse
import os
import statistics
import sys
import tempfile
import time


def run_once(argv, env):
    start = time.perf_counter()
    pid = os.posix_spawn(argv[0], argv, env, file_actions=[(os.POSIX_SPAWN_OPEN, 1, os.devnull, os.O_WRONLY, 0),
                                                             (os.POSIX_SPAWN_OPEN, 2, os.devnull, os.O_WRONLY, 0)])
    _, status, usage = os.wait4(pid, 0)
    wall = (time.perf_counter() - start) * 1000.0
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"startup.py: {' '.join(argv)} exited with {os.waitstatus_to_exitcode(status)}")
    return wall, (usage.ru_utime + usage.ru_stime) * 1000.0


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("eclat", help="the eclat binary to measure")
    p.add_argument("--baseline", help="a second eclat binary, run alternately with the first")
    p.add_argument("--runs", type=int, default=15)
    p.add_argument("--render", metavar="MODEL", help="also time `render MODEL -o tmp.png` (cold render, 1280x720)")
    a = p.parse_args()

    env = dict(os.environ)
    env.setdefault("GALLIUM_DRIVER", "llvmpipe")
    env.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")
    tmp = tempfile.mkdtemp(prefix="eclat-startup-")
    phong = os.path.join(root, "scenes", "lab", "phong.json")
    cases = [
        ("--help", ["--help"]),
        ("info point.glb", ["info", os.path.join(root, "assets", "blender", "point.glb")]),
        ("info eclat_lab.glb", ["info", os.path.join(root, "assets", "blender", "eclat_lab.glb")]),
        ("graph forward.json", ["graph", os.path.join(root, "scenes", "pipelines", "forward.json")]),
        ("check phong.json", ["check", phong]),
    ]
    if a.render:
        cases.append(("render " + os.path.basename(a.render), ["render", a.render, "-o", os.path.join(tmp, "out.png")]))
    binaries = [("new", os.path.abspath(a.eclat))] + ([("baseline", os.path.abspath(a.baseline))] if a.baseline else [])

    print(f"load average {os.getloadavg()[0]:.2f} at start, {a.runs} runs per case, alternating: {len(binaries) > 1}")
    print(f"{'case':28} {'binary':9} {'wall ms median (range)':>26} {'cpu ms median (range)':>26}")
    for name, args in cases:
        samples = {label: ([], []) for label, _ in binaries}
        for label, exe in binaries:
            run_once([exe] + args, env)  # untimed warm-up
        for _ in range(a.runs):
            for label, exe in binaries:
                wall, cpu = run_once([exe] + args, env)
                samples[label][0].append(wall)
                samples[label][1].append(cpu)
        for label, _ in binaries:
            wall, cpu = samples[label]
            cell = lambda v: f"{statistics.median(v):8.1f} ({min(v):.1f}-{max(v):.1f})"
            print(f"{name:28} {label:9} {cell(wall):>26} {cell(cpu):>26}")
    print(f"load average {os.getloadavg()[0]:.2f} at end")


if __name__ == "__main__":
    main()
