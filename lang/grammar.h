#pragma once
// The grammar of .fish, one rule per line, in PEGTL 3.2 (tao::pegtl). The parser (parser.cpp) runs
// it statement by statement: the splitter (splitter.h) cuts the text at every newline outside
// brackets, so inside one statement every newline is a line continuation and `ws` may eat it.
//
// Commit points are `must<R>`: once a construct has started (`[`, `fn`, an operator), a missing
// piece is an error with a position instead of a silent backtrack. Every rule used in `must<>` has
// its message in `error_message<R>` at the bottom of this file; `errors` plugs them into
// `tao::pegtl::must_if`, which refuses to compile a `must<R>` without one.
//
// Precedence, lowest first (binary operators are left-associative, comparison is not associative):
//   lambda `=>`, `if then else`, `let ... in`  <  or  <  and  <  not  <  == != < <= > >=  <  + -  <
//   * / % <  unary -  <  call f(...), index xs[i], field r.f  <  literals, names, ( ), [ ], { }

#include <tao/pegtl.hpp>

namespace fishbone::lang::grammar {

// clang-format off

using tao::pegtl::at;
using tao::pegtl::digit;
using tao::pegtl::eof;
using tao::pegtl::must;
using tao::pegtl::not_at;
using tao::pegtl::not_one;
using tao::pegtl::one;
using tao::pegtl::opt;
using tao::pegtl::plus;
using tao::pegtl::ranges;
using tao::pegtl::rep_min_max;
using tao::pegtl::seq;
using tao::pegtl::sor;
using tao::pegtl::star;
using tao::pegtl::string;
using tao::pegtl::xdigit;

// ---- Whitespace and comments
struct comment : seq<one<'#'>, star<not_one<'\n'>>> {};
struct blank : one<' ', '\t', '\r', '\n'> {};
struct ws : star<sor<blank, comment>> {};

// ---- Words and keywords
struct identifier_first : ranges<'a', 'z', 'A', 'Z', '_'> {};
struct identifier_other : ranges<'a', 'z', 'A', 'Z', '0', '9', '_'> {};
template <typename Word> struct key : seq<Word, not_at<identifier_other>> {};
struct kw_use : key<TAO_PEGTL_STRING("use")> {};
struct kw_param : key<TAO_PEGTL_STRING("param")> {};
struct kw_fn : key<TAO_PEGTL_STRING("fn")> {};
struct kw_if : key<TAO_PEGTL_STRING("if")> {};
struct kw_then : key<TAO_PEGTL_STRING("then")> {};
struct kw_else : key<TAO_PEGTL_STRING("else")> {};
struct kw_and : key<TAO_PEGTL_STRING("and")> {};
struct kw_or : key<TAO_PEGTL_STRING("or")> {};
struct kw_not : key<TAO_PEGTL_STRING("not")> {};
struct kw_true : key<TAO_PEGTL_STRING("true")> {};
struct kw_false : key<TAO_PEGTL_STRING("false")> {};
struct kw_save : key<TAO_PEGTL_STRING("save")> {};
struct kw_render : key<TAO_PEGTL_STRING("render")> {};
struct kw_report : key<TAO_PEGTL_STRING("report")> {};
struct kw_to : key<TAO_PEGTL_STRING("to")> {};
struct kw_let : key<TAO_PEGTL_STRING("let")> {};
struct kw_in : key<TAO_PEGTL_STRING("in")> {};
struct keyword : sor<kw_use, kw_param, kw_fn, kw_if, kw_then, kw_else, kw_and, kw_or, kw_not, kw_true, kw_false, kw_save, kw_render, kw_report, kw_to, kw_let, kw_in> {};
struct identifier : seq<not_at<keyword>, identifier_first, star<identifier_other>> {};

// A comma-separated list that may be empty and may end in a comma; `Close` is only looked at.
template <typename Element, typename Close> struct comma_separated : sor<at<Close>, seq<must<Element>, ws, star<one<','>, ws, sor<at<Close>, must<Element>>, ws>>> {};

// ---- Literals
struct digits : plus<digit> {};
struct fraction : seq<one<'.'>, digits> {};
struct exponent_digits : digits {};
struct exponent : seq<one<'e', 'E'>, opt<one<'+', '-'>>, must<exponent_digits>> {};
struct number : seq<digits, opt<fraction>, opt<exponent>> {};

struct unicode_open : one<'{'> {};
struct unicode_digits : rep_min_max<1, 6, xdigit> {};
struct unicode_close : one<'}'> {};
struct unicode_escape : seq<one<'u'>, must<unicode_open, unicode_digits, unicode_close>> {};
struct escape_code : sor<one<'n', 't', 'r', '0', '\\', '"'>, unicode_escape> {};
struct escape : seq<one<'\\'>, must<escape_code>> {};
struct string_char : sor<escape, not_one<'"', '\\', '\n'>> {};
struct string_close : one<'"'> {};
struct string_literal : seq<one<'"'>, star<string_char>, must<string_close>> {};

struct true_literal : kw_true {};
struct false_literal : kw_false {};
struct name : identifier {};

// ---- Brackets: ( ) is grouping with one element and a vector with two or more
struct expression;
struct paren_first : seq<expression> {};
struct paren_close : one<')'> {};
struct vector_component : seq<expression> {};
struct vector_tail : seq<one<','>, ws, comma_separated<vector_component, paren_close>> {};
struct parenthesized : seq<one<'('>, ws, must<paren_first>, ws, opt<vector_tail>, must<paren_close>> {};

struct list_element : seq<expression> {};
struct list_close : one<']'> {};
struct list_literal : seq<one<'['>, ws, comma_separated<list_element, list_close>, must<list_close>> {};

struct record_field_name : identifier {};
struct record_equals : one<'='> {};
struct record_value : seq<expression> {};
struct record_field : seq<record_field_name, ws, must<record_equals>, ws, must<record_value>> {};
struct record_close : one<'}'> {};
struct record_literal : seq<one<'{'>, ws, comma_separated<record_field, record_close>, must<record_close>> {};

struct primary : sor<number, string_literal, true_literal, false_literal, parenthesized, list_literal, record_literal, name> {};

// ---- Postfix: calls, indexing, fields (no blank before the '(', '[' or '.')
struct argument_name : identifier {};
struct argument_equals : seq<one<'='>, not_at<one<'=', '>'>>> {};
struct argument_value : seq<expression> {};
struct named_argument : seq<argument_name, ws, argument_equals, ws, must<argument_value>> {};
struct argument : sor<named_argument, expression> {};
struct call_close : one<')'> {};
struct call_arguments : seq<one<'('>, ws, comma_separated<argument, call_close>, must<call_close>> {};
struct index_value : seq<expression> {};
struct index_close : one<']'> {};
struct index_suffix : seq<one<'['>, ws, must<index_value>, ws, must<index_close>> {};
struct field_name : identifier {};
struct field_suffix : seq<one<'.'>, must<field_name>> {};
struct postfix : seq<primary, star<sor<call_arguments, index_suffix, field_suffix>>> {};

// ---- Operators (prefix operators repeat by iteration, not recursion: no deep stacks)
struct negate_operator : one<'-'> {};
struct negated_operand : seq<postfix> {};
struct unary : sor<seq<plus<negate_operator, ws>, must<negated_operand>>, postfix> {};

struct multiply_operator : one<'*'> {};
struct divide_operator : one<'/'> {};
struct remainder_operator : one<'%'> {};
struct product_operand : seq<unary> {};
struct product : seq<unary, star<ws, sor<multiply_operator, divide_operator, remainder_operator>, ws, must<product_operand>>> {};

struct add_operator : one<'+'> {};
struct subtract_operator : one<'-'> {};
struct sum_operand : seq<product> {};
struct sum : seq<product, star<ws, sor<add_operator, subtract_operator>, ws, must<sum_operand>>> {};

struct equal_operator : string<'=', '='> {};
struct not_equal_operator : string<'!', '='> {};
struct less_equal_operator : string<'<', '='> {};
struct greater_equal_operator : string<'>', '='> {};
struct less_operator : one<'<'> {};
struct greater_operator : one<'>'> {};
struct comparison_operator : sor<equal_operator, not_equal_operator, less_equal_operator, greater_equal_operator, less_operator, greater_operator> {};
struct comparison_operand : seq<sum> {};
struct comparison : seq<sum, opt<ws, comparison_operator, ws, must<comparison_operand>>> {};

struct not_operator : kw_not {};
struct not_operand : seq<comparison> {};
struct negation : sor<seq<plus<not_operator, ws>, must<not_operand>>, comparison> {};

struct and_operand : seq<negation> {};
struct conjunction : seq<negation, star<ws, kw_and, ws, must<and_operand>>> {};
struct or_operand : seq<conjunction> {};
struct disjunction : seq<conjunction, star<ws, kw_or, ws, must<or_operand>>> {};

// ---- Lambdas and conditionals
struct lambda_parameter : identifier {};
struct arrow : string<'=', '>'> {};
struct lambda_parameters : sor<lambda_parameter, seq<one<'('>, ws, opt<lambda_parameter, ws, star<one<','>, ws, lambda_parameter, ws>>, one<')'>>> {};
struct lambda_body : seq<expression> {};
struct lambda : seq<lambda_parameters, ws, arrow, ws, must<lambda_body>> {};

struct condition : seq<expression> {};
struct then_keyword : kw_then {};
struct then_branch : seq<expression> {};
struct else_keyword : kw_else {};
struct else_branch : seq<expression> {};
struct if_expression : seq<kw_if, ws, must<condition>, ws, must<then_keyword>, ws, must<then_branch>, ws, must<else_keyword>, ws, must<else_branch>> {};

// `let a = 1, b = a + 1 in a * b`: each local sees the ones before it; the body reaches as far
// right as it can, like a lambda's.
struct let_name : identifier {};
struct let_equals : seq<one<'='>, not_at<one<'=', '>'>>> {};
struct let_value : seq<expression> {};
struct let_binding : seq<let_name, ws, must<let_equals>, ws, must<let_value>> {};
struct let_in : kw_in {};
struct let_body : seq<expression> {};
struct let_expression : seq<kw_let, ws, must<let_binding>, ws, star<one<','>, ws, must<let_binding>, ws>, must<let_in>, ws, must<let_body>> {};

struct expression : sor<lambda, if_expression, let_expression, disjunction> {};

// ---- Statements
struct module_name : string_literal {};
struct use_statement : seq<kw_use, ws, must<module_name>> {};

struct param_name : identifier {};
struct param_equals : seq<one<'='>, not_at<one<'='>>> {};
struct param_value : seq<expression> {};
struct param_statement : seq<kw_param, ws, must<param_name>, ws, must<param_equals>, ws, must<param_value>> {};

struct fn_name : identifier {};
struct fn_open : one<'('> {};
struct parameter_name : identifier {};
struct default_equals : seq<one<'='>, not_at<one<'=', '>'>>> {};
struct parameter_default : seq<expression> {};
struct fn_parameter : seq<parameter_name, ws, opt<default_equals, ws, must<parameter_default>>> {};
struct fn_close : one<')'> {};
struct fn_equals : seq<one<'='>, not_at<one<'=', '>'>>> {};
struct fn_body : seq<expression> {};
struct fn_statement : seq<kw_fn, ws, must<fn_name>, ws, must<fn_open>, ws, comma_separated<fn_parameter, fn_close>, must<fn_close>, ws, must<fn_equals>, ws, must<fn_body>> {};

struct save_value : seq<expression> {};
struct save_to : kw_to {};
struct save_path : seq<expression> {};
struct save_statement : seq<kw_save, ws, must<save_value>, ws, must<save_to>, ws, must<save_path>> {};

struct render_value : seq<expression> {};
struct render_to : kw_to {};
struct render_path : seq<expression> {};
struct render_statement : seq<kw_render, ws, must<render_value>, ws, must<render_to>, ws, must<render_path>> {};

struct report_value : seq<expression> {};
struct report_statement : seq<kw_report, ws, must<report_value>, ws, star<one<','>, ws, must<report_value>, ws>> {};

struct binding_name : identifier {};
struct binding_equals : seq<one<'='>, not_at<one<'='>>> {};
struct binding_value : seq<expression> {};
struct binding : seq<binding_name, ws, must<binding_equals>, ws, must<binding_value>> {};

struct statement : sor<use_statement, param_statement, fn_statement, save_statement, render_statement, report_statement, binding> {};
struct statement_end : eof {};

// One statement (a splitter chunk): blank and comment-only chunks are empty statements.
struct statement_line : seq<ws, sor<eof, seq<must<statement>, ws, must<statement_end>>>> {};
// One expression (a -D value, a REPL query).
struct expression_input : seq<expression> {};
struct expression_line : seq<ws, must<expression_input>, ws, must<statement_end>> {};

// ---- Error messages of the commit points
template <typename Rule> inline constexpr const char* error_message = nullptr;

template <> inline constexpr const char* error_message<statement> = "expected a statement";
template <> inline constexpr const char* error_message<statement_end> = "expected end of line";
template <> inline constexpr const char* error_message<expression_input> = "expected an expression";
template <> inline constexpr const char* error_message<exponent_digits> = "expected digits in the exponent";
template <> inline constexpr const char* error_message<unicode_open> = "expected '{' after \\u";
template <> inline constexpr const char* error_message<unicode_digits> = "expected 1 to 6 hexadecimal digits in \\u{...}";
template <> inline constexpr const char* error_message<unicode_close> = "expected '}' to close \\u{...}";
template <> inline constexpr const char* error_message<escape_code> = "unknown escape sequence (use \\n, \\t, \\r, \\0, \\\\, \\\" or \\u{...})";
template <> inline constexpr const char* error_message<string_close> = "unterminated string";
template <> inline constexpr const char* error_message<paren_first> = "expected an expression";
template <> inline constexpr const char* error_message<vector_component> = "expected an expression";
template <> inline constexpr const char* error_message<paren_close> = "expected ',' or ')'";
template <> inline constexpr const char* error_message<list_element> = "expected an expression";
template <> inline constexpr const char* error_message<list_close> = "expected ',' or ']'";
template <> inline constexpr const char* error_message<record_field> = "expected a field name";
template <> inline constexpr const char* error_message<record_equals> = "expected '=' after the field name";
template <> inline constexpr const char* error_message<record_value> = "expected an expression after '='";
template <> inline constexpr const char* error_message<record_close> = "expected ',' or '}'";
template <> inline constexpr const char* error_message<argument> = "expected an argument";
template <> inline constexpr const char* error_message<argument_value> = "expected an expression after '='";
template <> inline constexpr const char* error_message<call_close> = "expected ',' or ')'";
template <> inline constexpr const char* error_message<index_value> = "expected an index";
template <> inline constexpr const char* error_message<index_close> = "expected ']'";
template <> inline constexpr const char* error_message<field_name> = "expected a field name after '.'";
template <> inline constexpr const char* error_message<negated_operand> = "expected an expression after '-'";
template <> inline constexpr const char* error_message<product_operand> = "expected an expression after the operator";
template <> inline constexpr const char* error_message<sum_operand> = "expected an expression after the operator";
template <> inline constexpr const char* error_message<comparison_operand> = "expected an expression after the operator";
template <> inline constexpr const char* error_message<not_operand> = "expected an expression after 'not'";
template <> inline constexpr const char* error_message<and_operand> = "expected an expression after 'and'";
template <> inline constexpr const char* error_message<or_operand> = "expected an expression after 'or'";
template <> inline constexpr const char* error_message<lambda_body> = "expected an expression after '=>'";
template <> inline constexpr const char* error_message<condition> = "expected a condition after 'if'";
template <> inline constexpr const char* error_message<then_keyword> = "expected 'then' after the condition";
template <> inline constexpr const char* error_message<then_branch> = "expected an expression after 'then'";
template <> inline constexpr const char* error_message<else_keyword> = "expected 'else': an 'if' needs both branches";
template <> inline constexpr const char* error_message<else_branch> = "expected an expression after 'else'";
template <> inline constexpr const char* error_message<let_binding> = "expected a name after 'let' or ','";
template <> inline constexpr const char* error_message<let_equals> = "expected '=' after the name";
template <> inline constexpr const char* error_message<let_value> = "expected an expression after '='";
template <> inline constexpr const char* error_message<let_in> = "expected ',' and another local, or 'in' and the expression";
template <> inline constexpr const char* error_message<let_body> = "expected an expression after 'in'";
template <> inline constexpr const char* error_message<module_name> = "expected a module name in quotes after 'use'";
template <> inline constexpr const char* error_message<param_name> = "expected a name after 'param'";
template <> inline constexpr const char* error_message<param_equals> = "expected '=' after the param name";
template <> inline constexpr const char* error_message<param_value> = "expected an expression after '='";
template <> inline constexpr const char* error_message<fn_name> = "expected a name after 'fn'";
template <> inline constexpr const char* error_message<fn_open> = "expected '(' after the fn name";
template <> inline constexpr const char* error_message<fn_parameter> = "expected a parameter name";
template <> inline constexpr const char* error_message<parameter_default> = "expected a default value after '='";
template <> inline constexpr const char* error_message<fn_close> = "expected ',' or ')'";
template <> inline constexpr const char* error_message<fn_equals> = "expected '=' after the parameter list";
template <> inline constexpr const char* error_message<fn_body> = "expected an expression after '='";
template <> inline constexpr const char* error_message<save_value> = "expected the value to save after 'save'";
template <> inline constexpr const char* error_message<save_to> = "expected 'to' and a path after the value";
template <> inline constexpr const char* error_message<save_path> = "expected a path after 'to'";
template <> inline constexpr const char* error_message<render_value> = "expected the value to render after 'render'";
template <> inline constexpr const char* error_message<render_to> = "expected 'to' and a path after the value";
template <> inline constexpr const char* error_message<render_path> = "expected a path after 'to'";
template <> inline constexpr const char* error_message<report_value> = "expected an expression to report";
template <> inline constexpr const char* error_message<binding_equals> = "expected '=' after the name";
template <> inline constexpr const char* error_message<binding_value> = "expected an expression after '='";

// The error table for tao::pegtl::must_if: a message makes `must<R>` raise it; a rule failing
// outside `must<>` still backtracks (raise_on_failure is off).
struct errors {
  template <typename Rule> static constexpr const char* message = error_message<Rule>;
  template <typename Rule> static constexpr bool raise_on_failure = false;
};

// clang-format on

}  // namespace fishbone::lang::grammar
