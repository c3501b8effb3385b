#include "core/huge_pages.hpp"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace modalcpp::detail {

Eigen::MatrixXd fresh_matrix(Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd a(rows, cols);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::size_t bytes = static_cast<std::size_t>(a.size()) * sizeof(double);
  if (bytes >= (std::size_t{4} << 20)) {
    // The whole pages inside the block (madvise wants a page-aligned start). Advisory
    // only: a kernel without huge pages ignores it.
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const auto begin = reinterpret_cast<std::uintptr_t>(a.data());
    const std::uintptr_t first = (begin + page - 1) / page * page;
    const std::uintptr_t last = (begin + bytes) / page * page;
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
#endif
  return a;
}

}  // namespace modalcpp::detail
