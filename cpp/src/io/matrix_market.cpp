#include "modalcpp/io/matrix_market.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "io/text_parsing.hpp"
#include "modalcpp/core/errors.hpp"
#include "modalcpp/core/validation.hpp"

namespace modalcpp {

namespace {

using detail::text::blank;
using detail::text::fail_at;
using detail::text::lower;
using detail::text::parse_double;
using detail::text::parse_index;
using detail::text::split;

// Reads the next line that is neither a comment nor blank; false at the end of the file.
bool next_data_line(std::istream& in, std::string& line, long& number) {
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (blank(line) || line[0] == '%') continue;
    return true;
  }
  return false;
}

}  // namespace

SparseMatrix read_matrix_market(const std::string& path) {
  std::ifstream in(path);
  if (!in) check::fail("path", "cannot open '" + path + "' for reading");
  std::string line;
  long number = 0;
  if (!std::getline(in, line)) fail_at(path, 1, "empty file; expected a %%MatrixMarket header");
  ++number;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> head = split(line);
  if (head.size() != 5 || lower(head[0]) != "%%matrixmarket" || lower(head[1]) != "matrix") {
    fail_at(path, 1, "expected the header '%%MatrixMarket matrix <coordinate|array> "
                     "<real|integer|pattern> <general|symmetric>', got '" + line + "'");
  }
  const std::string format = lower(head[2]), field = lower(head[3]), symmetry = lower(head[4]);
  if (format != "coordinate" && format != "array") {
    fail_at(path, 1, "format '" + head[2] + "' is not supported; use 'coordinate' or 'array'");
  }
  if (field != "real" && field != "integer" && field != "pattern") {
    fail_at(path, 1, "field '" + head[3] + "' is not supported (complex matrices cannot be "
                     "mass or stiffness matrices); use 'real', 'integer' or 'pattern'");
  }
  if (format == "array" && field == "pattern") {
    fail_at(path, 1, "an 'array' file cannot have the field 'pattern'");
  }
  if (symmetry == "skew-symmetric" || symmetry == "hermitian") {
    fail_at(path, 1, "symmetry '" + head[4] + "' is not supported (mass and stiffness "
                     "matrices are symmetric); use 'general' or 'symmetric'");
  }
  if (symmetry != "general" && symmetry != "symmetric") {
    fail_at(path, 1, "unknown symmetry '" + head[4] + "'; use 'general' or 'symmetric'");
  }
  const bool sym = symmetry == "symmetric";

  if (!next_data_line(in, line, number)) fail_at(path, number + 1, "missing the size line");
  const std::vector<std::string> size = split(line);
  const std::size_t size_fields = format == "coordinate" ? 3 : 2;
  long long rows = 0, cols = 0, entries = 0;
  if (size.size() != size_fields || !parse_index(size[0], rows) || !parse_index(size[1], cols) ||
      (format == "coordinate" && !parse_index(size[2], entries))) {
    fail_at(path, number, std::string("expected the size line '") +
                              (format == "coordinate" ? "ROWS COLUMNS ENTRIES" : "ROWS COLUMNS") +
                              "' (non-negative integers), got '" + line + "'");
  }
  if (rows > std::numeric_limits<int>::max() || cols > std::numeric_limits<int>::max()) {
    fail_at(path, number, "the matrix is too large for 32-bit indices");
  }
  if (sym && rows != cols) fail_at(path, number, "a symmetric matrix must be square");
  if (format == "array") entries = sym ? rows * (rows + 1) / 2 : rows * cols;
  if (format == "coordinate" && entries > rows * cols) {
    fail_at(path, number, "declares " + std::to_string(entries) + " entries, more than " +
                              std::to_string(rows) + " x " + std::to_string(cols));
  }

  std::vector<Eigen::Triplet<double, int>> t;
  t.reserve(static_cast<std::size_t>(sym ? 2 * entries : entries));
  bool upper = false, lower_seen = false;
  long upper_line = 0, lower_line = 0;
  long long array_row = 0, array_col = 0;  // next position in an 'array' file
  for (long long k = 0; k < entries; ++k) {
    if (!next_data_line(in, line, number)) {
      fail_at(path, number, "the file ends after " + std::to_string(k) + " of the " +
                                std::to_string(entries) + " entries declared on the size line");
    }
    const std::vector<std::string> w = split(line);
    long long i = 0, j = 0;
    double v = 1.0;
    if (format == "coordinate") {
      const std::size_t want = field == "pattern" ? 2 : 3;
      if (w.size() != want || !parse_index(w[0], i) || !parse_index(w[1], j) ||
          (want == 3 && !parse_double(w[2], v))) {
        fail_at(path, number, std::string("expected '") +
                                  (want == 3 ? "ROW COLUMN VALUE" : "ROW COLUMN") +
                                  "' (1-based indices, a finite number), got '" + line + "'");
      }
      if (i < 1 || i > rows || j < 1 || j > cols) {
        fail_at(path, number, "index (" + std::to_string(i) + ", " + std::to_string(j) +
                                  ") outside the " + std::to_string(rows) + " x " +
                                  std::to_string(cols) + " matrix (indices are 1-based)");
      }
    } else {
      if (w.size() != 1 || !parse_double(w[0], v)) {
        fail_at(path, number, "expected one finite number, got '" + line + "'");
      }
      // Column-major; symmetric: the lower triangle column by column.
      i = array_row + 1;
      j = array_col + 1;
      if (++array_row == rows) {
        ++array_col;
        array_row = sym ? array_col : 0;
      }
    }
    if (i > j && !lower_seen) lower_seen = true, lower_line = number;
    if (i < j && !upper) upper = true, upper_line = number;
    if (sym && upper && lower_seen) {
      fail_at(path, std::max(upper_line, lower_line),
              "symmetric storage must hold one triangle only, but entries lie above (line " +
                  std::to_string(upper_line) + ") and below (line " +
                  std::to_string(lower_line) + ") the diagonal");
    }
    t.emplace_back(static_cast<int>(i - 1), static_cast<int>(j - 1), v);
    if (sym && i != j) t.emplace_back(static_cast<int>(j - 1), static_cast<int>(i - 1), v);
  }
  if (next_data_line(in, line, number)) {
    fail_at(path, number, "unexpected data after the " + std::to_string(entries) +
                              " entries declared on the size line: '" + line + "'");
  }
  SparseMatrix A(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  A.setFromTriplets(t.begin(), t.end());  // duplicates summed
  A.makeCompressed();
  return A;
}

void write_matrix_market(const std::string& path, const SparseMatrix& matrix, bool symmetric) {
  for (Eigen::Index k = 0; k < matrix.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(matrix, k); it; ++it) {
      if (!std::isfinite(it.value())) {
        check::fail("matrix", "contains NaN or infinity; Matrix Market 'real' needs finite values");
      }
    }
  }
  bool sym = symmetric && matrix.rows() == matrix.cols();
  if (sym) {
    const SparseMatrix At = matrix.transpose();
    const SparseMatrix D = matrix - At;
    for (Eigen::Index k = 0; k < D.outerSize() && sym; ++k) {
      for (SparseMatrix::InnerIterator it(D, k); it; ++it) {
        if (it.value() != 0.0) {
          sym = false;
          break;
        }
      }
    }
  }
  std::ofstream out(path);
  if (!out) check::fail("path", "cannot open '" + path + "' for writing");
  Eigen::Index nnz = 0;
  for (Eigen::Index k = 0; k < matrix.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(matrix, k); it; ++it) {
      if (!sym || it.row() >= it.col()) ++nnz;
    }
  }
  out << "%%MatrixMarket matrix coordinate real " << (sym ? "symmetric" : "general") << "\n"
      << "% written by modalcpp\n"
      << matrix.rows() << " " << matrix.cols() << " " << nnz << "\n";
  out << std::setprecision(17);
  for (Eigen::Index k = 0; k < matrix.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(matrix, k); it; ++it) {
      if (sym && it.row() < it.col()) continue;
      out << it.row() + 1 << " " << it.col() + 1 << " " << it.value() << "\n";
    }
  }
  if (!out) check::fail("path", "writing '" + path + "' failed");
}

}  // namespace modalcpp
