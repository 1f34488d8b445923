#!/usr/bin/env bash
# Builds the fuzz targets with clang (-DSWAYLAB_FUZZ=ON, ASan + UBSan) and runs each for SECONDS
# (default 300), two at a time, from the committed corpus (tests/fuzz/corpus) and seeds made by the
# project's own writers and simulator.
# `run.sh runs=N` runs each target for N inputs instead (CI's short run); FUZZ_SKIP="t ..." leaves
# targets out. Exits 1 when a target found a crash, a leak of the limits or a timeout.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
arg="${1:-300}"
case "$arg" in
  runs=*) limit="-runs=${arg#runs=}" ;;
  *) limit="-max_total_time=$arg" ;;
esac
build="$root/build-fuzz"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DSWAYLAB_FUZZ=ON -DSWAYLAB_SANITIZE=ON \
  -DSWAYLAB_BUILD_GUI=OFF -DSWAYLAB_BUILD_BENCH=OFF -DSWAYLAB_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j2 --target fuzz_text fuzz_c3d fuzz_serial_line fuzz_trial_h5 fuzz_journal fuzz_analysis fuzz_phone
corpus="$build/corpus"
mkdir -p "$corpus"/{text,c3d,serial_line,trial_h5,journal,analysis,phone}
# The committed corpus (tests/fuzz/corpus): the minimised corpora of long runs, inputs made by the
# project's own writers and mutated from them. C3D (seeded from ../shared/data, which stays outside)
# and trial files (70 kB each) have only the seeds made below.
for t in text serial_line journal analysis phone; do
  cp -n "$root/tests/fuzz/corpus/$t"/* "$corpus/$t/"
done
# Seeds: a simulated trial as CSV and HDF5, a C3D from the project's writer, protocol lines.
cli="$root/build/app/swaylab-cli"
if [ -x "$cli" ]; then
  "$cli" simulate --out "$corpus/trial_h5/sim.h5" --duration 1 >/dev/null
  "$cli" convert "$corpus/trial_h5/sim.h5" "$corpus/text/sim.csv" >/dev/null
  head -c 4000 "$corpus/text/sim.csv" > "$corpus/text/short.csv"
  # The same trial as plain decimals in the BDS layout (tab, six decimals, rows < 128 bytes): the
  # rows the SIMD decimal readers take, which the exponents above never reach.
  awk -F, 'NR == 1 { print "Time[s]\tFx[N]\tFy[N]\tFz[N]\tMx[Nm]\tMy[Nm]\tMz[Nm]\tCOPx[cm]\tCOPy[cm]"; next }
           NR <= 40 { printf "%.3f", $1; for (i = 2; i <= 9; ++i) printf "\t%.6f", (i >= 8 ? 100 * $i : $i); print "" }' \
    "$corpus/text/sim.csv" > "$corpus/text/plain.txt"
  rm "$corpus/text/sim.csv"
  # A journal as a killed recording leaves it (the project's own journal writer).
  jstudy="$build/journal-study"
  rm -rf "$jstudy"
  "$cli" patients --study "$jstudy" add --name Fuzz --height-cm 170 --mass-kg 70 --mrn F >/dev/null
  "$cli" record --study "$jstudy" --patient F --protocol quiet-stance --duration 20 >/dev/null &
  rec=$!
  sleep 2
  kill -9 "$rec" 2>/dev/null || true
  wait "$rec" 2>/dev/null || true
  for j in "$jstudy"/journal/*.part; do [ -f "$j" ] && head -c 60000 "$j" > "$corpus/journal/killed.part"; done
fi
# Phone exports: a phyphox accelerometer table (tab, decimal comma, German), a Sensor Logger
# TotalAcceleration table and a zip of phyphox files (python3's zipfile).
python3 - "$corpus/phone" <<'PY'
import io, math, sys, zipfile
out = sys.argv[1]
def rows(fmt, n=40):
    return "".join(fmt(i / 100, 0.1 * math.sin(i / 7), 9.8 + 0.01 * math.cos(i), 0.2 * math.sin(i / 5)) for i in range(n))
de = '"Zeit (s)"\t"Beschleunigung x (m/s^2)"\t"Beschleunigung y (m/s^2)"\t"Beschleunigung z (m/s^2)"\n' + rows(
    lambda t, x, y, z: ("%.9E\t%.9E\t%.9E\t%.9E\n" % (t, x, y, z)).replace(".", ","))
open(out + "/phyphox-de.csv", "w").write(de)
sl = "time,seconds_elapsed,z,y,x\n" + rows(lambda t, x, y, z: "%d,%r,%r,%r,%r\n" % (1760565906248623000 + int(t * 1e9), t, z, y, x))
open(out + "/TotalAcceleration.csv", "w").write(sl)
en = '"Time (s)","Acceleration x (m/s^2)","Acceleration y (m/s^2)","Acceleration z (m/s^2)"\n' + rows(
    lambda t, x, y, z: "%.9E,%.9E,%.9E,%.9E\n" % (t, x, y, z))
b = io.BytesIO()
with zipfile.ZipFile(b, "w", zipfile.ZIP_DEFLATED) as z:
    z.writestr("Accelerometer.csv", en)
    z.writestr("meta/time.csv", '"event","experiment time"\n')
open(out + "/export.zip", "wb").write(b.getvalue())
# phyphox's meta/time.csv as real exports write it (fed as the time file of a valid export)
open(out + "/time.csv", "w").write('"event"\t"experiment time"\t"system time"\t"system time text"\n'
    '"START"\t0.000000000000000E0\t1.760000000125000E9\t"2025-10-09 10:53:20.125 UTC+02:00"\n'
    '"PAUSE"\t3.050000000000000E1\t1.760000030625000E9\t"2025-10-09 10:53:50.625 UTC+02:00"\n')
PY
printf '#SWAYLAB,1,RATE=80,CHANNELS=tl[N];tr[N];bl[N];br[N]\n' > "$corpus/serial_line/h"
printf '0,171.2,168.9,175.0,169.3*5A\n' > "$corpus/serial_line/d"
# C3D seeds: the public sample files when ../shared/data is there (copied into the build folder only).
for f in "$root"/../shared/data/c3d/*/*.c3d "$root"/../shared/data/c3d/*/*.C3D; do
  [ -f "$f" ] && [ "$(stat -c %s "$f")" -lt 400000 ] && cp "$f" "$corpus/c3d/" || true
done
runs_start=$SECONDS  # the runs themselves, after the build and the seeds
export ASAN_OPTIONS="detect_leaks=0:allocator_may_return_null=1"
failed="$build/fuzz-failed"
rm -f "$failed"
run() {
  case " ${FUZZ_SKIP:-} " in *" $1 "*) echo "fuzz_$1: skipped (FUZZ_SKIP)" > "$build/fuzz_$1.log"; return 0 ;; esac
  # A trial file of a second is ~70 kB: a shorter limit would cut every seed (and its seal) short.
  local len=65536 lim="$limit"
  if [ "$1" = trial_h5 ]; then
    len=262144
    # Each input is parsed in a child process first (a file from outside): ~12 inputs a second.
    case "$lim" in -runs=*) lim="-runs=$(( ${lim#-runs=} / 6 ))" ;; esac
  fi
  "$build/tests/fuzz/fuzz_$1" "$lim" -timeout=30 -rss_limit_mb=2048 -max_len="$len" -print_final_stats=1 \
    -artifact_prefix="$build/fuzz_$1-" "$corpus/$1" > "$build/fuzz_$1.log" 2>&1 || echo "$1" >> "$failed"
}
run text & run c3d & wait
run serial_line & run trial_h5 & wait
run journal & run phone & wait
# The analysis: seeds of every layout at 100 Hz, 30 s (the rest of each input damages the trial).
for layout in 0 1 2 3 4 5 6 7 248 249 250 251; do
  printf "\\x$(printf %02x $layout)\\x00\\xb8\\x0b\\x01\\x02\\x03\\x04" > "$corpus/analysis/seed$layout"
done
run analysis
for t in text c3d serial_line trial_h5 journal analysis phone; do
  echo "== fuzz_$t"; grep -E 'stat::number_of_executed_units|stat::peak_rss_mb|ERROR|crash-|timeout-' "$build/fuzz_$t.log" || true
done
echo "fuzz: the runs took $((SECONDS - runs_start)) s"
if [ -f "$failed" ]; then
  echo "fuzz: a finding in: $(tr '\n' ' ' < "$failed")(logs and inputs in $build)"
  exit 1
fi
