# fishbone_stdlib: binds geometry into the language (builtin tables) and holds the modules
# written in .fish (stdlib/*.fish), embedded into the binary.
file(GLOB FISHBONE_STDLIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB FISHBONE_STDLIB_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.fish)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_modules.inc)
# A ;-list would split into separate command words: pass the modules |-separated.
string(REPLACE ";" "|" modules_argument "${FISHBONE_STDLIB_MODULES}")
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} "-DSOURCES=${modules_argument}" -DOUTPUT=${embedded}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${FISHBONE_STDLIB_MODULES} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding stdlib/*.fish"
  VERBATIM)
add_library(fishbone_stdlib STATIC ${FISHBONE_STDLIB_SOURCES} ${embedded})
target_include_directories(fishbone_stdlib PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fishbone_stdlib PUBLIC fishbone_geom fishbone_lang)
