cmake_minimum_required(VERSION 3.16)
project(wbc VERSION 0.1.0 LANGUAGES C CXX)

# Torque-bounded whole-body IK daemon for COMAN. See README.md.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)

option(WBC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(WBC_SANITIZE)
  # ASan (LeakSanitizer included) and UBSan; a UBSan finding aborts the
  # program, so it fails its test. Run-time options and the leak suppressions
  # for third-party libraries are set per test in tests/CMakeLists.txt.
  # Without UBSan's vptr check: GCC 12 instruments a call through a pointer to
  # member, (p->obj->*p->method)(), with a check of the wrong object (it reads
  # the vptr at *(p + 8)), so every LCM lcm::LCM::subscribe(channel,
  # &Class::Method, obj) callback (lcm-cpp-impl.hpp:108) aborts with a false
  # "does not point to an object of type LCMMHUntypedSubscription".
  set(wbc_sanitize_flags -fsanitize=address,undefined -fno-sanitize=vptr
                         -fno-sanitize-recover=undefined)
  add_compile_options(${wbc_sanitize_flags} -fno-omit-frame-pointer)
  add_link_options(${wbc_sanitize_flags})
endif()

option(WBC_FUZZ "Build the fuzz targets with clang's libFuzzer (scripts/test-fuzz)" OFF)
if(WBC_FUZZ)
  # Coverage for libFuzzer and AddressSanitizer in everything the targets
  # link; tests/fuzz/ links -fsanitize=fuzzer into the targets themselves.
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(WbcDependencies)
include(GNUInstallDirs)

# Code includes headers relative to the repository root: "model/robot_model.h".
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

enable_testing()
add_subdirectory(lcmtypes)
add_subdirectory(faults)
add_subdirectory(model)
add_subdirectory(controllers)
add_subdirectory(supervisor)
add_subdirectory(sim)
add_subdirectory(bridge)
add_subdirectory(planner)
add_subdirectory(daemon)
add_subdirectory(scenario)
add_subdirectory(inject)
add_subdirectory(ctl)
add_subdirectory(viewer)
add_subdirectory(bench)
# install(): the programs, their data, the libraries and the package (wbc::...).
include(WbcInstall)
add_subdirectory(tests)
