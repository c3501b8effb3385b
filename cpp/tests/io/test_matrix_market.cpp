// Matrix Market reader/writer and named-DOF maps.
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "modalcpp/io/dof_map.hpp"
#include "modalcpp/io/matrix_market.hpp"
#include "test_helpers.hpp"

using modalcpp::SparseMatrix;

namespace {

std::string temp_path(const std::string& name) {
  return "/tmp/modalcpp_mm_" + std::to_string(::getpid()) + "_" + name;
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

// Expects InvalidArgument whose message starts with "path:LINE:".
void expect_line_error(const std::string& text, int line, const std::string& word) {
  const std::string path = write_text("bad.mtx", text);
  try {
    modalcpp::read_matrix_market(path);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const modalcpp::InvalidArgument& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ":" + std::to_string(line) + ":", 0), 0u) << msg;
    EXPECT_NE(msg.find(word), std::string::npos) << msg;
  }
  std::remove(path.c_str());
}

SparseMatrix sample(bool symmetric) {
  SparseMatrix A(4, 4);
  A.insert(0, 0) = 1.0 / 3.0;
  A.insert(1, 1) = 2.5e-17;
  A.insert(2, 2) = -7.123456789012345e8;
  A.insert(3, 3) = 4.0;
  A.insert(2, 0) = 0.1;
  A.insert(0, 2) = symmetric ? 0.1 : 0.2;
  A.insert(3, 1) = -1e300;
  A.insert(1, 3) = -1e300;
  A.makeCompressed();
  return A;
}

}  // namespace

TEST(MatrixMarket, RoundTripIsExactSymmetricAndGeneral) {
  for (bool sym : {true, false}) {
    const SparseMatrix A = sample(sym);
    const std::string path = temp_path("rt.mtx");
    modalcpp::write_matrix_market(path, A);
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, sym ? "%%MatrixMarket matrix coordinate real symmetric"
                          : "%%MatrixMarket matrix coordinate real general");
    const SparseMatrix B = modalcpp::read_matrix_market(path);
    EXPECT_EQ(B.rows(), 4);
    EXPECT_EQ(B.nonZeros(), A.nonZeros());
    EXPECT_EQ((Eigen::MatrixXd(A) - Eigen::MatrixXd(B)).cwiseAbs().maxCoeff(), 0.0);
    std::remove(path.c_str());
  }
}

TEST(MatrixMarket, SymmetricRequestOnAnUnsymmetricMatrixWritesGeneral) {
  const std::string path = temp_path("g.mtx");
  modalcpp::write_matrix_market(path, sample(false), true);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_NE(header.find("general"), std::string::npos);
  std::remove(path.c_str());
}

TEST(MatrixMarket, ReadsCommentsBlankLinesPatternIntegerArrayAndSumsDuplicates) {
  const std::string path = write_text(
      "ok.mtx",
      "%%MatrixMarket matrix coordinate integer symmetric\n% a comment\n\n3 3 4\n1 1 2\n"
      "2 1 -1\n\n% another\n3 3 5\n3 3 1\n");
  const Eigen::MatrixXd A = Eigen::MatrixXd(modalcpp::read_matrix_market(path));
  Eigen::MatrixXd expected(3, 3);
  expected << 2, -1, 0, -1, 0, 0, 0, 0, 6;
  EXPECT_EQ(A, expected);
  const std::string pat = write_text(
      "pat.mtx", "%%MatrixMarket matrix coordinate pattern general\r\n2 3 2\r\n1 3\r\n2 1\r\n");
  Eigen::MatrixXd P = Eigen::MatrixXd(modalcpp::read_matrix_market(pat));
  EXPECT_EQ(P.rows(), 2);
  EXPECT_EQ(P.cols(), 3);
  EXPECT_EQ(P(0, 2), 1.0);
  EXPECT_EQ(P(1, 0), 1.0);
  EXPECT_EQ(P.sum(), 2.0);
  const std::string arr = write_text(
      "arr.mtx", "%%MatrixMarket matrix array real symmetric\n3 3\n1\n2\n3\n4\n5\n6\n");
  Eigen::MatrixXd S = Eigen::MatrixXd(modalcpp::read_matrix_market(arr));
  Eigen::MatrixXd es(3, 3);
  es << 1, 2, 3, 2, 4, 5, 3, 5, 6;
  EXPECT_EQ(S, es);
  const std::string arg = write_text(
      "arg.mtx", "%%MatrixMarket matrix array real general\n2 3\n1\n2\n3\n4\n5\n6\n");
  Eigen::MatrixXd G = Eigen::MatrixXd(modalcpp::read_matrix_market(arg));
  Eigen::MatrixXd eg(2, 3);
  eg << 1, 3, 5, 2, 4, 6;
  EXPECT_EQ(G, eg);
  for (const auto& p : {path, pat, arr, arg}) std::remove(p.c_str());
}

