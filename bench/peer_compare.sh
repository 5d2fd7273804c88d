#!/usr/bin/env bash
# tonerdem against LAMMPS on the hex2d peer benchmark (../shared/peers/README.md), side by side.
#
#   bench/peer_compare.sh [options]
#
# For every variant, N and thread count the two engines run interleaved (tonerdem, LAMMPS,
# tonerdem, LAMMPS, ... REPS times each), so that drifts of a noisy machine hit both alike.
# stdout: a Markdown table of the medians; the raw per-run lines go to a log file whose path is
# printed (stderr while running, stdout below the table).
#
# Options (environment variable in brackets; the option wins):
#   --bin PATH        tonerdem binary [TONERDEM_BIN]            default <repo>/build/release/apps/tonerdem
#   --shared DIR      shared dir holding peers/ [TONERDEM_SHARED] default <repo>/../shared
#   --variants "V.."  dense and/or sparse [PEER_VARIANTS]        default "dense"
#   --n "N.."         target particle counts [PEER_N]            default "10000 40000"
#   --threads "T.."   thread counts [PEER_THREADS]               default "1 2"
#   --steps S         timed steps [PEER_STEPS]                   default 5000
#   --warmup W        untimed warm-up steps [PEER_WARMUP]        default 200
#   --reps R          repetitions per engine [PEER_REPS]         default 3
#   --log FILE        raw log [PEER_LOG]                         default /tmp/tonerdem_peer_compare_<stamp>.log
# LAMMPS: `lmp` from `apt-get install -y lammps` (or LMP_BIN, as lammps/run.sh). Its Debian build
# has no OpenMP, so its "threads" are MPI ranks (run.sh's choice); tonerdem's are OpenMP threads.
set -euo pipefail

die() {
  echo "peer_compare.sh: ERROR: $*" >&2
  exit 1
}
usage() {
  sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'
}

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${TONERDEM_BIN:-$REPO/build/release/apps/tonerdem}
SHARED=${TONERDEM_SHARED:-$REPO/../shared}
VARIANTS=${PEER_VARIANTS:-dense}
NLIST=${PEER_N:-10000 40000}
TLIST=${PEER_THREADS:-1 2}
STEPS=${PEER_STEPS:-5000}
WARMUP=${PEER_WARMUP:-200}
REPS=${PEER_REPS:-3}
LOGFILE=${PEER_LOG:-${TMPDIR:-/tmp}/tonerdem_peer_compare_$(date +%Y%m%d-%H%M%S)-$$.log}

while [ $# -gt 0 ]; do
  case "$1" in
    --bin | --shared | --variants | --n | --threads | --steps | --warmup | --reps | --log)
      [ $# -ge 2 ] || die "option $1 needs a value"
      case "$1" in
        --bin) BIN=$2 ;;
        --shared) SHARED=$2 ;;
        --variants) VARIANTS=$2 ;;
        --n) NLIST=$2 ;;
        --threads) TLIST=$2 ;;
        --steps) STEPS=$2 ;;
        --warmup) WARMUP=$2 ;;
        --reps) REPS=$2 ;;
        --log) LOGFILE=$2 ;;
      esac
      shift 2
      ;;
    -h | --help)
      usage
      exit 0
      ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done

# ---- checks, before anything runs
posint() { [[ $1 =~ ^[0-9]+$ ]] && [ "$1" -ge 1 ]; }
for v in $NLIST $TLIST "$STEPS" "$WARMUP" "$REPS"; do
  posint "$v" || die "N, threads, steps, warmup and reps must be positive integers (got '$v')"
done
[ -n "${NLIST// /}" ] || die "empty N list"
[ -n "${TLIST// /}" ] || die "empty threads list"
[ -n "${VARIANTS// /}" ] || die "empty variant list"
for v in $VARIANTS; do
  case "$v" in dense | sparse) ;; *) die "variant must be dense or sparse (got '$v')" ;; esac
done
[ -x "$BIN" ] || die "tonerdem binary '$BIN' not found or not executable (build it, or pass --bin)"
RUNSH=$SHARED/peers/lammps/run.sh
[ -f "$RUNSH" ] || die "LAMMPS runner '$RUNSH' not found (pass --shared or set TONERDEM_SHARED)"
if [ -n "${LMP_BIN:-}" ]; then
  command -v "$LMP_BIN" >/dev/null 2>&1 || die "LMP_BIN='$LMP_BIN' is not an executable"
else
  command -v lmp >/dev/null 2>&1 \
    || die "LAMMPS binary 'lmp' not found in PATH; install the peer with: apt-get install -y lammps"
fi
command -v python3 >/dev/null 2>&1 || die "python3 not found (lammps/run.sh needs it)"
mkdir -p "$(dirname "$LOGFILE")"
: >"$LOGFILE" || die "cannot write the log '$LOGFILE'"
echo "peer_compare.sh: raw log: $LOGFILE" >&2

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

log() { echo "$*" >>"$LOGFILE"; }
log "# peer_compare.sh $(date -u +%Y-%m-%dT%H:%M:%SZ) host=$(uname -n) nproc=$(nproc)"
log "# tonerdem=$BIN lammps_runner=$RUNSH lmp=$(command -v "${LMP_BIN:-lmp}")"
log "# variants='$VARIANTS' N='$NLIST' threads='$TLIST' steps=$STEPS warmup=$WARMUP reps=$REPS"

