# libliggghts_mikami.so: the Mikami capillary-bridge cohesion model, registered into
# Debian's binary LIGGGHTS 3.8 by a static initializer (no LIGGGHTS rebuild).
# liggghts-mikami: a launcher that behaves like `liggghts -in script` with the plugin
# linked in.  LD_PRELOAD=libliggghts_mikami.so liggghts ... works as well.
file(GLOB PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT PLUGIN_SOURCES)
    message(FATAL_ERROR "liggghts-plugins: no sources in ${CMAKE_CURRENT_SOURCE_DIR}/src")
endif()
add_library(liggghts_mikami SHARED ${PLUGIN_SOURCES})
target_include_directories(liggghts_mikami PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(liggghts_mikami PUBLIC LIGGGHTS::liggghts)
# hidden visibility: the plugin must not export copies of LIGGGHTS' templates
# (NormalModel<HOOKE>, Settings, ...) that would override the library's own.
set_target_properties(liggghts_mikami PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# -O3: the contact-model chain (surface, normal, cohesion, tangential) is
# inlined into the pair loop, as in the library's own build of its styles
target_compile_options(liggghts_mikami PRIVATE -Wno-unused-parameter $<$<CONFIG:Release>:-O3>)
target_link_options(liggghts_mikami PRIVATE -Wl,-z,defs)

add_executable(liggghts-mikami ${CMAKE_CURRENT_SOURCE_DIR}/launcher/main.cpp)
target_link_libraries(liggghts-mikami PRIVATE liggghts_mikami LIGGGHTS::liggghts)
set_target_properties(liggghts-mikami PROPERTIES BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
