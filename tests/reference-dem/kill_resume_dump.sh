#!/usr/bin/env bash
# A run with a dump killed (SIGKILL) after a checkpoint, its dump then cut mid-frame as a kill
# inside a write leaves it, resumed with --restart: the dump must be byte for byte the dump of
# the same run uninterrupted, and its series too. Before the checkpoint recorded the dump's
# size, the resumed run appended to what the killed one had left: the frames since the
# checkpoint twice (time going back) after a half frame, which every reader refuses.
#   kill_resume_dump.sh SANDPILE_DEM SANDPILE_ANALYZE WORKDIR
set -euo pipefail
dem=$1
analyze=$2
work=$3
fail() { echo "kill_resume_dump: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
args=(--duration 400 -T 2 -H 5 --seed 5 --quiet --dump-interval 0.5 --checkpoint-interval 100)
"$dem" "${args[@]}" --dump ref.dump --checkpoint ref.ckpt -o ref 2> ref.txt || fail "$(cat ref.txt)"
"$dem" "${args[@]}" --dump run.dump --checkpoint run.ckpt -o run 2> run.txt &
pid=$!
# killed once the first checkpoint is written and the dump has grown past it
for _ in $(seq 1 1000); do
  if [ -s run.ckpt ] && [ "$(stat -c %s run.dump)" -gt $(( $(stat -c %s ref.dump) / 4 + 100000 )) ]; then
    break
  fi
  kill -0 "$pid" 2> /dev/null || break
  sleep 0.01
done
kill -KILL "$pid" 2> /dev/null || fail "the run ended before it could be killed: the test checked nothing"
wait "$pid" 2> /dev/null || true
[ -s run.ckpt ] || fail "killed before its first checkpoint"
[ ! -e run.top.txt ] || fail "the killed run wrote its series"
# a frame cut short, as a kill inside a write leaves it
printf 'ITEM: TIMESTEP\n999999\nITEM: NUMBER OF ATOMS\n12\nITEM: BOX BOUNDS mm mm pp\n-0.' >> run.dump
"$dem" "${args[@]}" --dump run.dump --checkpoint run.ckpt -o run --restart run.ckpt 2> resume.txt ||
  fail "the resumed run failed: $(cat resume.txt)"
cmp ref.dump run.dump || fail "the resumed run's dump differs from the uninterrupted run's"
for kind in top energy; do # the rows (the headers name their own dump file)
  cmp <(grep -v '^#' ref.$kind.txt) <(grep -v '^#' run.$kind.txt) || fail "the $kind series differ"
done
"$analyze" recompute run.dump --prefix recomputed > recompute.txt 2>&1 ||
  fail "the dump does not read back: $(cat recompute.txt)"
grep -q "run.dump: cut back by [0-9]* bytes to its size at the checkpoint" resume.txt ||
  fail "the resumed run does not say it cut the dump back: $(cat resume.txt)"
echo "kill_resume_dump: dump and series of the resumed run byte-identical to the uninterrupted run's"
