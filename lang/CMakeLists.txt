# fishbone_lang: grammar, AST, checker, evaluator of .fish scripts. Knows geometry only through
# the builtin table that stdlib fills in.
file(GLOB FISHBONE_LANG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(FISHBONE_LANG_SOURCES)
  add_library(fishbone_lang STATIC ${FISHBONE_LANG_SOURCES})
else()
  add_library(fishbone_lang INTERFACE)
endif()
if(FISHBONE_LANG_SOURCES)
  target_link_libraries(fishbone_lang PUBLIC fishbone_options taocpp::pegtl fmt::fmt)
else()
  target_link_libraries(fishbone_lang INTERFACE fishbone_options taocpp::pegtl fmt::fmt)
endif()
