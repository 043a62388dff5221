# SPDX-License-Identifier: Apache-2.0
# Install rules of the firmware libraries (docs/architecture.md, "Using the core in another
# project"): headers, static libraries, the CMake package `auv` (find_package(auv CONFIG),
# targets auv::core, auv::hal, auv::app, auv::hal_memory, and on hosts auv::hal_posix,
# auv::hal_socketcan, auv::assert_abort) with its version file, and the pkg-config file auv.pc.
include(CMakePackageConfigHelpers)

set(AUV_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/auv CACHE STRING
    "Where the auv CMake package files go, relative to the prefix")

set(_auv_targets auv_core auv_hal auv_app auv_hal_memory)
set(_auv_header_dirs core/include hal/include hal/memory/include firmware/app/include)
set(_auv_pc_libs "-lauv_app -lauv_hal_memory")
if(TARGET auv_hal_socketcan)
  list(APPEND _auv_targets auv_hal_socketcan)
  list(APPEND _auv_header_dirs hal/socketcan/include)
  string(APPEND _auv_pc_libs " -lauv_hal_socketcan")
endif()
if(TARGET auv_hal_posix)
  list(APPEND _auv_targets auv_hal_posix auv_assert_abort)
  list(APPEND _auv_header_dirs hal/posix/include)
  string(APPEND _auv_pc_libs " -lauv_hal_posix")
endif()
string(APPEND _auv_pc_libs " -lauv_core")

install(TARGETS ${_auv_targets} EXPORT auvTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/auv/objects
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(_d ${_auv_header_dirs})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(EXPORT auvTargets NAMESPACE auv:: DESTINATION ${AUV_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/auvConfig.cmake.in
  ${PROJECT_BINARY_DIR}/auvConfig.cmake INSTALL_DESTINATION ${AUV_INSTALL_CMAKEDIR})
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/auvConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/auvConfig.cmake ${PROJECT_BINARY_DIR}/auvConfigVersion.cmake
        DESTINATION ${AUV_INSTALL_CMAKEDIR})

# pkg-config: the same libraries; C++17 and the contract-violation hook are the user's (the .pc
# cannot carry an object file: define auv::auvAssertFailed, see auv.pc's Description).
set(AUV_PC_LIBS "${_auv_pc_libs}")
# The .pc finds its prefix from its own folder (${pcfiledir}), so that `cmake --install --prefix`
# anywhere gives a working file.
string(REGEX REPLACE "[^/]+" ".." AUV_PC_UP "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
configure_file(${CMAKE_CURRENT_LIST_DIR}/auv.pc.in ${PROJECT_BINARY_DIR}/auv.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/auv.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/auv)
