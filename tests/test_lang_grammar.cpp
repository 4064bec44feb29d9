// The grammar (lang/grammar.h) and the parser (lang/parser.h): every form, precedence and
// associativity, pinned syntax-error messages, recovery at the next statement, nesting limits.

#include <catch2/catch.hpp>

#include <string>

#include <tao/pegtl/contrib/analyze.hpp>

#include "lang/grammar.h"
#include "lang/parser.h"
#include "lang/splitter.h"

using namespace fishbone::lang;

namespace {

// The dump of the expression in `text`, or the diagnostics when it does not parse.
std::string expr(const std::string& text) {
  Diagnostics diagnostics;
  const ExprPtr parsed = parse_expression(make_source("test.fish", text), diagnostics);
  if (!parsed) return diagnostics.format();
  return dump(*parsed);
}

// The dump of the value of the only binding `x = ...` in `text`.
Script script(const std::string& text, Diagnostics& diagnostics) {
  return parse_script(make_source("test.fish", text), diagnostics);
}

// The headers ("file:line:col: error: message") of every diagnostic of parsing `text`.
std::vector<std::string> errors(const std::string& text) {
  Diagnostics diagnostics;
  script(text, diagnostics);
  std::vector<std::string> headers;
  for (const auto& diagnostic : diagnostics.entries())
    headers.push_back(diagnostic_header(diagnostic));
  return headers;
}

std::string first_error(const std::string& text) {
  const auto all = errors(text);
  return all.empty() ? std::string("(no error)") : all.front();
}

}  // namespace

TEST_CASE("grammar: PEGTL analyze finds no problems in the grammar") {
  CHECK(tao::pegtl::analyze<grammar::statement_line>(-1) == 0);
  CHECK(tao::pegtl::analyze<grammar::expression_line>(-1) == 0);
}

TEST_CASE("grammar: literals") {
  CHECK(expr("12") == "12");
  CHECK(expr("1.5") == "1.5");
  CHECK(expr("2.5e-3") == "0.0025");
  CHECK(expr("1E+2") == "100");
  CHECK(expr("\"a\\tb\\\"c\\\\\"") == "\"a\tb\"c\\\"");
  CHECK(expr("\"\\u{e9}\"") == "\"\xc3\xa9\"");
  CHECK(expr("true") == "true");
  CHECK(expr("false") == "false");
  CHECK(expr("(1, 2, 3)") == "(vector 1 2 3)");
  CHECK(expr("(1, 2,)") == "(vector 1 2)");
  CHECK(expr("(1)") == "1");
  CHECK(expr("[]") == "(list)");
  CHECK(expr("[1, [2, 3],]") == "(list 1 (list 2 3))");
  CHECK(expr("{}") == "(record)");
  CHECK(expr("{a = 1, b = \"x\"}") == "(record a=1 b=\"x\")");
  CHECK(expr("truely") == "truely");  // a keyword prefix is a name
}

TEST_CASE("grammar: postfix calls, indexing and fields chain left to right") {
  CHECK(expr("f()") == "(call f)");
  CHECK(expr("f(a, b = 2)") == "(call f a b=2)");
  CHECK(expr("f(a == b)") == "(call f (== a b))");
  CHECK(expr("xs[i + 1]") == "(index xs (+ i 1))");
  CHECK(expr("r.field") == "(. r field)");
  CHECK(expr("f(1)(2)[0].x") == "(. (index (call (call f 1) 2) 0) x)");
  CHECK(expr("offset( 0.5, from = crest)") == "(call offset 0.5 from=crest)");
}

