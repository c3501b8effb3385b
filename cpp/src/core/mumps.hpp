#pragma once
// Internal: MUMPS (sequential, double precision) for the builds that have it. CMake defines
// MODALCPP_HAVE_MUMPS (option MODALCPP_USE_MUMPS, on when the sequential MUMPS is found:
// Debian libmumps-seq-dev) for exactly the sources that include this header; without it
// this header declares nothing.
//
// Licence: MUMPS is CeCILL-C (an LGPL-like licence compatible with the GNU GPL and with
// modalcpp's BSD-3-Clause terms for dynamic linking; README, "Licence"); Debian's build
// orders with SCOTCH (CeCILL-C) and PORD (part of MUMPS).
#if defined(MODALCPP_HAVE_MUMPS)
#include <dmumps_c.h>
#endif
