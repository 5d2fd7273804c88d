#!/usr/bin/env bash
# Throughput of two revisions of tonerdem, side by side on this machine.
#
#   bench/compare_revisions.sh BASE_REV NEW_REV [options]
#
# Builds both revisions (Release, tests off) in git worktrees under the output directory, runs
# `tonerdem bench suite --repetitions 1` of each interleaved (BASE, NEW, BASE, NEW, ... N times
# each, so that a drift of the machine hits both alike), merges the repetitions into
# DIR/BASE.json and DIR/NEW.json (Google Benchmark JSON, repetitions only) and runs NEW's
# `tonerdem bench compare` on them (its table also in DIR/compare.txt).
# A revision is anything `git rev-parse` takes, or WORKTREE: the working tree of this checkout,
# uncommitted changes included (built in DIR/build-WORKTREE). Both need `tonerdem bench suite`,
# i.e. revisions at or after the commit that added it; older ones are refused before building.
# Two revisions with the same commit are built once.
#
# Options:
#   --repetitions N   runs of the suite per revision                     default 5 (>= 4 to be
#                     able to reach p < 0.05)
#   --out DIR         output directory                                   default a new
#                     ${TMPDIR:-/tmp}/tonerdem_compare_<stamp>
#   --quick           the suite's short runs (a smoke test)
#   --threads T       OpenMP threads of the suite                        default 1
#   --filter REGEX    only the suite scenarios matching REGEX
#   --threshold PCT   compare's regression threshold [percent]           default 5
#   --alpha A         compare's significance level                       default 0.05
#   --jobs J          build parallelism                                  default nproc
#   --keep            keep the git worktrees (default: removed at exit; DIR keeps the JSON)
# Exit status: that of `bench compare` (0 no regression, 1 regression, 2 bad input), or 2 when
# this script fails (bad argument, unknown revision, build failure).
set -euo pipefail

die() {
  echo "compare_revisions.sh: ERROR: $*" >&2
  exit 2
}
usage() {
  sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'
}

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
REPS=5
OUT=
SUITE_ARGS=()
COMPARE_ARGS=()
JOBS=$(nproc)
KEEP=0
REVS=()

while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions | --out | --threads | --filter | --threshold | --alpha | --jobs)
      [ $# -ge 2 ] || die "option $1 needs a value"
      case "$1" in
        --repetitions) REPS=$2 ;;
        --out) OUT=$2 ;;
        --threads | --filter) SUITE_ARGS+=("$1" "$2") ;;
        --threshold | --alpha) COMPARE_ARGS+=("$1" "$2") ;;
        --jobs) JOBS=$2 ;;
      esac
      shift 2
      ;;
    --quick)
      SUITE_ARGS+=(--quick)
      shift
      ;;
    --keep)
      KEEP=1
      shift
      ;;
    -h | --help)
      usage
      exit 0
      ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *)
      REVS+=("$1")
      shift
      ;;
  esac
done

