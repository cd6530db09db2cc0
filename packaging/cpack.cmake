# Packages: a .deb and a .tar.gz with the binary, the example projects, the assets, a desktop entry and an icon.
# Included last from the top-level CMakeLists.txt, so every install() rule of the tree is known.
include(GNUInstallDirs)
# Packaging installs what is built; it does not build "all" first (that would compile the tests and
# benchmarks too, and race a build running in the same tree while the packaging test runs).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY TRUE)

install(DIRECTORY ${CMAKE_SOURCE_DIR}/projects/ DESTINATION ${CMAKE_INSTALL_DATADIR}/waymark/projects
        FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/waymark/assets)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/waymark.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_SOURCE_DIR}/assets/icon.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME waymark.svg)

set(CPACK_PACKAGE_NAME waymark)
set(CPACK_PACKAGE_VENDOR "Waymark")
set(CPACK_PACKAGE_CONTACT "Waymark maintainers <waymark@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Landmark placement with a localization guarantee, and robot formations")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_FILE_NAME "waymark-${PROJECT_VERSION}-${CMAKE_SYSTEM_PROCESSOR}")
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# dpkg-shlibdeps (dpkg-dev and file, which the set-up installs) finds the package of every library the binary
# links. The rest is added by hand: the ImGui OpenGL3 loader opens libGL at run time (dlopen), and the
# headless renderer needs Mesa's EGL vendor and its software rasterizer, which no linker dependency shows.
set(WAYMARK_RUNTIME_DEPENDS "libgl1, libegl1, libegl-mesa0, libgl1-mesa-dri, fonts-dejavu-core")
find_program(WAYMARK_DPKG_SHLIBDEPS dpkg-shlibdeps)
find_program(WAYMARK_FILE_UTILITY file)  # CPack's shlibdeps step needs it too
if(WAYMARK_DPKG_SHLIBDEPS AND WAYMARK_FILE_UTILITY)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${WAYMARK_RUNTIME_DEPENDS}")
else()
  # Without dpkg-dev the list is written out: the Debian 12 packages of every library waymark links
  # (test_package.sh checks each NEEDED entry of the binary against it).
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libc6, libstdc++6, libgcc-s1, libtbb12, libnlopt0, libassimp5, libdraco7, libcairo2, libdxflib3, libstb0, libapriltag3, libopencv-core406, libopencv-imgproc406, libopencv-contrib406, libglfw3, libopengl0, ${WAYMARK_RUNTIME_DEPENDS}")
endif()

include(CPack)

# The packaging test: builds the .deb, unpacks it into a scratch root and runs its binary headless.
if(WAYMARK_BUILD_TESTS)
  add_test(NAME packaging_deb
           COMMAND ${CMAKE_SOURCE_DIR}/packaging/test_package.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(packaging_deb PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  add_test(NAME setup_names_missing_package COMMAND sh ${CMAKE_SOURCE_DIR}/packaging/test_setup_diagnosis.sh)
  set_tests_properties(setup_names_missing_package PROPERTIES TIMEOUT 120)
endif()
