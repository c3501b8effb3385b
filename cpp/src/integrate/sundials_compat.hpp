#pragma once
// Internal to modalcpp: the few SUNDIALS names that differ between 6.4 (Debian 12) and
// 7.x (Debian 13), in one place. Not installed.
//  * 7.0 replaced the linear-solver return codes SUNLS_SUCCESS and
//    SUNLS_PACKAGE_FAIL_UNREC by the generic SUN_SUCCESS and SUN_ERR_EXT_FAIL
//    (SUNLS_PACKAGE_FAIL_REC, recoverable, remains);
//  * 7.0 made SUNContext_Create take a SUNComm (SUN_COMM_NULL; an MPI_Comm in an
//    MPI-enabled build) instead of a void*.
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#ifndef SUNDIALS_VERSION_MAJOR
#error "sundials_config.h does not define SUNDIALS_VERSION_MAJOR (SUNDIALS >= 6.4 is required)"
#endif

namespace modalcpp::detail::sundials {

#if SUNDIALS_VERSION_MAJOR >= 7
inline constexpr int ls_success = SUN_SUCCESS;
inline constexpr int ls_fail_unrecoverable = SUN_ERR_EXT_FAIL;
#else
inline constexpr int ls_success = SUNLS_SUCCESS;
inline constexpr int ls_fail_unrecoverable = SUNLS_PACKAGE_FAIL_UNREC;
#endif
inline constexpr int ls_fail_recoverable = SUNLS_PACKAGE_FAIL_REC;

// A new context (nullptr on failure).
inline SUNContext create_context() {
  SUNContext ctx = nullptr;
#if SUNDIALS_VERSION_MAJOR >= 7
  if (SUNContext_Create(SUN_COMM_NULL, &ctx) != 0) return nullptr;
#else
  if (SUNContext_Create(nullptr, &ctx) != 0) return nullptr;
#endif
  return ctx;
}

}  // namespace modalcpp::detail::sundials
