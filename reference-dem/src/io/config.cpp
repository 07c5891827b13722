// sandpile-dem's command line and config file (CLI11).
#include "io/config.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <memory>

namespace sandpile::dem {

namespace {

std::string trim(const std::string &s)
{
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::string with(std::string s, char from, char to)
{
  for (char &c : s)
    if (c == from) c = to;
  return s;
}

// A config line's problem, before the file's name is known (CLI11 hands the config reader a
// stream only); parse_command_line adds the name.
class ConfigLineError : public ConfigError {
public:
  using ConfigError::ConfigError;
};

// The config file format for CLI11: `key = value` lines become CLI11's items, named as the
// options are (dashes). Each value is checked here, by the same Parameters::set the option
// will call, so that an error names its line.
class KeyValueConfig final : public CLI::Config {
public:
  std::string to_config(const CLI::App *, bool, bool, std::string) const override
  {
    return ""; // --print-config writes Parameters::to_pairs instead
  }

  std::vector<CLI::ConfigItem> from_config(std::istream &in) const override
  {
    std::vector<ConfigLine> lines;
    try {
      lines = read_config_lines(in, "");
    } catch (const ConfigError &e) {
      throw ConfigLineError(e.what());
    }
    std::vector<CLI::ConfigItem> out;
    for (const ConfigLine &l : lines) {
      Parameters scratch;
      try {
        scratch.set(with(l.key, '-', '_'), l.value);
      } catch (const ConfigError &e) {
        throw ConfigLineError(std::to_string(l.line) + ": " + e.what());
      }
      CLI::ConfigItem item;
      item.name = with(l.key, '_', '-');
      item.inputs = {l.value};
      out.push_back(std::move(item));
    }
    return out;
  }
};

// --help lists each option with its value's placeholder and nothing else (CLI11 would add
// "Excludes: ..." to --progress and --quiet).
class Help final : public CLI::Formatter {
public:
  std::string make_option_opts(const CLI::Option *opt) const override
  {
    return opt->get_type_size() == 0 ? "" : " " + opt->get_type_name();
  }
};

// The options, bound to cl. Every key is an option named with dashes; a one-letter alias is
// also a short option (-T, -H, -o) and, as before, a long one (--T, --H).
void add_options(CLI::App &app, CommandLine &cl)
{
  app.description("Reference 2D DEM of the sandpile experiment (Urabe 2005). Grows or continues "
                  "a pile\non a floor of fixed discs, feeding one disc every T at y_top + H, and "
                  "writes the\nseries <output>.top.{txt,h5} (time x_top y_top n_pile top_id "
                  "n_removed, every\ntop_interval) and <output>.energy.{txt,h5} (time K_l K_r, "
                  "every energy_interval).");
  app.formatter(std::make_shared<Help>());
  app.get_formatter()->column_width(36);
  app.set_help_flag("-h,--help", "this text");
  app.add_flag("--version", cl.version, "print the version");
  app.set_config("--config", "", "read 'key = value' lines (keys as below)")
      ->type_name("FILE")
      ->expected(1);
  app.config_formatter(std::make_shared<KeyValueConfig>());
  app.add_flag("--print-config", cl.print_config, "print the resulting parameters and exit");
  auto *progress = app.add_flag_callback(
      "--progress", [&cl] { cl.params.progress = 1; },
      "progress line on stderr (default: if stderr is a terminal)");
  auto *quiet = app.add_flag_callback(
      "--quiet", [&cl] { cl.params.progress = 0; }, "no progress line");
  progress->excludes(quiet);
  for (const Parameters::KeyInfo &k : Parameters::key_infos()) {
    std::string names = "--" + with(k.name, '_', '-');
    if (k.alias.size() == 1)
      names = "-" + k.alias + ",--" + k.alias + "," + names;
    else if (!k.alias.empty())
      names = "--" + k.alias + "," + names;
    app.add_option_function<std::string>(
           names, [&cl, key = k.name](const std::string &v) { cl.params.set(key, v); }, k.help)
        ->type_name(k.value);
  }
  app.footer("Examples:\n"
             "  sandpile-dem --duration 20000 --T 2 --H 20 --save-state pile.ckpt -o grow\n"
             "  sandpile-dem --initial pile.ckpt --transient 2000 --duration 102000 \\\n"
             "      --checkpoint run.ckpt --checkpoint-interval 5000 -o run\n"
             "  (same command) --restart run.ckpt   resumes from the last checkpoint; the series\n"
             "      then equal those of an uninterrupted run bit for bit\n"
             "\n"
             "Options may be written with underscores (--k_n). A config file holds one\n"
             "'key = value' per line, '#' starting a comment; options given on the command\n"
             "line win over it.");
}

} // namespace

std::vector<ConfigLine> read_config_lines(std::istream &in, const std::string &where)
{
  std::vector<ConfigLine> lines;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    // a UTF-8 byte-order mark (some editors write one) is an encoding mark, not part of a key
    if (lineno == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw ConfigError(where + (where.empty() ? "" : ":") + std::to_string(lineno) +
                        ": expected 'key = value'");
    lines.push_back({lineno, trim(line.substr(0, eq)), trim(line.substr(eq + 1))});
    // A key given twice is refused, as on the command line: which value would hold is not
    // what the file says (CLI11 would keep the first). Spellings of one parameter (dashes or
    // underscores, its alias) are one key.
    const auto canonical = [](const std::string &key) {
      const std::string k = with(key, '-', '_');
      for (const Parameters::KeyInfo &info : Parameters::key_infos())
        if (!info.alias.empty() && info.alias == k) return info.name;
      return k;
    };
    const ConfigLine &here = lines.back();
    for (std::size_t i = 0; i + 1 < lines.size(); ++i)
      if (canonical(lines[i].key) == canonical(here.key))
        throw ConfigError(where + (where.empty() ? "" : ":") + std::to_string(lineno) + ": '" +
                          here.key + "' given twice (first on line " +
                          std::to_string(lines[i].line) + " as '" + lines[i].key + " = " +
                          lines[i].value + "'): give each parameter once");
  }
  return lines;
}

void apply_config_file(Parameters &p, const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw ConfigError("--config: cannot open '" + path + "'");
  for (const ConfigLine &l : read_config_lines(in, path)) {
    try {
      p.set(with(l.key, '-', '_'), l.value);
    } catch (const ConfigError &e) {
      throw ConfigError(path + ":" + std::to_string(l.line) + ": " + e.what());
    }
  }
}

CommandLine parse_command_line(const std::vector<std::string> &args)
{
  CommandLine cl;
  CLI::App app("", "sandpile-dem");
  add_options(app, cl);
  // CLI11 knows each option by its dashed name; an underscore in an option's name (--k_n,
  // --k_n=1) is read as a dash. Values are left alone.
  std::vector<std::string> argv;
  for (const std::string &a : args) {
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      const auto eq = a.find('=');
      argv.push_back(with(a.substr(0, eq), '_', '-') +
                     (eq == std::string::npos ? "" : a.substr(eq)));
    } else {
      argv.push_back(a);
    }
  }
  std::reverse(argv.begin(), argv.end()); // CLI11 takes its arguments last first
  try {
    app.parse(argv);
  } catch (const CLI::CallForHelp &) {
    cl.help = true;
  } catch (const CLI::FileError &) {
    throw ConfigError("--config: cannot open '" + app.get_config_ptr()->results().front() + "'");
  } catch (const CLI::ExtrasError &) {
    const std::string a = app.remaining().front();
    if (a.size() > 1 && a[0] == '-')
      throw ConfigError("unknown option '" + a + "' (see sandpile-dem --help for the list)");
    throw ConfigError("unexpected argument '" + a + "' (options start with --, see --help)");
  } catch (const CLI::ParseError &e) {
    throw ConfigError(std::string(e.what()) + " (see sandpile-dem --help)");
  } catch (const ConfigLineError &e) {
    throw ConfigError(app.get_config_ptr()->results().front() + ":" + e.what());
  }
  return cl;
}

std::string usage()
{
  CommandLine cl;
  CLI::App app("", "sandpile-dem");
  add_options(app, cl);
  return app.help();
}

} // namespace sandpile::dem
