# MuJoCo, LCM and Ipopt as the imported targets wbc::mujoco, wbc::lcm and
# wbc::ipopt: Debian 12's packages ship no CMake config for them, so they are
# found by header and library. Included by the build
# (cmake/WbcDependencies.cmake) and by the installed wbcConfig.cmake.
# Sets WBC_MISSING_LIBRARIES to those it did not find (empty: all found).

set(WBC_MISSING_LIBRARIES "")

# MuJoCo 2.2 (libmujoco-dev) ships neither a CMake config nor a .pc file.
if(NOT TARGET wbc::mujoco)
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(MUJOCO_LIBRARY mujoco)
  if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
    add_library(wbc::mujoco INTERFACE IMPORTED)
    target_include_directories(wbc::mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
    target_link_libraries(wbc::mujoco INTERFACE ${MUJOCO_LIBRARY})
  else()
    list(APPEND WBC_MISSING_LIBRARIES "MuJoCo 2.2 (mujoco/mujoco.h, libmujoco; Debian: libmujoco-dev)")
  endif()
endif()

# LCM 1.3.1 ships no CMake config, and `pkg-config lcm` fails without glib's
# dev package; the library is all the code needs.
if(NOT TARGET wbc::lcm)
  find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp)
  find_library(LCM_LIBRARY lcm)
  if(LCM_INCLUDE_DIR AND LCM_LIBRARY)
    add_library(wbc::lcm INTERFACE IMPORTED)
    target_include_directories(wbc::lcm INTERFACE ${LCM_INCLUDE_DIR})
    target_link_libraries(wbc::lcm INTERFACE ${LCM_LIBRARY})
  else()
    list(APPEND WBC_MISSING_LIBRARIES "LCM (lcm/lcm-cpp.hpp, liblcm; Debian: liblcm-dev)")
  endif()
endif()

# Ipopt 3.11 (coinor-libipopt-dev): headers in /usr/include/coin.
if(NOT TARGET wbc::ipopt)
  find_path(IPOPT_INCLUDE_DIR coin/IpIpoptApplication.hpp)
  find_library(IPOPT_LIBRARY ipopt)
  if(IPOPT_INCLUDE_DIR AND IPOPT_LIBRARY)
    add_library(wbc::ipopt INTERFACE IMPORTED)
    target_include_directories(wbc::ipopt INTERFACE ${IPOPT_INCLUDE_DIR}/coin)
    target_link_libraries(wbc::ipopt INTERFACE ${IPOPT_LIBRARY})
    # Ipopt's headers test HAVE_CSTDDEF and friends from its own config.
    target_compile_definitions(wbc::ipopt INTERFACE HAVE_CSTDDEF HAVE_CMATH HAVE_CSTDIO)
  else()
    list(APPEND WBC_MISSING_LIBRARIES "Ipopt (coin/IpIpoptApplication.hpp, libipopt; Debian: coinor-libipopt-dev)")
  endif()
endif()
