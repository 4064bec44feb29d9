" fishbone's .fish scripts share the extension with the fish shell's: a file is fishbone when
" its first line is the marker `#!fishbone` (or `# fishbone ...`), or when it lies under a folder
" listed in g:fishbone_folders (e.g. let g:fishbone_folders = ['~/parts']), or when
" g:fishbone_all_fish is set. Anything else is left to Vim's own detection (filetype fish).
function! s:FishboneDetect() abort
  if getline(1) =~# '^#\%(!\|\s\)\s*fishbone\>' || get(g:, 'fishbone_all_fish', 0)
    setlocal filetype=fishbone
    return
  endif
  let l:path = expand('<afile>:p')
  for l:folder in get(g:, 'fishbone_folders', [])
    if stridx(l:path, fnamemodify(expand(l:folder), ':p')) == 0
      setlocal filetype=fishbone
      return
    endif
  endfor
endfunction
autocmd BufRead,BufNewFile *.fish call s:FishboneDetect()
