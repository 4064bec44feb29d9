// Values (lang/value.h), types (lang/types.h), JSON (lang/json.h) and the report table
// (lang/report.h).

#include <catch2/catch.hpp>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "lang/errors.h"
#include "lang/json.h"
#include "lang/report.h"
#include "lang/types.h"
#include "lang/value.h"

using namespace fishbone::lang;

namespace {

struct Mesh : Object {
  std::string_view type_name() const override { return "mesh"; }
};

struct Metrics : Object {
  std::string_view type_name() const override { return "metrics"; }
  std::optional<Record> to_record() const override { return Record{{"noise", 0.5}, {"faces", 12}}; }
};

Value sample_record() {
  return Value::record(
      Record{{"name", "box"},
             {"size", Value::vector({4, 2, 2})},
             {"tags", Value::list({"a", "b"})},
             {"nested",
              Value::record(Record{{"ok", true}, {"items", Value::list({Value::list({1, 2})})}})}});
}

}  // namespace

TEST_CASE("values: kinds, accessors and their errors") {
  CHECK(Value(2).is_number());
  CHECK(Value(std::size_t{3}).as_number() == 3);
  CHECK(Value("s").is_string());
  CHECK(Value(true).is_bool());
  CHECK(Value::vector({1, 2}).as_vector() == Vector{1, 2});
  CHECK(Value::list({1, "a"}).as_list().size() == 2);
  CHECK_THROWS_WITH(Value("s").as_number(), "expected a number, not a string");
  CHECK_THROWS_WITH(Value(1).as_list(), "expected a list, not a number");
  CHECK_THROWS_AS(Record{}.at("x"), ValueError);
  const auto mesh = std::make_shared<const Mesh>();
  CHECK(Value::object(mesh).as<Mesh>() == mesh);
  CHECK(Value::object(mesh).as<Metrics>() == nullptr);
  CHECK(type_name(Value::object(mesh)) == "mesh");
}

TEST_CASE("values: a record keeps insertion order and set replaces in place") {
  Record record{{"b", 1}, {"a", 2}};
  record.set("b", 3).set("c", 4);
  REQUIRE(record.size() == 3);
  CHECK(record.fields()[0].first == "b");
  CHECK(record.at("b").as_number() == 3);
  CHECK(record.fields()[2].first == "c");
}

TEST_CASE("values: equality is deep for data, identity for objects, and hashes agree") {
  CHECK(sample_record() == sample_record());
  CHECK(hash_value(sample_record()) == hash_value(sample_record()));
  CHECK(Value(0.0) == Value(-0.0));
  CHECK(hash_value(Value(0.0)) == hash_value(Value(-0.0)));
  CHECK_FALSE(Value(std::nan("")) == Value(std::nan("")));
  CHECK(Value::record(Record{{"a", 1}, {"b", 2}}) == Value::record(Record{{"b", 2}, {"a", 1}}));
  CHECK(hash_value(Value::record(Record{{"a", 1}, {"b", 2}})) ==
        hash_value(Value::record(Record{{"b", 2}, {"a", 1}})));
  CHECK_FALSE(Value::list({1, 2}) == Value::list({2, 1}));
  CHECK(hash_value(Value::list({1, 2})) != hash_value(Value::list({2, 1})));
  CHECK_FALSE(Value(1) == Value("1"));
  CHECK(hash_value(Value(1)) != hash_value(Value("1")));
  const auto mesh = std::make_shared<const Mesh>();
  CHECK(Value::object(mesh) == Value::object(mesh));
  CHECK_FALSE(Value::object(mesh) == Value::object(std::make_shared<const Mesh>()));
}

TEST_CASE("values: hashes are fixed numbers, the same on every run and machine") {
  // Pinned: integer arithmetic only, so these are the same everywhere.
  CHECK(hash_value(Value(1)) == 9113061948177339330ull);
  CHECK(hash_value(Value("fish")) == 1444833285807830030ull);
  CHECK(hash_value(Value::list({1, "a"})) == 17257708001322320554ull);
  CHECK(hash_value(Value(1)) == hash_value(Value(1.0)));
  CHECK(hash_value(Value("fish")) == hash_value(Value(std::string("fish"))));
  std::set<std::uint64_t> hashes;
  for (int i = 0; i < 1000; ++i) hashes.insert(hash_value(Value(i)));
  CHECK(hashes.size() == 1000);
}

