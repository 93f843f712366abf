#include "common/json_file.h"

#include "common/errors.h"
#include "common/file_input_checks.h"

#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace common {

namespace {

using json = nlohmann::json;

// nlohmann's own DOM builder plus the checks: a stack of open containers, each object with the
// keys seen so far, so that a duplicate and the nesting depth are known when they occur.
class StrictHandler {
public:
  StrictHandler(json& root,
                const std::string& text,
                const std::string& name,
                const JsonLimits& limits)
      : dom_(root)
      , text_(text)
      , name_(name)
      , limits_(limits) {}

  bool null() {
    value();
    return dom_.null();
  }
  bool boolean(bool v) {
    value();
    return dom_.boolean(v);
  }
  bool number_integer(json::number_integer_t v) {
    value();
    return dom_.number_integer(v);
  }
  bool number_unsigned(json::number_unsigned_t v) {
    value();
    return dom_.number_unsigned(v);
  }
  bool number_float(json::number_float_t v, const json::string_t& s) {
    value();
    return dom_.number_float(v, s);
  }
  bool string(json::string_t& v) {
    value();
    return dom_.string(v);
  }
  bool binary(json::binary_t& v) {
    value();
    return dom_.binary(v);
  }

  bool start_object(std::size_t n) {
    open(true);
    return dom_.start_object(n);
  }
  bool end_object() {
    frames_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    open(false);
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return dom_.end_array();
  }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second)
      throw InputError(name_ + ": key '" + path() + "' appears twice in the same object (JSON " +
                       "keys must be unique; which value was meant is not known)");
    return dom_.key(k);
  }

  bool parse_error(std::size_t position,
                   const std::string& last_token,
                   const nlohmann::detail::exception& e) {
    // nlohmann's position counts the characters read, the offending one included.
    const std::size_t offset = position > 0 ? position - 1 : 0;
    std::string what = e.what();
    if (e.id == 406) // out_of_range.406: "number overflow parsing '1e999'"
      throw InputError(name_ + ": " + line_and_column(text_, offset) + ": number '" + last_token +
                       "' does not fit a double (magnitude above 1.8e308)");
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
    if (const auto c = what.find(": "); c != std::string::npos)
      what = what.substr(c + 2);
    throw InputError(name_ + ": not valid JSON: " + line_and_column(text_, offset) + ": " + what);
  }

private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;       // current key (objects)
    std::size_t index = 0; // number of elements seen so far (arrays)
  };

  // A value (scalar or container) begins: count it in the enclosing array.
  void value() {
    if (!frames_.empty() && !frames_.back().object)
      ++frames_.back().index;
  }
  void open(bool object) {
    value();
    if (frames_.size() >= limits_.max_depth)
      throw InputError(name_ + ": objects/arrays nested more than " +
                       std::to_string(limits_.max_depth) + " deep at '" + path() +
                       "' (no file of this project nests that deep)");
    frames_.push_back(Frame{object, {}, {}, 0});
  }
  std::string path() const {
    std::string p;
    for (const auto& f : frames_) {
      if (f.object) {
        if (!f.key.empty() || !p.empty())
          p += (p.empty() ? "" : ".") + f.key;
      } else {
        p += "[" + std::to_string(f.index > 0 ? f.index - 1 : 0) + "]";
      }
    }
    return p.empty() ? std::string("(top level)") : p;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const std::string& text_;
  const std::string& name_;
  JsonLimits limits_;
  std::vector<Frame> frames_;
};

} // namespace

std::string line_and_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

nlohmann::json
parse_json_strict(const std::string& text, const std::string& name, const JsonLimits& limits) {
  json root;
  StrictHandler h(root, text, name, limits);
  try {
    json::sax_parse(text, &h);
  } catch (const InputError&) {
    throw;
  } catch (const json::exception& e) {
    // Errors raised by the DOM builder itself (e.g. excessive sizes): still a bad file.
    throw InputError(name + ": not valid JSON: " + e.what());
  }
  return root;
}

nlohmann::json read_json_file(const std::filesystem::path& file, const JsonLimits& limits) {
  require_regular_file(file, "file");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError("cannot open '" + file.string() + "' (missing or unreadable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad())
    throw InputError("reading '" + file.string() + "' failed");
  return parse_json_strict(ss.str(), file.string(), limits);
}

} // namespace common
