#include "app/cli.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace sandpile::cli {

namespace {
bool contains(const std::vector<std::string> &v, const std::string &s)
{
  return std::find(v.begin(), v.end(), s) != v.end();
}
} // namespace

Args::Args(const std::vector<std::string> &argv, const Spec &spec)
{
  for (std::size_t i = 0; i < argv.size(); ++i) {
    std::string a = argv[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2), inline_value;
      bool has_inline = false;
      if (const auto eq = name.find('='); eq != std::string::npos) {
        inline_value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_inline = true;
      }
      if (contains(spec.flags, name)) {
        if (has_inline) throw UsageError("option --" + name + " takes no value");
        flags_[name] = true;
      } else if (contains(spec.valued, name) || contains(spec.repeated, name)) {
        std::string v;
        if (has_inline)
          v = inline_value;
        else if (i + 1 < argv.size())
          v = argv[++i];
        else
          throw UsageError("option --" + name + " needs a value");
        auto &slot = values_[name];
        if (!slot.empty() && !contains(spec.repeated, name))
          throw UsageError("option --" + name + " given twice");
        slot.push_back(v);
      } else {
        throw UsageError("unknown option --" + name);
      }
    } else {
      positional_.push_back(a);
    }
  }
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