TEST_CASE("grammar: precedence from or (lowest) to postfix (highest)") {
  CHECK(expr("1 + 2 * 3") == "(+ 1 (* 2 3))");
  CHECK(expr("(1 + 2) * 3") == "(* (+ 1 2) 3)");
  CHECK(expr("-a * b") == "(* (neg a) b)");
  CHECK(expr("-a.b") == "(neg (. a b))");
  CHECK(expr("- -a") == "(neg (neg a))");
  CHECK(expr("a + b < c * d") == "(< (+ a b) (* c d))");
  CHECK(expr("not a == b") == "(not (== a b))");
  CHECK(expr("a or b and c") == "(or a (and b c))");
  CHECK(expr("not a and b") == "(and (not a) b)");
  CHECK(expr("a < b or c >= d and e != f") == "(or (< a b) (and (>= c d) (!= e f)))");
  CHECK(expr("a % b * c / d") == "(/ (* (% a b) c) d)");
  CHECK(expr("a <= b") == "(<= a b)");
  CHECK(expr("a > b") == "(> a b)");
}

TEST_CASE("grammar: binary operators are left-associative") {
  CHECK(expr("a - b - c") == "(- (- a b) c)");
  CHECK(expr("a / b / c") == "(/ (/ a b) c)");
  CHECK(expr("a or b or c") == "(or (or a b) c)");
  CHECK(expr("a and b and c") == "(and (and a b) c)");
}

TEST_CASE("grammar: comparison is not associative") {
  CHECK(expr("a < b < c") == "test.fish:1:7: error: expected end of line\na < b < c\n      ^\n");
}

TEST_CASE("grammar: lambdas and conditionals extend as far right as possible") {
  CHECK(expr("x => x * 2") == "(fn (x) (* x 2))");
  CHECK(expr("(a, b) => a + b") == "(fn (a b) (+ a b))");
  CHECK(expr("() => 1") == "(fn () 1)");
  CHECK(expr("x => y => x + y") == "(fn (x) (fn (y) (+ x y)))");
  CHECK(expr("if a then b else c + 1") == "(if a b (+ c 1))");
  CHECK(expr("if a then b else if c then d else e") == "(if a b (if c d e))");
  CHECK(expr("fillet(t => 0.2 + 0.1 * t)") == "(call fillet (fn (t) (+ 0.2 (* 0.1 t))))");
  CHECK(expr("map(xs, (a) => a)") == "(call map xs (fn (a) a))");
  CHECK(expr("let a = 1, b = a + 1 in a * b") == "(let (a 1) (b (+ a 1)) (* a b))");
  CHECK(expr("let f = x => x + 1, y = 2 in f(y)") == "(let (f (fn (x) (+ x 1))) (y 2) (call f y))");
  CHECK(expr("let a = if c then 1 else 2 in let b = a in b") ==
        "(let (a (if c 1 2)) (let (b a) b))");
  CHECK(expr("1 + (let a = 2 in a)") == "(+ 1 (let (a 2) a))");
}

TEST_CASE("grammar: a line continues inside brackets, with comments") {
  Diagnostics diagnostics;
  const Script parsed = script(
      "x = f(1,  # first\n"
      "      2,\n"
      "      [3,\n"
      "       4])\n"
      "y = 2\n",
      diagnostics);
  INFO(diagnostics.format());
  REQUIRE(diagnostics.empty());
  REQUIRE(parsed.statements.size() == 2);
  const auto& x = std::get<BindingStatement>(parsed.statements[0]->node);
  CHECK(dump(*x.value) == "(call f 1 2 (list 3 4))");
  CHECK(parsed.statements[1]->range.begin.line == 5);
}

