# Sourced by bench/plugin/run-bench.sh and ranks.sh: grows the ~1000-disc benchmark pile once
# (inputs/sandpile.in -var start grow, T = 3, 3000 time units) into bench-pile.restart of the
# current directory; a pile already there is reused. Needs $lmp and $repo.
if [ ! -f bench-pile.restart ]; then
  echo "$(basename "$0"): growing the benchmark pile (once; a few minutes)"
  "$lmp" -in "$repo/inputs/sandpile.in" -var start grow -var T 3 -var H 20 -var chunk 300 \
    -var grow_max 3000 -var balance 0.8 -var pile bench-pile.tmp.restart -var prefix grow \
    -log grow.log -screen none
  mv bench-pile.tmp.restart bench-pile.restart
  grep "sandpile grow:" grow.log | tail -n 2
fi
