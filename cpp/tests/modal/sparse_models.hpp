#pragma once
// Small sparse test models for the band-mode solver (test_sparse_modes.cpp,
// test_sparse_cholmod.cpp): each has a known character (rigid modes, degenerate pairs,
// consistent mass, a 2-D grid's fill-in).
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <vector>

#include "modalcpp/core/sparse_matrix.hpp"

namespace sparse_models {

using Eigen::Index;
using modalcpp::SparseMatrix;

struct Model {
  SparseMatrix M, K;
};

inline void add_spring(std::vector<Eigen::Triplet<double>>& t, Index a, Index b, double k) {
  t.emplace_back(a, a, k);
  t.emplace_back(b, b, k);
  t.emplace_back(a, b, -k);
  t.emplace_back(b, a, -k);
}

// The off-diagonal part of a unit spring between a and b (the diagonal added separately).
inline void add_spring_offdiagonal(std::vector<Eigen::Triplet<double>>& t, Index a, Index b) {
  t.emplace_back(a, b, -1.0);
  t.emplace_back(b, a, -1.0);
}

inline SparseMatrix from_triplets(Index n, const std::vector<Eigen::Triplet<double>>& t) {
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// Free-free 2-D truss lattice (nx x ny nodes, 2 DOFs each; axial bars along the edges and
// both diagonals of every cell) with unequal masses: 3 rigid modes (2 translations, 1
// rotation), the rest flexible and generically distinct.
inline Model free_lattice(int nx, int ny) {
  const Index n = 2 * Index(nx) * ny;
  std::vector<Eigen::Triplet<double>> kt, mt;
  auto node = [&](int i, int j) { return Index(j) * nx + i; };
  auto bar = [&](int i0, int j0, int i1, int j1, double k) {
    const double dx = i1 - i0, dy = j1 - j0, L = std::hypot(dx, dy);
    const double c[2] = {dx / L, dy / L};
    const Index a = node(i0, j0), b = node(i1, j1);
    for (int p = 0; p < 2; ++p) {
      for (int q = 0; q < 2; ++q) {
        const double v = k * c[p] * c[q] / L;
        kt.emplace_back(2 * a + p, 2 * a + q, v);
        kt.emplace_back(2 * b + p, 2 * b + q, v);
        kt.emplace_back(2 * a + p, 2 * b + q, -v);
        kt.emplace_back(2 * b + p, 2 * a + q, -v);
      }
    }
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double m = 1.0 + 0.3 * std::sin(1.7 * i + 0.9 * j * j);
      mt.emplace_back(2 * node(i, j), 2 * node(i, j), m);
      mt.emplace_back(2 * node(i, j) + 1, 2 * node(i, j) + 1, m);
      if (i + 1 < nx) bar(i, j, i + 1, j, 1000.0);
      if (j + 1 < ny) bar(i, j, i, j + 1, 1000.0);
      if (i + 1 < nx && j + 1 < ny) {
        bar(i, j, i + 1, j + 1, 700.0);
        bar(i + 1, j, i, j + 1, 700.0);
      }
    }
  }
  return {from_triplets(n, mt), from_triplets(n, kt)};
}

// A ring of n identical masses and springs, each also grounded: every flexible frequency
// but the lowest and (n even) the highest is a degenerate pair (sin/cos waves).
inline Model ring(int n, double ground) {
  std::vector<Eigen::Triplet<double>> kt, mt;
  for (int i = 0; i < n; ++i) {
    mt.emplace_back(i, i, 2.0);
    add_spring(kt, i, (i + 1) % n, 500.0);
    kt.emplace_back(i, i, ground);
  }
  return {from_triplets(n, mt), from_triplets(n, kt)};
}

// A consistent-mass bar (linear elements), fixed at both ends, uniform: symmetric about its
// mid-plane, with alternately symmetric and antisymmetric modes.
inline Model fixed_bar(int elements) {
  const Index n = elements - 1;
  std::vector<Eigen::Triplet<double>> kt, mt;
  const double k = 1e4, m = 0.5;
  for (int e = 0; e < elements; ++e) {
    const Index a = e - 1, b = e;  // node e-1 .. e (interior nodes 0..n-1)
    const Index idx[2] = {a, b};
    const double ke[2][2] = {{k, -k}, {-k, k}}, me[2][2] = {{m / 3, m / 6}, {m / 6, m / 3}};
    for (int p = 0; p < 2; ++p) {
      for (int q = 0; q < 2; ++q) {
        if (idx[p] < 0 || idx[p] >= n || idx[q] < 0 || idx[q] >= n) continue;
        kt.emplace_back(idx[p], idx[q], ke[p][q]);
        mt.emplace_back(idx[p], idx[q], me[p][q]);
      }
    }
  }
  return {from_triplets(n, mt), from_triplets(n, kt)};
}

// Clamped square membrane on an m x m grid of interior nodes (5-point Laplacian, lumped
// mass): the plate benchmark's 2-D fill-in with one DOF per node; eigenvalues
// 4 / h^2 (sin^2(i pi h / 2) + sin^2(j pi h / 2)) for tension = density = 1, h = 1 / (m + 1),
// so pairs (i, j), (j, i) are degenerate.
inline Model membrane(int m) {
  const double h = 1.0 / (m + 1);
  std::vector<Eigen::Triplet<double>> kt, mt;
  auto node = [&](int i, int j) { return Index(j) * m + i; };
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m; ++i) {
      mt.emplace_back(node(i, j), node(i, j), h * h);
      kt.emplace_back(node(i, j), node(i, j), 4.0);
      if (i + 1 < m) add_spring_offdiagonal(kt, node(i, j), node(i + 1, j));
      if (j + 1 < m) add_spring_offdiagonal(kt, node(i, j), node(i, j + 1));
    }
  }
  return {from_triplets(Index(m) * m, mt), from_triplets(Index(m) * m, kt)};
}

// membrane(m)'s eigenvalues in closed form, ascending.
inline std::vector<double> membrane_eigenvalues(int m) {
  const double h = 1.0 / (m + 1);
  std::vector<double> lam;
  for (int i = 1; i <= m; ++i) {
    for (int j = 1; j <= m; ++j) {
      const double si = std::sin(i * M_PI * h / 2), sj = std::sin(j * M_PI * h / 2);
      lam.push_back(4.0 / (h * h) * (si * si + sj * sj));
    }
  }
  std::sort(lam.begin(), lam.end());
  return lam;
}

}  // namespace sparse_models
