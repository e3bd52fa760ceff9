# The install test (ctest install_and_consume), run with cmake -P:
#  1. cmake --install BUILD_DIR --prefix PREFIX (PREFIX emptied first);
#  2. the programs, data files, headers and package files are where
#     README.md ("Using it from another project") says;
#  3. the installed programs read their default files from PREFIX/share/wbc
#     (their --help names it), wbc-model-info stands the installed COMAN, and
#     the installed wbc-scenario runs a short reach with the wbcd and wbc-sim
#     beside it and the installed stack and model (LCM port 7771);
#  4. consumer/ configures against PREFIX alone (find_package(wbc REQUIRED)),
#     builds (with every installed header) and loads coman_squat.yaml with
#     the installed model.
cmake_minimum_required(VERSION 3.16)
foreach(var BUILD_DIR PREFIX CONSUMER_SOURCE CONSUMER_BUILD GENERATOR CXX_COMPILER SCENARIO)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_test.cmake: -D${var}=... is required")
  endif()
endforeach()

# Runs COMMAND; fails the test unless it exits 0. Its stdout and stderr, in
# `output`.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: exit status ${rc}\n${out}\n${err}")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

# Fails unless `text` holds `expected`.
function(expect what text expected)
  string(FIND "${text}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "${what}: expected to find\n  ${expected}\nin\n${text}")
  endif()
endfunction()

get_filename_component(work ${PREFIX} DIRECTORY)
set(scenario_out ${work}/scenario)
file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BUILD} ${scenario_out})
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})

set(data ${PREFIX}/share/wbc)
foreach(file
    bin/wbcd bin/wbc-sim bin/wbc-estop bin/wbc-scenario bin/wbc-ctl bin/wbc-model-info bin/wbc-urdf2mjcf bin/wbc-bench
    bin/wbc-self-collision-bench bin/wbc-robot-emulator bin/wbc-hwbridge bin/wbc-filmstrip bin/wbc-viewer bin/wbc-plan
    bin/wbc-relay bin/wbc-busfuzz
    share/wbc/model/coman/coman.urdf share/wbc/model/coman/coman.srdf
    share/wbc/mjcf/coman.xml share/wbc/mjcf/coman_scene.xml
    share/wbc/controllers/config/coman_squat.yaml share/wbc/controllers/config/coman_squat_ipopt.yaml
    share/wbc/controllers/config/coman_squat_unguarded.yaml
    share/wbc/scenarios/squat.yaml share/wbc/scenarios/reach.yaml
    include/wbc/controllers/config/stack_loader.h include/wbc/model/robot_model.h
    include/wbc/daemon/controller.h include/wbc/lcmtypes/lcm_codec.h
    include/wbc/wbc/robot_state_t.hpp
    lib/cmake/wbc/wbcConfig.cmake lib/cmake/wbc/wbcConfigVersion.cmake
    lib/cmake/wbc/wbcTargets.cmake lib/cmake/wbc/WbcImportedLibraries.cmake)
  if(NOT EXISTS ${PREFIX}/${file})
    message(FATAL_ERROR "cmake --install: no ${PREFIX}/${file}")
  endif()
endforeach()
foreach(private model/urdf_pose.h model/data_path.h)
  if(EXISTS ${PREFIX}/include/wbc/${private})
    message(FATAL_ERROR "cmake --install: ${private} is installed; it is not part of the API")
  endif()
endforeach()

# The installed programs read their files from the prefix.
foreach(program wbcd wbc-sim wbc-scenario wbc-ctl wbc-model-info wbc-bench wbc-self-collision-bench
    wbc-robot-emulator wbc-hwbridge)
  run("${program} --help" ${PREFIX}/bin/${program} --help)
  expect("${program} --help" "${output}" "<data> is ${data}\n")
endforeach()
run("wbc-model-info" ${PREFIX}/bin/wbc-model-info --duration 0.2)
expect("wbc-model-info" "${output}" "robot coman: 29 actuated joints")
expect("wbc-model-info" "${output}" "stood 0.2 s under joint PD")
# SCENARIO names its files relative to the data directory: <data>/...
file(READ ${SCENARIO} text)
string(REPLACE "<data>" "${data}" text "${text}")
file(WRITE ${scenario_out}/reach.yaml "${text}")
run("wbc-scenario" ${PREFIX}/bin/wbc-scenario run ${scenario_out}/reach.yaml
    --out ${scenario_out} --lcm-url "udpm://239.255.76.67:7771?ttl=0")
expect("wbc-scenario" "${output}" "started ${PREFIX}/bin/wbcd --stack ${data}/controllers/config/coman_squat.yaml")
expect("wbc-scenario" "${output}" "started ${PREFIX}/bin/wbc-sim --lockstep")
expect("wbc-scenario" "${output}" "PASS")

# Another project, against the prefix alone.
set(consumer_args -S ${CONSUMER_SOURCE} -B ${CONSUMER_BUILD} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
if(CXX_FLAGS)
  list(APPEND consumer_args -DCMAKE_CXX_FLAGS=${CXX_FLAGS} -DCMAKE_EXE_LINKER_FLAGS=${CXX_FLAGS})
endif()
run("consumer: configure" ${CMAKE_COMMAND} ${consumer_args})
expect("consumer: configure" "${output}" "wbc ${PREFIX}/share/wbc")
run("consumer: build" ${CMAKE_COMMAND} --build ${CONSUMER_BUILD})
run("consumer: run" ${CONSUMER_BUILD}/wbc_consumer)
expect("consumer: run" "${output}" "coman_squat.yaml: 3 levels")
message(STATUS "consumer: ${output}")
