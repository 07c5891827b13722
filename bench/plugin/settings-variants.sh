# shellcheck shell=bash
# Sourced by bench/plugin/settings.sh and settings-stats.sh: the variants of inputs/sandpile.in's
# run settings. all_variants: name | sed script on inputs/sandpile.in | what it sets.
# atom_modify sort is set after the `timestep` line, i.e. after read_restart: LAMMPS 29 Sep 2021's
# read_restart restores the sort frequency and bin size (and the map style and comm_modify's
# mode, cutoff and vel) that the restart file was written with, so a sort setting given before
# it, on the line of `atom_modify map array`, has no effect on a run from a saved pile.
# shellcheck disable=SC2034,SC2016  # used by the scripts that source it; sed's \$ is literal
_v_skin='s/^neighbor        0.2 bin$/neighbor        SKIN bin/'
_v_neigh='s/^neigh_modify    delay 0 every 1 check yes$/neigh_modify    delay DELAY every EVERY check yes/'
_v_sort='s/^timestep        \${dt}$/&\natom_modify     sort SORT/'
_v_newton='s/^newton          off$/newton          on/'
all_variants=(
  "skin-0.1|${_v_skin/SKIN/0.1}|neighbor 0.1 bin"
  "skin-0.3|${_v_skin/SKIN/0.3}|neighbor 0.3 bin"
  "skin-0.5|${_v_skin/SKIN/0.5}|neighbor 0.5 bin"
  "every-5|$(d=${_v_neigh/DELAY/0}; echo "${d/EVERY/5}")|neigh_modify delay 0 every 5 check yes"
  "every-10|$(d=${_v_neigh/DELAY/0}; echo "${d/EVERY/10}")|neigh_modify delay 0 every 10 check yes"
  "every-20|$(d=${_v_neigh/DELAY/0}; echo "${d/EVERY/20}")|neigh_modify delay 0 every 20 check yes"
  "delay-5|$(d=${_v_neigh/DELAY/5}; echo "${d/EVERY/1}")|neigh_modify delay 5 every 1 check yes"
  "sort-off|${_v_sort/SORT/0 0.0}|atom_modify sort 0 0.0 (no sorting)"
  "sort-100|${_v_sort/SORT/100 0.0}|atom_modify sort 100 0.0"
  "sort-10000|${_v_sort/SORT/10000 0.0}|atom_modify sort 10000 0.0"
  "sort-1000-bin-1|${_v_sort/SORT/1000 1.0}|atom_modify sort 1000 1.0"
  "newton-on|$_v_newton|newton on"
  "every-10+newton-on|$(d=${_v_neigh/DELAY/0}; echo "${d/EVERY/10}");$_v_newton|every 10 and newton on"
  "every-10+skin-0.3+newton-on|$(d=${_v_neigh/DELAY/0}; echo "${d/EVERY/10}");${_v_skin/SKIN/0.3};$_v_newton|every 10, skin 0.3, newton on"
)
