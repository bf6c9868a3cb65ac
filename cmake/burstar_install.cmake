# cmake --install: headers, libburstar, the burstar tool, a CMake package (find_package(burstar)) and burstar.pc.
include(CMakePackageConfigHelpers)

set(BURSTAR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/burstar)

install(TARGETS burstar EXPORT burstarTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS burstar_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# What `burstar bench` and `burstar report` need at run time: the report script and the paper's figures.
install(FILES ${PROJECT_SOURCE_DIR}/bench/report.py DESTINATION ${CMAKE_INSTALL_DATADIR}/burstar)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/benchmarks/paper/reference/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/burstar/reference)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/burstar DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")

install(EXPORT burstarTargets NAMESPACE burstar:: DESTINATION ${BURSTAR_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/burstarConfig.cmake.in
  ${PROJECT_BINARY_DIR}/burstarConfig.cmake
  INSTALL_DESTINATION ${BURSTAR_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
# 0.x releases make no compatibility promise beyond the minor version.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/burstarConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/burstarConfig.cmake
  ${PROJECT_BINARY_DIR}/burstarConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/burstar_ompl_target.cmake
  DESTINATION ${BURSTAR_CMAKE_DIR})

# pkg-config: OMPL's ompl.pc cannot be required (broken on Debian 12), so its flags are written out here.
get_target_property(BURSTAR_EIGEN_INCLUDE_DIRS Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(BURSTAR_PC_CFLAGS "")
foreach(dir ${OMPL_INCLUDE_DIR} ${BURSTAR_EIGEN_INCLUDE_DIRS})
  string(APPEND BURSTAR_PC_CFLAGS " -I${dir}")
endforeach()
string(STRIP "${BURSTAR_PC_CFLAGS}" BURSTAR_PC_CFLAGS)
set(BURSTAR_PC_LIBS "-L${OMPL_LIBRARY_DIR} -lompl -lboost_filesystem -lboost_system -lpthread")
file(RELATIVE_PATH BURSTAR_PC_PREFIX_FROM_PCDIR
  ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" BURSTAR_PC_PREFIX_FROM_PCDIR "${BURSTAR_PC_PREFIX_FROM_PCDIR}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/burstar.pc.in ${PROJECT_BINARY_DIR}/burstar.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/burstar.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
