#include "amosclimb/control/neural_net.hpp"

#include <algorithm>
#include <cmath>

namespace amosclimb {

double transfer(Transfer f, double a) {
  switch (f) {
    case Transfer::kSigmoid:
      return 1.0 / (1.0 + std::exp(-a));
    case Transfer::kTanh:
      return std::tanh(a);
    case Transfer::kLinear:
      return a;
    case Transfer::kLinearThreshold:
      return std::max(0.0, a);
  }
  return a;
}

NeuralNet::NeuralNet(int size, Transfer f)
    : weights_(Eigen::MatrixXd::Zero(size, size)),
      bias_(Eigen::VectorXd::Zero(size)),
      activity_(Eigen::VectorXd::Zero(size)),
      output_(Eigen::VectorXd::Zero(size)),
      transfer_(static_cast<size_t>(size), f) {
  for (int i = 0; i < size; ++i) output_(i) = transfer(f, 0.0);
}

void NeuralNet::set_activity(int i, double a) {
  activity_(i) = a;
  output_(i) = transfer(transfer_[i], a);
}

void NeuralNet::step(const Eigen::VectorXd& input) {
  activity_ = weights_ * output_ + bias_ + input;
  for (int i = 0; i < size(); ++i) output_(i) = transfer(transfer_[i], activity_(i));
}

void NeuralNet::step() {
  step(Eigen::VectorXd::Zero(size()));
}

}  // namespace amosclimb
