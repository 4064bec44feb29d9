# One Catch2 executable per test file, all sharing one precompiled main. What a test links
# follows its name, so a test builds only the libraries it exercises:
#   test_lang_*.cpp   -> fishbone_lang
#   test_cli_*.cpp, test_stdlib_*.cpp, test_script*.cpp -> fishbone_stdlib and the fishbone binary
#   test_*.cpp (other) -> fishbone_geom
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(fishbone_catch_main STATIC catch_main.cpp)
target_link_libraries(fishbone_catch_main PUBLIC Catch2::Catch2)

file(GLOB FISHBONE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${FISHBONE_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fishbone_catch_main)
  if(name MATCHES "^test_lang_")
    target_link_libraries(${name} PRIVATE fishbone_lang)
  elseif(name MATCHES "^test_(cli|stdlib|script)")
    target_link_libraries(${name} PRIVATE fishbone_stdlib)
    add_dependencies(${name} fishbone)
  else()
    target_link_libraries(${name} PRIVATE fishbone_geom)
  endif()
  target_compile_definitions(${name} PRIVATE
    FISHBONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FISHBONE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    FISHBONE_BINARY="$<TARGET_FILE:fishbone>")
  # --warn NoTests: a test name that matches nothing (CTest splits names at ";") fails
  # instead of passing without running.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests
                       PROPERTIES TIMEOUT 900)
endforeach()
