#include "common/parameter_handler.h"

#include "common/json_file.h"
#include "common/text.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <iomanip>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace common {

// ------------------------------------------------------------------------------------ helpers
namespace {

// deal.II's Utilities::trim: blanks (std::isspace) off both ends.
std::string trim_blanks(const std::string& s) {
  std::size_t l = 0, r = s.size();
  while (l < r && std::isspace(static_cast<unsigned char>(s[l])))
    ++l;
  while (r > l && std::isspace(static_cast<unsigned char>(s[r - 1])))
    --r;
  return s.substr(l, r - l);
}

// deal.II's Utilities::split_string_list: trailing spaces off the whole, elements trimmed of
// spaces; a trailing separator does not start an empty element.
std::vector<std::string> split_list(const std::string& s, const std::string& separator) {
  std::string tmp = s;
  while (!tmp.empty() && tmp.back() == ' ')
    tmp.pop_back();
  std::vector<std::string> out;
  while (!tmp.empty()) {
    std::string name = tmp;
    const auto at = tmp.find(separator);
    if (at != std::string::npos) {
      name.erase(at);
      tmp.erase(0, at + separator.size());
    } else {
      tmp.clear();
    }
    while (!name.empty() && name.front() == ' ')
      name.erase(0, 1);
    while (!name.empty() && name.back() == ' ')
      name.pop_back();
    out.push_back(name);
  }
  return out;
}

// deal.II's has_only_whitespace: what is left in the stream is blanks.
bool only_whitespace_left(std::istream& in) {
  char c;
  while (in >> c)
    if (c != ' ' && c != '\t')
      return false;
  return true;
}

std::string normalise_choices(std::string seq) {
  for (auto at = seq.find(" |"); at != std::string::npos; at = seq.find(" |"))
    seq.replace(at, 2, "|");
  for (auto at = seq.find("| "); at != std::string::npos; at = seq.find("| "))
    seq.replace(at, 2, "|");
  return seq;
}

bool is_one_of(const std::string& value, const std::string& sequence) {
  std::size_t begin = 0;
  for (;;) {
    const auto bar = sequence.find('|', begin);
    if (sequence.compare(begin, bar == std::string::npos ? std::string::npos : bar - begin,
                         value) == 0)
      return true;
    if (bar == std::string::npos)
      return false;
    begin = bar + 1;
  }
}

// deal.II's name mangling (alphanumerics kept, every other byte "_xx" in hex; "value" as a
// whole). Only the printed order depends on it: deal.II sorts by the mangled names.
std::string mangle(const std::string& s) {
  static const char hex[] = "0123456789abcdef";
  const bool whole = s == "value";
  std::string u;
  for (const char c : s) {
    if (!whole && std::isalnum(static_cast<unsigned char>(c)) &&
        static_cast<unsigned char>(c) < 128)
      u.push_back(c);
    else {
      u.push_back('_');
      u.push_back(hex[static_cast<unsigned char>(c) / 16]);
      u.push_back(hex[static_cast<unsigned char>(c) % 16]);
    }
  }
  return u;
}

// deal.II's Utilities::break_text_into_lines with ' ' as delimiter.
std::vector<std::string> break_into_lines(const std::string& original, std::size_t width) {
  std::string text = original;
  std::vector<std::string> lines;
  while (!text.empty() && text.back() == ' ')
    text.pop_back();
  while (!text.empty()) {
    while (!text.empty() && text.front() == ' ')
      text.erase(0, 1);
    const auto newline = text.find('\n');
    if (newline != std::string::npos && newline <= width) {
      std::string line(text, 0, newline);
      while (!line.empty() && line.back() == ' ')
        line.pop_back();
      lines.push_back(line);
      text.erase(0, newline + 1);
      continue;
    }
    if (text.size() < width) {
      while (!text.empty() && text.back() == ' ')
        text.pop_back();
      lines.push_back(text);
      text.clear();
    } else {
      int location = static_cast<int>(std::min(width, text.size() - 1));
      for (; location > 0; --location)
        if (text[location] == ' ')
          break;
      if (location == 0)
        for (location = static_cast<int>(std::min(width, text.size() - 1));
             location < static_cast<int>(text.size()); ++location)
          if (text[location] == ' ')
            break;
      std::string line(text, 0, location);
      while (!line.empty() && line.back() == ' ')
        line.pop_back();
      lines.push_back(line);
      text.erase(0, location);
    }
  }
  return lines;
}

// boost::property_tree's JSON string escapes (deal.II's JSON writer): '"', '\\', '/' and the
// control characters; bytes >= 0x80 are written as they are.
// The length of the well-formed UTF-8 sequence at s[i] (2-4 bytes, no overlong form, no
// surrogate, at most U+10FFFF), 0 if the bytes there are not one.
std::size_t utf8_length_at(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const auto cont = [&](std::size_t k) { return k < s.size() && (b(k) & 0xC0) == 0x80; };
  const unsigned char c = b(i);
  if (c >= 0xC2 && c <= 0xDF)
    return cont(i + 1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    if (!cont(i + 1) || !cont(i + 2) || (c == 0xE0 && b(i + 1) < 0xA0) ||
        (c == 0xED && b(i + 1) > 0x9F))
      return 0;
    return 3;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    if (!cont(i + 1) || !cont(i + 2) || !cont(i + 3) || (c == 0xF0 && b(i + 1) < 0x90) ||
        (c == 0xF4 && b(i + 1) > 0x8F))
      return 0;
    return 4;
  }
  return 0;
}

std::string json_escape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    const auto c = static_cast<unsigned char>(ch);
    // JSON is UTF-8: a byte that is not part of a well-formed sequence (a Latin-1 description,
    // a path with a 0xFF byte) is written as U+FFFD, the replacement character, so that the
    // file stays valid JSON (nlohmann's error_handler_t::replace does the same).
    if (c >= 0x80) {
      const std::size_t n = utf8_length_at(s, i);
      if (n == 0) {
        out += "\\ufffd";
      } else {
        out.append(s, i, n);
        i += n - 1;
      }
      continue;
    }
    if (c == 0x20 || c == 0x21 || (c >= 0x23 && c <= 0x2E) || (c >= 0x30 && c <= 0x5B) || c >= 0x5D)
      out += ch;
    else if (ch == '\b')
      out += "\\b";
    else if (ch == '\f')
      out += "\\f";
    else if (ch == '\n')
      out += "\\n";
    else if (ch == '\r')
      out += "\\r";
    else if (ch == '\t')
      out += "\\t";
    else if (ch == '/')
      out += "\\/";
    else if (ch == '"')
      out += "\\\"";
    else if (ch == '\\')
      out += "\\\\";
    else {
      static const char hex[] = "0123456789ABCDEF";
      out += "\\u00";
      out += hex[c / 16];
      out += hex[c % 16];
    }
  }
  return out;
}

