/* -*- c++ -*- ----------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   The LAMMPS version the plugin is compiled against, and the calls whose
   form differs between the LAMMPS versions it supports (29 Sep 2021 on):
   - neighbor list requests: neighbor->add_request() from 24 Mar 2022 on,
     neighbor->request() and flags before; by version number
     (SANDPILE_LAMMPS_VERSION, in compute_sandpile_top.cpp);
   - Neighbor::build_one() with or without its preflag, and
     Modify::get_compute_by_id() or find_compute(): told apart by the call
     itself (overload resolution prefers the overload taking int where its
     expression compiles), so no version number is needed (C++11).
------------------------------------------------------------------------- */

#ifndef LMP_SANDPILE_LAMMPS_API_H
#define LMP_SANDPILE_LAMMPS_API_H

#include "version.h"

#include <string>

// SANDPILE_LAMMPS_VERSION = YYYYMMDD: LAMMPS_VERSION_NUMBER where version.h
// defines it, else the number the plugin's CMake reads from version.h
// (SANDPILE_LAMMPS_VERSION_ID; define it by hand for another build, e.g.
// -DSANDPILE_LAMMPS_VERSION_ID=20210929 for LAMMPS_VERSION "29 Sep 2021")

#if defined(LAMMPS_VERSION_NUMBER)
#define SANDPILE_LAMMPS_VERSION LAMMPS_VERSION_NUMBER
#elif defined(SANDPILE_LAMMPS_VERSION_ID)
#define SANDPILE_LAMMPS_VERSION SANDPILE_LAMMPS_VERSION_ID
#else
#error "sandpile plugin: unknown LAMMPS version: define SANDPILE_LAMMPS_VERSION_ID=YYYYMMDD"
#endif

namespace LAMMPS_NS {

class Compute;
class NeighList;

namespace SandpileLammpsApi {

/* ----------------------------------------------------------------------
   build an occasional neighbor list that is not current. LAMMPS skips the
   build when the list was built at or after the step of the last
   reneighboring, by step number. At the setup of a run the atoms are
   exchanged and re-sorted and the perpetual lists rebuilt on the step
   where the previous run ended: a list built on that last step passes
   the test and keeps the old atom indices. Up to mid-2024 build_one()
   takes a preflag, which makes it compare with > instead of >=:
   after_setup = true forces the build on the step of the last setup.
   From mid-2024 on (LAMMPS pull request 4239) LAMMPS rebuilds such a
   list itself and build_one() has no preflag.
------------------------------------------------------------------------- */

template <class N>
auto build_occasional(N *neighbor, NeighList *list, bool after_setup, int)
    -> decltype(neighbor->build_one(list, 1), void())
{
  neighbor->build_one(list, after_setup ? 1 : 0);
}

template <class N> void build_occasional(N *neighbor, NeighList *list, bool, long)
{
  neighbor->build_one(list);
}

template <class N> void build_occasional(N *neighbor, NeighList *list, bool after_setup)
{
  build_occasional(neighbor, list, after_setup, 0);
}

/* ----------------------------------------------------------------------
   the compute with this ID, nullptr if none: Modify::get_compute_by_id()
   where it exists, the index of find_compute() before
------------------------------------------------------------------------- */

template <class M>
auto compute_by_id(M *modify, const std::string &id, int) -> decltype(modify->get_compute_by_id(id))
{
  return modify->get_compute_by_id(id);
}

template <class M> Compute *compute_by_id(M *modify, const std::string &id, long)
{
  int icompute = modify->find_compute(id);
  return icompute < 0 ? nullptr : modify->compute[icompute];
}

template <class M> Compute *compute_by_id(M *modify, const std::string &id)
{
  return compute_by_id(modify, id, 0);
}

} // namespace SandpileLammpsApi
} // namespace LAMMPS_NS

#endif
