# fishbone_stdlib: binds geometry into the language (builtin tables) and holds the modules
# written in .fish (stdlib/*.fish), embedded into the binary.
file(GLOB FISHBONE_STDLIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_stdlib STATIC ${FISHBONE_STDLIB_SOURCES})
target_link_libraries(fishbone_stdlib PUBLIC fishbone_geom fishbone_lang)
