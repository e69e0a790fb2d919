// SPDX-License-Identifier: MIT
#include "core/util/Json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <system_error>
#include <unordered_set>

#include "core/util/Error.h"

namespace tessera::util {
namespace {

[[noreturn]] void typeMismatch(Json::Type expected, Json::Type found) {
  throw Error(
      "<json>", "",
      "expected " + std::string(Json::describe(expected)) + ", found " + std::string(Json::describe(found)));
}

std::string inQuotes(std::string_view s) {
  return "'" + std::string(s) + "'";
}

// The input as nlohmann's lexer reads it, counting what it has consumed: the offset that positions in
// messages (line:column) come from. The lexer reads one character ahead after numbers and literals.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* at, const char* base, std::size_t* consumed) : at_(at), base_(base), consumed_(consumed) {}
  reference operator*() const { return *at_; }
  CountingIterator& operator++() {
    ++at_;
    *consumed_ = std::size_t(at_ - base_);
    return *this;
  }
  bool operator==(const CountingIterator& other) const { return at_ == other.at_; }
  bool operator!=(const CountingIterator& other) const { return at_ != other.at_; }

 private:
  const char* at_;
  const char* base_;
  std::size_t* consumed_;
};

// Builds util::Json values from nlohmann's SAX events, adding what RFC 8259 leaves to the reader and
// this format requires: keys kept in file order and never repeated, a nesting limit, and messages that
// say where (line:column) and what was expected and found.
class Builder {
 public:
  using Sax = nlohmann::json;

