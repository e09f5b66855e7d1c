#pragma once
// A small strict JSON reader/writer for the .wdtm manifest (RFC 8259 subset: no comments, no
// trailing commas). Written here rather than taken from a library because the manifest is
// untrusted input (fuzzed) and the runtime has no other JSON needs.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace wdt::detail {

/// One JSON value. Objects keep keys sorted (std::map); duplicate keys are rejected on parse.
struct Json {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Json> array;
  std::map<std::string, Json> object;

  bool is_object() const { return type == Type::Object; }
  bool is_array() const { return type == Type::Array; }
  bool is_string() const { return type == Type::String; }
  bool is_number() const { return type == Type::Number; }
  bool is_null() const { return type == Type::Null; }
  /// Member lookup; nullptr when absent or when this is not an object.
  const Json* find(const std::string& key) const;
};

/// Parses text; on failure throws wdt::Error(file, "manifest", "<problem> at byte N").
/// Nesting deeper than 64 levels is rejected (stack safety on hostile input).
Json parse_json(std::string_view text, const std::string& file);

/// Compact serialisation (keys in sorted order, numbers with 17 significant digits).
std::string dump_json(const Json& v);

}  // namespace wdt::detail
