#!/usr/bin/env bash
# Soak test (docs/robustness.md "Soak"): one long line print on one thread (bench/soak.toml: about
# 10,000 particles in steady state for 1e6 steps, inflow and outflow throughout), the process's
# resident set sampled from /proc/PID/status every few seconds, and at the end three checks:
#   accounting  initial + inflow - outflow == present, body IDs unique (the print's JSON, recounted)
#   count       after the first --skip of the steps, every particle count of the progress lines
#               within +-tolerance of their mean (and the mean at least --min-particles)
#   memory      after the first --skip of the steps, RSS never more than --rss-growth-mib above
#               its value at that point
# and the run itself: exit status 0 and at least --min-steps steps. Prints PASS or FAIL with the
# numbers; exit 0 on PASS, 1 on FAIL, 2 on bad usage.
#
#   bash bench/soak.sh [--tonerdem BIN] [--config FILE] [--preset P] [--out DIR] [--interval S]
#                      [--skip F] [--tolerance F] [--rss-growth-mib M] [--min-steps N]
#                      [--min-particles N] [--plot BIN]
#   bash bench/soak.sh --analyze DIR [--skip F] ...   # the checks again on DIR's files, no run
#
# Writes DIR/result.json (the print's --json), DIR/progress.log (its stderr), DIR/rss.csv
# (wall_s,step,rss_kib,hwm_kib every --interval s), DIR/particles.csv (step,particles,added,
# removed,rss_mib,peak_mib of each progress line, every 20,000 steps), DIR/summary.txt and, with a
# plot tool (--plot, default: tonerdem_soak_plot beside the tonerdem binary's build tree, if
# built), DIR/soak_particles.png and DIR/soak_rss.png; DIR/exit_status and DIR/wall_s.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
bin=$root/build/release/apps/tonerdem
config=$here/soak.toml
preset=""
out=soak-out
interval=5
skip=0.10
tolerance=0.10
rss_growth_mib=5
min_steps=1000000
min_particles=9000
plot=""
analyze=""

usage() { sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
while [ $# -gt 0 ]; do
  case $1 in
    --tonerdem) bin=$2; shift 2 ;;
    --config) config=$2; shift 2 ;;
    --preset) preset=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --interval) interval=$2; shift 2 ;;
    --skip) skip=$2; shift 2 ;;
    --tolerance) tolerance=$2; shift 2 ;;
    --rss-growth-mib) rss_growth_mib=$2; shift 2 ;;
    --min-steps) min_steps=$2; shift 2 ;;
    --min-particles) min_particles=$2; shift 2 ;;
    --plot) plot=$2; shift 2 ;;
    --analyze) analyze=$2; out=$2; shift 2 ;;
    -h|--help) usage ;;
    *) echo "soak.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
[ -n "$analyze" ] || [ -x "$bin" ] || { echo "soak.sh: no tonerdem binary at '$bin' (--tonerdem BIN)" >&2; exit 2; }
[ -f "$config" ] || { echo "soak.sh: no config file '$config'" >&2; exit 2; }
if [ -z "$plot" ]; then
  candidate=$(dirname "$(dirname "$bin")")/bench/soak_plot/tonerdem_soak_plot
  [ -x "$candidate" ] && plot=$candidate
fi
mkdir -p "$out"

if [ -z "$analyze" ]; then
args=(print --config "$config" --threads 1 --json)
[ -n "$preset" ] && args+=(--preset "$preset")
echo "soak: $bin ${args[*]}" | tee "$out/command.txt"
start=$(date +%s.%N)
OMP_NUM_THREADS=1 "$bin" "${args[@]}" > "$out/result.json" 2> "$out/progress.log" &
pid=$!
trap 'kill "$pid" 2>/dev/null; exit 130' INT TERM

# The latest step of the progress line (it is rewritten with \r every 20,000 steps).
latest_step() {
  tail -c 2000 "$out/progress.log" | tr '\r' '\n' | sed -n 's/.* step \([0-9][0-9]*\) .*/\1/p' |
    tail -n 1
}
echo "wall_s,step,rss_kib,hwm_kib" > "$out/rss.csv"
while kill -0 "$pid" 2>/dev/null; do
  status=$(cat "/proc/$pid/status" 2>/dev/null) || break
  rss=$(awk '/^VmRSS:/ {print $2}' <<< "$status")
  hwm=$(awk '/^VmHWM:/ {print $2}' <<< "$status")
  [ -n "$rss" ] || break  # exited (a zombie has no memory lines)
  step=$(latest_step)
  now=$(date +%s.%N)
  echo "$(awk -v a="$start" -v b="$now" 'BEGIN {printf "%.1f", b - a}'),${step:-0},$rss,$hwm" \
    >> "$out/rss.csv"
  sleep "$interval"
done
rc=0
wait "$pid" || rc=$?
trap - INT TERM
end=$(date +%s.%N)
awk -v a="$start" -v b="$end" 'BEGIN {printf "%.1f\n", b - a}' > "$out/wall_s"
echo "$rc" > "$out/exit_status"
fi
rc=$(cat "$out/exit_status" 2>/dev/null || { [ -s "$out/result.json" ] && echo 0 || echo 1; })
wall=$(cat "$out/wall_s" 2>/dev/null || tail -n 1 "$out/rss.csv" | cut -d, -f1)

