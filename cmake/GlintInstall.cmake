# What `cmake --install` puts beside the glint executable: libglint.so, the public headers,
# the CMake package (find_package(glint) gives glint::glint) and a pkg-config file.
include(CMakePackageConfigHelpers)
set(GLINT_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/glint")

install(TARGETS glint_shared EXPORT glintTargets
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/glint" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT glintTargets NAMESPACE glint:: DESTINATION "${GLINT_CMAKE_DIR}")

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/glintConfig.cmake.in"
                              "${CMAKE_CURRENT_BINARY_DIR}/glintConfig.cmake"
                              INSTALL_DESTINATION "${GLINT_CMAKE_DIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/glintConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/glintConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/glintConfigVersion.cmake"
        DESTINATION "${GLINT_CMAKE_DIR}")

# The prefix as seen from the .pc file's folder, so that the file works under any prefix.
file(RELATIVE_PATH GLINT_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file("${CMAKE_CURRENT_LIST_DIR}/glint.pc.in" "${CMAKE_CURRENT_BINARY_DIR}/glint.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/glint.pc"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
