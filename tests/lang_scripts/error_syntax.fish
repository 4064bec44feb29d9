# Every syntax error is reported; parsing recovers at the next statement.
a = 1 +
b = [1, 2
     3]
c = f(x = )
ok = 1
fn (x) = x
d = "unterminated
e = {a 1}
# expect error: error_syntax.fish:2:8: error: expected an expression after the operator
# expect error: error_syntax.fish:4:6: error: expected ',' or ']'
# expect error: error_syntax.fish:5:11: error: expected an expression after '='
# expect error: error_syntax.fish:7:4: error: expected a name after 'fn'
# expect error: error_syntax.fish:8:5: error: unterminated string
# expect error: error_syntax.fish:9:8: error: expected '=' after the field name
