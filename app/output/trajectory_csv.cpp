#include "output/trajectory_csv.h"

#include <stdexcept>

namespace cranelab::output {

const char* TrajectoryCsv::header() {
  return "t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,s_1,s_2";
}

TrajectoryCsv::TrajectoryCsv(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error("cannot write '" + path + "'");
  failed_ = std::fprintf(file_, "%s\n", header()) < 0;
}

TrajectoryCsv::~TrajectoryCsv() {
  close();
}

void TrajectoryCsv::write(const Sample& s) {
  const int n = std::fprintf(
      file_, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", s.t,
      s.x.q[0], s.x.q[1], s.x.q[2], s.x.q[3], s.x.qd[0], s.x.qd[1], s.x.qd[2], s.x.qd[3],
      s.force[0], s.force[1], s.duty[0], s.duty[1], s.surface[0], s.surface[1]);
  failed_ |= n < 0;
}

bool TrajectoryCsv::close() {
  if (!file_) return !failed_;
  failed_ |= std::fclose(file_) != 0;
  file_ = nullptr;
  return !failed_;
}

}  // namespace cranelab::output