TEST_CASE("values: numbers print in their shortest round-trip form") {
  CHECK(format_number(0.25) == "0.25");
  CHECK(format_number(17) == "17");
  CHECK(format_number(0.1 + 0.2) == "0.30000000000000004");
  CHECK(format_number(1e20) == "1e+20");
  CHECK(format_number(-1.5e-7) == "-1.5e-07");
  std::mt19937_64 random(7);
  for (int i = 0; i < 10000; ++i) {
    const double x = std::bit_cast<double>(random());
    if (!std::isfinite(x)) continue;
    const std::string text = format_number(x);
    double back = 0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    REQUIRE(back == x);
  }
}

TEST_CASE("values: the display form of every kind") {
  CHECK(to_display(Value(2.5)) == "2.5");
  CHECK(to_display(Value("a \"q\"\n")) == "\"a \\\"q\\\"\\n\"");
  CHECK(to_display(Value(false)) == "false");
  CHECK(to_display(Value::vector({1, -2, 0.5})) == "(1, -2, 0.5)");
  CHECK(to_display(sample_record()) ==
        "{name = \"box\", size = (4, 2, 2), tags = [\"a\", \"b\"], nested = {ok = true, items = "
        "[[1, 2]]}}");
  CHECK(to_display(Value::object(std::make_shared<const Mesh>())) == "<mesh>");
}

TEST_CASE("values: lists and records nest at most max_value_depth deep") {
  Value deep = Value::list({});
  for (std::size_t i = 1; i < max_value_depth; ++i) deep = Value::list({deep});
  CHECK(deep.depth() == max_value_depth);
  CHECK_THROWS_WITH(Value::list({deep}), "value nested too deeply (the limit is 1000 levels)");
  CHECK_THROWS_AS(Value::record(Record{{"x", deep}}), ValueError);
}

TEST_CASE("json: records keep field order, numbers round-trip, layout is pinned") {
  CHECK(to_json(sample_record()) ==
        "{\n"
        "  \"name\": \"box\",\n"
        "  \"size\": [4, 2, 2],\n"
        "  \"tags\": [\"a\", \"b\"],\n"
        "  \"nested\": {\n"
        "    \"ok\": true,\n"
        "    \"items\": [\n"
        "      [1, 2]\n"
        "    ]\n"
        "  }\n"
        "}");
  CHECK(to_json(sample_record(), 0) ==
        "{\"name\": \"box\", \"size\": [4, 2, 2], \"tags\": [\"a\", \"b\"], \"nested\": {\"ok\": "
        "true, \"items\": [[1, 2]]}}");
  CHECK(to_json(Value(0.1 + 0.2)) == "0.30000000000000004");
  CHECK(to_json(Value(std::numeric_limits<double>::infinity())) == "null");
  CHECK(to_json(Value("tab\there \"q\" \x01")) == "\"tab\\there \\\"q\\\" \\u0001\"");
  CHECK(to_json(Value::list({})) == "[]");
  CHECK(to_json(Value::record(Record{})) == "{}");
  CHECK(to_json(Value::object(std::make_shared<const Metrics>())) ==
        "{\n  \"noise\": 0.5,\n  \"faces\": 12\n}");
  CHECK_THROWS_WITH(to_json(Value::object(std::make_shared<const Mesh>())),
                    "a mesh cannot be written as JSON");
}

TEST_CASE("types: describe, accept and overlap") {
  CHECK(Type::number().describe() == "a number");
  CHECK((Type::number() | Type::function()).describe() == "a number or a function");
  CHECK((Type::string() | Type::boolean() | Type::object("mesh")).describe() ==
        "a string, a bool or a mesh");
  CHECK(Type::vector(3).describe() == "a vector (x, y, z)");
  CHECK(Type::list_of(Type::vector(3)).describe() == "a list of vectors (x, y, z)");
  CHECK(Type::list_of(Type::object("mesh")).describe() == "a list of meshes");
  CHECK(Type::object("ribs").describe() == "a ribs");  // type names are used as given
  CHECK(Type::any().describe() == "any value");

  CHECK(Type::vector(3).accepts(Value::vector({1, 2, 3})));
  CHECK_FALSE(Type::vector(3).accepts(Value::vector({1, 2})));
  CHECK(Type::vector().accepts(Value::vector({1, 2})));
  CHECK(Type::list_of(Type::number()).accepts(Value::list({1, 2})));
  CHECK_FALSE(Type::list_of(Type::number()).accepts(Value::list({1, "2"})));
  CHECK(Type::object("mesh").accepts(Value::object(std::make_shared<const Mesh>())));
  CHECK_FALSE(Type::object("grid").accepts(Value::object(std::make_shared<const Mesh>())));
  CHECK(Type::any().accepts(Value("x")));

  CHECK(Type::number().overlaps(Type::number() | Type::string()));
  CHECK_FALSE(Type::number().overlaps(Type::string()));
  CHECK_FALSE(Type::vector(3).overlaps(Type::vector(2)));
  CHECK(Type::vector().overlaps(Type::vector(2)));
  CHECK_FALSE(Type::object("mesh").overlaps(Type::object("grid")));
  CHECK(Type::any().overlaps(Type::object("grid")));
  CHECK(type_of(Value::vector({1, 2})).describe() == "a vector (x, y)");
}

