#pragma once
// Internal to modalcpp: the discrete Fourier transform shared by the spectrum of an
// ImpactResult and the roughness generator. Not installed, not part of the API.
#include <complex>
#include <vector>

namespace modalcpp::detail {

// X_k = sum_n x_n e^{-2 pi i k n / N} for any N >= 1 (radix-2 when N is a power of two,
// Bluestein otherwise); twiddles computed directly, not by recurrence.
std::vector<std::complex<double>> dft(std::vector<std::complex<double>> x);

}  // namespace modalcpp::detail
