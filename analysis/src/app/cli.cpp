// sandpile-analyze's command-line parsing (CLI11): options, switches and positionals checked
// against each subcommand's spec.
#include "app/cli.hpp"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>

namespace sandpile::cli {

Args::Args(const std::vector<std::string> &argv, const Spec &spec)
{
  CLI::App app;
  app.set_help_flag(); // --help is answered before a subcommand parses (app/main.cpp)
  std::map<std::string, std::vector<std::string>> given;
  for (const std::string &name : spec.valued)
    app.add_option("--" + name, given[name])->expected(1)->allow_extra_args(false);
  for (const std::string &name : spec.repeated)
    app.add_option("--" + name, given[name])->allow_extra_args(false); // one value each time
  for (const std::string &name : spec.flags)
    app.add_flag("--" + name); // a value (--hann=1) is refused below
  app.add_option("arguments", positional_);
  for (const std::string &a : argv)
    for (const std::string &name : spec.flags)
      if (a.rfind("--" + name + "=", 0) == 0)
        throw UsageError("option --" + name + " takes no value");
  std::vector<std::string> reversed(argv.rbegin(), argv.rend()); // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::ExtrasError &) {
    throw UsageError("unknown option " + app.remaining().front());
  } catch (const CLI::ParseError &e) {
    throw UsageError(e.what());
  }
  for (auto &[name, values] : given)
    if (!values.empty()) values_[name] = std::move(values);
  for (const std::string &name : spec.flags)
    if (app.count("--" + name) > 0) flags_[name] = true;
}

bool Args::flag(const std::string &name) const
{
  return flags_.count(name) > 0;
}

std::optional<std::string> Args::value(const std::string &name) const
{
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::values(const std::string &name) const
{
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<double> Args::number(const std::string &name) const
{
  const auto v = value(name);
  if (!v) return std::nullopt;
  double x = 0;
  const auto res = std::from_chars(v->data(), v->data() + v->size(), x);
  if (res.ec != std::errc() || res.ptr != v->data() + v->size() || !std::isfinite(x))
    throw UsageError("option --" + name + ": '" + *v + "' is not a number");
  return x;
}

std::optional<std::size_t> Args::count(const std::string &name) const
{
  const auto v = value(name);
  if (!v) return std::nullopt;
  unsigned long long x = 0;
  const auto res = std::from_chars(v->data(), v->data() + v->size(), x);
  if (res.ec != std::errc() || res.ptr != v->data() + v->size())
    throw UsageError("option --" + name + ": '" + *v + "' is not a non-negative integer");
  return static_cast<std::size_t>(x);
}

} // namespace sandpile::cli
