# Install rules and the package config: find_package(steady) gives steady::otg, and
# steady::control once that layer exists.
include(CMakePackageConfigHelpers)

set(steady_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/steady)
set(steady_exported_targets steady_otg)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/steady/otg
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/steady)
if(TARGET steady_control)
  list(APPEND steady_exported_targets steady_control)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/steady/control
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/steady)
endif()

install(TARGETS ${steady_exported_targets}
        EXPORT steadyTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT steadyTargets NAMESPACE steady:: DESTINATION ${steady_cmake_dir})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/steadyConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/steadyConfig.cmake
                              INSTALL_DESTINATION ${steady_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/steadyConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/steadyConfig.cmake
              ${PROJECT_BINARY_DIR}/steadyConfigVersion.cmake
        DESTINATION ${steady_cmake_dir})
