# Finds CHOLMOD (SuiteSparse) and defines the INTERFACE IMPORTED target modalcpp::cholmod;
# used by modalcpp's own build and by its installed package config (installed next to it).
# Sets modalcpp_CHOLMOD_FOUND, and modalcpp_CHOLMOD_VERSION when the headers say it.
#  - SuiteSparse >= 7 (Debian 13) ships CMake configs: SuiteSparse::CHOLMOD.
#  - SuiteSparse 5.x (Debian 12) has none: cholmod.h in <include>/suitesparse and
#    libcholmod + libsuitesparseconfig (shared; they bring AMD, COLAMD, METIS, LAPACK).
# CMAKE_PREFIX_PATH / CHOLMOD_ROOT steer both searches.
set(modalcpp_CHOLMOD_FOUND FALSE)
if(TARGET modalcpp::cholmod)
  set(modalcpp_CHOLMOD_FOUND TRUE)
  return()
endif()

find_package(CHOLMOD CONFIG QUIET)
if(TARGET SuiteSparse::CHOLMOD)
  add_library(modalcpp::cholmod INTERFACE IMPORTED)
  set_target_properties(modalcpp::cholmod PROPERTIES INTERFACE_LINK_LIBRARIES SuiteSparse::CHOLMOD)
  set(modalcpp_CHOLMOD_FOUND TRUE)
  set(modalcpp_CHOLMOD_VERSION "${CHOLMOD_VERSION}")
  set(modalcpp_CHOLMOD_WHERE "CMake config ${CHOLMOD_DIR}")
else()
  find_path(MODALCPP_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(MODALCPP_CHOLMOD_LIBRARY cholmod)
  find_library(MODALCPP_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  mark_as_advanced(MODALCPP_CHOLMOD_INCLUDE_DIR MODALCPP_CHOLMOD_LIBRARY
                   MODALCPP_SUITESPARSECONFIG_LIBRARY)
  if(MODALCPP_CHOLMOD_INCLUDE_DIR AND MODALCPP_CHOLMOD_LIBRARY AND MODALCPP_SUITESPARSECONFIG_LIBRARY)
    add_library(modalcpp::cholmod INTERFACE IMPORTED)
    set_target_properties(modalcpp::cholmod PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${MODALCPP_CHOLMOD_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${MODALCPP_CHOLMOD_LIBRARY};${MODALCPP_SUITESPARSECONFIG_LIBRARY}")
    set(modalcpp_CHOLMOD_FOUND TRUE)
    set(modalcpp_CHOLMOD_WHERE "${MODALCPP_CHOLMOD_LIBRARY}, ${MODALCPP_CHOLMOD_INCLUDE_DIR}")
    # CHOLMOD_MAIN_VERSION etc.: cholmod_core.h in 5.x, cholmod.h in 7.x.
    foreach(_header cholmod.h cholmod_core.h)
      set(_file "${MODALCPP_CHOLMOD_INCLUDE_DIR}/${_header}")
      if(EXISTS "${_file}" AND NOT modalcpp_CHOLMOD_VERSION)
        file(STRINGS "${_file}" _lines REGEX "^#define CHOLMOD_(MAIN|SUB|SUBSUB)_VERSION +[0-9]+")
        set(_parts)
        foreach(_key MAIN SUB SUBSUB)
          foreach(_line IN LISTS _lines)
            if(_line MATCHES "^#define CHOLMOD_${_key}_VERSION +([0-9]+)")
              list(APPEND _parts "${CMAKE_MATCH_1}")
            endif()
          endforeach()
        endforeach()
        list(LENGTH _parts _n)
        if(_n EQUAL 3)
          list(JOIN _parts "." modalcpp_CHOLMOD_VERSION)
        endif()
      endif()
    endforeach()
  endif()
endif()