TEST_CASE("report: a table of fields for records, rows otherwise") {
  const Value metrics = Value::object(std::make_shared<const Metrics>());
  const Value record = Value::record(Record{{"noise", 0.123456789}, {"extra", "x"}});
  CHECK(format_report({{"noise(part)", metrics}, {"other", record}}) ==
        "       noise(part)     other\n"
        "noise          0.5  0.123457\n"
        "faces           12         -\n"
        "extra            -         x\n");
  CHECK(format_report({{"radius", 0.25}, {"name", "box"}, {"v", Value::vector({1, 2})}}) ==
        "radius    0.25\n"
        "name       box\n"
        "v       (1, 2)\n");
  // Nested records, objects with fields and lists of them get a row per field; other lists
  // stay in one cell.
  const Value nested = Value::record(
      Record{{"name", "fillet"},
             {"elements", Value::list({Value::record(Record{{"kind", "line"}}),
                                       Value::record(Record{{"kind", "arc"}, {"radius", 0.25}})})},
             {"metrics", metrics},
             {"u", Value::list({1, 2})}});
  CHECK(format_report({{"p", nested}}) ==
        "                         p\n"
        "name                fillet\n"
        "elements[0].kind      line\n"
        "elements[1].kind       arc\n"
        "elements[1].radius    0.25\n"
        "metrics.noise          0.5\n"
        "metrics.faces           12\n"
        "u                   [1, 2]\n");
}

TEST_CASE("report: long lists get a table of their own, one row per element") {
  List u;
  for (int i = 0; i < 60; ++i) u.push_back(Value(i * 0.5 - 10));
  List v;
  for (int i = 0; i < 60; ++i) v.push_back(Value(-i * 0.25));
  const Value left = Value::record(Record{{"criterion", "crest()"}, {"u", Value::list(u)}});
  const Value right = Value::record(Record{{"criterion", "offset(1)"}, {"u", Value::list(v)}});
  const std::string text = format_report({{"left", left}, {"right", right}});
  // The cell summarises; the rows follow, one per element, both columns side by side.
  CHECK(
      text.starts_with("                              left                    right\n"
                       "criterion                  crest()                offset(1)\n"
                       "u          60 numbers, -10 to 19.5  60 numbers, -14.75 to 0\n"
                       "\n"
                       "u   left   right\n"
                       "0    -10       0\n"
                       "1   -9.5   -0.25\n"));
  CHECK(text.ends_with("59  19.5  -14.75\n"));
  std::size_t longest = 0, lines = 0;
  for (std::size_t start = 0; start < text.size(); ++lines) {
    const std::size_t end = text.find('\n', start);
    longest = std::max(longest, end - start);
    start = end + 1;
  }
  CHECK(lines == 3 + 1 + 61);
  CHECK(longest < 80);
  // A list reported on its own: one row per element; lists of records: a column per field.
  CHECK(format_report({{"xs", Value::list(List(u.begin(), u.begin() + 10))}}) ==
        "     xs\n0   -10\n1  -9.5\n2    -9\n3  -8.5\n4    -8\n5  -7.5\n6    -7\n7  -6.5\n8    -6\n"
        "9  -5.5\n");
  List ribs;
  for (int i = 0; i < 3; ++i)
    ribs.push_back(Value::record(Record{
        {"length", 1.5 + i}, {"points", Value::list(List(10, Value::vector({0.5, -1, 2})))}}));
  CHECK(format_report({{"ribs", Value::list(ribs)}}) ==
        "ribs  length     points\n"
        "0        1.5  10 points\n"
        "1        2.5  10 points\n"
        "2        3.5  10 points\n");
  // A short list stays in its cell, with numbers to 6 digits.
  CHECK(format_report({{"p", Value::list({Value::vector({1.0 / 3, 2})})}}) ==
        "p  [(0.333333, 2)]\n");
}

TEST_CASE("report and JSON: -0 is 0") {
  CHECK(format_report({{"x", -0.0}, {"v", Value::vector({-0.0, 1})}}) == "x       0\nv  (0, 1)\n");
  CHECK(to_json(Value::record(Record{{"x", -0.0}, {"v", Value::vector({-0.0, -1})}}), 0) ==
        "{\"x\": 0, \"v\": [0, -1]}");
  CHECK(format_number(-0.0) == "0");
  CHECK(format_number(-1e-300) == "-1e-300");
}
