// Times pinocchio::aba / rnea / crba / nonLinearEffects in C++ on a model saved by run.sh
// (our URDF with armature N^2 Jm), for comparison with `cargo bench --bench dynamics`.
#include <pinocchio/multibody.hpp>
#include <pinocchio/serialization.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>
#include <algorithm>
using namespace pinocchio;
template <class F> double time_us(F f, int n) {
  std::vector<double> reps;
  for (int r = 0; r < 7; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) f(i);
    auto t1 = std::chrono::steady_clock::now();
    reps.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / n);
  }
  std::sort(reps.begin(), reps.end());
  return reps[0];  // best of 7 (median in [3])
}
int main(int argc, char** argv) {
  std::ifstream f(argv[1]); std::stringstream ss; ss << f.rdbuf();
  Model model; model.loadFromText(argv[1]);
  Data data(model);
  const int K = 256, N = 200000;
  std::vector<Eigen::VectorXd> qs, vs, ts;
  for (int k = 0; k < K; ++k) {
    qs.push_back(randomConfiguration(model, -Eigen::VectorXd::Ones(6), Eigen::VectorXd::Ones(6)));
    vs.push_back(Eigen::VectorXd::Random(6)); ts.push_back(Eigen::VectorXd::Random(6) * 100);
  }
  double sink = 0;
  double t_aba = time_us([&](int i) { sink += aba(model, data, qs[i % K], vs[i % K], ts[i % K])[0]; }, N);
  double t_rnea = time_us([&](int i) { sink += rnea(model, data, qs[i % K], vs[i % K], ts[i % K])[0]; }, N);
  double t_crba = time_us([&](int i) { sink += crba(model, data, qs[i % K])(0, 0); }, N);
  double t_nle = time_us([&](int i) { sink += nonLinearEffects(model, data, qs[i % K], vs[i % K])[0]; }, N);
  double t_empty = time_us([&](int i) { sink += qs[i % K][0]; }, N);
  std::printf("%s: aba %.3f us, rnea %.3f us, crba %.3f us, nonLinearEffects %.3f us, loop %.4f us (best of 7 x %d calls; sink %g)\n",
              argv[2], t_aba, t_rnea, t_crba, t_nle, t_empty, N, sink);
}