# value of key=... in a line ("" if absent)
field() { sed -n "s/.*[[:space:]]$1=\([^[:space:]]*\).*/\1/p" <<<" $2" | head -n 1; }
# median of the numbers on stdin
median() {
  sort -g | awk '{v[NR] = $1} END {
    if (NR == 0) { print "nan"; exit }
    if (NR % 2) print v[(NR + 1) / 2]; else printf "%.6g\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

# run_tonerdem VARIANT N T REP: appends "pss contacts n" to $TMP/td
run_tonerdem() {
  local out err line pss cpp n
  out=$TMP/td.out
  err=$TMP/td.err
  if ! OMP_NUM_THREADS=$3 "$BIN" bench hex2d --variant "$1" --n "$2" --threads "$3" \
    --steps "$STEPS" --warmup "$WARMUP" >"$out" 2>"$err"; then
    cat "$out" "$err" >&2
    die "tonerdem run failed: variant $1 N=$2 threads=$3 rep $4"
  fi
  line=$(grep -m1 '^hex2d ' "$out" || true)
  pss=$(field particle_steps_per_s "$line")
  cpp=$(field contacts_per_particle "$line")
  n=$(field N "$line")
  if [ -z "$pss" ] || [ -z "$n" ]; then die "cannot parse tonerdem's output: '$line'"; fi
  log "run engine=tonerdem variant=$1 rep=$4 loadavg=$(cut -d' ' -f1 /proc/loadavg) | $line"
  sed 's/^/  tonerdem stderr: /' "$err" >>"$LOGFILE"
  echo "$pss ${cpp:-nan} $n" >>"$TMP/td"
}

# run_lammps VARIANT N T REP: appends "pss contacts n" to $TMP/lmp
run_lammps() {
  local out err line pss cpp n
  out=$TMP/lmp.out
  err=$TMP/lmp.err
  if ! HEX2D_VARIANT=$1 bash "$RUNSH" "$2" "$3" "$STEPS" "$WARMUP" >"$out" 2>"$err"; then
    cat "$out" "$err" >&2
    die "LAMMPS run failed: variant $1 N=$2 threads=$3 rep $4"
  fi
  line=$(grep -m1 '^hex2d ' "$out" || true)
  pss=$(field particle_steps_per_s "$line")
  n=$(field N "$line")
  if [ -z "$pss" ] || [ -z "$n" ]; then die "cannot parse LAMMPS's output: '$line'"; fi
  # "# contacts/particle: after warm-up X, after timed run Y; ..." (the timed-run figure)
  cpp=$(sed -n 's/.*after timed run \([^;,]*\).*/\1/p' "$err" | head -n 1)
  log "run engine=lammps variant=$1 rep=$4 loadavg=$(cut -d' ' -f1 /proc/loadavg) | $line contacts_per_particle=${cpp:-?}"
  sed 's/^/  lammps stderr: /' "$err" >>"$LOGFILE"
  echo "$pss ${cpp:-nan} $n" >>"$TMP/lmp"
}

ROWS=()
for variant in $VARIANTS; do
  for n in $NLIST; do
    for t in $TLIST; do
      : >"$TMP/td"
      : >"$TMP/lmp"
      for ((rep = 1; rep <= REPS; rep++)); do
        echo "peer_compare.sh: $variant N=$n threads=$t rep $rep/$REPS: tonerdem ..." >&2
        run_tonerdem "$variant" "$n" "$t" "$rep"
        echo "peer_compare.sh: $variant N=$n threads=$t rep $rep/$REPS: LAMMPS ..." >&2
        run_lammps "$variant" "$n" "$t" "$rep"
      done
      td_pss=$(awk '{print $1}' "$TMP/td" | median)
      lmp_pss=$(awk '{print $1}' "$TMP/lmp" | median)
      td_cpp=$(awk '{print $2}' "$TMP/td" | median)
      lmp_cpp=$(awk '{print $2}' "$TMP/lmp" | median)
      td_n=$(awk 'NR == 1 {print $3}' "$TMP/td")
      lmp_n=$(awk 'NR == 1 {print $3}' "$TMP/lmp")
      n_col=$td_n
      [ "$td_n" = "$lmp_n" ] || n_col="$td_n / $lmp_n (differ!)"
      ratio=$(awk -v a="$td_pss" -v b="$lmp_pss" 'BEGIN { if (b > 0) printf "%.3f", a / b; else print "nan" }')
      row=$(printf '| %s | %s | %s | %.4g | %.4g | %s | %.4g | %.4g |' "$variant" "$n_col" "$t" \
        "$td_pss" "$lmp_pss" "$ratio" "$td_cpp" "$lmp_cpp")
      ROWS+=("$row")
      log "median variant=$variant N=$n_col threads=$t tonerdem=$td_pss lammps=$lmp_pss ratio=$ratio" \
        "contacts_tonerdem=$td_cpp contacts_lammps=$lmp_cpp"
    done
  done
done

echo "hex2d, steps=$STEPS warmup=$WARMUP, median of $REPS interleaved runs per engine; $(nproc) cores," \
  "loadavg at end $(cut -d' ' -f1-3 /proc/loadavg)."
echo "tonerdem threads are OpenMP threads; LAMMPS threads are MPI ranks (Debian build, no OPENMP)."
echo
echo "| variant | N | threads | tonerdem particle-steps/s | LAMMPS particle-steps/s | ratio tonerdem/LAMMPS | contacts/particle tonerdem | contacts/particle LAMMPS |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
printf '%s\n' "${ROWS[@]}"
echo
echo "Raw per-run log: $LOGFILE"