std::string join_path(const std::vector<std::string>& path, const std::string& name) {
  std::string s;
  for (const auto& p : path)
    s += p + "/";
  return s + name;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1,
                         prev[j - 1] + (std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                                                std::tolower(static_cast<unsigned char>(b[j - 1]))
                                            ? 0
                                            : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

} // namespace

// ----------------------------------------------------------------------------------- patterns
namespace Patterns {

Integer::Integer(int lower_bound, int upper_bound)
    : lower_(lower_bound)
    , upper_(upper_bound) {}

bool Integer::match(const std::string& value) const {
  std::istringstream in(value);
  int i;
  if (!(in >> i) || !only_whitespace_left(in))
    return false;
  return lower_ > upper_ || (lower_ <= i && i <= upper_);
}

std::string Integer::description() const {
  if (lower_ > upper_)
    return "[Integer]";
  std::ostringstream os;
  os << "[Integer range " << lower_ << "..." << upper_ << " (inclusive)]";
  return os.str();
}

std::unique_ptr<PatternBase> Integer::clone() const {
  return std::make_unique<Integer>(*this);
}

Double::Double(double lower_bound, double upper_bound)
    : lower_(lower_bound)
    , upper_(upper_bound) {}

bool Double::match(const std::string& value) const {
  std::istringstream in(value);
  double d;
  in >> d;
  if (in.fail() || !only_whitespace_left(in))
    return false;
  return lower_ > upper_ || (lower_ <= d && d <= upper_);
}

std::string Double::description() const {
  std::ostringstream os;
  if (lower_ > upper_)
    return "[Double]";
  os << "[Double ";
  if (lower_ == min_double_value)
    os << "-MAX_DOUBLE";
  else
    os << lower_;
  os << "...";
  if (upper_ == max_double_value)
    os << "MAX_DOUBLE";
  else
    os << upper_;
  os << " (inclusive)]";
  return os.str();
}

std::unique_ptr<PatternBase> Double::clone() const {
  return std::make_unique<Double>(*this);
}

Selection::Selection(const std::string& choices)
    : sequence_(normalise_choices(choices)) {}

bool Selection::match(const std::string& value) const {
  // deal.II: blanks before the first and after the last choice do not count.
  std::string seq = sequence_;
  while (!seq.empty() && std::isspace(static_cast<unsigned char>(seq.front())))
    seq.erase(0, 1);
  while (!seq.empty() && std::isspace(static_cast<unsigned char>(seq.back())))
    seq.pop_back();
  return is_one_of(value, seq);
}

std::string Selection::description() const {
  return "[Selection " + sequence_ + " ]";
}

std::unique_ptr<PatternBase> Selection::clone() const {
  return std::make_unique<Selection>(*this);
}

MultipleSelection::MultipleSelection(const std::string& choices)
    : sequence_(normalise_choices(choices)) {
  if (choices.find(',') != std::string::npos)
    throw std::logic_error("Patterns::MultipleSelection('" + choices +
                           "'): a choice may not contain a comma");
}

bool MultipleSelection::match(const std::string& value) const {
  std::string tmp = value;
  while (!tmp.empty()) {
    std::string name = tmp;
    const auto comma = tmp.find(',');
    if (comma != std::string::npos) {
      name.erase(comma);
      tmp.erase(0, comma + 1);
    } else {
      tmp.clear();
    }
    if (!is_one_of(trim_blanks(name), sequence_))
      return false;
  }
  return true;
}

std::string MultipleSelection::description() const {
  return "[MultipleSelection " + sequence_ + " ]";
}

std::unique_ptr<PatternBase> MultipleSelection::clone() const {
  return std::make_unique<MultipleSelection>(*this);
}

Bool::Bool()
    : Selection("true|false") {}

std::string Bool::description() const {
  return "[Bool]";
}

std::unique_ptr<PatternBase> Bool::clone() const {
  return std::make_unique<Bool>();
}

std::string Anything::description() const {
  return "[Anything]";
}

std::unique_ptr<PatternBase> Anything::clone() const {
  return std::make_unique<Anything>();
}

FileName::FileName(FileType type)
    : type_(type) {}

std::string FileName::description() const {
  return type_ == input ? "[FileName (Type: input)]" : "[FileName (Type: output)]";
}

std::unique_ptr<PatternBase> FileName::clone() const {
  return std::make_unique<FileName>(type_);
}

List::List(const PatternBase& pattern,
           unsigned int min_elements,
           unsigned int max_elements,
           const std::string& separator)
    : pattern_(pattern.clone())
    , min_(min_elements)
    , max_(max_elements)
    , separator_(separator) {
  if (min_ > max_ || separator_.empty())
    throw std::logic_error("Patterns::List: min > max or an empty separator");
}

List::List(const List& other)
    : pattern_(other.pattern_->clone())
    , min_(other.min_)
    , max_(other.max_)
    , separator_(other.separator_) {}

bool List::match(const std::string& value) const {
  const auto items = split_list(value, separator_);
  if (items.size() < min_ || items.size() > max_)
    return false;
  return std::all_of(items.begin(), items.end(),
                     [&](const std::string& s) { return pattern_->match(s); });
}

std::string List::description() const {
  std::ostringstream os;
  os << "[List of <" << pattern_->description() << "> of length " << min_ << "..." << max_
     << " (inclusive)";
  if (separator_ != ",")
    os << " separated by <" << separator_ << ">";
  os << "]";
  return os.str();
}

std::unique_ptr<PatternBase> List::clone() const {
  return std::make_unique<List>(*this);
}

} // namespace Patterns

// --------------------------------------------------------------------------- the tree of entries
struct ParameterHandler::Section {
  struct Entry {
    std::string value, default_value, documentation;
    std::unique_ptr<Patterns::PatternBase> pattern;
  };
  std::map<std::string, Entry> entries;
  std::map<std::string, std::unique_ptr<Section>> subsections;

  // Names in deal.II's printed order: by mangled name.
  template <typename Map>
  static std::vector<typename Map::const_pointer> sorted(const Map& m) {
    std::vector<typename Map::const_pointer> v;
    for (const auto& kv : m)
      v.push_back(&kv);
    std::sort(v.begin(), v.end(),
              [](const auto* a, const auto* b) { return mangle(a->first) < mangle(b->first); });
    return v;
  }

  // The declared name closest to a misspelt one (for "did you mean").
  std::string closest(const std::string& name) const {
    std::string best;
    std::size_t best_d = 4;
    auto consider = [&](const std::string& n) {
      const auto d = edit_distance(name, n);
      if (d < best_d)
        best_d = d, best = n;
    };
    for (const auto& kv : entries)
      consider(kv.first);
    for (const auto& kv : subsections)
      consider(kv.first);
    return best;
  }
};

ParameterHandler::ParameterHandler()
    : root_(std::make_unique<Section>()) {}
ParameterHandler::~ParameterHandler() = default;

ParameterHandler::Section& ParameterHandler::current() {
  Section* s = root_.get();
  for (const auto& p : path_)
    s = s->subsections.at(p).get();
  return *s;
}

const ParameterHandler::Section& ParameterHandler::current() const {
  const Section* s = root_.get();
  for (const auto& p : path_)
    s = s->subsections.at(p).get();
  return *s;
}

std::string ParameterHandler::full_name(const std::string& name) const {
  return join_path(path_, name);
}

std::string ParameterHandler::current_path() const {
  std::string s;
  for (const auto& p : path_)
    s += (s.empty() ? "" : "/") + p;
  return s;
}

void ParameterHandler::declare_entry(const std::string& name,
                                     const std::string& default_value,
                                     const Patterns::PatternBase& pattern,
                                     const std::string& documentation,
                                     bool /*has_to_be_set*/) {
  Section& s = current();
  if (s.subsections.count(name))
    throw std::logic_error("parameter '" + full_name(name) +
                           "' declared where a subsection of "
                           "that name exists");
  if (!pattern.match(default_value))
    throw std::logic_error("parameter '" + full_name(name) + "': the default '" + default_value +
                           "' does not match its pattern " + pattern.description());
  auto& e = s.entries[name];
  e.value = e.default_value = default_value;
  e.documentation = documentation;
  e.pattern = pattern.clone();
}

void ParameterHandler::enter_subsection(const std::string& name) {
  Section& s = current();
  if (s.entries.count(name))
    throw std::logic_error("subsection '" + full_name(name) +
                           "' entered where a parameter of "
                           "that name exists");
  auto& sub = s.subsections[name];
  if (!sub)
    sub = std::make_unique<Section>();
  path_.push_back(name);
}

void ParameterHandler::leave_subsection() {
  if (path_.empty())
    throw std::logic_error("ParameterHandler::leave_subsection() at the top level");
  path_.pop_back();
}

bool ParameterHandler::has_entry(const std::string& name) const {
  return current().entries.count(name) > 0;
}

bool ParameterHandler::has_subsection(const std::string& name) const {
  return current().subsections.count(name) > 0;
}

std::string ParameterHandler::get(const std::string& name) const {
  const Section& s = current();
  const auto it = s.entries.find(name);
  if (it == s.entries.end()) {
    std::string msg = "no parameter " + shown_value(full_name(name)) + " is declared";
    if (s.subsections.count(name))
      msg += " (" + shown_value(full_name(name)) + " is a subsection, not an entry)";
    else if (const auto c = s.closest(name); !c.empty())
      msg += " (did you mean '" + printable(full_name(c)) + "'?)";
    throw InputError(msg);
  }
  return it->second.value;
}

long int ParameterHandler::get_integer(const std::string& name) const {
  const std::string v = trim_blanks(get(name));
  errno = 0;
  char* end = nullptr;
  const long int i = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || errno != 0 || *end != '\0')
    throw InputError("parameter '" + full_name(name) + "': the value '" + v +
                     "' is not an integer");
  return i;
}

