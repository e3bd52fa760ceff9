# Every dependency is a Debian 12 package; scripts/setup installs them.
# Packages without a CMake config are found by header and library.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)

# MuJoCo 2.2 (libmujoco-dev) ships neither a CMake config nor a .pc file.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(wbc::mujoco INTERFACE IMPORTED)
target_include_directories(wbc::mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(wbc::mujoco INTERFACE ${MUJOCO_LIBRARY})

# LCM 1.3.1 ships no CMake config, and `pkg-config lcm` fails without glib's
# dev package; the library and lcm-gen are all we need.
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
add_library(wbc::lcm INTERFACE IMPORTED)
target_include_directories(wbc::lcm INTERFACE ${LCM_INCLUDE_DIR})
target_link_libraries(wbc::lcm INTERFACE ${LCM_LIBRARY})

# Ipopt 3.11 (coinor-libipopt-dev): headers in /usr/include/coin.
find_path(IPOPT_INCLUDE_DIR coin/IpIpoptApplication.hpp REQUIRED)
find_library(IPOPT_LIBRARY ipopt REQUIRED)
add_library(wbc::ipopt INTERFACE IMPORTED)
target_include_directories(wbc::ipopt INTERFACE ${IPOPT_INCLUDE_DIR}/coin)
target_link_libraries(wbc::ipopt INTERFACE ${IPOPT_LIBRARY})
# Ipopt's headers test HAVE_CSTDDEF and friends from its own config.
target_compile_definitions(wbc::ipopt INTERFACE HAVE_CSTDDEF HAVE_CMATH HAVE_CSTDIO)

find_package(Catch2 2 REQUIRED)
include(Catch)

# Java is optional: with a JDK, lcmtypes builds the jar lcm-spy decodes with.
find_package(Java COMPONENTS Development)
