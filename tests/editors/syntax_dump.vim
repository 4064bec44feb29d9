" Used by tests/test_editors.cpp: writes to $DUMP the buffer's filetype, then one line per buffer
" line with the syntax group of every byte (comma-separated, empty outside any group).
let s:out = ['filetype=' . &filetype]
for s:n in range(1, line('$'))
  let s:row = []
  for s:c in range(1, strlen(getline(s:n)))
    call add(s:row, synIDattr(synID(s:n, s:c, 1), 'name'))
  endfor
  call add(s:out, join(s:row, ','))
endfor
call writefile(s:out, $DUMP)
