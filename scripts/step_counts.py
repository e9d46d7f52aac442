#!/usr/bin/env python3
"""What one aircraft-step of `sidestep bench` costs in instructions and in simulated cache
misses, counted by valgrind's cachegrind: the same figures on a quiet machine and on a
busy one, so a change can be judged where wall-clock times drift (docs/scaling.md).

    python3 scripts/step_counts.py [--binary build/bin/sidestep] [--aircraft 10000]
        [--steps 40] [--ll-mib 32] [-- more options of `sidestep bench`]

It runs `sidestep bench` twice under cachegrind, for S and 2 S steps, and divides the
difference by N S aircraft-steps, so the setup (generating the crowd, the first broad
phase) drops out. Printed per aircraft-step: instructions, data reads and writes, and
the misses of a simulated first-level data cache (48 KiB, 12-way) and last-level cache
(--ll-mib MiB, 16-way; 32 MiB is the L3 of docs/scaling.md's machine). A last-level
miss is a 64-byte line from memory. The benchmark crowd's broad phase rebuilds about
every 240 steps (`sidestep bench` prints how many fell in), so with the default S = 40 the
figures are those of the steps between rebuilds; S = 240 takes their share in too, at six
times the run time. Needs valgrind (Debian package `valgrind`); one run
of 10,000 aircraft for 40 and 80 steps takes about a minute, a million for 5 and 10
about three.
"""
import argparse
import os
import subprocess
import sys
import tempfile

EVENTS = ["Ir", "Dr", "Dw", "D1mr", "D1mw", "DLmr", "DLmw"]


def die(message):
    """Bad input or a failed run: the message on stderr, exit code 2."""
    print(f"step_counts.py: {message}", file=sys.stderr)
    sys.exit(2)


def counts(binary, aircraft, steps, ll_bytes, extra):
    """The cachegrind totals of one `sidestep bench` run, by event name."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cachegrind.out")
        cmd = ["valgrind", "--tool=cachegrind", "--cache-sim=yes", f"--LL={ll_bytes},16,64",
               "--D1=49152,12,64", f"--cachegrind-out-file={out}", binary, "bench",
               "--aircraft", str(aircraft), "--steps", str(steps)] + extra
        run = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if run.returncode != 0:
            die(f"{' '.join(cmd)} failed ({run.returncode}):\n{run.stderr}")
        names, total = None, None
        with open(out) as f:
            for line in f:
                if line.startswith("events:"):
                    names = line.split()[1:]
                elif line.startswith("summary:"):
                    total = [int(v) for v in line.split()[1:]]
        if names is None or total is None:
            die(f"no events or summary in cachegrind's output {out}")
        return dict(zip(names, total))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--binary", default="build/bin/sidestep")
    p.add_argument("--aircraft", type=int, default=10000)
    p.add_argument("--steps", type=int, default=40, help="S: runs of S and 2 S steps")
    p.add_argument("--ll-mib", type=float, default=32.0, help="simulated last-level cache, MiB")
    p.add_argument("extra", nargs="*", help="after --: more options of `sidestep bench`")
    a = p.parse_args()
    if a.aircraft < 2 or a.steps < 1 or a.ll_mib <= 0:
        die("--aircraft at least 2, --steps at least 1, --ll-mib above 0")
    if not os.access(a.binary, os.X_OK):
        die(f"--binary {a.binary}: no such program (build first, or give its path)")
    ll_bytes = int(a.ll_mib * 1024 * 1024)
    short = counts(a.binary, a.aircraft, a.steps, ll_bytes, a.extra)
    long = counts(a.binary, a.aircraft, 2 * a.steps, ll_bytes, a.extra)
    per = a.aircraft * a.steps
    d = {e: (long[e] - short[e]) / per for e in EVENTS}
    print(f"{a.aircraft} aircraft, steps {a.steps + 1}-{2 * a.steps}, per aircraft-step "
          f"({' '.join(a.extra) or 'no more options'}; last level {a.ll_mib:g} MiB):")
    print(f"  instructions        {d['Ir']:8.1f}")
    print(f"  data reads, writes  {d['Dr']:8.1f} {d['Dw']:8.1f}")
    print(f"  L1 misses r, w      {d['D1mr']:8.2f} {d['D1mw']:8.2f}")
    print(f"  LL misses r, w      {d['DLmr']:8.3f} {d['DLmw']:8.3f}   "
          f"({64 * (d['DLmr'] + d['DLmw']):.0f} bytes from and to memory)")


if __name__ == "__main__":
    main()