double ParameterHandler::get_double(const std::string& name) const {
  const std::string v = trim_blanks(get(name));
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || errno != 0 || *end != '\0')
    throw InputError("parameter '" + full_name(name) + "': the value '" + v + "' is not a number");
  return d;
}

bool ParameterHandler::get_bool(const std::string& name) const {
  const std::string v = get(name);
  if (v == "true" || v == "yes")
    return true;
  if (v == "false" || v == "no")
    return false;
  throw InputError("parameter '" + full_name(name) + "': the value '" + v +
                   "' is not a boolean (true or false)");
}

void ParameterHandler::set(const std::string& name, const std::string& value) {
  Section& s = current();
  const auto it = s.entries.find(name);
  if (it == s.entries.end())
    (void)get(name); // throws the message naming the entry
  if (!it->second.pattern->match(value))
    throw InputError("parameter '" + full_name(name) + "': the value " + shown_value(value) +
                     " does not match the pattern " + it->second.pattern->description());
  it->second.value = value;
}

void ParameterHandler::set(const std::string& name, const char* value) {
  set(name, std::string(value));
}

void ParameterHandler::set(const std::string& name, double value) {
  std::ostringstream os;
  os << std::setprecision(16) << value;
  set(name, os.str());
}

void ParameterHandler::set(const std::string& name, long int value) {
  set(name, std::to_string(value));
}