TEST_CASE("grammar: statements") {
  Diagnostics diagnostics;
  const Script parsed = script(
      "# a comment line\n"
      "use \"profiles\"\n"
      "param radius = 0.25   # trailing comment\n"
      "fn f(a, b = 2) = a * b\n"
      "\n"
      "part = f(1)\n"
      "save part to \"out.obj\"\n"
      "render part to \"out.png\"\n"
      "report part, radius * 2\n",
      diagnostics);
  INFO(diagnostics.format());
  REQUIRE(diagnostics.empty());
  REQUIRE(parsed.statements.size() == 7);
  CHECK(std::get<UseStatement>(parsed.statements[0]->node).module == "profiles");
  const auto& param = std::get<BindingStatement>(parsed.statements[1]->node);
  CHECK(param.is_param);
  CHECK(param.name.name == "radius");
  CHECK(param.name.range.begin.line == 3);
  CHECK(param.name.range.begin.column == 7);
  const auto& fn = std::get<FnStatement>(parsed.statements[2]->node);
  CHECK(fn.name.name == "f");
  CHECK(dump(*fn.function) == "(fn (a b=2) (* a b))");
  const auto& binding = std::get<BindingStatement>(parsed.statements[3]->node);
  CHECK_FALSE(binding.is_param);
  const auto& save = std::get<SaveStatement>(parsed.statements[4]->node);
  CHECK(dump(*save.path) == "\"out.obj\"");
  CHECK(std::holds_alternative<RenderStatement>(parsed.statements[5]->node));
  const auto& report = std::get<ReportStatement>(parsed.statements[6]->node);
  REQUIRE(report.values.size() == 2);
  CHECK(dump(*report.values[1]) == "(* radius 2)");
  CHECK(parsed.statements[6]->range.text() == "report part, radius * 2");
}

TEST_CASE("grammar: source ranges of nodes") {
  Diagnostics diagnostics;
  const Script parsed = script("x = 1 +  foo(2,\n  bar)\n", diagnostics);
  REQUIRE(parsed.statements.size() == 1);
  const auto& value = *std::get<BindingStatement>(parsed.statements[0]->node).value;
  CHECK(value.range.text() == "1 +  foo(2,\n  bar)");
  const auto& call = *std::get<BinaryExpr>(value.node).right;
  CHECK(call.range.begin.column == 10);
  const auto& bar = *std::get<CallExpr>(call.node).arguments[1].value;
  CHECK(bar.range.begin.line == 2);
  CHECK(bar.range.begin.column == 3);
  CHECK(bar.range.begin.byte == 18);
}