echo "step,particles,added,removed,rss_mib,peak_mib" > "$out/particles.csv"
tr '\r' '\n' < "$out/progress.log" | sed -n \
  's/.* step \([0-9][0-9]*\) .* \([0-9][0-9]*\) particles (+\([0-9][0-9]*\) -\([0-9][0-9]*\))  *RSS \([0-9.][0-9.]*\) MiB, peak \([0-9.][0-9.]*\).*/\1,\2,\3,\4,\5,\6/p' \
  >> "$out/particles.csv"

json=$(cat "$out/result.json" 2>/dev/null || true)
field() { sed -n "s/.*\"$1\": \([^,}]*\).*/\1/p" <<< "$json"; }
steps=$(field steps); initial=$(field bodies_initial); added=$(field inflow_added)
removed=$(field bodies_removed); present=$(field bodies_end); balanced=$(field accounting_ok)
unique=$(field ids_unique); speed=$(field particle_steps_per_s); run_wall=$(field wall_s)
psteps=$(field particle_steps)

fail=0
report() { echo "$1" | tee -a "$out/summary.txt"; }
: > "$out/summary.txt"
check() {  # check NAME OK DETAILS
  if [ "$2" = 1 ]; then report "  ok    $1: $3"; else report "  FAIL  $1: $3"; fail=1; fi
}

report "soak: $(cat "$out/command.txt" | sed 's/^soak: //')"
report "  wall ${wall} s (the print's own ${run_wall:-?} s), ${steps:-?} steps, ${psteps:-?} particle-steps, ${speed:-?} particle-steps/s"
check "run" "$([ "$rc" = 0 ] && [ -n "$steps" ] && [ "$steps" -ge "$min_steps" ] && echo 1)" \
  "exit status $rc, ${steps:-no} steps (at least $min_steps)"

ok=0
if [ -n "$initial" ] && [ $((initial + added - removed)) -eq "$present" ] &&
   [ "$balanced" = true ] && [ "$unique" = true ]; then ok=1; fi
check "accounting" "$ok" \
  "${initial:-?} initial + ${added:-?} inflow - ${removed:-?} outflow = $((${initial:-0} + ${added:-0} - ${removed:-0})), present ${present:-?}; IDs unique: ${unique:-?}"

# Particle count after the first `skip` of the steps, from the progress lines.
read -r n mean lo hi dev < <(awk -F, -v s="${steps:-0}" -v f="$skip" 'NR > 1 && $1 > f * s {
    n++; v[n] = $2; sum += $2 }
  END { if (!n) { print 0, 0, 0, 0, 1e9; exit }
        m = sum / n; lo = hi = v[1]; d = 0
        for (i = 1; i <= n; i++) { if (v[i] < lo) lo = v[i]; if (v[i] > hi) hi = v[i]
                                   e = (v[i] - m) / m; if (e < 0) e = -e; if (e > d) d = e }
        printf "%d %.1f %d %d %.4f\n", n, m, lo, hi, d }' "$out/particles.csv")
ok=$(awk -v n="$n" -v d="$dev" -v t="$tolerance" -v m="$mean" -v mp="$min_particles" \
  'BEGIN { print (n > 0 && d <= t && m >= mp) ? 1 : 0 }')
check "count" "$ok" \
  "$n samples after ${skip} of the run: mean $mean, min $lo, max $hi, largest deviation $(awk -v d="$dev" 'BEGIN {printf "%.1f", 100 * d}')% (at most $(awk -v t="$tolerance" 'BEGIN {printf "%g", 100 * t}')%; mean at least $min_particles)"

# Resident set: first sample, at the skip point, largest after it, last; the peak (VmHWM). The
# RSS swings with the temporary buffers of each neighbour rebuild, so the floor (the lowest sample)
# of the first and of the last third after the skip point tells a leak apart from the swing.
# "first": the first sample after the first progress line (the state built, the run under way).
read -r first base top last hwm hwm_base floor1 floor3 < <(awk -F, -v s="${steps:-0}" -v f="$skip" 'NR > 1 {
    if ($2 > 0 && !seen++) first = $3
    if ($2 > f * s) { if (base == "") { base = $3; hwm_base = $4 }; if ($3 > top) top = $3
                      third = ($2 - f * s) / ((1 - f) * s)
                      if (third <= 1 / 3 && (f1 == "" || $3 < f1)) f1 = $3
                      if (third > 2 / 3 && (f3 == "" || $3 < f3)) f3 = $3 }
    last = $3; hwm = $4 }
  END { if (base == "") { base = top = last; hwm_base = hwm }
        if (f1 == "") f1 = base; if (f3 == "") f3 = last
        printf "%.1f %.1f %.1f %.1f %.1f %.1f %.1f %.1f\n", first / 1024, base / 1024, top / 1024,
               last / 1024, hwm / 1024, hwm_base / 1024, f1 / 1024, f3 / 1024 }' "$out/rss.csv")
growth=$(awk -v a="$base" -v b="$top" 'BEGIN {printf "%.1f", b - a}')
ok=$(awk -v g="$growth" -v m="$rss_growth_mib" -v b="$base" 'BEGIN { print (b > 0 && g < m) ? 1 : 0 }')
check "memory" "$ok" \
  "RSS first $first MiB, at ${skip} of the run $base MiB, largest after $top MiB (+$growth MiB, below $rss_growth_mib MiB), last $last MiB, peak $hwm MiB (at ${skip} of the run $hwm_base MiB); floor $floor1 MiB in the first third after ${skip}, $floor3 MiB in the last"

if [ -n "$plot" ]; then
  "$plot" "$out" && report "  plots: $out/soak_particles.png, $out/soak_rss.png" ||
    report "  (plot failed)"
fi
if [ "$fail" = 0 ]; then report "PASS"; else report "FAIL"; fi
exit "$fail"
