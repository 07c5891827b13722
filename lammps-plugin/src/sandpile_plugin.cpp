/* ----------------------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   Registration of the plugin's styles with LAMMPS (plugin load ...).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "version.h"

#include "compute_sandpile_top.h"
#include "fix_sandpile_continue.h"
#include "fix_sandpile_feed.h"
#include "sandpile_number.h"

#ifndef SANDPILE_VERSION
#define SANDPILE_VERSION "unknown"
#endif

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

static Fix *feed_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixSandpileFeed(lmp, argc, argv);
}

/* ---------------------------------------------------------------------- */

static Fix *continue_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixSandpileContinue(lmp, argc, argv);
}

/* ---------------------------------------------------------------------- */

static Compute *top_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeSandpileTop(lmp, argc, argv);
}

/* ---------------------------------------------------------------------- */

static Command *number_creator(LAMMPS *lmp)
{
  return new SandpileNumber(lmp);
}

/* ---------------------------------------------------------------------- */

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc)regfunc;

  plugin.version = LAMMPS_VERSION;
  plugin.style = "fix";
  plugin.name = "sandpile/feed";
  plugin.info =
      "fix sandpile/feed " SANDPILE_VERSION ": feed a 2D sandpile one disc every T above its top";
  plugin.author = "sandpile-top project";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&feed_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sandpile/continue";
  plugin.info = "fix sandpile/continue " SANDPILE_VERSION
                ": a run continued from a restart goes on as the run that wrote it";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&continue_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sandpile/top";
  plugin.info = "compute sandpile/top " SANDPILE_VERSION
                ": top and left/right kinetic energies of a 2D sandpile";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&top_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "command";
  plugin.name = "sandpile/number";
  plugin.info = "sandpile/number " SANDPILE_VERSION
                ": stop with an error naming an input variable that is not a number";
  plugin.creator.v1 = (lammpsplugin_factory1 *)&number_creator;
  (*register_plugin)(&plugin, lmp);
}
