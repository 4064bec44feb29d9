# Syntax errors in let.
a = let in 1
b = let x = 1 x
c = let x 1 in x
g = let z = 1 in
# expect error: error_let.fish:2:9: error: expected a name after 'let' or ','
# expect error: error_let.fish:3:15: error: expected ',' and another local, or 'in' and the expression
# expect error: error_let.fish:4:11: error: expected '=' after the name
# expect error: error_let.fish:5:17: error: expected an expression after 'in'
