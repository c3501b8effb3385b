#pragma once
// Internal: CHOLMOD (SuiteSparse) for the builds that have it. CMake defines
// MODALCPP_HAVE_CHOLMOD (option MODALCPP_USE_CHOLMOD, on when SuiteSparse is found) for exactly
// the sources that include this header; without it this header declares nothing.
//
// Licence: CHOLMOD's Supernodal module is GPL-2.0-or-later (its Cholesky core LGPL-2.1+):
// a binary linked with it is GPL-bound (README, "Licence").
#if defined(MODALCPP_HAVE_CHOLMOD)
#include <cholmod.h>
#endif