void ParameterHandler::set(const std::string& name, bool value) {
  set(name, std::string(value ? "true" : "false"));
}

// ----------------------------------------------------------------------------------- .prm input
namespace {
bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}
} // namespace

std::size_t ParameterHandler::parse_prm(const std::string& text, const std::string& file) {
  const std::vector<std::string> saved = path_;
  // Which entries this text set, and on which line: a second 'set' of one entry is an error.
  std::map<std::string, std::size_t> set_on_line;
  std::size_t n_set = 0;

  auto scan = [&](std::string line, std::size_t line_no) {
    const std::string original = line;
    const auto here = [&] { return location(file, line_no) + ": "; };
    if (const auto hash = line.find('#'); hash != std::string::npos)
      line.erase(hash);
    std::replace(line.begin(), line.end(), '\t', ' ');
    line = trim_blanks(line);
    if (line.empty())
      return;
    if (starts_with(line, "subsection ") || starts_with(line, "SUBSECTION ")) {
      const std::string name = trim_blanks(line.substr(11));
      if (!has_subsection(name)) {
        std::string msg = here() + "no subsection " + shown_value(full_name(name)) + " is declared";
        if (current().entries.count(name))
          msg += " (" + shown_value(full_name(name)) + " is an entry: 'set " + printable(name) +
                 " = value' inside subsection '" + printable(current_path()) + "')";
        else if (const auto c = current().closest(name); !c.empty())
          msg += " (did you mean '" + printable(full_name(c)) + "'?)";
        throw InputError(msg);
      }
      path_.push_back(name);
    } else if (starts_with(line, "end") || starts_with(line, "END")) {
      if (!trim_blanks(line.substr(3)).empty())
        throw InputError(here() + "unexpected text after 'end': " + shown_value(original));
      if (path_.size() <= saved.size())
        throw InputError(here() + "'end' without a subsection to leave");
      path_.pop_back();
    } else if (starts_with(line, "set ") || starts_with(line, "SET ")) {
      line.erase(0, 4);
      const auto eq = line.find('=');
      if (eq == std::string::npos)
        throw InputError(here() + "expected 'set Name = value', got " + shown_value(original));
      const std::string name = trim_blanks(line.substr(0, eq));
      const std::string value = trim_blanks(line.substr(eq + 1));
      const auto& entries = current().entries;
      const auto it = entries.find(name);
      if (it == entries.end()) {
        std::string msg = here() + "no parameter " + shown_value(full_name(name)) + " is declared";
        if (current().subsections.count(name))
          msg += " (" + shown_value(full_name(name)) + " is a subsection: 'subsection " +
                 printable(name) + "' ... 'end')";
        else if (const auto slash = name.rfind('/');
                 slash != std::string::npos && slash > 0 && slash + 1 < name.size())
          // "set Stop/Initial speed = 300": the --set path syntax inside a file (tenth probe:
          // "no parameter 'Stop/Initial speed'" of a declared parameter).
          msg += " (in a parameter file 'set' names an entry of the subsection it stands in; "
                 "'Section/Entry' is the --set syntax: write 'subsection " +
                 printable(name.substr(0, slash)) + "', 'set " + printable(name.substr(slash + 1)) +
                 " = " + printable(value) + "', 'end')";
        else if (const auto c = current().closest(name); !c.empty())
          msg += " (did you mean '" + printable(full_name(c)) + "'?)";
        throw InputError(msg);
      }
      if (!it->second.pattern->match(value))
        throw InputError(here() + "parameter '" + full_name(name) + "': the value " +
                         shown_value(value) + " does not match the pattern " +
                         it->second.pattern->description());
      const auto [first, inserted] = set_on_line.emplace(full_name(name), line_no);
      if (!inserted)
        throw InputError(here() + "parameter '" + full_name(name) +
                         "' is set a second time (first on line " + std::to_string(first->second) +
                         ")");
      current().entries.find(name)->second.value = value;
      ++n_set;
    } else if (starts_with(line, "include ") || starts_with(line, "INCLUDE ") ||
               line == "include" || line == "INCLUDE") {
      // deal.II opens an included file by its name relative to the working directory (and
      // recurses without limit on a file that includes itself): a run could not be reproduced
      // from the copies in its results folder.
      throw InputError(here() + "'include' is not supported; put the entries into this file (runs "
                                "reproduce from the parameter files they copy)");
    } else {
      throw InputError(here() + "cannot read " + shown_value(original) +
                       ": expected 'subsection Name', 'set Name = value', 'end' or a '#' "
                       "comment");
    }
  };

  try {
    // deal.II's logical lines: each physical line trimmed; one ending in '\' is joined (without
    // the '\') with the next; a logical line counts from its first physical line.
    std::istringstream in(text);
    std::string physical, joined;
    std::size_t n = 0, first = 0;
    bool continued = false;
    while (std::getline(in, physical)) {
      ++n;
      if (!continued)
        first = n;
      physical = trim_blanks(physical);
      continued = !physical.empty() && physical.back() == '\\';
      if (continued)
        physical.pop_back();
      joined += physical;
      if (!continued) {
        scan(joined, first);
        joined.clear();
      }
    }
    if (continued)
      scan(joined, first);
    if (path_ != saved) {
      std::vector<std::string> open(path_.begin() + saved.size(), path_.end());
      throw InputError("parameter file '" + file + "': " + std::to_string(open.size()) +
                       " 'subsection' without its 'end' (still inside '" +
                       join_path(open, "").substr(0, join_path(open, "").size() - 1) +
                       "' at the end of the file)");
    }
  } catch (...) {
    path_ = saved;
    throw;
  }
  return n_set;
}

