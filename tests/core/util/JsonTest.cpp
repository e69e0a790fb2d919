// SPDX-License-Identifier: MIT
#include "core/util/Json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "core/util/Error.h"

namespace tessera::util {
namespace {

// The error a parse gives, or "" when it succeeds.
std::string parseError(std::string_view text) {
  try {
    Json::parse(text, "t.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Json, Parse_scalars) {
  EXPECT_TRUE(Json::parse("null").isNull());
  EXPECT_EQ(Json::parse("true").asBool(), true);
  EXPECT_EQ(Json::parse("false").asBool(), false);
  EXPECT_EQ(Json::parse("0").asNumber(), 0.0);
  EXPECT_EQ(Json::parse("-12.5e2").asNumber(), -1250.0);
  EXPECT_EQ(Json::parse("1E-2").asNumber(), 0.01);
  EXPECT_EQ(Json::parse("  \"hi\"\n").asString(), "hi");
  EXPECT_TRUE(std::signbit(Json::parse("-0").asNumber()));
}

TEST(Json, Parse_nestedAndKeyOrder) {
  const Json v = Json::parse(R"({"z": 1, "a": [true, null, {"k": "v"}], "m": {}})");
  ASSERT_TRUE(v.isObject());
  const auto& members = v.asObject();
  ASSERT_EQ(members.size(), 3u);
  EXPECT_EQ(members[0].first, "z");
  EXPECT_EQ(members[1].first, "a");
  EXPECT_EQ(members[2].first, "m");
  const Json* a = v.find("a");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->asArray().size(), 3u);
  EXPECT_EQ(a->asArray()[2].find("k")->asString(), "v");
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_TRUE(v.find("m")->asObject().empty());
}

TEST(Json, Strings_escapesAndUtf8) {
  EXPECT_EQ(Json::parse(R"("a\"b\\c\/d\b\f\n\r\t")").asString(), "a\"b\\c/d\b\f\n\r\t");
  EXPECT_EQ(Json::parse(R"("\u0041\u00e9\u20AC")").asString(), "A\xC3\xA9\xE2\x82\xAC");
  // A surrogate pair: U+1F600.
  EXPECT_EQ(Json::parse(R"("\ud83d\ude00")").asString(), "\xF0\x9F\x98\x80");
  // Raw UTF-8 passes through.
  EXPECT_EQ(Json::parse("\"\xC3\xA9\xE2\x82\xAC\"").asString(), "\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(Json::parse(R"("\u0000")").asString(), std::string(1, '\0'));
}

TEST(Json, Strings_badOnesAreRefused) {
  EXPECT_NE(parseError(R"("\ud83d")").find("must be followed by U+DC00..U+DFFF"), std::string::npos);
  EXPECT_NE(parseError(R"("\ude00")").find("must follow U+D800..U+DBFF"), std::string::npos);
  EXPECT_NE(parseError(R"("\u12G4")").find("hex digits"), std::string::npos);
  EXPECT_NE(parseError(R"("\x")").find("forbidden character after backslash"), std::string::npos);
  EXPECT_NE(parseError("\"a\nb\"").find("1:3: invalid string: control character U+000A"), std::string::npos);
  EXPECT_NE(parseError("\"abc").find("missing closing quote"), std::string::npos);
  EXPECT_NE(parseError("\"\xC3\"").find("UTF-8"), std::string::npos);          // truncated sequence
  EXPECT_NE(parseError("\"\xC0\xAF\"").find("UTF-8"), std::string::npos);      // overlong '/'
  EXPECT_NE(parseError("\"\xED\xA0\x80\"").find("UTF-8"), std::string::npos);  // encoded surrogate
  EXPECT_NE(parseError("\"\xFF\"").find("UTF-8"), std::string::npos);
}

TEST(Json, Errors_giveLineColumnAndExpectation) {
  const std::string e = parseError("{\n  \"a\": 1,\n  \"b\" 2\n}");
  EXPECT_NE(e.find("t.json: 3:7: expected ':' after an object key, found '2'"), std::string::npos) << e;
  EXPECT_NE(parseError("[1, 2").find("1:6: expected ',' or ']' in an array, found the end of the input"),
            std::string::npos);
  EXPECT_NE(parseError("[1,]").find("trailing commas"), std::string::npos);
  EXPECT_NE(parseError("{\"a\":1,}").find("trailing commas"), std::string::npos);
  EXPECT_NE(parseError("{'a': 1}").find("1:2: expected a string key in double quotes, found ''a''"),
            std::string::npos);
  EXPECT_NE(parseError("nul").find("expected a value, found 'nul'"), std::string::npos);
  EXPECT_NE(parseError("truex").find("expected a value"), std::string::npos);
  EXPECT_NE(parseError("1 2").find("1:3: expected the end of the input"), std::string::npos);
  EXPECT_NE(parseError("").find("expected a value, found the end of the input"), std::string::npos);
  EXPECT_NE(parseError("// c\n1").find("1:1: expected a value"), std::string::npos);
  EXPECT_NE(parseError("NaN").find("expected a value, found 'NaN'"), std::string::npos);
  EXPECT_NE(parseError("[1,\n ]").find("2:2: expected a value, found ']' (trailing commas"), std::string::npos);
  EXPECT_NE(parseError("[1 true]").find("1:4: expected ',' or ']' in an array, found 'true'"), std::string::npos);
  EXPECT_NE(parseError(R"({"a":1 "b"})").find(R"(1:8: expected ',' or '}' in an object, found '"b"')"),
            std::string::npos);
  EXPECT_NE(parseError("[00]").find("leading zeros"), std::string::npos);
  EXPECT_NE(parseError("[nul]").find("1:2: expected a value, found 'nul'"), std::string::npos) << parseError("[nul]");
  EXPECT_NE(parseError("{} x").find("1:4: expected the end of the input after the top-level value, found 'x'"),
            std::string::npos)
      << parseError("{} x");
  // nlohmann's lexer stops at a NUL byte; it is refused where it stands, trailing or inside.
  EXPECT_NE(parseError(std::string_view("{\"a\":1}\0junk", 12)).find("1:8: a NUL byte"), std::string::npos);
  EXPECT_NE(parseError(std::string_view("[1,\0 2]", 7)).find("1:4: a NUL byte"), std::string::npos);
}

TEST(Json, Numbers_strictGrammar) {
  EXPECT_NE(parseError("01").find("leading zeros"), std::string::npos);
  EXPECT_NE(parseError("1.").find("digit after '.'"), std::string::npos);
  EXPECT_NE(parseError(".5").find("expected a value"), std::string::npos);
  EXPECT_NE(parseError("-").find("digit after '-'"), std::string::npos);
  EXPECT_NE(parseError("1e").find("exponent"), std::string::npos);
  EXPECT_NE(parseError("+1").find("expected a value"), std::string::npos);
  EXPECT_NE(parseError("1e400").find("outside the range of a double"), std::string::npos);
  EXPECT_EQ(Json::parse("1e-400").asNumber(), 0.0);
  EXPECT_EQ(Json::parse("9007199254740993").asNumber(), 9007199254740992.0);  // rounds like any double reader
}

TEST(Json, Objects_duplicateKeysAreAnError) {
  const std::string e = parseError("{\"a\": 1,\n \"b\": 2,\n \"a\": 3}");
  EXPECT_NE(e.find("3:2: duplicate key 'a'"), std::string::npos) << e;
  // A key with escaped quotes is placed at its opening quote.
  const std::string escaped = parseError(R"({"a\"b": 1, "a\"b": 2})");
  EXPECT_NE(escaped.find(R"(1:13: duplicate key 'a"b')"), std::string::npos) << escaped;
  // Same key in different objects is fine.
  EXPECT_EQ(parseError(R"({"a": {"a": 1}, "b": {"a": 2}})"), "");
}

TEST(Json, Depth_isLimited) {
  const int limit = Json::kMaxDepth;
  std::string ok(std::size_t(limit), '['), deep(std::size_t(limit) + 1, '[');
  ok += std::string(std::size_t(limit), ']');
  deep += std::string(std::size_t(limit) + 1, ']');
  EXPECT_EQ(parseError(ok), "");
  EXPECT_NE(parseError(deep).find("nesting deeper than 256"), std::string::npos);
  // Far deeper than any stack would take: refused, not crashed.
  EXPECT_NE(parseError(std::string(1000000, '[')).find("nesting deeper"), std::string::npos);
  EXPECT_NE(parseError(std::string(1000000, '{')).find("expected a string key"), std::string::npos);
}

TEST(Json, Bom_isSkipped) {
  EXPECT_EQ(Json::parse("\xEF\xBB\xBF{\"a\": 1}").find("a")->asNumber(), 1.0);
}

TEST(Json, Accessors_throwOnTypeMismatch) {
  const Json v = Json::parse("\"s\"");
  try {
    v.asNumber();
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.reason(), "expected a number, found a string");
  }
  EXPECT_THROW(v.asArray(), Error);
  EXPECT_THROW(Json(1.0).asString(), Error);
  EXPECT_THROW(Json().asBool(), Error);
}

TEST(Json, Build_setReplacesAndPushAppends) {
  Json o = Json::object();
  o.set("a", 1);
  o.set("b", "x");
  o.set("a", true);
  ASSERT_EQ(o.asObject().size(), 2u);
  EXPECT_EQ(o.asObject()[0].first, "a");
  EXPECT_TRUE(o.find("a")->asBool());
  Json a = Json::array();
  a.push(nullptr);
  a.push(2.5);
  EXPECT_EQ(a.asArray().size(), 2u);
  EXPECT_THROW(a.set("k", 1), Error);
  EXPECT_THROW(o.push(1), Error);
}

TEST(Json, Dump_prettyPrinted) {
  Json o = Json::object();
  o.set("name", "tab\there \"q\"");
  o.set("dims", Json(Json::Array{64, 64, 32}));
  Json points = Json::array();
  points.push(Json(Json::Array{0, 0.5}));
  points.push(Json(Json::Array{100, 1}));
  o.set("points", points);
  o.set("empty", Json::array());
  o.set("nested", Json::object());
  o.set("flag", false);
  o.set("nothing", nullptr);
  const std::string expected =
      "{\n"
      "  \"name\": \"tab\\there \\\"q\\\"\",\n"
      "  \"dims\": [64, 64, 32],\n"
      "  \"points\": [\n"
      "    [0, 0.5],\n"
      "    [100, 1]\n"
      "  ],\n"
      "  \"empty\": [],\n"
      "  \"nested\": {},\n"
      "  \"flag\": false,\n"
      "  \"nothing\": null\n"
      "}\n";
  EXPECT_EQ(o.dump(), expected);
  EXPECT_EQ(Json::parse(o.dump()), o);
  EXPECT_EQ(Json(std::string("\x01")).dump(), "\"\\u0001\"\n");
}

TEST(Json, Numbers_roundTripExactly) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  const double special[] = {0.1,  1.0 / 3.0, 1e-300,      4.9e-324, 1.7976931348623157e308,
                            -2.5, 1e21,      123456789.0, -0.0,     0.99};
  for (double v : special)
    EXPECT_EQ(Json::parse(Json::formatNumber(v)).asNumber(), v) << Json::formatNumber(v);
  for (int i = 0; i < 20000; ++i) {
    std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    const double back = Json::parse(Json::formatNumber(v)).asNumber();
    ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << Json::formatNumber(v);
  }
  EXPECT_EQ(Json::formatNumber(64.0), "64");
  EXPECT_EQ(Json::formatNumber(0.1), "0.1");
  EXPECT_THROW(Json::formatNumber(std::numeric_limits<double>::quiet_NaN()), Error);
  EXPECT_THROW(Json(std::numeric_limits<double>::infinity()).dump(), Error);
}

TEST(Json, Fuzz_randomInputNeverCrashes) {
  std::mt19937 rng(1234);
  const std::string alphabet = "{}[]\":,0123456789.eE+-tfnrulas\\u \n\t\x01\xC3\xA9\xFF";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1), len(0, 40);
  int parsed = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string s;
    const std::size_t n = len(rng);
    for (std::size_t k = 0; k < n; ++k) s += alphabet[pick(rng)];
    try {
      const Json v = Json::parse(s);
      EXPECT_EQ(Json::parse(v.dump()), v);
      ++parsed;
    } catch (const Error&) {
    }
  }
  EXPECT_GT(parsed, 0);
}

}  // namespace
}  // namespace tessera::util
