// Running build/bin/lmp (the plugin-capable LAMMPS of this build) on an input from the tests,
// with its output captured: the helpers declared in lmp_run.hpp.
#include "lmp_run.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <utility>

namespace fs = std::filesystem;

namespace plugin_test {

std::string scratch_dir(const std::string &name)
{
  fs::path dir = fs::path(SANDPILE_TEST_WORKDIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

LmpResult run_lmp(const std::string &dir, const std::string &input, int nprocs,
                  const std::string &args)
{
  {
    std::ofstream in(fs::path(dir) / "in.lmp");
    in << input;
  }
  // OpenMPI as root (CI): allowed explicitly; more ranks than cores: oversubscribe.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  std::string launcher;
  if (nprocs > 1)
    launcher = std::string("\"") + SANDPILE_TEST_MPIEXEC + "\" --oversubscribe -np " +
               std::to_string(nprocs) + " ";
  std::string command = "cd \"" + dir + "\" && " + launcher + "\"" + SANDPILE_TEST_LMP +
                        "\" -in in.lmp -log log.lammps -var plugin \"" + SANDPILE_TEST_PLUGIN +
                        "\" " + args + " > screen.txt 2>&1";
  int status = std::system(command.c_str());
  LmpResult result;
  result.dir = dir;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.output = read_text((fs::path(dir) / "screen.txt").string());
  return result;
}

std::string preamble(int ntypes, bool with_integrator)
{
  std::ostringstream s;
  s << "plugin load ${plugin}\n"
       "units lj\n"
       "dimension 2\n"
       "atom_style sphere\n"
       "atom_modify map array\n"
       "comm_modify vel yes\n"
       "boundary m m p\n"
       "region box block -45 45 -3 30 -0.5 0.5\n"
       "create_box "
    << ntypes
    << " box\n"
       "variable i loop 80\n"
       "label floor_loop\n"
       "create_atoms 1 single $(-40.5+v_i) 0.0 0.0\n"
       "next i\n"
       "jump SELF floor_loop\n"
       "set type 1 diameter 1.0\n"
       "set type 1 mass 1.0\n"
       "group floor type 1\n"
       "group mobile empty\n"
       "timestep 0.001\n"
       "pair_style granular\n"
       "pair_coeff * * hooke 5000.0 100.0 tangential linear_history 1000.0 0.0 0.5 "
       "damping mass_velocity limit_damping cutoff 1.0\n"
       "neighbor 0.2 bin\n"
       "neigh_modify delay 0 every 1 check yes\n"
       "thermo_modify norm no\n";
  if (with_integrator)
    s << "fix integrate mobile nve/sphere disc\n"
         "fix gravity mobile gravity 1.0 vector 0 -1 0\n";
  s << "fix plane all enforce2d\n"
       "compute top mobile sandpile/top\n";
  return s.str();
}

std::string read_text(const std::string &path)
{
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::map<std::string, double> read_results(const std::string &output)
{
  std::map<std::string, double> r;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag, key;
    double value;
    if (words >> tag >> key >> value && tag == "RESULT") r[key] = value;
  }
  return r;
}

sandpile::DumpSnapshot read_last_snapshot(const std::string &path)
{
  sandpile::DumpReader reader(path);
  sandpile::DumpSnapshot last, next;
  bool any = false;
  while (reader.next(next)) {
    std::swap(last, next);
    any = true;
  }
  if (!any) throw std::runtime_error(path + ": no snapshot in the dump");
  return last;
}

std::map<long, std::size_t> index_by_id(const sandpile::DumpSnapshot &snap)
{
  std::map<long, std::size_t> index;
  for (std::size_t i = 0; i < snap.discs.id.size(); i++) index[snap.discs.id[i]] = i;
  return index;
}

std::vector<long> dumped_ids(const std::string &path)
{
  sandpile::DumpReader reader(path);
  std::set<long> ids;
  for (sandpile::DumpSnapshot snap; reader.next(snap);)
    ids.insert(snap.discs.id.begin(), snap.discs.id.end());
  return {ids.begin(), ids.end()};
}

} // namespace plugin_test
