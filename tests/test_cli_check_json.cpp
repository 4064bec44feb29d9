// `fishbone check --json`: the diagnostics as one JSON object for editors, with positions,
// severities and notes; the exit status as without --json.

#include <catch2/catch.hpp>

#include "tests/cli_support.h"

using fishbone::test::run_fishbone;
using fishbone::test::ScratchFolder;
using fishbone::test::write_file;

TEST_CASE("check --json: errors with their ranges and notes, in the order found") {
  ScratchFolder folder("check-json");
  write_file(folder / "bad.fish", "#!fishbone\nparam radius = 1\na = radus * 2\na = 3\n");
  const auto result = run_fishbone("check bad.fish --json", folder.path());
  CHECK(result.status == 1);
  CHECK(result.err.empty());
  CHECK(result.out == R"({
  "script": "bad.fish",
  "ok": false,
  "errors": 2,
  "warnings": 0,
  "diagnostics": [
    {
      "severity": "error",
      "file": "bad.fish",
      "line": 4,
      "column": 1,
      "end_line": 4,
      "end_column": 2,
      "message": "duplicate definition of 'a'",
      "notes": [
        {
          "severity": "note",
          "file": "bad.fish",
          "line": 3,
          "column": 1,
          "end_line": 3,
          "end_column": 2,
          "message": "'a' is first defined here"
        }
      ]
    },
    {
      "severity": "error",
      "file": "bad.fish",
      "line": 3,
      "column": 5,
      "end_line": 3,
      "end_column": 10,
      "message": "undefined name 'radus'; did you mean 'radius'?",
      "notes": []
    }
  ]
}
)");
}

TEST_CASE("check --json: a clean script, a syntax error, a missing file, a bad -D") {
  ScratchFolder folder("check-json-cases");
  write_file(folder / "good.fish", "param n = 2\nx = n * 2\nreport x\n");
  write_file(folder / "syntax.fish", "x = (1 +\n");
  auto good = run_fishbone("check good.fish --json", folder.path());
  CHECK(good.status == 0);
  CHECK(good.out.find("\"ok\": true") != std::string::npos);
  CHECK(good.out.find("\"diagnostics\": []") != std::string::npos);
  auto syntax = run_fishbone("check syntax.fish --json", folder.path());
  CHECK(syntax.status == 1);
  CHECK(syntax.out.find("\"line\": 1,\n      \"column\": 9") != std::string::npos);
  auto missing = run_fishbone("check none.fish --json", folder.path());
  CHECK(missing.status == 1);
  CHECK(missing.out.find("\"message\": \"cannot read none.fish: no such file\"") !=
        std::string::npos);
  CHECK(missing.out.find("\"file\": \"\"") != std::string::npos);
  auto define = run_fishbone("check good.fish --json -D m=1", folder.path());
  CHECK(define.status == 1);
  CHECK(define.out.find("no param named 'm' in good.fish") != std::string::npos);
  CHECK(define.out.find("\"file\": \"<command line>\"") != std::string::npos);
}
