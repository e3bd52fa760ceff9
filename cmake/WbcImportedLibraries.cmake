# MuJoCo, LCM and Ipopt as the imported targets wbc::mujoco, wbc::lcm and
# wbc::ipopt: Debian 12's packages ship no CMake config for them, so they are
# found by header and library. Included by the build
# (cmake/WbcDependencies.cmake) and by the installed wbcConfig.cmake.
# Sets WBC_MISSING_LIBRARIES to those it did not find (empty: all found).

set(WBC_MISSING_LIBRARIES "")

# Imports `target` (unless it exists) from the include directory holding
# `header` (plus `subdir`, may be empty) and `library`; else appends
# `missing`, a line saying what to install, to WBC_MISSING_LIBRARIES.
# Sets the cache variables <PREFIX>_INCLUDE_DIR and <PREFIX>_LIBRARY.
function(wbc_import_library target prefix header subdir library missing)
  if(TARGET ${target})
    return()
  endif()
  find_path(${prefix}_INCLUDE_DIR ${header})
  find_library(${prefix}_LIBRARY ${library})
  if(${prefix}_INCLUDE_DIR AND ${prefix}_LIBRARY)
    add_library(${target} INTERFACE IMPORTED)
    target_include_directories(${target} INTERFACE ${${prefix}_INCLUDE_DIR}${subdir})
    target_link_libraries(${target} INTERFACE ${${prefix}_LIBRARY})
  else()
    set(WBC_MISSING_LIBRARIES ${WBC_MISSING_LIBRARIES} "${missing}" PARENT_SCOPE)
  endif()
endfunction()

# MuJoCo 2.2 (libmujoco-dev) ships neither a CMake config nor a .pc file.
wbc_import_library(wbc::mujoco MUJOCO mujoco/mujoco.h "" mujoco
                   "MuJoCo 2.2 (mujoco/mujoco.h, libmujoco; Debian: libmujoco-dev)")
# LCM 1.3.1 ships no CMake config, and `pkg-config lcm` fails without glib's
# dev package; the library is all the code needs.
wbc_import_library(wbc::lcm LCM lcm/lcm-cpp.hpp "" lcm
                   "LCM (lcm/lcm-cpp.hpp, liblcm; Debian: liblcm-dev)")
# Ipopt 3.11 (coinor-libipopt-dev): headers in /usr/include/coin; they test
# HAVE_CSTDDEF and friends from Ipopt's own config.
wbc_import_library(wbc::ipopt IPOPT coin/IpIpoptApplication.hpp /coin ipopt
                   "Ipopt (coin/IpIpoptApplication.hpp, libipopt; Debian: coinor-libipopt-dev)")
if(TARGET wbc::ipopt)
  target_compile_definitions(wbc::ipopt INTERFACE HAVE_CSTDDEF HAVE_CMATH HAVE_CSTDIO)
endif()
