# The fishbone command: a thin client over stdlib.
file(GLOB FISHBONE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fishbone ${FISHBONE_CLI_SOURCES})
target_link_libraries(fishbone PRIVATE fishbone_stdlib CLI11::CLI11)
# The REPL's line editing (libedit, BSD licence); without it the REPL reads plain lines.
if(EDIT_LIBRARY AND EDIT_INCLUDE_DIR)
  target_link_libraries(fishbone PRIVATE ${EDIT_LIBRARY})
  target_include_directories(fishbone PRIVATE ${EDIT_INCLUDE_DIR})
  target_compile_definitions(fishbone PRIVATE FISHBONE_HAVE_LIBEDIT=1)
endif()
