#!/usr/bin/env bash
# Whole-process comparison: swaylab-cli analyze vs a typical Python/NumPy/SciPy implementation
# (tests/bench/python/sway_measures.py) on six real 60-s BDS trials. Needs ../shared/data/bds and a
# built tree (build/). Uses hyperfine (Debian package) for repeated timing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
data="$root/../shared/data/bds"
[ -d "$data" ] || { echo "compare_python: $data is absent"; exit 0; }
files=$(for i in 01 02 03 04 05 06; do printf '%s ' "$data/BDS000$i.txt"; done)
# The Python script computes the 95 measures of `--com-estimators default` (COP and ip_filter COM
# measures, fractal dimension, equilibrium score, the inputs' SHA-256; SwayLab adds quality flags),
# the way notebooks do (values agree to a few per cent: quantiles at bin resolution, other COM edge
# padding). The second command is the default output, every COM estimator's measures.
cli="$root/build/app/swaylab-cli analyze $files --json --height-cm 157.5 --mass-kg 54.2"
py="/usr/bin/python3 $root/tests/bench/python/sway_measures.py $files"
# First, that both compute the same thing (same inputs, digests, measure ids and values within the
# documented tolerances of same_measures.py; fails otherwise).
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
$cli --com-estimators default > "$tmp/swaylab.json"
$py > "$tmp/python.json"
/usr/bin/python3 "$root/tests/bench/python/same_measures.py" "$tmp/swaylab.json" "$tmp/python.json"
hyperfine -N --warmup 3 --runs 20 --export-markdown /dev/stdout "$cli --com-estimators default" "$cli" "$py"
# The same two programs in alternation (the machine's speed drifts; hyperfine times one command's
# runs after the other's): the ratio is the median over rounds of Python's time / SwayLab's.
echo "Interleaved, 30 rounds (SwayLab --com-estimators default, then Python):"
/usr/bin/python3 "$root/tests/bench/python/interleaved.py" 30 3 -- $cli --com-estimators default -- $py
