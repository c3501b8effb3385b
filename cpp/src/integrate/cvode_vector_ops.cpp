// CVODE's hot serial vector operations (see cvode_vector_ops.hpp). Every function mirrors
// the case analysis and the per-element expressions of SUNDIALS' nvector_serial.c
// (6.4 and 7.x are the same here) so that results are identical bit for bit; the
// reductions keep its sequential summation order.
#include "integrate/cvode_vector_ops.hpp"

#include <cmath>

namespace modalcpp::detail {
namespace {

using Real = sunrealtype;

inline Real* data(N_Vector v) { return NV_DATA_S(v); }
inline long length(N_Vector v) { return static_cast<long>(NV_LENGTH_S(v)); }

// y <- a x + y (SUNDIALS' Vaxpy_Serial).
void axpy(Real a, const Real* __restrict x, Real* __restrict y, long n) {
  if (a == 1.0) {
    for (long i = 0; i < n; ++i) y[i] += x[i];
  } else if (a == -1.0) {
    for (long i = 0; i < n; ++i) y[i] -= x[i];
  } else {
    for (long i = 0; i < n; ++i) y[i] += a * x[i];
  }
}

void linear_sum(Real a, N_Vector xv, Real b, N_Vector yv, N_Vector zv) {
  const long n = length(xv);
  if (b == 1.0 && zv == yv) return axpy(a, data(xv), data(yv), n);
  if (a == 1.0 && zv == xv) return axpy(b, data(yv), data(xv), n);
  // From here z may still alias x or y element by element (same index only), which the
  // loops below allow: each z[i] depends on x[i] and y[i] alone.
  const Real* x = data(xv);
  const Real* y = data(yv);
  Real* z = data(zv);
  if (a == 1.0 && b == 1.0) {
    for (long i = 0; i < n; ++i) z[i] = x[i] + y[i];
    return;
  }
  if (a == 1.0 && b == -1.0) {
    for (long i = 0; i < n; ++i) z[i] = x[i] - y[i];
    return;
  }
  if (a == -1.0 && b == 1.0) {
    for (long i = 0; i < n; ++i) z[i] = y[i] - x[i];
    return;
  }
  if (a == 1.0 || b == 1.0) {  // VLin1: c v1 + v2
    const bool first = a == 1.0;
    const Real c = first ? b : a;
    const Real* v1 = first ? y : x;
    const Real* v2 = first ? x : y;
    for (long i = 0; i < n; ++i) z[i] = (c * v1[i]) + v2[i];
    return;
  }
  if (a == -1.0 || b == -1.0) {  // VLin2: c v1 - v2
    const bool first = a == -1.0;
    const Real c = first ? b : a;
    const Real* v1 = first ? y : x;
    const Real* v2 = first ? x : y;
    for (long i = 0; i < n; ++i) z[i] = (c * v1[i]) - v2[i];
    return;
  }
  if (a == b) {
    for (long i = 0; i < n; ++i) z[i] = a * (x[i] + y[i]);
    return;
  }
  if (a == -b) {
    for (long i = 0; i < n; ++i) z[i] = a * (x[i] - y[i]);
    return;
  }
  for (long i = 0; i < n; ++i) z[i] = (a * x[i]) + (b * y[i]);
}

void scale(Real c, N_Vector xv, N_Vector zv) {
  const long n = length(xv);
  Real* z = data(zv);
  if (zv == xv) {
    for (long i = 0; i < n; ++i) z[i] *= c;
    return;
  }
  const Real* __restrict x = data(xv);
  if (c == 1.0) {
    for (long i = 0; i < n; ++i) z[i] = x[i];
  } else if (c == -1.0) {
    for (long i = 0; i < n; ++i) z[i] = -x[i];
  } else {
    for (long i = 0; i < n; ++i) z[i] = c * x[i];
  }
}

void constant(Real c, N_Vector zv) {
  Real* z = data(zv);
  const long n = length(zv);
  for (long i = 0; i < n; ++i) z[i] = c;
}

void product(N_Vector xv, N_Vector yv, N_Vector zv) {
  const Real* x = data(xv);
  const Real* y = data(yv);
  Real* z = data(zv);
  const long n = length(xv);
  for (long i = 0; i < n; ++i) z[i] = x[i] * y[i];
}

void absolute(N_Vector xv, N_Vector zv) {
  const Real* x = data(xv);
  Real* z = data(zv);
  const long n = length(xv);
  for (long i = 0; i < n; ++i) z[i] = std::fabs(x[i]);
}

void inverse(N_Vector xv, N_Vector zv) {
  const Real* x = data(xv);
  Real* z = data(zv);
  const long n = length(xv);
  for (long i = 0; i < n; ++i) z[i] = 1.0 / x[i];
}

void add_constant(N_Vector xv, Real b, N_Vector zv) {
  const Real* x = data(xv);
  Real* z = data(zv);
  const long n = length(xv);
  for (long i = 0; i < n; ++i) z[i] = x[i] + b;
}

Real weighted_square_sum(N_Vector xv, N_Vector wv) {
  const Real* x = data(xv);
  const Real* w = data(wv);
  const long n = length(xv);
  Real sum = 0.0;
  for (long i = 0; i < n; ++i) {
    const Real p = x[i] * w[i];
    sum += p * p;
  }
  return sum;
}

Real wrms_norm(N_Vector xv, N_Vector wv) {
  return std::sqrt(weighted_square_sum(xv, wv) / static_cast<Real>(length(xv)));
}

Real max_norm(N_Vector xv) {
  const Real* x = data(xv);
  const long n = length(xv);
  Real m = 0.0;
  for (long i = 0; i < n; ++i)
    if (std::fabs(x[i]) > m) m = std::fabs(x[i]);
  return m;
}

// The generic (unfused) N_VLinearCombination: z = c0 X0, then z += c_i X_i.
int linear_combination(int nvec, Real* c, N_Vector* X, N_Vector z) {
  scale(c[0], X[0], z);
  for (int i = 1; i < nvec; ++i) linear_sum(c[i], X[i], 1.0, z, z);
  return 0;
}

// The generic (unfused) N_VScaleAddMulti: Z_i = a_i x + Y_i.
int scale_add_multi(int nvec, Real* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) linear_sum(a[i], x, 1.0, Y[i], Z[i]);
  return 0;
}

}  // namespace

void use_library_vector_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvscale = scale;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvmaxnorm = max_norm;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
}

}  // namespace modalcpp::detail
