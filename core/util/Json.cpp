// SPDX-License-Identifier: MIT
#include "core/util/Json.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <system_error>

#include "core/util/Error.h"

namespace tessera::util {
namespace {

[[noreturn]] void typeMismatch(Json::Type expected, Json::Type found) {
  throw Error(
      "<json>", "",
      "expected " + std::string(Json::describe(expected)) + ", found " + std::string(Json::describe(found)));
}

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

std::string quoted(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '\'';
  out += s;
  out += '\'';
  return out;
}

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}

// Recursive descent over the text. The position is kept as an offset only; line and column are computed
// from it when an error is reported, so the happy path pays nothing for them.
class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  Json parseDocument() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    skipSpace();
    Json v = parseValue(0);
    skipSpace();
    if (pos_ < text_.size())
      fail("expected the end of the input after the top-level value, found " + found());
    return v;
  }

 private:
  [[noreturn]] void failAt(std::size_t at, const std::string& reason) const {
    int line = 1, column = 1;
    for (std::size_t i = 0; i < at && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw Error(source_, std::to_string(line) + ":" + std::to_string(column), reason);
  }
  [[noreturn]] void fail(const std::string& reason) const { failAt(pos_, reason); }

  // What sits at the current position, for "found ..." in messages.
  std::string found() const {
    if (pos_ >= text_.size()) return "the end of the input";
    const unsigned char c = static_cast<unsigned char>(text_[pos_]);
    if (std::isalpha(c)) {
      std::size_t end = pos_;
      while (end < text_.size() && end - pos_ < 24 && std::isalnum(static_cast<unsigned char>(text_[end])))
        ++end;
      return quoted(text_.substr(pos_, end - pos_));
    }
    if (c >= 0x20 && c < 0x7F) return quoted(std::string_view(&text_[pos_], 1));
    if (c == '\n') return "a line break";
    static const char* hex = "0123456789abcdef";
    return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
  }

  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return atEnd() ? '\0' : text_[pos_]; }

  void skipSpace() {
    while (!atEnd()) {
      const char c = text_[pos_];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
      ++pos_;
    }
  }

  void expect(char c, const char* what) {
    if (peek() != c || atEnd()) fail(std::string("expected ") + what + ", found " + found());
    ++pos_;
  }

  Json parseValue(int depth) {
    if (atEnd()) fail("expected a value, found the end of the input");
    switch (text_[pos_]) {
      case '{':
        return parseObject(depth + 1);
      case '[':
        return parseArray(depth + 1);
      case '"':
        return Json(parseString());
      case 't':
        return parseLiteral("true", Json(true));
      case 'f':
        return parseLiteral("false", Json(false));
      case 'n':
        return parseLiteral("null", Json(nullptr));
      default:
        break;
    }
    if (text_[pos_] == '-' || isDigit(text_[pos_])) return Json(parseNumber());
    fail("expected a value (object, array, string, number, true, false or null), found " + found());
  }

  Json parseLiteral(std::string_view word, Json value) {
    if (text_.substr(pos_, word.size()) != word) fail("expected a value, found " + found());
    const std::size_t end = pos_ + word.size();
    if (end < text_.size() && std::isalnum(static_cast<unsigned char>(text_[end])))
      fail("expected a value, found " + found());
    pos_ = end;
    return value;
  }

  void enter(int depth) const {
    if (depth > Json::kMaxDepth)
      fail("nesting deeper than " + std::to_string(Json::kMaxDepth) + " levels is not supported");
  }

  Json parseArray(int depth) {
    enter(depth);
    ++pos_;  // '['
    Json::Array items;
    skipSpace();
    if (peek() == ']' && !atEnd()) {
      ++pos_;
      return Json(std::move(items));
    }
    for (;;) {
      skipSpace();
      items.push_back(parseValue(depth));
      skipSpace();
      if (peek() == ',' && !atEnd()) {
        ++pos_;
        skipSpace();
        if (peek() == ']' && !atEnd()) fail("expected a value after ',' (trailing commas are not allowed)");
        continue;
      }
      expect(']', "',' or ']' in an array");
      return Json(std::move(items));
    }
  }

  Json parseObject(int depth) {
    enter(depth);
    ++pos_;  // '{'
    Json::Object members;
    std::vector<std::size_t> keyOffsets;
    skipSpace();
    if (peek() == '}' && !atEnd()) {
      ++pos_;
      return Json(std::move(members));
    }
    for (;;) {
      skipSpace();
      if (peek() != '"' || atEnd()) {
        if (peek() == '}' && !atEnd() && !members.empty())
          fail("expected a key after ',' (trailing commas are not allowed)");
        fail("expected a string key in double quotes, found " + found());
      }
      keyOffsets.push_back(pos_);
      std::string key = parseString();
      skipSpace();
      expect(':', "':' after an object key");
      skipSpace();
      Json value = parseValue(depth);
      members.emplace_back(std::move(key), std::move(value));
      skipSpace();
      if (peek() == ',' && !atEnd()) {
        ++pos_;
        continue;
      }
      expect('}', "',' or '}' in an object");
      break;
    }
    checkDuplicates(members, keyOffsets);
    return Json(std::move(members));
  }

  // Sorting indices keeps this O(n log n) for objects with very many keys.
  void checkDuplicates(const Json::Object& members, const std::vector<std::size_t>& offsets) const {
    if (members.size() < 2) return;
    std::vector<std::size_t> order(members.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return members[a].first < members[b].first; });
    for (std::size_t i = 1; i < order.size(); ++i)
      if (members[order[i]].first == members[order[i - 1]].first)
        failAt(offsets[std::max(order[i], order[i - 1])],
               "duplicate key '" + members[order[i]].first + "' in an object");
  }

  unsigned parseHex4() {
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      if (atEnd()) fail("expected 4 hex digits after \\u, found the end of the input");
      const char c = text_[pos_];
      unsigned d;
      if (c >= '0' && c <= '9')
        d = unsigned(c - '0');
      else if (c >= 'a' && c <= 'f')
        d = unsigned(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        d = unsigned(c - 'A' + 10);
      else
        fail("expected 4 hex digits after \\u, found " + found());
      v = v * 16 + d;
      ++pos_;
    }
    return v;
  }

  // Copies one UTF-8 encoded character, checking it is well formed (no overlong forms, no surrogates,
  // nothing above U+10FFFF).
  void copyUtf8(std::string& out) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text_[i]); };
    const unsigned char c = byte(pos_);
    int extra;
    std::uint32_t cp;
    if (c >= 0xC2 && c <= 0xDF) {
      extra = 1;
      cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
      extra = 2;
      cp = c & 0x0F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      extra = 3;
      cp = c & 0x07;
    } else {
      fail("invalid UTF-8 in a string");
    }
    if (pos_ + std::size_t(extra) >= text_.size()) fail("invalid UTF-8 in a string (truncated character)");
    for (int i = 1; i <= extra; ++i) {
      const unsigned char cc = byte(pos_ + i);
      if ((cc & 0xC0) != 0x80) fail("invalid UTF-8 in a string");
      cp = (cp << 6) | (cc & 0x3F);
    }
    const std::uint32_t minimum = extra == 1 ? 0x80 : extra == 2 ? 0x800 : 0x10000;
    if (cp < minimum || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) fail("invalid UTF-8 in a string");
    out.append(text_.substr(pos_, std::size_t(extra) + 1));
    pos_ += std::size_t(extra) + 1;
  }

  std::string parseString() {
    const std::size_t start = pos_;
    ++pos_;  // opening quote
    std::string out;
    for (;;) {
      if (atEnd()) failAt(start, "unterminated string (no closing '\"')");
      const unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c == '"') {
        ++pos_;
        return out;
      }
      if (c < 0x20) fail("control characters must be escaped in strings (found " + found() + ")");
      if (c >= 0x80) {
        copyUtf8(out);
        continue;
      }
      if (c != '\\') {
        out += char(c);
        ++pos_;
        continue;
      }
      ++pos_;
      if (atEnd()) failAt(start, "unterminated string (no closing '\"')");
      const char e = text_[pos_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          std::uint32_t cp = parseHex4();
          if (cp >= 0xDC00 && cp <= 0xDFFF) fail("unpaired low surrogate in a \\u escape");
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (text_.substr(pos_, 2) != "\\u") fail("expected a \\u low surrogate after a high surrogate");
            pos_ += 2;
            const std::uint32_t lo = parseHex4();
            if (lo < 0xDC00 || lo > 0xDFFF) fail("expected a low surrogate (\\uDC00..\\uDFFF)");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          appendUtf8(out, cp);
          break;
        }
        default:
          --pos_;
          fail("invalid escape '\\" + std::string(1, e) +
               "' (expected one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u)");
      }
    }
  }

  double parseNumber() {
    const std::size_t start = pos_;
    if (peek() == '-') ++pos_;
    if (!isDigit(peek())) fail("expected a digit after '-', found " + found());
    if (peek() == '0') {
      ++pos_;
      if (isDigit(peek())) fail("numbers must not have leading zeros");
    } else {
      while (isDigit(peek())) ++pos_;
    }
    if (peek() == '.') {
      ++pos_;
      if (!isDigit(peek())) fail("expected a digit after the decimal point, found " + found());
      while (isDigit(peek())) ++pos_;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (!isDigit(peek())) fail("expected a digit in the exponent, found " + found());
      while (isDigit(peek())) ++pos_;
    }
    double v = 0.0;
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) {
      // from_chars also reports underflow as out of range; a tiny number is zero for our purposes.
      bool nonZeroMantissa = false;
      for (const char* p = first; p < last && *p != 'e' && *p != 'E'; ++p)
        if (*p >= '1' && *p <= '9') nonZeroMantissa = true;
      const char* e = std::find_if(first, last, [](char c) { return c == 'e' || c == 'E'; });
      const bool negativeExponent = e != last && e + 1 < last && e[1] == '-';
      if (nonZeroMantissa && !negativeExponent)
        failAt(start, "number " + std::string(first, last) + " is outside the range of a double");
      return *first == '-' ? -0.0 : 0.0;
    }
    if (ec != std::errc() || ptr != last) failAt(start, "malformed number");
    return v;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