# ---- checks, before anything is built
[ ${#REVS[@]} -eq 2 ] || die "need BASE_REV and NEW_REV (see --help)"
posint() { [[ $1 =~ ^[0-9]+$ ]] && [ "$1" -ge 1 ]; }
posint "$REPS" || die "--repetitions must be >= 1 (got '$REPS')"
posint "$JOBS" || die "--jobs must be >= 1 (got '$JOBS')"
command -v python3 >/dev/null 2>&1 || die "python3 not found (it merges the JSON files)"
git -C "$REPO" rev-parse --git-dir >/dev/null 2>&1 || die "$REPO is not a git checkout"

# key REV: WORKTREE, or the full commit hash; refuses revisions without `bench suite`
key() {
  if [ "$1" = WORKTREE ]; then
    echo WORKTREE
    return
  fi
  local hash
  hash=$(git -C "$REPO" rev-parse --verify --quiet "$1^{commit}") || die "unknown revision '$1'"
  git -C "$REPO" grep -q -F '"suite"' "$hash" -- apps/ \
    || die "revision '$1' ($hash) predates 'tonerdem bench suite'; use revisions at or after" \
      "the commit that added it, or WORKTREE"
  echo "$hash"
}
BASE_KEY=$(key "${REVS[0]}")
NEW_KEY=$(key "${REVS[1]}")

OUT=${OUT:-${TMPDIR:-/tmp}/tonerdem_compare_$(date +%Y%m%d-%H%M%S)-$$}
mkdir -p "$OUT/runs" || die "cannot create '$OUT'"
OUT=$(cd "$OUT" && pwd)
WORKTREES=()
# shellcheck disable=SC2317  # called by the trap
cleanup() {
  [ "$KEEP" -eq 1 ] && return
  for wt in "${WORKTREES[@]}"; do git -C "$REPO" worktree remove --force "$wt" || true; done
}
trap cleanup EXIT

# build KEY: prints the path of the tonerdem binary of that revision
build() {
  local src bld
  if [ "$1" = WORKTREE ]; then
    src=$REPO
    bld=$OUT/build-WORKTREE
  else
    src=$OUT/src-${1:0:12}
    bld=$src/build
    if [ ! -d "$src" ]; then
      git -C "$REPO" worktree add --detach "$src" "$1" >&2 || die "git worktree add $1 failed"
    fi
    WORKTREES+=("$src")
  fi
  echo "compare_revisions.sh: building $1 in $bld ..." >&2
  {
    cmake -S "$src" -B "$bld" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTONERDEM_BUILD_TESTS=OFF \
      && cmake --build "$bld" --target tonerdem -j "$JOBS"
  } >"$OUT/build-${1:0:12}.log" 2>&1 || die "build of $1 failed (log: $OUT/build-${1:0:12}.log)"
  "$bld/apps/tonerdem" bench suite --help >/dev/null 2>&1 \
    || die "the tonerdem of $1 has no 'bench suite'"
  echo "$bld/apps/tonerdem"
}
# the worktrees are added here, not in a subshell, so that cleanup sees them
build "$BASE_KEY" >"$OUT/base.bin"
BASE_BIN=$(cat "$OUT/base.bin")
if [ "$NEW_KEY" = "$BASE_KEY" ]; then
  NEW_BIN=$BASE_BIN
else
  build "$NEW_KEY" >"$OUT/new.bin"
  NEW_BIN=$(cat "$OUT/new.bin")
fi
rm -f "$OUT/base.bin" "$OUT/new.bin"

for ((i = 1; i <= REPS; i++)); do
  for side in base new; do
    bin=$BASE_BIN
    [ "$side" = new ] && bin=$NEW_BIN
    echo "compare_revisions.sh: repetition $i/$REPS: $side ..." >&2
    "$bin" bench suite --repetitions 1 "${SUITE_ARGS[@]}" --json "$OUT/runs/$side-$i.json" \
      >>"$OUT/runs/$side.log" 2>&1 || die "suite of $side failed (log: $OUT/runs/$side.log)"
  done
done

# merge SIDE OUTFILE: the repetitions of runs/SIDE-*.json in one GB JSON file (context of the
# first; repetitions and repetition_index renumbered per run_name; aggregates dropped)
merge() {
  python3 - "$2" "$OUT"/runs/"$1"-*.json <<'EOF'
import json, sys
out, files = sys.argv[1], sys.argv[2:]
docs = [json.load(open(f)) for f in files]
reps = [b for d in docs for b in d["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
count = {}
for b in reps:
    b["repetition_index"] = count.get(b["run_name"], 0)
    count[b["run_name"]] = b["repetition_index"] + 1
for b in reps:
    b["repetitions"] = count[b["run_name"]]
reps.sort(key=lambda b: list(count).index(b["run_name"]))
json.dump({"context": docs[0]["context"], "benchmarks": reps}, open(out, "w"), indent=2)
EOF
}
merge base "$OUT/BASE.json"
merge new "$OUT/NEW.json"

echo "compare_revisions.sh: BASE ${REVS[0]} ($BASE_KEY), NEW ${REVS[1]} ($NEW_KEY)," \
  "$REPS interleaved repetitions, loadavg $(cut -d' ' -f1-3 /proc/loadavg); files in $OUT" \
  | tee "$OUT/compare.txt"
status=0
"$NEW_BIN" bench compare "$OUT/BASE.json" "$OUT/NEW.json" "${COMPARE_ARGS[@]}" \
  | tee -a "$OUT/compare.txt" || status=${PIPESTATUS[0]}
exit "$status"
