// A small JSON reader (objects, arrays, strings, numbers kept as text,
// booleans, null) for test vectors and the JSON-lines batch modes.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace psp {

struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
  bool boolean = false;
  std::string text;  // the number's literal text, or the string's value
  std::vector<JsonValue> items;
  std::map<std::string, JsonValue> fields;

  const JsonValue& operator[](const std::string& key) const;  // throws if absent
  bool has(const std::string& key) const { return fields.count(key) > 0; }
  long long as_int() const;
  const std::string& as_string() const;
};

// Throws std::invalid_argument("offset N: what") on malformed input.
JsonValue parse_json(const std::string& text);

}  // namespace psp
