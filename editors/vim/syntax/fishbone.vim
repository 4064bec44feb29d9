" Vim syntax file
" Language: fishbone's .fish scripts (docs/language.md; not the fish shell)
if exists('b:current_syntax')
  finish
endif

syntax case match

syntax match fishboneName /\<\h\w*\>/
syntax match fishboneCall /\<\h\w*\ze(/
syntax match fishboneNamedArgument /\<\h\w*\ze\s*=[=>]\@!/
syntax match fishboneDefinition /^\h\w*\ze\s*=[=>]\@!/
syntax match fishboneOperator /=>\|==\|!=\|<=\|>=\|[-+*/%<>=]/

syntax keyword fishboneInclude use
syntax keyword fishboneConditional if then else
syntax keyword fishboneLet let in
syntax keyword fishboneEffect save render report to
syntax keyword fishboneDeclaration fn param nextgroup=fishboneDeclared skipwhite
syntax match fishboneDeclared /\h\w*/ contained
syntax keyword fishboneLogical and or not
syntax keyword fishboneBoolean true false

syntax match fishboneNumber /\<\d\+\%(\.\d\+\)\=\%([eE][+-]\=\d\+\)\=\>/

syntax match fishboneEscape /\\\%([ntr0\\"]\|u{\x\{1,6}}\)/ contained
syntax region fishboneString start=/"/ skip=/\\\\\|\\"/ end=/"\|$/ oneline contains=fishboneEscape

syntax keyword fishboneTodo TODO FIXME XXX contained
syntax match fishboneComment /#.*$/ contains=fishboneTodo
syntax match fishboneMarker /\%1l^#!\s*fishbone\>.*$/

highlight default link fishboneInclude Include
highlight default link fishboneConditional Conditional
highlight default link fishboneLet Keyword
highlight default link fishboneEffect Statement
highlight default link fishboneDeclaration Keyword
highlight default link fishboneDeclared Function
highlight default link fishboneLogical Operator
highlight default link fishboneBoolean Boolean
highlight default link fishboneNumber Number
highlight default link fishboneString String
highlight default link fishboneEscape SpecialChar
highlight default link fishboneComment Comment
highlight default link fishboneMarker PreProc
highlight default link fishboneTodo Todo
highlight default link fishboneCall Function
highlight default link fishboneNamedArgument Identifier
highlight default link fishboneDefinition Identifier
highlight default link fishboneOperator Operator

let b:current_syntax = 'fishbone'
