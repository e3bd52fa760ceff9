# cmake --install: the programs, the data files they read, and the libraries
# with their headers and a CMake package, so that another project can
#   find_package(wbc REQUIRED)
#   target_link_libraries(its_target PRIVATE wbc::config)
# Layout under the prefix:
#   bin/                     wbcd, wbc-sim, wbc-estop, wbc-scenario, wbc-ctl,
#                            wbc-model-info, wbc-urdf2mjcf, wbc-bench,
#                            wbc-self-collision-bench, wbc-robot-emulator,
#                            wbc-hwbridge, wbc-filmstrip, wbc-viewer, wbc-plan,
#                            wbc-busfuzz, wbc-relay
#   share/wbc/               model/coman/*, mjcf/*.xml, controllers/config/*.yaml,
#                            scenarios/*.yaml (laid out as in the repository; the
#                            installed programs read their defaults here,
#                            model/data_path.h)
#   include/wbc/             controllers/..., model/..., daemon/..., lcmtypes/*.h
#                            and the generated wbc/*.hpp
#   lib/                     the static libraries
#   lib/cmake/wbc/           wbcConfig.cmake, wbcTargets.cmake, ...

include(CMakePackageConfigHelpers)

set(WBC_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/wbc)
set(WBC_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/wbc)
set(WBC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/wbc)

# Programs.
install(TARGETS wbcd wbc-sim wbc-estop wbc-scenario wbc-ctl wbc-model-info wbc-urdf2mjcf wbc-bench
                wbc-self-collision-bench wbc-robot-emulator wbc-hwbridge wbc-filmstrip wbc-viewer wbc-plan wbc-busfuzz
                wbc-relay
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Data: the robot, its MJCF, the shipped stack files and the scenarios. The
# scenarios name the others by relative paths (../controllers/config/...),
# which this layout keeps.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/model/coman DESTINATION ${WBC_INSTALL_DATADIR}/model)
install(FILES ${PROJECT_SOURCE_DIR}/mjcf/coman.xml ${PROJECT_SOURCE_DIR}/mjcf/coman_scene.xml
        DESTINATION ${WBC_INSTALL_DATADIR}/mjcf)
file(GLOB wbc_stack_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/controllers/config/*.yaml)
install(FILES ${wbc_stack_files} DESTINATION ${WBC_INSTALL_DATADIR}/controllers/config)
file(GLOB wbc_scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
install(FILES ${wbc_scenario_files} DESTINATION ${WBC_INSTALL_DATADIR}/scenarios)

# Libraries, exported as wbc::<name without wbc_>: wbc::model, wbc::config, ...
set(wbc_exported_libraries wbc_lcmtypes wbc_model wbc_solvers wbc_stack wbc_tasks
    wbc_constraints wbc_stack_file wbc_config wbc_state_gate wbc_daemon)
foreach(library ${wbc_exported_libraries})
  string(REGEX REPLACE "^wbc_" "" name ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${name})
  get_target_property(type ${library} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set(scope PUBLIC)
  endif()
  # Headers are included from the repository root ("model/robot_model.h");
  # installed, from include/wbc.
  target_include_directories(${library} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${WBC_INSTALL_INCLUDEDIR}>)
endforeach()
install(TARGETS ${wbc_exported_libraries} EXPORT wbcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Their headers. model/urdf_pose.h (urdfdom's types) and model/data_path.h
# (the programs' own lookup) stay inside.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/model/ DESTINATION ${WBC_INSTALL_INCLUDEDIR}/model
        FILES_MATCHING PATTERN "*.h"
        PATTERN "urdf_pose.h" EXCLUDE PATTERN "data_path.h" EXCLUDE PATTERN "coman" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/controllers/
        DESTINATION ${WBC_INSTALL_INCLUDEDIR}/controllers FILES_MATCHING PATTERN "*.h")
file(GLOB wbc_daemon_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/daemon/*.h)
install(FILES ${wbc_daemon_headers} DESTINATION ${WBC_INSTALL_INCLUDEDIR}/daemon)
file(GLOB wbc_lcmtypes_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lcmtypes/*.h)
install(FILES ${wbc_lcmtypes_headers} DESTINATION ${WBC_INSTALL_INCLUDEDIR}/lcmtypes)
install(DIRECTORY ${PROJECT_BINARY_DIR}/lcmtypes/cpp/wbc DESTINATION ${WBC_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")

# The package: targets, the config that finds their dependencies, version.
install(EXPORT wbcTargets NAMESPACE wbc:: DESTINATION ${WBC_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/wbcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/wbcConfig.cmake
  INSTALL_DESTINATION ${WBC_INSTALL_CMAKEDIR}
  PATH_VARS WBC_INSTALL_DATADIR WBC_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/wbcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/wbcConfig.cmake ${PROJECT_BINARY_DIR}/wbcConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/WbcImportedLibraries.cmake
        DESTINATION ${WBC_INSTALL_CMAKEDIR})
