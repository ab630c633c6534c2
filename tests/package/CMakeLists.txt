# The Debian package (issue 17): cpack -G DEB in this build tree (it packages the programs already
# built, it does not build), unpacked with dpkg-deb -x into a temporary root outside the build
# and source trees, and run from there; then lintian, appstreamcli and desktop-file-validate.
# Only in a GUI build (the package holds vsa-workbench) that is not a sanitizer build: those are for
# the tests and never packaged (cmake/VsaPackaging.cmake builds no man pages for them).
if(VSA_BUILD_GUI AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME package.deb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_VERSION})
  # lintian reads the whole package: tens of seconds on a loaded machine.
  set_tests_properties(package.deb PROPERTIES LABELS package TIMEOUT 300)
endif()
