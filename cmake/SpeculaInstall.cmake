# SPDX-License-Identifier: Apache-2.0
# `cmake --install build --prefix P` gives P/bin/specula, the shared libraries, the headers
# and P/lib/cmake/Specula, so a user project can find_package(Specula). The targets are
# Specula::<library without its specula_ prefix>: Specula::specula (everything a program
# links), Specula::materials, Specula::translator (what a plugin links, through
# specula_add_plugin), Specula::sceneio, Specula::renderer, Specula::imaging, ...
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SPECULA_LIBS specula_texels specula_materials specula_sceneio specula_importer specula_imaging
  specula_renderer
  specula_translator specula_validation specula_report specula_plugin_check)
set_target_properties(${SPECULA_LIBS} specula PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set_target_properties(specula PROPERTIES EXPORT_NAME specula)
foreach(t IN LISTS SPECULA_LIBS)
  string(REPLACE "specula_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${SPECULA_LIBS} specula specula_warnings EXPORT SpeculaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The imaging module (imaging/module_api.h) is no linked library: libspecula_imaging.so loads it
# from the specula/ folder beside itself, so it goes there, finding Specula's libraries one up.
set_target_properties(specula_imaging_oiio PROPERTIES INSTALL_RPATH "$ORIGIN/..")
install(TARGETS specula_imaging_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/specula)
set_target_properties(specula_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS specula_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir materials renderer sceneio importer imaging translator validation report plugincheck)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/specula/${dir}
    FILES_MATCHING PATTERN "*.h" PATTERN "suite" EXCLUDE)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/include/specula/specula.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/specula)
install(FILES ${PROJECT_SOURCE_DIR}/imaging/config.ocio DESTINATION ${CMAKE_INSTALL_DATADIR}/specula)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/validation/suite DESTINATION ${CMAKE_INSTALL_DATADIR}/specula)
# `specula bench` finds its scenes in share/specula/bench when installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/bench/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/specula/bench)

install(EXPORT SpeculaTargets NAMESPACE Specula:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Specula)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/SpeculaConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/SpeculaConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Specula)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SpeculaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/SpeculaConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/SpeculaConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/SpeculaPlugin.cmake ${PROJECT_SOURCE_DIR}/cmake/SpeculaEmbed.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Specula)
