// The discrete Fourier transform of any length: radix-2, or Bluestein's chirp-z through a
// power-of-two FFT.
#include "core/fft.hpp"

#include <cmath>
#include <cstddef>
#include <utility>
#include "modalcpp/core/constants.hpp"

namespace modalcpp::detail {

namespace {
using cplx = std::complex<double>;

// In-place iterative radix-2 FFT (forward, e^{-i...}); a.size() a power of two.
void fft_pow2(std::vector<cplx>& a, bool inverse) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = (inverse ? 2.0 : -2.0) * kPi / static_cast<double>(len);
    const std::size_t half = len / 2;
    // Twiddles computed directly (no recurrence) for accuracy.
    std::vector<cplx> w(half);
    for (std::size_t k = 0; k < half; ++k)
      w[k] = cplx(std::cos(ang * static_cast<double>(k)), std::sin(ang * static_cast<double>(k)));
    for (std::size_t i = 0; i < n; i += len) {
      for (std::size_t k = 0; k < half; ++k) {
        const cplx u = a[i + k];
        const cplx v = a[i + k + half] * w[k];
        a[i + k] = u + v;
        a[i + k + half] = u - v;
      }
    }
  }
  if (inverse) {
    for (auto& x : a) x /= static_cast<double>(n);
  }
}

}  // namespace

// DFT X_k = sum_n x_n e^{-2 pi i k n / N} for any N (Bluestein when N is not 2^m).
std::vector<cplx> dft(std::vector<cplx> x) {
  const std::size_t n = x.size();
  std::size_t m = 1;
  while (m < n) m <<= 1;
  if (m == n) {
    fft_pow2(x, false);
    return x;
  }
  // Chirp w_k = e^{-i pi k^2 / N}, k^2 taken modulo 2N to keep the angle small.
  std::vector<cplx> chirp(n);
  for (std::size_t k = 0; k < n; ++k) {
    const unsigned long long k2 =
        (static_cast<unsigned long long>(k) * k) % (2ULL * static_cast<unsigned long long>(n));
    const double ang = kPi * static_cast<double>(k2) / static_cast<double>(n);
    chirp[k] = cplx(std::cos(ang), -std::sin(ang));
  }
  std::size_t l = 1;
  while (l < 2 * n - 1) l <<= 1;
  std::vector<cplx> a(l, 0.0), b(l, 0.0);
  for (std::size_t k = 0; k < n; ++k) a[k] = x[k] * chirp[k];
  b[0] = std::conj(chirp[0]);
  for (std::size_t k = 1; k < n; ++k) b[k] = b[l - k] = std::conj(chirp[k]);
  fft_pow2(a, false);
  fft_pow2(b, false);
  for (std::size_t k = 0; k < l; ++k) a[k] *= b[k];
  fft_pow2(a, true);
  std::vector<cplx> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = a[k] * chirp[k];
  return out;
}

}  // namespace modalcpp::detail
