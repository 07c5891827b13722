// Text time series: reader (columns by name from the last comment line before the data) and
// an atomic writer with round-trip exact doubles.
#include <sandpile/series.hpp>

#include <sandpile/io/atomic_output.hpp>
#include <sandpile/io/mapped_file.hpp>
#include <sandpile/io/quoted.hpp>
#include <sandpile/number.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <string_view>

namespace sandpile {

namespace {

bool is_space(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view trim(std::string_view s)
{
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string> split_words(std::string_view s)
{
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) words.emplace_back(s.substr(start, i - start));
  }
  return words;
}

// "# key: value" -> (key, value) if the comment has that form: key is one word ending in ':'.
bool parse_parameter(std::string_view comment, std::string &key, std::string &value)
{
  comment = trim(comment);
  const auto colon = comment.find(':');
  if (colon == std::string_view::npos || colon == 0) return false;
  const std::string_view k = comment.substr(0, colon);
  for (char c : k)
    if (is_space(c)) return false;
  key = std::string(k);
  value = std::string(trim(comment.substr(colon + 1)));
  return true;
}

} // namespace

Series read_series_text(const std::string &path)
{
  std::optional<MappedFile> file;
  try {
    file.emplace(path);
  } catch (const std::runtime_error &e) {
    throw SeriesError(e.what());
  }
  std::string_view text = file->view();
  // a UTF-8 byte-order mark (some editors write one) is an encoding mark, not data
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  if (trim(text).empty()) throw SeriesError(path + ": empty file (no header, no data)");

  Series s;
  s.source = path;
  std::string last_comment;
  bool have_comment = false;
  bool in_data = false;
  std::size_t line_no = 0;
  const char *p = text.data();
  const char *const end = p + text.size();
  std::size_t ncol = 0;
  while (p < end) {
    const char *eol =
        static_cast<const char *>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const bool cut = !eol;
    if (!eol) eol = end;
    ++line_no;
    std::string_view line(p, static_cast<std::size_t>(eol - p));
    p = eol + 1;
    const std::string_view content = trim(line);
    if (content.empty()) continue;
    // Every writer ends each line with a newline: a last line without one was cut short (a
    // full disk, a writer stopped mid-row), and its last number may be cut too ("0.76076" of
    // "0.7607694291") yet still read as a number.
    if (cut)
      throw SeriesError(path + ":" + std::to_string(line_no) +
                        ": the last line has no newline: the file was cut short while it was "
                        "written (a full disk, a stopped run?)");
    if (content.front() == '#') {
      const std::string_view comment = content.substr(1);
      if (!in_data) {
        std::string key, value;
        if (parse_parameter(comment, key, value)) {
          for (std::size_t k = 0; k < s.parameters.size(); ++k)
            if (s.parameters[k].first == key)
              throw SeriesError(path + ":" + std::to_string(line_no) + ": parameter '" + key +
                                "' given twice in the header (first: '" +
                                quoted_input(s.parameters[k].second) + "', here: '" +
                                quoted_input(value) + "'): which one holds is not known");
          s.parameters.emplace_back(key, value);
        }
        last_comment = std::string(trim(comment));
        have_comment = true;
      }
      continue;
    }
    if (!in_data) {
      if (!have_comment)
        throw SeriesError(path + ":" + std::to_string(line_no) +
                          ": data before any header: the last '#' line before the data must "
                          "name the columns");
      s.names = split_words(last_comment);
      if (s.names.empty())
        throw SeriesError(path + ":" + std::to_string(line_no) + ": empty column header");
      std::set<std::string> seen;
      for (const auto &n : s.names)
        if (!seen.insert(n).second)
          throw SeriesError(path + ": column '" + n + "' appears twice in the header");
      ncol = s.names.size();
      s.columns.assign(ncol, {});
      const std::size_t estimate = text.size() / (line.size() + 1) + 1;
      for (auto &c : s.columns) c.reserve(estimate);
      in_data = true;
    }
    // One data row: exactly ncol finite numbers.
    const char *q = content.data();
    const char *const qend = q + content.size();
    std::size_t field = 0;
    while (q < qend) {
      while (q < qend && is_space(*q)) ++q;
      if (q >= qend) break;
      const char *start = q;
      while (q < qend && !is_space(*q)) ++q;
      if (field >= ncol) {
        std::size_t count = field;
        const char *r = q;
        while (r < qend) {
          while (r < qend && is_space(*r)) ++r;
          if (r >= qend) break;
          while (r < qend && !is_space(*r)) ++r;
          ++count;
        }
        throw SeriesError(path + ":" + std::to_string(line_no) + ": expected " +
                          std::to_string(ncol) + " fields (" + last_comment + "), found " +
                          std::to_string(count + 1));
      }
      double v = 0;
      const char *num = (*start == '+') ? start + 1 : start;
      const auto res = std::from_chars(num, q, v);
      if (res.ec != std::errc() || res.ptr != q) {
        if (res.ec == std::errc::result_out_of_range)
          throw SeriesError(path + ":" + std::to_string(line_no) + ": value '" +
                            quoted_input({start, std::size_t(q - start)}) + "' in column '" +
                            s.names[field] + "' is out of the range of a double");
        throw SeriesError(path + ":" + std::to_string(line_no) + ": field '" +
                          quoted_input({start, std::size_t(q - start)}) + "' in column '" +
                          s.names[field] + "' is not a number");
      }
      if (!std::isfinite(v))
        throw SeriesError(path + ":" + std::to_string(line_no) + ": value '" +
                          quoted_input({start, std::size_t(q - start)}) + "' in column '" +
                          s.names[field] + "' is not finite");
      s.columns[field].push_back(v);
      ++field;
    }
    if (field != ncol)
      throw SeriesError(path + ":" + std::to_string(line_no) + ": expected " +
                        std::to_string(ncol) + " fields (" + last_comment + "), found " +
                        std::to_string(field));
  }
  if (!in_data) throw SeriesError(path + ": no data rows after the header");
  return s;
}

void write_series_text(const std::string &path, const Series &s)
{
  if (s.names.size() != s.columns.size())
    throw SeriesError(path + ": series has " + std::to_string(s.names.size()) + " names but " +
                      std::to_string(s.columns.size()) + " columns");
  const std::size_t n = s.rows();
  for (std::size_t c = 0; c < s.columns.size(); ++c)
    if (s.columns[c].size() != n)
      throw SeriesError(path + ": column '" + s.names[c] + "' has " +
                        std::to_string(s.columns[c].size()) + " rows, expected " +
                        std::to_string(n));
  for (const auto &name : s.names)
    if (name.empty() || name.find_first_of(" \t\r\n") != std::string::npos)
      throw SeriesError(path + ": column name '" + name + "' is empty or contains whitespace");

  for (std::size_t i = 0; i < s.parameters.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (s.parameters[k].first == s.parameters[i].first)
        throw SeriesError(path + ": parameter '" + s.parameters[i].first +
                          "' appears twice; a series gives each parameter once");
  std::string out;
  out.reserve(64 + n * s.names.size() * 16);
  for (const auto &[key, value] : s.parameters) {
    if (key.empty() || key.find_first_of(" \t\r\n:") != std::string::npos ||
        value.find_first_of("\r\n") != std::string::npos)
      throw SeriesError(path + ": parameter '" + key + "' cannot be written as '# key: value'");
    out += "# " + key + ": " + value + "\n";
  }
  out += "#";
  for (const auto &name : s.names) out += " " + name;
  out += "\n";
  char buf[32];
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < s.columns.size(); ++c) {
      if (c) out += ' ';
      out.append(buf, write_number(buf, buf + sizeof buf, s.columns[c][r]));
    }
    out += '\n';
  }
  try {
    write_file_atomically(path, out);
  } catch (const std::runtime_error &e) {
    throw SeriesError(e.what());
  }
}

} // namespace sandpile
