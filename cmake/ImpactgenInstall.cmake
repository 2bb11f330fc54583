# Install rules and the CMake package: find_package(impactgen) gives impactgen::impactgen (the
# generator, an imported executable), impactgen::runtime_headers (header-only, C++17, no
# dependencies), impactgen::runtime (the generic Eigen path, C++20; needs Eigen3) and
# impactgen_generate(). A consumer that only uses generated headers needs nothing else.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(impactgen_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/impactgen")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/runtime/include/impactgen"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT runtime_headers)
install(TARGETS impactgen_runtime_headers EXPORT impactgenHeadersTargets)
install(EXPORT impactgenHeadersTargets NAMESPACE impactgen:: DESTINATION "${impactgen_cmake_dir}"
        COMPONENT runtime_headers)
if(TARGET impactgen_runtime)
  install(TARGETS impactgen_runtime EXPORT impactgenRuntimeTargets
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime)
  install(EXPORT impactgenRuntimeTargets NAMESPACE impactgen:: DESTINATION "${impactgen_cmake_dir}"
          COMPONENT runtime)
endif()
if(TARGET impactgen)
  install(TARGETS impactgen EXPORT impactgenGeneratorTargets
          RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT generator)
  install(EXPORT impactgenGeneratorTargets NAMESPACE impactgen::
          DESTINATION "${impactgen_cmake_dir}" COMPONENT generator)
endif()

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/impactgenConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/impactgenConfig.cmake"
                              INSTALL_DESTINATION "${impactgen_cmake_dir}")
# generated headers demand the runtime headers of the same version (IMPACTGEN_RUNTIME_VERSION),
# so a package satisfies only requests for its own major.minor
write_basic_package_version_file("${PROJECT_BINARY_DIR}/impactgenConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/impactgenConfig.cmake"
              "${PROJECT_BINARY_DIR}/impactgenConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/ImpactgenGenerate.cmake"
        DESTINATION "${impactgen_cmake_dir}" COMPONENT runtime_headers)
