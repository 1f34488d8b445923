#!/usr/bin/python3
"""Checks that the speed baseline computes what SwayLab computes: reads the JSON of
`swaylab-cli analyze --json` and of sway_measures.py for the same inputs, and fails unless every trial
has the same inputs, the same SHA-256 and the same measure ids. Prints the median and largest
relative difference of the values (informative only: the baseline's f50/f95 are bin-resolution
quantiles and its COM has other edge padding). Usage: same_measures.py swaylab.json python.json"""
import json
import statistics
import sys


def main():
    sw = json.load(open(sys.argv[1]))["trials"]
    py = json.load(open(sys.argv[2]))["trials"]
    if len(sw) != len(py):
        sys.exit(f"same_measures: {len(sw)} SwayLab trials, {len(py)} Python trials")
    diffs, quantiles = [], []
    for s, p in zip(sw, py):
        if s["input"] != p["input"] or s["sha256"] != p["sha256"]:
            sys.exit(f"same_measures: input or SHA-256 differ: {s['input']} / {p['input']}")
        a, b = set(s["measures"]), set(p["measures"])
        if a != b:
            sys.exit(f"same_measures: {s['input']}: only SwayLab {sorted(a - b)}, only Python {sorted(b - a)}")
        for k, m in s["measures"].items():
            if m["value"] is not None and m["value"] != 0:
                d = abs(p["measures"][k] - m["value"]) / abs(m["value"])
                (quantiles if ".f50." in k or ".f95." in k else diffs).append(d)
    print(f"same measures: {len(sw)} trials x {len(a)} ids, same inputs and SHA-256; relative difference "
          f"median {statistics.median(diffs):.1e}, largest {max(diffs):.3f} (f50/f95, bin-resolution "
          f"quantiles in the baseline: largest {max(quantiles):.2f})")


if __name__ == "__main__":
    main()
