#pragma once
// standard additive non-spiking neurons, updated synchronously:
//   a_i(t+1) = sum_j w_ij o_j(t) + theta_i + input_i(t),   o_i = f_i(a_i)
#include <Eigen/Core>
#include <vector>

namespace amosclimb {

enum class Transfer { kSigmoid, kTanh, kLinear, kLinearThreshold };

double transfer(Transfer f, double a);

class NeuralNet {
 public:
  explicit NeuralNet(int size, Transfer f = Transfer::kTanh);

  int size() const { return static_cast<int>(activity_.size()); }
  void set_weight(int to, int from, double w) { weights_(to, from) = w; }
  void set_bias(int i, double theta) { bias_(i) = theta; }
  void set_transfer(int i, Transfer f) { transfer_[i] = f; }
  // sets activity and output directly (initial state)
  void set_activity(int i, double a);

  // one synchronous update; input adds to the bias for this step
  void step(const Eigen::VectorXd& input);
  void step();

  double activity(int i) const { return activity_(i); }
  double output(int i) const { return output_(i); }

 private:
  Eigen::MatrixXd weights_;
  Eigen::VectorXd bias_;
  Eigen::VectorXd activity_;
  Eigen::VectorXd output_;
  std::vector<Transfer> transfer_;
};

}  // namespace amosclimb
