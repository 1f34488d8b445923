#!/usr/bin/python3
"""Times commands in alternation: round r runs command 1, then 2, ... then the next round. This
machine's speed drifts by up to ~40 % within minutes, so timing one command's runs after another's
(as hyperfine does) lets the drift into the ratio; here each round's commands meet the same phase,
and the ratio is the median of the per-round ratios. Each run is a fresh process (posix_spawn, stdout
to /dev/null, stderr kept), wall time from spawn to exit; a run that fails stops the script.

Usage: interleaved.py ROUNDS WARMUP -- CMD1 ARGS... -- CMD2 ARGS... [-- CMD3 ...]
Prints, per command, the median, quartiles and minimum in ms, and for each command after the first
the median over rounds of (its time / the first command's time).
"""
import os
import statistics
import sys
import time


def main(argv):
    if len(argv) < 5 or argv[3] != "--":
        sys.exit(__doc__)
    rounds, warmup = int(argv[1]), int(argv[2])
    commands, cur = [], None
    for a in argv[3:]:
        if a == "--":
            cur = []
            commands.append(cur)
        else:
            cur.append(a)
    if len(commands) < 2 or any(not c for c in commands):
        sys.exit(__doc__)
    devnull = os.open(os.devnull, os.O_WRONLY)
    times = [[] for _ in commands]
    for r in range(warmup + rounds):
        for k, c in enumerate(commands):
            t0 = time.perf_counter()
            pid = os.posix_spawnp(c[0], c, os.environ, file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1)])
            _, status = os.waitpid(pid, 0)
            t = (time.perf_counter() - t0) * 1e3
            if os.waitstatus_to_exitcode(status) != 0:
                sys.exit(f"interleaved: '{' '.join(c)}' failed (status {status})")
            if r >= warmup:
                times[k].append(t)
    for k, c in enumerate(commands):
        t = sorted(times[k])
        q = statistics.quantiles(t, n=4)
        line = (f"[{k + 1}] median {statistics.median(t):8.2f} ms  quartiles {q[0]:8.2f} {q[2]:8.2f}  "
                f"min {t[0]:8.2f}")
        if k:
            ratio = statistics.median(b / a for a, b in zip(times[0], times[k]))
            line += f"  {ratio:7.3f}x the time of [1]"
        print(line + "  " + " ".join(os.path.basename(c[0]) if i == 0 else c[i] for i in range(min(len(c), 3))))


if __name__ == "__main__":
    main(sys.argv)