  Builder(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  Json parse() {
    // nlohmann's lexer takes a NUL byte for the end of the input; JSON has none outside escapes.
    if (const std::size_t nul = text_.find('\0'); nul != std::string_view::npos)
      fail(nul, "a NUL byte (JSON text has none; inside strings it is written \\u0000)");
    const CountingIterator first(text_.data(), text_.data(), &consumed_);
    const CountingIterator last(text_.data() + text_.size(), text_.data(), &consumed_);
    nlohmann::json::sax_parse(first, last, this, nlohmann::json::input_format_t::json, /*strict=*/true,
                              /*ignore_comments=*/false);
    return std::move(root_);
  }

  // nlohmann::json_sax's interface.
  bool null() { return place(Json(nullptr)); }
  bool boolean(bool v) { return place(Json(v)); }
  bool number_integer(Sax::number_integer_t v) {
    // The lexer gives "-0" as the integer 0: its sign is read back from the text (after the lookahead).
    if (v == 0 && negativeZero()) return place(Json(-0.0));
    return place(Json(double(v)));
  }
  bool number_unsigned(Sax::number_unsigned_t v) { return place(Json(double(v))); }
  bool number_float(Sax::number_float_t v, const std::string&) { return place(Json(double(v))); }
  bool string(std::string& v) { return place(Json(std::move(v))); }
  bool binary(Sax::binary_t&) { fail(consumed_, "binary values are not JSON"); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool key(std::string& k) {
    Open& o = open_.back();
    if (!o.keys.insert(k).second) fail(keyStart(), "duplicate key '" + k + "' in an object");
    key_ = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t, const std::string& lastToken, const nlohmann::json::exception& e) {
    if (e.id == 406) fail(tokenStart(lastToken), "number " + lastToken + " is outside the range of a double");
    syntaxError(e.what(), lastToken);
  }

 private:
  struct Open {
    Json* value;
    std::unordered_set<std::string> keys;
  };

  [[noreturn]] void fail(std::size_t at, const std::string& reason) const {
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

  // Where a number or string token the lexer just read begins: it ends at the offset consumed or one
  // before (the lookahead). A token the text does not hold verbatim (nlohmann writes control characters
  // as <U+..>) is placed at the last character read.
  std::size_t tokenStart(const std::string& token) const {
    const std::size_t end = std::min(consumed_, text_.size());
    if (!token.empty() && end >= token.size()) {
      const std::size_t at = text_.rfind(token, end - token.size());
      if (at != std::string_view::npos && at + token.size() + 1 >= end) return at;
    }
    return end > 0 ? end - 1 : 0;
  }

  // A key's opening quote: the last unescaped '"' before its closing one (the last character read).
  std::size_t keyStart() const {
    std::size_t i = consumed_ >= 2 ? consumed_ - 2 : 0;
    for (; i > 0; --i) {
      if (text_[i] != '"') continue;
      std::size_t slashes = 0;
      while (i > slashes && text_[i - 1 - slashes] == '\\') ++slashes;
      if (slashes % 2 == 0) break;
    }
    return i;
  }

  bool negativeZero() const {
    std::size_t q = std::min(consumed_, text_.size());
    while (q > 0 && text_[q - 1] != '0') --q;
    return q >= 2 && text_[q - 2] == '-';
  }

  // nlohmann's "syntax error while parsing <context> - <what>; expected <token>" in this format's words,
  // "expected <what the context needs>, found <what is there>", placed where what is there begins.
  // (Its token text is only exact for numbers and strings; words and punctuation are read off the text.)
  [[noreturn]] void syntaxError(const std::string& what, const std::string& lastToken) const {
    const std::size_t at = what.find("while parsing ");
    const std::size_t dash = what.find(" - ", at);
    if (at == std::string::npos || dash == std::string::npos) fail(std::min(consumed_, text_.size()), what);
    const std::string context = what.substr(at + 14, dash - at - 14), detail = what.substr(dash + 3);
    const std::size_t end = std::min(consumed_, text_.size());
    // Inside a string or a number the lexer's own words are the better message.
    if (detail.rfind("invalid string", 0) == 0 || detail.rfind("invalid number", 0) == 0)
      fail(tokenStart(lastToken), detail.substr(0, detail.find("; last read")));
    std::size_t start = end;
    std::string found = "the end of the input";
    if (detail.rfind("invalid literal", 0) == 0) {
      // A word that is no value ("nul", "NaN", "'a'", "//"): the run of characters around the last read.
      auto delimiter = [](char c) { return std::isspace(static_cast<unsigned char>(c)) || std::strchr("[]{},:\"", c); };
      // The last character read may be the delimiter that showed the word to be wrong ("nul]").
      std::size_t last = end > 0 ? end - 1 : 0;
      if (last > 0 && delimiter(text_[last])) --last;
      start = last;
      while (start > 0 && !delimiter(text_[start - 1])) --start;
      std::size_t stop = last + 1;
      while (stop < text_.size() && !delimiter(text_[stop])) ++stop;
      found = inQuotes(text_.substr(start, std::max(stop, start + 1) - start));
      // After the value, text that is no value: "{} x". But "truex" is one wrong word, not true and x.
      const std::string_view word = text_.substr(start, stop - start);
      const bool glued = word.size() > 4 && (word.rfind("true", 0) == 0 || word.rfind("null", 0) == 0 ||
                                             (word.size() > 5 && word.rfind("false", 0) == 0));
      if (!glued && detail.find("; expected end of input") != std::string::npos)
        fail(start, "expected the end of the input after the top-level value, found " + found);
      fail(start, (context == "object key" ? "expected a string key in double quotes, found " : "expected a value, found ") + found);
    }
    const std::string unexpected = detail.substr(11, detail.find(';') == std::string::npos ? std::string::npos : detail.find(';') - 11);
    if (unexpected == "number literal" || unexpected == "string literal") {
      start = tokenStart(lastToken);
      found = inQuotes(lastToken);
      // "01" reads as 0 and then 1.
      if (unexpected == "number literal" && start > 0 && text_[start - 1] == '0')
        fail(start - 1, "numbers must not have leading zeros");
    } else if (unexpected != "end of input") {
      start = end > 0 ? end - 1 : 0;  // punctuation or true / false / null: read off the text
      std::size_t stop = start + 1;
      if (std::isalpha(static_cast<unsigned char>(text_[start]))) {
        while (start > 0 && std::isalpha(static_cast<unsigned char>(text_[start - 1]))) --start;
        stop = end;
      }
      found = inQuotes(text_.substr(start, stop - start));
    }
    if (detail.find("; expected end of input") != std::string::npos)
      fail(start, "expected the end of the input after the top-level value, found " + found);
    std::string expected = "a value";
    if (context == "object key") expected = "a string key in double quotes";
    else if (context == "object separator") expected = "':' after an object key";
    else if (context == "object") expected = "',' or '}' in an object";
    else if (context == "array") expected = "',' or ']' in an array";
    std::string message = "expected " + expected + ", found " + found;
    // "[1,]" and "{"a": 1,}": a closing bracket right after a comma.
    if (found == "']'" || found == "'}'") {
      std::size_t i = start;
      while (i > 0 && std::isspace(static_cast<unsigned char>(text_[i - 1]))) --i;
      if (i > 0 && text_[i - 1] == ',') message += " (trailing commas are not allowed)";
    }
    fail(start, message);
  }

  bool place(Json v) {
    if (open_.empty()) {
      root_ = std::move(v);
      return true;
    }
    Json* top = open_.back().value;
    if (top->isArray()) top->asArray().push_back(std::move(v));
    else top->asObject().emplace_back(std::move(key_), std::move(v));
    return true;
  }

  // The new container is the last element of its parent, which only grows once the container is closed.
  bool open(Json v) {
    if (open_.size() >= std::size_t(Json::kMaxDepth))
      fail(consumed_ - 1, "nesting deeper than " + std::to_string(Json::kMaxDepth) + " levels is not supported");
    Json* at = &root_;
    if (!open_.empty()) {
      Json* top = open_.back().value;
      if (top->isArray()) {
        top->asArray().push_back(std::move(v));
        at = &top->asArray().back();
      } else {
        top->asObject().emplace_back(std::move(key_), std::move(v));
        at = &top->asObject().back().second;
      }
    } else {
      root_ = std::move(v);
    }
    open_.push_back({at, {}});
    return true;
  }

  bool close() {
    open_.pop_back();
    return true;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t consumed_ = 0;
  Json root_;
  std::vector<Open> open_;
  std::string key_;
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
  return Builder(text, sourceName).parse();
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