TEST_CASE("grammar: syntax error messages are pinned") {
  CHECK(first_error("x = ") == "test.fish:1:5: error: expected an expression after '='");
  CHECK(first_error("x = (1, 2") == "test.fish:1:10: error: expected ',' or ')'");
  CHECK(first_error("x = [1 2]") == "test.fish:1:8: error: expected ',' or ']'");
  CHECK(first_error("x = [1, @]") == "test.fish:1:9: error: expected an expression");
  CHECK(first_error("x = {a 1}") == "test.fish:1:8: error: expected '=' after the field name");
  CHECK(first_error("x = {1}") == "test.fish:1:6: error: expected a field name");
  CHECK(first_error("x = {a = 1 b = 2}") == "test.fish:1:12: error: expected ',' or '}'");
  CHECK(first_error("x = f(1 2)") == "test.fish:1:9: error: expected ',' or ')'");
  CHECK(first_error("x = f(a = )") == "test.fish:1:11: error: expected an expression after '='");
  CHECK(first_error("x = xs[]") == "test.fish:1:8: error: expected an index");
  CHECK(first_error("x = xs[1") == "test.fish:1:9: error: expected ']'");
  CHECK(first_error("x = r.") == "test.fish:1:7: error: expected a field name after '.'");
  CHECK(first_error("x = r.1") == "test.fish:1:7: error: expected a field name after '.'");
  CHECK(first_error("x = 1 +") ==
        "test.fish:1:8: error: expected an expression after the operator");
  CHECK(first_error("x = 1 * ") ==
        "test.fish:1:9: error: expected an expression after the operator");
  CHECK(first_error("x = 1 == ") ==
        "test.fish:1:10: error: expected an expression after the operator");
  CHECK(first_error("x = -") == "test.fish:1:6: error: expected an expression after '-'");
  CHECK(first_error("x = not") == "test.fish:1:8: error: expected an expression after 'not'");
  CHECK(first_error("x = a and") == "test.fish:1:10: error: expected an expression after 'and'");
  CHECK(first_error("x = a or") == "test.fish:1:9: error: expected an expression after 'or'");
  CHECK(first_error("x = t =>") == "test.fish:1:9: error: expected an expression after '=>'");
  CHECK(first_error("x = if then") == "test.fish:1:8: error: expected a condition after 'if'");
  CHECK(first_error("x = if a b") == "test.fish:1:10: error: expected 'then' after the condition");
  CHECK(first_error("x = if a then") ==
        "test.fish:1:14: error: expected an expression after 'then'");
  CHECK(first_error("x = if a then b") ==
        "test.fish:1:16: error: expected 'else': an 'if' needs both branches");
  CHECK(first_error("x = if a then b else") ==
        "test.fish:1:21: error: expected an expression after 'else'");
  CHECK(first_error("x = 1e") == "test.fish:1:7: error: expected digits in the exponent");
  CHECK(first_error("x = \"a\\qb\"") ==
        "test.fish:1:8: error: unknown escape sequence (use \\n, \\t, \\r, \\0, \\\\, \\\" or "
        "\\u{...})");
  CHECK(first_error("x = \"\\u{110000}\"") ==
        "test.fish:1:6: error: \\u{110000} is not a Unicode code point");
  CHECK(first_error("x = \"\\u12\"") == "test.fish:1:8: error: expected '{' after \\u");
  CHECK(first_error("x = \"abc") == "test.fish:1:5: error: unterminated string");
  CHECK(first_error("x = 1e999") == "test.fish:1:5: error: number '1e999' is out of range");
  CHECK(first_error("x = (1,)") ==
        "test.fish:1:5: error: a vector needs at least 2 components; write (x) for grouping");
  CHECK(first_error("x = {a = 1, a = 2}") ==
        "test.fish:1:13: error: field 'a' appears twice in the record");
  CHECK(first_error("use profiles") ==
        "test.fish:1:5: error: expected a module name in quotes after 'use'");
  CHECK(first_error("param = 1") == "test.fish:1:7: error: expected a name after 'param'");
  CHECK(first_error("param r 1") == "test.fish:1:9: error: expected '=' after the param name");
  CHECK(first_error("param r =") == "test.fish:1:10: error: expected an expression after '='");
  CHECK(first_error("fn (a) = a") == "test.fish:1:4: error: expected a name after 'fn'");
  CHECK(first_error("fn f = 1") == "test.fish:1:6: error: expected '(' after the fn name");
  CHECK(first_error("fn f(1) = 1") == "test.fish:1:6: error: expected a parameter name");
  CHECK(first_error("fn f(a b) = 1") == "test.fish:1:8: error: expected ',' or ')'");
  CHECK(first_error("fn f(a = ) = 1") ==
        "test.fish:1:10: error: expected a default value after '='");
  CHECK(first_error("fn f(a) a") == "test.fish:1:9: error: expected '=' after the parameter list");
  CHECK(first_error("fn f(a) =") == "test.fish:1:10: error: expected an expression after '='");
  CHECK(first_error("save") == "test.fish:1:5: error: expected the value to save after 'save'");
  CHECK(first_error("save x \"a.obj\"") ==
        "test.fish:1:8: error: expected 'to' and a path after the value");
  CHECK(first_error("save x to") == "test.fish:1:10: error: expected a path after 'to'");
  CHECK(first_error("render") ==
        "test.fish:1:7: error: expected the value to render after 'render'");
  CHECK(first_error("render x") ==
        "test.fish:1:9: error: expected 'to' and a path after the value");
  CHECK(first_error("render x to ") == "test.fish:1:13: error: expected a path after 'to'");
  CHECK(first_error("report") == "test.fish:1:7: error: expected an expression to report");
  CHECK(first_error("report a,") == "test.fish:1:10: error: expected an expression to report");
  CHECK(first_error("x 1") == "test.fish:1:3: error: expected '=' after the name");
  CHECK(first_error("x = 1 2") == "test.fish:1:7: error: expected end of line");
  CHECK(first_error("3 = x") == "test.fish:1:1: error: expected a statement");
  CHECK(first_error("if = 2") == "test.fish:1:1: error: expected a statement");
  CHECK(first_error("x = 1\n  + 2") == "test.fish:2:3: error: expected a statement");
}

