cmake_minimum_required(VERSION 3.16)
project(wbc LANGUAGES C CXX)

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
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(WbcDependencies)

# Code includes headers relative to the repository root: "model/robot_model.h".
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

enable_testing()
add_subdirectory(lcmtypes)
add_subdirectory(model)
add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(daemon)
add_subdirectory(scenario)
add_subdirectory(bench)
add_subdirectory(tests)
