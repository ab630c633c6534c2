# Install layout, man pages and the Debian package (issue 17). The layout under the prefix:
#   bin/                                   vsa-workbench, vsa-sim, vsa-rig-sim
#   share/vsa-workbench/{studies,lessons}  found as ../share/vsa-workbench from bin/ (resources.cpp)
#   share/doc/vsa-workbench/               user guide and its screenshots, copyright, changelog.gz
#   share/man/man1/                        one page per program, from its --help (help2man)
#   share/applications, share/icons/hicolor/scalable/apps, share/metainfo   desktop integration
#   lib/udev/rules.d/                      the serial-port rule (docs/user-guide.md)
include_guard(GLOBAL)
set(VSA_APP_ID org.vsaworkbench.VsaWorkbench)  # AppStream id: names the .desktop, icon, metainfo
set(VSA_DOC_DIR share/doc/vsa-workbench)
set(VSA_PACKAGE_MAINTAINER "VSA Workbench developers <vsa-workbench@example.org>"
    CACHE STRING "Maintainer of the Debian package (Name <address>)")

set(vsa_programs vsa-sim vsa-rig-sim)
if(VSA_BUILD_GUI)
  list(APPEND vsa_programs vsa-workbench)
endif()
install(TARGETS ${vsa_programs} RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/studies ${PROJECT_SOURCE_DIR}/resources/lessons
        DESTINATION share/vsa-workbench)
install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/${VSA_APP_ID}.desktop
        DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/${VSA_APP_ID}.svg
        DESTINATION share/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/${VSA_APP_ID}.metainfo.xml
        DESTINATION share/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/udev/70-vsa-workbench.rules
        DESTINATION lib/udev/rules.d)
install(FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md ${PROJECT_SOURCE_DIR}/resources/debian/copyright
        DESTINATION ${VSA_DOC_DIR})
# The screenshots the user guide shows (its links are relative: screenshots/…).
install(FILES ${PROJECT_SOURCE_DIR}/docs/screenshots/workbench-study.png
              ${PROJECT_SOURCE_DIR}/docs/screenshots/bench.png
        DESTINATION ${VSA_DOC_DIR}/screenshots)

# Debian wants the changelog gzipped without a timestamp (gzip -n): lintian checks both.
set(vsa_gen ${PROJECT_BINARY_DIR}/generated)
configure_file(${PROJECT_SOURCE_DIR}/resources/debian/changelog.in ${vsa_gen}/changelog @ONLY)
add_custom_command(OUTPUT ${vsa_gen}/changelog.gz
                   COMMAND gzip -9nf ${vsa_gen}/changelog -c > ${vsa_gen}/changelog.gz
                   DEPENDS ${vsa_gen}/changelog VERBATIM)
set(vsa_packaged ${vsa_gen}/changelog.gz)
install(FILES ${vsa_gen}/changelog.gz DESTINATION ${VSA_DOC_DIR})

# Man pages from each program's --help and --version, at build time. Sanitizer builds are for
# the tests and never packaged (their programs may also report at exit), so they skip them.
find_program(HELP2MAN help2man)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "Man pages: not built in a sanitizer build")
elseif(NOT HELP2MAN)
  message(WARNING "help2man not found (Debian: help2man; scripts/setup.sh installs it): "
                  "the man pages are not built and not installed")
else()
  set(vsa_man_name_vsa-sim "simulate the two-inertia variable stiffness actuator")
  set(vsa_man_name_vsa-rig-sim "the virtual VSA test rig on a pseudo-terminal")
  set(vsa_man_name_vsa-workbench "desktop workbench for the variable stiffness actuator")
  foreach(program IN LISTS vsa_programs)
    set(page ${vsa_gen}/man/${program}.1)
    # UTF-8: the help texts have dashes and Greek letters; help2man's own --locale (LC_ALL in its
    # environment still wrote them as "???"). The workbench is a Qt program: --help
    # needs a platform, and must not need a display. The
    # version is given, not read from --version: the page does not carry the git revision.
    add_custom_command(
      OUTPUT ${page}.gz
      COMMAND ${CMAKE_COMMAND} -E make_directory ${vsa_gen}/man
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${HELP2MAN} --no-info
              --locale=C.UTF-8 --version-string=${PROJECT_VERSION} --name=${vsa_man_name_${program}} --output=${page} $<TARGET_FILE:${program}>
      COMMAND gzip -9nf ${page}
      DEPENDS ${program} VERBATIM
      COMMENT "Man page ${program}.1 (help2man)")
    list(APPEND vsa_packaged ${page}.gz)
    install(FILES ${page}.gz DESTINATION share/man/man1)
  endforeach()
endif()
add_custom_target(vsa_packaged_files ALL DEPENDS ${vsa_packaged})

# cpack -G DEB in the build folder: vsa-workbench_<version>_<arch>.deb.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vsa-workbench)
set(CPACK_PACKAGE_VENDOR "VSA Workbench")
set(CPACK_PACKAGE_CONTACT "${VSA_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "workbench for a two-inertia variable stiffness actuator")
# Lines under 80 columns (lintian: extended-description-line-too-long).
set(CPACK_PACKAGE_DESCRIPTION
    "VSA Workbench simulates a variable stiffness actuator modelled as a
two-inertia system, after Yang et al., Mathematics 2023: LuGre friction,
gravity, constant and variable stiffness, and the LMI-based disturbance
observer with sliding-mode control. It reproduces the paper's figures,
teaches with guided lessons, and runs the same controllers against a
test rig over a serial or CAN link or against a virtual rig, with live
plots, logging and replay.
The package holds the Qt desktop workbench (vsa-workbench), the command
line (vsa-sim) and the virtual rig (vsa-rig-sim), the paper's studies
and the lessons.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # lintian: unstripped-binary-or-object
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
    GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${VSA_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends: from the libraries the programs link (dpkg-dev)
include(CPack)
