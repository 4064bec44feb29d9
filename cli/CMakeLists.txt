# The fishbone command: a thin client over stdlib.
file(GLOB FISHBONE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fishbone ${FISHBONE_CLI_SOURCES})
target_link_libraries(fishbone PRIVATE fishbone_stdlib CLI11::CLI11)
