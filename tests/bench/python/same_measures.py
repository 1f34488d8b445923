#!/usr/bin/python3
"""Checks that the speed baseline computes what SwayLab computes: reads the JSON of
`swaylab-cli analyze --json` and of sway_measures.py for the same inputs, and fails unless every trial
has the same inputs, the same SHA-256, the same measure ids and the same values: within 3 % (the
baseline pads the COM's edges otherwise and fits the diffusion lines on its own lag grid; largest
measured on BDS00001-06: 2.1 %), and f50/f95 within one Welch bin of a 60-s trial, 1/30 Hz (the
baseline takes the bin where the cumulative power crosses; SwayLab interpolates). Prints the median
and largest differences. Usage: same_measures.py swaylab.json python.json"""
import json
import statistics
import sys

REL = 0.03  # relative, every measure but the spectral quantiles
BIN_HZ = 1.0 / 30.0  # absolute, f50 and f95


def main():
    sw = json.load(open(sys.argv[1]))["trials"]
    py = json.load(open(sys.argv[2]))["trials"]
    if len(sw) != len(py):
        sys.exit(f"same_measures: {len(sw)} SwayLab trials, {len(py)} Python trials")
    diffs, quantiles, bad = [], [], []
    for s, p in zip(sw, py):
        if s["input"] != p["input"] or s["sha256"] != p["sha256"]:
            sys.exit(f"same_measures: input or SHA-256 differ: {s['input']} / {p['input']}")
        a, b = set(s["measures"]), set(p["measures"])
        if a != b:
            sys.exit(f"same_measures: {s['input']}: only SwayLab {sorted(a - b)}, only Python {sorted(b - a)}")
        for k, m in s["measures"].items():
            mine, theirs = m["value"], p["measures"][k]
            if mine is None and ".sda_critical_" in k:
                # SwayLab has no critical point where the lines cross outside (0, 10 s]; the baseline
                # reports any crossing (negative or beyond the fitted lags). The same when outside.
                tc = p["measures"][k.replace("critical_msd", "critical_time")]
                if tc is not None and not 0 < tc <= 10:
                    continue
            if mine is None or theirs is None:
                if (mine is None) != (theirs is None):
                    bad.append(f"{s['input']}: {k}: SwayLab {mine}, Python {theirs}")
                continue
            if ".f50." in k or ".f95." in k:
                d = abs(theirs - mine)
                quantiles.append(d)
                if d > BIN_HZ:
                    bad.append(f"{s['input']}: {k}: {mine} Hz, Python {theirs} Hz")
            elif mine != 0:
                d = abs(theirs - mine) / abs(mine)
                diffs.append(d)
                if d > REL:
                    bad.append(f"{s['input']}: {k}: {mine}, Python {theirs} ({100 * d:.1f} %)")
    if bad:
        sys.exit("same_measures: values differ:\n  " + "\n  ".join(bad[:20]))
    print(f"same measures: {len(sw)} trials x {len(a)} ids, same inputs, SHA-256 and values; relative "
          f"difference median {statistics.median(diffs):.1e}, largest {max(diffs):.3f}; f50/f95 "
          f"(bin-resolution quantiles in the baseline) largest {max(quantiles):.3f} Hz")


if __name__ == "__main__":
    main()
