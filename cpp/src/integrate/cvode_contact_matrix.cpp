// The Jacobian-parameter SUNMatrix for the structured Newton solvers (see
// cvode_contact_matrix.hpp).
#include "integrate/cvode_contact_matrix.hpp"

#include <algorithm>
#include <new>

namespace modalcpp::detail {
namespace {

using Data = std::vector<double>;

Data* data(SUNMatrix A) { return static_cast<Data*>(A->content); }

SUNMatrix_ID get_id(SUNMatrix) { return SUNMATRIX_CUSTOM; }

void destroy(SUNMatrix A) {
  if (!A) return;
  delete data(A);
  A->content = nullptr;
  SUNMatFreeEmpty(A);
}

SUNMatrix clone(SUNMatrix A) { return make_contact_matrix(A->sunctx, data(A)->size()); }

int zero(SUNMatrix A) {
  std::fill(data(A)->begin(), data(A)->end(), 0.0);
  return 0;
}

int copy(SUNMatrix from, SUNMatrix to) {
  *data(to) = *data(from);
  return 0;
}

int scale_add_identity(sunrealtype, SUNMatrix) { return 0; }  // the solver's setup does it

int space(SUNMatrix A, long* lrw, long* liw) {
  *lrw = static_cast<long>(data(A)->size());
  *liw = 0;
  return 0;
}

}  // namespace

SUNMatrix make_contact_matrix(SUNContext ctx, std::size_t size) {
  SUNMatrix A = SUNMatNewEmpty(ctx);
  if (!A) return nullptr;
  try {
    A->content = new Data(size, 0.0);
  } catch (const std::bad_alloc&) {
    SUNMatFreeEmpty(A);
    return nullptr;
  }
  A->ops->getid = get_id;
  A->ops->clone = clone;
  A->ops->destroy = destroy;
  A->ops->zero = zero;
  A->ops->copy = copy;
  A->ops->scaleaddi = scale_add_identity;
  A->ops->space = space;
  return A;
}

std::vector<double>& contact_matrix_data(SUNMatrix A) { return *data(A); }

}  // namespace modalcpp::detail
