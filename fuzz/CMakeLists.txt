# libFuzzer targets (docs/fuzzing.md). Built only with Clang and -DFISHBONE_FUZZ=ON, never by the
# default build; the root CMakeLists.txt adds -fsanitize=fuzzer-no-link (and the sanitizers of
# FISHBONE_FUZZ_SANITIZERS) to every library when FISHBONE_FUZZ is on.
#   fuzz_script          parser, checker and evaluator (core builtins) on one script, tight limits
#   fuzz_mesh_obj/off/ply/stl   one mesh reader each, from memory
#   fuzz_parameter_sets  the -p parameter-set reader
add_custom_target(fuzz)

function(fishbone_fuzz_target name source)
  add_executable(${name} ${source} ${ARGN})
  target_link_libraries(${name} PRIVATE fishbone_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz ${name})
endfunction()

fishbone_fuzz_target(fuzz_script script_fuzz.cpp)
target_link_libraries(fuzz_script PRIVATE fishbone_lang)

foreach(format obj off ply stl)
  fishbone_fuzz_target(fuzz_mesh_${format} mesh_fuzz.cpp)
  target_link_libraries(fuzz_mesh_${format} PRIVATE fishbone_mesh)
  target_compile_definitions(fuzz_mesh_${format} PRIVATE FISHBONE_FUZZ_FORMAT=${format})
endforeach()

fishbone_fuzz_target(fuzz_parameter_sets parameter_sets_fuzz.cpp
                     ${PROJECT_SOURCE_DIR}/cli/parameter_sets.cpp)
target_link_libraries(fuzz_parameter_sets PRIVATE fishbone_lang)
