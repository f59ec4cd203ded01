# Finds what the ctopprm targets link against. Shared by the build and by the
# installed package config, so a consumer resolves the same targets.
include(CMakeFindDependencyMacro)

find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(Boost 1.71 COMPONENTS graph)
find_dependency(nanoflann)
find_dependency(ompl)

# OMPL before 1.7 exports variables only (and Debian's 1.5.2 lists the boost
# libraries by path); give it the imported target later versions provide, so
# the same code builds against either.
if(NOT TARGET ompl::ompl)
  set(_ctopprm_ompl_lib "")
  foreach(_lib IN LISTS OMPL_LIBRARIES)
    if(_lib MATCHES "libompl\\.(so|dylib|a)")
      set(_ctopprm_ompl_lib "${_lib}")
    endif()
  endforeach()
  if(NOT _ctopprm_ompl_lib)
    message(FATAL_ERROR "ctopprm: no libompl in OMPL_LIBRARIES (${OMPL_LIBRARIES})")
  endif()
  add_library(ompl::ompl SHARED IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    IMPORTED_LOCATION "${_ctopprm_ompl_lib}"
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}")
endif()

find_dependency(fcl)
