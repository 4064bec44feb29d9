# libFuzzer targets (docs/fuzzing.md). Built only with Clang and -DFISHBONE_FUZZ=ON, never by the
# default build; the root CMakeLists.txt adds -fsanitize=fuzzer-no-link (and the sanitizers of
# FISHBONE_FUZZ_SANITIZERS) to every library when FISHBONE_FUZZ is on.
#   fuzz_script          parser, checker and evaluator (core builtins) on one script, tight limits
#   fuzz_mesh_obj/off/ply/stl   one mesh reader each, from memory
#   fuzz_parameter_sets  the -p parameter-set reader
#
# Without FISHBONE_FUZZ (any compiler), the same targets are built with replay_main.cpp instead
# of libFuzzer as replay_<target>, and the test suite runs each once over its seed corpus and
# fuzz/regressions/<target>/ (the inputs a fuzzer found: each must keep passing).
if(FISHBONE_FUZZ)
  add_custom_target(fuzz)
endif()

set(seeds_script ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tests/lang_scripts
    ${PROJECT_SOURCE_DIR}/tests/lang_scripts/modules ${PROJECT_SOURCE_DIR}/tests/bad_inputs/scripts
    ${PROJECT_SOURCE_DIR}/stdlib)
set(seeds_parameter_sets ${PROJECT_SOURCE_DIR}/tests/bad_inputs/params)

function(fishbone_fuzz_target name source)
  if(FISHBONE_FUZZ)
    add_executable(${name} ${source} ${ARGN})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz ${name})
    set(target ${name})
  else()
    set(target replay_${name})
    add_executable(${target} ${source} ${ARGN} replay_main.cpp)
  endif()
  target_link_libraries(${target} PRIVATE fishbone_options)
  set(${name}_target ${target} PARENT_SCOPE)
endfunction()

# The replay test of a target: its seeds (folders, or files matched by a glob) and regressions.
function(fishbone_replay_test name)
  if(FISHBONE_FUZZ OR NOT FISHBONE_BUILD_TESTS)
    return()
  endif()
  set(inputs)
  foreach(seed ${ARGN})
    if(IS_DIRECTORY ${seed})
      list(APPEND inputs ${seed})
    else()
      file(GLOB matched ${seed})
      list(APPEND inputs ${matched})
    endif()
  endforeach()
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(IS_DIRECTORY ${regressions})
    list(APPEND inputs ${regressions})
  endif()
  add_test(NAME fuzz_replay_${name} COMMAND replay_${name} ${inputs})
endfunction()

fishbone_fuzz_target(fuzz_script script_fuzz.cpp)
target_link_libraries(${fuzz_script_target} PRIVATE fishbone_lang)
fishbone_replay_test(fuzz_script ${seeds_script})

foreach(format obj off ply stl)
  fishbone_fuzz_target(fuzz_mesh_${format} mesh_fuzz.cpp)
  target_link_libraries(${fuzz_mesh_${format}_target} PRIVATE fishbone_mesh)
  target_compile_definitions(${fuzz_mesh_${format}_target} PRIVATE
                             FISHBONE_FUZZ_FORMAT=${format})
  fishbone_replay_test(fuzz_mesh_${format} ${PROJECT_SOURCE_DIR}/tests/bad_inputs/meshes/*.${format}
                       ${PROJECT_SOURCE_DIR}/data/*.${format})
endforeach()

fishbone_fuzz_target(fuzz_parameter_sets parameter_sets_fuzz.cpp
                     ${PROJECT_SOURCE_DIR}/cli/parameter_sets.cpp)
target_link_libraries(${fuzz_parameter_sets_target} PRIVATE fishbone_lang)
fishbone_replay_test(fuzz_parameter_sets ${seeds_parameter_sets})
