# Install and export: headers, libraries, the gqmesh executable, a CMake package (config, version file
# with SameMajorVersion, targets) and a pkg-config file.
include_guard(GLOBAL)
include(CMakePackageConfigHelpers)

set(GQ_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/gqmesh" CACHE STRING "Where the CMake package goes")

install(TARGETS gq_predicates gq_kernel gq_mesher gq_gqmesh
        EXPORT gqmeshTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(layer predicates kernel mesher)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${layer}/include/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES "${GQ_KERNEL_CONFIG_INCLUDE}/gq/kernel/build_config.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gq/kernel)
if(TARGET gqmesh)
  install(TARGETS gqmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(EXPORT gqmeshTargets NAMESPACE gq:: FILE gqmeshTargets.cmake DESTINATION ${GQ_INSTALL_CMAKEDIR})
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/gqmeshConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/gqmeshConfig.cmake"
                              INSTALL_DESTINATION ${GQ_INSTALL_CMAKEDIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/gqmeshConfigVersion.cmake"
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/gqmeshConfig.cmake" "${PROJECT_BINARY_DIR}/gqmeshConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/FindGMP.cmake" "${PROJECT_SOURCE_DIR}/cmake/FindMPFR.cmake"
        DESTINATION ${GQ_INSTALL_CMAKEDIR})

# The .pc file finds its prefix relative to itself, so the installed tree can be moved (or installed
# with cmake --install --prefix somewhere else than CMAKE_INSTALL_PREFIX).
file(RELATIVE_PATH GQ_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file("${PROJECT_SOURCE_DIR}/cmake/gqmesh.pc.in" "${PROJECT_BINARY_DIR}/gqmesh.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/gqmesh.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
