# Install rules, the exported CMake package (find_package(OgSgg CONFIG)), the pkg-config file, and
# the Debian packages CPack writes from them (scripts/build-packages.sh). Components:
#   cli     ogsgg, its command modules, the image codecs module, the data (resources, ontologies,
#           sample data), the man page and the bash completion            -> package ogsgg
#   studio  ogsgg-studio, its .desktop file, icon and MIME type              -> package ogsgg-studio
#   dev     the headless core's static libraries, headers, CMake and pkg-config files -> libogsgg-dev
#   python  the ogsgg Python package                                        -> python3-ogsgg
include(CMakePackageConfigHelpers)

# The headless core as others link it. core/train and core/experiment need LibTorch and stay inside
# the project (their commands are in the CLI).
set(OGSGG_EXPORTED_LIBS util image scene ontology pipeline scores eval model inspect detect synth)
set(_ogsgg_targets)
foreach(lib IN LISTS OGSGG_EXPORTED_LIBS)
  set_target_properties(ogsgg_${lib} PROPERTIES EXPORT_NAME ${lib})
  list(APPEND _ogsgg_targets ogsgg_${lib})
endforeach()
install(TARGETS ${_ogsgg_targets} EXPORT OgSggTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ogsgg)
foreach(lib IN LISTS OGSGG_EXPORTED_LIBS)
  install(DIRECTORY core/${lib}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ogsgg/core/${lib} COMPONENT dev
          FILES_MATCHING PATTERN "*.h")
endforeach()
set(OGSGG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/OgSgg)
install(EXPORT OgSggTargets NAMESPACE OgSgg:: DESTINATION ${OGSGG_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(cmake/OgSggConfig.cmake.in ${CMAKE_BINARY_DIR}/OgSggConfig.cmake
                              INSTALL_DESTINATION ${OGSGG_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/OgSggConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/OgSggConfig.cmake ${CMAKE_BINARY_DIR}/OgSggConfigVersion.cmake
        DESTINATION ${OGSGG_CMAKE_DIR} COMPONENT dev)
# pkg-config: one module, the whole headless core (static: every library and dependency on Libs).
set(OGSGG_PC_LIBS "")
foreach(lib synth detect inspect model eval scores pipeline ontology scene image util)
  string(APPEND OGSGG_PC_LIBS " -logsgg_${lib}")
endforeach()
file(RELATIVE_PATH OGSGG_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
configure_file(cmake/ogsgg.pc.in ${CMAKE_BINARY_DIR}/ogsgg.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/ogsgg.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

# The programs and what they load and read at run time.
get_property(OGSGG_COMMAND_MODULES GLOBAL PROPERTY OGSGG_COMMAND_MODULES)
install(TARGETS ogsgg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
install(TARGETS ogsgg_imagecodecs LIBRARY DESTINATION ${OGSGG_INSTALL_MODULEDIR} COMPONENT cli)
install(TARGETS ${OGSGG_COMMAND_MODULES} LIBRARY DESTINATION ${OGSGG_INSTALL_MODULEDIR} COMPONENT cli)
install(DIRECTORY resources/ DESTINATION ${OGSGG_INSTALL_DATADIR}/resources COMPONENT cli PATTERN "desktop" EXCLUDE)
install(DIRECTORY ontologies/ DESTINATION ${OGSGG_INSTALL_DATADIR}/ontologies COMPONENT cli)
install(DIRECTORY sample_data/ DESTINATION ${OGSGG_INSTALL_DATADIR}/sample_data COMPONENT cli)
install(FILES scripts/completion/ogsgg.bash RENAME ogsgg DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions COMPONENT cli)

# The man page, from the CLI's own --help (help2man), when help2man is there.
find_program(OGSGG_HELP2MAN help2man)
if(OGSGG_SANITIZE OR OGSGG_FUZZ)
  # Sanitizer builds are for tests: no man page (and nothing of theirs is installed).
elseif(OGSGG_HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/man/ogsgg.1
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${OGSGG_HELP2MAN} -DOGSGG=$<TARGET_FILE:ogsgg> -DOUT=${CMAKE_BINARY_DIR}/man/ogsgg.1
            -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/OgsggManPage.cmake
    DEPENDS ogsgg ${OGSGG_COMMAND_MODULES} ${PROJECT_SOURCE_DIR}/cmake/OgsggManPage.cmake
    COMMENT "Man page ogsgg.1 from ogsgg --help")
  add_custom_target(ogsgg_man ALL DEPENDS ${CMAKE_BINARY_DIR}/man/ogsgg.1)
  install(FILES ${CMAKE_BINARY_DIR}/man/ogsgg.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT cli)
else()
  message(STATUS "help2man not found: no man page (apt-get install help2man)")
endif()

if(TARGET ogsgg-studio)
  install(TARGETS ogsgg-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT studio)
  install(FILES resources/desktop/ogsgg-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT studio)
  install(FILES resources/desktop/ogsgg-project.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages COMPONENT studio)
  install(FILES resources/icons/ogsgg-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT studio)
endif()

include(OgsggPackaging)
