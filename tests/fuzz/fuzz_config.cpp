// Fuzz target: the reference DEM's config-file parser (apply_config_file, Parameters::set)
// and the validation every run does (Parameters::validate, then the Simulation constructor's
// step counts). The input is a config file. It is refused with a ConfigError naming the line
// or the parameter, or it gives parameters whose printed values (to_pairs, as --print-config
// and the checkpoints write them) are read back by Parameters::set to the same parameters,
// and a run on them takes two steps. File names in the config are cleared before the run (the
// fuzzer must not read or write files of its choice), and the floor is capped at 100 discs.
#include "engine/simulation.hpp"
#include "io/config.hpp"

#include "fuzz_input.hpp"

using namespace sandpile::dem;
using sandpile::fuzz::contract_broken;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const std::string path = sandpile::fuzz::write_input("run.conf", data, size);
  Parameters p;
  try {
    apply_config_file(p, path);
    p.validate();
  } catch (const ConfigError &) {
    return 0;
  }
  // The printed parameters read back to the same parameters.
  Parameters back;
  for (const auto &[key, value] : p.to_pairs()) {
    try {
      back.set(key, value);
    } catch (const ConfigError &e) {
      contract_broken("printed value " + key + " = '" + value + "' is refused: " + e.what());
    }
  }
  if (back.to_pairs() != p.to_pairs()) contract_broken("printed parameters read back differently");

  p.initial = p.restart = p.save_state = p.write_final = p.write_lammps_data = "";
  p.dump = p.checkpoint = "";
  p.dump_interval = p.checkpoint_interval = 0.0;
  p.output = sandpile::fuzz::input_dir() + "/unused";
  if (p.floor_discs > 100) p.floor_discs = 100;
  try {
    Simulation sim(p);
    sim.step();
    sim.step();
  } catch (const ConfigError &) {
    // the constructor's own checks (the step counts)
  }
  return 0;
}