TEST_CASE("grammar: a bracket left open at the end of the file is named in a note") {
  Diagnostics diagnostics;
  script("x = f(1,\n      [2, 3]\n\n", diagnostics);
  CHECK(diagnostics.format() ==
        "test.fish:2:13: error: expected ',' or ')'\n"
        "      [2, 3]\n"
        "            ^\n"
        "test.fish:1:6: note: this '(' is never closed\n"
        "x = f(1,\n"
        "     ^\n");
}

TEST_CASE("grammar: a syntax error prints the line and a caret") {
  Diagnostics diagnostics;
  script("ok = 1\nx = f(1,\n   2 3)\n", diagnostics);
  CHECK(diagnostics.format() == "test.fish:3:6: error: expected ',' or ')'\n   2 3)\n     ^\n");
}

TEST_CASE("grammar: every broken statement is reported and parsing recovers at the next one") {
  Diagnostics diagnostics;
  const Script parsed = script(
      "a = 1 +\n"
      "b = 2\n"
      "c = [1,\n"
      "     2 3]\n"
      "d = \"open\n"
      "e = 3\n"
      "f = (\n",
      diagnostics);
  std::vector<std::string> headers;
  for (const auto& d : diagnostics.entries()) headers.push_back(diagnostic_header(d));
  CHECK(headers == std::vector<std::string>{
                       "test.fish:1:8: error: expected an expression after the operator",
                       "test.fish:4:8: error: expected ',' or ']'",
                       "test.fish:5:5: error: unterminated string",
                       "test.fish:7:6: error: expected an expression",
                       "test.fish:7:5: note: this '(' is never closed",
                   });
  REQUIRE(parsed.statements.size() == 2);
  CHECK(std::get<BindingStatement>(parsed.statements[0]->node).name.name == "b");
  CHECK(std::get<BindingStatement>(parsed.statements[1]->node).name.name == "e");
}

TEST_CASE("grammar: deep nesting is an error, never a crash") {
  SECTION("brackets") {
    const std::string deep = "x = " + std::string(100000, '(') + "1" + std::string(100000, ')');
    CHECK(first_error(deep) ==
          "test.fish:1:69: error: expression nested too deeply (the limit is 64 levels)");
  }
  SECTION("lists and calls") {
    std::string deep = "x = ";
    for (int i = 0; i < 50000; ++i) deep += "f([";
    CHECK(first_error(deep).find("nested too deeply") != std::string::npos);
  }
  SECTION("long operator chains") {
    std::string chain = "x = 1";
    for (int i = 0; i < 100000; ++i) chain += " + 1";
    CHECK(first_error(chain) ==
          "test.fish:1:5: error: expression too complex (more than 256 levels deep)");
  }
  SECTION("prefix operators") {
    const std::string minus = "x = " + std::string(100000, '-') + "1";
    CHECK(first_error(minus).find("expression too complex") != std::string::npos);
    std::string nots = "x = ";
    for (int i = 0; i < 50000; ++i) nots += "not ";
    CHECK(first_error(nots + "a").find("expression too complex") != std::string::npos);
  }
  SECTION("just inside the limits parses") {
    const std::string ok = "x = " + std::string(60, '(') + "1" + std::string(60, ')');
    CHECK(errors(ok).empty());
  }
}

TEST_CASE("grammar: the splitter continues lines inside brackets only") {
  CHECK(needs_continuation("x = f(1,"));
  CHECK(needs_continuation("x = [\"(\", # (\n 1"));
  CHECK_FALSE(needs_continuation("x = f(1)"));
  CHECK_FALSE(needs_continuation("x = \"(\""));
  CHECK_FALSE(needs_continuation("x = 1 # ("));
  const auto chunks = split_statements("a = (1,\n 2)\nb = 3\n\nc = \"x\n");
  REQUIRE(chunks.size() == 4);
  CHECK(chunks[0].end == 11);
  CHECK(chunks[1].begin == 12);
  CHECK(chunks[3].unterminated_string == std::size_t{23});
}
