#pragma once
// A dense direct SUNLinearSolver on Eigen's partial-pivoting LU (internal).
//
// Profiled with callgrind on the default 30-state impact model (CVODE BDF, rtol 1e-4),
// SUNDIALS' own dense solver (SUNDlsMat_denseGETRF/GETRS: unblocked, column by column)
// took two thirds of simulate_cvode's instructions once the vector operations were
// cheap (cvode_vector_ops.hpp): about 25 000 instructions for one 30 x 30 triangular
// solve pair. This solver factors the same Newton matrix M = I - gamma J that CVODE
// assembles in its SUNDenseMatrix, with Eigen::PartialPivLU (blocked, vectorised), and
// solves with it. Row pivoting makes it as robust as LAPACK's dgetrf; the factors differ
// from SUNDIALS' in round-off only (tested against it to the tolerance).
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace modalcpp::detail {

// A new solver for n x n SUNDenseMatrix systems (nullptr on failure). Free it with
// SUNLinSolFree.
SUNLinearSolver make_eigen_dense_solver(SUNContext ctx, long n);

}  // namespace modalcpp::detail