void appendEscaped(std::string& out, const std::string& s) {
  out += '"';
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          static const char* hex = "0123456789abcdef";
          out += "\\u00";
          out += hex[c >> 4];
          out += hex[c & 15];
        } else {
          out += ch;
        }
    }
  }
  out += '"';
}

bool isScalar(const Json& v) {
  return !v.isArray() && !v.isObject();
}

}  // namespace

bool Json::asBool() const {
  if (!isBool()) typeMismatch(Type::Bool, type());
  return std::get<bool>(value_);
}
double Json::asNumber() const {
  if (!isNumber()) typeMismatch(Type::Number, type());
  return std::get<double>(value_);
}
const std::string& Json::asString() const {
  if (!isString()) typeMismatch(Type::String, type());
  return std::get<std::string>(value_);
}
const Json::Array& Json::asArray() const {
  if (!isArray()) typeMismatch(Type::Array, type());
  return std::get<Array>(value_);
}
Json::Array& Json::asArray() {
  if (!isArray()) typeMismatch(Type::Array, type());
  return std::get<Array>(value_);
}
const Json::Object& Json::asObject() const {
  if (!isObject()) typeMismatch(Type::Object, type());
  return std::get<Object>(value_);
}
Json::Object& Json::asObject() {
  if (!isObject()) typeMismatch(Type::Object, type());
  return std::get<Object>(value_);
}

