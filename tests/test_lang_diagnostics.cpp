// Diagnostics (lang/diagnostics.h) print like GCC and Clang; suggestions (lang/suggest.h) and
// call binding (lang/call_binding.h) give the texts the checker and evaluator share.

#include <catch2/catch.hpp>

#include "lang/call_binding.h"
#include "lang/diagnostics.h"
#include "lang/suggest.h"

using namespace fishbone::lang;

TEST_CASE("diagnostics: header, source line and caret") {
  const auto file = make_source("box.fish", "a = 1\nx = radus * 2\n");
  Diagnostics diagnostics;
  diagnostics.error(range_of(file, 10, 15), "undefined name 'radus'");
  diagnostics.note(range_of(file, 0, 1), "defined here");
  diagnostics.warning(range_of(file, 6, 6), "empty");
  CHECK(diagnostics.format() ==
        "box.fish:2:5: error: undefined name 'radus'\n"
        "x = radus * 2\n"
        "    ^~~~~\n"
        "box.fish:1:1: note: defined here\n"
        "a = 1\n"
        "^\n"
        "box.fish:2:1: warning: empty\n"
        "x = radus * 2\n"
        "^\n");
  CHECK(diagnostics.error_count() == 1);
  CHECK(diagnostics.warning_count() == 1);
  CHECK(diagnostics.has_errors());
}

TEST_CASE("diagnostics: tabs and UTF-8 keep the caret aligned, long spans stop at the line end") {
  const auto file = make_source("t.fish", "\tx = \"été\" + y\nz = [1,\n  2]\r\n");
  Diagnostics diagnostics;
  diagnostics.error(range_of(file, 15, 16), "here");  // the y after a tab and two 2-byte characters
  diagnostics.error(range_of(file, 21, 31), "span");  // from '[' on line 2 into line 3
  CHECK(diagnostics.format() ==
        "t.fish:1:16: error: here\n"
        "\tx = \"été\" + y\n"
        "\t            ^\n"
        "t.fish:2:5: error: span\n"
        "z = [1,\n"
        "    ^~~\n");
}

TEST_CASE("diagnostics: a diagnostic without a position is one line") {
  Diagnostics diagnostics;
  diagnostics.error({}, "no script");
  CHECK(diagnostics.format() == "error: no script\n");
  const auto file = make_source("t.fish", "");
  CHECK(file->position_at(0).line == 1);
  CHECK(file->line(5).empty());
}

TEST_CASE("suggest: edit distance with transpositions") {
  CHECK(edit_distance("radius", "radius") == 0);
  CHECK(edit_distance("radus", "radius") == 1);
  CHECK(edit_distance("smaples", "samples") == 1);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(closest_name("radus", {"samples", "radius", "part"}) ==
        std::optional<std::string>("radius"));
  CHECK(closest_name("zzzz", {"samples", "radius"}) == std::nullopt);
  CHECK(closest_name("y", {"a", "b"}) == std::nullopt);
  CHECK(closest_name("ab", {"cb", "ax"}) ==
        std::optional<std::string>("ax"));  // ties: alphabetical
  CHECK(did_you_mean("cuont", {"count", "step"}) == "; did you mean 'count'?");
  CHECK(did_you_mean("q", {"count"}).empty());
}

TEST_CASE("call binding: positional, named, defaults, rest and every problem") {
  const auto file = make_source("t.fish", "f(1, 2, 3)");
  const SourceRange here = range_of(file, 0, 1);
  const std::vector<SignatureParameter> parameters{
      {"mesh", true, false}, {"count", false, false}, {"reach", false, false}};
  auto positional = [&](int n) {
    std::vector<CallArgument> arguments;
    for (int i = 0; i < n; ++i) arguments.push_back({std::nullopt, here, here});
    return arguments;
  };
  auto named = [&](std::string name) { return CallArgument{std::move(name), here, here}; };

  CallBinding ok = bind_call("cut", parameters, {positional(1)[0], named("reach")}, here);
  CHECK(ok.problems.empty());
  CHECK(ok.arguments == std::vector<std::vector<std::size_t>>{{0}, {}, {1}});

  auto messages = [&](const std::vector<CallArgument>& arguments) {
    std::vector<std::string> texts;
    for (const auto& problem : bind_call("cut", parameters, arguments, here).problems)
      texts.push_back(problem.message);
    return texts;
  };
  CHECK(messages(positional(4)) ==
        std::vector<std::string>{"too many arguments to 'cut': it takes 3 arguments"});
  CHECK(messages({named("count")}) ==
        std::vector<std::string>{"missing argument 'mesh' in the call to 'cut'"});
  CHECK(messages({positional(1)[0], named("reech")}) ==
        std::vector<std::string>{"'cut' has no parameter named 'reech'; did you mean 'reach'?"});
  CHECK(messages({positional(1)[0], named("count"), named("count")}) ==
        std::vector<std::string>{"argument 'count' is given twice"});
  CHECK(messages({named("mesh"), positional(1)[0]}) ==
        std::vector<std::string>{"a positional argument cannot follow a named argument"});

  const std::vector<SignatureParameter> variadic{{"first", true, false}, {"values", false, true}};
  const CallBinding rest = bind_call("min", variadic, positional(3), here);
  CHECK(rest.problems.empty());
  CHECK(rest.arguments == std::vector<std::vector<std::size_t>>{{0}, {1, 2}});
  CHECK(bind_call("min", variadic, {positional(1)[0], named("values")}, here)
            .problems.front()
            .message == "'values' collects the positional arguments of 'min' and cannot be named");
}
