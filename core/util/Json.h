// SPDX-License-Identifier: MIT
#pragma once
// tessera::util::Json - a small, strict JSON value, reader and writer (RFC 8259) for the scene file,
// presets and sessions. Reading is nlohmann-json's parser (its SAX events, in Json.cpp; no nlohmann type
// leaks out of this header), with what this format adds on top: file order, no repeated keys, a depth
// limit and messages with line:column.
//
// Values: null, boolean, number (always a double), string (UTF-8), array, object. Objects keep their
// keys in file order; a key given twice is a parse error, as is anything RFC 8259 does not allow
// (comments, trailing commas, single quotes, NaN, leading zeros, control characters or invalid UTF-8 in
// strings, text after the value). A UTF-8 byte order mark at the very start is skipped. Parse errors are
// util::Error(sourceName, "line:column", "expected ..., found ...").
// Limits: nesting deeper than kMaxDepth is refused (hostile input cannot exhaust the stack); numbers
// outside the double range are refused; integers above 2^53 lose precision like in any double-based
// JSON reader.
// dump() pretty-prints with a two-space indent; arrays holding only scalars go on one line. Numbers are
// written in the shortest form that reads back to the same double, so parse(dump(v)) == v exactly;
// NaN and infinities cannot be written (util::Error).
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace tessera::util {

class Json {
 public:
  enum class Type { Null, Bool, Number, String, Array, Object };
  using Array = std::vector<Json>;
  using Member = std::pair<std::string, Json>;
  using Object = std::vector<Member>;

  static constexpr int kMaxDepth = 256;

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : value_(b) {}
  template <typename T>
  requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) Json(T n) : value_(static_cast<double>(n)) {}
  Json(std::string s) : value_(std::move(s)) {}
  Json(std::string_view s) : value_(std::string(s)) {}
  Json(const char* s) : value_(std::string(s)) {}
  Json(Array a) : value_(std::move(a)) {}
  Json(Object o) : value_(std::move(o)) {}
  static Json array() { return Json(Array{}); }
  static Json object() { return Json(Object{}); }

  Type type() const { return static_cast<Type>(value_.index()); }
  bool isNull() const { return type() == Type::Null; }
  bool isBool() const { return type() == Type::Bool; }
  bool isNumber() const { return type() == Type::Number; }
  bool isString() const { return type() == Type::String; }
  bool isArray() const { return type() == Type::Array; }
  bool isObject() const { return type() == Type::Object; }

  // Accessors throw util::Error("<json>", "", "expected a number, found a string") on a type mismatch.
  bool asBool() const;
  double asNumber() const;
  const std::string& asString() const;
  const Array& asArray() const;
  Array& asArray();
  const Object& asObject() const;
  Object& asObject();

  // The member's value, or nullptr when this is not an object or has no such key.
  const Json* find(std::string_view key) const;
  // Object: replaces the value of an existing key or appends a new member. Array: appends.
  void set(std::string key, Json value);
  void push(Json value);

  // "null", "a boolean", "a number", "a string", "an array", "an object" - for error messages.
  static std::string_view describe(Type t);
  // Shortest decimal text that parses back to exactly v (std::to_chars); util::Error if v is not finite.
  static std::string formatNumber(double v);

  static Json parse(std::string_view text, const std::string& sourceName = "<json>");
  std::string dump() const;

  bool operator==(const Json& other) const = default;

 private:
  void dumpTo(std::string& out, int indent) const;

  // The index order matches Type.
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> value_;
};

}  // namespace tessera::util