const Json* Json::find(std::string_view key) const {
  if (!isObject()) return nullptr;
  for (const auto& [k, v] : std::get<Object>(value_))
    if (k == key) return &v;
  return nullptr;
}

void Json::set(std::string key, Json value) {
  Object& members = asObject();
  for (auto& [k, v] : members)
    if (k == key) {
      v = std::move(value);
      return;
    }
  members.emplace_back(std::move(key), std::move(value));
}

void Json::push(Json value) {
  asArray().push_back(std::move(value));
}

std::string_view Json::describe(Type t) {
  switch (t) {
    case Type::Null:
      return "null";
    case Type::Bool:
      return "a boolean";
    case Type::Number:
      return "a number";
    case Type::String:
      return "a string";
    case Type::Array:
      return "an array";
    case Type::Object:
      return "an object";
  }
  return "?";
}

std::string Json::formatNumber(double v) {
  if (!std::isfinite(v))
    throw Error("<json>", "", "cannot write a non-finite number (NaN or infinity) as JSON");
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) throw Error("<json>", "", "cannot format a number");
  return std::string(buf, ptr);
}

Json Json::parse(std::string_view text, const std::string& sourceName) {
  return Parser(text, sourceName).parseDocument();
}

std::string Json::dump() const {
  std::string out;
  dumpTo(out, 0);
  out += '\n';
  return out;
}

void Json::dumpTo(std::string& out, int indent) const {
  const auto newline = [&](int level) {
    out += '\n';
    out.append(std::size_t(level) * 2, ' ');
  };
  switch (type()) {
    case Type::Null:
      out += "null";
      return;
    case Type::Bool:
      out += std::get<bool>(value_) ? "true" : "false";
      return;
    case Type::Number:
      out += formatNumber(std::get<double>(value_));
      return;
    case Type::String:
      appendEscaped(out, std::get<std::string>(value_));
      return;
    case Type::Array: {
      const Array& items = std::get<Array>(value_);
      if (items.empty()) {
        out += "[]";
        return;
      }
      const bool flat = std::all_of(items.begin(), items.end(), isScalar);
      out += '[';
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out += flat ? ", " : ",";
        if (!flat) newline(indent + 1);
        items[i].dumpTo(out, indent + 1);
      }
      if (!flat) newline(indent);
      out += ']';
      return;
    }
    case Type::Object: {
      const Object& members = std::get<Object>(value_);
      if (members.empty()) {
        out += "{}";
        return;
      }
      out += '{';
      for (std::size_t i = 0; i < members.size(); ++i) {
        if (i > 0) out += ',';
        newline(indent + 1);
        appendEscaped(out, members[i].first);
        out += ": ";
        members[i].second.dumpTo(out, indent + 1);
      }
      newline(indent);
      out += '}';
      return;
    }
  }
}

}  // namespace tessera::util
