# SPDX-License-Identifier: Apache-2.0
# specula_add_plugin(NAME SOURCES src... [TEMPLATE file.pov...] [TEMPLATE_FUNCTION fn]
#                    [OUTPUT_DIRECTORY dir])
# An external Specula plugin as a loadable module, lib<NAME>.so, for SPECULA_PLUGIN_PATH
# (docs/plugins-external.md). It links Specula::materials and Specula::translator (the plugin
# contract, the registry, the POV-Ray implementations) and hides every symbol but the entry
# points. Each TEMPLATE is embedded as text, keyed by its file name: the plugin declares
#   namespace specula { const std::map<std::string, std::string>& <fn>(); }
# and reads <fn>().at("file.pov"); <fn> is TEMPLATE_FUNCTION, by default <NAME>_templates.
# The same call works in Specula's own tree and against an installed package
# (find_package(Specula) provides it).
include_guard(GLOBAL)
include(${CMAKE_CURRENT_LIST_DIR}/SpeculaEmbed.cmake)

function(specula_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TEMPLATE_FUNCTION;OUTPUT_DIRECTORY" "SOURCES;TEMPLATE")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "specula_add_plugin(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "specula_add_plugin(${name}): SOURCES is required")
  endif()
  add_library(${name} MODULE ${arg_SOURCES})
  if(arg_TEMPLATE)
    if(NOT arg_TEMPLATE_FUNCTION)
      set(arg_TEMPLATE_FUNCTION ${name}_templates)
    endif()
    set(files "")
    foreach(t IN LISTS arg_TEMPLATE)
      get_filename_component(abs "${t}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
      if(NOT EXISTS "${abs}")
        message(FATAL_ERROR "specula_add_plugin(${name}): TEMPLATE ${t}: no such file")
      endif()
      list(APPEND files "${abs}")
    endforeach()
    # Keyed by file name alone, so the key does not depend on where the sources sit.
    list(GET files 0 first)
    get_filename_component(base "${first}" DIRECTORY)
    set(out "${CMAKE_CURRENT_BINARY_DIR}/${name}_templates.cpp")
    specula_embed_files("${out}" ${arg_TEMPLATE_FUNCTION} "${base}" ${files})
    target_sources(${name} PRIVATE "${out}")
  endif()
  target_link_libraries(${name} PRIVATE Specula::materials Specula::translator)
  target_compile_features(${name} PRIVATE cxx_std_20)
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(arg_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${arg_OUTPUT_DIRECTORY}")
  endif()
endfunction()