void ParameterHandler::parse_input_from_string(const std::string& text, const std::string& name) {
  (void)parse_prm(text, name);
}

// ---------------------------------------------------------------------------------- .json input
namespace {
std::size_t
read_json_object(ParameterHandler& prm, const nlohmann::json& object, const std::string& file) {
  std::size_t n = 0;
  for (const auto& [key, value] : object.items()) {
    const std::string here = "parameter file '" + file + "': ";
    const std::string path = join_path({prm.current_path()}, key);
    const std::string shown = prm.current_path().empty() ? key : path;
    if (prm.has_subsection(key)) {
      // deal.II writes an empty subsection as "".
      if (value.is_string() && value.get<std::string>().empty())
        continue;
      if (!value.is_object())
        throw InputError(here + "'" + shown + "' is a subsection: expected an object, got " +
                         std::string(value.type_name()));
      prm.enter_subsection(key);
      try {
        n += read_json_object(prm, value, file);
      } catch (...) {
        prm.leave_subsection();
        throw;
      }
      prm.leave_subsection();
    } else if (prm.has_entry(key)) {
      const nlohmann::json* v = &value;
      // deal.II's full JSON form: {"value": ..., "default_value": ..., "documentation": ...}.
      if (value.is_object() && value.contains("value"))
        v = &value.at("value");
      std::string text;
      if (v->is_string())
        text = v->get<std::string>();
      else if (v->is_number() || v->is_boolean() || v->is_null())
        text = v->dump(); // what the reader before saw: the value as nlohmann writes it
      else
        throw InputError(here + "parameter '" + shown +
                         "': expected a string, number or boolean, got " +
                         std::string(v->type_name()));
      prm.set(key, text);
      ++n;
    } else {
      // Let get() name the entry (with a "did you mean").
      try {
        (void)prm.get(key);
      } catch (const InputError& e) {
        throw InputError(here + "no parameter or subsection " + shown_value(shown) +
                         " is declared" + [&] {
                           const std::string w = e.what();
                           const auto at = w.find(" (did you mean");
                           return at == std::string::npos ? std::string() : w.substr(at);
                         }());
      }
    }
  }
  return n;
}
} // namespace

