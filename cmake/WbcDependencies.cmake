# Every dependency is a Debian 12 package; scripts/setup installs them.
# Packages without a CMake config are found by header and library.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)

# MuJoCo, LCM and Ipopt: imported targets wbc::mujoco, wbc::lcm, wbc::ipopt
# (shared with the installed package config).
include(WbcImportedLibraries)
# libsodium (crypto_auth, the commands' HMAC; supervisor/message_auth.h) as
# wbc::sodium. Only the programs link it (through wbc_message_auth), so the
# installed package does not need it and WbcImportedLibraries leaves it out.
wbc_import_library(wbc::sodium SODIUM sodium.h "" sodium
                   "libsodium (sodium.h, libsodium; Debian: libsodium-dev)")
# GLFW (the viewer's OpenGL context) and libpng (the filmstrip), for the
# programs of viewer/ only, as libsodium.
wbc_import_library(wbc::glfw GLFW GLFW/glfw3.h "" glfw
                   "GLFW 3 (GLFW/glfw3.h, libglfw; Debian: libglfw3-dev)")
find_package(PNG)
if(NOT PNG_FOUND)
  list(APPEND WBC_MISSING_LIBRARIES "libpng (png.h; Debian: libpng-dev)")
endif()
if(WBC_MISSING_LIBRARIES)
  string(REPLACE ";" "\n  " wbc_missing "${WBC_MISSING_LIBRARIES}")
  message(FATAL_ERROR "not found (scripts/setup installs them):\n  ${wbc_missing}")
endif()
# lcm-gen turns lcmtypes/*.lcm into C++ (and Java) at build time.
find_program(LCM_GEN lcm-gen REQUIRED)

find_package(Catch2 2 REQUIRED)
include(Catch)

# Java is optional: with a JDK, lcmtypes builds the jar lcm-spy decodes with.
find_package(Java COMPONENTS Development)