TEST(MatrixMarket, MalformedFilesNameTheLine) {
  const std::string h = "%%MatrixMarket matrix coordinate real symmetric\n";
  expect_line_error("hello\n", 1, "header");
  expect_line_error("%%MatrixMarket matrix coordinate complex general\n2 2 1\n1 1 1 0\n", 1,
                    "complex");
  expect_line_error("%%MatrixMarket matrix coordinate real skew-symmetric\n2 2 1\n2 1 1\n", 1,
                    "skew-symmetric");
  expect_line_error(h + "% c\n2 two 1\n", 3, "size line");
  expect_line_error(h + "2 2 2\n1 1 1.0\n3 1 1.0\n", 4, "outside");
  expect_line_error(h + "2 2 2\n1 1 1.0\n0 1 1.0\n", 4, "outside");
  expect_line_error(h + "2 2 2\n1 1 1.0\n2 1 abc\n", 4, "ROW COLUMN VALUE");
  expect_line_error(h + "2 2 2\n1 1 1.0\n2 1 nan\n", 4, "finite");
  expect_line_error(h + "2 2 3\n1 1 1.0\n2 1 1.0\n", 4, "ends after 2 of the 3");
  expect_line_error(h + "2 2 1\n1 1 1.0\n2 2 1.0\n", 4, "unexpected data");
  expect_line_error(h + "3 3 2\n2 1 1.0\n1 3 1.0\n", 4, "one triangle");
  expect_line_error(h + "2 3 1\n1 1 1.0\n", 2, "square");
  EXPECT_INVALID(modalcpp::read_matrix_market("/nonexistent/x.mtx"), "path");
}

TEST(MatrixMarket, DofMapCsvRoundTripAndErrors) {
  modalcpp::DofMap dofs{{"contact", {123}}, {"hub", {4, 5, 6}}};
  const std::string path = temp_path("dofs.csv");
  modalcpp::write_dof_map_csv(path, dofs);
  EXPECT_EQ(modalcpp::read_dof_map_csv(path), dofs);
  std::remove(path.c_str());
  const std::string ok = write_text("ok.csv", "# comment\nname, dof\n hub ,4\n\nhub,7\n");
  EXPECT_EQ(modalcpp::read_dof_map_csv(ok).at("hub"), (std::vector<Eigen::Index>{4, 7}));
  std::remove(ok.c_str());
  for (const auto& [text, line] : std::vector<std::pair<std::string, int>>{
           {"name,dof\nhub,-1\n", 2}, {"name,dof\nhub,4,5\n", 2}, {"dof,name\n", 1},
           {"name,dof\nhub,x\n", 2}, {"name,dof\n,3\n", 2}}) {
    const std::string bad = write_text("bad.csv", text);
    try {
      modalcpp::read_dof_map_csv(bad);
      ADD_FAILURE() << "no error for " << text;
    } catch (const modalcpp::InvalidArgument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(bad + ":" + std::to_string(line) + ":", 0), 0u)
          << e.what();
    }
    std::remove(bad.c_str());
  }
  EXPECT_INVALID(modalcpp::write_dof_map_csv(path, {{"a,b", {1}}}), "dofs");
  EXPECT_INVALID(modalcpp::write_dof_map_csv(path, {{"a", {-1}}}), "dofs");
}
