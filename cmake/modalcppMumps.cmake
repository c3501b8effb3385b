# Finds the sequential MUMPS (double precision, Debian libmumps-seq-dev: dmumps_c.h and
# libdmumps_seq with libmumps_common_seq, libpord_seq and MUMPS's MPI stub libmpiseq_seq) and
# defines the INTERFACE IMPORTED target modalcpp::mumps; used by modalcpp's build and by its
# installed package config. Sets modalcpp_MUMPS_FOUND and modalcpp_MUMPS_WHERE.
# CMAKE_PREFIX_PATH / MUMPS_ROOT steer the search.
set(modalcpp_MUMPS_FOUND FALSE)
if(TARGET modalcpp::mumps)
  set(modalcpp_MUMPS_FOUND TRUE)
  return()
endif()
find_path(MODALCPP_MUMPS_INCLUDE_DIR dmumps_c.h PATH_SUFFIXES mumps)
find_library(MODALCPP_DMUMPS_SEQ_LIBRARY dmumps_seq)
find_library(MODALCPP_MUMPS_COMMON_SEQ_LIBRARY mumps_common_seq)
find_library(MODALCPP_PORD_SEQ_LIBRARY pord_seq)
find_library(MODALCPP_MPISEQ_SEQ_LIBRARY mpiseq_seq)
mark_as_advanced(MODALCPP_MUMPS_INCLUDE_DIR MODALCPP_DMUMPS_SEQ_LIBRARY
                 MODALCPP_MUMPS_COMMON_SEQ_LIBRARY MODALCPP_PORD_SEQ_LIBRARY
                 MODALCPP_MPISEQ_SEQ_LIBRARY)
if(MODALCPP_MUMPS_INCLUDE_DIR AND MODALCPP_DMUMPS_SEQ_LIBRARY AND MODALCPP_MUMPS_COMMON_SEQ_LIBRARY
   AND MODALCPP_PORD_SEQ_LIBRARY AND MODALCPP_MPISEQ_SEQ_LIBRARY)
  add_library(modalcpp::mumps INTERFACE IMPORTED)
  set_target_properties(modalcpp::mumps PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${MODALCPP_MUMPS_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${MODALCPP_DMUMPS_SEQ_LIBRARY};${MODALCPP_MUMPS_COMMON_SEQ_LIBRARY};${MODALCPP_PORD_SEQ_LIBRARY};${MODALCPP_MPISEQ_SEQ_LIBRARY}")
  set(modalcpp_MUMPS_FOUND TRUE)
  set(modalcpp_MUMPS_WHERE "${MODALCPP_DMUMPS_SEQ_LIBRARY}, ${MODALCPP_MUMPS_INCLUDE_DIR}")
endif()