std::size_t ParameterHandler::parse_json(const std::string& text, const std::string& file) {
  const nlohmann::json j = parse_json_strict(text, "parameter file '" + file + "'", {32});
  if (!j.is_object())
    throw InputError("parameter file '" + file +
                     "': expected a JSON object of subsections at the top level, got " +
                     std::string(j.type_name()));
  const std::vector<std::string> saved = path_;
  try {
    return read_json_object(*this, j, file);
  } catch (const InputError& e) {
    path_ = saved;
    const std::string w = e.what();
    // set() names the parameter but not the file.
    if (w.rfind("parameter file '", 0) == 0)
      throw;
    throw InputError("parameter file '" + file + "': " + w);
  }
}

// ---------------------------------------------------------------------------------------- output
namespace {
void print_text(const ParameterHandler::Section& s,
                bool is_short,
                unsigned int indent,
                std::ostream& out) {
  const std::string pad(indent * 2, ' ');
  const auto entries = ParameterHandler::Section::sorted(s.entries);
  const auto subsections = ParameterHandler::Section::sorted(s.subsections);
  std::size_t longest_name = 0, longest_value = 0;
  for (const auto* e : entries) {
    longest_name = std::max(longest_name, e->first.size());
    longest_value = std::max(longest_value, e->second.value.size());
  }
  bool first_entry = true;
  for (const auto* e : entries) {
    const auto& [name, entry] = *e;
    if (!is_short && !entry.documentation.empty()) {
      if (!first_entry)
        out << '\n';
      first_entry = false;
      for (const auto& line : break_into_lines(entry.documentation, 78 - indent * 2 - 2))
        out << pad << "# " << line << '\n';
    }
    out << pad << "set " << name << std::string(longest_name - name.size() + 1, ' ') << "= "
        << entry.value;
    if (!is_short && entry.value != entry.default_value)
      out << std::string(longest_value - entry.value.size() + 1, ' ')
          << "# default: " << entry.default_value;
    out << '\n';
  }
  if (!is_short && !entries.empty() && !subsections.empty())
    out << "\n\n";
  for (const auto* sub : subsections) {
    out << pad << "subsection " << sub->first << '\n';
    print_text(*sub->second, is_short, indent + 1, out);
    out << pad << "end" << '\n';
    if (!is_short) {
      out << '\n';
      if (indent == 0)
        out << '\n';
    }
  }
}

void print_json(const ParameterHandler::Section& s, unsigned int indent, std::ostream& out) {
  const auto entries = ParameterHandler::Section::sorted(s.entries);
  const auto subsections = ParameterHandler::Section::sorted(s.subsections);
  const std::string inner(4 * (indent + 1), ' ');
  out << "{\n";
  const std::size_t n = entries.size() + subsections.size();
  std::size_t k = 0;
  for (const auto* e : entries) {
    out << inner << '"' << json_escape(e->first) << "\": \"" << json_escape(e->second.value) << '"'
        << (++k < n ? "," : "") << '\n';
  }
  for (const auto* sub : subsections) {
    out << inner << '"' << json_escape(sub->first) << "\": ";
    print_json(*sub->second, indent + 1, out);
    out << (++k < n ? "," : "") << '\n';
  }
  out << std::string(4 * indent, ' ') << '}';
}
} // namespace

std::ostream& ParameterHandler::print_parameters(std::ostream& out, OutputStyle style) const {
  switch (style) {
  case PRM:
    out << "# Listing of Parameters\n# ---------------------\n";
    print_text(*root_, false, 0, out);
    break;
  case ShortPRM:
    print_text(*root_, true, 0, out);
    break;
  case ShortJSON:
    print_json(*root_, 0, out);
    out << '\n';
    break;
  }
  out.flush();
  return out;
}

} // namespace common
